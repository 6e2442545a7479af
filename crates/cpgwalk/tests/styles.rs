//! Walking styles, presets and speed/cadence targets, measured from the trajectory's points
//! on flat ground: speed from the hip's x, cadence and stance times from the touchdowns, arm
//! swing from the hand relative to the neck, hip height, and knee flexion from the hip, knee
//! and toe points.

mod common;
use cpgwalk::style::{map, Levers, Style, KNOBS, PRESETS};
use cpgwalk::style_target::{CADENCE_REF, C_TABLE, SPEED_TABLE};
use cpgwalk::walker_run::{run_walker, WalkerRun};
use cpgwalk::{compile_scenario_toml, Compiled};
use proptest::prelude::*;

fn run(walker: &str) -> WalkerRun {
    let text = format!("duration = 12.0\ndt = 0.001\nsample_rate = 200\n[walker]\n{walker}\n");
    let (_, c) = compile_scenario_toml(&text).unwrap_or_else(|e| panic!("{walker}: {e}"));
    let Compiled::Walker(m) = c else { panic!("not a walker") };
    run_walker(&m, |_, _| {}).unwrap()
}

/// From 3 s on (the targets' settling time).
const FROM: f64 = 3.0;

/// Gait measures of a run, from its points.
#[derive(Debug, Clone, Copy)]
struct Gait {
    speed: f64,
    cadence: f64,
    step_length: f64,
    hip_height: f64,
    arm_swing: f64,
    knee_peak: f64,
    stance: [f64; 2],
    /// Mean over the strides of the hip's vertical excursion (max − min of hip_y), m.
    bounce: f64,
    /// Mean trunk lean from the points (hip → neck from the upward vertical, + forward), rad.
    lean: f64,
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

fn measure(r: &WalkerRun) -> Gait {
    let col = |n: &str| r.column(n).unwrap();
    let (t, hx, hy) = (col("t"), col("hip_x"), col("hip_y"));
    let i0 = t.iter().position(|&t| t >= FROM).unwrap();
    let n = t.len() - 1;
    let speed = (hx[n] - hx[i0]) / (t[n] - t[i0]);
    let hip_height = mean(&hy[i0..]);
    let (hand, neck) = (col("hand_l_x"), col("neck_x"));
    let rel: Vec<f64> = (i0..=n).map(|i| hand[i] - neck[i]).collect();
    let arm_swing = rel.iter().cloned().fold(f64::MIN, f64::max) - rel.iter().cloned().fold(f64::MAX, f64::min);
    let (kx, ky, tx, ty) = (col("knee_l_x"), col("knee_l_y"), col("toe_l_x"), col("toe_l_y"));
    let knee_peak = (i0..=n)
        .map(|i| {
            let (a, b) = ((kx[i] - hx[i], ky[i] - hy[i]), (tx[i] - kx[i], ty[i] - ky[i]));
            (a.0 * b.1 - a.1 * b.0).atan2(a.0 * b.0 + a.1 * b.1).abs()
        })
        .fold(0.0, f64::max);
    let steps: Vec<_> = r.steps.iter().filter(|s| s.t >= FROM).collect();
    assert!(steps.len() >= 6, "too few steps: {}", steps.len());
    let cadence = 60.0 * (steps.len() - 1) as f64 / (steps[steps.len() - 1].t - steps[0].t);
    let lengths: Vec<f64> = steps.windows(2).map(|w| w[1].at.x - w[0].at.x).collect();
    let mut stance = [Vec::new(), Vec::new()];
    for w in steps.windows(2) {
        stance[w[0].foot].push(w[1].t - w[0].t);
    }
    let bounce = mean(&steps.windows(2).map(|w| {
        let (a, b) = (t.partition_point(|&x| x < w[0].t), t.partition_point(|&x| x < w[1].t));
        let ys = &hy[a..b];
        ys.iter().cloned().fold(f64::MIN, f64::max) - ys.iter().cloned().fold(f64::MAX, f64::min)
    }).collect::<Vec<_>>());
    let (nx, ny) = (col("neck_x"), col("neck_y"));
    let lean = mean(&(i0..=n).map(|i| (nx[i] - hx[i]).atan2(ny[i] - hy[i])).collect::<Vec<_>>());
    Gait { speed, cadence, step_length: mean(&lengths), hip_height, arm_swing, knee_peak, stance: [mean(&stance[0]), mean(&stance[1])], bounce, lean }
}

use common::assert_walks_clean as assert_clean;

fn preset(name: &str) -> Gait {
    let r = run(&format!("style = \"{name}\""));
    assert_clean(&r, name);
    measure(&r)
}

fn neutral() -> Gait {
    measure(&run(""))
}

#[test]
fn no_style_and_neutral_are_bit_identical() {
    let (a, b) = (run(""), run("style = \"neutral\""));
    assert_eq!(a.data, b.data);
    let c = run("[walker.style]\npreset = \"neutral\"\nstride = 1.0\ntempo = 1.0");
    assert_eq!(a.data, c.data);
}

#[test]
fn brisk_is_faster() {
    let (n, p) = (neutral(), preset("brisk"));
    assert!(p.speed >= 1.25 * n.speed, "{p:?} vs {n:?}");
}

#[test]
fn stroll_is_slower() {
    let (n, p) = (neutral(), preset("stroll"));
    assert!(p.speed <= 0.8 * n.speed, "{p:?} vs {n:?}");
}

#[test]
fn tired_is_slower_with_less_arm_swing() {
    let (n, p) = (neutral(), preset("tired"));
    assert!(p.speed <= 0.85 * n.speed, "{p:?} vs {n:?}");
    assert!(p.arm_swing <= 0.75 * n.arm_swing, "{p:?} vs {n:?}");
}

#[test]
fn elderly_takes_shorter_steps() {
    let (n, p) = (neutral(), preset("elderly"));
    assert!(p.step_length <= 0.85 * n.step_length, "{p:?} vs {n:?}");
    assert!(p.cadence < n.cadence, "{p:?} vs {n:?}");
}

/// Both feet down, as a fraction of the samples from [`FROM`] on, by the one contact rule
/// (`gait_timing::point_down`) read off the trajectory's heel and toe points.
fn double_support(r: &WalkerRun) -> f64 {
    let t = r.column("t").unwrap();
    let frames = cpgwalk::human::frames(&cpgwalk::Layout::walker(), &r.data).unwrap();
    let downs = cpgwalk::human::contacts(&frames, |_, _| 0.0);
    let steady = downs.iter().zip(&t).filter(|(_, &t)| t >= FROM).map(|(d, _)| *d);
    cpgwalk::gait_timing::timing(steady).unwrap().double_support
}

#[test]
fn elderly_with_feet_keeps_both_feet_down_longer() {
    // Double support needs the feet body (point feet swap legs at once); the style is the
    // same preset on it.
    let feet = "[walker.body]\nfeet = true";
    let n = run(feet);
    let e = run(&format!("style = \"elderly\"\n{feet}"));
    assert_clean(&e, "elderly with feet");
    let (dn, de) = (double_support(&n), double_support(&e));
    eprintln!("double support with feet: neutral {dn:.3}, elderly {de:.3} ({:.2}x)", de / dn);
    assert!(dn > 0.05, "neutral with feet has no double support: {dn}");
    assert!(de >= 1.2 * dn, "elderly {de} vs neutral {dn}");
}

#[test]
fn proud_swings_the_arms_more() {
    let (n, p) = (neutral(), preset("proud"));
    assert!(p.arm_swing >= 1.15 * n.arm_swing, "{p:?} vs {n:?}");
    assert!(p.lean <= 0.0, "the trunk leans forward: {p:?}");
}

#[test]
fn sneak_is_low() {
    let (n, p) = (neutral(), preset("sneak"));
    assert!(p.hip_height <= 0.92 * n.hip_height, "{p:?} vs {n:?}");
}

#[test]
fn limps_shorten_the_favoured_stance() {
    let (l, r) = (preset("limp_left"), preset("limp_right"));
    assert!(l.stance[0] <= 0.85 * l.stance[1], "limp_left {l:?}");
    assert!(r.stance[1] <= 0.85 * r.stance[0], "limp_right {r:?}");
}

#[test]
fn march_lifts_the_knees() {
    let (n, p) = (neutral(), preset("march"));
    assert!(p.knee_peak >= 1.2 * n.knee_peak, "{p:?} vs {n:?}");
}

/// Bounce 0.5 flattens the hip's path (0.78× measured); the walk stays clean. (Not
/// monotonic: 0.75 measured 1.03×, see docs/styles.md, so only the end of the range is
/// asserted.)
#[test]
fn bounce_flattens_the_hip_path() {
    let n = neutral();
    let half = preset_knobs("bounce = 0.5");
    eprintln!("bounce: neutral {:.4} m, 0.5 {:.4} m ({:.2}x); speed {:.3} {:.3}", n.bounce, half.bounce, half.bounce / n.bounce, n.speed, half.speed);
    assert!(half.bounce <= 0.8 * n.bounce, "{half:?} vs {n:?}");
}

/// The trunk lean, measured from the hip and neck points, is the knob's angle; the head
/// stays on the torso's line. `proud` does not lean forward, `tired` and `sneak` do.
#[test]
fn trunk_lean_tilts_the_torso_and_the_head_follows() {
    for deg in [-10.0, 0.0, 20.0] {
        let r = run(&format!("[walker.style]\ntrunk_lean_deg = {deg}"));
        assert_clean(&r, "lean");
        let col = |c: &str| r.column(c).unwrap();
        let (hx, hy, nx, ny, ex, ey) = (col("hip_x"), col("hip_y"), col("neck_x"), col("neck_y"), col("head_x"), col("head_y"));
        for i in 0..hx.len() {
            let torso = (nx[i] - hx[i]).atan2(ny[i] - hy[i]);
            let neck = (ex[i] - nx[i]).atan2(ey[i] - ny[i]);
            assert!((torso - f64::to_radians(deg)).abs() < 1e-9 && (neck - torso).abs() < 1e-9, "{deg}: {torso} {neck}");
        }
    }
    let (proud, tired, sneak) = (preset("proud"), preset("tired"), preset("sneak"));
    assert!(proud.lean <= 0.0, "proud leans forward: {proud:?}");
    assert!(tired.lean >= 5f64.to_radians() && sneak.lean >= 5f64.to_radians(), "{tired:?} {sneak:?}");
}

/// Vigour: more arm swing and a higher swing knee at 0.9 than at 0.1.
#[test]
fn vigour_adds_arm_swing_and_knee_lift() {
    let (low, high) = (preset_knobs("vigour = 0.1"), preset_knobs("vigour = 0.9"));
    eprintln!("vigour: arm {:.3} / {:.3}, knee {:.3} / {:.3}, speed {:.3} / {:.3}", low.arm_swing, high.arm_swing, low.knee_peak, high.knee_peak, low.speed, high.speed);
    assert!(high.arm_swing >= 1.5 * low.arm_swing, "{high:?} vs {low:?}");
    assert!(high.knee_peak >= 1.1 * low.knee_peak, "{high:?} vs {low:?}");
}

fn preset_knobs(knobs: &str) -> Gait {
    let r = run(&format!("[walker.style]\n{knobs}"));
    assert_clean(&r, knobs);
    measure(&r)
}

#[test]
fn speed_targets_are_held_within_5_percent() {
    for v in [0.8, 1.1, 1.4, 1.7] {
        let r = run(&format!("speed = {v}"));
        assert_clean(&r, "speed");
        let g = measure(&r);
        assert!((g.speed / v - 1.0).abs() < 0.05, "target {v}: {g:?}");
    }
}

#[test]
fn cadence_targets_are_held_within_5_percent() {
    for f in [100.0, 120.0] {
        let g = measure(&run(&format!("speed = 1.2\ncadence = {f}")));
        assert!((g.cadence / f - 1.0).abs() < 0.05, "target {f}: {g:?}");
        assert!((g.speed / 1.2 - 1.0).abs() < 0.05, "target {f}: {g:?}");
    }
}

/// The speed table of `style_target` is what the walker does: every fourth entry re-measured
/// (with the test's own measure) within 1 %.
#[test]
fn speed_table_matches_the_walker() {
    for i in (0..C_TABLE.len()).step_by(4) {
        let g = measure(&run(&format!("c = {}", C_TABLE[i])));
        assert!((g.speed / SPEED_TABLE[i] - 1.0).abs() < 0.01, "c = {}: {} vs table {}", C_TABLE[i], g.speed, SPEED_TABLE[i]);
        assert!((g.cadence / CADENCE_REF - 1.0).abs() < 0.01, "c = {}: cadence {}", C_TABLE[i], g.cadence);
    }
}

/// The feet body has its own table (`style_target::FEET`): every fourth entry re-measured with
/// feet within 1 % (the c = 0.8 entry is an irregular gait, measured the same way).
#[test]
fn the_feet_speed_table_matches_the_walker() {
    let feet = cpgwalk::style_target::table(true);
    for i in (0..C_TABLE.len()).step_by(4) {
        let g = measure(&run(&format!("c = {}\n[walker.body]\nfeet = true", C_TABLE[i])));
        assert!((g.speed / feet.speed[i] - 1.0).abs() < 0.01, "c = {}: {} vs table {}", C_TABLE[i], g.speed, feet.speed[i]);
        assert!((g.cadence / feet.cadence_ref - 1.0).abs() < 0.01, "c = {}: cadence {}", C_TABLE[i], g.cadence);
    }
}

/// Regression: speed targets with feet were resolved on the point-footed table, and the feet
/// body (faster at the same `c` then) walked 1.1 m/s as about 1.45. Now within 5 % at 1.1 and
/// 1.5 m/s. Not at 0.8 or 1.9 (0.753 and 2.031 m/s, −5.9 % and +6.9 %; point feet hold them):
/// a target's tempo changes the feet gait's speed more than the table's `speed(c)·tempo`
/// assumes (about tempo^1.3), which the inverse map does not model yet.
#[test]
fn speed_targets_with_feet_are_held_within_5_percent() {
    for v in [1.1, 1.5] {
        let r = run(&format!("speed = {v}\n[walker.body]\nfeet = true"));
        assert_clean(&r, "speed with feet");
        let g = measure(&r);
        eprintln!("feet, speed target {v}: {:.3} m/s", g.speed);
        assert!((g.speed / v - 1.0).abs() < 0.05, "target {v}: {g:?}");
    }
}

#[allow(non_snake_case)]
fn levers() -> impl Strategy<Value = Levers> {
    let arr = |lo: f64, hi: f64| prop::array::uniform4(lo..hi);
    let posture = (0.0..0.5f64, 0.0..1.0f64, -0.2..0.2f64);
    (arr(0.2, 3.0), arr(0.1, 3.0), arr(0.01, 0.2), arr(0.2, 2.0), arr(0.05, 1.0), 0.1..1.0f64, -1.0..1.0f64, 0.0..0.5f64, 100.0..2000.0f64, 10.0..100.0f64, prop::array::uniform3(0.1..5.0f64), posture)
        .prop_map(|(c, b, T1, T2, M, k_f, a_f, knee_min, knee_kp, knee_kd, times, (elbow_base, bounce, trunk_lean))| Levers { c, b, T1, T2, M, k_f, a_f, knee_min, knee_kp, knee_kd, times, elbow_base, bounce, trunk_lean })
}

fn style() -> impl Strategy<Value = Style> {
    let r = |i: usize| KNOBS[i].1 .0..KNOBS[i].1 .1;
    ((r(0), r(1), r(2), r(3), r(4), r(5)), (r(6), r(7), r(8))).prop_map(|((stride, tempo, arm_swing, knee_bend_deg, knee_lift, limp), (trunk_lean_deg, bounce, vigour))| Style {
        stride,
        tempo,
        arm_swing,
        knee_bend_deg,
        knee_lift,
        limp,
        trunk_lean_deg,
        bounce,
        vigour,
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn the_default_style_is_the_identity(l in levers()) {
        prop_assert_eq!(map(&Style::default(), &l), l);
    }

    /// Tempo is a time rescaling: every time constant divided by it, inertia by its square,
    /// the knee rule's constant part kept; stride and arm swing are the amplitudes.
    #[test]
    fn the_map_rescales_time_and_amplitude(l in levers(), s in style()) {
        let o = map(&s, &l);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
        for pg in 0..4 {
            prop_assert!(close(o.T1[pg] * s.tempo, l.T1[pg]));
            prop_assert!(close(o.T2[pg] * s.tempo, l.T2[pg]));
            prop_assert!(close(o.M[pg] * s.tempo * s.tempo, l.M[pg]));
            let arm = if pg >= 2 { s.arm_swing * (1.0 + 0.8 * (s.vigour - 0.5)) } else { 1.0 };
            prop_assert!(close(o.c[pg], l.c[pg] * s.stride * arm));
        }
        // The limp lowers the favoured side's damping and raises the other's.
        let (bl, br) = (o.b[0] * s.tempo / l.b[0], o.b[1] * s.tempo / l.b[1]);
        prop_assert!(close(bl, 1.0 - 0.5 * s.limp) && close(br, 1.0 + 0.5 * s.limp));
        prop_assert!(close(o.k_f * o.a_f, l.k_f * l.a_f));
        prop_assert!(close(o.k_f * s.tempo, l.k_f * s.knee_lift * (1.0 + 0.4 * (s.vigour - 0.5))));
        prop_assert!(close(o.elbow_base, l.elbow_base * (1.0 + 1.2 * (s.vigour - 0.5))));
        prop_assert!(close(o.bounce, l.bounce * s.bounce) && close(o.trunk_lean, l.trunk_lean + s.trunk_lean_deg.to_radians()));
        prop_assert!(o.knee_min >= l.knee_min);
        for i in 0..3 {
            prop_assert!(close(o.times[i] * s.tempo, l.times[i]));
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4))]

    /// Tempo changes the cadence by its own factor and leaves the step length alone.
    #[test]
    fn tempo_scales_cadence_at_the_same_step_length(tempo in 0.65..1.45f64, stride in 0.6..1.6f64) {
        let base = measure(&run(&format!("[walker.style]\nstride = {stride}")));
        let g = measure(&run(&format!("[walker.style]\nstride = {stride}\ntempo = {tempo}")));
        prop_assert!((g.cadence / (base.cadence * tempo) - 1.0).abs() < 0.01, "{:?} vs {:?}", g, base);
        prop_assert!((g.step_length / base.step_length - 1.0).abs() < 0.02, "{:?} vs {:?}", g, base);
    }
}

#[test]
fn every_preset_is_named_and_walks() {
    assert_eq!(PRESETS.len(), 10);
    for (name, _) in PRESETS {
        let r = run(&format!("style = \"{name}\""));
        assert_clean(&r, name);
        assert!(measure(&r).speed > 0.3, "{name}");
    }
}

/// Under `auto` the controller sets the hips' `c` and `b` for the terrain, and the style keeps
/// the rest: the arms' share of `c` (arm swing) and the limp's per-side damping.
#[test]
fn auto_keeps_the_styles_arm_swing_and_limp() {
    let auto = |knobs: &str| {
        let r = run(&format!("control = \"auto\"\n[walker.style]\n{knobs}"));
        assert_clean(&r, knobs);
        measure(&r)
    };
    let (n, arms, limp) = (auto("stride = 1.0"), auto("arm_swing = 0.5"), auto("limp = 0.35"));
    assert!(arms.arm_swing <= 0.6 * n.arm_swing, "arm swing under auto {arms:?} vs {n:?}");
    assert!(limp.stance[0] <= 0.85 * limp.stance[1], "limp under auto {limp:?}");
    assert!((n.stance[0] / n.stance[1] - 1.0).abs() < 0.02, "{n:?}");
}

/// Every preset under `control = "auto"` on 5° up and down and on 0.15 × 0.30 stairs up and
/// down: the walker's guarantees hold, and it gets up and down the course.
#[test]
fn every_preset_walks_slopes_and_stairs_under_auto() {
    let courses = [
        ("up5", "[{ flat = 1.0 }, { slope = 5.0, length = 30.0 }]", 0.5),
        ("down5", "[{ flat = 1.0 }, { slope = -5.0, length = 30.0 }]", -0.5),
        ("stairs up", "[{ flat = 1.5 }, { stairs = 20, rise = 0.15, run = 0.30 }]", 2.0),
        ("stairs down", "[{ flat = 1.5 }, { stairs = 15, rise = -0.15, run = 0.30 }]", -2.2),
    ];
    for (name, _) in PRESETS {
        for (label, course, gain) in courses {
            let r = run(&format!("control = \"auto\"\nstyle = \"{name}\"\n[terrain]\ncourse = {course}"));
            let l = format!("{name} on {label}");
            assert_clean(&r, &l);
            let h = r.metrics.height_gain_m;
            assert!(if gain > 0.0 { h >= gain } else { h <= gain }, "{l}: height gain {h}");
        }
    }
}

/// Rows of a live walk of `n` steps (one row per step), with `each` run before step `i`.
fn live_rows(sim: &mut cpgwalk::Sim, n: u64, mut each: impl FnMut(&mut cpgwalk::Sim, u64)) -> Vec<Vec<f64>> {
    let mut rows = Vec::new();
    let mut row = Vec::new();
    for i in 0..n {
        each(sim, i);
        sim.step(1);
        sim.row(&mut row);
        rows.push(row.clone());
    }
    rows
}

/// The largest change of any joint angle (hips, knees, shoulders, elbows, the trunk) in one
/// step over `range` of the rows.
fn largest_joint_step(cols: &[String], rows: &[Vec<f64>], range: std::ops::Range<usize>) -> f64 {
    let names: Vec<&str> = common::JOINT_COLUMNS.iter().copied().chain(["trunk"]).collect();
    common::largest_joint_step(cols, rows, range, &names)
}

#[test]
fn a_live_style_ramp_acts_without_a_joint_jump() {
    use cpgwalk::style_spec::StyleSpec;
    let text = "duration = 12.0\ndt = 0.001\n[walker]\n";
    let mut sim = cpgwalk::Sim::from_toml(text).unwrap();
    let cols = sim.columns();
    let hx = cols.iter().position(|c| c == "hip_x").unwrap();
    let at = 4000u64;
    let rows = live_rows(&mut sim, 12000, |s, i| {
        if i == at {
            s.set_style_ramp(StyleSpec::Preset("brisk".into()), 1.0).unwrap();
        }
    });
    let speed = |a: usize, b: usize| (rows[b][hx] - rows[a][hx]) / ((b - a) as f64 * 0.001);
    let (before, after) = (speed(1000, 3999), speed(7000, 11999));
    assert!(after >= 1.25 * before, "brisk after the change: {after} vs {before}");
    // No jump: around the change no joint moves more in a step than 3× the steady walk's
    // largest per-step change (brisk is 1.15× as fast, so its steps are larger too).
    let steady = largest_joint_step(&cols, &rows, 1000..3990);
    let around = largest_joint_step(&cols, &rows, 3990..5100);
    assert!(around <= 3.0 * steady, "{around} vs steady {steady}");
    // A bad style changes nothing.
    let mut a = cpgwalk::Sim::from_toml(text).unwrap();
    let mut b = cpgwalk::Sim::from_toml(text).unwrap();
    let e = a.set_style(StyleSpec::Preset("lazy".into())).unwrap_err();
    assert_eq!(e.key(), Some("walker.style"));
    assert_eq!(live_rows(&mut a, 3000, |_, _| {}), live_rows(&mut b, 3000, |_, _| {}));
}

/// A scheduled blend neutral → tired → neutral (ramps of 1 s): tired while it lasts, no joint
/// jump (no step changes a joint by more than 3× the steady walk's largest per-step change),
/// no slip, and no extra touchdown (the feet alternate, every swing at least the minimum).
#[test]
fn a_scheduled_style_blends_without_jumps_or_extra_touchdowns() {
    let blend = "[[schedule]]\nat = 4.0\nstyle = \"tired\"\nramp = 1.0\n[[schedule]]\nat = 8.0\nstyle = \"neutral\"\nramp = 1.0";
    // The gait rules blend too: sneak's knee floor and lean are reached after the ramp.
    let sneak = run("\n[[schedule]]\nat = 3.0\nstyle = \"sneak\"\nramp = 1.0");
    assert_clean(&sneak, "blend to sneak");
    let (t, trunk, knee) = (sneak.column("t").unwrap(), sneak.column("trunk").unwrap(), sneak.column("knee_l").unwrap());
    let i = t.iter().position(|&x| x >= 6.0).unwrap();
    assert!((trunk[i] - 15f64.to_radians()).abs() < 1e-12 && trunk[0] == 0.0, "lean {} → {}", trunk[0], trunk[i]);
    assert!(knee[i..].iter().all(|&k| k >= 40f64.to_radians()), "the knee floor of 42° is not reached");
    let j = t.iter().position(|&x| x >= 3.5).unwrap();
    assert!(trunk[j] > 0.0 && trunk[j] < 15f64.to_radians(), "the lean jumps: {}", trunk[j]);
    let r = run(&format!("\n{blend}"));
    assert_clean(&r, "blend");
    let steady = run("");
    let (t, hx) = (r.column("t").unwrap(), r.column("hip_x").unwrap());
    let at = |s: f64| t.iter().position(|&x| x >= s).unwrap();
    let speed = |x: &[f64], a: f64, b: f64| (x[at(b)] - x[at(a)]) / (b - a);
    let n_hx = steady.column("hip_x").unwrap();
    assert!(speed(&hx, 5.5, 8.0) <= 0.9 * speed(&n_hx, 5.5, 8.0), "not slower while tired");
    assert!((speed(&hx, 10.0, 12.0) / speed(&n_hx, 10.0, 12.0) - 1.0).abs() < 0.05, "not back to neutral");
    let joints = ["hip_l", "hip_r", "knee_l", "knee_r", "shoulder_l", "shoulder_r", "elbow_l", "elbow_r", "trunk"];
    let largest = |run: &WalkerRun, a: usize, b: usize| {
        joints.iter().map(|j| {
            let c = run.column(j).unwrap();
            (a..b).map(|i| (c[i + 1] - c[i]).abs()).fold(0.0, f64::max)
        }).fold(0.0, f64::max)
    };
    let calm = largest(&steady, at(3.0), at(12.0) - 1);
    let moving = largest(&r, at(3.0), at(12.0) - 1);
    // (Sampled every 5 ms: the change per sample, a bound on the change per 1 ms step.)
    assert!(moving <= 3.0 * calm, "largest per-sample joint change {moving} vs steady {calm}");
    for w in r.steps.windows(2) {
        assert_ne!(w[0].foot, w[1].foot, "same foot twice at {}", w[1].t);
        assert!(w[1].t - w[0].t >= 0.15 - 1e-9, "a touchdown {} s after the last", w[1].t - w[0].t);
    }
}

/// A live blend neutral → tired → neutral and → sneak (gait rules, knee floor and lean
/// change) with `set_style_ramp(…, 1.0)`: no step changes a joint by more than 3× the steady
/// walk's largest, the stance toe never moves, and the feet alternate with every swing at least
/// the minimum (no extra touchdown).
#[test]
fn a_live_ramp_blends_gait_rules_without_jumps_slides_or_extra_touchdowns() {
    use cpgwalk::style_spec::StyleSpec;
    let text = "duration = 14.0\ndt = 0.001\n[walker]\n";
    let mut sim = cpgwalk::Sim::from_toml(text).unwrap();
    let cols = sim.columns();
    let c = |n: &str| cols.iter().position(|x| x == n).unwrap();
    let changes = [(3000u64, "tired"), (6000, "neutral"), (9000, "sneak")];
    let rows = live_rows(&mut sim, 14000, |s, i| {
        if let Some((_, name)) = changes.iter().find(|(at, _)| *at == i) {
            s.set_style_ramp(StyleSpec::Preset(name.to_string()), 1.0).unwrap();
        }
    });
    let steady = largest_joint_step(&cols, &rows, 1000..2990);
    let moving = largest_joint_step(&cols, &rows, 2990..13998);
    assert!(moving <= 3.0 * steady, "largest per-step joint change {moving} vs steady {steady}");
    let lean = rows[13000][c("trunk")];
    assert!((lean - 15f64.to_radians()).abs() < 1e-12, "sneak's lean {lean}");
    let (stance, tx, ty) = (c("stance"), [c("toe_l_x"), c("toe_r_x")], [c("toe_l_y"), c("toe_r_y")]);
    let mut last_td = 0usize;
    for i in 1001..rows.len() {
        let (a, b) = (rows[i - 1][stance] as usize, rows[i][stance] as usize);
        if a == b {
            let slide = (rows[i][tx[b]] - rows[i - 1][tx[b]]).abs().max((rows[i][ty[b]] - rows[i - 1][ty[b]]).abs());
            assert!(slide < 1e-12, "the stance toe moved {slide} m at step {i}");
        } else {
            assert!(i - last_td >= 150 || last_td == 0, "a touchdown {} steps after the last at {i}", i - last_td);
            last_td = i;
        }
    }
}

#[test]
fn a_live_speed_target_is_reached_and_a_bad_one_changes_nothing() {
    let text = "duration = 12.0\ndt = 0.001\n[walker]\n";
    let mut sim = cpgwalk::Sim::from_toml(text).unwrap();
    let hx = sim.columns().iter().position(|c| c == "hip_x").unwrap();
    let rows = live_rows(&mut sim, 12000, |s, i| {
        if i == 3000 {
            s.set_target(Some(0.9), None).unwrap();
        }
    });
    let v = (rows[11999][hx] - rows[7000][hx]) / 4.999;
    assert!((v / 0.9 - 1.0).abs() < 0.05, "speed {v}");
    let mut untouched = cpgwalk::Sim::from_toml(text).unwrap();
    let mut tried = untouched.clone();
    let e = tried.set_target(Some(9.0), None).unwrap_err();
    assert_eq!(e.key(), Some("walker.speed"));
    let e = tried.set_target(None, Some(400.0)).unwrap_err();
    assert_eq!(e.key(), Some("walker.cadence"));
    assert_eq!(live_rows(&mut tried, 3000, |_, _| {}), live_rows(&mut untouched, 3000, |_, _| {}));
}

/// A scheduled speed target (with the gait rules of the start, so tempo is the PGs' part
/// only): held within 5 % once the ramp is over; so is a scheduled cadence.
#[test]
fn scheduled_targets_are_reached() {
    for (v, f) in [(0.9, None), (1.6, None), (1.2, Some(110.0))] {
        let cad = f.map_or(String::new(), |f| format!("cadence = {f}\n"));
        let r = run(&format!("\n[[schedule]]\nat = 3.0\nspeed = {v}\n{cad}ramp = 1.0"));
        assert_clean(&r, "scheduled speed");
        let (t, hx) = (r.column("t").unwrap(), r.column("hip_x").unwrap());
        let at = |s: f64| t.iter().position(|&x| x >= s).unwrap();
        let speed = (hx[at(11.9)] - hx[at(6.0)]) / (t[at(11.9)] - t[at(6.0)]);
        assert!((speed / v - 1.0).abs() < 0.05, "target {v}: {speed}");
        if let Some(f) = f {
            let steps: Vec<_> = r.steps.iter().filter(|s| s.t >= 6.0).collect();
            let cadence = 60.0 * (steps.len() - 1) as f64 / (steps[steps.len() - 1].t - steps[0].t);
            assert!((cadence / f - 1.0).abs() < 0.05, "cadence {f}: {cadence}");
        }
    }
}
