//! The C ABI's part of the bad-input catalogue (issue 16; the scenario files and command lines
//! are in `crates/cpgwalk-cli/tests/catalogue.rs`, the Python values in
//! `bindings/python/tests/test_catalogue.py`). Each case is one malformed call: NULL pointers,
//! strings that are not UTF-8, unknown names, values out of range, buffers too small, indices
//! past the end. Each has the return code it must give and the words its message must contain
//! (the argument, key or value); after each, the handle must still be usable and unchanged.

use crate::*;
use std::ffi::{CStr, CString};
use std::os::raw::{c_char, c_int};
use std::ptr::{null, null_mut};

/// A walker on flat ground (the reference walk).
const WALK: &str = "duration = 5.0\n[walker]\n";
/// A two-PG network.
const NET: &str = "duration = 2.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\n[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = -1.0\nsymmetric = true\n";

/// One malformed call on a fresh handle of `scenario`: returns (code, message).
struct Case {
    name: &'static str,
    scenario: &'static str,
    call: fn(*mut CpgwalkSim, &mut [c_char]) -> c_int,
    code: c_int,
    needles: &'static [&'static str],
}

fn c(s: &str) -> CString {
    CString::new(s).unwrap()
}

macro_rules! case {
    ($name:literal, $scenario:expr, $code:expr, $needles:expr, |$sim:ident, $e:ident| $body:expr) => {
        Case { name: $name, scenario: $scenario, code: $code, needles: $needles, call: |$sim, $e| unsafe { $body } }
    };
}

/// A scenario text that is not UTF-8 (a name with bytes 0xff 0xfe).
const NOT_UTF8: &[u8] = b"duration = 1.0\nname = \"\xff\xfe\"\n\0";
/// A string argument that is not UTF-8 (a lone 0xc3).
const BAD: &CStr = c"\xc3";

