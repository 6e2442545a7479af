//! The exports, called natively: the C ABI's handles (shared with bindings/c) with the
//! module's extras on them, strings in and out, buffers, errors, crowd.

use cpgwalk_wasm::*;
use std::ffi::{CStr, CString};
use std::os::raw::c_char;

const FLAT: &str = "duration = 12.0\n[walker]\nc = 1.0\nk = 5.0\nb = 1.0\n";

/// A string in linear memory (natively: the heap), freed on drop.
struct S(*mut u8, usize);
impl S {
    fn new(s: &str) -> S {
        let p = cw_alloc(s.len());
        unsafe { std::ptr::copy_nonoverlapping(s.as_ptr(), p, s.len()) };
        S(p, s.len())
    }
}
impl Drop for S {
    fn drop(&mut self) {
        unsafe { cw_free(self.0, self.1) }
    }
}

fn out(len: usize) -> String {
    assert_eq!(len, cw_out_len());
    String::from_utf8(unsafe { std::slice::from_raw_parts(cw_out_ptr(), len) }.to_vec()).unwrap()
}

fn c(s: &str) -> CString {
    CString::new(s).unwrap()
}

/// A simulation through the C ABI, keeping its session's rows as the viewer does; panics with
/// the message on error.
fn new(text: &str) -> *mut CpgwalkSim {
    let mut err = [0 as c_char; 512];
    let h = unsafe { cpgwalk_sim_new(c(text).as_ptr(), err.as_mut_ptr(), err.len()) };
    assert!(!h.is_null(), "{}", unsafe { CStr::from_ptr(err.as_ptr()) }.to_string_lossy());
    unsafe { cw_sim_record(h) };
    h
}

/// The message of the last failed C ABI call on `h`.
fn last_error(h: *mut CpgwalkSim) -> String {
    unsafe { CStr::from_ptr(cpgwalk_sim_last_error(h)) }.to_str().unwrap().to_string()
}

fn row(h: *mut CpgwalkSim) -> Vec<f64> {
    let mut r = vec![0.0; unsafe { cpgwalk_sim_columns(h) }];
    assert_eq!(unsafe { cpgwalk_sim_row(h, r.as_mut_ptr(), r.len()) }, CPGWALK_OK);
    r
}

fn step(h: *mut CpgwalkSim, n: u32) -> i32 {
    unsafe { cpgwalk_sim_step(h, n) }
}

fn set(h: *mut CpgwalkSim, target: &str, param: &str, v: f64) -> i32 {
    unsafe { cpgwalk_sim_set(h, c(target).as_ptr(), c(param).as_ptr(), v, std::ptr::null_mut(), 0) }
}

fn set_gait(h: *mut CpgwalkSim, key: &str, v: f64) -> i32 {
    unsafe { cpgwalk_sim_set_gait(h, c(key).as_ptr(), v, std::ptr::null_mut(), 0) }
}

