//! The C ABI called from Rust: rows bit-identical to the run `cpgwalk run` writes (also from
//! two threads at once), errors as codes and messages, NULL and invalid UTF-8 rejected, the
//! pose's forward kinematics against the row's joint points.

use crate::*;
use std::ffi::{CStr, CString};
use std::os::raw::c_char;
use std::ptr::{null, null_mut};

fn scenario(rel: &str) -> String {
    std::fs::read_to_string(format!("{}/../../scenarios/{rel}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn new(toml: &str) -> *mut CpgwalkSim {
    let t = CString::new(toml).unwrap();
    let mut err = [0 as c_char; 512];
    let s = unsafe { cpgwalk_sim_new(t.as_ptr(), err.as_mut_ptr(), err.len()) };
    assert!(!s.is_null(), "{}", unsafe { CStr::from_ptr(err.as_ptr()) }.to_string_lossy());
    s
}

fn s(p: *const c_char) -> String {
    assert!(!p.is_null());
    unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string()
}

/// The rows the C ABI gives at the steps `cpgwalk run` samples, row-major.
fn rows_through_abi(toml: &str) -> Vec<f64> {
    let sim = new(toml);
    unsafe {
        let (n, every, w) = (cpgwalk_sim_total_steps(sim), cpgwalk_sim_sample_every(sim), cpgwalk_sim_columns(sim));
        let mut row = vec![0.0; w];
        let mut data = Vec::new();
        for k in 0..=n {
            if k > 0 {
                assert_eq!(cpgwalk_sim_step(sim, 1), CPGWALK_OK);
            }
            if k % every == 0 {
                assert_eq!(cpgwalk_sim_row(sim, row.as_mut_ptr(), w), CPGWALK_OK);
                data.extend_from_slice(&row);
            }
        }
        cpgwalk_sim_free(sim);
        data
    }
}

/// What `cpgwalk run` writes to trajectory.csv: its columns and rows.
fn rows_of_run(toml: &str) -> (Vec<String>, Vec<f64>) {
    match cpgwalk::compile_scenario_toml(toml).unwrap().1 {
        cpgwalk::Compiled::Walker(m) => {
            let r = cpgwalk::walker_run::run_walker(&m, |_, _| {}).unwrap();
            (r.columns, r.data)
        }
        cpgwalk::Compiled::Network(m) => {
            let r = cpgwalk::run(&m, |_, _| {}).unwrap();
            (r.columns, r.data)
        }
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn rows_equal_the_run_bit_for_bit_for_a_walker_on_terrain_and_a_network() {
    for rel in ["terrain/mixed_course.toml", "networks/quadruped_walk.toml"] {
        let toml = scenario(rel);
        let (cols, want) = rows_of_run(&toml);
        let sim = new(&toml);
        let names: Vec<String> = (0..unsafe { cpgwalk_sim_columns(sim) }).map(|i| s(unsafe { cpgwalk_sim_column_name(sim, i) })).collect();
        assert_eq!(names, cols, "{rel}");
        assert!(unsafe { cpgwalk_sim_column_name(sim, cols.len()) }.is_null());
        for (i, c) in cols.iter().enumerate() {
            assert_eq!(unsafe { cpgwalk_sim_column_index(sim, CString::new(c.as_str()).unwrap().as_ptr()) }, i as isize);
        }
        assert_eq!(unsafe { cpgwalk_sim_column_index(sim, c"no such column".as_ptr()) }, -1);
        assert_eq!(unsafe { cpgwalk_sim_column_index(sim, null()) }, -1);
        assert_eq!(unsafe { cpgwalk_sim_column_index(null(), c"t".as_ptr()) }, -1);
        unsafe { cpgwalk_sim_free(sim) };
        let got = rows_through_abi(&toml);
        assert_eq!(got.len(), want.len(), "{rel}");
        assert!(bits(&got) == bits(&want), "{rel}: rows differ");
    }
}

#[test]
fn two_threads_at_once_give_the_same_bits() {
    let toml = scenario("terrain/stairs_up.toml");
    let want = bits(&rows_of_run(&toml).1);
    let got: Vec<Vec<u64>> = std::thread::scope(|sc| {
        let h: Vec<_> = (0..2).map(|_| sc.spawn(|| bits(&rows_through_abi(&toml)))).collect();
        h.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for g in got {
        assert!(g == want);
    }
}

#[test]
fn a_handle_moves_to_another_thread() {
    let toml = scenario("paper/fig08_flat_arms.toml");
    let sim = new(&toml) as usize;
    let t = std::thread::spawn(move || unsafe { cpgwalk_sim_step(sim as *mut CpgwalkSim, 100) }).join().unwrap();
    assert_eq!(t, CPGWALK_OK);
    unsafe {
        assert_eq!(cpgwalk_sim_steps_taken(sim as *const CpgwalkSim), 100);
        cpgwalk_sim_free(sim as *mut CpgwalkSim);
    }
}

fn err_text(e: &[c_char]) -> String {
    unsafe { CStr::from_ptr(e.as_ptr()) }.to_string_lossy().into_owned()
}

#[test]
fn bad_scenarios_come_back_as_null_with_the_key_in_the_message() {
    let mut e = [0 as c_char; 256];
    unsafe {
        assert!(cpgwalk_sim_new(null(), e.as_mut_ptr(), e.len()).is_null());
        assert_eq!(err_text(&e), "scenario_toml: NULL pointer: must point to valid data");
        let bad = b"duration = 1.0\nname = \"\xff\xfe\"\n\0";
        assert!(cpgwalk_sim_new(bad.as_ptr().cast(), e.as_mut_ptr(), e.len()).is_null());
        assert_eq!(err_text(&e), "scenario_toml: invalid UTF-8 at byte 23: must be a NUL-terminated UTF-8 string");
        let t = CString::new("duration = -1.0\n[[oscillator]]\nname = \"a\"\n").unwrap();
        assert!(cpgwalk_sim_new(t.as_ptr(), e.as_mut_ptr(), e.len()).is_null());
        assert!(err_text(&e).contains("duration"), "{}", err_text(&e));
        // NULL or empty error buffers are fine.
        assert!(cpgwalk_sim_new(t.as_ptr(), null_mut(), 0).is_null());
        assert!(cpgwalk_sim_new(t.as_ptr(), e.as_mut_ptr(), 0).is_null());
    }
}

#[test]
fn live_changes_fail_with_a_code_and_a_message_and_change_nothing() {
    let sim = new(&scenario("paper/fig08_flat_arms.toml"));
    let mut e = [0 as c_char; 256];
    let c = |x: &str| CString::new(x).unwrap();
    unsafe {
        let mut before = 0.0;
        assert_eq!(cpgwalk_sim_get(sim, c("hips").as_ptr(), c("c").as_ptr(), &mut before, e.as_mut_ptr(), e.len()), CPGWALK_ERR_INVALID);
        assert!(err_text(&e).contains("one PG"), "{}", err_text(&e));
        assert_eq!(cpgwalk_sim_get(sim, c("LH").as_ptr(), c("c").as_ptr(), &mut before, e.as_mut_ptr(), e.len()), CPGWALK_OK);
        assert_eq!(cpgwalk_sim_set(sim, c("hips").as_ptr(), c("q").as_ptr(), 1.0, e.as_mut_ptr(), e.len()), CPGWALK_ERR_INVALID);
        assert!(err_text(&e).starts_with("`param` = \"q\": must be one of"), "{}", err_text(&e));
        assert_eq!(s(cpgwalk_sim_last_error(sim)), err_text(&e));
        assert_eq!(cpgwalk_sim_set(sim, c("hips").as_ptr(), c("c").as_ptr(), f64::NAN, e.as_mut_ptr(), e.len()), CPGWALK_ERR_INVALID);
        assert!(err_text(&e).contains("LH.c"), "{}", err_text(&e));
        assert_eq!(cpgwalk_sim_set(sim, null(), c("c").as_ptr(), 1.0, e.as_mut_ptr(), e.len()), CPGWALK_ERR_NULL);
        assert!(err_text(&e).starts_with("target: NULL"));
        assert_eq!(cpgwalk_sim_set(sim, c("hips").as_ptr(), c"\xc3".as_ptr(), 1.0, e.as_mut_ptr(), e.len()), CPGWALK_ERR_UTF8);
        assert!(err_text(&e).starts_with("param: invalid UTF-8 at byte 0"));
        assert_eq!(cpgwalk_sim_push(sim, c("nobody").as_ptr(), 1.0, 0.1, e.as_mut_ptr(), e.len()), CPGWALK_ERR_INVALID);
        assert_eq!(cpgwalk_sim_push(sim, c("LH").as_ptr(), 1.0, -1.0, e.as_mut_ptr(), e.len()), CPGWALK_ERR_INVALID);
        assert!(err_text(&e).contains("duration"), "{}", err_text(&e));
        assert_eq!(cpgwalk_sim_set_control(sim, c("fast").as_ptr(), e.as_mut_ptr(), e.len()), CPGWALK_ERR_INVALID);
        assert!(err_text(&e).contains("control"), "{}", err_text(&e));
        assert_eq!(cpgwalk_sim_set_gait(sim, c("no_such_rule").as_ptr(), 1.0, e.as_mut_ptr(), e.len()), CPGWALK_ERR_INVALID);
        assert!(err_text(&e).contains("walker.gait.no_such_rule"), "{}", err_text(&e));
        assert_eq!(cpgwalk_sim_set_terrain(sim, c("[terrain]\ncourse = [{ slope = 99.0, length = 1.0 }]").as_ptr(), e.as_mut_ptr(), e.len()), CPGWALK_ERR_INVALID);
        assert!(err_text(&e).contains("terrain"), "{}", err_text(&e));
        let mut after = 0.0;
        assert_eq!(cpgwalk_sim_get(sim, c("LH").as_ptr(), c("c").as_ptr(), &mut after, null_mut(), 0), CPGWALK_OK);
        assert_eq!(before.to_bits(), after.to_bits());
        // Small buffers: row and pose refuse and say how large.
        let mut row = [0.0; 4];
        assert_eq!(cpgwalk_sim_row(sim, row.as_mut_ptr(), row.len()), CPGWALK_ERR_BUFFER);
        assert_eq!(s(cpgwalk_sim_last_error(sim)), format!("out: buffer of 4 values: must hold at least {}", cpgwalk_sim_columns(sim)));
        assert_eq!(cpgwalk_sim_row(sim, null_mut(), 100), CPGWALK_ERR_NULL);
        let mut root = [0.0; 3];
        assert_eq!(cpgwalk_sim_pose(sim, root.as_mut_ptr(), row.as_mut_ptr(), row.len()), CPGWALK_ERR_BUFFER);
        assert_eq!(cpgwalk_sim_joint_offset(sim, 99, root.as_mut_ptr()), CPGWALK_ERR_RANGE);
        cpgwalk_sim_free(sim);
    }
}

#[test]
fn live_changes_that_are_valid_apply() {
    let sim = new(&scenario("paper/fig08_flat_arms.toml"));
    let mut e = [0 as c_char; 256];
    let c = |x: &str| CString::new(x).unwrap();
    unsafe {
        assert_eq!(cpgwalk_sim_set(sim, c("hips").as_ptr(), c("c").as_ptr(), 1.6, e.as_mut_ptr(), e.len()), CPGWALK_OK, "{}", err_text(&e));
        let mut v = 0.0;
        assert_eq!(cpgwalk_sim_get(sim, c("RH").as_ptr(), c("c").as_ptr(), &mut v, null_mut(), 0), CPGWALK_OK);
        assert_eq!(v, 1.6);
        assert_eq!(cpgwalk_sim_set_terrain(sim, c("[terrain]\ncourse = [{ flat = 2.0 }, { slope = 5.0, length = 20.0 }]").as_ptr(), e.as_mut_ptr(), e.len()), CPGWALK_OK, "{}", err_text(&e));
        assert_eq!(cpgwalk_sim_set_control(sim, c("auto").as_ptr(), e.as_mut_ptr(), e.len()), CPGWALK_OK, "{}", err_text(&e));
        assert_eq!(cpgwalk_sim_step(sim, 5000), CPGWALK_OK);
        let mut g = CpgwalkGaitStats::default();
        assert_eq!(cpgwalk_sim_gait_stats(sim, &mut g), CPGWALK_OK);
        assert!(g.steps >= 2 && g.speed > 0.1 && g.cadence > 30.0, "{g:?}");
        assert!((cpgwalk_sim_time(sim) - 5000.0 * cpgwalk_sim_dt(sim)).abs() < 1e-9);
        assert_eq!(cpgwalk_sim_reset(sim), CPGWALK_OK);
        assert_eq!(cpgwalk_sim_steps_taken(sim), 0);
        cpgwalk_sim_free(sim);
    }
}

#[test]
fn null_handles_are_errors_not_crashes() {
    let mut out = [0.0; 64];
    let mut e = [0 as c_char; 64];
    let p = CString::new("c").unwrap();
    unsafe {
        cpgwalk_sim_free(null_mut());
        assert_eq!(cpgwalk_sim_step(null_mut(), 1), CPGWALK_ERR_NULL);
        assert_eq!(cpgwalk_sim_reset(null_mut()), CPGWALK_ERR_NULL);
        assert!(cpgwalk_sim_time(null()).is_nan());
        assert!(cpgwalk_sim_dt(null()).is_nan());
        assert_eq!(cpgwalk_sim_columns(null()), 0);
        assert_eq!(cpgwalk_sim_steps_taken(null()) + cpgwalk_sim_total_steps(null()) + cpgwalk_sim_sample_every(null()), 0);
        assert_eq!(cpgwalk_sim_is_walker(null()), 0);
        assert!(cpgwalk_sim_column_name(null(), 0).is_null());
        assert!(cpgwalk_sim_last_error(null()).is_null());
        assert_eq!(cpgwalk_sim_row(null(), out.as_mut_ptr(), out.len()), CPGWALK_ERR_NULL);
        assert_eq!(cpgwalk_sim_set(null_mut(), p.as_ptr(), p.as_ptr(), 1.0, e.as_mut_ptr(), e.len()), CPGWALK_ERR_NULL);
        assert_eq!(err_text(&e), "sim: NULL pointer: must point to valid data");
        assert_eq!(cpgwalk_sim_push(null_mut(), p.as_ptr(), 1.0, 1.0, null_mut(), 0), CPGWALK_ERR_NULL);
        assert_eq!(cpgwalk_sim_get(null(), p.as_ptr(), p.as_ptr(), out.as_mut_ptr(), null_mut(), 0), CPGWALK_ERR_NULL);
        assert_eq!(cpgwalk_sim_set_terrain(null_mut(), p.as_ptr(), null_mut(), 0), CPGWALK_ERR_NULL);
        assert_eq!(cpgwalk_sim_set_control(null_mut(), p.as_ptr(), null_mut(), 0), CPGWALK_ERR_NULL);
        assert_eq!(cpgwalk_sim_set_gait(null_mut(), p.as_ptr(), 1.0, null_mut(), 0), CPGWALK_ERR_NULL);
        assert_eq!(cpgwalk_sim_gait_stats(null(), null_mut()), CPGWALK_ERR_NULL);
        assert_eq!(cpgwalk_sim_joints(null()), 0);
        assert!(cpgwalk_sim_joint_name(null(), 0).is_null());
        assert_eq!(cpgwalk_sim_joint_parent(null(), 0), -2);
        assert_eq!(cpgwalk_sim_joint_offset(null(), 0, out.as_mut_ptr()), CPGWALK_ERR_NULL);
        assert_eq!(cpgwalk_sim_pose(null(), out.as_mut_ptr(), out.as_mut_ptr(), 64), CPGWALK_ERR_NULL);
        assert_eq!(cpgwalk_sim_joint_positions(null(), out.as_mut_ptr(), 64), CPGWALK_ERR_NULL);
        assert_eq!(s(cpgwalk_version()), env!("CARGO_PKG_VERSION"));
    }
}

#[test]
fn a_network_has_no_pose() {
    let sim = new(&scenario("networks/ring3.toml"));
    let mut out = [0.0; 64];
    unsafe {
        assert_eq!(cpgwalk_sim_is_walker(sim), 0);
        assert_eq!(cpgwalk_sim_joints(sim), 0);
        assert_eq!(cpgwalk_sim_pose(sim, out.as_mut_ptr(), out.as_mut_ptr(), 64), CPGWALK_ERR_INVALID);
        assert!(s(cpgwalk_sim_last_error(sim)).contains("network"));
        let mut e = [0 as c_char; 128];
        let c = CString::new("auto").unwrap();
        assert_eq!(cpgwalk_sim_set_control(sim, c.as_ptr(), e.as_mut_ptr(), e.len()), CPGWALK_ERR_INVALID);
        cpgwalk_sim_free(sim);
    }
}

/// The largest distance (m) over a walk of `toml` between a joint of the pose's forward
/// kinematics and the row's sagittal point it stands for (simulation x → Z, y → Y), for each
/// `(joint, point)` pair; also checks the skeleton's tree, the root and unit quaternions.
fn pose_distance_to_row_points(toml: &str, pairs: &[(&str, &str)]) -> f64 {
    let sim = new(toml);
    unsafe {
        let nj = cpgwalk_sim_joints(sim);
        let names: Vec<String> = (0..nj).map(|i| s(cpgwalk_sim_joint_name(sim, i))).collect();
        let parents: Vec<i32> = (0..nj).map(|i| cpgwalk_sim_joint_parent(sim, i)).collect();
        assert_eq!(parents.iter().filter(|&&p| p == -1).count(), 1);
        assert!(parents.iter().enumerate().all(|(i, &p)| p < i as i32));
        let cols: Vec<String> = (0..cpgwalk_sim_columns(sim)).map(|i| s(cpgwalk_sim_column_name(sim, i))).collect();
        let col = |n: &str| cols.iter().position(|c| c == n).unwrap();
        let joint = |n: &str| names.iter().position(|c| c == n).unwrap_or_else(|| panic!("no joint {n} in {names:?}"));
        let mut row = vec![0.0; cols.len()];
        let mut pos = vec![0.0; 3 * nj];
        let (mut root, mut rot) = ([0.0; 3], vec![0.0; 4 * nj]);
        let mut worst: f64 = 0.0;
        for _ in 0..60 {
            assert_eq!(cpgwalk_sim_step(sim, 100), CPGWALK_OK);
            assert_eq!(cpgwalk_sim_row(sim, row.as_mut_ptr(), row.len()), CPGWALK_OK);
            assert_eq!(cpgwalk_sim_joint_positions(sim, pos.as_mut_ptr(), pos.len()), CPGWALK_OK);
            assert_eq!(cpgwalk_sim_pose(sim, root.as_mut_ptr(), rot.as_mut_ptr(), rot.len()), CPGWALK_OK);
            assert_eq!(root, [pos[0], pos[1], pos[2]], "the root joint is at the pose's root position");
            let hips = 3 * joint("Hips");
            assert!((pos[hips + 1] - row[col("hip_y")]).abs() < 1e-12 && (pos[hips + 2] - row[col("hip_x")]).abs() < 1e-12 && pos[hips] == 0.0);
            for q in rot.chunks(4) {
                assert!((q.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-12);
            }
            for (j, p) in pairs {
                let w = &pos[3 * joint(j)..3 * joint(j) + 3];
                worst = worst.max((w[2] - row[col(&format!("{p}_x"))]).abs()).max((w[1] - row[col(&format!("{p}_y"))]).abs());
            }
        }
        cpgwalk_sim_free(sim);
        worst
    }
}

/// The pose's forward kinematics puts the knees and toes where the row's sagittal points
/// are, over a walk on stairs (point feet: `LeftFoot` is the toe, there is no `LeftToeBase`).
#[test]
fn pose_forward_kinematics_lands_on_the_rows_joint_points() {
    let toml = scenario("terrain/stairs_up.toml");
    let pairs = [("LeftLeg", "knee_l"), ("RightLeg", "knee_r"), ("LeftFoot", "toe_l"), ("RightFoot", "toe_r"), ("LeftForeArm", "elbow_l"), ("Head", "head")];
    let worst = pose_distance_to_row_points(&toml, &pairs);
    assert!(worst < 1e-9, "largest distance {worst} m");
    let sim = new(&toml);
    let names: Vec<String> = (0..unsafe { cpgwalk_sim_joints(sim) }).map(|i| s(unsafe { cpgwalk_sim_joint_name(sim, i) })).collect();
    unsafe { cpgwalk_sim_free(sim) };
    assert!(!names.iter().any(|n| n.ends_with("ToeBase")), "point feet have no toe bones: {names:?}");
}

/// A walker with feet has the foot bones of the BVH and glb exports: `LeftFoot` at the ankle
/// and `LeftToeBase` at the toe (appended, so the point-foot joints keep their indices), and the
/// live pose's forward kinematics puts them on the row's ankle and toe points.
#[test]
fn pose_with_feet_has_ankle_and_toe_bones_on_the_rows_points() {
    let toml = scenario("paper/fig08_flat_arms.toml").replace("feet = false", "feet = true");
    assert!(toml.contains("feet = true"));
    let pairs = [("LeftLeg", "knee_l"), ("RightLeg", "knee_r"), ("LeftFoot", "ankle_l"), ("RightFoot", "ankle_r"), ("LeftToeBase", "toe_l"), ("RightToeBase", "toe_r"), ("Head", "head")];
    let worst = pose_distance_to_row_points(&toml, &pairs);
    assert!(worst < 1e-9, "largest distance {worst} m");
    let (feet, point) = (new(&toml), new(&scenario("paper/fig08_flat_arms.toml")));
    unsafe {
        let names = |h| (0..cpgwalk_sim_joints(h)).map(|i| s(cpgwalk_sim_joint_name(h, i))).collect::<Vec<_>>();
        let (nf, np) = (names(feet), names(point));
        assert_eq!(&nf[..np.len()], &np[..], "the point-foot joints keep their indices");
        assert_eq!(&nf[np.len()..], &["LeftToeBase".to_string(), "RightToeBase".to_string()]);
        let parent = |n: &str| cpgwalk_sim_joint_parent(feet, nf.iter().position(|c| c == n).unwrap());
        assert_eq!(parent("LeftToeBase"), nf.iter().position(|c| c == "LeftFoot").unwrap() as i32);
        cpgwalk_sim_free(feet);
        cpgwalk_sim_free(point);
    }
}

#[test]
fn a_panic_becomes_an_error_code() {
    let r: Result<(), ffi::Fail> = ffi::guard(|| panic!("boom"));
    let f = r.unwrap_err();
    assert_eq!(f.code(), CPGWALK_ERR_PANIC);
    assert_eq!(f.message(), "internal error (please report it): boom");
    assert_eq!(ffi::guard_value(7, || panic!("x")), 7);
}

proptest::proptest! {
    /// A message written into any buffer is a NUL-terminated prefix of it, cut at a character
    /// boundary, never past the buffer.
    #[test]
    fn error_messages_fit_any_buffer(msg in "\\PC{0,40}", len in 0usize..64) {
        let mut buf = vec![0x55u8; len + 8];
        unsafe { ffi::write_err(buf.as_mut_ptr().cast(), len, &msg) };
        proptest::prop_assert!(buf[len..].iter().all(|&b| b == 0x55));
        if len > 0 {
            let end = buf.iter().position(|&b| b == 0).unwrap();
            proptest::prop_assert!(end < len);
            let got = std::str::from_utf8(&buf[..end]).unwrap();
            proptest::prop_assert!(msg.starts_with(got));
            proptest::prop_assert!(got.len() == msg.len() || msg.len() >= len - 1 && got.len() + 4 > len - 1);
        }
    }
}

/// The `const` readers of one handle may run at once: rows read by two threads together equal
/// the row read alone.
#[test]
fn const_readers_of_one_handle_run_at_once() {
    let sim = new(&scenario("paper/fig08_flat_arms.toml"));
    unsafe { assert_eq!(cpgwalk_sim_step(sim, 2500), CPGWALK_OK) };
    let w = unsafe { cpgwalk_sim_columns(sim) };
    let mut alone = vec![0.0; w];
    unsafe { assert_eq!(cpgwalk_sim_row(sim, alone.as_mut_ptr(), w), CPGWALK_OK) };
    let shared = sim as usize;
    let np = 3 * unsafe { cpgwalk_sim_joints(sim) };
    let rows: Vec<Vec<u64>> = std::thread::scope(|sc| {
        let h: Vec<_> = (0..2)
            .map(|_| {
                sc.spawn(move || {
                    let mut r = vec![0.0; w];
                    let mut pos = vec![0.0; np];
                    for _ in 0..2000 {
                        assert_eq!(unsafe { cpgwalk_sim_row(shared as *const CpgwalkSim, r.as_mut_ptr(), w) }, CPGWALK_OK);
                        assert_eq!(unsafe { cpgwalk_sim_joint_positions(shared as *const CpgwalkSim, pos.as_mut_ptr(), np) }, CPGWALK_OK);
                    }
                    bits(&r)
                })
            })
            .collect();
        h.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for r in rows {
        assert!(r == bits(&alone));
    }
    unsafe { cpgwalk_sim_free(sim) };
}
