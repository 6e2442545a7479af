//! `cpgwalk tune`: outputs, determinism across thread counts, and bad input (exit 2, nothing
//! written).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cpgwalk-tune-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn tune(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cpgwalk")).arg("tune").arg(root().join("scenarios/paper/fig11_slope_c10.toml")).args(args).arg("--quiet").output().unwrap()
}

#[test]
fn tune_writes_the_scenario_and_the_report_the_same_on_any_thread_count() {
    let d = scratch("out");
    let mut got = Vec::new();
    for threads in ["1", "2"] {
        let (out, rep) = (d.join(format!("t{threads}.toml")), d.join(format!("rep{threads}")));
        let o = tune(&["--vary", "walker.c=0.8:2.5", "--goal", "step_length_m=0.61", "--goal", "clean", "--budget", "40", "--seed", "5", "--threads", threads, "--out", out.to_str().unwrap(), "--report", rep.to_str().unwrap()]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        got.push((std::fs::read(&out).unwrap(), std::fs::read(rep.join("report.json")).unwrap(), std::fs::read(rep.join("history.csv")).unwrap()));
        assert!(std::fs::read_to_string(rep.join("convergence.svg")).unwrap().contains("best so far"));
    }
    assert!(got[0] == got[1], "--threads changed the result");
    let text = String::from_utf8(got[0].0.clone()).unwrap();
    assert!(text.starts_with("# Tuned by cpgwalk tune"));
    // The tuned file is a valid scenario whose c is the reported one.
    let (spec, _) = cpgwalk::compile_scenario_toml(&text).unwrap();
    let report: serde_json::Value = serde_json::from_slice(&got[0].1).unwrap();
    assert_eq!(spec.walker.unwrap().c, report["best"]["values"]["walker.c"].as_f64());
    assert!(report["runs"].as_u64().unwrap() <= 40 && report["history"].as_array().unwrap().len() >= 2);
}

#[test]
fn tune_bad_input_exits_2_naming_what_is_wrong_and_writes_nothing() {
    let d = scratch("bad");
    let out = d.join("t.toml");
    let o = out.to_str().unwrap();
    for (args, needle) in [
        (vec!["--vary", "walker.c", "--goal", "clean"], "KEY=LO:HI"),
        (vec!["--vary", "walker.nope=0:1", "--goal", "clean"], "nope"),
        (vec!["--vary", "walker.c=0.8:50", "--goal", "clean"], "walker.c"),
        (vec!["--vary", "walker.c=0.8:2", "--goal", "fastest"], "allowed: clean"),
        (vec!["--vary", "walker.c=0.8:2", "--goal", "min:nope"], "\"nope\""),
        (vec!["--vary", "walker.c=0.8:2", "--goal", "clean", "--budget", "0"], "--budget"),
        (vec!["--vary", "walker.c=0.8:2", "--goal", "clean", "--threads", "0"], "--threads"),
        (vec!["--vary", "walker.c=0.8:2", "--vary", "walker.c=1:2", "--goal", "clean"], "twice"),
    ] {
        let mut a = args.clone();
        a.extend(["--out", o]);
        let r = tune(&a);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!out.exists());
    }
    let r = tune(&["--vary", "walker.c=0.8:2", "--goal", "clean", "--out", "/dev/null"]);
    assert_eq!(r.status.code(), Some(2), "{}", String::from_utf8_lossy(&r.stderr));
}

/// `--goal human` tunes toward the corridors: the best point costs no more than the base, and
/// the report names the goal.
#[test]
fn tune_human_goal_runs_and_does_not_get_worse() {
    let d = scratch("human");
    let (out, rep) = (d.join("h.toml"), d.join("rep"));
    let o = tune(&["--vary", "walker.c=0.8:2.5", "--goal", "human", "--budget", "16", "--seed", "3", "--out", out.to_str().unwrap(), "--report", rep.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(rep.join("report.json")).unwrap()).unwrap();
    assert_eq!(report["goals"][0], "human", "{report}");
    let (base, best) = (report["base"]["cost"].as_f64().unwrap(), report["best"]["cost"].as_f64().unwrap());
    assert!(best <= base && best > 0.0, "base {base}, best {best} (point feet cannot meet the double-support corridor)");
}

/// Ctrl-C stops the search after the generation it is in; the best so far is written, exit 130.
#[test]
fn tune_ctrl_c_stops_and_keeps_the_best_so_far() {
    use std::io::{BufRead, BufReader};
    let d = scratch("ctrlc");
    let out = d.join("t.toml");
    let mut child = Command::new(env!("CARGO_BIN_EXE_cpgwalk"))
        .arg("tune")
        .arg(root().join("scenarios/paper/fig11_slope_c10.toml"))
        .args(["--vary", "walker.c=0.8:2.5", "--goal", "max:speed_mps", "--budget", "100000", "--threads", "1", "--out", out.to_str().unwrap()])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // The first line is printed once the handler is in place: the handshake.
    let mut line = String::new();
    BufReader::new(child.stdout.as_mut().unwrap()).read_line(&mut line).unwrap();
    assert!(line.starts_with("tuning 1 key(s)"), "{line}");
    assert!(Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap().success());
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted after") && err.contains("best so far"), "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.starts_with("# Tuned by cpgwalk tune"));
    assert!(cpgwalk::compile_scenario_toml(&text).is_ok());
}
