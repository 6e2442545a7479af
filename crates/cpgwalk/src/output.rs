//! One output type for a finished run of either kind: its [`Layout`], its sampled rows and its
//! metrics. [`run`] is what `cpgwalk run`, the Python package (`cpgwalk.run`, `cpgwalk.batch`)
//! and every other whole-run caller use, so they all get the same numbers from the same code.

use crate::layout::Layout;
use crate::metrics::{self, Metrics};
use crate::run::{column, RunError};
use crate::scenario::Compiled;
use crate::batch::Batch;
use crate::walker::WalkerModel;
use crate::walker_run::{run_walker, WalkerMetrics};
use serde::Serialize;

/// The metrics of a run, as `metrics.json` writes them (the inner value, untagged).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum RunMetrics {
    /// A network's PG metrics.
    Network(Metrics),
    /// A walker's gait metrics (with its PG metrics flattened in).
    Walker(Box<WalkerMetrics>),
}

/// A finished run: columns, rows and metrics.
#[derive(Clone, Debug)]
pub struct Output {
    /// The row layout (names, units, groups) of `data`.
    pub layout: Layout,
    /// Sampled rows, row-major, `layout.len()` values per row (the values of `trajectory.csv`;
    /// `stance` as 0 = left, 1 = right).
    pub data: Vec<f64>,
    /// The metrics of `metrics.json`.
    pub metrics: RunMetrics,
}

impl Output {
    /// Column names, in order.
    pub fn columns(&self) -> Vec<String> {
        self.layout.names()
    }

    /// Number of sampled rows.
    pub fn rows(&self) -> usize {
        self.data.len() / self.layout.len().max(1)
    }

    /// One sampled column by name.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        column(&self.columns(), &self.data, name)
    }

    /// The gait metrics, for a walker run.
    pub fn walker_metrics(&self) -> Option<&WalkerMetrics> {
        match &self.metrics {
            RunMetrics::Walker(m) => Some(m),
            RunMetrics::Network(_) => None,
        }
    }

    /// The PG metrics (a walker's four PGs, or the network's).
    pub fn pg_metrics(&self) -> &Metrics {
        match &self.metrics {
            RunMetrics::Walker(m) => &m.pg,
            RunMetrics::Network(m) => m,
        }
    }
}

/// Runs a compiled scenario of either kind from t = 0 to its duration. `progress(done, total)`
/// is called every few thousand steps.
pub fn run(c: &Compiled, progress: impl FnMut(u64, u64)) -> Result<Output, RunError> {
    match c {
        Compiled::Network(m) => {
            let r = crate::run::run(m, progress)?;
            let metrics = RunMetrics::Network(metrics::compute(m, &r));
            Ok(Output { layout: Layout::network(m), data: r.data, metrics })
        }
        Compiled::Walker(m) => {
            let r = run_walker(m, progress)?;
            Ok(Output { layout: Layout::walker(), data: r.data, metrics: RunMetrics::Walker(Box::new(r.metrics)) })
        }
    }
}

/// Runs many walker scenarios to their ends, their walkers stepped together by `batch`
/// ([`crate::batch_run::run_walkers`]); output `i` is equal bit for bit to [`run`] of
/// `models[i]` alone. `progress(k, longest)` as there (steps of the longest run).
pub fn run_walkers(models: &[WalkerModel], batch: &mut Batch, progress: impl FnMut(u64, u64)) -> Vec<Result<Output, RunError>> {
    let runs = crate::batch_run::run_walkers(models, batch, progress);
    runs.into_iter().map(|r| r.map(|r| Output { layout: Layout::walker(), data: r.data, metrics: RunMetrics::Walker(Box::new(r.metrics)) })).collect()
}

impl Compiled {
    /// Runs it to its end: [`run`].
    pub fn run(&self, progress: impl FnMut(u64, u64)) -> Result<Output, RunError> {
        run(self, progress)
    }

    /// The row layout of its runs and of its live rows.
    pub fn layout(&self) -> Layout {
        Layout::of(self)
    }
}
