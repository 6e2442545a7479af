//! Live style blends: a change of walking style or of the speed and cadence targets while the
//! walker walks, blended over a ramp time (the viewer's Style panel).
//!
//! A blend made after `n` steps is exactly a `[[schedule]]` entry at `t = n·dt` with that
//! `style` (and `speed`, `cadence`) and `ramp` (tested bit for bit in `tests/live_style.rs`):
//! the [`Sim`] records it in its session log ([`crate::session::LiveStyle`]) and runs the
//! scenario's schedule with its blends appended, so the session scenario replays it. Like a
//! scheduled style, a blend moves the PGs' values (`c`, `b`, `T1`, `T2`, `M`) linearly over the
//! ramp; the gait rules stay those of the start (`docs/styles.md`).
//!
//! Also the style and target calls (`Sim::set_style`, `set_target`, their `_ramp` forms), which
//! before the first step restart the walk with them and after it are a blend.

use crate::error::ScenarioError;
use crate::live::Sim;
use crate::model::ScheduleSlot;
use crate::session::LiveStyle;
use crate::spec::Spec;
use crate::state::PENDING;
use crate::style_toml::StyleSpec;
use crate::walker::{WalkerModel, WalkerState};
use crate::walker_compile::compile_walker;

type R<T> = Result<T, ScenarioError>;

pub use crate::style_ramp::MAX_RAMP;

impl Sim {
    /// Blends from the current values to `style` (a preset name or a `[walker.style]` table;
    /// `None`: the walker's own style) with the speed and cadence targets, over `ramp` seconds
    /// from the next step on. Validated like a scheduled style (keys under `style`); on error
    /// nothing changes. Needs manual control.
    pub fn blend_style(&mut self, style: Option<StyleSpec>, speed: Option<f64>, cadence: Option<f64>, ramp: f64) -> R<()> {
        let spec = self.walker_spec()?.clone();
        crate::compile::in_range("ramp", ramp, (0.0, MAX_RAMP), "s")?;
        if style.is_none() && speed.is_none() && cadence.is_none() {
            return Err(ScenarioError::invalid("style", "{}", "give a style, a speed or a cadence to blend to"));
        }
        let blend = LiveStyle { step: self.steps_taken(), style, speed, cadence, ramp };
        let mut styles = self.session().styles.clone();
        styles.push(blend.clone());
        let m = compile_running(&spec, &styles, self.net_model().dt)?;
        if let Sim::Walker { model, state, .. } = self {
            install(model, state, m.net.schedule);
            // The blend's gait rules ramp as a scheduled style's do.
            model.gait_ramps = m.gait_ramps;
        }
        self.log_mut().styles.push(blend);
        Ok(())
    }

    /// Back to the scenario's own schedule, without the session's blends (before a reset).
    pub(crate) fn drop_blends(&mut self) {
        if self.session().styles.is_empty() {
            return;
        }
        let Ok(m) = self.walker_spec().and_then(compile_walker) else { return };
        if let Sim::Walker { model, state, .. } = self {
            install(model, state, m.net.schedule);
            // The gait rules too: a blend's ramp may have moved them.
            (model.gait, model.gait_ramps) = (m.gait, m.gait_ramps);
        }
    }

    /// After a restyle before the first step: the walk starts again from the (new) model, with
    /// the session's blends in its schedule and its step-0 parameter changes and pushes kept.
    pub(crate) fn restart_styled(&mut self) -> R<()> {
        let spec = self.walker_spec()?.clone();
        let m = compile_running(&spec, &self.session().styles, self.net_model().dt)?;
        let sets: Vec<(Vec<usize>, crate::params::Param, f64)> =
            self.session().sets.iter().map(|e| Ok((self.resolve(&e.target)?, e.param, e.value))).collect::<R<_>>()?;
        if let Sim::Walker { model, state, pushes, .. } = self {
            model.net.schedule = m.net.schedule;
            model.gait_ramps = m.gait_ramps;
            // A fresh state, not a reset: its buffers are sized by the model (the gait
            // rules' windows scale with the style's tempo).
            **state = WalkerState::new(model);
            for (pgs, p, v) in sets {
                pgs.into_iter().for_each(|i| state.net.write_param(i, p, v));
            }
            crate::live::apply_pushes(pushes, &mut state.net);
        }
        Ok(())
    }
}

/// The walker of `spec` with the blends appended to its schedule (the duration stretched to
/// hold them): its schedule is what the live walk runs. An error in a blend is reported
/// under `style` (its own keys follow: `style.stride`, `style.speed`, …).
fn compile_running(spec: &Spec, styles: &[LiveStyle], dt: f64) -> R<WalkerModel> {
    let mut running = spec.clone();
    let first = running.schedule.len();
    for b in styles {
        let e = b.entry(dt);
        running.duration = running.duration.max(e.at + b.ramp);
        running.schedule.push(e);
    }
    compile_walker(&running).map_err(|e| match e {
        ScenarioError::Invalid { key, value, allowed, line } => {
            let key = (first..running.schedule.len()).find_map(|j| key.strip_prefix(&format!("schedule[{j}]")).map(|rest| format!("style{rest}"))).unwrap_or(key);
            let key = key.replace("style.style", "style");
            ScenarioError::Invalid { key, value, allowed, line }
        }
        e => e,
    })
}

/// Puts a new schedule into a running walker: the slots started so far are the same slots (a
/// blend starts now or later, so its slots sort after them), the rest are pending.
pub(crate) fn install(model: &mut WalkerModel, state: &mut WalkerState, schedule: Vec<ScheduleSlot>) {
    let (n, done) = (schedule.len(), state.net.next_slot.min(schedule.len()));
    model.net.schedule = schedule;
    state.net.slot_start.resize(n, 0.0);
    state.net.slot_status.resize(n, PENDING);
    state.net.slot_status[done..].iter_mut().for_each(|s| *s = PENDING);
}

