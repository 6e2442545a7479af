//! Convergence of the fixed-step integrators against a reference run at a tiny step
//! (RK4, dt = 1/16 ms), one PG with feedback at the reference values, over 3 s.
//!
//! Errors are the largest absolute difference of any state variable (`x1, x2, v1, v2,
//! theta, omega`) at the common sample times (every 4 ms). The right-hand side is only
//! piecewise smooth (`max(x, 0)`), so RK4 cannot show its full fourth order across the kinks
//! (a step across a kink has an O(dt²) local error); the required ratios are modest.
//! Measured numbers are printed with `eprintln!`.

mod common;

use common::*;

const DURATION: f64 = 3.0;
/// Every dt used divides 1/SAMPLE_RATE = 4 ms, so all runs share their sample times.
const SAMPLE_RATE: f64 = 250.0;
const REF_DT: f64 = 0.0625e-3;
const STATE_VARS: [&str; 6] = ["x1", "x2", "v1", "v2", "theta", "omega"];

struct Traj {
    t: Vec<f64>,
    vars: Vec<Vec<f64>>,
    out: Vec<f64>,
}

fn trajectory(integrator: &'static str, dt: f64) -> Traj {
    let sim = Scenario::new(DURATION).dt(dt).sample_rate(SAMPLE_RATE).integrator(integrator).pg(Pg::new("pg")).run();
    let col = |v: &str| sim.run.column(&format!("pg.{v}")).unwrap_or_else(|| panic!("no column pg.{v}"));
    Traj { t: sim.run.column("t").unwrap(), vars: STATE_VARS.iter().map(|v| col(v)).collect(), out: col("out") }
}

/// (max state error, max θ_out error) of `a` against the reference `r`.
fn error(a: &Traj, r: &Traj) -> (f64, f64) {
    assert_eq!(a.t.len(), r.t.len(), "different numbers of samples");
    for (ta, tr) in a.t.iter().zip(&r.t) {
        assert!((ta - tr).abs() < 1e-9, "sample times differ: {ta} vs {tr}");
    }
    let max_diff = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| (p - q).abs()).fold(0.0, f64::max);
    let state = a.vars.iter().zip(&r.vars).map(|(x, y)| max_diff(x, y)).fold(0.0, f64::max);
    (state, max_diff(&a.out, &r.out))
}

fn err(integrator: &'static str, dt: f64, r: &Traj) -> f64 {
    let (e, eo) = error(&trajectory(integrator, dt), r);
    eprintln!("{integrator:>5} dt = {:>6.4} ms: max state error {e:.3e}, max theta_out error {eo:.3e}", dt * 1e3);
    e
}

#[test]
fn rk4_and_euler_converge_at_their_orders() {
    let r = trajectory("rk4", REF_DT);
    // How good the reference itself is: the error of a run at twice its step (1/8 ms)
    // bounds the reference's own error (about 1/4 of it at second order).
    let e_ref = err("rk4", 2.0 * REF_DT, &r);

    let rk4_4 = err("rk4", 4e-3, &r);
    let rk4_2 = err("rk4", 2e-3, &r);
    let rk4_1 = err("rk4", 1e-3, &r);
    let rk4_05 = err("rk4", 0.5e-3, &r);
    let eu_2 = err("euler", 2e-3, &r);
    let eu_1 = err("euler", 1e-3, &r);
    let eu_05 = err("euler", 0.5e-3, &r);

    let order = |a: f64, b: f64| (a / b).log2();
    eprintln!("rk4 observed orders: 4->2 ms {:.3}, 2->1 ms {:.3}, 1->0.5 ms {:.3}", order(rk4_4, rk4_2), order(rk4_2, rk4_1), order(rk4_1, rk4_05));
    eprintln!("rk4 error ratio 4 ms / 0.5 ms: {:.1}", rk4_4 / rk4_05);
    eprintln!("euler / rk4 error at 1 ms: {:.1}", eu_1 / rk4_1);
    eprintln!("euler observed orders: 2->1 ms {:.3}, 1->0.5 ms {:.3}", order(eu_2, eu_1), order(eu_1, eu_05));

    // The test's own sanity: the reference must be much better than the finest run measured.
    assert!(e_ref < 0.1 * rk4_05, "reference run not accurate enough: {e_ref:.3e} at 1/8 ms vs rk4 at 0.5 ms {rk4_05:.3e}");
    assert!(rk4_4 / rk4_05 >= 20.0, "rk4: error at 0.5 ms ({rk4_05:.3e}) is not 20x smaller than at 4 ms ({rk4_4:.3e})");
    assert!(eu_1 / rk4_1 >= 100.0, "rk4 at 1 ms ({rk4_1:.3e}) is not 100x more accurate than euler at 1 ms ({eu_1:.3e})");
    for (label, p) in [("2->1 ms", order(eu_2, eu_1)), ("1->0.5 ms", order(eu_1, eu_05))] {
        assert!((p - 1.0).abs() <= 0.3, "euler observed order {label} is {p:.3}, expected 1 ± 0.3");
    }
}
