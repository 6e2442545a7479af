//! Double support (issue 10): after the leading heel lands, the trailing foot keeps its toe on
//! the ground where it was, its thigh still following its PG, until toe off.
//!
//! The trailing leg is a chain hip → knee → ankle → toe with the hip (where the new stance leg
//! puts it), the thigh's angle (the PG's) and the toe (pinned) given: the ankle is where a
//! circle of the shank's length about the knee meets a circle of the ankle–toe distance about
//! the toe, on the branch nearest the foot's last pitch. Toe off comes when that chain cannot
//! close, the knee would leave its range, or the ankle has plantarflexed to `push_off`.
//!
//! A trailing foot whose chain would put its heel in the ground (it was still flat when the
//! leading heel landed) lies flat instead: its ankle is then fixed, and the hip angle and knee
//! that reach it (two-link IK) are the constrained angles fed back to the hip's PG.
//!
//! Pure: [`trail`] returns the knee flexion and sole pitch; the walker applies them.

use crate::body::BodyParams;
use crate::foot::FootParams;
use crate::vec2::Vec2;

/// The trailing leg's shape this step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Trail {
    /// Knee flexion, rad.
    pub kappa: f64,
    /// Sole pitch, rad (+ = toe up).
    pub pitch: f64,
    /// Hip angle, rad: the PG's, or (`imposed`) the one that reaches a flat foot's ankle.
    pub phi: f64,
    /// The hip angle is constrained (feed it back to the PG).
    pub imposed: bool,
}

/// The trailing leg from `hip` at hip angle `phi` with its toe pinned at `toe` on ground whose
/// chord under the foot has slope `slope` (rad), the sole having been at `prev_pitch`; `None`
/// is toe off.
pub(crate) fn trail(body: &BodyParams, foot: &FootParams, hip: Vec2, phi: f64, toe: Vec2, slope: f64, prev_pitch: f64) -> Option<Trail> {
    let knee = hip + Vec2::down_at(phi) * body.thigh;
    // Ankle → toe at pitch 0, and its length and angle.
    let fwd = foot.length - foot.heel_back;
    let (b, off) = (libm::hypot(fwd, foot.ankle_height), libm::atan2(-foot.ankle_height, fwd));
    let a = body.shank;
    let kt = toe - knee;
    let d = kt.length();
    if d > a + b || d < (a - b).abs() || d < 1e-12 {
        return None;
    }
    let e = kt * (1.0 / d);
    let n = Vec2::new(-e.y, e.x);
    let x = (a * a - b * b + d * d) / (2.0 * d);
    let h = (a * a - x * x).max(0.0).sqrt();
    let pick = |ankle: Vec2| {
        let at = toe - ankle;
        let pitch = libm::atan2(at.y, at.x) - off;
        let shank = ankle - knee;
        // Shank angle from the downward vertical (+ = lower end ahead).
        let sigma = libm::atan2(shank.x, -shank.y);
        (pitch, phi - sigma)
    };
    let (p1, k1) = pick(knee + e * x + n * h);
    let (p2, k2) = pick(knee + e * x - n * h);
    let (pitch, kappa) = if (p1 - prev_pitch).abs() <= (p2 - prev_pitch).abs() { (p1, k1) } else { (p2, k2) };
    if pitch > slope {
        return flat(body, foot, hip, toe, slope);
    }
    let dorsi = pitch - (phi - kappa);
    if !(0.0..=body.knee_max).contains(&kappa) || dorsi < -foot.push_off {
        return None;
    }
    Some(Trail { kappa, pitch, phi, imposed: false })
}

/// The trailing foot flat on the ground with its toe at `toe`: the hip angle and knee that
/// reach its ankle; `None` (toe off) when they cannot.
fn flat(body: &BodyParams, foot: &FootParams, hip: Vec2, toe: Vec2, slope: f64) -> Option<Trail> {
    let ankle = foot.stance(crate::foot::Roll::Toe(slope), toe).ankle;
    let (phi, kappa) = crate::swing::leg_ik(body, ankle - hip)?;
    let ok = kappa <= body.knee_max && (body.hip_range.0..=body.hip_range.1).contains(&phi);
    ok.then_some(Trail { kappa, pitch: slope, phi, imposed: false })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// The chain closes: the trailing leg's toe is where it was pinned, and its shape is
        /// on the branch of the last pitch.
        #[test]
        fn the_trailing_toe_stays_where_it_was_pinned(phi in -0.6..0.1f64, kappa in 0.0..0.6f64, pitch in -0.3..0.1f64) {
            let body = BodyParams::with_feet();
            let foot = FootParams::default();
            let hip = Vec2::new(0.3, 0.9);
            let ankle = body.knee_toe(hip, phi, kappa).1;
            let toe = foot.points(ankle, pitch).toe;
            // The same hip and thigh find the same shape back.
            let t = trail(&body, &foot, hip, phi, toe, 0.2, pitch);
            if let Some(t) = t {
                let back = foot.points(body.knee_toe(hip, phi, t.kappa).1, t.pitch).toe;
                prop_assert!((back - toe).length() < 1e-9, "{back:?} vs {toe:?}");
                prop_assert!((t.kappa - kappa).abs() < 1e-6 && (t.pitch - pitch).abs() < 1e-6, "{t:?}");
            } else {
                // Only toe off (the ankle past push-off) may refuse a shape that closes.
                prop_assert!(pitch - (phi - kappa) < -foot.push_off + 1e-9);
            }
        }
    }

    #[test]
    fn a_hip_too_far_ahead_is_toe_off() {
        let body = BodyParams::with_feet();
        let foot = FootParams::default();
        assert!(trail(&body, &foot, Vec2::new(1.5, 0.9), 0.0, Vec2::new(0.0, 0.0), 0.0, 0.0).is_none());
    }
}
