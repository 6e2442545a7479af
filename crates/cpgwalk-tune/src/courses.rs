//! Random courses for training and judging the terrain-adaptive controller: a scenario per
//! seed (`[terrain] random = { seed, length }`, the generator's default ranges: slopes 2–10° up
//! and down, stairs rise 0.08–0.19 m and run 0.26–0.38 m up and down, uneven footing
//! 0.05–0.25 m, rough ground), walked under `control = "auto"` with a preset, and whether each
//! was walked end to end cleanly (the `finish` goal: no riser hit, stall, penetration or
//! backward travel, and the last touchdown past the last change of ground height).
//!
//! Seeds: training uses [`TRAIN_SEEDS`], held-out evaluation [`HELD_OUT_SEEDS`]; the two never
//! overlap.

use crate::goal::Goal;
use crate::{Problem, TuneError};
use rayon::prelude::*;

/// First course seed of training (`make train-auto` uses seeds from here on).
pub const TRAIN_SEEDS: u64 = 1;
/// First course seed of held-out evaluation (far above any training seed).
pub const HELD_OUT_SEEDS: u64 = 1_000_000;
/// Features part of every course, m (the generator's default).
pub const LENGTH: f64 = 30.0;
/// Samples per second of a course: enough for the pose bounds (`pose` goal) to see the knee
/// and toe peaks.
pub const SAMPLE_RATE: u32 = 100;
/// Simulated time per course, s (the walker covers the 30 m in about 25–35 s; a stalled walk runs it all).
pub const DURATION: f64 = 45.0;

/// The scenario walking course `seed` under `control = "auto"` with `[walker.auto]` lines
/// `auto` (e.g. `preset = "rules"`).
pub fn scenario(seed: u64, auto: &str) -> String {
    format!("name = \"random course {seed}\"\nduration = {DURATION:?}\ndt = 0.001\nsample_rate = {SAMPLE_RATE}\n\n[walker]\ncontrol = \"auto\"\n\n[walker.auto]\n{auto}\n\n[terrain]\nrandom = {{ seed = {seed}, length = {LENGTH:?} }}\n")
}

/// How one course went.
#[derive(Clone, Debug, PartialEq)]
pub struct CourseResult {
    /// The course's seed.
    pub seed: u64,
    /// Walked end to end cleanly (`finish` penalty 0).
    pub clean: bool,
    /// Riser hits.
    pub riser_hits: f64,
    /// Whether the walker stalled.
    pub stalled: bool,
    /// Why it could not run, if it did not.
    pub error: Option<String>,
    /// The stance knee's largest excess over its pose bound, ° (`cpgwalk::pose_bounds`).
    pub knee_over_deg: f64,
    /// The swing toe's largest lift beyond its pose bound, m.
    pub toe_over_m: f64,
}

/// Walks courses `first .. first + count` with `[walker.auto]` lines `auto`, in parallel (in
/// the caller's rayon pool), in seed order.
pub fn walk(first: u64, count: usize, auto: &str) -> Result<Vec<CourseResult>, TuneError> {
    let seeds: Vec<u64> = (first..first + count as u64).collect();
    seeds
        .par_iter()
        .map(|&seed| match crate::problem::run_text(&scenario(seed, auto)) {
            Ok((m, end, _)) => {
                let num = |k: &str| crate::goal::metric(&m, k).unwrap_or(0.0);
                let (knee_over_deg, toe_over_m) = (num(crate::problem::POSE_KNEE), num(crate::problem::POSE_TOE));
                Ok(CourseResult { seed, clean: Goal::Finish.penalty(&m, end) == 0.0, riser_hits: num("riser_hits"), stalled: num("stalled") > 0.0, error: None, knee_over_deg, toe_over_m })
            }
            Err(e) => Ok(CourseResult { seed, clean: false, riser_hits: 0.0, stalled: false, error: Some(e), knee_over_deg: f64::NAN, toe_over_m: f64::NAN }),
        })
        .collect()
}

