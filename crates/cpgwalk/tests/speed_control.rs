//! The online speed controller (`speed_control.rs`): a `[walker] speed` target under
//! `control = "auto"` held on slopes, measured from the trajectory's points (the hip's x over
//! time, after a settling time).

mod common;
use cpgwalk::walker::{Control, WalkerModel};
use cpgwalk::walker_run::{run_walker, WalkerRun};
use cpgwalk::{compile_scenario_toml, Compiled};

fn model(walker: &str, course: &str, duration: f64) -> WalkerModel {
    let text = format!("duration = {duration}\ndt = 0.001\nsample_rate = 200\n[walker]\ncontrol = \"auto\"\n{walker}\n[terrain]\ncourse = {course}\n");
    let (_, c) = compile_scenario_toml(&text).unwrap_or_else(|e| panic!("{walker}: {e}"));
    let Compiled::Walker(m) = c else { panic!("not a walker") };
    *m
}

/// Mean horizontal hip speed from `from` s to the end, from the trajectory.
fn speed_from(r: &WalkerRun, from: f64) -> f64 {
    let (t, hx) = (r.column("t").unwrap(), r.column("hip_x").unwrap());
    let i0 = t.iter().position(|&t| t >= from).unwrap();
    let n = t.len() - 1;
    (hx[n] - hx[i0]) / (t[n] - t[i0])
}

fn window(r: &WalkerRun, from: f64, to: f64) -> f64 {
    let (t, hx) = (r.column("t").unwrap(), r.column("hip_x").unwrap());
    let i0 = t.iter().position(|&t| t >= from).unwrap();
    let i1 = t.iter().position(|&t| t >= to).unwrap();
    (hx[i1] - hx[i0]) / (t[i1] - t[i0])
}

use common::assert_walks_clean as assert_clean;

fn slope(deg: f64) -> String {
    format!("[{{ flat = 0.5 }}, {{ slope = {deg}, length = 40.0 }}]")
}

/// The hand rules pinned (`[walker.auto] preset = "rules"`) for the tests written for their
/// constants: the rules' slope values overshoot without the controller, and their `tau`
/// (0.3 s) bounds how fast `c` moves; another preset need not do either.
const RULES: &str = "[walker.auto]\npreset = \"rules\"";

/// Settling time on slopes, s (the walk starts 0.5 m before the slope).
const SETTLE: f64 = 5.0;

fn without_controller(m: &WalkerModel) -> WalkerModel {
    let mut off = m.clone();
    if let Control::Auto(p) = &mut off.control {
        p.speed = None;
    }
    off
}

/// Flat ground under `auto`: the targets 0.8–1.7 m/s within 5 % from 3 s on (as the table
/// alone gives in manual control).
#[test]
fn speed_targets_are_held_on_flat_ground_under_auto() {
    for v in [0.8, 1.1, 1.4, 1.7] {
        let r = run_walker(&model(&format!("speed = {v}"), "[{ flat = 40.0 }]", 12.0), |_, _| {}).unwrap();
        assert_clean(&r, "flat");
        let got = speed_from(&r, 3.0);
        assert!((got / v - 1.0).abs() < 0.05, "target {v}: {got}");
    }
}

/// Slopes ±5° and ±8°: the targets within 10 % after the settling time, over 5–14 s and
/// over each half of it (the controller's slow swing must stay inside too); without the
/// controller the slope rules' `c` misses them 5° uphill by 23–44 %, so the test
/// can fail.
/// Pinned to `[walker.auto] preset = "rules"` ([`RULES`]): the check that the walk
/// overshoots without the controller is of the rules' slope constants.
#[test]
fn speed_targets_are_held_on_slopes_under_auto() {
    for v in [0.8, 1.1, 1.4, 1.7] {
        for deg in [-8.0, -5.0, 5.0, 8.0] {
            let m = model(&format!("speed = {v}\n{RULES}"), &slope(deg), 14.0);
            let r = run_walker(&m, |_, _| {}).unwrap();
            let l = format!("{v} m/s on {deg} deg");
            assert_clean(&r, &l);
            for got in [speed_from(&r, SETTLE), window(&r, SETTLE, 9.5), speed_from(&r, 9.5)] {
                assert!((got / v - 1.0).abs() < 0.10, "{l}: {got}");
            }
            if deg == 5.0 {
                let off = speed_from(&run_walker(&without_controller(&m), |_, _| {}).unwrap(), SETTLE);
                assert!(off / v - 1.0 > 0.10, "{l}: without the controller {off}");
            }
        }
    }
}

/// The factor moves `c` smoothly: between two samples (5 ms) no PG's `c` changes by more than
/// the terrain controller's own rate allows, and it stays inside its bounds.
/// Pinned to `[walker.auto] preset = "rules"` ([`RULES`]): the per-step bound is of the
/// rules' `tau`.
#[test]
fn the_factor_changes_c_smoothly_and_within_bounds() {
    use cpgwalk::speed_control::SpeedParams;
    use cpgwalk::walker::{step, WalkerState};
    let m = model(&format!("speed = 1.4\n{RULES}"), &slope(8.0), 14.0);
    let Control::Auto(p) = m.control else { panic!("not auto") };
    let sp = p.speed.expect("a speed target turns the controller on");
    assert_eq!(sp.target, 1.4);
    let mut s = WalkerState::new(&m);
    let mut prev = s.net.params[0].pg.c;
    let (lo, hi) = SpeedParams::default().range;
    let mut moved = false;
    for _ in 0..m.net.n_steps {
        step(&m, &mut s);
        let c = s.net.params[0].pg.c;
        // Per 1 ms step `c` covers dt/tau (about 0.4 %) of the way to its target; a
        // touchdown moves the target by at most `max_step` (5 %).
        assert!((c - prev).abs() < 0.01, "c jumped {prev} -> {c}");
        assert!(s.speed.factor >= lo && s.speed.factor <= hi);
        moved |= (s.speed.factor - 1.0).abs() > 0.1;
        prev = c;
    }
    assert!(moved, "the factor never acted on an 8 deg slope");
}

/// A speed out of the controller's range given directly: an error naming the key and range.
#[test]
fn a_bad_auto_speed_names_the_key() {
    for bad in ["-1.0", "0.0", "7.5", "nan"] {
        let text = format!("duration = 1.0\n[walker]\ncontrol = \"auto\"\n[walker.auto]\nspeed = {bad}\n");
        let e = compile_scenario_toml(&text).err().unwrap_or_else(|| panic!("{bad} accepted")).to_string();
        assert!(e.contains("walker.auto.speed") && e.contains("0.1"), "{bad}: {e}");
    }
}

/// Given directly over the user's own `c`, the speed is held on flat ground too.
#[test]
fn an_auto_speed_over_the_users_c_is_held() {
    let m = model("[walker.auto]\nc_flat = 1.0\nspeed = 1.1", "[{ flat = 40.0 }]", 12.0);
    let r = run_walker(&m, |_, _| {}).unwrap();
    let got = window(&r, 6.0, 12.0);
    assert!((got / 1.1 - 1.0).abs() < 0.05, "{got}");
}
