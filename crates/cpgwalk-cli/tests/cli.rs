//! End-to-end tests of the `cpgwalk` binary: outputs, determinism, golden hashes, and every
//! kind of bad input (exit code 2, a message naming the key, no files left behind).

use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cpgwalk"))
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cpgwalk-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run_scenario(path: &Path, out: &Path) -> Output {
    bin().arg("run").arg(path).arg("--out").arg(out).arg("--quiet").output().unwrap()
}

fn metrics(out: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(out.join("metrics.json")).unwrap()).unwrap()
}

fn sha256(path: &Path) -> String {
    let bytes = std::fs::read(path).unwrap();
    Sha256::digest(&bytes).iter().map(|b| format!("{b:02x}")).collect()
}

#[test]
fn run_writes_the_three_outputs() {
    let out = scratch("outputs");
    let o = run_scenario(&root().join("scenarios/paper/fig04_disturbance.toml"), &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert_eq!(header, "t,pg.x1,pg.x2,pg.v1,pg.v2,pg.out,pg.theta,pg.omega,pg.f");
    // 10 s at 200 Hz: 2001 rows plus the header.
    assert_eq!(csv.lines().count(), 2002);
    assert!(!csv.contains("NaN") && !csv.contains("inf"));
    let m = metrics(&out);
    let pg = &m["oscillators"][0];
    let f = pg["frequency_hz"].as_f64().unwrap();
    assert!((f - 1.20).abs() < 0.024, "{f}");
    assert!(pg["predicted_frequency_hz"].as_f64().unwrap() > 1.0);
    let rec = m["disturbances"][0]["recovery_periods"].as_f64().unwrap();
    assert!(rec <= 1.5, "{rec}");
    assert!(m["disturbances"][0]["residual_phase_deg"].is_number());
    let svg = std::fs::read_to_string(out.join("waveforms.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("t [s]") && svg.contains("angle [rad]"));
    // The disturbance window is shaded.
    assert!(svg.contains("<rect") && svg.matches("<polyline").count() >= 2);
}

#[test]
fn the_disturbance_f_column_shows_the_window() {
    let out = scratch("fcol");
    assert!(run_scenario(&root().join("scenarios/paper/fig04_disturbance.toml"), &out).status.success());
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    for line in csv.lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let (t, theta, f) = (v[0], v[6], v[8]);
        let inside = (2.0..2.3).contains(&t) && (t - 2.3).abs() > 1e-9;
        let expect = theta + if inside { 1.0 } else { 0.0 };
        assert!((f - expect).abs() < 1e-12, "t={t} f={f} theta={theta}");
    }
}

#[test]
fn same_scenario_same_bytes() {
    let (a, b) = (scratch("det-a"), scratch("det-b"));
    let s = root().join("scenarios/networks/biped4.toml");
    assert!(run_scenario(&s, &a).status.success());
    assert!(run_scenario(&s, &b).status.success());
    for f in ["trajectory.csv", "metrics.json", "waveforms.svg"] {
        assert_eq!(std::fs::read(a.join(f)).unwrap(), std::fs::read(b.join(f)).unwrap(), "{f} differs");
    }
}

/// Every scenario file under `scenarios/`, sorted, as paths relative to the repository root.
fn all_scenarios() -> Vec<String> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "toml") {
                out.push(p);
            }
        }
    }
    let mut files = Vec::new();
    walk(&root().join("scenarios"), &mut files);
    let mut names: Vec<String> = files.iter().map(|p| p.strip_prefix(root()).unwrap().to_string_lossy().replace('\\', "/")).collect();
    names.sort();
    names
}

/// Golden SHA-256 hashes of `trajectory.csv` and `metrics.json` of every scenario under
/// `scenarios/` (a new scenario without a hash fails too), kept in `tests/golden.txt`. They change
/// only when the model, the integrator or an output format changes on purpose: then run this
/// test with `CPGWALK_BLESS=1` (and only `1`): it rewrites the file and fails, so a blessing run
/// never passes; look at the figures, re-run without it, and commit the new file.
#[test]
fn golden_outputs_of_every_scenario() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden.txt");
    let bless = std::env::var("CPGWALK_BLESS").as_deref() == Ok("1");
    let text = std::fs::read_to_string(&file).unwrap_or_default();
    let want: std::collections::BTreeMap<String, String> =
        text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty()).filter_map(|l| l.split_once(' ')).map(|(k, v)| (k.to_string(), v.trim().to_string())).collect();
    let mut got = std::collections::BTreeMap::new();
    for s in all_scenarios() {
        let out = scratch(&format!("golden-{}", s.replace('/', "_")));
        let o = run_scenario(&root().join(&s), &out);
        assert!(o.status.success(), "{s}: {}", String::from_utf8_lossy(&o.stderr));
        for f in ["trajectory.csv", "metrics.json"] {
            got.insert(format!("{s}:{f}"), sha256(&out.join(f)));
        }
        let _ = std::fs::remove_dir_all(&out);
    }
    if bless {
        let mut body = String::from("# SHA-256 of each scenario's outputs; rewrite with CPGWALK_BLESS=1 cargo test -p cpgwalk-cli --test cli golden\n");
        for (k, v) in &got {
            body.push_str(&format!("{k} {v}\n"));
        }
        std::fs::write(&file, body).unwrap();
        panic!("blessed {} hashes into {}: look at the changed figures, then run again without CPGWALK_BLESS", got.len(), file.display());
    }
    let changed: Vec<&String> = got.keys().filter(|k| want.get(*k) != got.get(*k)).collect();
    let stale: Vec<&String> = want.keys().filter(|k| !got.contains_key(*k)).collect();
    assert!(changed.is_empty() && stale.is_empty(), "golden hashes changed: {changed:?}; no longer produced: {stale:?}");
}