/// What [`Sim::blend_style_toml`] reads: `style = "tired"` or `style = { preset = …, knob = … }`,
/// and `speed`, `cadence`.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct BlendSpec {
    style: Option<StyleSpec>,
    speed: Option<f64>,
    cadence: Option<f64>,
}

impl Sim {
    /// [`Sim::blend_style`] with the style and targets given as TOML text, e.g.
    /// `style = { preset = "tired", stride = 1.1 }` and `speed = 1.4` (what the viewer sends).
    pub fn blend_style_toml(&mut self, text: &str, ramp: f64) -> R<()> {
        let b: BlendSpec = toml::from_str(text).map_err(|e| ScenarioError::invalid("style", format!("{text:?}"), format!("not a style table: {}", e.message())))?;
        self.blend_style(b.style, b.speed, b.cadence, ramp)
    }
}

impl Sim {
    /// The style and targets of the TOML [`Sim::blend_style_toml`] takes, set at once
    /// ([`Sim::set_style`], then [`Sim::set_target`]): before the first step, the walk starts
    /// as a scenario with them in `[walker]` would.
    pub fn start_style_toml(&mut self, text: &str) -> R<()> {
        let b: BlendSpec = toml::from_str(text).map_err(|e| ScenarioError::invalid("style", format!("{text:?}"), format!("not a style table: {}", e.message())))?;
        let before = self.clone();
        let res = (|| {
            if let Some(s) = b.style {
                self.set_style(s)?;
            }
            if b.speed.is_some() || b.cadence.is_some() {
                self.set_target(b.speed, b.cadence)?;
            }
            Ok(())
        })();
        if res.is_err() {
            *self = before;
        }
        res
    }
}

/// Style and target changes: at once, or blended over a ramp.
impl Sim {
    /// Sets the walking style (a preset name or a `[walker.style]` table; `docs/styles.md`)
    /// from the next step on, at once: [`Sim::set_style_ramp`] with no ramp.
    pub fn set_style(&mut self, style: crate::style_spec::StyleSpec) -> R<()> {
        self.set_style_ramp(style, 0.0)
    }

    /// Changes the walking style over `ramp` seconds (0: at once). Before the first step the
    /// walk starts as a scenario with this `[walker] style` would; after it, this is
    /// [`Sim::blend_style`]: the scheduled style entry at this step (the session replays it),
    /// whose PG values and gait rules blend from where they are and, under `auto`, whose
    /// controller values take over. `ramp` must be from 0 to 60 s (key `ramp`); on error
    /// nothing changes.
    pub fn set_style_ramp(&mut self, style: crate::style_spec::StyleSpec, ramp: f64) -> R<()> {
        if self.steps_taken() > 0 {
            return self.blend_style(Some(style), None, None, ramp).map_err(walker_keys);
        }
        let mut spec = self.walker_spec()?.clone();
        spec.walker.as_mut().expect("a walker").style = Some(style);
        self.restart_with(spec, ramp)?;
        self.record_whole("walker.style".to_string());
        Ok(())
    }

    /// Sets speed (m/s) and/or cadence (steps/min) targets from the next step on, at once
    /// ([`Sim::set_target_ramp`] with no ramp).
    pub fn set_target(&mut self, speed: Option<f64>, cadence: Option<f64>) -> R<()> {
        self.set_target_ramp(speed, cadence, 0.0)
    }

    /// Speed and cadence targets (the `[walker] speed`/`cadence` keys; `docs/styles.md`) over
    /// `ramp` seconds, as [`Sim::set_style_ramp`]: before the first step the walk starts with
    /// them (`None` clears one); after it, [`Sim::blend_style`] to them (`None`: not a
    /// target; at least one is needed). Validated like the file; on error nothing changes.
    pub fn set_target_ramp(&mut self, speed: Option<f64>, cadence: Option<f64>, ramp: f64) -> R<()> {
        if self.steps_taken() > 0 {
            return self.blend_style(None, speed, cadence, ramp).map_err(walker_keys);
        }
        let mut spec = self.walker_spec()?.clone();
        let w = spec.walker.as_mut().expect("a walker");
        (w.speed, w.cadence) = (speed, cadence);
        self.restart_with(spec, ramp)?;
        self.record_whole("walker.speed".to_string());
        Ok(())
    }

    /// Before the first step: the walk starts afresh from a walker spec whose style or
    /// targets changed, exactly as a scenario file with them would (the session stays exact).
    fn restart_with(&mut self, spec: Spec, ramp_s: f64) -> R<()> {
        crate::compile::in_range("ramp", ramp_s, (0.0, crate::style_ramp::MAX_RAMP), "s")?;
        let m = compile_walker(&spec)?;
        self.replace_walker(spec, |model| *model = m);
        self.restart_styled()
    }
}

/// A blend's error under the `[walker]` keys these calls stand for (`style.stride` is
/// `walker.style.stride`, `style.speed` is `walker.speed`).
fn walker_keys(e: ScenarioError) -> ScenarioError {
    match e {
        ScenarioError::Invalid { key, value, allowed, line } => {
            let key = match key.strip_prefix("style") {
                Some(rest @ (".speed" | ".cadence")) => format!("walker{rest}"),
                Some(rest) if rest.is_empty() || rest.starts_with('.') => format!("walker.style{rest}"),
                _ => key,
            };
            ScenarioError::Invalid { key, value, allowed, line }
        }
        e => e,
    }
}
