//! The batch ([`cpgwalk::batch`]): every walker of a batch equal bit for bit, after every
//! step, to the same walker stepped alone by `walker::step` — over every shipped walker
//! scenario (flat, slopes, stairs up and down, uneven left/right footing, rough and random
//! profiles, schedules, disturbances, styles; manual and automatic control), with the lanes
//! on and off, one model for all or one per walker.

mod common;
use cpgwalk::batch::{Batch, Simd};
use cpgwalk::walker::{step, WalkerModel, WalkerState};
use cpgwalk::Compiled;

/// Steps compared per scenario (the walk is cut there; long enough for the first stairs,
/// slopes and schedule changes of the shipped scenarios).
const STEPS: u64 = 6000;
/// Walkers per batch: two groups of lanes and a remainder.
const WALKERS: usize = 9;

/// Every walker scenario shipped under scenarios/, with its file name.
fn walker_scenarios() -> Vec<(String, WalkerModel)> {
    let mut out = Vec::new();
    for (name, text) in common::shipped_scenarios() {
        if let Ok((_, Compiled::Walker(m))) = cpgwalk::compile_scenario_toml(&text) {
            out.push((name.rsplit('/').next().unwrap().to_string(), *m));
        }
    }
    out
}

/// Every number of a walker's state that a step changes, as bits.
fn bits(s: &WalkerState) -> Vec<u64> {
    let mut v = vec![s.net.step, s.stance as u64, s.body_fault as u64, s.net.fault.is_some() as u64];
    let mut f = |x: f64| v.push(x.to_bits());
    s.net.y.iter().flatten().for_each(|x| f(*x));
    s.net.params.iter().for_each(|p| [p.pg.c, p.joint.k, p.joint.b].into_iter().for_each(&mut f));
    [s.hip.x, s.hip.y, s.stance_toe.x, s.stance_toe.y, s.swing_time, s.depth()].into_iter().for_each(&mut f);
    s.angles.values().into_iter().chain(s.knee_vel).chain(s.offset).for_each(&mut f);
    f(s.events.penetration);
    v.push(u64::from(s.events.reflex) | u64::from(s.events.held) << 1 | u64::from(s.events.riser_contact) << 2);
    v.push(s.events.touchdown.map_or(u64::MAX, |t| t.at.x.to_bits() ^ t.foot as u64));
    v
}

/// Walkers of `models` (one each, or `models[0]` for all) started at different phases of the
/// walk, stepped `steps` times in a batch and alone; panics at the first difference. Returns
/// the number of walker-steps whose networks went through the lanes.
fn compare(batch: &mut Batch, models: &[WalkerModel], label: &str, steps: u64) -> usize {
    let model = |i: usize| if models.len() == 1 { &models[0] } else { &models[i] };
    let n = if models.len() == 1 { WALKERS } else { models.len() };
    let mut alone: Vec<WalkerState> = (0..n).map(|i| WalkerState::new(model(i))).collect();
    for (i, s) in alone.iter_mut().enumerate() {
        (0..i * 53).for_each(|_| step(model(i), s));
    }
    let mut batched = alone.clone();
    let mut in_lanes = 0;
    for k in 0..steps {
        in_lanes += batch.step(models, &mut batched);
        for (i, s) in alone.iter_mut().enumerate() {
            step(model(i), s);
            assert!(bits(s) == bits(&batched[i]), "{label}: walker {i} differs after batch step {k} ({:?})", batch.simd());
        }
    }
    in_lanes
}

#[test]
fn every_walker_in_lanes_equals_the_walker_alone_on_every_terrain_and_control() {
    let scenarios = walker_scenarios();
    assert!(scenarios.len() >= 20, "{} walker scenarios found", scenarios.len());
    let auto = scenarios.iter().filter(|(_, m)| matches!(m.control, cpgwalk::walker::Control::Auto(_))).count();
    assert!(auto >= 2, "automatic control in {auto} scenarios");
    let mut batch = Batch::with(Simd::Lanes);
    for (name, m) in &scenarios {
        let steps = STEPS.min(m.net.n_steps);
        let in_lanes = compare(&mut batch, std::slice::from_ref(m), name, steps);
        // Two full groups of the nine walkers go through the lanes at every step.
        assert_eq!(in_lanes as u64, 8 * steps, "{name}: walker-steps in lanes ({})", batch.isa());
    }
}

