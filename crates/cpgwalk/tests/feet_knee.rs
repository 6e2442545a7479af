//! The stance knee in late single support with feet (issue 10, item 4; docs/feet.md, "Session
//! 7"): people keep the stance knee near 5–15° in terminal stance and vault over it, the heel
//! rising; the feet gait's knee yield flexed it to about 40° before the other heel struck.
//! `[walker.body] stance_knee_max_deg` bounds it. Measured from the trajectory's points.

use cpgwalk::walker_run::{run_walker, WalkerRun};
use cpgwalk::Compiled;

/// The Fig. 8 walk with feet (200 samples/s), with `stance_knee_max_deg = bound` if given
/// (and then 26° of swing dorsiflexion, the feet body's defaults), else with the bound off
/// (180°) and session 6's 20° of swing dorsiflexion.
fn fig8_with_feet(bound: Option<f64>) -> WalkerRun {
    walk_with_feet("paper/fig08_flat_arms.toml", bound)
}

/// A scenario of `scenarios/` with feet, with `stance_knee_max_deg = bound` (and 26° of swing
/// dorsiflexion) if given, else with the bound off (and 20° of swing dorsiflexion).
fn walk_with_feet(path: &str, bound: Option<f64>) -> WalkerRun {
    let base = std::fs::read_to_string(format!("{}/../../scenarios/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let key = match bound {
        Some(b) => format!("\nstance_knee_max_deg = {b}\nswing_dorsiflexion_deg = 26"),
        None => "\nstance_knee_max_deg = 180\nswing_dorsiflexion_deg = 20".to_string(),
    };
    let text = if base.contains("feet = false") { base.replace("feet = false", &format!("feet = true{key}")) } else { format!("{base}\n[walker.body]\nfeet = true{key}\n") };
    let (_s, c) = cpgwalk::compile_scenario_toml(&text).unwrap();
    let Compiled::Walker(m) = c else { panic!("not a walker") };
    run_walker(&m, |_, _| {}).unwrap()
}

/// Angle of `a → b` from the downward vertical, + forward, degrees.
fn from_down(a: (f64, f64), b: (f64, f64)) -> f64 {
    (b.0 - a.0).atan2(a.1 - b.1).to_degrees()
}

/// What a walk measures from its points, t ≥ 2 s.
#[derive(Debug)]
struct Knee {
    /// Largest stance knee flexion (the leg the `stance` column names), degrees.
    stance_max: f64,
    /// The stance knee's flexion in the sample before each other heel strike, degrees.
    at_strike: Vec<f64>,
    /// Most extended thigh (from the vertical), degrees.
    thigh_min: f64,
    /// Largest change of a thigh's angle between two samples, degrees.
    thigh_step: f64,
    /// Slowest forward speed of the hip between two samples, m/s.
    hip_slowest: f64,
}

fn knee(r: &WalkerRun) -> Knee {
    let col = |n: &str| r.column(n).unwrap();
    let (t, stance, hx, hy) = (col("t"), col("stance"), col("hip_x"), col("hip_y"));
    let p = |n: &str, s: &str, i: usize| (col(&format!("{n}_{s}_x"))[i], col(&format!("{n}_{s}_y"))[i]);
    let mut k = Knee { stance_max: f64::NEG_INFINITY, at_strike: vec![], thigh_min: f64::INFINITY, thigh_step: 0.0, hip_slowest: f64::INFINITY };
    let flex = |s: &str, i: usize| from_down((hx[i], hy[i]), p("knee", s, i)) - from_down(p("knee", s, i), p("ankle", s, i));
    for i in (1..t.len()).filter(|&i| t[i] >= 2.0) {
        let s = ["l", "r"][stance[i] as usize];
        k.stance_max = k.stance_max.max(flex(s, i));
        if stance[i] != stance[i - 1] {
            k.at_strike.push(flex(["l", "r"][stance[i - 1] as usize], i - 1));
        }
        for s in ["l", "r"] {
            let th = |j: usize| from_down((hx[j], hy[j]), p("knee", s, j));
            k.thigh_min = k.thigh_min.min(th(i));
            k.thigh_step = k.thigh_step.max((th(i) - th(i - 1)).abs());
        }
        k.hip_slowest = k.hip_slowest.min((hx[i] - hx[i - 1]) / (t[i] - t[i - 1]));
    }
    k
}

/// With `stance_knee_max_deg = 20` the stance knee stays at most about 20° up to the other
/// heel strike (the knee rule's target capped, the yield bounded, the thigh extending past
/// its PG instead), where without it the knee yields to about 40°; the hip still never stops
/// or goes back, the carrying point never slides, and the trailing thigh does not jump at the
/// heel strike (the extension is carried into it). Measured: at the other heel strike
/// 38.1–39.9° without, 18.8–19.3° with; the largest stance knee 23.0° with (the loading
/// response); the thigh extends to −18.5° (−12.9° without); the hip never slower than
/// 0.48 m/s (0.49 without).
#[test]
fn a_stance_knee_bound_keeps_the_knee_straight_until_the_other_heel_strike() {
    let (off, on) = (fig8_with_feet(None), fig8_with_feet(Some(20.0)));
    let (a, b) = (knee(&off), knee(&on));
    let range = |v: &[f64]| v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| (lo.min(x), hi.max(x)));
    eprintln!("without: {:?} at strikes {:?}\nwith 20°: {:?} at strikes {:?}", a, range(&a.at_strike), b, range(&b.at_strike));
    assert!(a.at_strike.len() >= 10 && b.at_strike.len() >= 10);
    // The premise: without the bound the knee yields far past 20° before the other heel lands.
    assert!(range(&a.at_strike).0 > 35.0, "without the bound the stance knee at the other heel strike {:?}", range(&a.at_strike));
    assert!(range(&b.at_strike).1 <= 20.5, "with the bound the stance knee at the other heel strike {:?}", range(&b.at_strike));
    assert!(b.stance_max <= 23.5, "with the bound the stance knee reaches {}°", b.stance_max);
    assert!(b.thigh_min < a.thigh_min - 3.0, "the thigh extends further: {} vs {}", b.thigh_min, a.thigh_min);
    // Reached 1.63° in 5 ms (the trailing thigh swinging forward as its extension eases out;
    // 0.68° without the bound). Dropping the extension's rest at toe off made the thigh jump
    // 4.9°.
    assert!(b.thigh_step <= 2.0, "a thigh jumped {}° between samples", b.thigh_step);
    assert!(b.hip_slowest > 0.4, "the hip slowed to {} m/s", b.hip_slowest);
    // The start: the first heel strike within 0.5 s (0.36 s; 1.33 s before the bound waited
    // for the walk's speed, the hip creeping over a hovering swing foot).
    let (t, stance) = (on.column("t").unwrap(), on.column("stance").unwrap());
    let first = (1..t.len()).find(|&i| stance[i] != stance[i - 1]).map(|i| t[i]).unwrap();
    assert!(first <= 0.5, "the first heel strike at {first} s");
    let m = &on.metrics;
    assert!(!m.stalled && m.max_stance_slip_m < 1e-9 && m.max_backward_travel_m_per_step < 1e-9 && m.max_penetration_m < 1e-9, "{m:?}");
}