const CASES: &[Case] = &[
    case!("new-null", WALK, CPGWALK_ERR_NULL, &["scenario_toml", "NULL"], |_s, e| new_code(null(), e)),
    case!("new-not-utf8", WALK, CPGWALK_ERR_UTF8, &["scenario_toml", "invalid UTF-8 at byte 23"], |_s, e| new_code(NOT_UTF8.as_ptr().cast(), e)),
    case!("new-bad-toml", WALK, CPGWALK_ERR_INVALID, &["line 1"], |_s, e| new_code(c("duration = = 1").as_ptr(), e)),
    case!("new-unknown-key", WALK, CPGWALK_ERR_INVALID, &["walker.speeed", "line 3"], |_s, e| new_code(c("duration = 1.0\n[walker]\nspeeed = 1.0\n").as_ptr(), e)),
    case!("new-out-of-range", WALK, CPGWALK_ERR_INVALID, &["duration", "-1"], |_s, e| new_code(c("duration = -1.0\n[walker]\n").as_ptr(), e)),
    case!("new-too-big", WALK, CPGWALK_ERR_INVALID, &["at most", "bytes"], |_s, e| new_code(c(&format!("duration = 1.0\n[walker]\n{}", " ".repeat(cpgwalk::MAX_SCENARIO_BYTES))).as_ptr(), e)),
    case!("step-null", WALK, CPGWALK_ERR_NULL, &[], |_s, _e| cpgwalk_sim_step(null_mut(), 1)),
    case!("reset-null", WALK, CPGWALK_ERR_NULL, &[], |_s, _e| cpgwalk_sim_reset(null_mut())),
    case!("set-null-sim", WALK, CPGWALK_ERR_NULL, &["sim", "NULL"], |_s, e| cpgwalk_sim_set(null_mut(), c("hips").as_ptr(), c("c").as_ptr(), 1.0, e.as_mut_ptr(), e.len())),
    case!("set-null-target", WALK, CPGWALK_ERR_NULL, &["target", "NULL"], |s, e| cpgwalk_sim_set(s, null(), c("c").as_ptr(), 1.0, e.as_mut_ptr(), e.len())),
    case!("set-null-param", WALK, CPGWALK_ERR_NULL, &["param", "NULL"], |s, e| cpgwalk_sim_set(s, c("hips").as_ptr(), null(), 1.0, e.as_mut_ptr(), e.len())),
    case!("set-param-not-utf8", WALK, CPGWALK_ERR_UTF8, &["param", "invalid UTF-8 at byte 0"], |s, e| cpgwalk_sim_set(s, c("hips").as_ptr(), BAD.as_ptr(), 1.0, e.as_mut_ptr(), e.len())),
    case!("set-target-not-utf8", WALK, CPGWALK_ERR_UTF8, &["target", "invalid UTF-8"], |s, e| cpgwalk_sim_set(s, BAD.as_ptr(), c("c").as_ptr(), 1.0, e.as_mut_ptr(), e.len())),
    case!("set-unknown-param", WALK, CPGWALK_ERR_INVALID, &["param", "\"q\"", "must be one of"], |s, e| cpgwalk_sim_set(s, c("hips").as_ptr(), c("q").as_ptr(), 1.0, e.as_mut_ptr(), e.len())),
    case!("set-unknown-target", WALK, CPGWALK_ERR_INVALID, &["nobody"], |s, e| cpgwalk_sim_set(s, c("nobody").as_ptr(), c("c").as_ptr(), 1.0, e.as_mut_ptr(), e.len())),
    case!("set-nan", WALK, CPGWALK_ERR_INVALID, &["LH.c", "NaN"], |s, e| cpgwalk_sim_set(s, c("hips").as_ptr(), c("c").as_ptr(), f64::NAN, e.as_mut_ptr(), e.len())),
    case!("set-infinite", NET, CPGWALK_ERR_INVALID, &["a.c", "inf"], |s, e| cpgwalk_sim_set(s, c("a").as_ptr(), c("c").as_ptr(), f64::INFINITY, e.as_mut_ptr(), e.len())),
    case!("set-out-of-range", NET, CPGWALK_ERR_INVALID, &["a.T1"], |s, e| cpgwalk_sim_set(s, c("a").as_ptr(), c("T1").as_ptr(), -1.0, e.as_mut_ptr(), e.len())),
    case!("get-group", WALK, CPGWALK_ERR_INVALID, &["one PG"], |s, e| cpgwalk_sim_get(s, c("hips").as_ptr(), c("c").as_ptr(), &mut 0.0, e.as_mut_ptr(), e.len())),
    case!("get-null-out", NET, CPGWALK_ERR_NULL, &["out", "NULL"], |s, e| cpgwalk_sim_get(s, c("a").as_ptr(), c("c").as_ptr(), null_mut(), e.as_mut_ptr(), e.len())),
    case!("push-unknown-target", WALK, CPGWALK_ERR_INVALID, &["nobody"], |s, e| cpgwalk_sim_push(s, c("nobody").as_ptr(), 1.0, 0.1, e.as_mut_ptr(), e.len())),
    case!("push-negative-duration", WALK, CPGWALK_ERR_INVALID, &["duration", "-1"], |s, e| cpgwalk_sim_push(s, c("LH").as_ptr(), 1.0, -1.0, e.as_mut_ptr(), e.len())),
    case!("push-nan-value", NET, CPGWALK_ERR_INVALID, &["value", "NaN"], |s, e| cpgwalk_sim_push(s, c("a").as_ptr(), f64::NAN, 0.1, e.as_mut_ptr(), e.len())),
    case!("terrain-null", WALK, CPGWALK_ERR_NULL, &["terrain_toml", "NULL"], |s, e| cpgwalk_sim_set_terrain(s, null(), e.as_mut_ptr(), e.len())),
    case!("terrain-slope", WALK, CPGWALK_ERR_INVALID, &["terrain.course[0].slope", "99"], |s, e| cpgwalk_sim_set_terrain(s, c("[terrain]\ncourse = [{ slope = 99.0, length = 1.0 }]").as_ptr(), e.as_mut_ptr(), e.len())),
    case!("terrain-bad-toml", WALK, CPGWALK_ERR_INVALID, &["line"], |s, e| cpgwalk_sim_set_terrain(s, c("[terrain\n").as_ptr(), e.as_mut_ptr(), e.len())),
    case!("terrain-for-network", NET, CPGWALK_ERR_INVALID, &["walker"], |s, e| cpgwalk_sim_set_terrain(s, c("[terrain]\ncourse = [{ flat = 1.0 }]").as_ptr(), e.as_mut_ptr(), e.len())),
    case!("control-unknown", WALK, CPGWALK_ERR_INVALID, &["control", "fast"], |s, e| cpgwalk_sim_set_control(s, c("fast").as_ptr(), e.as_mut_ptr(), e.len())),
    case!("control-not-utf8", WALK, CPGWALK_ERR_UTF8, &["control"], |s, e| cpgwalk_sim_set_control(s, BAD.as_ptr(), e.as_mut_ptr(), e.len())),
    case!("control-for-network", NET, CPGWALK_ERR_INVALID, &["control"], |s, e| cpgwalk_sim_set_control(s, c("auto").as_ptr(), e.as_mut_ptr(), e.len())),
    case!("gait-unknown-key", WALK, CPGWALK_ERR_INVALID, &["walker.gait.no_such_rule"], |s, e| cpgwalk_sim_set_gait(s, c("no_such_rule").as_ptr(), 1.0, e.as_mut_ptr(), e.len())),
    case!("gait-nan", WALK, CPGWALK_ERR_INVALID, &["walker.gait.k_f", "NaN"], |s, e| cpgwalk_sim_set_gait(s, c("k_f").as_ptr(), f64::NAN, e.as_mut_ptr(), e.len())),
    case!("gait-stats-null-out", WALK, CPGWALK_ERR_NULL, &[], |s, _e| cpgwalk_sim_gait_stats(s, null_mut())),
    case!("row-small-buffer", WALK, CPGWALK_ERR_BUFFER, &["out", "buffer of 4 values", "at least"], |s, e| last(s, e, cpgwalk_sim_row(s, [0.0; 4].as_mut_ptr(), 4))),
    case!("row-null-out", WALK, CPGWALK_ERR_NULL, &["out", "NULL"], |s, e| last(s, e, cpgwalk_sim_row(s, null_mut(), 100))),
    case!("pose-small-buffer", WALK, CPGWALK_ERR_BUFFER, &["buffer of 4 values"], |s, e| last(s, e, cpgwalk_sim_pose(s, [0.0; 3].as_mut_ptr(), [0.0; 4].as_mut_ptr(), 4))),
    case!("pose-of-network", NET, CPGWALK_ERR_INVALID, &["network"], |s, e| last(s, e, cpgwalk_sim_pose(s, [0.0; 3].as_mut_ptr(), [0.0; 64].as_mut_ptr(), 64))),
    case!("positions-small-buffer", WALK, CPGWALK_ERR_BUFFER, &["buffer of 3 values"], |s, e| last(s, e, cpgwalk_sim_joint_positions(s, [0.0; 3].as_mut_ptr(), 3))),
    case!("joint-offset-range", WALK, CPGWALK_ERR_RANGE, &["99", "must be less than"], |s, e| last(s, e, cpgwalk_sim_joint_offset(s, 99, [0.0; 3].as_mut_ptr()))),
    case!("joint-name-range", WALK, -1, &[], |s, _e| if cpgwalk_sim_joint_name(s, 999).is_null() { -1 } else { 0 }),
    case!("column-name-range", WALK, -1, &[], |s, _e| if cpgwalk_sim_column_name(s, 100_000).is_null() { -1 } else { 0 }),
    case!("column-index-unknown", WALK, -1, &[], |s, _e| cpgwalk_sim_column_index(s, c("no such column").as_ptr()) as c_int),
    case!("column-index-not-utf8", WALK, -1, &[], |s, _e| cpgwalk_sim_column_index(s, BAD.as_ptr()) as c_int),
];