#[test]
fn a_walker_through_the_exports_equals_the_library() {
    let h = new(FLAT);
    unsafe {
        assert_eq!(cpgwalk_sim_is_walker(h), 1);
        let mut sim = cpgwalk::Sim::from_toml(FLAT).unwrap();
        let cols: Vec<String> = (0..cpgwalk_sim_columns(h)).map(|i| CStr::from_ptr(cpgwalk_sim_column_name(h, i)).to_str().unwrap().to_string()).collect();
        assert_eq!(cols, sim.columns());
        let layout: serde_json::Value = serde_json::from_str(&out(cw_sim_layout(h))).unwrap();
        assert_eq!(layout["columns"].as_array().unwrap().len(), cols.len());
        assert_eq!(cpgwalk_sim_dt(h), 0.001);
        assert_eq!(cpgwalk_sim_sample_every(h), 5);
        assert_eq!(step(h, 1500), CPGWALK_OK);
        sim.step(1500);
        assert_eq!(set(h, "hips", "c", 1.3), CPGWALK_OK);
        sim.set("hips", "c", 1.3).unwrap();
        assert_eq!(cpgwalk_sim_push(h, c("*").as_ptr(), 0.5, 0.2, std::ptr::null_mut(), 0), CPGWALK_OK);
        sim.push("*", 0.5, 0.2).unwrap();
        step(h, 2500);
        sim.step(2500);
        let mut want = Vec::new();
        sim.row(&mut want);
        assert_eq!(row(h), want);
        assert_eq!(cpgwalk_sim_steps_taken(h), 4000);
        assert_eq!(cpgwalk_sim_time(h), sim.t());
        let mut v = 0.0;
        assert_eq!(cpgwalk_sim_get(h, c("LH").as_ptr(), c("c").as_ptr(), &mut v, std::ptr::null_mut(), 0), CPGWALK_OK);
        assert_eq!(v, 1.3);
        let mut st = CpgwalkGaitStats::default();
        assert_eq!(cpgwalk_sim_gait_stats(h, &mut st), CPGWALK_OK);
        let g = sim.gait_stats();
        assert_eq!((st.steps, st.step_length, st.cadence, st.speed), (g.steps, g.step_length, g.cadence, g.speed));
        assert!(cw_sim_head_radius(h) > 0.05);
        let ph = cw_sim_phase(h);
        assert!((ph - 180.0).abs() < 3.0, "legs in anti-phase: {ph}");
        assert_eq!(cw_sim_terrain(h, 0), 1);
        cpgwalk_sim_reset(h);
        assert_eq!(cpgwalk_sim_time(h), 0.0);
        cpgwalk_sim_free(h);
        assert_eq!(cpgwalk_sim_step(std::ptr::null_mut(), 1), CPGWALK_ERR_NULL, "NULL is refused");
        assert!(cw_sim_phase(std::ptr::null_mut()).is_nan());
    }
}

#[test]
fn errors_come_back_as_readable_strings() {
    let mut err = [0 as c_char; 512];
    assert!(unsafe { cpgwalk_sim_new(c("duration = 1.0\n[walker]\nc = 99.0\n").as_ptr(), err.as_mut_ptr(), err.len()) }.is_null());
    let e = unsafe { CStr::from_ptr(err.as_ptr()) }.to_str().unwrap();
    assert!(e.contains("walker.c") && e.contains("line 3"), "{e}");
    let h = new(FLAT);
    assert_eq!(set(h, "LX", "c", 1.0), CPGWALK_ERR_INVALID);
    let e = last_error(h);
    assert!(e.contains("LX") && e.contains("LH"), "{e}");
    assert_eq!(set_gait(h, "k_f", 7.0), CPGWALK_ERR_INVALID);
    assert!(last_error(h).contains("walker.gait.k_f"));
    unsafe {
        assert_eq!(cpgwalk_sim_set_control(h, c("auto").as_ptr(), std::ptr::null_mut(), 0), CPGWALK_OK);
        assert_eq!(cpgwalk_sim_is_auto(h), 1);
        let tt = c("[terrain]\ncourse = [ { slope = 45.0, length = 1.0 } ]\n");
        assert_eq!(cpgwalk_sim_set_terrain(h, tt.as_ptr(), std::ptr::null_mut(), 0), CPGWALK_ERR_INVALID);
        assert!(last_error(h).contains("terrain.course[0].slope"));
        assert_eq!(cw_sim_fault(h), 0);
        cpgwalk_sim_free(h);
    }
}

#[test]
fn terrain_outline_and_gait_values() {
    let h = new(FLAT);
    unsafe {
        let tt = c("[terrain]\ncourse = [ { flat = 2.0 }, { stairs = 2, rise = 0.15, run = 0.3 } ]\n");
        assert_eq!(cpgwalk_sim_set_terrain(h, tt.as_ptr(), std::ptr::null_mut(), 0), CPGWALK_OK);
        let n = cw_sim_terrain(h, 1);
        let pts = std::slice::from_raw_parts(cw_points_ptr(), 2 * n).to_vec();
        assert_eq!(n, 6, "{pts:?}");
        assert_eq!(&pts[..4], &[0.0, 0.0, 2.0, 0.0]);
        assert!((pts[5] - 0.15).abs() < 1e-12);
        let gait = |key: &str| {
            let mut v = f64::NAN;
            (cpgwalk_sim_gait(h, c(key).as_ptr(), &mut v, std::ptr::null_mut(), 0), v)
        };
        assert_eq!(gait("k_f"), (CPGWALK_OK, 0.35), "a rule the scenario leaves out reads as the model's default");
        assert_eq!(set_gait(h, "k_f", 0.5), CPGWALK_OK);
        assert_eq!(gait("k_f"), (CPGWALK_OK, 0.5));
        assert_eq!(gait("k_q").0, CPGWALK_ERR_INVALID);
        assert!(last_error(h).contains("walker.gait.k_q"));
        cpgwalk_sim_free(h);
    }
}

