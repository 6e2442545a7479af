//! Property test: across a wide range of walker parameters and terrains, a walk that compiles
//! runs to the end with finite values, a pinned stance toe, no backward travel, and no leg
//! deeper in the ground than the last-resort stop allows (1 mm).
//!
//! Cases that `compile` rejects are counted, and the test fails unless most of the cases
//! drawn actually ran (a property over rejected inputs would pass having tested nothing).

use cpgwalk::walker_run::run_walker;
use cpgwalk::Compiled;
use proptest::prelude::*;
use proptest::test_runner::TestRunner;
use std::cell::Cell;

/// The last-resort ground stop keeps any point within 1 mm of the ground; measured over the
/// 24 cases: at most 0.99999 mm.
const MAX_PENETRATION_M: f64 = 1e-3;
/// Fewest cases, as a fraction of those drawn, that must compile and run (measured: all).
const MIN_RAN: f64 = 0.9;

fn config() -> ProptestConfig {
    ProptestConfig { cases: 24, failure_persistence: None, rng_seed: proptest::test_runner::RngSeed::Fixed(7), ..ProptestConfig::default() }
}

/// The walk of one case: `Ok(None)` if `compile` rejects it, else the largest penetration.
#[allow(clippy::too_many_arguments)]
fn check(c: f64, k: f64, b: f64, m: f64, slope: f64, rise: f64, steps: u32, knee: f64) -> Result<Option<f64>, TestCaseError> {
    let stairs = if steps > 0 { format!(", {{ stairs = {steps}, rise = {rise}, run = 0.3 }}") } else { String::new() };
    let text = format!(
        "duration = 4.0\n[walker]\nc = {c}\nk = {k}\nb = {b}\nM = {m}\n[walker.body]\nknee_max_deg = {knee}\n[walker.gait]\npreroll = 1.0\n[terrain]\ncourse = [{{ flat = 1.0 }}, {{ slope = {slope}, length = 1.5 }}{stairs}]\n"
    );
    let Ok((_s, Compiled::Walker(model))) = cpgwalk::compile_scenario_toml(&text) else { return Ok(None) };
    let run = run_walker(&model, |_, _| {});
    prop_assert!(run.is_ok(), "{text}\n{:?}", run.err());
    let run = run.unwrap();
    prop_assert!(run.data.iter().all(|v| v.is_finite()));
    let m = &run.metrics;
    prop_assert!(m.max_backward_travel_m_per_step < 1e-9, "backward {}", m.max_backward_travel_m_per_step);
    prop_assert!(m.max_stance_slip_m < 1e-9, "slip {}", m.max_stance_slip_m);
    prop_assert!(m.max_penetration_m <= MAX_PENETRATION_M, "penetration {}\n{text}", m.max_penetration_m);
    Ok(Some(m.max_penetration_m))
}

#[test]
fn walks_stay_finite_never_slide_back_and_stay_out_of_the_ground() {
    let config = config();
    let cases = config.cases as usize;
    let strategy = ((0.3f64..2.5, 1.0f64..15.0, 0.2f64..3.0, 0.1f64..1.0), (-12.0f64..12.0, -0.2f64..0.2, 0u32..8, 40.0f64..120.0));
    let (ran, rejected, deepest) = (Cell::new(0usize), Cell::new(0usize), Cell::new(0.0f64));
    let result = TestRunner::new(config).run(&strategy, |((c, k, b, m), (slope, rise, steps, knee))| {
        match check(c, k, b, m, slope, rise, steps, knee)? {
            Some(p) => {
                ran.set(ran.get() + 1);
                deepest.set(deepest.get().max(p));
            }
            None => rejected.set(rejected.get() + 1),
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let (ran, rejected) = (ran.get(), rejected.get());
    eprintln!("{ran} of {cases} walks ran, {rejected} rejected by compile; deepest penetration {:e} m", deepest.get());
    assert_eq!(ran + rejected, cases);
    let need = (MIN_RAN * cases as f64).ceil() as usize;
    assert!(ran >= need, "only {ran} of {cases} walks compiled and ran, at least {need} must");
}
