//! The style functions of the C ABI: a blend equals the core's `Sim::blend_style_toml` bit for
//! bit, a style started before the first step equals the scenario with that `[walker] style`,
//! errors are codes plus messages naming the key and change nothing, NULL is an error.

use crate::*;
use std::ffi::{CStr, CString};
use std::os::raw::c_char;
use std::ptr::{null, null_mut};

const FIG08: &str = "paper/fig08_flat_arms.toml";

fn scenario(rel: &str) -> String {
    std::fs::read_to_string(format!("{}/../../scenarios/{rel}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn new(toml: &str) -> *mut CpgwalkSim {
    let t = CString::new(toml).unwrap();
    let s = unsafe { cpgwalk_sim_new(t.as_ptr(), null_mut(), 0) };
    assert!(!s.is_null());
    s
}

fn row(sim: *const CpgwalkSim) -> Vec<u64> {
    let mut r = vec![0.0; unsafe { cpgwalk_sim_columns(sim) }];
    assert_eq!(unsafe { cpgwalk_sim_row(sim, r.as_mut_ptr(), r.len()) }, CPGWALK_OK);
    r.iter().map(|x| x.to_bits()).collect()
}

fn core_row(sim: &cpgwalk::Sim) -> Vec<u64> {
    let mut r = Vec::new();
    sim.row(&mut r);
    r.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn a_blend_through_the_abi_is_the_cores_blend_bit_for_bit() {
    let toml = scenario(FIG08);
    let sim = new(&toml);
    let mut core = cpgwalk::Sim::from_toml(&toml).unwrap();
    let style = c"style = { preset = \"tired\", stride = 1.1 }";
    let mut err = [0 as c_char; 256];
    unsafe {
        assert_eq!(cpgwalk_sim_step(sim, 2000), CPGWALK_OK);
        core.step(2000);
        assert_eq!(cpgwalk_sim_blend_style(sim, style.as_ptr(), 1.0, err.as_mut_ptr(), err.len()), CPGWALK_OK, "{}", CStr::from_ptr(err.as_ptr()).to_string_lossy());
        core.blend_style_toml(style.to_str().unwrap(), 1.0).unwrap();
        let plain = new(&toml);
        cpgwalk_sim_step(plain, 2000);
        for _ in 0..30 {
            assert_eq!(cpgwalk_sim_step(sim, 100), CPGWALK_OK);
            core.step(100);
            cpgwalk_sim_step(plain, 100);
            assert_eq!(row(sim), core_row(&core));
        }
        // The blend acted: the walk is no longer the unstyled one.
        assert_ne!(row(sim), row(plain));
        cpgwalk_sim_free(sim);
        cpgwalk_sim_free(plain);
    }
}

#[test]
fn a_style_started_before_the_first_step_is_the_scenario_with_that_style() {
    let toml = scenario(FIG08);
    let styled = toml.replacen("[walker]\n", "[walker]\nstyle = \"brisk\"\n", 1);
    assert_ne!(styled, toml, "the scenario has a [walker] table");
    let (sim, want) = (new(&toml), new(&styled));
    unsafe {
        assert_eq!(cpgwalk_sim_start_style(sim, c"style = \"brisk\"".as_ptr(), null_mut(), 0), CPGWALK_OK);
        for _ in 0..20 {
            assert_eq!(row(sim), row(want));
            cpgwalk_sim_step(sim, 250);
            cpgwalk_sim_step(want, 250);
        }
        cpgwalk_sim_free(sim);
        cpgwalk_sim_free(want);
    }
}

#[test]
fn style_errors_name_the_key_and_change_nothing() {
    let sim = new(&scenario(FIG08));
    let mut err = [0 as c_char; 512];
    let msg = |e: &[c_char]| unsafe { CStr::from_ptr(e.as_ptr()) }.to_string_lossy().to_string();
    unsafe {
        cpgwalk_sim_step(sim, 500);
        let before = row(sim);
        let cases: [(&CStr, f64, &str); 4] = [
            (c"style = \"no_such_style\"", 1.0, "style"),
            (c"style = { stride = 9.0 }", 1.0, "style.stride"),
            (c"speed = 1.2", 99.0, "ramp"),
            (c"bogus = 1", 1.0, "style"),
        ];
        for (t, ramp, key) in cases {
            assert_eq!(cpgwalk_sim_blend_style(sim, t.as_ptr(), ramp, err.as_mut_ptr(), err.len()), CPGWALK_ERR_INVALID, "{t:?}");
            assert!(msg(&err).contains(key), "{t:?}: {}", msg(&err));
            assert_eq!(row(sim), before, "{t:?} changed the walk");
        }
        assert_eq!(cpgwalk_sim_start_style(sim, c"style = \"nope\"".as_ptr(), err.as_mut_ptr(), err.len()), CPGWALK_ERR_INVALID);
        assert_eq!(row(sim), before);
        assert_eq!(cpgwalk_sim_blend_style(sim, null(), 1.0, err.as_mut_ptr(), err.len()), CPGWALK_ERR_NULL);
        assert!(msg(&err).contains("style_toml"), "{}", msg(&err));
        assert_eq!(cpgwalk_sim_blend_style(null_mut(), c"speed = 1.2".as_ptr(), 1.0, err.as_mut_ptr(), err.len()), CPGWALK_ERR_NULL);
        assert_eq!(cpgwalk_sim_start_style(null_mut(), c"speed = 1.2".as_ptr(), null_mut(), 0), CPGWALK_ERR_NULL);
        let bad = [b'x' as c_char, 0xff_u8 as c_char, 0];
        assert_eq!(cpgwalk_sim_blend_style(sim, bad.as_ptr(), 1.0, err.as_mut_ptr(), err.len()), CPGWALK_ERR_UTF8);
        cpgwalk_sim_free(sim);
    }
}

#[test]
fn gait_rules_and_the_control_mode_are_read_back() {
    let sim = new(&scenario(FIG08));
    let mut v = f64::NAN;
    let mut err = [0 as c_char; 256];
    unsafe {
        assert_eq!(cpgwalk_sim_set_gait(sim, c"k_f".as_ptr(), 1.25, null_mut(), 0), CPGWALK_OK);
        assert_eq!(cpgwalk_sim_gait(sim, c"k_f".as_ptr(), &mut v, err.as_mut_ptr(), err.len()), CPGWALK_OK);
        assert_eq!(v, 1.25);
        assert_eq!(cpgwalk_sim_gait(sim, c"no_rule".as_ptr(), &mut v, err.as_mut_ptr(), err.len()), CPGWALK_ERR_INVALID);
        assert_eq!(cpgwalk_sim_gait(sim, c"k_f".as_ptr(), null_mut(), err.as_mut_ptr(), err.len()), CPGWALK_ERR_NULL);
        assert_eq!(cpgwalk_sim_is_auto(sim), 0);
        assert_eq!(cpgwalk_sim_set_control(sim, c"auto".as_ptr(), null_mut(), 0), CPGWALK_OK);
        assert_eq!(cpgwalk_sim_is_auto(sim), 1);
        assert_eq!(cpgwalk_sim_is_auto(null()), 0);
        cpgwalk_sim_free(sim);
    }
    let net = new(&scenario("networks/quadruped_walk.toml"));
    unsafe {
        assert_eq!(cpgwalk_sim_is_auto(net), 0);
        assert_eq!(cpgwalk_sim_gait(net, c"k_f".as_ptr(), &mut v, null_mut(), 0), CPGWALK_ERR_INVALID);
        cpgwalk_sim_free(net);
    }
}
