//! The walker's knee phase (a part of `walker.rs`, split out for length): the knee rule's
//! targets — with the stance knee's yields for stepping down and for a flattened bounce, the
//! terminal swing's least flexion with feet, and the stance knee's bound in late single
//! support (feet) — driven through the knees' stiff PD.

use super::{hip_angle, knee_rule, WalkerModel, WalkerState};
use crate::oscillator::OMEGA;
use crate::stance::YIELD_KNEE_MAX;
use crate::swing::STEP_DOWN_MIN;
use crate::vec2::Vec2;

/// Stepping down: when the swing foot (its toe at `toe` a step before) is in front over
/// ground lower than the stance foot and still above it, the stance knee yields in proportion
/// to the gap, lowering the body until the foot can reach (the knee rule alone keeps the
/// stance leg straight, and the foot would hover over a lower step for ever). The extra
/// stance knee flexion, rad.
pub(super) fn step_down_yield(m: &WalkerModel, s: &WalkerState, toe: Vec2) -> f64 {
    let (st, sw) = (s.stance, s.swing());
    let below = m.terrain.course(sw).height(toe.x);
    let front = toe.x > s.stance_toe.x && s.angles.hip[sw] > s.angles.hip[st] && s.swing_time >= m.gait.min_swing;
    if front && below < s.stance_toe.y - STEP_DOWN_MIN {
        m.gait.step_down_gain * (toe.y - below).max(0.0)
    } else {
        0.0
    }
}

/// Bounce below 1 (`bounce.rs`): the extra stance knee flexion that flattens the hip's arc,
/// relative to the knee rule's unclamped value (in stance it is below the knee's range, which
/// would swallow the extra). The hip angle is taken `knee_kd / knee_kp` ahead, the lag of the
/// knee PD behind a ramp, so the knee is bent when the hip passes over the toe.
pub(super) fn bounce_yield(m: &WalkerModel, s: &WalkerState) -> f64 {
    if m.gait.bounce >= 1.0 {
        return 0.0;
    }
    let (st, g) = (s.stance, &m.gait);
    let omega = s.net.pg(st)[OMEGA];
    let raw = g.k_f * (omega + g.a_f);
    let ahead = hip_angle(s, st) + omega * g.knee_kd / g.knee_kp;
    crate::bounce::stance_knee(&m.body, g.bounce, ahead, knee_rule(m, s, st, 0.0)) - raw
}

/// With feet, the shank's angle ahead of the vertical (rad) that the swing knee keeps in terminal
/// swing ([`terminal_swing_knee`]): 3°, near the leg's longest reach down (the heel lowest at
/// about 8° for a neutral foot). Measured on flat ground (Fig. 8 values): 0° gave 17.4 % double
/// support but the knee after heel strike at 25.2° (people 8–25°), 6° 16.2 %.
const TERMINAL_SHANK: f64 = 0.05;

/// Terminal swing (with feet, a swing foot in the air, its thigh past its peak flexion — its
/// PG's ω < 0 — and its swing at least `min_swing` long): the least swing knee flexion, rad,
/// that keeps the shank from swinging ahead of [`TERMINAL_SHANK`]. The knee rule alone
/// straightens the knee there (`k_f·(ω + a_f)` falls as the thigh retracts), which lifts the
/// ankle: the heel hung 5.4 cm above the ground at the thigh's peak and landed only 140 ms
/// after it, so the trailing foot had rolled onto its toe in single support (double support
/// 10 %). Holding the shank near the vertical reaches the ground earlier in the hip PG's cycle.
/// 0 for point feet and outside terminal swing.
fn terminal_swing_knee(m: &WalkerModel, s: &WalkerState, leg: usize) -> f64 {
    let terminal = m.foot.is_some() && s.trail.is_none() && s.net.pg(leg)[OMEGA] < 0.0 && s.swing_time > m.gait.min_swing;
    if terminal { (hip_angle(s, leg) - TERMINAL_SHANK).min(m.body.knee_max) } else { 0.0 }
}

