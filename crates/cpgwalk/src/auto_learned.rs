//! The constants of the terrain-adaptive controller ([`crate::auto`]): the hand rules
//! ([`AutoParams::default`]) or the learned ones, trained by `make train-auto` (the tuner over
//! random courses, `crates/cpgwalk-tune/src/bin/train_auto.rs`) and committed as
//! `crates/cpgwalk/data/auto_learned.toml` with their provenance (command, seed, budget,
//! courses, git commit, date, the metric reached). The file is embedded at build time and
//! read when a scenario is compiled; a key it does not set keeps the rules' value.

use crate::auto::AutoParams;
use crate::error::ScenarioError;
use crate::walker_spec::{AutoPreset, AutoSpec};
use serde::Deserialize;

/// The learned constants and their provenance, as committed.
pub const LEARNED_TOML: &str = include_str!("../data/auto_learned.toml");

/// The data file: free-form `[provenance]`, and `[params]` with the keys of `[walker.auto]`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LearnedFile {
    #[allow(dead_code)]
    provenance: toml::Table,
    params: AutoSpec,
}

/// `base` with the values `s` sets.
pub fn overlay(s: &AutoSpec, base: AutoParams) -> AutoParams {
    let v = |x: Option<f64>, d: f64| x.unwrap_or(d);
    AutoParams {
        lookahead: v(s.lookahead, base.lookahead),
        tau: v(s.tau, base.tau),
        c_flat: v(s.c_flat, base.c_flat),
        c_uphill5: v(s.c_uphill5, base.c_uphill5),
        k_flat: v(s.k_flat, base.k_flat),
        c_stairs: v(s.c_stairs, base.c_stairs),
        k_stairs: v(s.k_stairs, base.k_stairs),
        c_stairs_down: v(s.c_stairs_down, base.c_stairs_down),
        k_stairs_down: v(s.k_stairs_down, base.k_stairs_down),
        face_min: v(s.face_min, base.face_min),
        b_high: v(s.b_high, base.b_high),
        b_low: v(s.b_low, base.b_low),
        side_min: v(s.side_min, base.side_min),
        c_stairs_rise: v(s.c_stairs_rise, base.c_stairs_rise),
        c_downhill5: v(s.c_downhill5, base.c_downhill5),
        up_behind: v(s.up_behind, base.up_behind),
        arm_scale: v(s.arm_scale, base.arm_scale),
        b_scale: [v(s.b_scale_left, base.b_scale[0]), v(s.b_scale_right, base.b_scale[1])],
        speed: base.speed,
    }
}

/// The `[params]` of the embedded learned file.
pub fn learned_spec() -> Result<AutoSpec, ScenarioError> {
    let f: LearnedFile = toml::from_str(LEARNED_TOML).map_err(|e| ScenarioError::invalid("walker.auto.preset", "\"learned\"", format!("the embedded auto_learned.toml does not parse: {e}")))?;
    Ok(f.params)
}

/// The constants of a preset (before the scenario's own `[walker.auto]` keys).
pub fn preset(p: AutoPreset) -> Result<AutoParams, ScenarioError> {
    match p {
        AutoPreset::Rules => Ok(AutoParams::default()),
        AutoPreset::Learned => Ok(overlay(&learned_spec()?, AutoParams::default())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_learned_file_parses_and_has_its_provenance() {
        let f: LearnedFile = toml::from_str(LEARNED_TOML).expect("auto_learned.toml parses");
        for key in ["command", "seed", "budget", "courses", "git_commit", "date", "metric"] {
            assert!(f.provenance.contains_key(key), "provenance lacks {key}");
        }
        assert!(f.params.preset.is_none(), "the learned file must not name a preset");
    }

    #[test]
    fn an_empty_overlay_keeps_the_base() {
        assert_eq!(overlay(&AutoSpec::default(), AutoParams::default()), AutoParams::default());
    }
}
