//! Stairs: the swing toe lands on the next tread, up or down.
//!
//! Going down, the swing hip stops where the toe reaches the far end of the next tread (it
//! would otherwise overshoot it while the body is still high and hang on a lower nosing).
//!
//! The PG still sets the pace: the toe's forward position is the one its hip angle and the
//! knee rule give. What the stairs change is the height: approaching the riser in front of
//! the stance foot, the toe rises (a ramp) to clear its top by `clearance_up`, carries that
//! height over the nosing, then comes down onto the tread; it never goes past the tread's far
//! end (less a margin). The hip angle and knee flexion that put the toe there come from
//! two-link inverse kinematics, and the hip angle is fed back to the PG as its joint angle,
//! like every other ground constraint.

use crate::body::{BodyParams, Leg};
use crate::swing::{leg_ik, STEP_DOWN_MIN};
use crate::terrain::Course;
use crate::vec2::Vec2;

/// Height above the riser's top the toe keeps while crossing it, m.
const CLEARANCE_UP: f64 = 0.04;
/// Distance before the riser at which the toe has reached that height, m.
const APPROACH: f64 = 0.12;
/// Slope of the ramps up to that height and down onto the tread (rise over run).
const RAMP: f64 = 1.2;
/// The toe lands at least this far past the nosing and this far before the next face, m.
const MARGIN: f64 = 0.05;
/// How far ahead of the stance toe a riser counts as the next one, m.
const LOOK: f64 = 1.2;

/// The next step up ahead of the stance toe: the riser's x and top, and where the tread on
/// top of it ends (the next face, or infinity).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct StepUp {
    /// x of the riser, m.
    pub x: f64,
    /// Height of the tread on top, m.
    pub top: f64,
    /// x of the face that ends that tread, m.
    pub end: f64,
}

/// With feet, the farthest a swing toe going down is sent from the stance toe onto the first
/// tread below, m: a stance foot farther back than this from that tread's end first steps to
/// the top edge ([`stop_over_lower_tread`]). About a step's length with feet (0.59 m on flat
/// ground, docs/feet.md); 0.5–0.7 m measured alike on the tested flights.
const DOWN_REACH: f64 = 0.6;

/// With feet, how far short of the lower tread's end the swing toe going down is stopped, m:
/// 5 mm. At the end itself the toe landed on the nosing's corner, 0.16–0.29 mm below it
/// (penetration, the tested flights); 2 mm and more round-off.
const FEET_MARGIN: f64 = 0.005;

/// With feet, how far past the last drop of a flight the swing toe is stopped, m: about a
/// tread. Without a stop the last step down swung on (the toe 0.55 m out on the floor) and the
/// stance shank on the last tread tilted to 79.8° (`terrain/stairs_down.toml`; 73.6° with it;
/// 0.25 m gave 76.9°, 0.35 m the same as 0.3).
const DOWN_LAST: f64 = 0.3;

/// With feet, how far short of the top edge a foot stepping there lands its toe, m.
const TOP_MARGIN: f64 = 0.02;

/// Going down stairs: the hip angle that stops the swing toe at the far end of the first
/// tread below the stance foot (point feet: `MARGIN` short of it; with feet, below the last
/// drop, [`DOWN_LAST`] past it), when the PG's toe (`phi`, `kappa` from `hip`) would pass it
/// over lower ground (`leg`: its leg from `hip`); `None` when it does not.
///
/// With feet (`feet`) the toe goes to the tread's end (less `FEET_MARGIN`), so that a flat
/// foot's heel is on the tread too (0.258 m of foot on treads of 0.27–0.36 m: `MARGIN` short
/// of the end put the heel over the riser behind, against the upper nosing); and a stance foot on the top floor
/// more than [`DOWN_REACH`] from that end steps to the top edge first (the toe `TOP_MARGIN`
/// short of it). Without that the first foot over the edge was sent 0.77 m, swung over the
/// edge at full height and landed across the nosing, 85 % of its length beyond it (0.18 ×
/// 0.27 m stairs under `auto`), and the body fell after it.
pub(crate) fn stop_over_lower_tread(body: &BodyParams, course: &Course, stance_toe: Vec2, hip: Vec2, leg: &Leg, feet: bool) -> Option<f64> {
    let (phi, kappa) = (leg.phi, leg.kappa);
    let mut drops = course.faces_in(stance_toe.x, stance_toe.x + 2.0).filter(|f| !f.3 && f.2 - f.1 >= STEP_DOWN_MIN);
    let first = drops.next()?;
    let low = match drops.next() {
        Some(f) => f.0 - if feet { FEET_MARGIN } else { MARGIN },
        None if feet => first.0 + DOWN_LAST,
        None => return None,
    };
    let top = feet && low - stance_toe.x > DOWN_REACH;
    let cap = if top { first.0 - TOP_MARGIN } else { low };
    let toe = hip + leg.vector(body);
    if toe.x <= cap || (!top && course.height(toe.x) >= stance_toe.y - STEP_DOWN_MIN) {
        return None;
    }
    body.hip_angle_for(cap - hip.x, kappa, phi).filter(|&p| p < phi)
}

/// How far ahead of the point that carries the body a drop makes its tread a step down's
/// ([`step_down_ahead`]), m: the toe rests at the tread's end.
pub(crate) const DOWN_LOOK: f64 = 0.15;

