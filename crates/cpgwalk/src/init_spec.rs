//! The `init = { ... }` table of a PG's initial state, shared by `[[oscillator]]` (`spec.rs`)
//! and `[walker.pg.NAME]` (`walker_spec.rs`).

use serde::{Deserialize, Serialize};

/// The `init = { ... }` table.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitSpec {
    /// Firing rate of neuron 1 (Matsuoka), or `x` (Hopf).
    pub x1: Option<f64>,
    /// Firing rate of neuron 2 (Matsuoka), or `y` (Hopf).
    pub x2: Option<f64>,
    /// Adaptation of neuron 1 (Matsuoka only).
    pub v1: Option<f64>,
    /// Adaptation of neuron 2 (Matsuoka only).
    pub v2: Option<f64>,
    /// Joint angle, rad.
    pub theta: Option<f64>,
    /// Joint angular velocity, rad/s.
    pub omega: Option<f64>,
}

impl InitSpec {
    /// The values in state order (see `oscillator::VAR_NAMES`).
    pub fn values(&self) -> [Option<f64>; 6] {
        [self.x1, self.x2, self.v1, self.v2, self.theta, self.omega]
    }
}