#[test]
fn saved_session_replays_the_session() {
    // Live: 2 s, set c, push the hips, 1 s more. Saved by the core: the spec with duration 3, a
    // schedule entry and a disturbance; its run ends where the live walk is.
    let h = new(FLAT);
    step(h, 2000);
    assert_eq!(set(h, "*", "c", 1.4), CPGWALK_OK);
    assert_eq!(unsafe { cpgwalk_sim_push(h, c("hips").as_ptr(), 0.3, 0.2, std::ptr::null_mut(), 0) }, CPGWALK_OK);
    step(h, 1000);
    let toml = out(unsafe { cw_sim_session_toml(h) });
    assert!(toml.contains("duration = 3.0") && toml.contains("\n[[schedule]]\n") && toml.contains("\n[[disturbance]]\n"), "{toml}");
    assert_eq!(unsafe { cw_sim_session_exact(h) }, 1);
    let h2 = new(&toml);
    step(h2, 3000);
    assert_eq!(row(h), row(h2));
    // Save CSV: the session's rows, written as `cpgwalk run` writes the saved scenario's.
    let csv = out(unsafe { cw_sim_csv(h) });
    let (_, compiled) = cpgwalk::compile_scenario_toml(&toml).unwrap();
    let run = compiled.run(|_, _| {}).unwrap();
    let want = cpgwalk_export::csv::trajectory(&run.layout, &run.data);
    let diff = csv.lines().zip(want.lines()).position(|(a, b)| a != b);
    let cols = |i: usize| -> Vec<String> {
        let (a, b) = (csv.lines().nth(i).unwrap(), want.lines().nth(i).unwrap());
        a.split(',').zip(b.split(',')).enumerate().filter(|(_, (x, y))| x != y).map(|(j, (x, y))| format!("{}: {x} vs {y}", run.layout.columns[j].name)).collect()
    };
    assert_eq!(diff, None, "first differing line {diff:?}: {:?}", diff.map(cols));
    assert_eq!(csv.len(), want.len());
    assert_eq!(csv.lines().count(), 1 + 601, "header and 3 s at 200 Hz");
    assert_eq!(unsafe { cw_sim_csv_truncated(h) }, 0);
    // A reset starts the session again.
    unsafe { cpgwalk_sim_reset(h) };
    assert_eq!(out(unsafe { cw_sim_csv(h) }).lines().count(), 2);
    let reset = out(unsafe { cw_sim_session_toml(h) });
    assert!(!reset.contains("\n[[schedule]]\n") && reset.contains("duration = 0.0"), "{reset}");
    // A schedule change after the session's end is dropped (it never acted); a mid-walk gait
    // change makes the save inexact and says so.
    let h3 = new("duration = 12.0\n[walker]\n[[schedule]]\nat = 6.0\ntarget = \"*\"\nset = { c = 1.2 }\n");
    step(h3, 4000);
    assert_eq!(set_gait(h3, "k_f", 0.4), CPGWALK_OK);
    let text = out(unsafe { cw_sim_session_toml(h3) });
    assert!(!text.contains("\n[[schedule]]\n") && text.contains("duration = 4.0"), "{text}");
    assert!(text.contains("# Not exact: walker.gait.k_f at t = 4.0 s"), "{text}");
    assert_eq!(unsafe { cw_sim_session_exact(h3) }, 0);
    unsafe {
        cpgwalk_sim_free(h);
        cpgwalk_sim_free(h2);
        cpgwalk_sim_free(h3);
    }
}

