//! The arms: the shoulder PGs' joint angles (phase-locked to the legs through the network's
//! couplings, their amplitude set by the walk's `c`) drawn through the body's arm bounds
//! (docs/model.md §6, "Arms that stay human").
//!
//! - **Swing bound.** The shoulder angle is the PG's joint angle passed through a soft limit:
//!   unchanged up to two thirds of half of `arm_swing_max`, then bending smoothly (tanh) toward
//!   that half, which it never reaches. So the swing (most forward minus most backward) is below
//!   `arm_swing_max` for any PG values — the paper's stair values, k = 13, c = 1.7, swing the
//!   shoulder PGs' joints through 139° — while a flat walk (about ±21°) is nearly untouched.
//! - **Hands below the shoulders.** The elbow rule's flexion is limited so that the hand stays
//!   at least `hand_below_neck` below the neck (the shoulders).
//!
//! The bounded angle is not fed back to the shoulder PGs: it is how the arm is drawn, not a
//! constraint the oscillators feel (feeding it back would change the legs through the
//! shoulder–hip couplings, and the paper's figures with them).
//!
//! Pure: [`arm`] returns the shoulder and elbow angles; the walker applies them.

use crate::body::BodyParams;
use crate::gait::GaitParams;

/// The shoulder angle is passed unchanged up to this fraction of its bound.
const LINEAR: f64 = 2.0 / 3.0;

/// The shoulder angle for the PG joint angle `psi`, rad: within ±`swing_max / 2`, equal to
/// `psi` for `|psi|` up to two thirds of that, smooth (C¹) everywhere.
#[inline]
pub(crate) fn bounded_shoulder(psi: f64, swing_max: f64) -> f64 {
    let half = 0.5 * swing_max;
    let a = LINEAR * half;
    let m = psi.abs();
    if m <= a || half <= 0.0 {
        return psi.clamp(-half.max(0.0), half.max(0.0));
    }
    let room = half - a;
    (a + room * libm::tanh((m - a) / room)).copysign(psi)
}

/// The largest elbow flexion that keeps the hand `margin` below the neck with the shoulder at
/// `shoulder`, rad (`f64::INFINITY` when no flexion can raise it that far).
fn elbow_ceiling(body: &BodyParams, shoulder: f64, margin: f64) -> f64 {
    // hand.y − neck.y = −U·cos ψ − F·cos(ψ + ε) ≤ −margin  ⇔  cos(ψ + ε) ≥ (margin − U·cos ψ)/F
    let u = (margin - body.upper_arm * libm::cos(shoulder)) / body.forearm;
    if u <= -1.0 {
        f64::INFINITY
    } else {
        (libm::acos(u.min(1.0)) - shoulder).max(0.0)
    }
}

/// Shoulder angle and elbow flexion for the shoulder PG's joint angle `psi`, rad.
/// A cheap lower bound of [`elbow_ceiling`] (no `cos`, no `acos`): with `cos s ≥ 1 − s²/2`
/// the hand's `u` is at most `u⁺ = (margin − upper_arm·(1 − s²/2)) / forearm`, and for
/// `u⁺ ≤ 0`, `acos u ≥ acos u⁺ ≥ π/2 − u⁺` (`asin t ≥ t` for `t ≥ 0`); less a nanoradian for
/// the rounding of both. `−∞` (no bound) where `u⁺ > 0`. For the default body the elbow's
/// range (≤ 100°) is below it at every shoulder angle the arm swing allows, so the ceiling's
/// `cos` and `acos` are not needed (they were 8 % of a walker step).
#[inline]
fn ceiling_floor(body: &BodyParams, shoulder: f64, margin: f64) -> f64 {
    let u = (margin - body.upper_arm * (1.0 - 0.5 * shoulder * shoulder)) / body.forearm;
    if u > 0.0 || !u.is_finite() {
        return f64::NEG_INFINITY;
    }
    std::f64::consts::FRAC_PI_2 - u - shoulder - 1e-9
}

#[inline]
pub(crate) fn arm(body: &BodyParams, gait: &GaitParams, psi: f64) -> (f64, f64) {
    let shoulder = bounded_shoulder(psi, body.arm_swing_max);
    let elbow = (gait.elbow_base + gait.elbow_gain * shoulder).clamp(0.0, body.elbow_max);
    if elbow <= ceiling_floor(body, shoulder, body.hand_below_neck) {
        // Below the ceiling for sure: the same elbow as `elbow.min(ceiling)`.
        return (shoulder, elbow);
    }
    (shoulder, elbow.min(elbow_ceiling(body, shoulder, body.hand_below_neck)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::{Angles, Pose};
    use crate::vec2::Vec2;

    #[test]
    fn the_bound_is_smooth_monotone_and_holds() {
        let max = 60f64.to_radians();
        let mut prev = f64::NEG_INFINITY;
        for i in -400..=400 {
            let psi = i as f64 * 0.01;
            let s = bounded_shoulder(psi, max);
            // Strictly inside and increasing where tanh is not yet 1.0 in f64 (|ψ| < 2 rad).
            let inside = if psi.abs() < 2.0 { s > prev && s.abs() < 0.5 * max } else { s >= prev && s.abs() <= 0.5 * max };
            assert!(inside, "psi {psi}: {s}");
            prev = s;
            let slope = (bounded_shoulder(psi + 1e-7, max) - s) / 1e-7;
            assert!((0.0..=1.0 + 1e-6).contains(&slope), "psi {psi}: slope {slope}");
        }
        assert_eq!(bounded_shoulder(0.3, max), 0.3, "a flat walk's swing is unchanged");
    }

    proptest::proptest! {
        #[test]
        fn the_ceilings_floor_is_below_the_ceiling(shoulder in -1.6..1.6f64, upper in 0.05..0.6f64, fore in 0.05..0.6f64, margin in 0.0..0.5f64) {
            let body = BodyParams { upper_arm: upper, forearm: fore, ..BodyParams::default() };
            let (floor, ceiling) = (ceiling_floor(&body, shoulder, margin), elbow_ceiling(&body, shoulder, margin));
            proptest::prop_assert!(floor <= ceiling, "floor {} ceiling {}", floor, ceiling);
        }
    }

    #[test]
    fn the_default_arm_never_needs_the_ceiling() {
        // Over the whole swing the default body allows, the floor alone keeps the elbow's range.
        let body = BodyParams::default();
        for i in -100..=100 {
            let shoulder = bounded_shoulder(i as f64 * 0.05, body.arm_swing_max);
            assert!(body.elbow_max <= ceiling_floor(&body, shoulder, body.hand_below_neck), "shoulder {shoulder}");
        }
    }

    #[test]
    fn hands_stay_below_the_neck_for_any_elbow_rule() {
        let body = BodyParams::default();
        for (base, gain) in [(0.25, 0.8), (2.0, 5.0), (1.5, -5.0), (0.0, 0.0)] {
            let gait = GaitParams { elbow_base: base, elbow_gain: gain, ..GaitParams::default() };
            for i in -30..=30 {
                let (shoulder, elbow) = arm(&body, &gait, i as f64 * 0.1);
                let a = Angles { shoulder: [shoulder; 2], elbow: [elbow; 2], ..Angles::default() };
                let p = Pose::from_angles(&body, Vec2::default(), &a);
                assert!(p.hand[0].y <= p.neck.y - body.hand_below_neck + 1e-12, "base {base} gain {gain} psi {}: hand {:?} neck {:?}", i as f64 * 0.1, p.hand[0], p.neck);
            }
        }
    }
}
