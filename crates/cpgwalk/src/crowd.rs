//! A crowd: many walkers of one walker scenario, each with its own live PG values, stepped
//! together by the SIMD batch ([`crate::batch::Batch`]) — what the browser viewer's crowd mode
//! runs (through `bindings/wasm`).
//!
//! The walkers share one model, the scenario's own [`Sim`]'s: a crowd's walkers differ only in
//! their states (a live [`Sim::set`] writes the state, never the model), and their gait rules are
//! the same at the same step. So a step of the crowd is what [`Sim::step`] does for each walker
//! alone — the scheduled gait blends into the model ([`apply_style_ramps`]), then the walker's
//! step — with every walker's step taken by the batch. Each walker is equal bit for bit to the
//! same [`Sim`] with the same live changes, stepped alone (tests/crowd.rs). A change of terrain
//! is the shared [`Sim`]'s own ([`Sim::set_terrain_toml`]), so it is the lone walker's too.

use crate::batch::{Batch, Simd};
use crate::error::ScenarioError;
use crate::live::Sim;
use crate::walker::WalkerState;
use crate::walker_run::{apply_style_ramps, push_row};
use std::fmt;

/// Many walkers of one scenario stepped together. Stepping never allocates.
#[derive(Clone, Debug)]
pub struct Crowd {
    /// The scenario as a walker: its model is every walker's; its own state is not stepped.
    base: Sim,
    /// Each walker's state.
    states: Vec<WalkerState>,
    /// The batch's lanes.
    batch: Batch,
}

/// What a walker of a crowd may be given before it starts: live PG parameter values only (so
/// that the walkers can share their model).
pub struct WalkerSetup<'a>(&'a mut Sim);

impl WalkerSetup<'_> {
    /// [`Sim::set`]: parameter `param` of the PGs `target` names, for this walker.
    pub fn set(&mut self, target: &str, param: &str, value: f64) -> Result<(), ScenarioError> {
        self.0.set(target, param, value)
    }
}

/// Why a crowd could not be made.
#[derive(Clone, Debug, PartialEq)]
pub enum CrowdError {
    /// The scenario is a network's.
    NotAWalker,
    /// Walker `.0`'s setup was refused.
    Walker(usize, ScenarioError),
}

impl fmt::Display for CrowdError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CrowdError::NotAWalker => write!(f, "crowd mode needs a walker scenario"),
            CrowdError::Walker(i, e) => write!(f, "crowd walker {i}: {e}"),
        }
    }
}

impl std::error::Error for CrowdError {}

impl Crowd {
    /// `count` walkers of the walker scenario `base` (as it stands, at its start), walker `i`
    /// given its live values by `setup(i, …)` at step 0. The batch steps in lanes unless the
    /// environment has `CPGWALK_SIMD=off` ([`Batch::new`]).
    pub fn new(base: &Sim, count: usize, mut setup: impl FnMut(usize, &mut WalkerSetup) -> Result<(), ScenarioError>) -> Result<Crowd, CrowdError> {
        if !base.is_walker() {
            return Err(CrowdError::NotAWalker);
        }
        let mut states = Vec::with_capacity(count);
        for i in 0..count {
            let mut s = base.clone();
            setup(i, &mut WalkerSetup(&mut s)).map_err(|e| CrowdError::Walker(i, e))?;
            let Sim::Walker { state, .. } = s else { unreachable!("a clone of a walker") };
            states.push(*state);
        }
        Ok(Crowd { base: base.clone(), states, batch: Batch::new() })
    }

    /// How the batch steps the networks (lanes, or each walker alone); results are the same.
    pub fn set_simd(&mut self, simd: Simd) {
        self.batch = Batch::with(simd);
    }

    /// The batch's instruction set, for reports ([`Batch::isa`]).
    pub fn isa(&self) -> &'static str {
        self.batch.isa()
    }

    /// Number of walkers.
    pub fn len(&self) -> usize {
        self.states.len()
    }

    /// Whether the crowd has no walkers.
    pub fn is_empty(&self) -> bool {
        self.states.is_empty()
    }

    /// The scenario every walker walks (with the crowd's terrain changes).
    pub fn sim(&self) -> &Sim {
        &self.base
    }

    /// Walker `i`'s state.
    pub fn state(&self, i: usize) -> &WalkerState {
        &self.states[i]
    }

    /// How many walkers have faulted (they stand still).
    pub fn faulted(&self) -> usize {
        self.states.iter().filter(|s| s.faulted()).count()
    }

    /// Advances every walker `n` steps, as [`Sim::step`] would each alone. Never allocates.
    pub fn step(&mut self, n: u64) {
        let Sim::Walker { model, .. } = &mut self.base else { return };
        for _ in 0..n {
            // Every walker that still steps is at the same step: its gait rules are all of theirs.
            let Some(s) = self.states.iter().find(|s| !s.faulted()) else { return };
            apply_style_ramps(model, s);
            self.batch.step(std::slice::from_ref(&**model), &mut self.states);
        }
    }

    /// Walker `i`'s row of `trajectory.csv` (as [`Sim::row`]: cleared, then filled).
    pub fn row(&self, i: usize, out: &mut Vec<f64>) {
        out.clear();
        if let Sim::Walker { model, .. } = &self.base {
            push_row(model, &self.states[i], out);
        }
    }

    /// Replaces every walker's terrain, as [`Sim::set_terrain_toml`] does for one.
    pub fn set_terrain_toml(&mut self, text: &str) -> Result<(), ScenarioError> {
        self.base.set_terrain_toml(text)
    }
}