/// Runs a scenario text that must be rejected: exit code 2, every `needles` in stderr, and
/// no output directory contents.
fn rejects(name: &str, text: &str, needles: &[&str]) {
    let dir = scratch(&format!("bad-{name}"));
    let path = dir.join("s.toml");
    std::fs::write(&path, text).unwrap();
    let out = dir.join("out");
    let o = run_scenario(&path, &out);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{name}: {err}");
    for n in needles {
        assert!(err.contains(n), "{name}: expected {n:?} in: {err}");
    }
    assert!(!out.exists(), "{name}: output directory was created");
    // `check` rejects it the same way.
    let c = bin().arg("check").arg(&path).output().unwrap();
    assert_eq!(c.status.code(), Some(2), "{name} (check)");
}

const OK_PG: &str = "duration = 2.0\n[[oscillator]]\nname = \"a\"\n";

#[test]
fn bad_syntax_types_and_keys() {
    rejects("syntax", "duration = \n", &["line 1"]);
    rejects("unknown-top", "duration = 2.0\nspeed = 3\n[[oscillator]]\nname = \"a\"\n", &["speed", "line 2"]);
    rejects("unknown-pg", "duration = 2.0\n[[oscillator]]\nname = \"a\"\nT3 = 1.0\n", &["T3", "line 4"]);
    rejects("unknown-joint", "duration = 2.0\n[[oscillator]]\nname = \"a\"\njoint = { M = 0.2, kk = 1 }\n", &["kk", "line 4"]);
    rejects("unknown-init", "duration = 2.0\n[[oscillator]]\nname = \"a\"\ninit = { x3 = 0.1 }\n", &["x3"]);
    rejects("wrong-type", "duration = 2.0\n[[oscillator]]\nname = \"a\"\nT1 = \"fast\"\n", &["T1", "line 4"]);
    rejects("wrong-type-bool", "duration = 2.0\n[[oscillator]]\nname = \"a\"\nfeedback = 1\n", &["feedback", "line 4"]);
    rejects("missing-duration", "[[oscillator]]\nname = \"a\"\n", &["duration"]);
    rejects("missing-name", "duration = 2.0\n[[oscillator]]\nc = 1.0\n", &["name"]);
    rejects("missing-w", &format!("{OK_PG}[[oscillator]]\nname = \"b\"\n[[coupling]]\nfrom = \"a\"\nto = \"b\"\n"), &["w"]);
    rejects("no-oscillator", "duration = 2.0\n", &["oscillator"]);
}

#[test]
fn bad_values() {
    rejects("range", "duration = 2.0\n[[oscillator]]\nname = \"a\"\nT1 = -0.05\n", &["oscillator[0].T1", "-0.05", "0.005", "line 4"]);
    rejects("nan", "duration = 2.0\n[[oscillator]]\nname = \"a\"\nc = nan\n", &["oscillator[0].c", "NaN", "line 4"]);
    rejects("inf", "duration = 2.0\n[[oscillator]]\nname = \"a\"\njoint = { k = inf }\n", &["oscillator[0].joint.k", "inf", "line 4"]);
    rejects("duration", "duration = -1.0\n[[oscillator]]\nname = \"a\"\n", &["duration", "-1", "line 1"]);
    rejects("dt-range", &format!("dt = 0.0\n{OK_PG}"), &["dt", "line 1"]);
    rejects("integrator", &format!("integrator = \"rk45\"\n{OK_PG}"), &["integrator", "rk45", "euler"]);
    rejects("sample-rate", &format!("sample_rate = 300\n{OK_PG}"), &["sample_rate", "300", "whole number"]);
    rejects("init-range", "duration = 2.0\n[[oscillator]]\nname = \"a\"\ninit = { x1 = 1e9 }\n", &["oscillator[0].init.x1"]);
    // Valid values whose run would not fit in memory (hundreds of GB): refused before running.
    rejects("too-many-rows", "duration = 3600.0\ndt = 0.000001\nsample_rate = 1000000.0\n[[oscillator]]\nname = \"a\"\n", &["sample_rate", "values", "lower sample_rate or duration", "line 3"]);
    rejects("too-many-steps", "duration = 3600.0\ndt = 0.000001\nsample_rate = 10.0\n[walker]\n", &["dt", "full-rate values", "raise dt", "line 2"]);
    rejects(
        "unstable-dt",
        "duration = 2.0\ndt = 0.01\nsample_rate = 100\n[[oscillator]]\nname = \"a\"\njoint = { M = 0.01, k = 1000.0, b = 0.0 }\n",
        &["dt", "0.01", "stability margin", "use dt <="],
    );
    rejects(
        "unstable-by-schedule",
        "duration = 2.0\ndt = 0.01\nsample_rate = 100\n[[oscillator]]\nname = \"a\"\n[[schedule]]\nat = 1.0\ntarget = \"a\"\nset = { M = 0.01, k = 1000.0 }\n",
        &["dt", "stability margin"],
    );
}

