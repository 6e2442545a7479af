//! Running a compiled model to the end and recording what the outputs need.

use crate::integrator::step;
use crate::layout::Layout;
use crate::model::Model;
use crate::oscillator::{VAR_NAMES, X1};
use crate::state::State;
use thiserror::Error;

pub use crate::layout::PG_COLUMNS;

/// A finished run.
#[derive(Clone, Debug)]
pub struct Run {
    /// Column names: `t`, then `NAME.x1 … NAME.f` for every PG.
    pub columns: Vec<String>,
    /// Sampled rows, row-major, `columns.len()` values per row.
    pub data: Vec<f64>,
    /// θ_out of every PG at every step (`n_steps + 1` rows of `n_pgs` values), for metrics.
    pub trace: Vec<f64>,
    /// Number of PGs (width of `trace`).
    pub n_pgs: usize,
}

impl Run {
    /// Number of sampled rows.
    pub fn rows(&self) -> usize {
        self.data.len() / self.columns.len()
    }

    /// One sampled column by name.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        column(&self.columns, &self.data, name)
    }

    /// The full-rate θ_out trace of PG `i`.
    pub fn out_trace(&self, i: usize) -> Vec<f64> {
        self.trace.chunks_exact(self.n_pgs).map(|r| r[i]).collect()
    }
}

/// A run that could not finish.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum RunError {
    /// The state became NaN or infinite.
    #[error("the simulation diverged (a value became NaN, infinite or larger than 1e12) at t = {t:.6} s in oscillator '{pg}' (variable {var}); nothing was written")]
    NonFinite {
        /// Time, s.
        t: f64,
        /// PG name.
        pg: String,
        /// State variable name.
        var: &'static str,
    },
}

/// One column, by name, of row-major `data` with the given column names.
pub fn column(columns: &[String], data: &[f64], name: &str) -> Option<Vec<f64>> {
    let j = columns.iter().position(|c| c == name)?;
    Some(data.chunks_exact(columns.len()).map(|r| r[j]).collect())
}

/// The trajectory column names of a model ([`Layout::network`]).
pub fn columns(model: &Model) -> Vec<String> {
    Layout::network(model).names()
}

/// Appends the sampled row of `state` to `out` (`t` then the PG columns).
pub fn push_row(model: &Model, state: &State, out: &mut Vec<f64>) {
    out.push(state.t(model));
    push_pg_columns(model, state, out);
}

/// Appends the PG columns of `state` (`x1, x2, v1, v2, out, theta, omega, f` per PG).
pub fn push_pg_columns(model: &Model, state: &State, out: &mut Vec<f64>) {
    for i in 0..model.pgs.len() {
        let s = state.pg(i);
        out.extend_from_slice(&s[X1..X1 + 4]);
        out.push(state.theta_out(i));
        out.extend_from_slice(&s[4..6]);
        out.push(state.f(model, i));
    }
}

/// Runs `model` from t = 0 to its duration. `progress(done, total)` is called every few
/// thousand steps.
pub fn run(model: &Model, mut progress: impl FnMut(u64, u64)) -> Result<Run, RunError> {
    let n = model.pgs.len();
    let mut state = State::new(model);
    let columns = columns(model);
    let rows = (model.n_steps / model.sample_every + 1) as usize;
    let mut data = Vec::with_capacity(rows * columns.len());
    let mut trace = Vec::with_capacity((model.n_steps as usize + 1) * n);
    push_row(model, &state, &mut data);
    trace.extend((0..n).map(|i| state.theta_out(i)));
    for k in 1..=model.n_steps {
        step(model, &mut state);
        if let Some(f) = state.fault {
            return Err(RunError::NonFinite { t: f.t, pg: model.pgs[f.pg].name.clone(), var: VAR_NAMES[f.var] });
        }
        trace.extend((0..n).map(|i| state.theta_out(i)));
        if k % model.sample_every == 0 {
            push_row(model, &state, &mut data);
        }
        if k % 4096 == 0 {
            progress(k, model.n_steps);
        }
    }
    progress(model.n_steps, model.n_steps);
    Ok(Run { columns, data, trace, n_pgs: n })
}
