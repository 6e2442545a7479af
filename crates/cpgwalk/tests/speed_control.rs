//! The online speed controller (`speed_control.rs`): a `[walker] speed` target under
//! `control = "auto"` held on slopes, measured from the trajectory's points (the hip's x over
//! time, after a settling time).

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

fn assert_clean(r: &WalkerRun, label: &str) {
    let m = &r.metrics;
    assert!(m.max_penetration_m < 0.002, "{label}: penetration {}", m.max_penetration_m);
    assert!(m.max_stance_slip_m < 1e-9, "{label}: slip {}", m.max_stance_slip_m);
    assert!(m.max_backward_travel_m_per_step < 1e-9, "{label}: backward {}", m.max_backward_travel_m_per_step);
    assert!(!m.stalled, "{label}: stalled");
}

fn slope(deg: f64) -> String {
    format!("[{{ flat = 0.5 }}, {{ slope = {deg}, length = 40.0 }}]")
}

/// Settling time on slopes, s (the walk starts 0.5 m before the slope).
const SETTLE: f64 = 5.0;

#[test]
fn explore() {
    for v in [1.1, 1.4] {
        for deg in [-8.0, -5.0, 0.0, 5.0, 8.0] {
            let m = model(&format!("speed = {v}"), &slope(deg), 14.0);
            let r = run_walker(&m, |_, _| {}).unwrap();
            let mut off = m.clone();
            if let Control::Auto(p) = &mut off.control {
                p.speed = None;
            }
            let r0 = run_walker(&off, |_, _| {}).unwrap();
            eprintln!("v {v} slope {deg}: with {:.4} ({:.4} from 3 s) without {:.4} stalled {}", speed_from(&r, SETTLE), speed_from(&r, 3.0), speed_from(&r0, SETTLE), r.metrics.stalled);
        }
    }
}

#[test]
fn trace() {
    use cpgwalk::walker::{step, WalkerState};
    let m = model("speed = 1.4", &slope(8.0), 14.0);
    let mut s = WalkerState::new(&m);
    for _ in 0..m.net.n_steps {
        step(&m, &mut s);
        if let Some(td) = s.events.touchdown {
            eprintln!("t {:.2} factor {:.3} measured {:.3} c {:.3} target {:.3}", td.t, s.speed.factor, s.speed.measured, s.net.params[0].pg.c, s.auto.target[0]);
        }
    }
}
