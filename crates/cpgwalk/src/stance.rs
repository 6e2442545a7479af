//! The stance leg: its toe is pinned, and the hip goes where the leg puts it, with two
//! constraints.
//!
//! **No backward sliding.** The hip never moves backward. While the stance leg's PG would
//! flex it forward (after an early touchdown on a slope, stairs or uneven ground), the stance
//! hip angle is instead solved by inverse kinematics so that the hip holds its place, and that
//! ground-constrained angle is written back into the hip PG's joint state (by the walker): the
//! joint angle fed back to the PG as `f` is the one the ground allows, so the terrain acts on
//! the oscillator (paper §2-3) and its rhythm yields instead of the body sliding back.
//!
//! **The knee yields** (with feet, `StanceLeg::advance`). Where the hip should go on (the
//! body's momentum), the stance knee flexes to carry it, the hip angle staying the PG's; the
//! hold above takes over only past the yield's bound (docs/feet.md, "Stop and go").
//!
//! **Stairs up.** The body waits over the stance foot (at most `stair_lean` ahead of it) until
//! the swing foot is up, so the hip stays high enough to put that foot on the next tread.
//!
//! Pure: [`place`] returns a [`Stance`]; the walker applies it.

use crate::body::{BodyParams, Leg};
use crate::stairs::StepUp;
use crate::vec2::Vec2;

/// The stance leg this step, as its PG and the knee rule put it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct StanceLeg {
    /// Where the stance toe is pinned, m.
    pub toe: Vec2,
    /// Where the hip was a step before, m.
    pub prev_hip: Vec2,
    /// Hip angle the PG drives, rad.
    pub phi: f64,
    /// Knee flexion, rad.
    pub kappa: f64,
    /// The leg at `phi` and `kappa` (computed once by the walker).
    pub points: Leg,
    /// Hip angle a step before, rad.
    pub prev_phi: f64,
    /// With feet: the hip moves at least this far forward this step, m, the stance knee
    /// yielding (flexing) to carry it there (`None`, or a knee at its bound: the hold alone).
    pub advance: Option<f64>,
    /// With feet and `stance_knee_max` set: the yield's bound, rad; where the knee would flex
    /// past it the stance thigh extends instead ([`extend`]). `None`: the knee yields to
    /// [`YIELD_KNEE_MAX`] and the hip is held past it.
    pub knee_bound: Option<f64>,
}

/// Where the stance leg puts the hip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Stance {
    /// Hip angle, rad.
    pub phi: f64,
    /// Hip position, m.
    pub hip: Vec2,
    /// Knee flexion, rad (the leg's own unless straightened).
    pub kappa: f64,
    /// The knee was straightened so the leg reaches back to the held hip (its velocity stops).
    pub straightened: bool,
    /// The stance knee yielded (flexed past the knee rule) to keep the hip moving.
    pub yielded: bool,
    /// The hip was held by the no-backward-travel constraint.
    pub held: bool,
    /// The stance thigh was extended past the PG's angle to carry the hip on (`phi` is the
    /// extended angle; not fed back to the PG).
    pub extended: bool,
    /// The hip angle is constrained (held, or waiting on stairs): feed it back to the PG.
    pub imposed: bool,
}

/// The stance leg's hip angle and hip position this step, `up` being the next step up ahead
/// (if any) and `lean` how far the hip may go ahead of the toe before the swing foot is on
/// it, m.
#[inline]
pub(crate) fn place(body: &BodyParams, lean: f64, leg: &StanceLeg, up: Option<&StepUp>) -> Stance {
    debug_assert!(leg.points.is_at(leg.phi, leg.kappa));
    let hip = leg.toe - leg.points.vector(body);
    let mut out = Stance { phi: leg.phi, hip, kappa: leg.kappa, straightened: false, yielded: false, held: false, extended: false, imposed: false };
    let short = leg.advance.map(|a| leg.prev_hip.x + a).filter(|&x| hip.x < x);
    let yielded = short.is_some_and(|x| yield_knee(body, leg, x, &mut out));
    if !yielded {
        match short {
            Some(x) if leg.knee_bound.is_some() => extend(body, leg, x, &mut out),
            _ if hip.x < leg.prev_hip.x => hold(body, leg, &mut out),
            _ => {}
        }
    }
    if out.hip.x > leg.toe.x + lean && up.is_some() {
        wait_on_stairs(body, lean, leg, &mut out);
    }
    out
}

/// The hip holds its place: the hip angle (and, if the flexed knee cannot reach back, a
/// straighter knee) that keeps it at the previous hip's x.
fn hold(body: &BodyParams, leg: &StanceLeg, out: &mut Stance) {
    out.held = true;
    reach(body, leg, leg.prev_hip.x, out);
    // Only the angle is constrained; the joint keeps its own velocity (writing the constrained
    // rate, or zero, instead injects velocity jumps that tear the hips out of anti-phase:
    // measured, it turns a regular uphill gait into an irregular one).
    out.imposed = true;
}

/// With feet and a knee bound: the stance thigh extends past the PG's angle (the knee as it
/// is, straightened only if it cannot reach) so that the hip is at `x`. Not fed back to the
/// PG: fed back, the hips' PGs settled into a limp on flat ground (each foot down 57 / 62 %,
/// Fig. 8 values); the walker carries the extension into the trailing leg instead.
fn extend(body: &BodyParams, leg: &StanceLeg, x: f64, out: &mut Stance) {
    out.extended = true;
    reach(body, leg, x, out);
}

