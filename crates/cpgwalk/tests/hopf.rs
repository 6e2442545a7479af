//! The Hopf oscillator (`kind = "hopf"`, docs/oscillators.md) against its analytic limit
//! cycle, by property tests across its parameters and starts:
//! - θ_out settles on `c·cos(2π·frequency·t + φ)`: amplitude `c`, frequency `frequency`;
//! - the joint (feedback off) follows it with the gain of `M·s² + b·s + k` at `iω`;
//! - kinds mix in one network through the coupling output.
//!
//! RK4, dt = 1 ms, 20 s runs, metrics over the last 10 s. Every case must compile and run:
//! none is skipped (the ranges are built to be valid), and the number run is checked.

use cpgwalk::metrics;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use std::f64::consts::PI;
use std::sync::atomic::{AtomicUsize, Ordering};

const DT: f64 = 0.001;
const CASES: u32 = 24;

fn config() -> Config {
    let mut c = Config { failure_persistence: None, cases: CASES, ..Config::default() };
    if matches!(c.rng_seed, RngSeed::Random) {
        c.rng_seed = RngSeed::Fixed(0x00b0_0f0f);
    }
    c
}

/// A lone Hopf PG with feedback off; `extra` goes into its table.
fn lone(c: f64, freq: f64, rate: f64, init: (f64, f64), extra: &str) -> String {
    format!(
        "duration = 20.0\ndt = {DT}\nsample_rate = 1000\n[metrics]\nsteady_from = 10.0\n[[oscillator]]\nname = \"h\"\nkind = \"hopf\"\nc = {c:?}\nfrequency = {freq:?}\nrate = {rate:?}\nfeedback = false\ninit = {{ x1 = {:?}, x2 = {:?} }}\n{extra}",
        init.0, init.1
    )
}

fn run(text: &str) -> (cpgwalk::Run, metrics::Metrics) {
    let (_s, model) = cpgwalk::compile_toml(text).unwrap_or_else(|e| panic!("rejected: {e}\n{text}"));
    let run = cpgwalk::run(&model, |_, _| {}).unwrap_or_else(|e| panic!("{e}\n{text}"));
    let m = metrics::compute(&model, &run);
    (run, m)
}

/// Half the peak-to-peak of a sampled column over t ≥ 10 s.
fn half_range(run: &cpgwalk::Run, name: &str) -> f64 {
    let t = run.column("t").unwrap();
    let x = run.column(name).unwrap();
    let w: Vec<f64> = t.iter().zip(&x).filter(|(t, _)| **t >= 10.0).map(|(_, x)| *x).collect();
    let (lo, hi) = w.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    0.5 * (hi - lo)
}

/// A start off the cycle: radius 0.05 to 2 rad at any angle.
fn start() -> impl Strategy<Value = (f64, f64)> {
    (0.05f64..2.0, 0.0f64..(2.0 * PI)).prop_map(|(r, a)| (r * a.cos(), r * a.sin()))
}

/// Amplitude c and frequency `frequency`, from any start, for c in 0.2–2 rad, 0.2–4 Hz and
/// a rate α = β/c² with β = α·c² in 2–10 (so the cycle is reached well before 10 s).
#[test]
fn limit_cycle_has_the_analytic_amplitude_and_frequency() {
    let ran = AtomicUsize::new(0);
    let worst = std::sync::Mutex::new((0.0f64, 0.0f64));
    let strategy = (0.2f64..2.0, 0.2f64..4.0, 2.0f64..10.0, start());
    let result = proptest::test_runner::TestRunner::new(config()).run(&strategy, |(c, freq, beta, init)| {
        let (run, m) = run(&lone(c, freq, beta / (c * c), init, ""));
        let o = &m.oscillators[0];
        let f = o.frequency_hz.expect("oscillating");
        // The sampled peaks fall short of the true ones by at most c·(1 − cos(ω·dt/2)).
        let sampling = 1.0 - (PI * freq * DT).cos();
        let amp_err = o.amplitude / c - 1.0;
        let f_err = f / freq - 1.0;
        prop_assert!(amp_err <= 1e-7 && amp_err >= -sampling - 1e-7, "amplitude {} for c = {c} (sampling bound {sampling:.2e})", o.amplitude);
        prop_assert!(f_err.abs() <= 3e-8, "frequency {f} Hz for {freq} Hz (rel. {f_err:.2e})");
        // The trajectory's own column agrees with the full-rate trace.
        prop_assert!((half_range(&run, "h.out") - o.amplitude).abs() <= 1e-12);
        ran.fetch_add(1, Ordering::Relaxed);
        let mut w = worst.lock().unwrap();
        w.0 = w.0.max(amp_err.abs());
        w.1 = w.1.max(f_err.abs());
        Ok(())
    });
    let (n, w) = (ran.load(Ordering::Relaxed), *worst.lock().unwrap());
    eprintln!("hopf limit cycle: {n} cases, worst |amplitude/c − 1| {:.2e}, worst |f/frequency − 1| {:.2e}", w.0, w.1);
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(n >= CASES as usize, "only {n} of {CASES} cases ran");
}

