//! Live control of a running simulation: what the browser viewer and the Python package wrap.
//!
//! A [`Sim`] owns a compiled scenario of either kind (a network or the walker) and its state.
//! Between steps a caller may change PG parameters ([`Sim::set`]), push the PGs
//! ([`Sim::push`]), and, for the walker, change gait rules, the control mode and the terrain
//! without restarting the walk ([`Sim::set_gait`], [`Sim::set_control`], [`Sim::set_terrain_toml`]).
//! Every change is validated by the same code as a scenario file (same keys, same ranges, same
//! stability check) and applies from the next step; on error nothing changes.
//!
//! A change made after `n` steps is exactly a scenario entry at `t = n·dt`: a
//! [`Sim::set`] equals a `[[schedule]]` step change `at = t`, and a [`Sim::push`] equals a
//! `[[disturbance]]` with `start = t`, `end = t + duration` (tested). So a live session can be
//! saved as a scenario that reproduces it.

use crate::compile::{resolve_target, to_step};
use crate::error::ScenarioError;
use crate::integrator;
use crate::layout::Layout;
use crate::model::Model;
use crate::params::Param;
use crate::run;
use crate::phase::PhaseTracker;
use crate::scenario::{compile_scenario, parse_toml, Compiled};
use crate::session::{LivePush, LiveSet, SessionLog};
use crate::spec::{Spec, Target};
use crate::state::State;
use crate::walker::{self, Control, WalkerModel, WalkerState};
use crate::walker_compile::{compile_walker, expand_groups};
use crate::walker_run;

type R<T> = Result<T, ScenarioError>;

/// How many recent touchdowns [`Sim::gait_stats`] averages over.
pub const STATS_STEPS: usize = 6;

/// A running simulation of either kind.
#[derive(Clone, Debug)]
pub enum Sim {
    /// A network of oscillators.
    Network {
        /// The scenario as parsed.
        spec: Box<Spec>,
        /// The compiled network.
        model: Box<Model>,
        /// Its state.
        state: Box<State>,
        /// Live pushes.
        pushes: Vec<Push>,
        /// The session's live changes.
        log: SessionLog,
        /// The live phase of PG 1 behind PG 0.
        phase: PhaseTracker,
    },
    /// The walking character.
    Walker {
        /// The scenario as parsed (kept up to date with live gait, control and terrain changes).
        spec: Box<Spec>,
        /// The compiled walker.
        model: Box<WalkerModel>,
        /// Its state.
        state: Box<WalkerState>,
        /// Live pushes.
        pushes: Vec<Push>,
        /// Recent touchdowns `(t, x)`, oldest first.
        touchdowns: Vec<(f64, f64)>,
        /// The session's live changes.
        log: SessionLog,
        /// The live phase of RH behind LH.
        phase: PhaseTracker,
    },
}

/// A live push: `value` added to the `f` of PG `pg` for steps `start..end`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Push {
    /// PG index.
    pub pg: usize,
    /// First step it acts on.
    pub start: u64,
    /// First step it no longer acts on.
    pub end: u64,
    /// Added to `f`, rad.
    pub value: f64,
}

/// Gait numbers over the last few steps (see [`Sim::gait_stats`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GaitStats {
    /// Touchdowns so far (up to [`STATS_STEPS`] are kept).
    pub steps: usize,
    /// Length of the last step (x distance between the last two touchdowns), m.
    pub step_length: f64,
    /// Steps per minute over the recent touchdowns.
    pub cadence: f64,
    /// Forward speed over the recent touchdowns, m/s.
    pub speed: f64,
}

impl Sim {
    /// Parses and compiles scenario TOML of either kind (errors carry line numbers).
    pub fn from_toml(text: &str) -> R<Sim> {
        let (spec, c) = crate::scenario::compile_scenario_toml(text)?;
        Ok(Sim::new(spec, c))
    }

    /// Compiles a parsed spec of either kind.
    pub fn from_spec(spec: Spec) -> R<Sim> {
        let c = compile_scenario(&spec)?;
        Ok(Sim::new(spec, c))
    }

    fn new(spec: Spec, c: Compiled) -> Sim {
        match c {
            Compiled::Network(m) => {
                let state = Box::new(State::new(&m));
                Sim::Network { spec: Box::new(spec), model: Box::new(m), state, pushes: Vec::with_capacity(16), log: SessionLog::default(), phase: PhaseTracker::default() }
            }
            Compiled::Walker(m) => {
                let state = Box::new(WalkerState::new(&m));
                let touchdowns = Vec::with_capacity(STATS_STEPS + 1);
                Sim::Walker { spec: Box::new(spec), model: m, state, pushes: Vec::with_capacity(16), touchdowns, log: SessionLog::default(), phase: PhaseTracker::default() }
            }
        }
    }