/// The hip angle (and, if the flexed knee cannot reach, a straighter knee) that puts the hip
/// at `x`.
fn reach(body: &BodyParams, leg: &StanceLeg, x: f64, out: &mut Stance) {
    let d = leg.toe.x - x;
    if body.chord(out.kappa) < d.abs() {
        // The flexed knee cannot reach back to the held hip: straighten it just enough.
        out.kappa = body.knee_for_chord(d.abs());
        out.straightened = true;
    }
    // (The held angle may stray a fraction of a degree past the hip range: holding the body
    // wins over the range, or clamping would let the hip slide back.)
    out.phi = body.hip_angle_for(d, out.kappa, leg.phi).unwrap_or(leg.prev_phi);
    out.hip = leg.toe - body.leg(out.phi, out.kappa);
}

/// The most the stance knee yields to, rad: 50°, a little above a person's knee flexion at
/// toe off (about 40°, Perry 1992). Measured: without a bound the yield crouched the walker
/// on stairs up (knees at 90° on the landing); at 40° the hip was still held in 5.1 % of the
/// samples on flat ground (the yield ran out before heel strike); at 50° never.
pub(crate) const YIELD_KNEE_MAX: f64 = 0.873;

/// The stance knee yields: the hip angle stays the PG's, and the knee flexes just
/// enough that the hip is at `x` (`L1·sin φ + L2·sin(φ − κ) = toe.x − x`). The knee yields only
/// by flexing, to at most [`YIELD_KNEE_MAX`]; `false` (nothing changed) where it cannot.
fn yield_knee(body: &BodyParams, leg: &StanceLeg, x: f64, out: &mut Stance) -> bool {
    let u = (leg.toe.x - x - body.thigh * libm::sin(leg.phi)) / body.shank;
    if !(-1.0..=1.0).contains(&u) {
        return false;
    }
    let kappa = leg.phi - libm::asin(u);
    if kappa < leg.kappa || kappa > leg.knee_bound.unwrap_or(YIELD_KNEE_MAX).min(body.knee_max) {
        return false;
    }
    out.kappa = kappa;
    out.hip = leg.toe - body.leg(leg.phi, kappa);
    out.yielded = true;
    true
}

/// Stairs up: the hip no further than `lean` ahead of the toe (or where it was, if further).
fn wait_on_stairs(body: &BodyParams, lean: f64, leg: &StanceLeg, out: &mut Stance) {
    if let Some(p) = body.hip_angle_for(leg.toe.x - (leg.toe.x + lean).max(leg.prev_hip.x), out.kappa, out.phi) {
        out.phi = p;
        out.hip = leg.toe - body.leg(p, out.kappa);
        out.imposed = true;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn leg(phi: f64, prev_hip_x: f64) -> StanceLeg {
        StanceLeg { toe: Vec2::new(0.0, 0.0), prev_hip: Vec2::new(prev_hip_x, 0.9), phi, kappa: 0.1, points: Leg::at(phi, 0.1), prev_phi: 0.0, advance: None, knee_bound: None }
    }

    #[test]
    fn a_hip_that_would_move_back_is_held() {
        let b = BodyParams::default();
        // Hip flexed forward (toe ahead of the hip): the hip would be behind where it was.
        let s = place(&b, 0.2, &leg(0.3, 0.0), None);
        assert!(s.held && s.imposed);
        assert!((s.hip.x - 0.0).abs() < 1e-9, "held at the previous x: {:?}", s.hip);
        assert!((s.hip - (Vec2::default() - b.leg(s.phi, s.kappa))).length() < 1e-12);
    }

    #[test]
    fn on_the_toe_the_knee_yields_so_the_hip_keeps_moving() {
        let b = BodyParams::default();
        // The PG flexes the hip forward: held without an advance, carried on with one.
        let held = place(&b, 0.2, &leg(0.3, 0.0), None);
        let l = StanceLeg { advance: Some(0.001), ..leg(0.3, 0.0) };
        let s = place(&b, 0.2, &l, None);
        assert!(s.yielded && !s.held && !s.imposed && s.phi == 0.3, "{s:?}");
        assert!((s.hip.x - 0.001).abs() < 1e-12, "the hip advanced by exactly the advance: {:?}", s.hip);
        assert!(s.kappa > l.kappa && s.kappa <= YIELD_KNEE_MAX, "the knee flexed: {}", s.kappa);
        assert!((s.hip - (l.toe - b.leg(s.phi, s.kappa))).length() < 1e-12);
        assert!(held.held && held.hip.x.abs() < 1e-9);
        // Past the yield's bound the hold takes over (the hip stands, never goes back).
        let far = StanceLeg { advance: Some(0.5), ..leg(0.3, 0.0) };
        let s = place(&b, 0.2, &far, None);
        assert!(!s.yielded && s.held && s.hip.x.abs() < 1e-9, "{s:?}");
        // A hip already moving on by more than the advance is left free.
        let free = place(&b, 0.2, &StanceLeg { advance: Some(0.001), ..leg(-0.4, 0.0) }, None);
        assert!(!free.yielded && !free.held && free.kappa == 0.1);
    }

    #[test]
    fn a_hip_moving_forward_is_free_and_waits_on_stairs() {
        let b = BodyParams::default();
        // Hip extended: the hip is ahead of the toe, and ahead of where it was.
        let free = place(&b, 0.2, &leg(-0.4, 0.0), None);
        assert!(!free.held && !free.imposed && free.phi == -0.4);
        assert!(free.hip.x > 0.2);
        let up = StepUp { x: 0.3, top: 0.15, end: 0.6 };
        let wait = place(&b, 0.2, &leg(-0.4, 0.0), Some(&up));
        assert!(wait.imposed && !wait.held);
        assert!((wait.hip.x - 0.2).abs() < 1e-9, "at most `lean` ahead of the toe: {:?}", wait.hip);
    }
}
