//! Convergence of the fixed-step integrators, measured against an independent integrator
//! written here in test code from docs/model.md §1–2 (not the library's RK4), one PG with
//! feedback at the reference values.
//!
//! - The library's RK4 agrees with the independent RK4 at the same step to round-off.
//! - Over 3 s (errors at the common sample times every 4 ms, largest absolute difference of
//!   any state variable) against the independent RK4 at dt = 1/16 ms: the right-hand side is
//!   only piecewise smooth (`max(x, 0)`), so RK4 shows about second order across the kinks
//!   (a step across a kink has an O(dt²) local error); the criteria there are modest.
//! - Over a short stretch where no rectifier changes sign (the right-hand side is smooth
//!   there), RK4 must show its fourth order: halving dt divides the error by at least 12.
//!   A second-order method (Heun, here in test code) fails this criterion (it gets about 4).
//!
//! Measured numbers are printed with `eprintln!`.

mod common;

use common::*;

const DURATION: f64 = 3.0;
/// Every dt used divides 1/SAMPLE_RATE = 4 ms, so all runs share their sample times.
const SAMPLE_RATE: f64 = 250.0;
const REF_DT: f64 = 0.0625e-3;
const STATE_VARS: [&str; 6] = ["x1", "x2", "v1", "v2", "theta", "omega"];
/// The initial state of every run here: `x1, x2, v1, v2, theta, omega`, given explicitly
/// so that the independent integrator starts where the library does.
const INIT: [f64; 6] = [0.1, 0.0, 0.0, 0.0, 0.0, 0.0];
/// A start with every rectified quantity (`x1`, `x2`, `f = theta`) well positive; over
/// [`SMOOTH_DURATION`] none changes sign, so the right-hand side is smooth.
const SMOOTH_INIT: [f64; 6] = [1.0, 0.8, 0.0, 0.0, 0.3, 0.0];
const SMOOTH_DURATION: f64 = 0.01;

/// Sample times and the six state variables at each.
struct Traj {
    t: Vec<f64>,
    vars: Vec<Vec<f64>>,
}

// ---------------------------------------------------------------------------------------
// The independent implementation: docs/model.md §1–2 written out directly, reference values
// T1 = 0.05, T2 = 0.6, B = 2.5, W = 2, c = 1, M = 0.2, k = 5, b = 1, feedback f = theta,
// no inputs from other PGs.

const T1: f64 = 0.05;
const T2: f64 = 0.6;
const B: f64 = 2.5;
const W: f64 = 2.0;
const C: f64 = 1.0;
const M: f64 = 0.2;
const K: f64 = 5.0;
const BD: f64 = 1.0;

fn pos(x: f64) -> f64 {
    if x > 0.0 {
        x
    } else {
        0.0
    }
}

/// d/dt of `[x1, x2, v1, v2, theta, omega]`.
fn rhs(s: &[f64; 6]) -> [f64; 6] {
    let [x1, x2, v1, v2, theta, omega] = *s;
    let (y1, y2) = (pos(x1), pos(x2));
    let f = theta;
    let (f_pos, f_neg) = (pos(f), -f.min(0.0));
    [
        (-x1 - B * v1 - W * y2 - f_pos + C) / T1,
        (-x2 - B * v2 - W * y1 - f_neg + C) / T1,
        (-v1 + y1) / T2,
        (-v2 + y2) / T2,
        omega,
        (K * ((y1 - y2) - theta) - BD * omega) / M,
    ]
}

fn axpy(s: &[f64; 6], h: f64, d: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|i| s[i] + h * d[i])
}

