//! Unit tests of `cpgwalk::metrics` on synthetic signals whose frequency, amplitude and phase
//! are known: sines sampled the way a run samples θ_out, across ranges of frequency, phase,
//! amplitude and sample step (proptest, fixed seed, every case counted as run).
//!
//! Error bounds: linear interpolation of a sine at its zero crossing errs by about
//! `(ω·h)³/(12·ω)` in time (the curvature is zero there), the sampled peak misses the true one
//! by at most `A·(ω·h)²/8`; the bounds below are a few times those.

use cpgwalk::metrics::{amplitude, circular_mean_deg, crossings, frequency, phase_series, wrap180, wrap360};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use std::f64::consts::TAU;

fn config() -> Config {
    Config { cases: 256, failure_persistence: None, rng_seed: RngSeed::Fixed(0x5eed), ..Config::default() }
}

/// `a·sin(2π·f·t + φ)` sampled at `t = j·h`, `n` samples.
fn sine(a: f64, f: f64, phi: f64, h: f64, n: usize) -> Vec<f64> {
    (0..n).map(|j| a * (TAU * f * j as f64 * h + phi).sin()).collect()
}

/// The exact upward zero crossings of `sin(2π·f·t + φ)` in `(lo, hi)`.
fn exact_crossings(f: f64, phi: f64, lo: f64, hi: f64) -> Vec<f64> {
    let first = ((lo * f) + phi / TAU).ceil();
    (0..).map(|k| (first + k as f64 - phi / TAU) / f).skip_while(|&t| t <= lo).take_while(|&t| t < hi).collect()
}

/// Runs `f` on every case of `s` and requires all `config().cases` cases to have run.
fn property<S: Strategy>(name: &str, s: S, f: impl Fn(S::Value) -> Result<(), TestCaseError>) {
    let mut runner = TestRunner::new(config());
    let ran = std::cell::Cell::new(0usize);
    runner
        .run(&s, |v| {
            ran.set(ran.get() + 1);
            f(v)
        })
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    assert!(ran.get() >= config().cases as usize, "{name}: only {} cases ran", ran.get());
}

#[test]
fn crossings_and_frequency_of_a_sine() {
    // f 0.2–5 Hz, phase anywhere, amplitude 1e-3–10, sample step 0.1–5 ms, 6–20 periods.
    let s = (0.2f64..5.0, 0.0f64..TAU, -3.0f64..1.0, 1e-4f64..5e-3, 6.0f64..20.0);
    property("crossings", s, |(f, phi, log_a, h, periods)| {
        let a = 10f64.powf(log_a);
        let n = (periods / f / h) as usize;
        let x = sine(a, f, phi, h, n);
        let got = crossings(&x, 0.0, h, 0.1 * a);
        // The first crossing counts only after the signal has been below −band: skip the
        // exact crossings before the signal was first there.
        let t_low = (0..n).find(|&j| x[j] < -0.1 * a).unwrap() as f64 * h;
        let want = exact_crossings(f, phi, t_low, (n - 1) as f64 * h);
        prop_assert_eq!(got.len(), want.len(), "f {} phi {} h {}: {:?} vs {:?}", f, phi, h, got, want);
        let w = TAU * f;
        let tol = (w * h).powi(3) / w + 1e-12;
        for (g, e) in got.iter().zip(&want) {
            prop_assert!((g - e).abs() <= tol, "crossing at {} vs exact {} (tol {:e})", g, e, tol);
        }
        let fm = frequency(&got).unwrap();
        prop_assert!((fm / f - 1.0).abs() <= 2.0 * tol * f + 1e-12, "frequency {} vs {}", fm, f);
        Ok(())
    });
}

#[test]
fn hysteresis_ignores_noise_smaller_than_the_band() {
    // A sine plus a fast ripple of a fifth of the band, steep enough to cross zero several times around each crossing: one crossing per
    // period all the same.
    let (f, h) = (1.0, 1e-3);
    let x: Vec<f64> = (0..10_000).map(|j| {
        let t = j as f64 * h;
        (TAU * f * t).sin() + 0.02 * (TAU * 200.0 * t).sin()
    }).collect();
    let noisy = crossings(&x, 0.0, h, 0.1);
    assert_eq!(noisy.len(), 9, "{noisy:?}");
    // Without the band the ripple adds crossings: the band is what removes them.
    let raw = crossings(&x, 0.0, h, 0.0);
    assert!(raw.len() > noisy.len(), "{} vs {}", raw.len(), noisy.len());
    // t0 shifts every crossing.
    let shifted = crossings(&x, 5.0, h, 0.1);
    assert!(shifted.iter().zip(&noisy).all(|(s, n)| (s - n - 5.0).abs() < 1e-12));
}

