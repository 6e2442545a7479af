//! Mutable, preallocated simulation state of a compiled [`Model`].

use crate::model::Model;
use crate::oscillator::{self, Coeffs, Kind, STATE_LEN};
use crate::params::{Param, PgJointParams};

/// Where and when the state first became non-finite (NaN or ±∞).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fault {
    /// Step index after which the state was found non-finite.
    pub step: u64,
    /// Time at the end of that step, s.
    pub t: f64,
    /// PG index.
    pub pg: usize,
    /// State variable index (see [`oscillator::VAR_NAMES`]).
    pub var: usize,
}

/// Schedule slot status.
pub(crate) const PENDING: u8 = 0;
pub(crate) const ACTIVE: u8 = 1;
pub(crate) const DONE: u8 = 2;

/// Mutable state of a simulation. All buffers are allocated here, once; `step` never allocates.
#[derive(Clone, Debug)]
pub struct State {
    /// Number of steps taken; the current time is `step · dt`.
    pub step: u64,
    /// PG states, one array per PG (`x1, x2, v1, v2, theta, omega`).
    pub y: Vec<[f64; STATE_LEN]>,
    /// Current parameters of each PG (changed by the schedule or by [`State::set_param`]).
    pub params: Vec<PgJointParams>,
    /// Set when the state became non-finite; `step` does nothing once set.
    pub fault: Option<Fault>,
    pub(crate) coeffs: Vec<Coeffs>,
    kinds: Vec<Kind>,
    feedback: Vec<bool>,
    /// Whether any PG is of another kind than Matsuoka (the step then dispatches on it).
    pub(crate) mixed: bool,
    /// Disturbance added to `f` of each PG during the current step.
    pub(crate) dist: Vec<f64>,
    /// Caller-supplied extra input added to `f` of each PG (live pushes), rad.
    pub external: Vec<f64>,
    /// RK4: the weighted sum of stage derivatives; Euler: the derivative.
    pub(crate) acc: Vec<[f64; STATE_LEN]>,
    /// RK4 stage points.
    pub(crate) tmp_a: Vec<[f64; STATE_LEN]>,
    pub(crate) tmp_b: Vec<[f64; STATE_LEN]>,
    pub(crate) slot_start: Vec<f64>,
    pub(crate) slot_status: Vec<u8>,
    pub(crate) next_slot: usize,
    pub(crate) active_lo: usize,
}

impl State {
    /// A fresh state at t = 0 with the model's initial values.
    pub fn new(model: &Model) -> State {
        let n = model.pgs.len();
        let z = vec![[0.0; STATE_LEN]; n];
        let mut s = State {
            step: 0,
            y: z.clone(),
            params: vec![PgJointParams::default(); n],
            fault: None,
            coeffs: vec![Coeffs::default(); n],
            kinds: model.pgs.iter().map(|p| p.kind).collect(),
            feedback: model.pgs.iter().map(|p| p.feedback).collect(),
            mixed: model.pgs.iter().any(|p| p.kind != Kind::Matsuoka),
            dist: vec![0.0; n],
            external: vec![0.0; n],
            acc: z.clone(),
            tmp_a: z.clone(),
            tmp_b: z,
            slot_start: vec![0.0; model.schedule.len()],
            slot_status: vec![PENDING; model.schedule.len()],
            next_slot: 0,
            active_lo: 0,
        };
        s.reset(model);
        s
    }

    /// Back to t = 0 and the model's initial values, without allocating.
    pub fn reset(&mut self, model: &Model) {
        self.step = 0;
        self.fault = None;
        for (i, pg) in model.pgs.iter().enumerate() {
            self.y[i] = pg.init;
            self.params[i] = pg.params;
            self.coeffs[i] = Coeffs::new(&pg.kind, &pg.params, pg.feedback);
        }
        self.dist.iter_mut().for_each(|d| *d = 0.0);
        self.external.iter_mut().for_each(|d| *d = 0.0);
        self.slot_status.iter_mut().for_each(|s| *s = PENDING);
        self.next_slot = 0;
        self.active_lo = 0;
    }

    /// Current time, s.
    pub fn t(&self, model: &Model) -> f64 {
        model.time(self.step)
    }

    /// The state slice of PG `i`.
    pub fn pg(&self, i: usize) -> &[f64; STATE_LEN] {
        &self.y[i]
    }

    /// θ_out of PG `i`, rad.
    pub fn theta_out(&self, i: usize) -> f64 {
        oscillator::theta_out(&self.coeffs[i], self.pg(i))
    }

    /// The feedback value `f` of PG `i` at the current time (joint angle or 0, plus the
    /// disturbances and external input acting now).
    pub fn f(&self, model: &Model, i: usize) -> f64 {
        let d = model.disturbance_at(i, self.step) + self.external[i];
        oscillator::feedback_value(self.pg(i), model.pgs[i].feedback, d)
    }

    /// Sets a parameter of PG `i` now (a live change). The value is checked against the
    /// parameter's range and against the time step's stability limit; on error nothing changes.
    pub fn set_param(&mut self, model: &Model, i: usize, p: Param, v: f64) -> Result<(), String> {
        self.check_param(model, i, p, v)?;
        self.write_param(i, p, v);
        Ok(())
    }

    /// Whether [`State::set_param`] would accept `v` for parameter `p` of PG `i` now (changes
    /// nothing).
    pub fn check_param(&self, model: &Model, i: usize, p: Param, v: f64) -> Result<(), String> {
        let pg = &model.pgs[i];
        if !pg.kind.has_param(p) {
            return Err(format!("{} is not a parameter of PG '{}', a {} oscillator", p.key(), pg.name, pg.kind.key()));
        }
        let (lo, hi) = p.range();
        if !(v.is_finite() && v >= lo && v <= hi) {
            return Err(format!("{} = {v} is out of range: allowed {lo} to {hi}", p.key()));
        }
        let mut q = self.params[i];
        q.set(p, v);
        let m = crate::analysis::pg_step_margin(model.integrator, pg, &q, model.input_weight(i), model.dt);
        if m < 1.0 {
            return Err(format!(
                "{} = {v} would make dt = {} s unstable for PG '{}' (stability margin {m:.2} < 1)",
                p.key(),
                model.dt,
                model.pgs[i].name
            ));
        }
        Ok(())
    }

    /// Writes a parameter and refreshes the precomputed coefficients (no checks).
    pub(crate) fn write_param(&mut self, i: usize, p: Param, v: f64) {
        self.params[i].set(p, v);
        self.coeffs[i] = Coeffs::new(&self.kinds[i], &self.params[i], self.feedback[i]);
    }
}
