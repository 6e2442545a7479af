//! The bad-input catalogue (issue 16): malformed scenario files and command lines, each with
//! the exit code it must give and the key, line or flag its message must name. Every case is
//! also checked to leave no output behind. The Python values are in
//! `bindings/python/tests/test_catalogue.py`; the C ABI's cases in `bindings/c/src/catalogue.rs`.
//!
//! After the table come the regression tests of the items, named after them.

use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cpgwalk"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cpgwalk-catalogue-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// One malformed input: a scenario file (run through both `check` and `run`) or a command line.
enum Input {
    /// The bytes of a scenario file.
    Toml(&'static [u8]),
    /// A command line; `@walk` is a valid walker scenario, `@net` a valid network, `@out` an
    /// output directory, `@dir` an existing directory.
    Args(&'static [&'static str]),
}

struct Case {
    name: &'static str,
    input: Input,
    /// The exit code.
    code: i32,
    /// What the message must contain: the key (dotted path), the line, the flag, the value.
    needles: &'static [&'static str],
}

const fn toml(name: &'static str, text: &'static str, needles: &'static [&'static str]) -> Case {
    Case { name, input: Input::Toml(text.as_bytes()), code: 2, needles }
}

const fn args(name: &'static str, a: &'static [&'static str], code: i32, needles: &'static [&'static str]) -> Case {
    Case { name, input: Input::Args(a), code, needles }
}

const P: &str = "duration = 2.0\n[[oscillator]]\nname = \"a\"\n";

const CATALOGUE: &[Case] = &[
    // Syntax.
    toml("empty-value", "duration = \n", &["line 1"]),
    toml("unclosed-table", "duration = 2.0\n[[oscillator]\nname = \"a\"\n", &["line 2"]),
    toml("unclosed-string", "name = \"abc\nduration = 2.0\n", &["line 1"]),
    toml("duplicate-key", "duration = 2.0\nduration = 3.0\n[[oscillator]]\nname = \"a\"\n", &["line 2", "duplicate key `duration`"]),
    toml("duplicate-key-nested", "duration = 2.0\n[[oscillator]]\nname = \"a\"\nc = 1.0\nc = 2.0\n", &["line 5", "duplicate key `c`"]),
    Case { name: "invalid-utf8", input: Input::Toml(b"duration = 2.0\n# caf\xe9\n[[oscillator]]\nname = \"a\"\n"), code: 2, needles: &["line 2", "byte 20", "UTF-8"] },
    Case { name: "nul-bytes", input: Input::Toml(b"duration = 2.0\n\0\0\0\n"), code: 2, needles: &["line 2"] },
    // Unknown keys: the dotted path and the line.
    toml("unknown-top", "duration = 2.0\nspeed = 3\n[[oscillator]]\nname = \"a\"\n", &["`speed`", "line 2"]),
    toml("unknown-pg", "duration = 2.0\n[[oscillator]]\nname = \"a\"\nT3 = 1.0\n", &["`oscillator[0].T3`", "line 4"]),
    toml("unknown-joint", "duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\njoint = { M = 0.2, kk = 1 }\n", &["`oscillator[1].joint.kk`", "line 6"]),
    toml("unknown-walker", "duration = 2.0\n[walker]\nvelocity = 2.0\n", &["`walker.velocity`", "line 3"]),
    toml("unknown-walker-gait", "duration = 2.0\n[walker.gait]\nkf = 0.3\n", &["`walker.gait.kf`", "line 3"]),
    // Wrong types: the dotted path and the line.
    toml("type-string-for-float", "duration = 2.0\n[[oscillator]]\nname = \"a\"\nT1 = \"fast\"\n", &["`oscillator[0].T1`", "line 4", "expected f64"]),
    toml("type-int-for-bool", "duration = 2.0\n[[oscillator]]\nname = \"a\"\nfeedback = 1\n", &["`oscillator[0].feedback`", "line 4"]),
    toml("type-walker-c", "duration = 2.0\n[walker]\nc = \"high\"\n", &["`walker.c`", "line 3"]),
    toml("type-nested-table", "duration = 2.0\n[[oscillator]]\nname = \"a\"\njoint = { M = [1] }\n", &["`oscillator[0].joint.M`", "line 4"]),
    // serde reads a struct from an array too, field by field: the first field is named.
    toml("type-array-for-table", "duration = 2.0\nwalker = [1, 2]\n", &["`walker[0]`", "line 2"]),
    toml("datetime-for-float", "duration = 1979-05-27\n[[oscillator]]\nname = \"a\"\n", &["`duration`", "line 1", "date/time"]),
    toml("datetime-for-string", "name = 07:32:00\nduration = 2.0\n[[oscillator]]\nname = \"a\"\n", &["`name`", "line 1", "date/time"]),
    toml("target-integer", "duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[disturbance]]\ntarget = 5\nstart = 0.5\nend = 1.0\nvalue = 1.0\n", &["`disturbance[0].target`", "line 5", "a PG name"]),
    toml("target-table", "duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[schedule]]\nat = 1.0\ntarget = { a = 1 }\nset = { c = 1.5 }\n", &["`schedule[0].target`", "line 6", "a PG name"]),
    // Missing keys: the key, and the table's line (none for the top level, not "line 1").
    toml("missing-duration", "\n\n[[oscillator]]\nname = \"a\"\n", &["`duration`", "missing field"]),
    toml("missing-name", "duration = 2.0\n[[oscillator]]\nc = 1.0\n", &["`oscillator[0].name`", "line 2"]),
    toml("missing-w", "duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\n[[coupling]]\nfrom = \"a\"\nto = \"b\"\n", &["`coupling[0].w`", "line 6"]),
    // Values out of range.
    toml("negative-T1", "duration = 2.0\n[[oscillator]]\nname = \"a\"\nT1 = -0.05\n", &["`oscillator[0].T1`", "-0.05", "line 4"]),
    toml("nan", "duration = 2.0\n[[oscillator]]\nname = \"a\"\nc = nan\n", &["`oscillator[0].c`", "NaN", "line 4"]),
    toml("inf", "duration = 2.0\n[[oscillator]]\nname = \"a\"\njoint = { k = inf }\n", &["`oscillator[0].joint.k`", "inf", "line 4"]),
    toml("negative-duration", "duration = -1.0\n[[oscillator]]\nname = \"a\"\n", &["`duration`", "-1", "line 1"]),
    toml("integrator", "integrator = \"rk45\"\nduration = 2.0\n[[oscillator]]\nname = \"a\"\n", &["`integrator`", "rk45", "line 1"]),
    toml("walker-control", "duration = 2.0\n[walker]\ncontrol = \"cruise\"\n", &["`walker.control`", "cruise", "line 3"]),
    toml("terrain-slope", "duration = 2.0\n[walker]\n[terrain]\ncourse = [{ slope = 60.0, length = 2.0 }]\n", &["`terrain.course[0].slope`", "60"]),
    // References.
    toml("duplicate-name", "duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"a\"\n", &["`oscillator[1].name`", "line 5"]),
    toml("dangling-target", "duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[disturbance]]\ntarget = \"q\"\nstart = 0.5\nend = 1.0\nvalue = 1.0\n", &["`disturbance[0].target`", "q"]),
    toml("empty-file", "", &["`duration`", "missing field"]),
    // The command line.
    args("unknown-subcommand", &["fly"], 2, &["fly"]),
    args("run-without-out", &["run", "@net"], 2, &["--out"]),
    args("unknown-flag", &["run", "@net", "--out", "@out", "--speed", "2"], 2, &["--speed"]),
    args("fps", &["run", "@walk", "--out", "@out", "--bvh", "@out/w.bvh", "--fps", "25"], 2, &["--fps", "25"]),
    args("fps-not-a-number", &["run", "@walk", "--out", "@out", "--fps", "x"], 2, &["--fps"]),
    args("scale-zero", &["run", "@walk", "--out", "@out", "--glb", "@out/w.glb", "--scale", "0"], 2, &["--scale", "0"]),
    args("scale-nan", &["run", "@walk", "--out", "@out", "--scale", "NaN"], 2, &["--scale", "NaN"]),
    args("strobe-interval", &["run", "@walk", "--out", "@out", "--strobe-interval", "0"], 2, &["--strobe-interval"]),
    args("strobe-interval-huge", &["run", "@walk", "--out", "@out", "--strobe-interval", "1e9"], 2, &["--strobe-interval"]),
    args("bvh-for-network", &["run", "@net", "--out", "@out", "--bvh", "@out/n.bvh"], 2, &["--bvh", "walker"]),
    args("missing-scenario", &["check", "/nonexistent/s.toml"], 2, &["cannot read scenario", "/nonexistent/s.toml"]),
    args("scenario-is-a-directory", &["check", "@dir"], 2, &["directory"]),
    args("scenario-is-dev-zero", &["check", "/dev/zero"], 2, &["/dev/zero", "64 MiB"]),
    args("bench-walkers-nan", &["bench", "--walkers", "x"], 2, &["--walkers"]),
];

// The C ABI's malformed calls (NULL pointers, small buffers, invalid UTF-8, unknown names,
// out-of-range values) are a table of their own, `bindings/c/src/catalogue.rs` (43 cases),
// which calls the C library's functions in-process; this one is the binary's.

/// Runs one case and returns (exit code, stderr, whether `@out` was created).
fn run_case(case: &Case) -> (Option<i32>, String, bool) {
    let dir = scratch(case.name);
    let out = dir.join("out");
    let walk = dir.join("walk.toml");
    let net = dir.join("net.toml");
    std::fs::write(&walk, "duration = 1.0\n[walker]\n").unwrap();
    std::fs::write(&net, P).unwrap();
    let sub = |a: &str| -> String {
        a.replace("@walk", walk.to_str().unwrap()).replace("@net", net.to_str().unwrap()).replace("@out", out.to_str().unwrap()).replace("@dir", dir.to_str().unwrap())
    };
    let o = match &case.input {
        Input::Toml(bytes) => {
            let p = dir.join("s.toml");
            std::fs::write(&p, bytes).unwrap();
            let c = bin().arg("check").arg(&p).output().unwrap();
            let r = bin().arg("run").arg(&p).arg("--out").arg(&out).arg("--quiet").output().unwrap();
            assert_eq!(c.status.code(), r.status.code(), "{}: check and run disagree", case.name);
            assert_eq!(c.stderr, r.stderr, "{}: check and run give different messages", case.name);
            r
        }
        Input::Args(a) => bin().args(a.iter().map(|s| sub(s))).output().unwrap(),
    };
    (o.status.code(), String::from_utf8_lossy(&o.stderr).into_owned(), out.exists())
}

#[test]
fn catalogue_of_bad_inputs() {
    assert!(CATALOGUE.len() >= 40, "the catalogue has {} cases", CATALOGUE.len());
    let mut names = std::collections::BTreeSet::new();
    let mut failures = Vec::new();
    for case in CATALOGUE {
        assert!(names.insert(case.name), "two cases named {}", case.name);
        let (code, err, wrote) = run_case(case);
        let missing: Vec<_> = case.needles.iter().filter(|n| !err.contains(*n)).collect();
        if code != Some(case.code) || !missing.is_empty() || wrote || err.contains("panicked") {
            failures.push(format!("{}: exit {code:?} (want {}), missing {missing:?}, wrote output: {wrote}\n  {err}", case.name, case.code));
        }
    }
    assert!(failures.is_empty(), "{} of {} cases failed:\n{}", failures.len(), CATALOGUE.len(), failures.join("\n"));
}

fn check_bytes(name: &str, bytes: &[u8]) -> Output {
    let p = scratch(name).join("s.toml");
    std::fs::write(&p, bytes).unwrap();
    bin().arg("check").arg(&p).output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn invalid_utf8_names_line_and_byte() {
    let o = check_bytes("utf8", b"duration = 2.0\n\nname = \"ab\xff\"\n");
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    // Line 3 starts at byte 16; the 0xff is its 11th byte, at offset 26.
    assert!(e.contains("line 3: invalid UTF-8 at byte 26 (column 11") && e.contains("0xff"), "{e}");
    assert!(!e.contains("stream did not contain"), "{e}");
}

#[test]
fn toml_datetime_does_not_leak_the_private_name() {
    let o = check_bytes("datetime", b"duration = 2.0\n[[oscillator]]\nname = \"a\"\nc = 1979-05-27T07:32:00Z\n");
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(!e.contains("__toml_private") && !e.contains("invalid type: map"), "{e}");
    assert!(e.contains("line 4: `oscillator[0].c`: 1979-05-27T07:32:00Z is a TOML date/time; expected f64"), "{e}");
}

#[test]
fn bad_target_says_what_a_target_may_be() {
    let o = check_bytes("target", b"duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[disturbance]]\ntarget = 1.5\nstart = 0.5\nend = 1.0\nvalue = 1.0\n");
    let e = stderr(&o);
    assert!(!e.contains("untagged"), "{e}");
    assert!(e.contains("line 5: `disturbance[0].target`: invalid type: floating point `1.5`, expected a PG name"), "{e}");
    // A list with a non-string in it names the list.
    let o = check_bytes("target-list", b"duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[disturbance]]\ntarget = [\"a\", 3]\nstart = 0.5\nend = 1.0\nvalue = 1.0\n");
    assert!(stderr(&o).contains("`disturbance[0].target[1]`"), "{}", stderr(&o));
}

#[test]
fn type_and_unknown_field_errors_name_the_dotted_path() {
    let o = check_bytes("dotted-type", b"duration = 2.0\n[walker]\nc = true\n");
    assert!(stderr(&o).contains("line 3: `walker.c`: invalid type: boolean `true`, expected f64"), "{}", stderr(&o));
    let o = check_bytes("dotted-unknown", b"duration = 2.0\n[walker.pg.RH]\nbb = 0.4\n");
    assert!(stderr(&o).contains("line 3: `walker.pg.RH.bb`: unknown field `bb`"), "{}", stderr(&o));
    let o = check_bytes("dotted-array", b"duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\ninit = { x9 = 1 }\n");
    assert!(stderr(&o).contains("line 6: `oscillator[1].init.x9`: unknown field `x9`"), "{}", stderr(&o));
}

#[test]
fn duplicate_key_names_the_key() {
    let o = check_bytes("dup", b"duration = 2.0\n[walker]\nk = 5.0\nc = 1.0\nk = 6.0\n");
    let e = stderr(&o);
    assert!(e.contains("line 5: `k`: duplicate key `k`"), "{e}");
}

#[test]
fn missing_top_level_key_does_not_point_at_line_1() {
    let o = check_bytes("missing-top", b"# a comment\n\n[[oscillator]]\nname = \"a\"\n");
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(e.contains("`duration`: missing field `duration`") && !e.contains("line"), "{e}");
}

#[test]
fn input_too_big_is_refused_before_parsing() {
    // One byte over the cap: refused by size alone (the text would parse).
    let mut text = b"duration = 2.0\n[[oscillator]]\nname = \"a\"\n".to_vec();
    text.resize(cpgwalk::MAX_SCENARIO_BYTES + 1, b' ');
    let o = check_bytes("too-big", &text);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains(&format!("the scenario is {} bytes; at most {} bytes (64 MiB)", text.len(), cpgwalk::MAX_SCENARIO_BYTES)), "{}", stderr(&o));
    // At the cap it is read and parsed (in pieces): disturbances up to the cap, the last one
    // padded with spaces to exactly the cap.
    let mut text = b"duration = 2.0\n[[oscillator]]\nname = \"a\"\n".to_vec();
    let table = b"[[disturbance]]\ntarget = \"a\"\nstart = 0.5\nend = 0.6\nvalue = 0.1\n";
    while text.len() + table.len() < cpgwalk::MAX_SCENARIO_BYTES {
        text.extend_from_slice(table);
    }
    text.resize(cpgwalk::MAX_SCENARIO_BYTES, b' ');
    let o = check_bytes("at-cap", &text);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn dev_zero_and_endless_pipes_are_refused() {
    let o = bin().args(["check", "/dev/zero"]).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("more than 67108864 bytes"), "{}", stderr(&o));
    // An endless pipe on stdin: `check` stops reading at the cap and exits (does not hang).
    let mut child = bin().args(["check", "/dev/stdin"]).stdin(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || {
        use std::io::Write;
        let block = [b'#'; 65536];
        while stdin.write_all(&block).is_ok() {}
    });
    let o = child.wait_with_output().unwrap();
    writer.join().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("more than 67108864 bytes"), "{}", stderr(&o));
}

#[test]
fn a_scenario_from_a_finite_pipe_is_read() {
    let mut child = bin().args(["check", "/dev/stdin"]).stdin(Stdio::piped()).stdout(Stdio::piped()).spawn().unwrap();
    {
        use std::io::Write;
        child.stdin.take().unwrap().write_all(P.as_bytes()).unwrap();
    }
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains("OK"));
}

