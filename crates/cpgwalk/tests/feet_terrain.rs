//! The feet body off the beaten track (issue 10, items 4–5; docs/feet.md): a slow, short gait
//! that stalled on tiptoe, and the foot on stairs (on the tread, never through a nosing).
//! Everything is measured from the trajectory's points, read by column name.

use cpgwalk::walker::WalkerModel;
use cpgwalk::walker_run::{run_walker, WalkerRun};
use cpgwalk::Compiled;

fn compile(text: &str) -> WalkerModel {
    let (_s, c) = cpgwalk::compile_scenario_toml(text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    let Compiled::Walker(m) = c else { panic!("not a walker scenario") };
    *m
}

fn run(m: &WalkerModel) -> WalkerRun {
    run_walker(m, |_, _| {}).unwrap()
}

/// The longest time (s) the lowest point of a foot (heel or toe) stays within 5 mm of flat
/// ground.
fn longest_down(r: &WalkerRun, side: &str) -> f64 {
    let t = r.column("t").unwrap();
    let (heel, toe) = (r.column(&format!("heel_{side}_y")).unwrap(), r.column(&format!("toe_{side}_y")).unwrap());
    let (mut best, mut start) = (0.0f64, None);
    for i in 0..t.len() {
        if heel[i].min(toe[i]) < 0.005 {
            let s = *start.get_or_insert(t[i]);
            best = best.max(t[i] - s);
        } else {
            start = None;
        }
    }
    best
}

/// Regression (the tiptoe stall): a slow, short gait with feet (tempo 0.65, stride 0.6) landed
/// its first foot toe first and kept the trailing toe pinned for 2.3 s while that thigh swung
/// forward past the stance thigh and back, so no foot left the ground: 2.84 m in 12 s, each foot
/// down for 2.3–2.6 s at a time. A trailing thigh past the stance thigh now leaves the ground.
/// Measured: 6.97 m, each foot down at most 0.91–0.99 s (a stride takes 1.44 s).
#[test]
fn a_slow_short_gait_with_feet_steps_instead_of_standing_on_tiptoe() {
    let m = compile("duration = 12.0\ndt = 0.001\nsample_rate = 200\n[walker.style]\nstride = 0.6\ntempo = 0.65\n[walker.body]\nfeet = true\n");
    let r = run(&m);
    let x = r.column("hip_x").unwrap();
    let distance = x[x.len() - 1] - x[0];
    let (l, rr) = (longest_down(&r, "l"), longest_down(&r, "r"));
    eprintln!("tempo 0.65 stride 0.6 with feet: {distance:.2} m, longest down l {l:.2} s r {rr:.2} s");
    assert!(distance >= 6.0, "walked {distance} m in 12 s");
    assert!(l <= 1.2 && rr <= 1.2, "a foot stayed down {l} / {rr} s");
}
