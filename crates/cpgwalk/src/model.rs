//! The compiled, immutable model: everything `step` needs, validated once by `compile()`.

use crate::oscillator::{Kind, STATE_LEN};
use crate::params::{Param, PgJointParams};

/// Fixed-step integration scheme.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Integrator {
    /// Classic fourth-order Runge–Kutta (the reference). Inputs held constant within a step.
    #[default]
    Rk4,
    /// Semi-implicit (symplectic) Euler: neurons and ω explicit, then θ from the new ω.
    Euler,
}

impl Integrator {
    /// The name used in scenario files.
    pub fn key(self) -> &'static str {
        match self {
            Integrator::Rk4 => "rk4",
            Integrator::Euler => "euler",
        }
    }
}

/// One compiled pattern generator.
#[derive(Clone, Debug, PartialEq)]
pub struct PgModel {
    /// Unique name (CSV column prefix).
    pub name: String,
    /// The kind of oscillator, with its kind-only parameters.
    pub kind: Kind,
    /// Parameters at t = 0.
    pub params: PgJointParams,
    /// Whether the joint angle is fed back as `f` (false: `f` = 0 plus disturbances).
    pub feedback: bool,
    /// Initial state `x1, x2, v1, v2, theta, omega`.
    pub init: [f64; STATE_LEN],
}

/// One directed link: neuron i of `to` receives `+ w · y_i` of `from`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// Source PG index.
    pub from: usize,
    /// Receiving PG index.
    pub to: usize,
    /// Weight (`w < 0` inhibits, `w > 0` excites).
    pub w: f64,
}

pub use crate::disturbance_index::DisturbanceModel;

/// One scheduled change of one parameter of one PG (a scenario `[[schedule]]` entry expands
/// into one slot per target PG and parameter).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScheduleSlot {
    /// Index in the scenario's `[[schedule]]` list.
    pub source: usize,
    /// Target PG index.
    pub pg: usize,
    /// Which parameter.
    pub param: Param,
    /// Final value.
    pub value: f64,
    /// Step index at which the change starts (first step with `n·dt >= at`).
    pub at_step: u64,
    /// Ramp duration in steps (0 = step change).
    pub ramp_steps: u64,
}

/// The compiled model. Immutable; create a [`crate::State`] from it to simulate.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// Scenario name.
    pub name: String,
    /// Simulated duration, s.
    pub duration: f64,
    /// Integration time step, s.
    pub dt: f64,
    /// Number of steps to cover `duration`.
    pub n_steps: u64,
    /// Output sampling: one trajectory row every `sample_every` steps.
    pub sample_every: u64,
    /// Integration scheme.
    pub integrator: Integrator,
    /// The PGs, in file order.
    pub pgs: Vec<PgModel>,
    /// Directed coupling links (symmetric ones expanded), in file order.
    pub links: Vec<Link>,
    /// Disturbances, one per target PG.
    pub disturbances: Vec<DisturbanceModel>,
    /// Schedule slots, sorted by start step (stable: file order within a step).
    pub schedule: Vec<ScheduleSlot>,
    /// Start of the steady part used for metrics, s.
    pub steady_from: f64,
    /// Incoming links per PG, compressed: links into PG `i` are `in_from/in_w[in_start[i]..in_start[i+1]]`.
    pub(crate) in_start: Vec<usize>,
    pub(crate) in_from: Vec<usize>,
    pub(crate) in_w: Vec<f64>,
    /// The links laid out for stepping the PGs in lanes, if they fit ([`crate::pg_lanes`]).
    pub(crate) pg_lanes: Option<crate::pg_lanes::PgLanes>,
    /// `disturbances` as per-PG sums over time, for [`Model::disturbance_at`].
    pub(crate) dist_index: crate::disturbance_index::DisturbanceIndex,
}

impl Model {
    /// Builds the incoming-link index (a stable counting sort by receiver: file order within
    /// each receiver, linear in the number of links); called by `compile()`.
    pub(crate) fn index_links(&mut self) {
        let n = self.pgs.len();
        let mut start = vec![0; n + 1];
        for l in &self.links {
            start[l.to + 1] += 1;
        }
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut next = start.clone();
        self.in_from = vec![0; self.links.len()];
        self.in_w = vec![0.0; self.links.len()];
        for l in &self.links {
            let k = next[l.to];
            self.in_from[k] = l.from;
            self.in_w[k] = l.w;
            next[l.to] += 1;
        }
        self.in_start = start;
        self.pg_lanes = crate::pg_lanes::PgLanes::new(n, &self.in_start, &self.in_from, &self.in_w);
    }

    /// Builds the disturbance index; called by `compile()`.
    pub(crate) fn index_disturbances(&mut self) {
        self.dist_index = crate::disturbance_index::DisturbanceIndex::new(&self.disturbances, self.pgs.len());
    }

    /// Index of the PG with this name.
    pub fn pg_index(&self, name: &str) -> Option<usize> {
        self.pgs.iter().position(|p| p.name == name)
    }

    /// Sum of |w| of the links into PG `i`.
    pub fn input_weight(&self, i: usize) -> f64 {
        self.in_w[self.in_start[i]..self.in_start[i + 1]].iter().map(|w| w.abs()).sum()
    }

    /// Time of step `n`, s.
    pub fn time(&self, n: u64) -> f64 {
        n as f64 * self.dt
    }
}

impl Model {
    /// Sum of the disturbances acting on PG `pg` during step `n`.
    pub fn disturbance_at(&self, pg: usize, n: u64) -> f64 {
        self.dist_index.at(pg, n)
    }
}