/// One classical RK4 step.
fn rk4_step(s: &[f64; 6], h: f64) -> [f64; 6] {
    let k1 = rhs(s);
    let k2 = rhs(&axpy(s, h / 2.0, &k1));
    let k3 = rhs(&axpy(s, h / 2.0, &k2));
    let k4 = rhs(&axpy(s, h, &k3));
    std::array::from_fn(|i| s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

/// One step of Heun's method (explicit trapezoid): second order.
fn heun_step(s: &[f64; 6], h: f64) -> [f64; 6] {
    let k1 = rhs(s);
    let k2 = rhs(&axpy(s, h, &k1));
    std::array::from_fn(|i| s[i] + h / 2.0 * (k1[i] + k2[i]))
}

/// Integrates from `init` with `step` at `dt` for `duration`, sampling every `1/rate` s
/// (including t = 0); `every` is how many steps fall in one sample period.
fn independent(step: fn(&[f64; 6], f64) -> [f64; 6], init: [f64; 6], dt: f64, duration: f64, rate: f64) -> Traj {
    let n = (duration / dt).round() as usize;
    let every = (1.0 / (rate * dt)).round() as usize;
    let mut s = init;
    let mut traj = Traj { t: vec![0.0], vars: init.iter().map(|&v| vec![v]).collect() };
    for i in 1..=n {
        s = step(&s, dt);
        if i % every == 0 {
            traj.t.push(i as f64 * dt);
            for (col, v) in traj.vars.iter_mut().zip(s) {
                col.push(v);
            }
        }
    }
    traj
}

// ---------------------------------------------------------------------------------------

/// The library's run of the same PG: `integrator` at `dt` from `init`.
fn library(integrator: &'static str, init: [f64; 6], dt: f64, duration: f64, rate: f64) -> Traj {
    let mut pg = Pg::new("pg");
    for (key, v) in STATE_VARS.iter().zip(init) {
        pg = pg.init(key, v);
    }
    let sim = Scenario::new(duration).dt(dt).sample_rate(rate).integrator(integrator).pg(pg).run();
    let col = |v: &str| sim.run.column(&format!("pg.{v}")).unwrap_or_else(|| panic!("no column pg.{v}"));
    Traj { t: sim.run.column("t").unwrap(), vars: STATE_VARS.iter().map(|v| col(v)).collect() }
}

/// Largest absolute difference of any state variable at the common sample times.
fn error(a: &Traj, r: &Traj) -> f64 {
    assert_eq!(a.t.len(), r.t.len(), "different numbers of samples");
    for (ta, tr) in a.t.iter().zip(&r.t) {
        assert!((ta - tr).abs() < 1e-9, "sample times differ: {ta} vs {tr}");
    }
    let max_diff = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| (p - q).abs()).fold(0.0, f64::max);
    a.vars.iter().zip(&r.vars).map(|(x, y)| max_diff(x, y)).fold(0.0, f64::max)
}

#[test]
fn library_rk4_agrees_with_an_independent_rk4() {
    // The README: "agrees with an independent implementation to 1.8e-15".
    let lib = library("rk4", INIT, 1e-3, DURATION, SAMPLE_RATE);
    let ind = independent(rk4_step, INIT, 1e-3, DURATION, SAMPLE_RATE);
    let e = error(&lib, &ind);
    let scale = lib.vars.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    eprintln!("library rk4 vs independent rk4, dt = 1 ms, 3 s: max state difference {e:.3e} (largest |value| {scale:.3})");
    // Both sum the same terms in a different order: round-off only (measured 1.8e-15).
    assert!(e <= 2e-14, "library RK4 differs from the independent RK4 by {e:.3e}");
    // The test's own sanity: the run really oscillates (the comparison is not of zeros).
    assert!(scale > 0.3, "the PG did not move: largest |value| {scale}");
}

fn err(integrator: &'static str, dt: f64, r: &Traj) -> f64 {
    let e = error(&library(integrator, INIT, dt, DURATION, SAMPLE_RATE), r);
    eprintln!("{integrator:>5} dt = {:>6.4} ms: max state error {e:.3e}", dt * 1e3);
    e
}

#[test]
fn rk4_and_euler_converge_at_their_orders() {
    let r = independent(rk4_step, INIT, REF_DT, DURATION, SAMPLE_RATE);
    // How good the reference itself is: the independent RK4 at twice its step (1/8 ms)
    // bounds the reference's own error.
    let e_ref = error(&independent(rk4_step, INIT, 2.0 * REF_DT, DURATION, SAMPLE_RATE), &r);
    eprintln!("reference (independent rk4, 1/16 ms) vs 1/8 ms: {e_ref:.3e}");

    let rk4_4 = err("rk4", 4e-3, &r);
    let rk4_2 = err("rk4", 2e-3, &r);
    let rk4_1 = err("rk4", 1e-3, &r);
    let rk4_05 = err("rk4", 0.5e-3, &r);
    let eu_2 = err("euler", 2e-3, &r);
    let eu_1 = err("euler", 1e-3, &r);
    let eu_05 = err("euler", 0.5e-3, &r);
    let heun_1 = error(&independent(heun_step, INIT, 1e-3, DURATION, SAMPLE_RATE), &r);

    let order = |a: f64, b: f64| (a / b).log2();
    eprintln!("rk4 observed orders: 4->2 ms {:.3}, 2->1 ms {:.3}, 1->0.5 ms {:.3}", order(rk4_4, rk4_2), order(rk4_2, rk4_1), order(rk4_1, rk4_05));
    eprintln!("rk4 error ratio 4 ms / 0.5 ms: {:.1}", rk4_4 / rk4_05);
    eprintln!("euler / rk4 error at 1 ms: {:.1}; heun (2nd order, test code) / rk4 at 1 ms: {:.1}", eu_1 / rk4_1, heun_1 / rk4_1);
    eprintln!("euler observed orders: 2->1 ms {:.3}, 1->0.5 ms {:.3}", order(eu_2, eu_1), order(eu_1, eu_05));

    // The test's own sanity: the reference must be much better than the finest run measured.
    assert!(e_ref < 0.1 * rk4_05, "reference run not accurate enough: {e_ref:.3e} at 1/8 ms vs rk4 at 0.5 ms {rk4_05:.3e}");
    assert!(rk4_4 / rk4_05 >= 20.0, "rk4: error at 0.5 ms ({rk4_05:.3e}) is not 20x smaller than at 4 ms ({rk4_4:.3e})");
    assert!(eu_1 / rk4_1 >= 100.0, "rk4 at 1 ms ({rk4_1:.3e}) is not 100x more accurate than euler at 1 ms ({eu_1:.3e})");
    for (label, p) in [("2->1 ms", order(eu_2, eu_1)), ("1->0.5 ms", order(eu_1, eu_05))] {
        assert!((p - 1.0).abs() <= 0.3, "euler observed order {label} is {p:.3}, expected 1 ± 0.3");
    }
}

/// Halving dt must divide the error by at least this much on the smooth stretch: fourth
/// order gives 16, second order 4.
const SMOOTH_RATIO: f64 = 12.0;

#[test]
fn rk4_is_fourth_order_where_the_model_is_smooth() {
    let rate = 1.0 / SMOOTH_DURATION;
    let r = independent(rk4_step, SMOOTH_INIT, REF_DT / 16.0, SMOOTH_DURATION, rate);
    // The test's own sanity: no rectified quantity changes sign on the stretch (checked on a
    // fine run sampled at every step), so the right-hand side is smooth there.
    let fine = independent(rk4_step, SMOOTH_INIT, REF_DT, SMOOTH_DURATION, 1.0 / REF_DT);
    for (name, col) in [("x1", &fine.vars[0]), ("x2", &fine.vars[1]), ("theta", &fine.vars[4])] {
        let lo = col.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(lo > 0.05, "{name} comes down to {lo} on the smooth stretch");
    }
    let dts = [2e-3, 1e-3, 0.5e-3, 0.25e-3];
    let lib: Vec<f64> = dts.iter().map(|&dt| error(&library("rk4", SMOOTH_INIT, dt, SMOOTH_DURATION, rate), &r)).collect();
    let heun: Vec<f64> = dts.iter().map(|&dt| error(&independent(heun_step, SMOOTH_INIT, dt, SMOOTH_DURATION, rate), &r)).collect();
    let ratios = |e: &[f64]| e.windows(2).map(|w| w[0] / w[1]).collect::<Vec<f64>>();
    let (lib_r, heun_r) = (ratios(&lib), ratios(&heun));
    eprintln!("smooth stretch, dt 2/1/0.5/0.25 ms: library rk4 errors {lib:?}, ratios {lib_r:.2?}; heun errors {heun:?}, ratios {heun_r:.2?}");
    // The reference is good enough to see the finest run's error.
    let e_ref = error(&independent(rk4_step, SMOOTH_INIT, REF_DT / 8.0, SMOOTH_DURATION, rate), &r);
    assert!(e_ref < 0.01 * lib[lib.len() - 1], "reference error {e_ref:.3e} vs finest rk4 {:.3e}", lib[lib.len() - 1]);
    for (i, q) in lib_r.iter().enumerate() {
        assert!(*q >= SMOOTH_RATIO, "library rk4: halving dt from {} ms divided the error by {q:.2}, not {SMOOTH_RATIO}", dts[i] * 1e3);
    }
    // The criterion can fail: a second-order method does not meet it.
    assert!(heun_r.iter().all(|q| *q < SMOOTH_RATIO), "heun (second order) passes the fourth-order criterion: {heun_r:?}");
}
