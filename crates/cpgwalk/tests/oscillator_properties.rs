//! Properties of a single pattern generator (model-notes §1–2): reference frequencies and
//! amplitude, scaling with `c`, dependence on the joint's `k` and `M`, recovery after a
//! disturbance of `f`, and Matsuoka's oscillation condition.
//!
//! Every run is RK4 with dt = 1 ms (the defaults) unless stated. Measured numbers are
//! printed with `eprintln!` (see them with `cargo test -- --nocapture`).

mod common;

use common::*;
use cpgwalk::metrics::PgMetrics;

/// Duration of the steady-state runs, s; metrics over the second half.
const DURATION: f64 = 20.0;
const STEADY_FROM: f64 = 10.0;

/// One lone PG at the reference values with the given changes, run for 20 s; its metrics.
fn lone(pg: Pg) -> PgMetrics {
    let sim = Scenario::new(DURATION).steady_from(STEADY_FROM).pg(pg).run();
    sim.metrics.oscillators[0].clone()
}

fn freq(m: &PgMetrics) -> f64 {
    m.frequency_hz.unwrap_or_else(|| panic!("not oscillating: {m:?}"))
}

#[test]
fn reference_values_with_feedback() {
    let m = lone(Pg::new("pg"));
    let f = freq(&m);
    eprintln!("reference, feedback on: frequency {f:.5} Hz, theta_out amplitude {:.5} rad (Matsuoka estimate {:?} Hz)", m.amplitude, m.predicted_frequency_hz);
    assert!(m.oscillating);
    assert!(rel(f, 1.20) <= 0.02, "frequency {f} Hz, expected 1.20 Hz ± 2 %");
    assert!(rel(m.amplitude, 0.54) <= 0.03, "amplitude {} rad, expected 0.54 ± 3 %", m.amplitude);
}

#[test]
fn reference_values_without_feedback() {
    let m = lone(Pg::new("pg").feedback(false));
    let f = freq(&m);
    eprintln!("reference, feedback off: frequency {f:.5} Hz, theta_out amplitude {:.5} rad (Matsuoka estimate {:?} Hz)", m.amplitude, m.predicted_frequency_hz);
    assert!(m.oscillating);
    assert!(rel(f, 0.89) <= 0.02, "frequency {f} Hz, expected 0.89 Hz ± 2 %");
}

#[test]
fn frequency_independent_of_c_and_amplitude_proportional() {
    let base = lone(Pg::new("pg"));
    let (f0, a0) = (freq(&base), base.amplitude);
    for c in [0.5, 0.75, 1.25, 1.5, 2.0] {
        let m = lone(Pg::new("pg").set("c", c));
        let f = freq(&m);
        eprintln!("c = {c}: frequency {f:.5} Hz (rel. to c = 1: {:+.2e}), amplitude {:.5} rad, amplitude/c {:.5} (rel.: {:+.2e})", f / f0 - 1.0, m.amplitude, m.amplitude / c, m.amplitude / c / a0 - 1.0);
        // Measured over these c: frequency within 1.5e-6 of c = 1, amplitude/c within 1.0e-6
        // (the model is exactly homogeneous in c; what is left is where the time steps fall).
        assert!(rel(f, f0) <= 2e-5, "c = {c}: frequency {f} Hz differs from {f0} Hz at c = 1 by more than 2e-5");
        assert!(rel(m.amplitude / c, a0) <= 1e-5, "c = {c}: amplitude {} is not c·{a0} within 1e-5", m.amplitude);
    }
}

#[test]
fn frequency_increases_with_stiffness_k() {
    let ks = [1.0, 2.0, 5.0, 10.0, 20.0];
    let fs: Vec<f64> = ks.iter().map(|&k| freq(&lone(Pg::new("pg").joint("k", k)))).collect();
    for (k, f) in ks.iter().zip(&fs) {
        eprintln!("k = {k}: frequency {f:.5} Hz");
    }
    for i in 1..ks.len() {
        assert!(fs[i] > fs[i - 1], "frequency does not increase from k = {} ({} Hz) to k = {} ({} Hz)", ks[i - 1], fs[i - 1], ks[i], fs[i]);
    }
}

#[test]
fn frequency_decreases_with_inertia_m() {
    let ms = [0.05, 0.1, 0.2, 0.5, 1.0];
    let fs: Vec<f64> = ms.iter().map(|&m| freq(&lone(Pg::new("pg").joint("M", m)))).collect();
    for (m, f) in ms.iter().zip(&fs) {
        eprintln!("M = {m}: frequency {f:.5} Hz");
    }
    for i in 1..ms.len() {
        assert!(fs[i] < fs[i - 1], "frequency does not decrease from M = {} ({} Hz) to M = {} ({} Hz)", ms[i - 1], fs[i - 1], ms[i], fs[i]);
    }
}

#[test]
fn recovers_from_disturbance_of_f_within_1_5_periods() {
    for value in [-2.0, -1.0, -0.5, 0.5, 1.0, 2.0] {
        let sim = Scenario::new(10.0).pg(Pg::new("pg")).disturb("pg", 2.0, 2.3, value).run();
        let d = &sim.metrics.disturbances[0];
        eprintln!(
            "disturbance {value:+} during [2.0, 2.3] s: recovery {:?} periods, residual phase {:?} deg (steady from {} s, frequency {:?} Hz)",
            d.recovery_periods, d.residual_phase_deg, sim.metrics.steady_from_s, sim.metrics.oscillators[0].frequency_hz
        );
        let r = d.recovery_periods.unwrap_or_else(|| panic!("disturbance {value}: no recovery measured: {d:?}"));
        assert!(r <= 1.5, "disturbance {value}: recovery took {r} periods, more than 1.5");
    }
}

#[test]
fn matsuoka_condition_without_feedback() {
    // 1 + T1/T2 = 1.083 < W < 1 + B = 3.5 at the reference values.
    for (w, expect) in [(1.0, false), (1.2, true), (3.3, true), (3.6, false)] {
        let m = lone(Pg::new("pg").feedback(false).set("W", w));
        eprintln!("feedback off, W = {w}: oscillating {}, frequency {:?} Hz, amplitude {:.5} rad, condition {}", m.oscillating, m.frequency_hz, m.amplitude, m.matsuoka_condition);
        assert_eq!(m.matsuoka_condition, expect, "W = {w}: analytic condition");
        assert_eq!(m.oscillating, expect, "W = {w}: oscillating should be {expect}: {m:?}");
    }
}

#[test]
fn feedback_sustains_oscillation_outside_matsuoka_condition() {
    for w in [1.0, 4.0] {
        let m = lone(Pg::new("pg").set("W", w));
        eprintln!("feedback on, W = {w}: oscillating {}, frequency {:?} Hz, amplitude {:.5} rad, condition {}", m.oscillating, m.frequency_hz, m.amplitude, m.matsuoka_condition);
        assert!(!m.matsuoka_condition);
        assert!(m.oscillating, "W = {w} with feedback should still oscillate: {m:?}");
    }
}