/// `cpgwalk_sim_new`'s result as a code: 0 for a handle (then freed), `CPGWALK_ERR_*` from
/// the message's kind otherwise.
unsafe fn new_code(toml: *const c_char, e: &mut [c_char]) -> c_int {
    let s = unsafe { cpgwalk_sim_new(toml, e.as_mut_ptr(), e.len()) };
    if !s.is_null() {
        unsafe { cpgwalk_sim_free(s) };
        return CPGWALK_OK;
    }
    let m = msg(e);
    if m.contains("NULL pointer") {
        CPGWALK_ERR_NULL
    } else if m.contains("must be a NUL-terminated UTF-8 string") {
        CPGWALK_ERR_UTF8
    } else {
        CPGWALK_ERR_INVALID
    }
}

/// A call without an `err` argument: its code, and the handle's last error copied into `e`.
unsafe fn last(s: *mut CpgwalkSim, e: &mut [c_char], code: c_int) -> c_int {
    let p = unsafe { cpgwalk_sim_last_error(s) };
    if !p.is_null() {
        let bytes = unsafe { CStr::from_ptr(p) }.to_bytes();
        let n = bytes.len().min(e.len() - 1);
        for (d, &b) in e.iter_mut().zip(&bytes[..n]) {
            *d = b as c_char;
        }
        e[n] = 0;
    }
    code
}

