//! The CMA-ES search over a [`Problem`].
//!
//! The search runs in unit coordinates: each key's range is mapped to [0, 1], so one step size
//! fits every key. A candidate outside the box is evaluated at its nearest point inside and pays
//! `BOUND_PENALTY` times its squared distance to the box (Hansen's recommended boundary
//! handling: repair for evaluation, penalise the distance), which keeps the search inside.

use crate::problem::{Evaluation, Problem};
use crate::TuneError;
use cmaes::{CMAESOptions, DVector};

const BOUND_PENALTY: f64 = 100.0;

/// How to search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TuneOptions {
    /// Most scenario runs to spend, counting the base's run and the best point's final run. Default 200.
    pub budget: usize,
    /// Seed of the search's random numbers. Default 1.
    pub seed: u64,
    /// Initial step size as a fraction of each key's range. Default 0.3.
    pub sigma0: f64,
    /// Candidates per generation; `None` is CMA-ES's default, 4 + ⌊3 ln n⌋.
    pub population: Option<usize>,
}

impl Default for TuneOptions {
    fn default() -> Self {
        TuneOptions { budget: 200, seed: 1, sigma0: 0.3, population: None }
    }
}

/// One generation of the search.
#[derive(Clone, Debug, PartialEq)]
pub struct Generation {
    /// Generation number, from 1.
    pub generation: usize,
    /// Scenario runs so far.
    pub evals: usize,
    /// Lowest cost in this generation.
    pub best_cost: f64,
    /// Lowest cost so far.
    pub overall_best_cost: f64,
    /// The values of the best point so far.
    pub overall_best_values: Vec<f64>,
    /// The step size (fraction of the ranges).
    pub sigma: f64,
}

/// The result of a search.
#[derive(Clone, Debug)]
pub struct Tuned {
    /// The best point found, evaluated (metrics and per-goal penalties).
    pub best: Evaluation,
    /// The base scenario as given, evaluated the same way, for comparison.
    pub base: Evaluation,
    /// The base text with the best values set.
    pub toml: String,
    /// Every generation.
    pub history: Vec<Generation>,
    /// Scenario runs spent.
    pub evals: usize,
}

fn repaired(u: &DVector<f64>) -> (Vec<f64>, f64) {
    let inside: Vec<f64> = u.iter().map(|x| x.clamp(0.0, 1.0)).collect();
    let d2 = u.iter().zip(&inside).map(|(a, b)| (a - b) * (a - b)).sum::<f64>();
    (inside, BOUND_PENALTY * d2)
}

/// The starting point in unit coordinates: the base's values, or the middle of a range the base
/// does not set.
fn start(p: &Problem) -> Vec<f64> {
    p.vary.iter().zip(p.base_values()).map(|(v, b)| b.map_or(0.5, |x| v.unit(x))).collect()
}

/// Searches for the values that minimise the problem's cost. `progress` sees every generation
/// and stops the search by returning `false`. Checks the options: budget and step size.
pub fn tune(p: &Problem, opt: &TuneOptions, mut progress: impl FnMut(&Generation) -> bool) -> Result<Tuned, TuneError> {
    let n = p.vary.len();
    let lambda = opt.population.unwrap_or(4 + (3.0 * (n as f64).ln()).floor() as usize);
    if lambda < 2 {
        return Err(TuneError::Input(format!("population = {lambda}: must be at least 2")));
    }
    if opt.budget < lambda + 2 {
        return Err(TuneError::Input(format!("--budget = {}: must be at least {} (the base's run, the best point's run and one generation of {lambda})", opt.budget, lambda + 2)));
    }
    if !(opt.sigma0.is_finite() && opt.sigma0 > 0.0 && opt.sigma0 <= 1.0) {
        return Err(TuneError::Input(format!("sigma0 = {}: must be in (0, 1]", opt.sigma0)));
    }
    let values = |u: &[f64]| -> Vec<f64> { p.vary.iter().zip(u).map(|(v, x)| v.at(*x)).collect() };
    let base_vals: Vec<f64> = p.vary.iter().zip(p.base_values()).map(|(v, b)| b.unwrap_or_else(|| v.at(0.5))).collect();
    let base = p.evaluate(&base_vals);
    let u0 = start(p);
    let objective = |u: &DVector<f64>| {
        let (inside, pen) = repaired(u);
        p.evaluate(&values(&inside)).cost + pen
    };
    let generations = (opt.budget - 2) / lambda;
    let mut options = CMAESOptions::new(u0.clone(), opt.sigma0).population_size(lambda).seed(opt.seed).max_generations(generations);
    if p.goals.iter().all(|g| g.non_negative()) {
        // Every goal met: nothing left to improve.
        options = options.fun_target(1e-12);
    }
    let mut cma = options.build(objective).map_err(|e| TuneError::Input(format!("CMA-ES options: {e:?}")))?;
    let mut history = Vec::new();
    let mut best_u = u0;
    let mut best_cost = f64::INFINITY;
    loop {
        let done = cma.next_parallel();
        if let Some(b) = cma.overall_best_individual() {
            if b.value < best_cost {
                best_cost = b.value;
                best_u = b.point.iter().copied().collect();
            }
        }
        let g = Generation {
            generation: cma.generation(),
            evals: cma.function_evals() + 2,
            best_cost: cma.current_best_individual().map_or(f64::INFINITY, |b| b.value),
            overall_best_cost: best_cost,
            overall_best_values: values(&repaired(&DVector::from_vec(best_u.clone())).0),
            sigma: cma.sigma(),
        };
        let go_on = progress(&g);
        history.push(g);
        if done.is_some() || !go_on {
            break;
        }
    }
    let best_vals = values(&repaired(&DVector::from_vec(best_u)).0);
    let best = p.evaluate(&best_vals);
    let evals = cma.function_evals() + 2;
    Ok(Tuned { toml: p.scenario(&best_vals)?, best, base, history, evals })
}
