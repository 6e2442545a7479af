//! Property: every scenario that `compile_toml` accepts runs to the end (`run` is `Ok`)
//! and every recorded value is finite.
//!
//! Inputs cover the whole allowed ranges (`Param::range()`, `W_RANGE`, `DISTURBANCE_RANGE`,
//! `INIT_RANGE`): each value is an end of its range, uniform in it, or log-uniform (to reach
//! the small values too). `dt` is the coarsest of a ladder of steps that `compile` accepts,
//! so the stability check is exercised near its limit. Runs are kept short.
//!
//! Each property counts the cases `compile` rejected at every dt and fails unless a minimum
//! share of them actually ran (an excitatory pair drawn from [1, 10] used to be rejected
//! every time, so that property tested nothing).
//!
//! The RNG seed is fixed (reproducible) and there are 64 cases per test; set
//! `PROPTEST_RNG_SEED` / `PROPTEST_CASES` to explore more.
//! Failures are not persisted to a regressions file.

mod common;

use common::*;
use cpgwalk::compile::{DISTURBANCE_RANGE, INIT_RANGE, W_RANGE};
use cpgwalk::Param;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use std::cell::Cell;

/// Steps tried, coarsest first; each divides 1/200 s (the default sample rate).
const DT_LADDER: [f64; 10] = [1e-3, 5e-4, 2.5e-4, 1e-4, 5e-5, 2.5e-5, 1e-5, 5e-6, 2e-6, 1e-6];
/// Most steps of one run (keeps the file fast in debug builds).
const MAX_STEPS: f64 = 100_000.0;
/// Fewest cases of a property, as a fraction of those drawn, that must run (not be rejected by
/// `compile` at every dt of the ladder). Measured with the fixed seed: 64 of 64 in every
/// property but `small_network_runs_finite`.
const MIN_RAN: f64 = 0.9;
/// The same for `small_network_runs_finite`, whose weights over the whole `W_RANGE` often add
/// up to more than the allowed excitation into one PG: 43 of 64 ran (measured).
const MIN_RAN_ANY_W: f64 = 0.5;

fn config() -> Config {
    let mut c = Config { failure_persistence: None, max_shrink_iters: 2000, ..Config::default() };
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = 64;
    }
    if matches!(c.rng_seed, RngSeed::Random) {
        c.rng_seed = RngSeed::Fixed(0x00c0_ffee);
    }
    c
}

/// A value in `[lo, hi]`: an end, uniform, or log-uniform (from `hi·1e-4` if `lo = 0`).
fn value_in(lo: f64, hi: f64) -> BoxedStrategy<f64> {
    let log_lo = if lo > 0.0 { lo } else { hi * 1e-4 };
    let (a, b) = (log_lo.ln(), hi.ln());
    prop_oneof![
        1 => Just(lo),
        1 => Just(hi),
        3 => lo..=hi,
        3 => (a..=b).prop_map(|u: f64| u.exp()),
    ]
    .boxed()
}

/// A value in a symmetric signed range `[-m, m]`: signed log-uniform, uniform, ends, or 0.
fn signed_in(lo: f64, hi: f64) -> BoxedStrategy<f64> {
    let m = hi.max(-lo);
    prop_oneof![
        1 => Just(lo),
        1 => Just(hi),
        1 => Just(0.0),
        3 => lo..=hi,
        3 => (any::<bool>(), (m * 1e-3).ln()..=m.ln()).prop_map(|(neg, u): (bool, f64)| if neg { -u.exp() } else { u.exp() }),
    ]
    .boxed()
}

fn param(p: Param) -> BoxedStrategy<f64> {
    let (lo, hi) = p.range();
    value_in(lo, hi)
}

const INIT_KEYS: [&str; 6] = ["x1", "x2", "v1", "v2", "theta", "omega"];

fn pg_strategy() -> impl Strategy<Value = Pg> {
    let pgp = (param(Param::T1), param(Param::T2), param(Param::B), param(Param::W), param(Param::C));
    let joint = (param(Param::M), param(Param::K), param(Param::Damping));
    let (ilo, ihi) = INIT_RANGE;
    let init = proptest::collection::vec(proptest::option::weighted(0.3, signed_in(ilo, ihi)), 6);
    (pgp, joint, any::<bool>(), init).prop_map(|((t1, t2, b, w, c), (m, k, bd), fb, init)| {
        let mut pg = Pg::new("p").set("T1", t1).set("T2", t2).set("B", b).set("W", w).set("c", c).joint("M", m).joint("k", k).joint("b", bd).feedback(fb);
        for (key, v) in INIT_KEYS.iter().zip(init) {
            if let Some(v) = v {
                pg = pg.init(key, v);
            }
        }
        pg
    })
}

