//! Property test: across a wide range of walker parameters and terrains, a walk that compiles
//! runs to the end with finite values, a pinned stance toe, no backward travel, and no leg
//! deeper in the ground than the last-resort stop allows (1 mm, plus what a touchdown's
//! final step may bring).

use cpgwalk::walker_run::run_walker;
use cpgwalk::Compiled;
use proptest::prelude::*;

fn config() -> ProptestConfig {
    ProptestConfig { cases: 24, failure_persistence: None, rng_seed: proptest::test_runner::RngSeed::Fixed(7), ..ProptestConfig::default() }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn walks_stay_finite_never_slide_back_and_stay_out_of_the_ground(
        c in 0.3f64..2.5, k in 1.0f64..15.0, b in 0.2f64..3.0, m in 0.1f64..1.0,
        slope in -12.0f64..12.0, rise in -0.2f64..0.2, steps in 0u32..8, knee in 40.0f64..120.0,
    ) {
        let stairs = if steps > 0 { format!(", {{ stairs = {steps}, rise = {rise}, run = 0.3 }}") } else { String::new() };
        let text = format!(
            "duration = 4.0\n[walker]\nc = {c}\nk = {k}\nb = {b}\nM = {m}\n[walker.body]\nknee_max_deg = {knee}\n[walker.gait]\npreroll = 1.0\n[terrain]\ncourse = [{{ flat = 1.0 }}, {{ slope = {slope}, length = 1.5 }}{stairs}]\n"
        );
        let Ok((_s, Compiled::Walker(model))) = cpgwalk::compile_scenario_toml(&text) else { return Ok(()) };
        let run = run_walker(&model, |_, _| {});
        prop_assert!(run.is_ok(), "{text}\n{:?}", run.err());
        let run = run.unwrap();
        prop_assert!(run.data.iter().all(|v| v.is_finite()));
        let m = &run.metrics;
        prop_assert!(m.max_backward_travel_m_per_step < 1e-9, "backward {}", m.max_backward_travel_m_per_step);
        prop_assert!(m.max_stance_slip_m < 1e-9, "slip {}", m.max_stance_slip_m);
        prop_assert!(m.max_penetration_m < 0.005, "penetration {}\n{text}", m.max_penetration_m);
    }
}