/// The low-passed hip speed below which the walker does not vault over a straight stance
/// knee, m/s: slower (the start, a stall) the stance knee's bound is off and the knee yields as
/// without it. Measured (Fig. 8 values with feet, bound 20°): without this the first heel
/// strike came at 1.33 s instead of 0.36 s, the hip creeping at 0.09 m/s over a hovering swing
/// foot (the yield's floor, half the low-passed speed, decaying with it), and the step cv was
/// 0.0216; with it 0.0088 (0.9 m/s: 0.0080).
const VAULT_SPEED: f64 = 0.6;
/// The low-passed hip speed from which the stance knee's bound is the one set, m/s; from
/// [`VAULT_SPEED`] up to here it eases linearly from the knee yield's own bound (50°) down to
/// it. Measured with the bound the feet default (20°, Fig. 8 values at the hips' `c` = 0.4,
/// 0.73 m/s): switched on at once at 0.6 m/s the walk was irregular (step length cv 0.068,
/// cadence 131.4 steps/min against 128.4 over the rest of `style_target::FEET`); with the ease
/// cv 0.013 and 128.3. Switching at 0.9 m/s instead held the hip still (0 m/s) at `c` 0.95,
/// `k` 4 (0.94 m/s), and a switch with hysteresis (on at 0.9, off under 0.6) left `c` 0.5
/// irregular (cv 0.047; 0.008 with the ease).
const VAULT_FULL_SPEED: f64 = 0.9;

/// The stance knee's bound is off where either foot's ground has a vertical face (a riser, a
/// footing's edge) from this far behind the stance foot's pivot to [`VAULT_STEP_AHEAD`] ahead
/// of it, m. Measured with the bound everywhere: stairs up stalled at 1.52 m (4.88 m without
/// the bound), stairs down walked 5.9 m (7.5) with the thigh extended to −55°; with this 4.88
/// and 7.45 m.
const VAULT_STEP_BEHIND: f64 = 0.3;
/// See [`VAULT_STEP_BEHIND`], m.
const VAULT_STEP_AHEAD: f64 = 0.9;

impl WalkerState {
    /// The stance knee's bound this step ([`FootParams::stance_knee_bound`]), if the hip's
    /// low-passed speed is at least [`VAULT_SPEED`] (eased in up to [`VAULT_FULL_SPEED`]) and
    /// no face is near.
    pub(crate) fn stance_knee_bound(&self, m: &WalkerModel) -> Option<f64> {
        let bound = m.foot.and_then(|f| f.stance_knee_bound()).filter(|_| self.hip_speed >= VAULT_SPEED)?;
        // From the yield's own bound at VAULT_SPEED down to the bound at VAULT_FULL_SPEED.
        let u = ((VAULT_FULL_SPEED - self.hip_speed) / (VAULT_FULL_SPEED - VAULT_SPEED)).clamp(0.0, 1.0);
        let bound = bound + (YIELD_KNEE_MAX.max(bound) - bound) * u;
        let x = self.stance_toe.x;
        let step = (0..2).any(|leg| m.terrain.course(leg).faces_in(x - VAULT_STEP_BEHIND, x + VAULT_STEP_AHEAD).next().is_some());
        (!step).then_some(bound)
    }
}

/// The knee rule of `leg` with `extra`; with feet and `stance_knee_max` set, a stance knee's
/// rule target (before `extra`, the step-down and bounce yields) at most that bound: in late
/// single support the rule flexes the stance knee as its thigh turns forward (ω > 0), 20–30°
/// on flat ground (Fig. 8 values) before the other heel lands.
fn stance_knee_rule(m: &WalkerModel, s: &WalkerState, leg: usize, extra: f64) -> f64 {
    let rule = knee_rule(m, s, leg, extra);
    // Only the stance knee has a bound (it looks up the ground's faces: not for the swing knee).
    match (leg == s.stance).then(|| s.stance_knee_bound(m)).flatten() {
        Some(bound) => rule.min(bound),
        None => rule,
    }
}

/// Knees: the knee rule (plus `lower` on the stance knee, and with feet the loading response
/// and the terminal swing's least flexion) through a stiff PD, clamped to the flexion range.
pub(super) fn drive_knees(m: &WalkerModel, s: &mut WalkerState, lower: f64) {
    let (dt, gait) = (m.net.dt, &m.gait);
    for leg in 0..2 {
        // With feet the stance knee bends at least by the loading response after heel strike
        // (the rule alone keeps a stance knee straight: its hip swings back).
        let load = m.foot.map_or(0.0, |f| f.load_at(s.stance_time));
        let (extra, load) = if leg == s.stance { (lower, load) } else { (0.0, terminal_swing_knee(m, s, leg)) };
        let target = stance_knee_rule(m, s, leg, extra).max(load);
        let k = &mut s.angles.knee[leg];
        let v = &mut s.knee_vel[leg];
        *v += dt * (gait.knee_kp * (target - *k) - gait.knee_kd * *v);
        *k += dt * *v;
        if *k < 0.0 || *k > m.body.knee_max {
            *k = k.clamp(0.0, m.body.knee_max);
            *v = 0.0;
        }
    }
}
