//! The swing knee extends before the foot lands (docs/model.md §6, "Pose limits"): once the
//! swing leg is in front of the stance leg (after the minimum swing time), its knee flexion is
//! at most `landing_knee_max`, as a person's knee straightens in terminal swing. Without it the
//! knee rule's flexion (which follows the hip's velocity) was still large when the toe met
//! rising ground, and the leg took the body's weight kneeling (an 8° slope under `auto`: stance
//! knee 58°). The knee reflex, which runs after this, still flexes the knee wherever the
//! ground needs it. Where the ground rises ahead of the swing toe (more than [`RISE`] within
//! [`AHEAD`]: stairs up, slopes steeper than about 5°) the knee is left to the knee rule and the
//! stairs path: a straightened leg there stubbed the rise and stalled (measured: an 8° slope,
//! flights of 0.20 × 0.25 and 0.18 × 0.36 m under `auto`).
//!
//! **Off by default** (`[walker.body] landing_knee_max_deg` = 180). Measured with 20° under
//! `auto` (tests/human_terrain.rs): uneven footing 0.3 m, which stalls after 2 m without it,
//! walks 11 m (stance knee 77°); at 0.25 m the stance knee drops from 89° to 70°; a 5° slope up
//! from 44° to 24°. But it also removes the paper's Fig. 13 contrast (with equal damping the
//! walk no longer does worse), the `tired` style stalls on a 5° slope up under `auto`, the
//! `sneak` style is no longer clean, and a random-parameter walk went 1.007 mm into the ground
//! (tests walker.rs, styles.rs, walker_no_nan.rs). Until those are solved it stays an option.
//!
//! Pure: [`landing_knee`] returns the knee flexion; the walker applies it.

use crate::terrain::Course;

/// How far ahead of the swing toe the ground is looked at for a rise, m.
pub const AHEAD: f64 = 0.3;
/// A rise of the ground ahead of the swing toe by more than this leaves the knee alone, m.
pub const RISE: f64 = 0.03;
/// How far ahead of the swing toe a riser leaves the knee alone, m (about a step: a leg
/// straightened on the approach to a flight stubbed its first riser).
pub const RISER_AHEAD: f64 = 0.6;

/// Whether the ground of `c` rises more than [`RISE`] within [`AHEAD`] ahead of `x`, or has a
/// riser within [`RISER_AHEAD`].
fn rises_ahead(c: &Course, x: f64) -> bool {
    let top = c.vertices_in(x, x + AHEAD).fold(c.height(x + AHEAD), |h, v| h.max(v.y));
    top > c.height(x) + RISE || c.faces_in(x, x + RISER_AHEAD).any(|f| f.3)
}

/// The swing knee flexion allowed now: `kappa` limited to `max` when the swing leg (hip angle
/// `phi_sw`) is in front of the stance leg (`phi_st`) and has swung at least `min_swing`.
#[inline]
/// Not where the ground of `c` rises ahead of the swing toe at `toe_x`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn landing_knee(c: &Course, toe_x: f64, kappa: f64, phi_sw: f64, phi_st: f64, swing_time: f64, min_swing: f64, max: f64) -> Option<f64> {
    (phi_sw > phi_st && swing_time >= min_swing && kappa > max && !rises_ahead(c, toe_x)).then_some(max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_leg_in_front_after_the_minimum_swing_is_extended() {
        let flat = Course::flat();
        assert_eq!(landing_knee(&flat, 0.0, 0.8, 0.3, -0.2, 0.3, 0.15, 0.35), Some(0.35));
        assert_eq!(landing_knee(&flat, 0.0, 0.8, -0.3, -0.2, 0.3, 0.15, 0.35), None, "behind the stance leg");
        assert_eq!(landing_knee(&flat, 0.0, 0.8, 0.3, -0.2, 0.1, 0.15, 0.35), None, "too early in the swing");
        assert_eq!(landing_knee(&flat, 0.0, 0.2, 0.3, -0.2, 0.3, 0.15, 0.35), None, "straight enough");
        let stairs = Course::from_segments(&[crate::terrain::Segment::Flat { length: 1.0 }, crate::terrain::Segment::Stairs { count: 3, rise: 0.15, run: 0.3 }]);
        assert_eq!(landing_knee(&stairs, 0.8, 0.8, 0.3, -0.2, 0.3, 0.15, 0.35), None, "a riser ahead");
        assert_eq!(landing_knee(&stairs, 0.3, 0.8, 0.3, -0.2, 0.3, 0.15, 0.35), Some(0.35), "the riser beyond the look-ahead");
    }
}