/// Downhill 5° (`terrain/downhill_5deg`) and rough ground (`terrain/rough`) with feet: with
/// `stance_knee_max_deg = 20` the stance knee stays within issue 10's slope and rough-ground
/// bound (35°) — the step-down yield is capped too, the thigh's extension lowering the hip
/// instead — where without it the knee reaches 49°. Clean: no stall, slip, backward travel or
/// point in the ground. Measured (26° of swing dorsiflexion, as on flat ground): downhill
/// 22.6° (49.0° without), 10.8 m walked (11.6); rough 26.1° (49.0°), 11.6 m (11.8).
#[test]
fn a_stance_knee_bound_keeps_the_knee_within_the_slope_bound_downhill_and_on_rough_ground() {
    for path in ["terrain/downhill_5deg.toml", "terrain/rough.toml"] {
        let (a, b) = (knee(&walk_with_feet(path, None)), walk_with_feet(path, Some(20.0)));
        let kb = knee(&b);
        eprintln!("{path}: without {:.1}°, with 20° {:.1}°, {:.2} m", a.stance_max, kb.stance_max, b.metrics.distance_m);
        assert!(a.stance_max > 35.0, "{path}: without the bound the stance knee {}°", a.stance_max);
        assert!(kb.stance_max <= 35.0, "{path}: with the bound the stance knee {}°", kb.stance_max);
        let m = &b.metrics;
        assert!(!m.stalled && m.distance_m > 6.0 && m.max_stance_slip_m < 1e-9 && m.max_backward_travel_m_per_step < 1e-9 && m.max_penetration_m < 1e-3, "{path}: {m:?}");
    }
}

/// Regression (merge of session 7): `WalkerState::reset` left the thigh extensions of the
/// bound's last step in place, so a reset walk with the bound started from a stale extension.
/// A reset in mid-stride must walk the same rows as a fresh start.
#[test]
fn a_reset_walk_with_the_bound_repeats_the_fresh_walk() {
    let base = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/paper/fig08_flat_arms.toml")).unwrap();
    let text = base.replace("feet = false", "feet = true\nstance_knee_max_deg = 20\nswing_dorsiflexion_deg = 26");
    assert!(text.contains("stance_knee_max_deg"), "the Fig. 8 file sets feet = false");
    let mut sim = cpgwalk::Sim::from_toml(&text).unwrap();
    let walk = |sim: &mut cpgwalk::Sim| {
        let (mut all, mut row) = (Vec::new(), Vec::new());
        for _ in 0..2500 {
            sim.step(1);
            sim.row(&mut row);
            all.extend_from_slice(&row);
        }
        all
    };
    let fresh = walk(&mut sim);
    // Stop where the extension is not zero, so the test can fail.
    let mut stopped_extended = false;
    for _ in 0..3000 {
        sim.step(1);
        let cpgwalk::Sim::Walker { state, .. } = &sim else { panic!("a walker") };
        if state.stance_extension != 0.0 || state.trail_extension != 0.0 {
            stopped_extended = true;
            break;
        }
    }
    assert!(stopped_extended, "the bound never extended a thigh in 2.5–5.5 s");
    sim.reset();
    assert_eq!(walk(&mut sim), fresh);
}