/// The first drop (at least `STEP_DOWN_MIN` down) ahead of `carry` (from a hair behind it)
/// within `look`: the face's x, the lower tread's height as `top`, and where that tread ends.
pub(crate) fn step_down_ahead(course: &Course, carry: Vec2, look: f64) -> Option<StepUp> {
    let mut faces = course.faces_in(carry.x - 1e-9, carry.x + look).filter(|f| f.2 - f.1 >= STEP_DOWN_MIN);
    let (x, low, _, rises) = faces.next()?;
    if rises || low > carry.y - STEP_DOWN_MIN {
        return None;
    }
    let end = course.faces_in(x + 1e-9, x + 2.0).find(|f| f.2 - f.1 >= STEP_DOWN_MIN).map_or(f64::INFINITY, |f| f.0);
    Some(StepUp { x, top: low, end })
}

/// The first riser (at least `STEP_DOWN_MIN` high) ahead of the stance toe.
pub(crate) fn step_up_ahead(course: &Course, stance_toe: Vec2) -> Option<StepUp> {
    let mut faces = course.faces_in(stance_toe.x + 1e-9, stance_toe.x + LOOK).filter(|f| f.2 - f.1 >= STEP_DOWN_MIN);
    let (x, _, top, rises) = faces.next()?;
    if !rises || top < stance_toe.y + STEP_DOWN_MIN {
        return None;
    }
    let end = faces.next().map_or(f64::INFINITY, |f| f.0);
    Some(StepUp { x, top, end })
}

/// The lowest height the toe may have at `x` on its way onto the step `up`.
fn envelope(course: &Course, up: &StepUp, x: f64) -> f64 {
    let peak = up.top + CLEARANCE_UP;
    let rising = peak - RAMP * (up.x - APPROACH - x).max(0.0);
    let falling = peak - RAMP * (x - up.x - MARGIN).max(0.0);
    rising.min(falling).max(course.height(x))
}

/// Hip angle and knee flexion for the swing leg on its way onto the step `up`, given where
/// the PG and the knee rule would put it (`leg` from `hip`). `None` when the PG's
/// own toe is already high enough and short of the tread's end, or when no leg
/// configuration within the joint ranges reaches the path without cutting the ground.
pub(crate) fn swing_onto(body: &BodyParams, course: &Course, up: &StepUp, hip: Vec2, leg: &Leg) -> Option<(f64, f64)> {
    let natural = hip + leg.vector(body);
    let x = natural.x.min(up.end - MARGIN);
    // Past the nosing the toe comes down onto the tread along the ramp, whatever the PG's
    // own toe height: it lands there rather than hovering on toward the next riser.
    let y = if x >= up.x + MARGIN { envelope(course, up, x) } else { natural.y.max(envelope(course, up, x)) };
    if x == natural.x && y == natural.y {
        return None;
    }
    let (lo, hi) = body.hip_range;
    let (p, k) = leg_ik(body, Vec2::new(x, y) - hip)?;
    let (knee, toe) = body.knee_toe(hip, p, k);
    let free = course.depth_under_segment(knee, toe) <= 1e-9 && knee.y > course.height(knee.x);
    (k <= body.knee_max && p >= lo && p <= hi && free).then_some((p, k))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::terrain::Segment;

    fn stairs() -> Course {
        Course::from_segments(&[Segment::Flat { length: 1.0 }, Segment::Stairs { count: 3, rise: 0.15, run: 0.3 }])
    }

    #[test]
    fn finds_the_next_riser_and_its_tread() {
        let c = stairs();
        let up = step_up_ahead(&c, Vec2::new(0.7, 0.0)).unwrap();
        assert_eq!(up, StepUp { x: 1.0, top: 0.15, end: 1.3 });
        // On the last tread there is no riser ahead.
        assert!(step_up_ahead(&c, Vec2::new(1.7, 0.45)).is_none());
        // Flat ground: none.
        assert!(step_up_ahead(&Course::flat(), Vec2::new(0.0, 0.0)).is_none());
    }

    #[test]
    fn envelope_clears_the_riser_and_comes_down_on_the_tread() {
        let c = stairs();
        let up = step_up_ahead(&c, Vec2::new(0.7, 0.0)).unwrap();
        assert!(envelope(&c, &up, 1.0 - APPROACH) >= 0.15 + CLEARANCE_UP - 1e-12);
        assert!(envelope(&c, &up, 1.0 + MARGIN) >= 0.15 + CLEARANCE_UP - 1e-12);
        assert!((envelope(&c, &up, 1.2) - 0.15).abs() < 1e-12);
        assert!((envelope(&c, &up, 0.3) - 0.0).abs() < 1e-12);
        // Continuous: no jump anywhere the toe may go (up to the tread's end).
        let mut prev = envelope(&c, &up, 0.0);
        for i in 1..=((up.end - MARGIN) * 1000.0) as usize {
            let e = envelope(&c, &up, i as f64 * 0.001);
            assert!((e - prev).abs() <= RAMP * 0.001 + 1e-12, "jump at x = {}", i as f64 * 0.001);
            prev = e;
        }
    }

    #[test]
    fn the_leg_reaches_the_path() {
        let b = BodyParams::default();
        let c = stairs();
        let up = step_up_ahead(&c, Vec2::new(0.7, 0.0)).unwrap();
        // Hip above the stance toe, the PG's toe just before the riser and too low.
        let hip = Vec2::new(0.75, 0.88);
        let (phi, kappa) = (0.3, 0.6);
        let (p, k) = swing_onto(&b, &c, &up, hip, &Leg::at(phi, kappa)).unwrap();
        let toe = hip + b.leg(p, k);
        assert!(toe.y >= envelope(&c, &up, toe.x) - 1e-9);
        assert!((toe.x - (hip + b.leg(phi, kappa)).x).abs() < 1e-9);
    }
}
