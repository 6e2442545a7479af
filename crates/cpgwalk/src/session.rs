//! The record of a live session: every live change a [`crate::Sim`] accepted, with the step it
//! was made after, and the scenario that replays the session.
//!
//! A live change after `n` steps equals a scenario entry at `t = n·dt` (tested bit for bit in
//! `tests/live.rs`): a parameter change is a `[[schedule]]` step change `at = t`, a push a
//! `[[disturbance]]` from `start = t` to `end = t + duration`. Live gait, control and terrain
//! changes cannot be scheduled: the scenario holds them as whole-walk settings (the `Sim` folds
//! them into its spec), so the replay matches the live walk only up to the first one made after
//! the start ([`SessionLog::exact`] says whether there was one).

use crate::params::Param;
use crate::spec::{DisturbanceSpec, ScheduleSpec, SetList, Spec, Target};
use crate::style_toml::StyleSpec;

/// A live parameter change, after `step` steps.
#[derive(Clone, Debug, PartialEq)]
pub struct LiveSet {
    /// Steps taken when it was made.
    pub step: u64,
    /// The target as given (a PG name, `*`, a group, or several separated by commas).
    pub target: String,
    /// The parameter.
    pub param: Param,
    /// The new value.
    pub value: f64,
}

/// A live push, after `step` steps: `value` rad added to `f` for `duration` s.
#[derive(Clone, Debug, PartialEq)]
pub struct LivePush {
    /// Steps taken when it was made.
    pub step: u64,
    /// The target as given.
    pub target: String,
    /// Added to `f`, rad.
    pub value: f64,
    /// How long, s.
    pub duration: f64,
}

/// A live style blend, after `step` steps: a `[[schedule]]` style entry at `t = step·dt`.
#[derive(Clone, Debug, PartialEq)]
pub struct LiveStyle {
    /// Steps taken when it was made.
    pub step: u64,
    /// The style to blend to (`None`: the walker's own, with the targets below).
    pub style: Option<StyleSpec>,
    /// Speed target, m/s.
    pub speed: Option<f64>,
    /// Cadence target, steps/min.
    pub cadence: Option<f64>,
    /// Blend time, s (0: at once).
    pub ramp: f64,
}

impl LiveStyle {
    /// The blend as a `[[schedule]]` entry of a walk of time step `dt`.
    pub fn entry(&self, dt: f64) -> ScheduleSpec {
        ScheduleSpec { at: self.step as f64 * dt, target: Target::all(), set: SetList::new(), ramp: Some(self.ramp), style: self.style.clone().map(Box::new), speed: self.speed, cadence: self.cadence, gait: None, auto: None }
    }
}

/// A live change saved as a whole-walk setting (a gait rule, the control mode, the terrain).
#[derive(Clone, Debug, PartialEq)]
pub struct WholeWalkChange {
    /// Steps taken when it was made.
    pub step: u64,
    /// What changed, as a scenario key (`walker.gait.k_f`, `walker.control`, `terrain`).
    pub what: String,
}

/// Every live change of a session, in the order made.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SessionLog {
    /// Parameter changes.
    pub sets: Vec<LiveSet>,
    /// Pushes.
    pub pushes: Vec<LivePush>,
    /// Gait, control and terrain changes.
    pub whole: Vec<WholeWalkChange>,
    /// Style blends.
    pub styles: Vec<LiveStyle>,
}

/// A target string as a scenario target: several names separated by commas become a list.
fn target_of(s: &str) -> Target {
    let parts: Vec<String> = s.split(',').map(|p| p.trim().to_string()).collect();
    if parts.len() == 1 {
        Target::One(parts[0].clone())
    } else {
        Target::Many(parts)
    }
}

impl SessionLog {
    /// Forgets everything (after a reset: the session starts again).
    pub fn clear(&mut self) {
        self.sets.clear();
        self.pushes.clear();
        self.whole.clear();
        self.styles.clear();
    }

    /// Whether the session scenario replays the whole session: no gait, control or terrain
    /// change after the start.
    pub fn exact(&self) -> bool {
        self.whole.iter().all(|w| w.step == 0)
    }

    /// The scenario of a session of `steps` steps of `dt`, from `spec` (the scenario as it
    /// stands, live gait, control and terrain changes folded in): `duration = steps·dt`, the
    /// schedule changes and disturbances that start at or after it left out (within the session
    /// they never acted), the disturbances cut at it, and the live changes appended as
    /// `[[schedule]]` step changes and `[[disturbance]]` entries.
    pub fn scenario(&self, spec: &Spec, dt: f64, steps: u64) -> Spec {
        let duration = steps as f64 * dt;
        let mut s = spec.clone();
        s.duration = duration;
        s.schedule.retain(|e| e.at < duration);
        s.disturbances.retain(|d| d.start < duration);
        for d in &mut s.disturbances {
            d.end = d.end.min(duration);
        }
        // Live changes by the step they were made after; at one step the parameter changes
        // come before the style blends, as the live walk applies them (a blend starts from the
        // values set at its step).
        let mut live: Vec<(u64, u8, ScheduleSpec)> = Vec::with_capacity(self.sets.len() + self.styles.len());
        for e in self.sets.iter().filter(|e| e.step < steps) {
            let set = SetList::from_iter([(e.param.key(), e.value)]);
            live.push((e.step, 0, ScheduleSpec { at: e.step as f64 * dt, target: target_of(&e.target), set, ramp: None, style: None, speed: None, cadence: None, gait: None, auto: None }));
        }
        live.extend(self.styles.iter().filter(|e| e.step < steps).map(|e| (e.step, 1, e.entry(dt))));
        live.sort_by_key(|e| (e.0, e.1));
        s.schedule.extend(live.into_iter().map(|e| e.2));
        for p in self.pushes.iter().filter(|p| p.step < steps) {
            let start = p.step as f64 * dt;
            s.disturbances.push(DisturbanceSpec { target: target_of(&p.target), start, end: (start + p.duration).min(duration), value: p.value });
        }
        s
    }

    /// [`SessionLog::scenario`] as TOML text, headed by comments that say what it is (and, if
    /// it is not [`exact`](SessionLog::exact), which changes it holds as whole-walk settings).
    pub fn toml(&self, spec: &Spec, dt: f64, steps: u64) -> String {
        let scenario = self.scenario(spec, dt, steps);
        let mut notes = vec![
            format!("# Saved by the cpgwalk viewer: {:?} s of live session.", scenario.duration),
            "# Live parameter changes are [[schedule]] step changes, pushes are [[disturbance]] entries;".to_string(),
            "# `cpgwalk run` on this file reproduces the walk.".to_string(),
        ];
        if !self.exact() {
            let w: Vec<String> = self.whole.iter().filter(|w| w.step > 0).map(|w| format!("{} at t = {:?} s", w.what, w.step as f64 * dt)).collect();
            notes.push(format!("# Not exact: {} changed mid-walk; such changes are saved as whole-walk settings.", w.join(", ")));
        }
        let body = toml::to_string(&scenario).unwrap_or_else(|e| format!("# could not write the scenario: {e}\n"));
        format!("{}\n{body}", notes.join("\n"))
    }
}