#[test]
fn amplitude_of_a_sine() {
    let s = (0.2f64..5.0, 0.0f64..TAU, -3.0f64..1.0, 1e-4f64..5e-3, -2.0f64..2.0);
    property("amplitude", s, |(f, phi, log_a, h, offset)| {
        let a = 10f64.powf(log_a);
        let x: Vec<f64> = sine(a, f, phi, h, (3.0 / f / h) as usize).into_iter().map(|v| v + offset).collect();
        let w = TAU * f;
        let got = amplitude(&x);
        prop_assert!(got <= a * (1.0 + 1e-12), "amplitude {} above {}", got, a);
        prop_assert!(got >= a * (1.0 - (w * h).powi(2) / 8.0) - 1e-12, "amplitude {} vs {} (step {})", got, a, h);
        Ok(())
    });
    assert_eq!(amplitude(&[]), 0.0);
    assert_eq!(amplitude(&[3.0]), 0.0);
    assert_eq!(amplitude(&[-1.0, 2.0, 0.5]), 1.5);
}

#[test]
fn phase_lag_of_two_sines() {
    // b lags a by `lag` degrees: b(t) = sin(ω t − lag).
    let s = (0.3f64..4.0, 0.0f64..360.0, 1e-4f64..2e-3);
    property("phase", s, |(f, lag, h)| {
        let n = (12.0 / f / h) as usize;
        let a = crossings(&sine(1.0, f, 0.0, h, n), 0.0, h, 0.1);
        let b = crossings(&sine(1.0, f, -lag.to_radians(), h, n), 0.0, h, 0.1);
        let ser = phase_series(&a, &b, 1.0 / f);
        prop_assert!(ser.len() >= 9, "{} phase samples", ser.len());
        let w = TAU * f;
        let tol = 360.0 * 2.0 * (w * h).powi(3) / w * f + 1e-9;
        for &(t, p) in &ser {
            prop_assert!((0.0..360.0).contains(&p));
            prop_assert!(wrap180(p - lag).abs() <= tol, "at t = {}: {} vs {} (tol {:e})", t, p, lag, tol);
        }
        let mean = circular_mean_deg(ser.iter().map(|s| s.1)).unwrap();
        prop_assert!(wrap180(mean - lag).abs() <= tol, "mean {} vs {}", mean, lag);
        Ok(())
    });
}

#[test]
fn phase_series_pairs_each_b_crossing_with_the_latest_a_crossing() {
    let a = [1.0, 2.0, 3.0];
    let b = [0.5, 1.25, 2.0, 3.9];
    // 0.5 has no a-crossing before it; 2.0 pairs with 2.0 itself (lag 0); 3.9 with 3.0.
    let ser = phase_series(&a, &b, 1.0);
    let want = [(1.25, 90.0), (2.0, 0.0), (3.9, 324.0)];
    assert_eq!(ser.len(), want.len(), "{ser:?}");
    for ((t, p), (wt, wp)) in ser.iter().zip(want) {
        assert_eq!(*t, wt);
        assert!((p - wp).abs() < 1e-9, "{p} vs {wp}");
    }
    assert!(phase_series(&[], &b, 1.0).is_empty());
}

#[test]
fn circular_mean_and_wrapping() {
    let m = circular_mean_deg([359.0, 1.0, 0.5, 359.5].into_iter()).unwrap();
    assert!(wrap180(m).abs() < 1e-9, "{m}");
    let m = circular_mean_deg([170.0, 190.0].into_iter()).unwrap();
    assert!((m - 180.0).abs() < 1e-9, "{m}");
    assert_eq!(circular_mean_deg(std::iter::empty()), None);
    property("wrap", -1e4f64..1e4, |d| {
        let w = wrap360(d);
        prop_assert!((0.0..360.0).contains(&w), "wrap360({}) = {}", d, w);
        prop_assert!(((d - w) / 360.0 - ((d - w) / 360.0).round()).abs() < 1e-9);
        let v = wrap180(d);
        prop_assert!(v > -180.0 && v <= 180.0, "wrap180({}) = {}", d, v);
        prop_assert!(wrap360(v - w).min(360.0 - wrap360(v - w)) < 1e-9);
        Ok(())
    });
    assert_eq!(wrap360(-1e-20), 0.0); // rem_euclid rounds up to 360 here: mapped to 0
    assert_eq!(wrap180(180.0), 180.0);
    assert_eq!(wrap180(-180.0), 180.0);
}

#[test]
fn frequency_needs_two_crossings() {
    assert_eq!(frequency(&[]), None);
    assert_eq!(frequency(&[1.0]), None);
    assert_eq!(frequency(&[1.0, 1.5, 2.0, 2.5]), Some(2.0));
}
