//! The learned preset of the terrain-adaptive controller against the hand rules, on held-out
//! random courses (seeds never used in training), and how the preset is chosen. The full 200
//! courses are `make eval-auto` (not CI); this is a 40-course subset. (With the file trained in
//! session 6 the learned preset walks all 40 of these cleanly and the rules 37; on all 200 the
//! learned walks 198 and the rules 179.)

use cpgwalk_tune::courses::{self, HELD_OUT_SEEDS, TRAIN_SEEDS};
use cpgwalk_tune::style_courses;

/// On 40 held-out courses the learned constants walk all 40 end to end cleanly (what the
/// committed file reaches; a retrained file must not do worse) and more than the hand rules.
#[test]
fn the_learned_preset_is_cleaner_than_the_rules_on_held_out_courses() {
    let rules = courses::walk(HELD_OUT_SEEDS, 40, "preset = \"rules\"").unwrap();
    let learned = courses::walk(HELD_OUT_SEEDS, 40, "preset = \"learned\"").unwrap();
    let count = |r: &[courses::CourseResult]| r.iter().filter(|c| c.clean).count();
    assert!(rules.iter().chain(&learned).all(|c| c.error.is_none()), "a course failed to run");
    assert!(count(&learned) == 40, "learned {} of 40 clean, all 40 expected", count(&learned));
    assert!(count(&learned) > count(&rules), "learned {} <= rules {} of 40", count(&learned), count(&rules));
    // The subset is not trivial: the judge can fail a course (the rules miss some of these).
    assert!(count(&rules) < 40, "every held-out course is clean under the rules: the subset tests nothing");
}

/// Every style preset under the learned preset climbs and descends the 5° slopes and the
/// paper's stairs as `every_preset_walks_slopes_and_stairs_under_auto` asks (40 checks), as
/// the hand rules do: the styles are part of the training (`style_courses.rs`).
#[test]
fn the_learned_preset_walks_every_style_up_and_down_slopes_and_stairs() {
    for preset in ["learned", "rules"] {
        let failed: Vec<String> = style_courses::walk(&format!("preset = \"{preset}\"")).into_iter().filter(|s| !s.pass).map(|s| format!("{} ({:+.3} m, clean {})", s.label, s.gain, s.clean)).collect();
        assert!(failed.is_empty(), "{preset}: {}", failed.join(", "));
    }
    // The judge can fail: a stairs-up `c` far too large for the sneak style's long stride stalls it.
    let bad = style_courses::walk("preset = \"learned\"\nc_stairs = 3.5\nk_stairs = 3.3");
    assert!(bad.iter().any(|s| !s.pass), "the style checks pass with c_stairs 3.5: they test nothing");
}

/// Held-out seeds never overlap training: `make train-auto` trains on at most a few hundred
/// courses from TRAIN_SEEDS.
#[test]
fn held_out_seeds_are_disjoint_from_training() {
    assert!(TRAIN_SEEDS + 100_000 < HELD_OUT_SEEDS);
}

/// `control = "auto"` means the hand rules unless `preset = "learned"` is given (the learned
/// preset reaches the 98 % target but under the sneak style stalls on the paper's stairs,
/// failing `every_preset_walks_slopes_and_stairs_under_auto`, see docs/tune.md);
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