/// Without `cw_sim_record` a handle keeps no rows (the C ABI's default: stepping never
/// allocates), and its rows are those of a recording handle all the same.
#[test]
fn rows_are_kept_only_when_recording() {
    let mut err = [0 as c_char; 256];
    let plain = unsafe { cpgwalk_sim_new(c(FLAT).as_ptr(), err.as_mut_ptr(), err.len()) };
    let rec = new(FLAT);
    for h in [plain, rec] {
        step(h, 1234);
    }
    assert_eq!(row(plain), row(rec));
    assert_eq!(out(unsafe { cw_sim_csv(plain) }).lines().count(), 1, "the header alone");
    assert_eq!(out(unsafe { cw_sim_csv(rec) }).lines().count(), 1 + 1 + 1234 / 5);
    unsafe {
        cpgwalk_sim_free(plain);
        cpgwalk_sim_free(rec);
    }
}

#[test]
fn crowd_steps_every_walker_like_a_lone_sim() {
    let s = S::new(FLAT);
    let h = unsafe { cw_crowd_new(s.0, s.1, 9, 0.8, 1.6, 4.0, 7.0) };
    assert!(h > 0, "{}", out(cw_out_len()));
    assert_eq!(cw_crowd_len(h), 9);
    assert_eq!(cw_crowd_step(h, 2000), 0);
    let layout = cpgwalk::Layout::walker();
    let pose_len = cw_pose_len() as usize;
    assert_eq!(pose_len, layout.pose.len());
    let at = |name: &str| layout.pose.iter().position(|n| n == name).unwrap();
    let col = |name: &str| layout.index(name).unwrap();
    let poses = unsafe { std::slice::from_raw_parts(cw_crowd_poses(h), 9 * pose_len) };
    let hips = unsafe { std::slice::from_raw_parts(cw_crowd_hips(h), 9) };
    for i in [0usize, 4, 8] {
        let mut sim = cpgwalk::Sim::from_toml(FLAT).unwrap();
        let (c, k) = crowd_values(i, 9, (0.8, 1.6), (4.0, 7.0));
        sim.set("*", "c", c).unwrap();
        sim.set("*", "k", k).unwrap();
        sim.step(2000);
        let mut r = Vec::new();
        sim.row(&mut r);
        assert_eq!(hips[i], r[col("hip_x")]);
        for name in &layout.pose {
            assert_eq!(poses[i * pose_len + at(name)], r[col(name)] as f32, "{name}");
        }
    }
    assert_eq!(crowd_values(0, 9, (0.8, 1.6), (4.0, 7.0)), (0.8, 4.0));
    assert_eq!(crowd_values(8, 9, (0.8, 1.6), (4.0, 7.0)).0, 1.6);
    // A part of the same crowd: walkers 4..9, the same values and the same walk.
    let part = unsafe { cw_crowd_new_part(s.0, s.1, 9, 4, 5, 0.8, 1.6, 4.0, 7.0) };
    assert!(part > 0, "{}", out(cw_out_len()));
    assert_eq!(cw_crowd_len(part), 5);
    cw_crowd_step(part, 2000);
    let part_hips = unsafe { std::slice::from_raw_parts(cw_crowd_hips(part), 5) };
    assert_eq!(part_hips, &hips[4..9]);
    assert_eq!(
        unsafe { cw_crowd_new_part(s.0, s.1, 9, 5, 5, 0.8, 1.6, 4.0, 7.0) },
        0
    );
    assert!(out(cw_out_len()).contains("part"));
    cw_crowd_free(part);
    cw_crowd_free(h);
    assert_eq!(unsafe { cw_crowd_new(s.0, s.1, 0, 1.0, 1.0, 5.0, 5.0) }, 0);
    assert!(out(cw_out_len()).contains("1 to 10000"));
}

fn bytes(len: usize) -> Vec<u8> {
    assert_eq!(len, cw_out_len());
    unsafe { std::slice::from_raw_parts(cw_out_ptr(), len) }.to_vec()
}

