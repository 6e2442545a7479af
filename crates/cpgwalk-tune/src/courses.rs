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
/// Simulated time per course, s (the walker covers the 30 m in about 25–35 s; a stalled walk runs it all).
pub const DURATION: f64 = 45.0;

/// The scenario walking course `seed` under `control = "auto"` with `[walker.auto]` lines
/// `auto` (e.g. `preset = "rules"`).
pub fn scenario(seed: u64, auto: &str) -> String {
    format!("name = \"random course {seed}\"\nduration = {DURATION:?}\ndt = 0.001\nsample_rate = 10\n\n[walker]\ncontrol = \"auto\"\n\n[walker.auto]\n{auto}\n\n[terrain]\nrandom = {{ seed = {seed}, length = {LENGTH:?} }}\n")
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
                Ok(CourseResult { seed, clean: Goal::Finish.penalty(&m, end) == 0.0, riser_hits: num("riser_hits"), stalled: num("stalled") > 0.0, error: None })
            }
            Err(e) => Ok(CourseResult { seed, clean: false, riser_hits: 0.0, stalled: false, error: Some(e) }),
        })
        .collect()
}

/// The keys `make train-auto` varies (`[walker.auto]` names) and their ranges.
pub const TRAINED: &[(&str, f64, f64)] = &[
    ("lookahead", 0.4, 1.6),
    ("tau", 0.05, 0.6),
    ("c_flat", 0.8, 1.3),
    ("c_uphill5", 1.0, 2.2),
    ("c_downhill5", 0.7, 1.4),
    ("k_flat", 3.0, 9.0),
    ("c_stairs", 1.4, 2.8),
    ("c_stairs_rise", -6.0, 6.0),
    ("k_stairs", 3.0, 9.0),
    ("c_stairs_down", 1.0, 2.2),
    ("k_stairs_down", 3.0, 9.0),
    ("face_min", 0.02, 0.07),
    ("b_high", 0.2, 1.0),
    ("b_low", 0.6, 1.5),
    ("side_min", 0.02, 0.12),
];

/// The hand rules' value of a `[walker.auto]` key (the training's start).
pub fn rules_value(key: &str) -> Option<f64> {
    let d = cpgwalk::auto::AutoParams::default();
    Some(match key {
        "lookahead" => d.lookahead,
        "tau" => d.tau,
        "c_flat" => d.c_flat,
        "c_uphill5" => d.c_uphill5,
        "c_downhill5" => d.c_downhill5,
        "k_flat" => d.k_flat,
        "c_stairs" => d.c_stairs,
        "c_stairs_rise" => d.c_stairs_rise,
        "k_stairs" => d.k_stairs,
        "c_stairs_down" => d.c_stairs_down,
        "k_stairs_down" => d.k_stairs_down,
        "face_min" => d.face_min,
        "b_high" => d.b_high,
        "b_low" => d.b_low,
        "side_min" => d.side_min,
        _ => return None,
    })
}

/// The training problem: the [`TRAINED`] keys, starting from the hand rules, over courses
/// `first .. first + count`, goal `finish` (the cost counts the failed courses).
pub fn training(first: u64, count: usize) -> Result<Problem, TuneError> {
    let mut auto = String::from("preset = \"rules\"\n");
    let mut vary = Vec::new();
    for &(key, lo, hi) in TRAINED {
        auto.push_str(&format!("{key} = {:?}\n", rules_value(key).unwrap_or(0.5 * (lo + hi))));
        vary.push(crate::Vary { key: format!("walker.auto.{key}"), lo, hi });
    }
    let texts: Vec<String> = (first..first + count as u64).map(|s| scenario(s, &auto)).collect();
    Problem::over(&texts, vary, vec![Goal::Finish])
}