    /// Whether this is the walker.
    pub fn is_walker(&self) -> bool {
        matches!(self, Sim::Walker { .. })
    }

    /// The scenario as it stands (with live gait, control and terrain changes folded in).
    pub fn spec(&self) -> &Spec {
        match self {
            Sim::Network { spec, .. } | Sim::Walker { spec, .. } => spec,
        }
    }

    /// The PG network model (the walker's 4-PG network for a walker).
    pub fn net_model(&self) -> &Model {
        match self {
            Sim::Network { model, .. } => model,
            Sim::Walker { model, .. } => &model.net,
        }
    }

    /// The PG network state.
    pub fn net_state(&self) -> &State {
        match self {
            Sim::Network { state, .. } => state,
            Sim::Walker { state, .. } => &state.net,
        }
    }

    /// PG names, in column order.
    pub fn pg_names(&self) -> Vec<&str> {
        self.net_model().pgs.iter().map(|p| p.name.as_str()).collect()
    }

    /// Current time, s.
    pub fn t(&self) -> f64 {
        self.net_state().t(self.net_model())
    }

    /// Steps taken since the start.
    pub fn steps_taken(&self) -> u64 {
        self.net_state().step
    }

    /// Whether the state became non-finite (stepping then does nothing).
    pub fn faulted(&self) -> bool {
        match self {
            Sim::Network { state, .. } => state.fault.is_some(),
            Sim::Walker { state, .. } => state.faulted(),
        }
    }

    /// Why the simulation stopped, if it became non-finite.
    pub fn fault(&self) -> Option<String> {
        if let Some(f) = self.net_state().fault {
            let pg = &self.net_model().pgs[f.pg].name;
            return Some(format!("the simulation diverged (a value became NaN, infinite or larger than 1e12) at t = {:.6} s in PG '{pg}' (variable {})", f.t, crate::oscillator::VAR_NAMES[f.var]));
        }
        self.faulted().then(|| "the walker's body became non-finite".to_string())
    }

    /// The layout of [`Sim::row`] (names, units, groups), as in `trajectory.csv`.
    pub fn layout(&self) -> Layout {
        match self {
            Sim::Network { model, .. } => Layout::network(model),
            Sim::Walker { .. } => Layout::walker(),
        }
    }

    /// Column names of [`Sim::row`], as in `trajectory.csv`.
    pub fn columns(&self) -> Vec<String> {
        self.layout().names()
    }

    /// The current row of `trajectory.csv` (cleared, then filled; no allocation once `out`
    /// has the capacity of [`Sim::columns`]).
    pub fn row(&self, out: &mut Vec<f64>) {
        out.clear();
        match self {
            Sim::Network { model, state, .. } => run::push_row(model, state, out),
            Sim::Walker { model, state, .. } => walker_run::push_row(model, state, out),
        }
    }

    /// Advances `n` steps (fewer if the state becomes non-finite: see [`Sim::fault`]).
    /// Never allocates.
    pub fn step(&mut self, n: u64) {
        let (dt, two) = (self.net_model().dt, self.net_model().pgs.len() >= 2);
        for _ in 0..n {
            if self.faulted() {
                return;
            }
            let (net, phase) = match self {
                Sim::Network { model, state, pushes, phase, .. } => {
                    integrator::step(model, state);
                    apply_pushes(pushes, state);
                    (&**state, phase)
                }
                Sim::Walker { model, state, pushes, touchdowns, phase, .. } => {
                    walker_run::apply_style_ramps(model, state);
                    walker::step(model, state);
                    apply_pushes(pushes, &mut state.net);
                    if let Some(td) = state.events.touchdown {
                        if touchdowns.len() == STATS_STEPS {
                            touchdowns.remove(0);
                        }
                        touchdowns.push((td.t, td.at.x));
                    }
                    (&state.net, phase)
                }
            };
            if two {
                phase.update(net.step, dt, [net.theta_out(0), net.theta_out(1)]);
            }
        }
    }

    /// Phase lag of PG 1 behind PG 0 (RH behind LH for the walker), degrees in `[0, 360)`,
    /// from their latest upward zero crossings ([`PhaseTracker`]); NaN until measured, and for
    /// a lone PG.
    pub fn phase_deg(&self) -> f64 {
        match self {
            Sim::Network { phase, .. } | Sim::Walker { phase, .. } => phase.deg(),
        }
    }

    /// Back to the documented start of the scenario (live parameter changes and pushes are
    /// dropped; live gait, control and terrain changes are kept).
    pub fn reset(&mut self) {
        // The live blends go with the session: back to the scenario's own schedule.
        self.drop_blends();
        match self {
            Sim::Network { model, state, pushes, log, phase, .. } => {
                state.reset(model);
                pushes.clear();
                log.clear();
                *phase = PhaseTracker::default();
            }
            Sim::Walker { model, state, pushes, touchdowns, log, phase, .. } => {
                state.reset(model);
                pushes.clear();
                touchdowns.clear();
                log.clear();
                *phase = PhaseTracker::default();
            }
        }
    }