#[test]
fn bad_names_and_references() {
    rejects("dup-name", "duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"a\"\n", &["oscillator[1].name", "duplicate", "line 5"]);
    let two = "duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\n";
    rejects("dangling-coupling", &format!("{two}[[coupling]]\nfrom = \"a\"\nto = \"zz\"\nw = -1.0\n"), &["coupling[0].to", "zz", "a, b"]);
    rejects("self-coupling", &format!("{two}[[coupling]]\nfrom = \"a\"\nto = \"a\"\nw = -1.0\n"), &["coupling[0].to", "self"]);
    rejects(
        "dup-coupling",
        &format!("{two}[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = -1.0\nsymmetric = true\n[[coupling]]\nfrom = \"b\"\nto = \"a\"\nw = 1.0\n"),
        &["coupling[1]", "duplicate"],
    );
    rejects(
        "excitatory-runaway",
        &format!("{two}[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = 2.0\nsymmetric = true\n"),
        &["coupling[0].w", "grow without bound", "line 9"],
    );
    rejects("coupling-w", &format!("{two}[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = -50.0\n"), &["coupling[0].w", "-50"]);
    rejects("dangling-disturbance", &format!("{OK_PG}[[disturbance]]\ntarget = \"q\"\nstart = 0.5\nend = 1.0\nvalue = 1.0\n"), &["disturbance[0].target", "q"]);
    rejects("disturbance-window", &format!("{OK_PG}[[disturbance]]\ntarget = \"a\"\nstart = 1.0\nend = 0.5\nvalue = 1.0\n"), &["disturbance[0].end", "later than start"]);
    rejects("schedule-param", &format!("{OK_PG}[[schedule]]\nat = 1.0\ntarget = \"a\"\nset = {{ speed = 2.0 }}\n"), &["schedule[0].set.speed", "unknown parameter"]);
    rejects("schedule-value", &format!("{OK_PG}[[schedule]]\nat = 1.0\ntarget = \"*\"\nset = {{ c = -1.0 }}\n"), &["schedule[0].set.c", "-1"]);
    rejects("schedule-target", &format!("{OK_PG}[[schedule]]\nat = 1.0\ntarget = [\"a\", \"x\"]\nset = {{ c = 1.5 }}\n"), &["schedule[0].target", "x"]);
    rejects("schedule-at", &format!("{OK_PG}[[schedule]]\nat = 9.0\ntarget = \"a\"\nset = {{ c = 1.5 }}\n"), &["schedule[0].at", "9"]);
}

#[test]
fn unreadable_inputs_and_outputs() {
    let o = bin().args(["run", "/nonexistent/s.toml", "--out"]).arg(scratch("nofile")).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("cannot read scenario"));
    // The output "directory" is a file: a clear error, exit 2, and nothing left beside it.
    let dir = scratch("unwritable");
    let blocker = dir.join("file");
    std::fs::write(&blocker, "x").unwrap();
    let o = run_scenario(&root().join("scenarios/paper/fig03_feedback.toml"), &blocker.join("out"));
    assert_eq!(o.status.code(), Some(2), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains("cannot write"));
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    // Unknown subcommand / missing argument: usage error, exit 2.
    assert_eq!(bin().arg("fly").output().unwrap().status.code(), Some(2));
    assert_eq!(bin().arg("run").output().unwrap().status.code(), Some(2));
}

#[test]
fn existing_outputs_survive_a_failed_run() {
    let out = scratch("survive");
    assert!(run_scenario(&root().join("scenarios/paper/fig03_feedback.toml"), &out).status.success());
    let before = std::fs::read(out.join("trajectory.csv")).unwrap();
    let bad = out.join("bad.toml");
    std::fs::write(&bad, "duration = 2.0\n[[oscillator]]\nname = \"a\"\nc = -3\n").unwrap();
    assert_eq!(run_scenario(&bad, &out).status.code(), Some(2));
    assert_eq!(std::fs::read(out.join("trajectory.csv")).unwrap(), before);
}