#[test]
fn export_writes_bvh_and_glb_of_a_walker_or_says_why_not() {
    // 2 s at 30 fps: 61 frames.
    let s = S::new("duration = 2.0\n[walker]\nc = 1.0\nk = 5.0\nb = 1.0\n");
    assert_eq!(
        unsafe { cw_export_bvh(s.0, s.1, 30, 0) },
        0,
        "{}",
        out(cw_out_len())
    );
    let bvh = String::from_utf8(bytes(cw_out_len())).unwrap();
    assert!(bvh.starts_with("HIERARCHY\nROOT Root"), "{}", &bvh[..40]);
    assert!(bvh.contains("MOTION\nFrames: 61\nFrame Time: 0.03333333\n"));
    // In place: the root's x stays 0 in every frame (first channel of each motion line).
    assert_eq!(unsafe { cw_export_bvh(s.0, s.1, 60, 1) }, 0);
    let still = String::from_utf8(bytes(cw_out_len())).unwrap();
    assert!(still.contains("Frames: 121\n"));
    let motion = still.split("Frame Time: 0.01666667\n").nth(1).unwrap();
    let xs: Vec<f64> = motion
        .lines()
        .map(|l| l.split(' ').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(xs.len(), 121);
    assert!(xs.iter().all(|&x| x.abs() < 1e-9), "{:?}", &xs[..5]);
    assert_eq!(unsafe { cw_export_glb(s.0, s.1, 30, 0) }, 0);
    let glb = bytes(cw_out_len());
    assert_eq!(&glb[..4], b"glTF");
    assert_eq!(
        u32::from_le_bytes(glb[8..12].try_into().unwrap()) as usize,
        glb.len()
    );

    let net = S::new(include_str!("../../../scenarios/networks/biped4.toml"));
    assert_eq!(unsafe { cw_export_glb(net.0, net.1, 30, 0) }, 1);
    assert!(
        out(cw_out_len()).contains("need a walker scenario"),
        "{}",
        out(cw_out_len())
    );
    assert_eq!(unsafe { cw_export_bvh(s.0, s.1, 25, 0) }, 1);
    assert_eq!(out(cw_out_len()), "fps = 25: must be 24, 30, 60 or 120");
    let bad = S::new("duration = 1.0\n[walker]\nc = 99.0\n");
    assert_eq!(unsafe { cw_export_bvh(bad.0, bad.1, 30, 0) }, 1);
    assert!(
        out(cw_out_len()).contains("line 3"),
        "{}",
        out(cw_out_len())
    );
}

#[test]
fn styles_through_the_exports() {
    let info: serde_json::Value = serde_json::from_str(&out(cw_style_info())).unwrap();
    let names: Vec<&str> = info["presets"].as_array().unwrap().iter().map(|p| p["name"].as_str().unwrap()).collect();
    let core: Vec<&str> = cpgwalk::style::PRESETS.iter().map(|p| p.0).collect();
    assert_eq!(names, core);
    assert_eq!(info["knobs"].as_array().unwrap().len(), cpgwalk::style::KNOBS.len());
    assert_eq!(info["knobs"][0]["name"], "stride");
    assert_eq!(info["knobs"][0]["min"], 0.4);
    let h = new("duration = 12.0\n[walker]\n");
    step(h, 1000);
    let blend = |t: &str| unsafe { cpgwalk_sim_blend_style(h, c(t).as_ptr(), 1.0, std::ptr::null_mut(), 0) };
    assert_eq!(blend("style = \"tired\"\nspeed = 1.0"), CPGWALK_OK);
    assert_eq!(blend("style = \"jog\""), CPGWALK_ERR_INVALID);
    let e = last_error(h);
    assert!(e.contains("style") && e.contains("jog"), "{e}");
    step(h, 10); // the session holds what acted within it
    let toml = out(unsafe { cw_sim_session_toml(h) });
    assert!(toml.contains("style = \"tired\"") && toml.contains("ramp = 1.0"), "{toml}");
    let h2 = new("duration = 12.0\n[walker]\n");
    assert_eq!(unsafe { cpgwalk_sim_start_style(h2, c("style = \"march\"").as_ptr(), std::ptr::null_mut(), 0) }, CPGWALK_OK);
    assert!(out(unsafe { cw_sim_session_toml(h2) }).contains("style = \"march\""));
    unsafe {
        cpgwalk_sim_free(h);
        cpgwalk_sim_free(h2);
    }
}
