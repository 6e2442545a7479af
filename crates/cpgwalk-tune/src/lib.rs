//! Black-box tuning of cpgwalk scenarios: CMA-ES over any numeric scenario keys (dotted paths,
//! each with a range), towards goals computed from the run's metrics. What `cpgwalk tune` and
//! Python's `cpgwalk.tune` run.
//!
//! Why CMA-ES: the objective (a whole walk, judged by counts such as riser hits and by
//! thresholds) is discontinuous and has no gradient; CMA-ES is the established derivative-free
//! method for a few to a few dozen continuous parameters, invariant to scaling and rotation of
//! the search space, and needs no tuning of its own beyond a start point and a step size
//! (Hansen, "The CMA Evolution Strategy: A Tutorial", 2016). It comes from the `cmaes` crate.
//!
//! Determinism: the search depends only on the base, the keys, the goals, the budget and the
//! seed. Candidates of a generation are evaluated in parallel (rayon, in the pool the caller
//! installs) and collected in order, so the thread count never changes the result.

#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod corridors;
pub mod courses;
pub mod goal;
pub mod keys;
pub mod style_courses;
mod problem;
mod search;

pub use goal::Goal;
pub use keys::Vary;
pub use problem::{Evaluation, Problem};
pub use search::{tune, Generation, TuneOptions, Tuned};

/// Why tuning could not start or finish.
#[derive(Debug, thiserror::Error)]
pub enum TuneError {
    /// Bad input: a key, a range, a goal, the budget, or a base scenario that does not compile.
    #[error("{0}")]
    Input(String),
}