/// Issue 16 item 5: every phase of a run shows on a terminal, by name, not only the
/// simulation (`CPGWALK_PROGRESS_AFTER=0` shows the bar at once; `script` gives a terminal,
/// `TERM=xterm` its type, without which, as in a CI job, no bar is drawn).
#[test]
fn progress_names_every_phase_of_a_run() {
    let dir = scratch("phases");
    let p = dir.join("walk.toml");
    std::fs::write(&p, "duration = 20.0\n[walker]\n").unwrap();
    let out = dir.join("out");
    let cmd = format!(
        "{} run {} --out {} --quiet --png --gif {} --bvh {} --glb {}",
        env!("CARGO_BIN_EXE_cpgwalk"),
        p.display(),
        out.display(),
        out.join("w.gif").display(),
        out.join("w.bvh").display(),
        out.join("w.glb").display()
    );
    let o = Command::new("script").args(["-qec", &cmd, "/dev/null"]).env("CPGWALK_PROGRESS_AFTER", "0").env("TERM", "xterm").output().expect("script (util-linux) runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let tty = String::from_utf8_lossy(&o.stdout);
    // "writing files" is not required: here it lasts a few milliseconds, and the terminal is
    // redrawn at most 20 times a second, so it is shown only when it lasts.
    for phase in ["simulation", "strobe.svg", "trajectory.csv", "strobe.png", "BVH and glTF", "GIF frames", "GIF encoding"] {
        assert!(tty.contains(phase), "no {phase:?} on the terminal: {tty:?}");
    }
    assert!(tty.contains("frames"), "the GIF encoding bar counts frames: {tty:?}");
}