    /// The PG indices a target names: a PG name, `"*"`, and for the walker `"hips"` or
    /// `"shoulders"`; several may be separated by commas.
    pub fn resolve(&self, target: &str) -> R<Vec<usize>> {
        let parts: Vec<String> = target.split(',').map(|s| s.trim().to_string()).collect();
        let t = if parts.len() == 1 { Target::One(parts[0].clone()) } else { Target::Many(parts) };
        let t = if self.is_walker() { expand_groups(&t) } else { t };
        resolve_target("target", &t, &self.pg_names())
    }

    /// Sets parameter `param` (`c`, `k`, `b`, `M`, `T1`, `T2`, `B`, `W`) of the PGs `target`
    /// names, from the next step on. Checked against the parameter's range and the time
    /// step's stability limit for every PG before any changes.
    pub fn set(&mut self, target: &str, param: &str, value: f64) -> R<()> {
        let p = Param::from_key(param).ok_or_else(|| {
            ScenarioError::invalid("param", format!("\"{param}\""), "must be one of c, k, b, M, T1, T2, B, W")
        })?;
        let pgs = self.resolve(target)?;
        if let Sim::Walker { model, .. } = self {
            if matches!(model.control, Control::Auto(_)) && matches!(p, Param::C | Param::K | Param::Damping) {
                return Err(ScenarioError::invalid(
                    p.key(),
                    value,
                    "walker.control = \"auto\" sets c, k and b itself: switch to manual control to set them",
                ));
            }
        }
        let (model, state) = match self {
            Sim::Network { model, state, .. } => (&**model, &mut **state),
            Sim::Walker { model, state, .. } => (&model.net, &mut state.net),
        };
        // All or nothing: every PG is checked before any changes.
        for &i in &pgs {
            state.check_param(model, i, p, value).map_err(|e| ScenarioError::invalid(format!("{}.{}", model.pgs[i].name, p.key()), value, e))?;
        }
        for &i in &pgs {
            state.write_param(i, p, value);
            // As a `[[schedule]]` step change would, the value takes over from a scheduled
            // ramp of this parameter that is still running (else the ramp would overwrite it).
            crate::schedule::take_over(model, state, i, p);
        }
        let step = self.steps_taken();
        self.log_mut().sets.push(LiveSet { step, target: target.to_string(), param: p, value });
        Ok(())
    }

    /// The current value of parameter `param` of PG `pg`.
    pub fn get(&self, pg: &str, param: &str) -> R<f64> {
        let p = Param::from_key(param).ok_or_else(|| ScenarioError::invalid("param", format!("\"{param}\""), "must be one of c, k, b, M, T1, T2, B, W"))?;
        let i = self.resolve(pg)?;
        if i.len() != 1 {
            return Err(ScenarioError::invalid("target", format!("\"{pg}\""), "must name one PG"));
        }
        Ok(self.net_state().params[i[0]].get(p))
    }

    /// Adds `value` (rad) to the feedback `f` of the PGs `target` names for the next
    /// `duration` seconds (a push; like a `[[disturbance]]` starting now).
    pub fn push(&mut self, target: &str, value: f64, duration: f64) -> R<()> {
        let pgs = self.resolve(target)?;
        crate::compile::in_range("value", value, (-100.0, 100.0), "rad")?;
        crate::compile::in_range("duration", duration, (0.0, 1000.0), "s")?;
        let (dt, now) = (self.net_model().dt, self.steps_taken());
        let t = self.t();
        let (start, end) = (to_step(t, dt), to_step(t + duration, dt));
        let pushes = match self {
            Sim::Network { pushes, .. } | Sim::Walker { pushes, .. } => pushes,
        };
        pushes.retain(|p| p.end > now);
        pushes.extend(pgs.into_iter().map(|pg| Push { pg, start, end, value }));
        let (pushes, state) = match self {
            Sim::Network { pushes, state, .. } => (&*pushes, &mut **state),
            Sim::Walker { pushes, state, .. } => (&*pushes, &mut state.net),
        };
        apply_pushes(pushes, state);
        self.log_mut().pushes.push(LivePush { step: now, target: target.to_string(), value, duration });
        Ok(())
    }