/// The keys `make train-auto` varies (`[walker.auto]` names), their ranges and where the
/// search starts ([`START`]). The chain so far (docs/tune.md): the first training started from
/// the hand rules; the second from its result with `up_behind` 0.3 and the rules' stairs-down
/// values; the third from the second's with `c_uphill5` ≥ 1.2. This, the fourth, trains over
/// the style presets' slopes and stairs too ([`crate::style_courses::training`]) and starts
/// from the third's result (commit 3a963df) with four values set by hand from the styles'
/// diagnosis (`style_auto`): `c_stairs` 3.26 → 2.6 and `k_stairs` 3.30 → 5.0 (the sneak
/// style's stride 1.2 made the stairs-up `c` 3.9, and it stalled at the first riser),
/// `c_uphill5` 1.2 → 1.5 (the elderly style's stride 0.72 made 5° up too slow) and
/// `c_stairs_down` 2.11 → 2.3 (sneak just short going down); with them every style passes,
/// and 79 of the 80 random training courses (of the variants tried on the training courses:
/// `c_stairs` 2.4 left 3 failed).
/// A fifth training from the fourth's result, with the stairs-down style course asking for the
/// 15 risers within 11 s (commit 587e2d1), walked all 120 training courses but only 192 of the
/// 200 held-out ones (96.0 %, the fourth 196): it was not kept (docs/tune.md).
pub const TRAINED: &[(&str, f64, f64, f64)] = &[
    ("lookahead", 0.3, 1.6, 0.7905655581775262),
    ("tau", 0.02, 0.6, 0.02),
    ("c_flat", 0.8, 1.3, 0.9027553409737408),
    ("c_uphill5", 1.0, 2.2, 1.5),
    ("c_downhill5", 0.7, 2.0, 1.0546469854150204),
    ("k_flat", 3.0, 9.0, 8.117484350566041),
    ("c_stairs", 1.4, 3.5, 2.6),
    ("c_stairs_rise", -6.0, 6.0, 6.0),
    ("k_stairs", 3.0, 9.0, 5.0),
    ("c_stairs_down", 0.8, 2.6, 2.3),
    ("k_stairs_down", 3.0, 12.0, 4.785197520289059),
    ("face_min", 0.02, 0.07, 0.027226346338875294),
    ("b_high", 0.05, 1.0, 0.12954131565268023),
    ("b_low", 0.6, 2.0, 1.7326130679386877),
    ("side_min", 0.01, 0.12, 0.01),
    ("up_behind", 0.0, 0.6, 0.0615850364010307),
];

/// Where the [`TRAINED`] start comes from (the learned file's provenance says it).
pub const START: &str = "the third training's result (commit 3a963df) with c_stairs 2.6, k_stairs 5.0, c_uphill5 1.5, c_stairs_down 2.3 set from the styles' diagnosis";

/// The `[walker.auto]` lines of the training's start ([`TRAINED`]), over the hand rules.
pub fn start_lines() -> String {
    TRAINED.iter().fold(String::from("preset = \"rules\"\n"), |acc, &(key, _, _, v)| acc + &format!("{key} = {v:?}\n"))
}

/// The training problem: the [`TRAINED`] keys, from their start, over courses
/// `first .. first + count` and, with `styles`, every style preset's slope and stair courses
/// ([`crate::style_courses::training`]); goals `finish` (the cost counts the failed courses)
/// and `pose` (the human-pose bounds' excess, at most 1 a course).
pub fn training(first: u64, count: usize, styles: bool) -> Result<Problem, TuneError> {
    let auto = start_lines();
    let vary = TRAINED.iter().map(|&(key, lo, hi, _)| crate::Vary { key: format!("walker.auto.{key}"), lo, hi }).collect();
    let mut texts: Vec<String> = (first..first + count as u64).map(|s| scenario(s, &auto)).collect();
    if styles {
        texts.extend(crate::style_courses::training(&auto));
    }
    Problem::over(&texts, vary, vec![Goal::Finish, Goal::Pose])
}