fn check_output(text: &str) -> String {
    let dir = scratch(&format!("check-{:x}", text.len() * 31 + text.bytes().map(|b| b as usize).sum::<usize>()));
    let p = dir.join("s.toml");
    std::fs::write(&p, text).unwrap();
    let o = bin().arg("check").arg(&p).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

#[test]
fn check_reports_condition_frequency_and_margin() {
    let s = check_output(&std::fs::read_to_string(root().join("scenarios/paper/fig03_feedback.toml")).unwrap());
    assert!(s.contains("Matsuoka condition") && s.contains("holds"), "{s}");
    assert!(s.contains("predicted free frequency 1.036 Hz"), "{s}");
    assert!(s.contains("stability margin"), "{s}");
    // Outside the condition without feedback: no oscillation expected.
    let off = check_output("duration = 2.0\n[[oscillator]]\nname = \"a\"\nW = 1.0\nfeedback = false\n");
    assert!(off.contains("does not hold: no sustained oscillation expected"), "{off}");
    // With feedback the PG may still oscillate: check must not predict that it won't.
    let on = check_output("duration = 2.0\n[[oscillator]]\nname = \"a\"\nW = 4.0\n");
    assert!(on.contains("with the joint feedback it may still oscillate"), "{on}");
    let net = check_output(&std::fs::read_to_string(root().join("scenarios/networks/biped4.toml")).unwrap());
    assert!(net.contains("LH -> RH: w = -1 (inhibitory)"), "{net}");
    // A Hopf PG is summarised as one, not with Matsuoka's condition.
    let hopf = check_output(&std::fs::read_to_string(root().join("scenarios/networks/hopf_pair.toml")).unwrap());
    assert!(hopf.contains("L: hopf, amplitude c=0.5 frequency=1 Hz rate=10"), "{hopf}");
    assert!(hopf.contains("theta_out = 0.5·cos(2π·1 Hz·t + φ), reached at rate 5.000/s"), "{hopf}");
    assert!(!hopf.contains("Matsuoka condition"), "{hopf}");
}

#[test]
fn every_shipped_scenario_checks_and_runs() {
    for dir in ["scenarios/paper", "scenarios/networks"] {
        for e in std::fs::read_dir(root().join(dir)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "toml") {
                let c = bin().arg("check").arg(&p).output().unwrap();
                assert!(c.status.success(), "{}: {}", p.display(), String::from_utf8_lossy(&c.stderr));
                let out = scratch(&format!("all-{}", p.file_stem().unwrap().to_string_lossy()));
                let r = run_scenario(&p, &out);
                assert!(r.status.success(), "{}: {}", p.display(), String::from_utf8_lossy(&r.stderr));
            }
        }
    }
}

/// Phase of every PG relative to the first, from a shipped scenario's metrics.json.
fn phases(rel: &str) -> Vec<(String, f64)> {
    let out = scratch(&format!("phases-{}", rel.replace('/', "_")));
    assert!(run_scenario(&root().join(rel), &out).status.success());
    let m = metrics(&out);
    m["oscillators"].as_array().unwrap().iter().map(|o| (o["name"].as_str().unwrap().to_string(), o["phase_deg"].as_f64().unwrap())).collect()
}

fn assert_phases(rel: &str, want: &[(&str, f64)], tol: f64) {
    let got = phases(rel);
    for (name, deg) in want {
        let p = got.iter().find(|(n, _)| n == name).unwrap_or_else(|| panic!("{rel}: no {name}")).1;
        let err = ((p - deg + 540.0).rem_euclid(360.0) - 180.0).abs();
        assert!(err <= tol, "{rel}: {name} at {p}°, expected {deg}° ± {tol}°");
    }
}

#[test]
fn shipped_networks_show_their_patterns() {
    assert_phases("scenarios/paper/fig05_inhibitory.toml", &[("b", 180.0)], 2.0);
    assert_phases("scenarios/paper/fig05_excitatory.toml", &[("b", 0.0)], 2.0);
    assert_phases("scenarios/networks/biped4.toml", &[("RH", 180.0), ("LS", 180.0), ("RS", 0.0)], 2.0);
    assert_phases("scenarios/networks/quadruped_trot.toml", &[("RF", 180.0), ("LH", 180.0), ("RH", 0.0)], 2.0);
    assert_phases("scenarios/networks/quadruped_walk.toml", &[("LF", 90.0), ("RH", 180.0), ("RF", 270.0)], 2.0);
    assert_phases("scenarios/networks/hopf_pair.toml", &[("R", 180.0)], 2.0);
    // The ring may turn either way: 120/240 or 240/120.
    let ring = phases("scenarios/networks/ring3.toml");
    let (b, c) = (ring[1].1, ring[2].1);
    let spaced = |x: f64, y: f64| (x - 120.0).abs() < 2.0 && (y - 240.0).abs() < 2.0;
    assert!(spaced(b, c) || spaced(c, b), "ring3: {ring:?}");
}