/// A raw coupling: (from, to, w, symmetric) with indices taken modulo the PG count, `w` from
/// the given strategy.
fn coupling_strategy(w: BoxedStrategy<f64>) -> impl Strategy<Value = (usize, usize, f64, bool)> {
    (0usize..8, 1usize..8, w, any::<bool>())
}

/// A raw disturbance: (target, start fraction, length fraction, value).
fn disturbance_strategy() -> impl Strategy<Value = (usize, f64, f64, f64)> {
    (0usize..8, 0.0..0.9f64, 0.01..1.0f64, signed_in(DISTURBANCE_RANGE.0, DISTURBANCE_RANGE.1))
}

/// A raw schedule entry: (target, parameter, value, at fraction, ramp fraction or none).
fn schedule_strategy() -> impl Strategy<Value = (usize, Param, f64, f64, Option<f64>)> {
    (0usize..8, proptest::sample::select(Param::ALL.to_vec()))
        .prop_flat_map(|(t, p)| (Just(t), Just(p), param(p), 0.0..1.0f64, proptest::option::of(0.0..1.0f64)))
}

#[derive(Clone, Debug)]
struct Case {
    integrator: &'static str,
    duration: f64,
    pgs: Vec<Pg>,
    couplings: Vec<(usize, usize, f64, bool)>,
    disturbances: Vec<(usize, f64, f64, f64)>,
    schedule: Vec<(usize, Param, f64, f64, Option<f64>)>,
}

fn case_strategy(n_pgs: std::ops::RangeInclusive<usize>, couplings: std::ops::RangeInclusive<usize>, w: BoxedStrategy<f64>) -> impl Strategy<Value = Case> {
    (
        prop_oneof![Just("rk4"), Just("euler")],
        0.05..1.5f64,
        proptest::collection::vec(pg_strategy(), n_pgs),
        proptest::collection::vec(coupling_strategy(w), couplings),
        proptest::collection::vec(disturbance_strategy(), 0..=2),
        proptest::collection::vec(schedule_strategy(), 0..=2),
    )
        .prop_map(|(integrator, duration, pgs, couplings, disturbances, schedule)| Case { integrator, duration, pgs, couplings, disturbances, schedule })
}

/// The scenario of a case at step `dt` (duration cut to `MAX_STEPS` steps). Invalid
/// combinations (self-links, duplicate links) are dropped here rather than rejected.
fn scenario(case: &Case, dt: f64) -> Scenario {
    let n = case.pgs.len();
    let duration = case.duration.min(MAX_STEPS * dt).max(10.0 * dt);
    let name = |i: usize| format!("p{i}");
    let mut sc = Scenario::new(duration).dt(dt).integrator(case.integrator);
    for (i, pg) in case.pgs.iter().enumerate() {
        sc = sc.pg(Pg { name: name(i), ..pg.clone() });
    }
    if n >= 2 {
        let mut seen = std::collections::HashSet::new();
        for &(f, d, w, sym) in &case.couplings {
            let (from, to) = (f % n, (f + d) % n);
            if from == to {
                continue;
            }
            let links: Vec<(usize, usize)> = if sym { vec![(from, to), (to, from)] } else { vec![(from, to)] };
            if links.iter().any(|l| seen.contains(l)) {
                continue;
            }
            seen.extend(links);
            sc = sc.couple(&name(from), &name(to), w, sym);
        }
    }
    for &(t, s, len, v) in &case.disturbances {
        let start = s * duration;
        let end = (start + len * (duration - start)).min(duration);
        if end > start {
            sc = sc.disturb(&name(t % n), start, end, v);
        }
    }
    for &(t, p, v, at, ramp) in &case.schedule {
        let at = at * duration;
        let ramp = ramp.map(|r| r * (duration - at));
        sc.schedule.push(Schedule { at, target: name(t % n), set: vec![(p.key(), v)], ramp });
    }
    sc
}

/// What one case did: ran to the end, or was rejected by `compile` at every dt of the ladder.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Outcome {
    Ran,
    Rejected,
}

