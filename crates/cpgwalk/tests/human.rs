//! The human measures and gait-cycle curves on synthetic walks whose values are known from the
//! formulas that draw them (not from the code under test): a walker-layout row per millisecond
//! with every point placed by hand.

use cpgwalk::gait_cycle::{gait_cycle, PERCENTS};
use cpgwalk::human::{measures, Measures};
use cpgwalk::layout::Layout;
use cpgwalk::vec2::Vec2;
use proptest::prelude::*;
use std::f64::consts::PI;

const DT: f64 = 0.001;
const STRIDE_S: f64 = 1.0;
const DURATION_S: f64 = 6.5;
const STEADY_FROM: f64 = 0.9;

/// A synthetic gait: each foot down for `stance` of the stride, the right half a stride after
/// the left; `feet` = false draws point feet (heel = ankle = toe, placed on their own).
#[derive(Clone, Copy)]
struct Gait {
    stance: f64,
    feet: bool,
}

fn rot(v: Vec2, a: f64) -> Vec2 {
    Vec2::new(v.x * a.cos() - v.y * a.sin(), v.x * a.sin() + v.y * a.cos())
}

/// Thigh (+ forward) of a leg at stride phase `p`: 10° + 20° cos 2πp (peaks +30°, −10°).
fn thigh(p: f64) -> f64 {
    (10.0 + 20.0 * (2.0 * PI * p).cos()).to_radians()
}

/// Knee flexion: a 15° bump over the first half of stance (peak 20°), 55° over swing (peak 60°).
fn knee(g: Gait, p: f64) -> f64 {
    let h = g.stance / 2.0;
    let k = if p < h { 5.0 + 15.0 * (PI * p / h).sin() } else if p < g.stance { 5.0 } else { 5.0 + 55.0 * (PI * (p - g.stance) / (1.0 - g.stance)).sin() };
    k.to_radians()
}

/// Ankle: −5° + 10° sin 2πp (peaks +5°, −15°).
fn ankle(p: f64) -> f64 {
    (-5.0 + 10.0 * (2.0 * PI * p).sin()).to_radians()
}

/// Toe height in swing at swing fraction `s`: 15 mm at mid swing, 55 mm at a quarter and three.
fn toe_height(s: f64) -> f64 {
    0.015 + 0.04 * (1.0 - (4.0 * PI * s).cos()) / 2.0
}

fn set(l: &Layout, row: &mut [f64], name: &str, p: Vec2) {
    row[l.index(&format!("{name}_x")).unwrap()] = p.x;
    row[l.index(&format!("{name}_y")).unwrap()] = p.y;
}

fn leg(g: Gait, l: &Layout, row: &mut [f64], side: &str, hip: Vec2, u: f64) {
    let (k, p) = (u.floor(), u - u.floor());
    let knee_p = hip + Vec2::down_at(thigh(p)) * 0.45;
    let shank = Vec2::down_at(thigh(p) - knee(g, p));
    let ankle_p = knee_p + shank * 0.45;
    let foot = rot(shank, PI / 2.0 + ankle(p)) * if g.feet { 0.2 } else { 0.0 };
    let (heel, toe) = if p < g.stance {
        let heel = Vec2::new(1.2 * k, 0.0);
        (heel, heel + foot)
    } else {
        let s = (p - g.stance) / (1.0 - g.stance);
        let toe = Vec2::new(1.2 * k + 0.3 + 2.0 * s, toe_height(s));
        (toe - foot, toe)
    };
    set(l, row, &format!("knee_{side}"), knee_p);
    set(l, row, &format!("ankle_{side}"), if g.feet { ankle_p } else { toe });
    set(l, row, &format!("heel_{side}"), heel);
    set(l, row, &format!("toe_{side}"), toe);
}

/// The rows of a walk: the hip at 1.2 m/s climbing 5 cm per metre with a 2 cm bob at twice
/// the stride rate (so 4 cm within any stride once the climb is taken out); the upper arms
/// swing ±15° (a 30° range).
fn rows(g: Gait) -> (Layout, Vec<f64>) {
    let l = Layout::walker();
    let n = (DURATION_S / DT) as usize;
    let mut data = vec![0.0; (n + 1) * l.len()];
    for (i, row) in data.chunks_exact_mut(l.len()).enumerate() {
        let t = i as f64 * DT;
        row[l.index("t").unwrap()] = t;
        let x = 1.2 * t;
        let hip = Vec2::new(x, 0.9 + 0.02 * (4.0 * PI * t / STRIDE_S).cos() + 0.05 * x);
        let neck = hip + Vec2::new(0.0, 0.6);
        set(&l, row, "hip", hip);
        set(&l, row, "neck", neck);
        for (side, shift) in [("l", 0.0), ("r", 0.5)] {
            let u = t / STRIDE_S + shift;
            leg(g, &l, row, side, hip, u);
            set(&l, row, &format!("elbow_{side}"), neck + Vec2::down_at((15.0 * (2.0 * PI * u).sin()).to_radians()) * 0.3);
        }
    }
    (l, data)
}

fn measured(g: Gait) -> Measures {
    let (l, data) = rows(g);
    measures(&l, &data, STEADY_FROM, |_, _| 0.0)
}

fn near(got: Option<f64>, want: f64, tol: f64, what: &str) {
    let v = got.unwrap_or_else(|| panic!("{what} is null"));
    assert!((v - want).abs() <= tol, "{what}: {v} (want {want} ± {tol})");
}

