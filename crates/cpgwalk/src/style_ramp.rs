//! Blending the gait rules of a style change over a ramp (a scheduled `style`, which is also
//! what a live blend is, `live_style.rs`): the knee rule, the knee floor and PD, the minimum
//! swing, the elbows, the bounce and the trunk lean move linearly from the values they had when
//! the ramp started to the new style's, as the PGs' `c`, `b`, `T1`, `T2`, `M` do in the
//! schedule. Under `auto` the ramp also carries the new style's controller values, which
//! take over at its start (the controller's own time constant smooths the `c` and `b` it sets).
//!
//! Pure: [`latest`] is the ramp in force at a step and [`GaitRamp::gait_at`] its gait; the
//! drivers (`walker_run`, the live `Sim`, the batch) write them into the model before each
//! step (`walker_run::apply_style_ramps`).

use crate::auto::AutoParams;
use crate::gait::GaitParams;

/// Longest blend of a style change, s.
pub const MAX_RAMP: f64 = 60.0;

/// One blend of the gait rules: from `from` at `at_step` to `to` over `steps` steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaitRamp {
    /// First step of the ramp.
    pub at_step: u64,
    /// Length of the ramp, steps (0: at once).
    pub steps: u64,
    /// The gait rules when it starts.
    pub from: GaitParams,
    /// The gait rules it ends at.
    pub to: GaitParams,
    /// Under `auto`: the new style's controller values, from `at_step` on (`None` under manual
    /// control).
    pub auto: Option<AutoParams>,
}

impl GaitRamp {
    /// The gait rules at step `n` (from `at_step` on): `from` blended toward `to`.
    pub fn gait_at(&self, n: u64) -> GaitParams {
        let elapsed = n.saturating_sub(self.at_step);
        if elapsed >= self.steps {
            self.to
        } else {
            lerp(&self.from, &self.to, elapsed as f64 / self.steps as f64)
        }
    }
}

/// `a` + (`b` − `a`)·`u`, field by field (the window and pre-roll, which shape the start only,
/// are `b`'s).
pub fn lerp(a: &GaitParams, b: &GaitParams, u: f64) -> GaitParams {
    let l = |x: f64, y: f64| if x == y { y } else { x + (y - x) * u };
    GaitParams {
        k_f: l(a.k_f, b.k_f),
        a_f: l(a.a_f, b.a_f),
        knee_min: l(a.knee_min, b.knee_min),
        hip_offset: l(a.hip_offset, b.hip_offset),
        min_swing: l(a.min_swing, b.min_swing),
        touchdown_ahead: l(a.touchdown_ahead, b.touchdown_ahead),
        knee_kp: l(a.knee_kp, b.knee_kp),
        knee_kd: l(a.knee_kd, b.knee_kd),
        elbow_gain: l(a.elbow_gain, b.elbow_gain),
        elbow_base: l(a.elbow_base, b.elbow_base),
        clearance: l(a.clearance, b.clearance),
        step_down_gain: l(a.step_down_gain, b.step_down_gain),
        stair_lean: l(a.stair_lean, b.stair_lean),
        bounce: l(a.bounce, b.bounce),
        trunk_lean: l(a.trunk_lean, b.trunk_lean),
        ..*b
    }
}

/// The gait rules at step `n` under `ramps` (sorted by start), `None` before the first one
/// starts: a later ramp takes over from an earlier one at its start.
pub fn gait_at(ramps: &[GaitRamp], n: u64) -> Option<GaitParams> {
    latest(ramps, n).map(|r| r.gait_at(n))
}

/// The ramp in force at step `n` under `ramps` (sorted by start): the last one started.
pub fn latest(ramps: &[GaitRamp], n: u64) -> Option<&GaitRamp> {
    let started = ramps.partition_point(|r| r.at_step <= n);
    ramps.get(started.checked_sub(1)?)
}

/// A ramp from the gait at `at_step` (under the earlier `ramps`, or `start`) to `to`, with the
/// controller values `auto` from its start.
pub fn ramp_from(ramps: &[GaitRamp], start: &GaitParams, at_step: u64, steps: u64, to: GaitParams, auto: Option<AutoParams>) -> GaitRamp {
    GaitRamp { at_step, steps, from: gait_at(ramps, at_step).unwrap_or(*start), to, auto }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ramp_moves_linearly_and_a_later_one_takes_over() {
        let a = GaitParams::default();
        let b = GaitParams { k_f: 0.5, trunk_lean: 0.2, ..a };
        let r1 = ramp_from(&[], &a, 100, 100, b, None);
        let ramps = [r1, ramp_from(&[r1], &a, 150, 10, a, None)];
        assert_eq!(gait_at(&ramps, 99), None);
        assert_eq!(gait_at(&ramps, 100), Some(a));
        let mid = gait_at(&ramps, 125).unwrap();
        assert!((mid.k_f - 0.3875).abs() < 1e-12 && (mid.trunk_lean - 0.05).abs() < 1e-12);
        // The second ramp starts where the first had got to, and ends at its own target.
        assert!((ramps[1].from.k_f - 0.425).abs() < 1e-12);
        assert_eq!(gait_at(&ramps, 160), Some(a));
    }
}