    /// Sets a gait rule (`walker.gait.KEY`) of the walker, from the next step on. Validated
    /// like the scenario file. `offset_window` and `preroll` shape the start and cannot change
    /// mid-walk.
    pub fn set_gait(&mut self, key: &str, value: f64) -> R<()> {
        if key == "offset_window" || key == "preroll" {
            return Err(ScenarioError::invalid(format!("walker.gait.{key}"), value, "shapes the start of the walk: set it in the scenario file"));
        }
        let mut spec = self.walker_spec()?.clone();
        let w = spec.walker.as_mut().expect("a walker");
        let mut table = toml::Table::try_from(w.gait.unwrap_or_default()).expect("a flat table of numbers");
        table.insert(key.to_string(), toml::Value::Float(value));
        w.gait = Some(table.try_into().map_err(|_| {
            ScenarioError::invalid(format!("walker.gait.{key}"), value, "unknown gait rule: see docs/scenario.md, [walker.gait]")
        })?);
        let m = compile_walker(&spec)?;
        self.replace_walker(spec, |model| model.gait = m.gait);
        self.record_whole(format!("walker.gait.{key}"));
        Ok(())
    }

    /// Switches the walker between `"manual"` and `"auto"` control, from the next step on.
    /// Manual control keeps the values auto control had reached.
    pub fn set_control(&mut self, control: &str) -> R<()> {
        if !self.session().styles.is_empty() {
            return Err(ScenarioError::invalid("walker.control", format!("\"{control}\""), "this session has a live style blend, made under the control it has now (under auto the controller sets c and b, under manual the blend does): reset the walk first"));
        }
        let mut spec = self.walker_spec()?.clone();
        spec.walker.as_mut().expect("a walker").control = Some(control.to_string());
        let m = compile_walker(&spec)?;
        self.replace_walker(spec, |model| model.control = m.control);
        self.record_whole("walker.control".to_string());
        Ok(())
    }

    /// Replaces the walker's terrain with a `[terrain]` table given as TOML text (the same
    /// keys as in a scenario file: `course = [...]`, or `[terrain.left]` and `[terrain.right]`),
    /// without restarting the walk. Errors name the key as in a scenario file.
    pub fn set_terrain_toml(&mut self, text: &str) -> R<()> {
        let mut spec = self.walker_spec()?.clone();
        let wrapped = format!("duration = 1.0\n{text}");
        let t = parse_toml(&wrapped)?;
        spec.terrain = t.terrain;
        let m = compile_walker(&spec)?;
        self.replace_walker(spec, |model| model.terrain = m.terrain);
        self.record_whole("terrain".to_string());
        Ok(())
    }

    /// Gait numbers over the last [`STATS_STEPS`] touchdowns (zeros for a network, or before
    /// two touchdowns).
    pub fn gait_stats(&self) -> GaitStats {
        let Sim::Walker { touchdowns: td, .. } = self else { return GaitStats::default() };
        let n = td.len();
        if n < 2 {
            return GaitStats { steps: n, ..GaitStats::default() };
        }
        let (t0, x0) = td[0];
        let (t1, x1) = td[n - 1];
        let span = t1 - t0;
        GaitStats {
            steps: n,
            step_length: x1 - td[n - 2].1,
            cadence: walker_run::cadence_spm(n, span).unwrap_or(0.0),
            speed: if span > 0.0 { (x1 - x0) / span } else { 0.0 },
        }
    }

    /// The value gait rule `walker.gait.KEY` has in the running model (its default if the
    /// scenario leaves it out).
    pub fn gait(&self, key: &str) -> R<f64> {
        let Sim::Walker { model, .. } = self else {
            return Err(ScenarioError::invalid("walker", "missing", "this is a network scenario: gait rules belong to a walker"));
        };
        model.gait.get(key).ok_or_else(|| ScenarioError::invalid(format!("walker.gait.{key}"), "?", "unknown gait rule: see docs/scenario.md, [walker.gait]"))
    }

    pub(crate) fn walker_spec(&self) -> R<&Spec> {
        match self {
            Sim::Walker { spec, .. } => Ok(spec),
            Sim::Network { .. } => Err(ScenarioError::invalid("walker", "missing", "this is a network scenario: gait, control and terrain belong to a walker")),
        }
    }

    pub(crate) fn replace_walker(&mut self, new_spec: Spec, f: impl FnOnce(&mut WalkerModel)) {
        if let Sim::Walker { spec, model, .. } = self {
            **spec = new_spec;
            f(model);
        }
    }
}

/// Sets each PG's external input to the sum of the pushes acting on the coming step (kept
/// current after every step, so the `f` reported between steps includes them, as it does a
/// scenario's disturbances).
pub(crate) fn apply_pushes(pushes: &[Push], state: &mut State) {
    let n = state.step;
    state.external.iter_mut().for_each(|e| *e = 0.0);
    for p in pushes {
        if p.start <= n && n < p.end {
            state.external[p.pg] += p.value;
        }
    }
}