#[test]
fn measures_of_a_walk_with_feet_are_the_drawn_values() {
    let m = measured(Gait { stance: 0.6, feet: true });
    near(m.double_support_fraction, 0.2, 0.005, "double_support_fraction");
    near(m.stance_fraction, 0.6, 0.005, "stance_fraction");
    near(m.knee_peak_swing_deg, 60.0, 0.05, "knee_peak_swing_deg");
    near(m.knee_peak_stance_deg, 20.0, 0.05, "knee_peak_stance_deg");
    near(m.hip_flexion_peak_deg, 30.0, 0.05, "hip_flexion_peak_deg");
    near(m.hip_extension_peak_deg, -10.0, 0.05, "hip_extension_peak_deg");
    near(m.ankle_dorsiflexion_peak_deg, 5.0, 0.05, "ankle_dorsiflexion_peak_deg");
    near(m.ankle_plantarflexion_peak_deg, -15.0, 0.05, "ankle_plantarflexion_peak_deg");
    near(m.arm_swing_deg, 30.0, 0.05, "arm_swing_deg");
    near(m.toe_clearance_min_m, 0.015, 1e-4, "toe_clearance_min_m");
    near(m.hip_vertical_excursion_m, 0.04, 2e-4, "hip_vertical_excursion_m");
}

#[test]
fn point_feet_have_no_double_support_and_no_ankle() {
    let m = measured(Gait { stance: 0.5, feet: false });
    near(m.double_support_fraction, 0.0, 0.005, "double_support_fraction");
    near(m.stance_fraction, 0.5, 0.005, "stance_fraction");
    assert_eq!(m.ankle_dorsiflexion_peak_deg, None);
    assert_eq!(m.ankle_plantarflexion_peak_deg, None);
    near(m.hip_flexion_peak_deg, 30.0, 0.05, "hip_flexion_peak_deg");
}

#[test]
fn too_short_a_walk_measures_nothing() {
    let (l, data) = rows(Gait { stance: 0.6, feet: true });
    assert_eq!(measures(&l, &data, DURATION_S - 0.5, |_, _| 0.0), Measures::default());
    assert_eq!(measures(&Layout { columns: Vec::new(), pose: Vec::new() }, &[], 0.0, |_, _| 0.0), Measures::default());
}

#[test]
fn a_foot_on_raised_ground_is_down_by_that_ground() {
    // The same walk 0.3 m higher: on flat ground at 0 no foot is ever down; on ground at 0.3 m
    // it is the same walk.
    let (l, mut data) = rows(Gait { stance: 0.6, feet: true });
    for row in data.chunks_exact_mut(l.len()) {
        for c in l.columns.iter().enumerate().filter(|(_, c)| c.name.ends_with("_y")).map(|(i, _)| i) {
            row[c] += 0.3;
        }
    }
    assert_eq!(measures(&l, &data, STEADY_FROM, |_, _| 0.0).stance_fraction, None);
    near(measures(&l, &data, STEADY_FROM, |_, _| 0.3).double_support_fraction, 0.2, 0.005, "double support on raised ground");
}

#[test]
fn the_gait_cycle_follows_the_drawn_curves() {
    let g = Gait { stance: 0.6, feet: true };
    let (l, data) = rows(g);
    let c = gait_cycle(&l, &data, STEADY_FROM, |_, _| 0.0).expect("a cycle");
    assert_eq!(c.strides, 5);
    assert_eq!(c.hip.mean.len(), PERCENTS);
    for (i, pct) in (0..PERCENTS).map(|i| (i, i as f64 / 100.0)) {
        // Touchdown is detected up to two frames late: the value must lie within what the drawn
        // curve takes over two milliseconds of phase around the percent.
        let close = |got: f64, f: &dyn Fn(f64) -> f64, what: &str| {
            let around: Vec<f64> = (-20..=20).map(|k| f((pct + k as f64 * 1e-4).rem_euclid(1.0)).to_degrees()).collect();
            let (lo, hi) = around.iter().fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
            assert!(got >= lo - 0.01 && got <= hi + 0.01, "{what} at {i}%: {got} not in {lo}..{hi}");
        };
        close(c.hip.mean[i], &thigh, "hip");
        close(c.knee.mean[i], &|p| knee(g, p), "knee");
        close(c.ankle.as_ref().unwrap().mean[i], &ankle, "ankle");
        assert!(c.hip.sd[i] < 0.2 && c.knee.sd[i] < 0.2, "identical strides have no spread ({i}%)");
    }
    assert!(gait_cycle(&l, &rows(Gait { stance: 0.5, feet: false }).1, STEADY_FROM, |_, _| 0.0).unwrap().ankle.is_none());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    /// Stance = 50 % + half the double support, for any stance share from 0.52 to 0.7.
    #[test]
    fn stance_and_double_support_follow_the_overlap(stance in 0.52f64..0.7) {
        let m = measured(Gait { stance, feet: true });
        let (ds, st) = (m.double_support_fraction.unwrap(), m.stance_fraction.unwrap());
        prop_assert!((ds - 2.0 * (stance - 0.5)).abs() <= 0.005, "double support {} for stance {}", ds, stance);
        prop_assert!((st - stance).abs() <= 0.005, "stance {} for {}", st, stance);
        prop_assert!((m.knee_peak_swing_deg.unwrap() - 60.0).abs() < 0.05);
    }
}
