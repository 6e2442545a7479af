//! The paper found its values by hand; the tuner finds them from the flat-ground values
//! (c = 1, k = 5), judged by the tuned scenario's own run.

use cpgwalk_tune::{goal::metric, tune, Goal, Problem, TuneOptions, Vary};
use std::path::Path;

fn scenario(rel: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios").join(rel)).unwrap()
}

fn problem(base: &str, vary: &[&str], goals: &[&str]) -> Problem {
    Problem::new(base, vary.iter().map(|v| Vary::parse(v).unwrap()).collect(), goals.iter().map(|g| Goal::parse(g).unwrap()).collect()).unwrap()
}

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap().install(f)
}

/// Fig. 12 from the flat values: a (c, k) that climbs all 20 treads cleanly in 8 s, and the same
/// answer on one thread and on two.
#[test]
fn tune_finds_stair_values_from_the_flat_ones() {
    let base = scenario("paper/fig12_stairs.toml").replace("c = 1.7", "c = 1.0").replace("k = 13.0", "k = 5.0");
    let p = problem(&base, &["walker.c=0.8:2.5", "walker.k=2:15"], &["clean", "reach_end"]);
    let opt = TuneOptions { budget: 150, seed: 1, ..Default::default() };
    let one = in_pool(1, || tune(&p, &opt, |_| true).unwrap());
    let two = in_pool(2, || tune(&p, &opt, |_| true).unwrap());
    assert_eq!(one.best.values, two.best.values, "the thread count changed the result");
    assert_eq!(one.toml, two.toml);
    assert!(one.base.cost > 1.0, "the flat values do not climb: {:?}", one.base.penalties);
    assert_eq!(one.best.cost, 0.0, "{:?} at {:?}", one.best.penalties, one.best.values);
    assert!(one.evals <= 150);
    // Judged again from the tuned file: no riser hit, a touchdown on the top, 3 m up, past the
    // last riser (x = 7.2 m). (It asked for one past x = 7.5 m before the swing toe lift limit of
    // issue 10: the values this search finds, c = 1.72, k = 9.46, now land on the top at
    // x = 7.28 m, t = 7.48 s, and the 8 s run ends before the next touchdown.)
    let (_, c) = cpgwalk::compile_scenario_toml(&one.toml).unwrap();
    let cpgwalk::Compiled::Walker(m) = c else { panic!("not a walker") };
    let run = cpgwalk::walker_run::run_walker(&m, |_, _| {}).unwrap();
    assert_eq!(run.metrics.riser_hits, 0);
    assert!(!run.metrics.stalled);
    assert!(run.metrics.steps.iter().any(|s| s.x >= 7.2 && (s.y - 3.0).abs() < 1e-9), "no touchdown on the top: {:?} at {:?}", run.metrics.steps.last(), one.best.values);
}

/// Fig. 13: per-hip damping that walks the uneven footing faster and more regularly than equal
/// damping (the paper lowered b on the high side by hand: 0.4 / 1.0).
#[test]
fn tune_finds_per_hip_damping_better_than_equal() {
    let base = scenario("paper/fig13_uneven.toml").replace("b = 0.4", "b = 1.0");
    let p = problem(&base, &["walker.pg.LH.b=0.2:1.5", "walker.pg.RH.b=0.2:1.5"], &["max:speed_mps", "min:step_length_cv", "clean"]);
    let t = tune(&p, &TuneOptions { budget: 150, seed: 1, ..Default::default() }, |_| true).unwrap();
    let (eq, best) = (t.base.metrics.as_ref().unwrap(), t.best.metrics.as_ref().unwrap());
    let (v0, v1) = (metric(eq, "speed_mps").unwrap(), metric(best, "speed_mps").unwrap());
    let (cv0, cv1) = (metric(eq, "step_length_cv").unwrap(), metric(best, "step_length_cv").unwrap());
    assert!(v1 > 1.2 * v0, "speed {v1} vs equal b {v0}");
    assert!(cv1 < 0.8 * cv0, "step length cv {cv1} vs equal b {cv0}");
    assert_eq!(t.best.penalties[2], 0.0, "not clean");
    assert!(t.best.values[0] < t.best.values[1], "the high side (LH) gets the lower damping, as in the paper: {:?}", t.best.values);
}

/// Fig. 11: the `c` that gives the 5° slope the flat step length (the paper's c = 1.5 gave longer
/// steps).
#[test]
fn tune_finds_the_slope_excitation_for_the_flat_step_length() {
    let flat = problem(&scenario("paper/fig08_flat_arms.toml"), &["walker.c=0.8:2.0"], &["clean"]).evaluate(&[1.0]);
    let want = metric(flat.metrics.as_ref().unwrap(), "step_length_m").unwrap();
    let p = problem(&scenario("paper/fig11_slope_c10.toml"), &["walker.c=0.8:2.5"], &[&format!("step_length_m={want}"), "clean"]);
    let t = tune(&p, &TuneOptions { budget: 100, seed: 1, ..Default::default() }, |_| true).unwrap();
    let got = metric(t.best.metrics.as_ref().unwrap(), "step_length_m").unwrap();
    assert!((got / want - 1.0).abs() < 0.005, "step length {got} vs flat {want}");
    assert!(t.best.values[0] > 1.0, "uphill needs more excitation than flat: {:?}", t.best.values);
    assert!(t.base.penalties[0] > 0.1, "c = 1 on the slope should miss by more: {:?}", t.base.penalties);
}

#[test]
fn the_search_stays_in_the_ranges_and_the_budget() {
    let p = problem(&scenario("paper/fig11_slope_c10.toml"), &["walker.c=1.2:1.3", "walker.k=4:6"], &["max:speed_mps"]);
    let t = tune(&p, &TuneOptions { budget: 40, seed: 7, ..Default::default() }, |_| true).unwrap();
    assert!(t.evals <= 40, "{}", t.evals);
    for g in &t.history {
        assert!((1.2..=1.3).contains(&g.overall_best_values[0]) && (4.0..=6.0).contains(&g.overall_best_values[1]), "{g:?}");
        assert!(g.overall_best_cost <= g.best_cost);
    }
    assert!(t.history.windows(2).all(|w| w[1].overall_best_cost <= w[0].overall_best_cost));
    // Stopping from the progress callback ends the search after that generation.
    let mut n = 0;
    let short = tune(&p, &TuneOptions { budget: 40, seed: 7, ..Default::default() }, |_| { n += 1; n < 2 }).unwrap();
    assert_eq!(short.history.len(), 2);
}

#[test]
fn bad_problems_are_refused_naming_the_key() {
    let base = scenario("paper/fig11_slope_c10.toml");
    let new = |v: &str, g: &str| Problem::new(&base, vec![Vary::parse(v).unwrap()], vec![Goal::parse(g).unwrap()]).unwrap_err().to_string();
    assert!(new("walker.nope=0:1", "clean").contains("nope"));
    assert!(new("walker.c=0.8:99", "clean").contains("walker.c"), "{}", new("walker.c=0.8:99", "clean"));
    assert!(new("walker.c=0.8:2", "min:no_such_metric").contains("no_such_metric"));
    assert!(new("duration.x=0:1", "clean").contains("not a table"));
    let p = problem(&base, &["walker.c=0.8:2.0"], &["clean"]);
    assert!(tune(&p, &TuneOptions { budget: 3, ..Default::default() }, |_| true).unwrap_err().to_string().contains("--budget"));
}