fn msg(e: &[c_char]) -> String {
    unsafe { CStr::from_ptr(e.as_ptr()) }.to_string_lossy().into_owned()
}

/// The handle's row after `steps` steps, as bits.
fn row_after(sim: *mut CpgwalkSim, steps: u32) -> Vec<u64> {
    unsafe {
        assert_eq!(cpgwalk_sim_step(sim, steps), CPGWALK_OK);
        let w = cpgwalk_sim_columns(sim);
        let mut row = vec![0.0; w];
        assert_eq!(cpgwalk_sim_row(sim, row.as_mut_ptr(), w), CPGWALK_OK);
        row.iter().map(|v| v.to_bits()).collect()
    }
}

#[test]
fn c_abi_catalogue_of_bad_calls() {
    assert!(CASES.len() >= 40, "{} cases", CASES.len());
    let mut names = std::collections::BTreeSet::new();
    let mut failures = Vec::new();
    for case in CASES {
        assert!(names.insert(case.name), "two cases named {}", case.name);
        let toml = c(case.scenario);
        let sim = unsafe { cpgwalk_sim_new(toml.as_ptr(), null_mut(), 0) };
        assert!(!sim.is_null(), "{}", case.name);
        let mut e = [0 as c_char; 512];
        let code = (case.call)(sim, &mut e);
        let m = msg(&e);
        let missing: Vec<_> = case.needles.iter().filter(|n| !m.contains(*n)).collect();
        if code != case.code || !missing.is_empty() || m.contains("internal error") {
            failures.push(format!("{}: code {code} (want {}), missing {missing:?}: {m}", case.name, case.code));
        }
        // The bad call changed nothing: the handle steps on exactly as a fresh one.
        let fresh = unsafe { cpgwalk_sim_new(toml.as_ptr(), null_mut(), 0) };
        if row_after(sim, 200) != row_after(fresh, 200) {
            failures.push(format!("{}: the handle changed after the bad call", case.name));
        }
        unsafe {
            cpgwalk_sim_free(sim);
            cpgwalk_sim_free(fresh);
        }
    }
    assert!(failures.is_empty(), "{} of {} cases failed:\n{}", failures.len(), CASES.len(), failures.join("\n"));
}