proptest! {
    #![proptest_config(config())]

    /// The joint (feedback off) follows θ_out = c·cos(ωt) with the amplitude
    /// `c·k / sqrt((k − M·ω²)² + (b·ω)²)`, for M in 0.05–1, a damping rate γ = b/(2M) in 2–6 /s
    /// and k = q·M·γ² with q in 1.1–20 (underdamped, so the joint's own transient, from rest,
    /// decays as e^(−γt): down to e⁻²⁰ by 10 s).
    #[test]
    fn joint_follows_with_the_analytic_gain(c in 0.2f64..1.5, freq in 0.3f64..3.0, m in 0.05f64..1.0, gamma in 2.0f64..6.0, q in 1.1f64..20.0) {
        let (b, k) = (2.0 * m * gamma, q * m * gamma * gamma);
        let text = lone(c, freq, 10.0 / (c * c), (c, 0.0), &format!("joint = {{ M = {m:?}, k = {k:?}, b = {b:?} }}\n"));
        let (run, _) = run(&text);
        let w = 2.0 * PI * freq;
        let want = c * k / ((k - m * w * w).powi(2) + (b * w).powi(2)).sqrt();
        let got = half_range(&run, "h.theta");
        let sampling = 1.0 - (PI * freq * DT).cos();
        prop_assert!(got / want - 1.0 <= 1e-6 && got / want - 1.0 >= -sampling - 1e-6, "joint amplitude {got} rad, analytic {want} rad");
    }
}

/// A Hopf PG at 1.0 Hz (feedback on) and a Matsuoka PG (1.20 Hz alone, at the reference values with
/// feedback), coupled both ways inhibitorily, lock to one frequency between the two, on the
/// anti-phase side: the seam carries θ_out across kinds. Uncoupled they stay 13 % apart (the Hopf PG's own feedback moves it to 1.05 Hz).
#[test]
fn kinds_mix_in_one_network() {
    let pair = |w: f64| {
        let text = format!("duration = 20.0\n[[oscillator]]\nname = \"h\"\nkind = \"hopf\"\nc = 0.5\nfrequency = 1.0\n[[oscillator]]\nname = \"m\"\n[[coupling]]\nfrom = \"h\"\nto = \"m\"\nw = {w:?}\nsymmetric = true\n");
        let (_, m) = run(&text);
        let (h, mm) = (&m.oscillators[0], &m.oscillators[1]);
        (h.frequency_hz.unwrap(), mm.frequency_hz.unwrap(), mm.phase_deg.unwrap())
    };
    let (fh0, fm0, _) = pair(0.0);
    let (fh, fm, p) = pair(-1.0);
    eprintln!("hopf + matsuoka: uncoupled {fh0:.5} Hz and {fm0:.5} Hz; coupled (w = -1) {fh:.6} Hz and {fm:.6} Hz, phase {p:.3}°");
    assert!((fh0 / fm0 - 1.0).abs() > 0.1, "uncoupled {fh0} Hz vs {fm0} Hz");
    assert!((fh / fm - 1.0).abs() < 1e-4, "not locked: {fh} Hz vs {fm} Hz");
    assert!(fh > fh0.min(fm0) && fh < fh0.max(fm0), "locked at {fh} Hz, outside {fh0}..{fm0} Hz");
    assert!(p > 90.0 && p < 270.0, "phase {p}°, expected the anti-phase side");
}

/// Matsuoka's condition means nothing for a Hopf PG: metrics.json says `null` there.
#[test]
fn a_hopf_pg_has_no_matsuoka_condition_in_its_metrics() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/networks/hopf_pair.toml")).unwrap();
    let (_, model) = cpgwalk::compile_toml(&text).unwrap();
    let run = cpgwalk::run(&model, |_, _| {}).unwrap();
    let m = cpgwalk::metrics::compute(&model, &run);
    assert!(m.oscillators.iter().all(|o| o.matsuoka_condition.is_none()), "{:?}", m.oscillators);
}
