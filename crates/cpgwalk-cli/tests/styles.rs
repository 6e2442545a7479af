//! Styles and targets through the CLI: bad presets, knobs, values and unreachable targets are
//! rejected with exit code 2, naming the key and what is allowed, and write nothing; the
//! shipped style scenarios run.

use std::path::PathBuf;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cpgwalk"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cpgwalk-styles-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

const WALK: &str = "duration = 2.0\n[walker]\n";

fn rejects(name: &str, text: &str, needles: &[&str]) {
    let dir = scratch(name);
    let path = dir.join("s.toml");
    std::fs::write(&path, text).unwrap();
    let out = dir.join("out");
    let o = bin().arg("run").arg(&path).arg("--out").arg(&out).arg("--quiet").output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{name}: {err}");
    for n in needles {
        assert!(err.contains(n), "{name}: expected {n:?} in: {err}");
    }
    assert!(!out.exists(), "{name}: output directory was created");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_styles_are_rejected_naming_the_key_and_the_choices() {
    let presets = "neutral, brisk, stroll, tired, elderly, proud, sneak, limp_left, limp_right, march";
    rejects("preset", &format!("{WALK}style = \"lazy\"\n"), &["walker.style", "lazy", presets, "line 3"]);
    rejects("table-preset", &format!("{WALK}[walker.style]\npreset = \"lazy\"\n"), &["walker.style.preset", "lazy", presets]);
    rejects("preset-number", &format!("{WALK}[walker.style]\npreset = 3\n"), &["walker.style.preset", "preset name"]);
    rejects("knob", &format!("{WALK}[walker.style]\npreset = \"tired\"\nswagger = 0.5\n"), &["walker.style.swagger", "stride, tempo, arm_swing, knee_bend_deg, knee_lift, limp"]);
    rejects("range", &format!("{WALK}[walker.style]\narm_swing = 5.0\n"), &["walker.style.arm_swing", "5", "0.2 to 2"]);
    rejects("nan", &format!("{WALK}[walker.style]\nlimp = nan\n"), &["walker.style.limp", "NaN", "-1 to 1"]);
    rejects("schedule-preset", &format!("{WALK}[[schedule]]\nat = 1.0\nstyle = \"lazy\"\n"), &["schedule[0].style", "lazy", presets]);
    rejects("schedule-knob", &format!("{WALK}[[schedule]]\nat = 1.0\nstyle = {{ preset = \"tired\", wobble = 1.0 }}\n"), &["schedule[0].style.wobble", "stride"]);
    // Under auto a scheduled style hands the controller its values; one that maps them out
    // of range is named under its entry.
    rejects("schedule-auto", &format!("{WALK}control = \"auto\"\n[walker.auto]\nc_flat = 6.0\n[[schedule]]\nat = 1.0\nstyle = {{ stride = 1.8 }}\n"), &["schedule[0].style", "walker.auto.c_flat", "0 to 10"]);
    rejects("schedule-both", &format!("{WALK}[[schedule]]\nat = 1.0\nstyle = \"tired\"\nset = {{ c = 1.2 }}\n"), &["schedule[0].set", "either"]);
    rejects("schedule-speed", &format!("{WALK}[[schedule]]\nat = 1.0\nspeed = 7.0\n"), &["schedule[0].speed", "7", "0.468–2.923 m/s"]);
    rejects("schedule-speed-with-c", &format!("{WALK}c = 1.2\n[[schedule]]\nat = 1.0\nspeed = 1.0\n"), &["walker.c", "schedule[0].speed"]);
    rejects("schedule-empty", &format!("{WALK}[[schedule]]\nat = 1.0\n"), &["schedule[0].set", "at least one"]);
    rejects("knob-text", &format!("{WALK}[walker.style]\ntempo = \"fast\"\n"), &["walker.style.tempo", "fast", "number"]);
}

#[test]
fn unreachable_targets_name_the_reachable_range() {
    rejects("speed-high", &format!("{WALK}speed = 4.0\n"), &["walker.speed", "4", "0.468–2.923 m/s"]);
    rejects("speed-low", &format!("{WALK}speed = 0.1\n"), &["walker.speed", "0.1", "0.468–2.923 m/s"]);
    rejects("cadence", &format!("{WALK}cadence = 250\n"), &["walker.cadence", "250", "76.986–192.465 steps/min"]);
    rejects("speed-at-cadence", &format!("{WALK}speed = 2.5\ncadence = 100\n"), &["walker.speed", "2.5", "0.402–1.776 m/s"]);
    rejects("speed-with-c", &format!("{WALK}speed = 1.2\n[walker.pg.LH]\nc = 1.3\n"), &["walker.pg.LH.c", "walker.speed"]);
    // The user's own values are checked under their own keys before they are styled.
    rejects("base-value", &format!("{WALK}style = \"tired\"\nT1 = -1.0\n"), &["walker.T1", "-1"]);
}

#[test]
fn style_scenarios_run_and_report_their_targets() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = scratch("target-run");
    let o = bin().arg("run").arg(root.join("scenarios/styles/speed_1_4.toml")).arg("--out").arg(&dir).arg("--quiet").output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let m: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.join("metrics.json")).unwrap()).unwrap();
    let v = m["speed_mps"].as_f64().unwrap();
    assert!((v / 1.4 - 1.0).abs() < 0.05, "speed {v}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A scheduled style under `control = "auto"` runs (it was refused until the controller could
/// take a style's values).
#[test]
fn a_scheduled_style_under_auto_runs() {
    let dir = scratch("auto-style");
    let path = dir.join("s.toml");
    std::fs::write(&path, format!("{WALK}control = \"auto\"\n[[schedule]]\nat = 1.0\nstyle = \"tired\"\nramp = 0.5\n")).unwrap();
    let out = dir.join("out");
    let o = bin().arg("run").arg(&path).arg("--out").arg(&out).arg("--quiet").output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(out.join("metrics.json").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