#[test]
fn a_batch_of_different_scenarios_equals_each_walker_alone() {
    let models: Vec<WalkerModel> = walker_scenarios().into_iter().map(|(_, m)| m).collect();
    let in_lanes = compare(&mut Batch::with(Simd::Lanes), &models, "mixed batch", 3000);
    assert!(in_lanes > 0, "no group of the shipped walkers shared lanes");
}

#[test]
fn the_baseline_build_of_the_lanes_equals_the_walker_alone() {
    // What a CPU without AVX2 runs (on this one too, when asked).
    let mut batch = Batch::with(Simd::Baseline);
    assert_eq!(batch.isa(), "baseline");
    for (name, m) in walker_scenarios().iter().step_by(3) {
        assert_eq!(compare(&mut batch, std::slice::from_ref(m), name, 3000), 8 * 3000, "{name}");
    }
}

#[test]
fn with_the_lanes_off_every_walker_equals_the_walker_alone_and_none_is_in_lanes() {
    let scenarios = walker_scenarios();
    let mut batch = Batch::with(Simd::Off);
    assert_eq!(batch.isa(), "off");
    for (name, m) in scenarios.iter().take(6) {
        assert_eq!(compare(&mut batch, std::slice::from_ref(m), name, 2000), 0, "{name}");
    }
}

#[test]
fn a_faulted_walker_leaves_its_group_out_of_the_lanes_and_stays_frozen() {
    let (_, m) = walker_scenarios().into_iter().next().unwrap();
    let mut ss: Vec<WalkerState> = (0..4).map(|_| WalkerState::new(&m)).collect();
    ss[2].net.y[0][0] = f64::NAN;
    let mut alone = ss[2].clone();
    let mut batch = Batch::with(Simd::Lanes);
    // The step in lanes finds the NaN and sets the fault, as the walker alone does.
    assert_eq!(batch.step(std::slice::from_ref(&m), &mut ss), 4);
    step(&m, &mut alone);
    assert!(ss[2].faulted());
    assert_eq!(ss[2].net.fault, alone.net.fault);
    let frozen = bits(&ss[2]);
    assert_eq!(batch.step(std::slice::from_ref(&m), &mut ss), 0, "a group with a fault is stepped alone");
    assert_eq!(bits(&ss[2]), frozen, "a faulted walker does not advance");
    assert!(!ss[0].faulted() && ss[0].net.step == 2);
}

#[test]
fn the_environment_switch_turns_the_lanes_off() {
    // Batch::new reads CPGWALK_SIMD; the whole suite also runs with CPGWALK_SIMD=off (make
    // test-nosimd), where the tests above still take the lanes they ask for explicitly.
    let expect = if std::env::var("CPGWALK_SIMD").is_ok_and(|v| v.eq_ignore_ascii_case("off")) { Simd::Off } else { Simd::Lanes };
    assert_eq!(Batch::new().simd(), expect);
}

#[test]
fn batched_runs_equal_the_runs_alone() {
    // Every shipped walker scenario in one batch of runs (different durations, terrains,
    // controls): rows, touchdowns and metrics bit for bit those of run_walker alone.
    let models: Vec<WalkerModel> = walker_scenarios().into_iter().map(|(_, m)| m).collect();
    let runs = cpgwalk::batch_run::run_walkers(&models, &mut Batch::with(Simd::Lanes), |_, _| {});
    assert_eq!(runs.len(), models.len());
    for (m, r) in models.iter().zip(runs) {
        let (b, a) = (r.unwrap(), cpgwalk::walker_run::run_walker(m, |_, _| {}).unwrap());
        let bits = |d: &[f64]| d.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert!(bits(&b.data) == bits(&a.data), "{}: rows differ", m.net.name);
        assert_eq!(format!("{:?} {:?}", b.steps, b.metrics), format!("{:?} {:?}", a.steps, a.metrics), "{}", m.net.name);
    }
}