#[test]
fn walker_run_writes_trajectory_metrics_and_strobe() {
    let out = scratch("walker");
    let o = bin().arg("run").arg(root().join("scenarios/paper/fig08_flat_arms.toml")).arg("--out").arg(&out).args(["--quiet", "--png", "--arms", "--strobe-interval", "0.2"]).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    for c in ["t", "hip_x", "hip_y", "knee_l_x", "toe_r_y", "neck_x", "head_y", "elbow_l_x", "hand_r_y", "hip_l", "knee_r", "shoulder_l", "elbow_r", "stance", "contact_l", "contact_r", "ground_l", "ground_r", "LH.x1", "RS.f", "LH.out", "RH.theta", "LH.c", "RS.k", "LS.b"] {
        assert!(header.contains(&c), "missing column {c}");
    }
    let stance = header.iter().position(|c| *c == "stance").unwrap();
    let letters: std::collections::BTreeSet<&str> = csv.lines().skip(1).map(|l| l.split(',').nth(stance).unwrap()).collect();
    assert_eq!(letters, ["l", "r"].into_iter().collect());
    let m = metrics(&out);
    for k in ["steps", "step_length_m", "step_length_cv", "cadence_spm", "speed_mps", "distance_m", "height_gain_m", "max_penetration_m", "max_stance_slip_m", "max_backward_travel_m_per_step", "riser_hits", "stalled", "oscillators", "couplings"] {
        assert!(m.get(k).is_some(), "metrics.json lacks {k}");
    }
    assert!(m["steps"].as_array().unwrap().len() >= 10);
    // The human measures (docs/metrics.md): point feet have no ankle and (to a row) no double
    // support; the rest are numbers.
    for k in ["double_support_fraction", "stance_fraction", "knee_peak_swing_deg", "knee_peak_stance_deg", "hip_flexion_peak_deg", "hip_extension_peak_deg", "arm_swing_deg", "toe_clearance_min_m", "hip_vertical_excursion_m"] {
        assert!(m[k].is_number(), "metrics.json {k} = {}", m[k]);
    }
    assert!(m["ankle_dorsiflexion_peak_deg"].is_null() && m["ankle_plantarflexion_peak_deg"].is_null());
    assert!(m["double_support_fraction"].as_f64().unwrap() < 0.02);
    // The gait cycle: a row per percent, the ankle empty with point feet, the band in the figure.
    let cycle = std::fs::read_to_string(out.join("gait_cycle.csv")).unwrap();
    assert_eq!(cycle.lines().count(), 102);
    assert!(cycle.starts_with("percent,hip_mean_deg,hip_sd_deg,knee_mean_deg,knee_sd_deg,ankle_mean_deg,ankle_sd_deg\n0,"));
    assert!(cycle.lines().nth(1).unwrap().ends_with(",,"));
    let fig = std::fs::read_to_string(out.join("gait_cycle.svg")).unwrap();
    assert!(fig.starts_with("<svg") && fig.contains("Schwartz") && fig.contains("steady strides"));
    let svg = std::fs::read_to_string(out.join("strobe.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("x [m]") && svg.contains("y [m]"));
    let png = std::fs::read(out.join("strobe.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    // Determinism for walkers too.
    let again = scratch("walker-again");
    assert!(run_scenario(&root().join("scenarios/paper/fig08_flat_arms.toml"), &again).status.success());
    assert_eq!(std::fs::read(again.join("trajectory.csv")).unwrap(), csv.into_bytes());
}

const WALK: &str = "duration = 2.0\n[walker]\n";

#[test]
fn bad_walker_input() {
    rejects("walker-unknown", &format!("{WALK}velocity = 2.0\n"), &["velocity", "line 3"]);
    rejects("walker-control", &format!("{WALK}control = \"cruise\"\n"), &["walker.control", "cruise", "manual"]);
    rejects("walker-c", &format!("{WALK}c = -1.0\n"), &["walker.c", "-1", "line 3"]);
    rejects("walker-pg-name", &format!("{WALK}[walker.pg.LK]\nb = 0.4\n"), &["walker.pg.LK", "LH, RH, LS or RS"]);
    rejects("walker-pg-value", &format!("{WALK}[walker.pg.RH]\nb = nan\n"), &["walker.pg.RH.b", "NaN"]);
    rejects("walker-body", &format!("{WALK}[walker.body]\nknee_max_deg = 400.0\n"), &["walker.body.knee_max_deg", "400", "degrees"]);
    rejects("walker-gait-unknown", &format!("{WALK}[walker.gait]\nkf = 0.3\n"), &["kf"]);
    rejects("walker-oscillator", &format!("{WALK}[[oscillator]]\nname = \"a\"\n"), &["oscillator", "LH, RH, LS, RS"]);
    rejects("terrain-kind", &format!("{WALK}[terrain]\ncourse = [{{ flat = 1.0, slope = 5.0 }}]\n"), &["terrain.course[0]", "exactly one"]);
    rejects("terrain-slope", &format!("{WALK}[terrain]\ncourse = [{{ slope = 60.0, length = 2.0 }}]\n"), &["terrain.course[0].slope", "60", "degrees"]);
    rejects("terrain-stairs", &format!("{WALK}[terrain]\ncourse = [{{ stairs = 5, rise = 0.15 }}]\n"), &["terrain.course[0].run"]);
    rejects("terrain-profile", &format!("{WALK}[terrain]\ncourse = [{{ profile = [[0.0, 0.0], [0.0, 0.1]] }}]\n"), &["terrain.course[0].profile[1]", "increase"]);
    rejects("terrain-one-side", &format!("{WALK}[terrain.left]\ncourse = [{{ flat = 1.0 }}]\n"), &["terrain.right"]);
    rejects("terrain-no-walker", "duration = 2.0\n[[oscillator]]\nname = \"a\"\n[terrain]\ncourse = [{ flat = 1.0 }]\n", &["terrain", "[walker]"]);
    rejects("auto-vs-schedule", &format!("duration = 2.0\n[walker]\ncontrol = \"auto\"\n[[schedule]]\nat = 1.0\ntarget = \"*\"\nset = {{ k = 7.0 }}\n"), &["schedule[0].set.k", "auto"]);
    rejects("walker-target", &format!("{WALK}[[schedule]]\nat = 1.0\ntarget = \"legs\"\nset = {{ c = 1.2 }}\n"), &["schedule[0].target", "legs"]);
    // A bad command-line value is bad input too.
    let dir = scratch("strobe-arg");
    let p = dir.join("s.toml");
    std::fs::write(&p, WALK).unwrap();
    let o = bin().arg("run").arg(&p).arg("--out").arg(dir.join("out")).args(["--strobe-interval", "0"]).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--strobe-interval"));
    assert!(!dir.join("out").exists());
}

#[test]
fn walker_groups_and_bench() {
    // "hips" and "shoulders" are targets of walker schedules and disturbances.
    let dir = scratch("groups");
    let p = dir.join("s.toml");
    std::fs::write(&p, format!("{WALK}[[schedule]]\nat = 1.0\ntarget = \"hips\"\nset = {{ c = 1.2 }}\n[[disturbance]]\ntarget = \"shoulders\"\nstart = 0.5\nend = 0.7\nvalue = 0.3\n")).unwrap();
    let out = dir.join("out");
    assert!(run_scenario(&p, &out).status.success());
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let last: Vec<&str> = csv.lines().last().unwrap().split(',').collect();
    let col = |n: &str| last[header.iter().position(|c| *c == n).unwrap()].parse::<f64>().unwrap();
    assert_eq!((col("LH.c"), col("RH.c"), col("LS.c")), (1.2, 1.2, 1.0));
    // `bench` runs and prints its table (the numbers are for reading, not asserted).
    let b = bin().args(["bench", "--walkers", "4", "--steps", "20000"]).output().unwrap();
    assert!(b.status.success(), "{}", String::from_utf8_lossy(&b.stderr));
    let text = String::from_utf8_lossy(&b.stdout);
    assert!(text.contains("walker-steps/s") && text.contains("speed-up"), "{text}");
    assert_eq!(bin().args(["bench", "--walkers", "0"]).output().unwrap().status.code(), Some(2));
}

/// The progress bar appears on a terminal once a run has taken longer than its threshold (1 s;
/// `CPGWALK_PROGRESS_AFTER=0` here so the test stays short), and never when stderr is not a
/// terminal. `script` (util-linux) gives the run a pseudo-terminal, and `TERM=xterm` says what
/// it is: with `TERM` unset or `dumb` (a CI job, a fresh root) the bar library draws nothing.
#[test]
fn progress_bar_only_on_a_terminal_for_long_runs() {
    let dir = scratch("progress");
    let p = dir.join("long.toml");
    std::fs::write(&p, "duration = 300.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\n[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = -1.0\nsymmetric = true\n").unwrap();
    let cmd = format!("{} run {} --out {} --quiet", env!("CARGO_BIN_EXE_cpgwalk"), p.display(), dir.join("tty").display());
    let o = Command::new("script").args(["-qec", &cmd, "/dev/null"]).env("CPGWALK_PROGRESS_AFTER", "0").env("TERM", "xterm").output().expect("script (util-linux) runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let tty = String::from_utf8_lossy(&o.stdout);
    assert!(tty.contains('%') && tty.contains("steps"), "no progress bar on the terminal: {tty:?}");
    // The same run with stderr to a pipe prints nothing.
    let piped = bin().arg("run").arg(&p).arg("--out").arg(dir.join("pipe")).arg("--quiet").env("CPGWALK_PROGRESS_AFTER", "0").output().unwrap();
    assert!(piped.status.success());
    assert!(piped.stderr.is_empty(), "{}", String::from_utf8_lossy(&piped.stderr));
}

#[test]
fn a_closed_stdout_pipe_is_not_a_panic() {
    // `cpgwalk check s.toml | head -0`: the reader is gone before anything is written.
    let mut child = bin()
        .arg("check")
        .arg(root().join("scenarios/paper/fig08_flat_arms.toml"))
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(out.status.code(), Some(0), "{err}");
}

/// Exit code 1 is an internal failure, not bad input: here stdout cannot be written
/// (`/dev/full`: "No space left on device"). The message says what failed.
#[test]
fn a_failed_write_to_stdout_is_exit_code_1() {
    let full = std::fs::OpenOptions::new().write(true).open("/dev/full").expect("/dev/full (Linux)");
    let o = bin().arg("check").arg(root().join("scenarios/paper/fig08_flat_arms.toml")).stdout(full).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("cannot write to stdout"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // The same file with a writable stdout succeeds: it is the write that failed, not the input.
    assert_eq!(bin().arg("check").arg(root().join("scenarios/paper/fig08_flat_arms.toml")).output().unwrap().status.code(), Some(0));
}

/// docs/scenario.md: a name is unique, non-empty, without spaces, commas, quotes or `*`; it is
/// the column prefix and the target name. Each rule is refused with the key and the value;
/// names the rules allow (dots, dashes, digits, non-ASCII) work as targets and columns.
#[test]
fn oscillator_name_rules() {
    for (label, name) in [("empty", ""), ("space", "left hip"), ("tab", "a\\tb"), ("comma", "a,b"), ("quote", "a\\\"b"), ("star", "*"), ("star-inside", "a*")] {
        rejects(&format!("name-{label}"), &format!("duration = 2.0\n[[oscillator]]\nname = \"{name}\"\n"), &["oscillator[0].name", "must be non-empty, without spaces, commas, quotes or '*'", "line 3"]);
    }
    rejects("name-dup-second", "duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\n[[oscillator]]\nname = \"a\"\n", &["oscillator[2].name", "oscillator[0] has the same name"]);
    let dir = scratch("names-ok");
    let p = dir.join("s.toml");
    std::fs::write(&p, "duration = 2.0\n[[oscillator]]\nname = \"hip.L-2\"\n[[oscillator]]\nname = \"épaule\"\n[[coupling]]\nfrom = \"hip.L-2\"\nto = \"épaule\"\nw = -1.0\nsymmetric = true\n[[disturbance]]\ntarget = [\"épaule\"]\nstart = 0.5\nend = 0.6\nvalue = 0.5\n").unwrap();
    let out = dir.join("out");
    let o = run_scenario(&p, &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(header.starts_with("t,hip.L-2.x1,") && header.contains(",épaule.f"), "{header}");
}

/// At most 1000 oscillators: 1000 compile (and `check` passes), 1001 are refused naming the
/// limit.
#[test]
fn at_most_1000_oscillators() {
    let network = |n: usize| {
        let mut s = String::from("duration = 0.01\n");
        for i in 0..n {
            s += &format!("[[oscillator]]\nname = \"p{i}\"\n");
        }
        s
    };
    let dir = scratch("limit");
    let p = dir.join("s.toml");
    std::fs::write(&p, network(1000)).unwrap();
    let c = bin().arg("check").arg(&p).output().unwrap();
    assert!(c.status.success(), "{}", String::from_utf8_lossy(&c.stderr));
    let o = run_scenario(&p, &dir.join("out"));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let header = std::fs::read_to_string(dir.join("out/trajectory.csv")).unwrap().lines().next().unwrap().to_string();
    assert_eq!(header.split(',').count(), 1 + 8 * 1000);
    rejects("1001-oscillators", &network(1001), &["oscillator", "1001", "at most 1000 oscillators"]);
}

/// The strobe picture of fig08 (9 s): one pose (a head circle and its coloured segments)
/// at every multiple of `--strobe-interval`, five segments per pose (thighs, shanks, torso),
/// nine with `--arms`, which adds neck–elbow–hand on both sides, connected at the neck.
#[test]
fn strobe_interval_and_arms_in_the_svg() {
    let svg = |name: &str, extra: &[&str]| {
        let out = scratch(&format!("strobe-{name}"));
        let o = bin().arg("run").arg(root().join("scenarios/paper/fig08_flat_arms.toml")).arg("--out").arg(&out).arg("--quiet").args(extra).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read_to_string(out.join("strobe.svg")).unwrap()
    };
    // The poses: thin (stroke-width 1) coloured polylines (black ones are the axes' ticks)
    // grouped by their colour, one colour per pose;
    // each as its list of segments ((x0, y0), (x1, y1)) in drawing order.
    type Seg = ((i64, i64), (i64, i64));
    let poses = |svg: &str| -> Vec<Vec<Seg>> {
        let mut order: Vec<String> = Vec::new();
        let mut by: std::collections::HashMap<String, Vec<Seg>> = std::collections::HashMap::new();
        for l in svg.lines().filter(|l| l.starts_with("<polyline") && l.contains("stroke-width=\"1\"")) {
            let attr = |a: &str| l.split(&format!("{a}=\"")).nth(1).unwrap().split('"').next().unwrap().to_string();
            let pts: Vec<(i64, i64)> = attr("points").split_whitespace().map(|p| {
                let (x, y) = p.split_once(',').unwrap();
                (x.parse().unwrap(), y.parse().unwrap())
            }).collect();
            assert_eq!(pts.len(), 2, "{l}");
            let c = attr("stroke");
            if c == "#000000" {
                continue;
            }
            if !by.contains_key(&c) {
                order.push(c.clone());
            }
            by.entry(c).or_default().push((pts[0], pts[1]));
        }
        order.into_iter().map(|c| by.remove(&c).unwrap()).collect()
    };
    let heads = |svg: &str| svg.lines().filter(|l| l.starts_with("<circle") && l.contains("fill=\"none\"")).count();
    let default = svg("default", &[]);
    let coarse = svg("coarse", &["--strobe-interval", "0.2"]);
    let arms = svg("arms", &["--strobe-interval", "0.2", "--arms"]);
    // Poses at 0, Δt, 2Δt, … up to 9 s.
    assert_eq!(heads(&default), 91);
    assert_eq!(heads(&coarse), 46);
    assert_eq!(heads(&arms), 46);
    assert!(default.contains("poses every 0.1 s") && coarse.contains("poses every 0.2 s"));
    let (p_default, p_coarse, p_arms) = (poses(&default), poses(&coarse), poses(&arms));
    assert_eq!(p_default.len(), 91);
    assert_eq!(p_coarse.len(), 46);
    assert_eq!(p_arms.len(), 46);
    for (p, a) in p_coarse.iter().zip(&p_arms) {
        assert_eq!(p.len(), 5, "a pose without arms: {p:?}");
        assert_eq!(a.len(), 9, "a pose with arms: {a:?}");
        // The legs and torso are the same with or without arms.
        assert_eq!(&a[..5], &p[..], "--arms changed the legs");
        // hip→knee→toe twice, hip→neck; then neck→elbow→hand on each side.
        let (hip, neck) = (a[0].0, a[4].1);
        assert!(a[0].1 == a[1].0 && a[2].0 == hip && a[2].1 == a[3].0 && a[4].0 == hip, "legs not connected: {a:?}");
        assert!(a[5].0 == neck && a[5].1 == a[6].0 && a[7].0 == neck && a[7].1 == a[8].0, "arms not hung from the neck: {a:?}");
        // The hands hang below the neck (y grows downward in the picture).
        assert!(a[6].1 .1 > neck.1 && a[8].1 .1 > neck.1, "hands above the neck: {a:?}");
    }
}

/// Exit code 1 for a run that diverges (`RunError`), end to end through the binary, for a
/// network and a walker: the message says where and when, the `--out` directory keeps the old
/// files untouched, and nothing new appears. No valid scenario diverges, so the test binary's
/// hook `CPGWALK_TEST_DIVERGE` (debug builds only, `src/fault_hook.rs`) corrupts the drive of
/// one PG after validation; without the variable the same scenario succeeds.
#[test]
fn a_diverged_run_is_exit_code_1_and_writes_nothing() {
    let two = "duration = 1.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\n[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = -1.0\nsymmetric = true\n";
    for (label, text, pg, flags) in [("network", two, "b", &[][..]), ("walker", "duration = 2.0\n[walker]\n", "RH", &["--bvh", "clip.bvh"][..])] {
        let dir = scratch(&format!("diverge-{label}"));
        let p = dir.join("s.toml");
        std::fs::write(&p, text).unwrap();
        let out = dir.join("out");
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(out.join("trajectory.csv"), "old\n").unwrap();
        let o = bin().current_dir(&dir).env("CPGWALK_TEST_DIVERGE", pg).arg("run").arg(&p).arg("--out").arg(&out).args(flags).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{label}: {err}");
        assert!(err.contains("diverged") && err.contains("at t = ") && err.contains("nothing was written"), "{label}: {err}");
        assert!(err.contains(&format!("'{pg}'")) || err.contains("'body'"), "{label}: {err}");
        assert!(!err.contains("panicked"), "{label}: {err}");
        let mut left: Vec<_> = std::fs::read_dir(&out).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
        left.sort();
        assert_eq!(left, ["trajectory.csv"], "{label}: only the old file, no temporary files");
        assert_eq!(std::fs::read_to_string(out.join("trajectory.csv")).unwrap(), "old\n", "{label}");
        assert!(!dir.join("clip.bvh").exists(), "{label}");
        // The hook is what made it fail: the same scenario without it runs.
        let o = bin().current_dir(&dir).arg("run").arg(&p).arg("--out").arg(&out).args(flags).output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{label}: {}", String::from_utf8_lossy(&o.stderr));
    }
}
