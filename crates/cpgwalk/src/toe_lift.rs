//! The swing foot lifted only as much as the ground needs (docs/model.md §6, "Pose limits"):
//! the swing toe at most `toe_lift_max` above the highest ground within [`NEAR`] of it.
//!
//! A swing toe above that ceiling with its shank folded back (the knee rule flexing the knee
//! with the hip's velocity: at the paper's stair values, k = 13, c = 1.7, it rose 0.57 m above
//! the ground around it) has its knee extended just enough to bring the toe down to the
//! ceiling. A toe that is high because the whole leg is swung forward is left alone (only
//! less flexion lowers it there is no flexion to take away). The knee reflex, which runs after
//! this, still lifts the toe wherever the ground needs it.
//!
//! Pure: [`lowered_knee`] returns the knee flexion; the walker applies it.

use crate::body::{BodyParams, Leg};
use crate::terrain::Course;
use crate::vec2::Vec2;

/// The ground "around" the swing toe: its highest point within this distance ahead or behind,
/// m (the "within 0.15 m of it").
pub const NEAR: f64 = 0.15;

/// The highest ground of `c` within [`NEAR`] of `x` (both ends, and every corner between), m.
#[inline]
pub fn ground_near(c: &Course, x: f64) -> f64 {
    let ends = c.height(x - NEAR).max(c.height(x + NEAR));
    c.vertices_in(x - NEAR, x + NEAR).fold(ends, |h, v| h.max(v.y))
}

/// Refinements of the ceiling as the toe moves while the knee extends.
const PASSES: usize = 3;

/// The knee flexion (≤ its `kappa`, ≥ 0) that keeps the toe of the swing leg `leg` at `hip`
/// at most `lift_max` above the ground near it; `None` when the toe is under that ceiling
/// already, or only the hip could lower it.
pub(crate) fn lowered_knee(body: &BodyParams, c: &Course, hip: Vec2, leg: &Leg, lift_max: f64) -> Option<f64> {
    let (phi, kappa) = (leg.phi, leg.kappa);
    let mut leg = *leg;
    let mut k = kappa;
    for pass in 0..PASSES {
        if pass > 0 {
            leg = leg.with_knee(k);
        }
        let (knee, toe) = leg.knee_toe(body, hip);
        let ceiling = ground_near(c, toe.x) + lift_max;
        if toe.y <= ceiling || phi - k >= 0.0 {
            break;
        }
        // toe.y = knee.y − L2·cos(φ − κ): the shank back of vertical by acos(u) puts it on the
        // ceiling; a knee too high for that hangs the shank vertical (the lowest it can go).
        let u = ((knee.y - ceiling) / body.shank).clamp(-1.0, 1.0);
        k = (phi + libm::acos(u)).clamp(0.0, k);
    }
    (k < kappa).then_some(k)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::terrain::Segment;

    #[test]
    fn a_folded_swing_leg_is_lowered_to_the_ceiling_and_no_further() {
        let body = BodyParams::default();
        let flat = Course::flat();
        let hip = Vec2::new(0.0, 0.88);
        // Thigh forward 30°, knee folded 120°: the toe high behind the knee.
        let (phi, kappa) = (0.5, 2.1);
        let toe0 = body.leg(phi, kappa) + hip;
        assert!(toe0.y > 0.3, "{toe0:?}");
        let k = lowered_knee(&body, &flat, hip, &Leg::at(phi, kappa), 0.25).expect("lowered");
        let toe = body.leg(phi, k) + hip;
        assert!(k < kappa && (toe.y - 0.25).abs() < 1e-9, "{k} {toe:?}");
        // Under the ceiling already: untouched.
        assert_eq!(lowered_knee(&body, &flat, hip, &Leg::at(0.2, 0.3), 0.25), None);
    }

    #[test]
    fn the_ceiling_follows_a_step_ahead() {
        let c = Course::from_segments(&[Segment::Flat { length: 1.0 }, Segment::Stairs { count: 3, rise: 0.15, run: 0.3 }]);
        assert_eq!(ground_near(&c, 0.5), 0.0);
        assert!((ground_near(&c, 0.9) - 0.15).abs() < 1e-12, "a riser 0.1 m ahead counts");
        assert!((ground_near(&c, 1.1) - 0.15).abs() < 1e-12);
        assert!((ground_near(&c, 1.2) - 0.30).abs() < 1e-12, "and the next one");
    }
}
