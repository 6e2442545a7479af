//! The style presets' slope and stair courses under `control = "auto"`: what
//! `every_preset_walks_slopes_and_stairs_under_auto` (crates/cpgwalk/tests/styles.rs) asks of
//! every style preset (10 presets × 5° up and down × the paper's 0.15 × 0.30 stairs up and
//! down, 12 s each), to judge a preset of the controller by ([`walk`], `make eval-auto`), and
//! the same climbs shaped as courses with an end ([`training`]), so that `make train-auto` can
//! count them with the `finish` goal beside the random courses: the random courses never walk
//! a style.

use cpgwalk::style::PRESETS;
use rayon::prelude::*;

/// Simulated time of each course, s (the test's).
pub const DURATION: f64 = 12.0;

/// One of the test's courses: a label, the `course` array, and the height gain wanted within
/// [`DURATION`] (at least this much up; at most this much, negative, down), m.
pub type Check = (&'static str, &'static str, f64);

/// The test's four courses, as it writes them.
pub const CHECKS: [Check; 4] = [
    ("up5", "[{ flat = 1.0 }, { slope = 5.0, length = 30.0 }]", 0.5),
    ("down5", "[{ flat = 1.0 }, { slope = -5.0, length = 30.0 }]", -0.5),
    ("stairs up", "[{ flat = 1.5 }, { stairs = 20, rise = 0.15, run = 0.30 }]", 2.0),
    ("stairs down", "[{ flat = 1.5 }, { stairs = 15, rise = -0.15, run = 0.30 }]", -2.2),
];

/// The same climbs with an end a little beyond each height the test wants (0.55 m on 5°,
/// 14 risers up = 2.1 m, all 15 down = 2.25 m), so that `finish` (clean, and the last
/// touchdown past the last change of height) within [`DURATION`] implies the test's gain
/// with a margin.
pub const TRAINING: [&str; 4] = [
    "[{ flat = 1.0 }, { slope = 5.0, length = 6.3 }, { flat = 20.0 }]",
    "[{ flat = 1.0 }, { slope = -5.0, length = 6.3 }, { flat = 20.0 }]",
    "[{ flat = 1.5 }, { stairs = 14, rise = 0.15, run = 0.30 }, { flat = 20.0 }]",
    "[{ flat = 1.5 }, { stairs = 15, rise = -0.15, run = 0.30 }, { flat = 20.0 }]",
];

/// The scenario walking `course` in style `style` under `control = "auto"` with
/// `[walker.auto]` lines `auto`, sampled as the test samples it.
pub fn scenario(style: &str, course: &str, auto: &str) -> String {
    format!("name = \"{style} on {course}\"\nduration = {DURATION:?}\ndt = 0.001\nsample_rate = 200\n\n[walker]\ncontrol = \"auto\"\nstyle = \"{style}\"\n\n[walker.auto]\n{auto}\n\n[terrain]\ncourse = {course}\n")
}

/// Every style preset's name.
pub fn styles() -> impl Iterator<Item = &'static str> {
    PRESETS.iter().map(|(n, _)| *n)
}

/// The training scenarios: every style preset × [`TRAINING`], with `[walker.auto]` lines `auto`.
pub fn training(auto: &str) -> Vec<String> {
    styles().flat_map(|s| TRAINING.iter().map(move |c| scenario(s, c, auto))).collect()
}

/// How one style walked one of the test's courses.
#[derive(Clone, Debug, PartialEq)]
pub struct StyleResult {
    /// `"STYLE on LABEL"`.
    pub label: String,
    /// The test's guarantees held (penetration < 2 mm, no slip, no backward travel, no stall).
    pub clean: bool,
    /// Riser hits (the test does not count them; reported).
    pub riser_hits: u64,
    /// Height gained, m.
    pub gain: f64,
    /// Clean and the wanted gain reached: the test's check passes.
    pub pass: bool,
}

fn one(style: &str, check: &Check, auto: &str) -> StyleResult {
    let (label, course, want) = *check;
    let label = format!("{style} on {label}");
    let run = cpgwalk::compile_scenario_toml(&scenario(style, course, auto)).map_err(|e| e.to_string()).and_then(|(_, c)| match c {
        cpgwalk::Compiled::Walker(m) => cpgwalk::walker_run::run_walker(&m, |_, _| {}).map_err(|e| e.to_string()),
        cpgwalk::Compiled::Network(_) => Err("not a walker".into()),
    });
    let Ok(r) = run else { return StyleResult { label, clean: false, riser_hits: 0, gain: f64::NAN, pass: false } };
    let m = &r.metrics;
    let clean = m.max_penetration_m < 0.002 && m.max_stance_slip_m < 1e-9 && m.max_backward_travel_m_per_step < 1e-9 && !m.stalled;
    let gain = m.height_gain_m;
    let reached = if want > 0.0 { gain >= want } else { gain <= want };
    StyleResult { label, clean, riser_hits: m.riser_hits as u64, gain, pass: clean && reached }
}

/// Every style preset on the test's four courses with `[walker.auto]` lines `auto`, in
/// parallel (the caller's rayon pool), in preset then course order.
pub fn walk(auto: &str) -> Vec<StyleResult> {
    let jobs: Vec<(&str, &Check)> = styles().flat_map(|s| CHECKS.iter().map(move |c| (s, c))).collect();
    jobs.par_iter().map(|(s, c)| one(s, c, auto)).collect()
}
