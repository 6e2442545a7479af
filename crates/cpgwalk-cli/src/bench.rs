//! `cpgwalk bench`: walker steps per second on one thread and for a batch of independent
//! walkers across all cores (rayon). A measurement to read, not a test: the numbers depend on
//! the machine and on what else it is doing.

use crate::{load, Failure};
use cpgwalk::batch::Batch;
use rayon::prelude::*;
use std::path::Path;
use std::time::Instant;

/// The default benchmark scenario: flat walking at the reference values.
const DEFAULT: &str = include_str!("../../../scenarios/paper/fig08_flat_arms.toml");

fn walker_from(scenario: Option<&Path>) -> Result<cpgwalk::walker::WalkerModel, Failure> {
    let compiled = match scenario {
        Some(p) => load(p)?.1,
        None => cpgwalk::compile_scenario_toml(DEFAULT).map_err(|e| Failure::internal(e.to_string()))?.1,
    };
    match compiled {
        cpgwalk::Compiled::Walker(m) => Ok(*m),
        cpgwalk::Compiled::Network(_) => Err(Failure::input("cpgwalk bench needs a walker scenario ([walker] table)")),
    }
}

/// Steps one walker through `steps` steps (restarting at the end of the scenario).
fn walk(m: &cpgwalk::walker::WalkerModel, steps: u64) -> f64 {
    let mut s = cpgwalk::walker::WalkerState::new(m);
    for _ in 0..steps {
        cpgwalk::walker::step(m, &mut s);
        if s.net.step >= m.net.n_steps {
            s.reset(m);
        }
    }
    s.hip.x
}

/// Steps `states` together through `steps` steps of the batch ([`cpgwalk::batch`]: their
/// networks lane-parallel), each walker restarting at the end of the scenario.
fn walk_batch(mut batch: Batch, m: &cpgwalk::walker::WalkerModel, states: &mut [cpgwalk::walker::WalkerState], steps: u64) -> f64 {
    let models = std::slice::from_ref(m);
    for _ in 0..steps {
        batch.step(models, states);
        for s in states.iter_mut() {
            if s.net.step >= m.net.n_steps {
                s.reset(m);
            }
        }
    }
    states.iter().map(|s| s.hip.x).sum()
}

pub fn bench(scenario: Option<&Path>, walkers: usize, steps: u64) -> Result<(), Failure> {
    if !(1..=100_000).contains(&walkers) {
        return Err(Failure::input(format!("--walkers = {walkers}: must be from 1 to 100000")));
    }
    if !(1000..=100_000_000).contains(&steps) {
        return Err(Failure::input(format!("--steps = {steps}: must be from 1000 to 100000000")));
    }
    let m = walker_from(scenario)?;
    let threads = rayon::current_num_threads();
    // One thread, one walker.
    let t0 = Instant::now();
    std::hint::black_box(walk(&m, steps));
    let single = t0.elapsed().as_secs_f64();
    // A batch on one thread, then on all of them (each thread a share of the walkers, a
    // multiple of the lanes, stepped as one batch).
    let per = (steps / walkers as u64).max(1000);
    let batch = Batch::new();
    // Walkers at different phases of the walk (walker i started i·37 mod 1000 steps ahead,
    // outside the timing): identical walkers would share every branch and cache line.
    let start = cpgwalk::walker::WalkerState::new(&m);
    let fresh = || {
        let mut v = vec![start.clone(); walkers];
        for (i, s) in v.iter_mut().enumerate() {
            (0..(i * 37) % 1000).for_each(|_| cpgwalk::walker::step(&m, s));
        }
        v
    };
    let mut states = fresh();
    let t1 = Instant::now();
    std::hint::black_box(walk_batch(batch.clone(), &m, &mut states, per));
    let batch1 = t1.elapsed().as_secs_f64();
    let mut states = fresh();
    let share = walkers.div_ceil(threads).div_ceil(4) * 4;
    let t2 = Instant::now();
    std::hint::black_box(states.par_chunks_mut(share).map(|c| walk_batch(batch.clone(), &m, c, per)).sum::<f64>());
    let batch_n = t2.elapsed().as_secs_f64();
    let total = per as f64 * walkers as f64;
    outln!("{:<34} {:>16} {:>14}", "run", "walker-steps/s", "ns/step");
    outln!("{:<34} {:>16.0} {:>14.1}", "1 walker, 1 thread", steps as f64 / single, single * 1e9 / steps as f64);
    outln!("{:<34} {:>16.0} {:>14.1}", format!("{walkers} walkers, 1 thread"), total / batch1, batch1 * 1e9 / total);
    outln!("{:<34} {:>16.0} {:>14.1}", format!("{walkers} walkers, {threads} threads"), total / batch_n, batch_n * 1e9 / total);
    outln!("batch speed-up on {threads} threads: {:.2}x; lanes: {}", batch1 / batch_n, batch.isa());
    Ok(())
}