/// Runs the property for one case: finds the coarsest accepted dt; if none is accepted the
/// case is rejected (and counted, see [`property`]). Otherwise `run` must succeed with
/// finite data.
fn check(case: &Case) -> Result<Outcome, TestCaseError> {
    for dt in DT_LADDER {
        let text = scenario(case, dt).toml();
        let Ok((_spec, model)) = cpgwalk::compile_toml(&text) else { continue };
        let run = cpgwalk::run(&model, |_, _| {}).map_err(|e| TestCaseError::fail(format!("run failed: {e}\n--- scenario ---\n{text}")))?;
        prop_assert!(!run.data.is_empty());
        if let Some(j) = run.data.iter().position(|v| !v.is_finite()) {
            let w = run.columns.len();
            return Err(TestCaseError::fail(format!("non-finite value {} in row {}, column {}\n--- scenario ---\n{text}", run.data[j], j / w, run.columns[j % w])));
        }
        if let Some(j) = run.trace.iter().position(|v| !v.is_finite()) {
            return Err(TestCaseError::fail(format!("non-finite theta_out trace value at index {j}\n--- scenario ---\n{text}")));
        }
        return Ok(Outcome::Ran);
    }
    Ok(Outcome::Rejected)
}

/// Runs `check` on every case of `strategy` and then requires that at least `min_ran` of
/// them (a fraction of the cases drawn) actually ran: a property whose inputs `compile`
/// rejects passes vacuously otherwise.
fn property(name: &str, strategy: impl Strategy<Value = Case>, min_ran: f64, prepare: fn(Case) -> Case) {
    let config = config();
    let cases = config.cases as usize;
    let mut runner = TestRunner::new(config);
    let (ran, rejected) = (Cell::new(0usize), Cell::new(0usize));
    let result = runner.run(&strategy, |case| {
        match check(&prepare(case))? {
            Outcome::Ran => ran.set(ran.get() + 1),
            Outcome::Rejected => rejected.set(rejected.get() + 1),
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{name}: {e}");
    }
    let (ran, rejected) = (ran.get(), rejected.get());
    eprintln!("{name}: {ran} of {cases} cases ran, {rejected} rejected by compile at every dt");
    assert_eq!(ran + rejected, cases, "{name}: every case is counted once");
    let need = (min_ran * cases as f64).ceil() as usize;
    assert!(ran >= need, "{name}: only {ran} of {cases} cases ran ({rejected} rejected by compile), at least {need} must");
}

/// Any weight of `W_RANGE`.
fn any_w() -> BoxedStrategy<f64> {
    signed_in(W_RANGE.0, W_RANGE.1)
}

/// Inhibitory weights only, `[W_RANGE.0, 0]`.
fn inhibitory_w() -> BoxedStrategy<f64> {
    value_in(0.0, -W_RANGE.0).prop_map(|w| -w).boxed()
}

/// Excitatory weights in (0, 1]: `compile` allows the positive weights into one PG to add up
/// to at most 1, so a symmetric pair with `w` in (0, 1] is accepted.
fn excitatory_w() -> BoxedStrategy<f64> {
    prop_oneof![
        1 => Just(1.0),
        3 => 1e-6..=1.0f64,
        3 => ((1e-4f64).ln()..=0.0f64).prop_map(|u: f64| u.exp()),
    ]
    .boxed()
}

fn unchanged(case: Case) -> Case {
    case
}

/// Lone PGs over the whole parameter ranges, with disturbances and schedules.
#[test]
fn single_pg_runs_finite() {
    property("single_pg_runs_finite", case_strategy(1..=1, 0..=0, any_w()), MIN_RAN, unchanged);
}

/// Small networks (2–4 PGs) with inhibitory couplings only.
#[test]
fn inhibitory_network_runs_finite() {
    property("inhibitory_network_runs_finite", case_strategy(2..=4, 1..=6, inhibitory_w()), MIN_RAN, unchanged);
}

/// Small networks (2–4 PGs) with couplings over the whole `W_RANGE`.
#[test]
fn small_network_runs_finite() {
    property("small_network_runs_finite", case_strategy(2..=4, 0..=6, any_w()), MIN_RAN_ANY_W, unchanged);
}

/// Two PGs with a symmetric excitatory coupling `w` in (0, 1] (the excitatory part of the
/// allowed input), the rest over the whole ranges: the corner of the input space where a
/// network can run away.
#[test]
fn excitatory_pair_runs_finite() {
    fn symmetric_pair(mut case: Case) -> Case {
        case.couplings[0] = (0, 1, case.couplings[0].2, true);
        case
    }
    property("excitatory_pair_runs_finite", case_strategy(2..=2, 1..=1, excitatory_w()), MIN_RAN, symmetric_pair);
}
