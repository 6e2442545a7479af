//! The feet body off the beaten track (issue 10, items 4–5; docs/feet.md): a slow, short gait
//! that stalled on tiptoe, and the foot on stairs (on the tread, never through a nosing).
//! Everything is measured from the trajectory's points, read by column name.

use cpgwalk::terrain::Course;
use cpgwalk::vec2::Vec2;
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

/// Columns of one body point.
fn point(r: &WalkerRun, name: &str) -> (Vec<f64>, Vec<f64>) {
    (r.column(&format!("{name}_x")).unwrap(), r.column(&format!("{name}_y")).unwrap())
}

/// Depth of segment `a`–`b` (its ends and the ground's corners between) in `c`, m.
fn seg_depth(c: &Course, a: Vec2, b: Vec2) -> f64 {
    (c.height(a.x) - a.y).max(c.height(b.x) - b.y).max(c.depth_under_segment(a, b))
}

/// How a foot lies on stairs over a run, from its points: the deepest any of its segments
/// (shank, ankle–heel, ankle–toe, the sole) is in the ground, m; and the largest share of the
/// foot's length hanging beyond the far end of the tread its heel rests on, while it rests.
fn on_stairs(m: &WalkerModel, r: &WalkerRun) -> (f64, f64) {
    let (mut depth, mut overhang) = (0.0f64, 0.0f64);
    for (leg, side) in ["l", "r"].into_iter().enumerate() {
        let c = m.terrain.course(leg);
        let (knee, ankle, heel, toe) = (point(r, &format!("knee_{side}")), point(r, &format!("ankle_{side}")), point(r, &format!("heel_{side}")), point(r, &format!("toe_{side}")));
        for i in 0..knee.0.len() {
            let p = |v: &(Vec<f64>, Vec<f64>)| Vec2::new(v.0[i], v.1[i]);
            let (k, a, h, t) = (p(&knee), p(&ankle), p(&heel), p(&toe));
            let d = seg_depth(c, k, a).max(seg_depth(c, a, h)).max(seg_depth(c, a, t)).max(seg_depth(c, h, t));
            depth = depth.max(d);
            if (h.y - c.height(h.x)).abs() < 0.002 {
                if let Some((end, ..)) = c.faces_in(h.x + 1e-9, h.x + 1.0).next() {
                    overhang = overhang.max((t.x - end) / (t - h).length());
                }
            }
        }
    }
    (depth, overhang)
}

fn scenario(path: &str) -> String {
    std::fs::read_to_string(format!("{}/../../scenarios/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// Regression (the sole through a nosing): with feet on stairs down the stance foot lay on the
/// chord from its heel on one tread to the ground under its toe on the next, 9.2 cm through
/// the nosing, and the swing foot landed with its toe over the next nosing (the ankle, not
/// the toe, was stopped short of the tread's end). Now the foot rests on the tread or on the
/// nosing (`foot_stance::rest`) and rolls about it, and the toe is stopped on the tread.
/// Issue 10: no foot point or shank more than 1 cm in the ground; the foot not hanging over the
/// nosing by more than a third of its length.
#[test]
fn with_feet_the_foot_rests_on_the_tread_not_through_the_nosing() {
    let m = compile(&format!("{}\n[walker.body]\nfeet = true\n", scenario("terrain/stairs_down.toml")));
    let r = run(&m);
    let (depth, overhang) = on_stairs(&m, &r);
    let x = r.column("hip_x").unwrap();
    eprintln!("stairs down with feet: {:.2} m, deepest segment {depth:.4} m, overhang {overhang:.3} of the foot, slip {:.1e} m", x[x.len() - 1] - x[0], r.metrics.max_stance_slip_m);
    assert!(x[x.len() - 1] - x[0] >= 5.5, "walked {}", x[x.len() - 1] - x[0]);
    assert!(depth <= 0.01, "a leg or foot segment {depth} m in the ground");
    assert!(overhang <= 1.0 / 3.0, "the resting foot hangs {overhang} of its length over the nosing");
    assert!(r.metrics.max_stance_slip_m < 1e-9, "the carrying point slid {}", r.metrics.max_stance_slip_m);
}
