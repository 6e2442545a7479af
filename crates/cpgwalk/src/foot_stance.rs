//! The stance foot with feet (issue 10): how it lies on the ground under a shank angle — its
//! roll ([`FootParams::stance_roll`]) about the pivot that carries the body, the pivot moving
//! from the heel to the toe at heel off without the foot moving — and the ground's slope under
//! a foot (the chord from its pivot to the ground under its other end).
//!
//! Pure: the walker applies what [`stance_foot`] returns.

use crate::foot::{FootParams, FootPoints, Roll};
use crate::terrain::Course;
use crate::vec2::Vec2;

/// The pitch at which a foot with one end at `pivot` (on the ground) has its other end
/// on the ground too: the toe ahead of a heel pivot, or (`on_toe`) the heel behind a toe
/// pivot (rad, + = rising; the ground's slope on a plane, the foot's chord across a bend).
///
/// A fixed-point iteration that shrinks the error by about tan² of the slope a pass; it passes
/// until the pitch stops changing (at most [`SLOPE_PASSES`]). A fixed 3 passes left a flat
/// foot's toe 5 nm in a 5° slope (the error of 3 passes from a level start), which became the
/// pinned toe at heel off.
pub(crate) fn slope_at(f: &FootParams, course: &Course, pivot: Vec2, on_toe: bool) -> f64 {
    let (l, dir) = (f.length, if on_toe { -1.0 } else { 1.0 });
    let mut pitch = 0.0;
    for _ in 0..SLOPE_PASSES {
        let x = pivot.x + dir * l * libm::cos(pitch);
        let next = libm::asin((dir * (course.height(x) - pivot.y) / l).clamp(-0.9, 0.9));
        let done = (next - pitch).abs() <= 1e-15;
        pitch = next;
        if done {
            break;
        }
    }
    pitch
}

/// Most passes of [`slope_at`]: enough for round-off on slopes to about 20°.
const SLOPE_PASSES: usize = 12;

/// The stance foot this step (with feet).
pub(crate) struct StanceFoot {
    /// Its points.
    pub points: FootPoints,
    /// Its roll.
    pub roll: Roll,
    /// The point that carries the body, m.
    pub pivot: Vec2,
    /// It carries the body on its toe.
    pub on_toe: bool,
}

/// The stance foot under a shank at `shank`: its roll by [`FootParams::stance_roll`] on the
/// slope under its pivot; at heel off the pivot moves to where the flat foot's toe is (the
/// foot does not move); once on the toe it stays on the toe.
/// The foot's pivot is at `pivot` on `course`, on the toe if `on_toe`.
pub(crate) fn stance_foot(f: &FootParams, course: &Course, pivot: Vec2, on_toe: bool, shank: f64) -> StanceFoot {
    let slope = slope_at(f, course, pivot, on_toe);
    let roll = f.stance_roll(shank, slope);
    let (roll, on_toe, pivot) = match (roll, on_toe) {
        (Roll::Toe(_), false) => (roll, true, f.stance(Roll::Flat(slope), pivot).toe),
        (Roll::Toe(_), true) => (roll, true, pivot),
        (_, true) => (Roll::Toe(roll.pitch().min(slope)), true, pivot),
        (_, false) => (roll, false, pivot),
    };
    StanceFoot { points: f.stance(roll, pivot), roll, pivot, on_toe }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heel_off_moves_the_pivot_to_the_toe_without_moving_the_foot() {
        let (f, c) = (FootParams::default(), Course::flat());
        let (mut pivot, mut on_toe) = (Vec2::new(1.0, 0.0), false);
        let mut prev: Option<StanceFoot> = None;
        let mut switched = 0;
        for i in 0..=80 {
            let shank = 0.3 - 0.01 * i as f64;
            let foot = stance_foot(&f, &c, pivot, on_toe, shank);
            if let Some(p) = prev {
                // The foot turns a little each step; at the switch it does not jump.
                assert!((foot.points.heel - p.points.heel).length() < 0.01 && (foot.points.toe - p.points.toe).length() < 0.01, "{i}");
                switched += (foot.on_toe && !p.on_toe) as usize;
            }
            assert!(foot.points.heel.y >= -1e-12 && foot.points.toe.y >= -1e-12, "{i}: in the ground");
            (pivot, on_toe) = (foot.pivot, foot.on_toe);
            prev = Some(foot);
        }
        assert_eq!(switched, 1);
        assert!(on_toe && (pivot.x - (1.0 + f.length)).abs() < 1e-12, "{pivot:?}");
    }

    proptest::proptest! {
        /// On a plane the slope under a foot is the plane's, to round-off, from either end:
        /// both ends of the foot lie on it (regression: 3 fixed passes left the toe 5 nm deep
        /// in a 5° slope).
        #[test]
        fn on_a_plane_both_ends_lie_on_it(angle in -15.0..15.0f64, x in 1.3..3.0f64) {
            let (f, c) = (FootParams::default(), Course::from_segments(&[crate::terrain::Segment::Flat { length: 1.0 }, crate::terrain::Segment::Slope { angle_deg: angle, length: 10.0 }]));
            for on_toe in [false, true] {
                let pivot = Vec2::new(x, c.height(x));
                let p = slope_at(&f, &c, pivot, on_toe);
                proptest::prop_assert!((p - angle.to_radians()).abs() < 1e-13, "{p} vs {angle}°");
                let dir = if on_toe { -1.0 } else { 1.0 };
                let end = pivot + Vec2::new(dir * f.length * libm::cos(p), dir * f.length * libm::sin(p));
                proptest::prop_assert!((end.y - c.height(end.x)).abs() < 1e-14, "{end:?}");
            }
        }
    }
}
