//! The learned preset of the terrain-adaptive controller against the hand rules, on held-out
//! random courses (seeds never used in training), and how the preset is chosen. The full 200
//! courses are `make eval-auto` (not CI); this is a 40-course subset. (With the file trained in
//! session 8, over the random and the style courses with the pose goal, the learned preset
//! walks 39 of these cleanly (seed 1000038 hits a riser) and the rules 37; on all 200 the
//! learned walks 198 and the rules 179. The session-7 file walked all 40 of these but 196 of
//! the 200.)

use cpgwalk_tune::courses::{self, HELD_OUT_SEEDS, TRAIN_SEEDS};
use cpgwalk_tune::style_courses;

/// On 40 held-out courses the learned constants walk at least 39 end to end cleanly (what the
/// committed file reaches; a retrained file must not do worse) and more than the hand rules.
#[test]
fn the_learned_preset_is_cleaner_than_the_rules_on_held_out_courses() {
    let rules = courses::walk(HELD_OUT_SEEDS, 40, "preset = \"rules\"").unwrap();
    let learned = courses::walk(HELD_OUT_SEEDS, 40, "preset = \"learned\"").unwrap();
    let count = |r: &[courses::CourseResult]| r.iter().filter(|c| c.clean).count();
    assert!(rules.iter().chain(&learned).all(|c| c.error.is_none()), "a course failed to run");
    assert!(count(&learned) >= 39, "learned {} of 40 clean, at least 39 expected", count(&learned));
    assert!(count(&learned) > count(&rules), "learned {} <= rules {} of 40", count(&learned), count(&rules));
    // The subset is not trivial: the judge can fail a course (the rules miss some of these).
    assert!(count(&rules) < 40, "every held-out course is clean under the rules: the subset tests nothing");
}

/// Every style preset on the 5° slopes and the paper's stairs, the checks of
/// `every_preset_walks_slopes_and_stairs_under_auto` (40): the hand rules and the learned
/// preset (trained on these courses too, `style_courses.rs`) pass all (the session-7 file
/// missed the sneak style's stairs down by 1 mm). A retrained file must not do worse.
#[test]
fn the_learned_preset_walks_the_styles_up_and_down_slopes_and_stairs() {
    let failed = |preset: &str| style_courses::walk(&format!("preset = \"{preset}\"")).into_iter().filter(|s| !s.pass).collect::<Vec<_>>();
    let rules = failed("rules");
    assert!(rules.is_empty(), "rules: {rules:?}");
    let learned = failed("learned");
    assert!(learned.is_empty(), "learned: {learned:?}");
    // The judge can fail: with too small a stairs-up `c` the styles stall at the first riser.
    let bad = style_courses::walk("preset = \"learned\"\nc_stairs = 1.4\nk_stairs = 3.0");
    assert!(bad.iter().filter(|s| s.label.ends_with("on stairs up") && !s.pass).count() >= 5, "the style checks pass with c_stairs 1.4: they test nothing");
}

/// Held-out seeds never overlap training: `make train-auto` trains on at most a few hundred
/// courses from TRAIN_SEEDS.
#[test]
fn held_out_seeds_are_disjoint_from_training() {
    assert!(TRAIN_SEEDS + 100_000 < HELD_OUT_SEEDS);
}

/// `control = "auto"` means the hand rules unless `preset = "learned"` is given (the learned
/// preset reaches the 98 % target but fails the human-pose bounds of `human_terrain.rs` on
/// slopes and stairs and, by a hair, sneak's stairs down; see docs/tune.md);
/// a bad preset is an error naming the key and the allowed values.
#[test]
fn the_default_preset_is_the_rules_and_a_bad_one_is_refused() {
    let run = |auto: &str| {
        let (_, c) = cpgwalk::compile_scenario_toml(&courses::scenario(HELD_OUT_SEEDS, auto)).unwrap();
        match c {
            cpgwalk::Compiled::Walker(m) => m.control,
            _ => unreachable!("a walker scenario"),
        }
    };
    assert_eq!(run(""), run("preset = \"rules\""));
    assert_ne!(run(""), run("preset = \"learned\""));
    assert_eq!(run("preset = \"rules\""), cpgwalk::walker::Control::Auto(cpgwalk::auto::AutoParams::default()));
    let e = cpgwalk::compile_scenario_toml(&courses::scenario(1, "preset = \"best\"")).unwrap_err().to_string();
    assert!(e.contains("walker.auto.preset") && e.contains("learned") && e.contains("rules"), "{e}");
}
