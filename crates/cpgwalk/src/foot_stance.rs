//! The stance foot with feet (issue 10): how it lies on the ground under a shank angle — its
//! roll ([`FootParams::stance_roll`]) about the pivot that carries the body, the pivot moving
//! from the heel to the toe at heel off without the foot moving — and the ground's slope under
//! a foot (the chord from its pivot to the ground under its other end).
//!
//! Pure: the walker applies what [`stance_foot`] returns.

use crate::foot::{FootParams, FootPoints, Roll};
use crate::terrain::Course;
use crate::vec2::Vec2;

/// How a foot turning about a pivot on the ground comes to rest on one side of it: the pitch
/// (rad, + = toe up) of the sole's line from the pivot when it first meets the ground within
/// `reach` along the sole on that side, and how far from the pivot along the sole the contact is
/// (the farthest point at that pitch), m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rest {
    /// The sole's pitch, rad.
    pub pitch: f64,
    /// The contact's distance from the pivot along the sole, m.
    pub at: f64,
}

/// Where a sole pivoting at `pivot` rests on `course` within `reach` of it, toward the toe
/// (`ahead`: the toe side coming down) or the heel (the heel side coming down): the supporting
/// line from the pivot, over the ground at the sole's end (the chord) and every corner of the
/// ground within `reach` of the pivot (a stair nosing, a bump), whichever the sole meets first.
/// The chord alone (before) let a foot across a nosing lie on the line from its heel on one
/// tread to the ground under its toe on the next: 9 cm through the nosing.
///
/// The chord is a fixed-point iteration that shrinks the error by about tan² of the slope a
/// pass; it passes until the pitch stops changing (at most [`SLOPE_PASSES`]). A fixed 3 passes
/// left a flat foot's toe 5 nm in a 5° slope.
pub(crate) fn rest(course: &Course, pivot: Vec2, reach: f64, ahead: bool) -> Rest {
    let dir = if ahead { 1.0 } else { -1.0 };
    let reach = reach.max(1e-6);
    let mut pitch = 0.0;
    for _ in 0..SLOPE_PASSES {
        let x = pivot.x + dir * reach * libm::cos(pitch);
        let next = libm::asin((dir * (course.height(x) - pivot.y) / reach).clamp(-0.9, 0.9));
        let done = (next - pitch).abs() <= 1e-15;
        pitch = next;
        if done {
            break;
        }
    }
    let mut out = Rest { pitch, at: reach };
    let (x0, x1) = if ahead { (pivot.x, pivot.x + reach) } else { (pivot.x - reach, pivot.x) };
    for v in course.vertices_in(x0, x1) {
        let d = v - pivot;
        let dist = d.length();
        if dist < 1e-9 || dist > reach || dir * d.x <= 0.0 {
            continue;
        }
        // The pitch at which the sole's line passes through this corner.
        let p = libm::atan2(dir * d.y, dir * d.x);
        // Ahead the sole comes down from above (the highest line wins); behind the heel comes
        // down from below (the lowest pitch wins). Within round-off the farther point carries.
        let first = if ahead { p > out.pitch + 1e-12 } else { p < out.pitch - 1e-12 };
        if first {
            out = Rest { pitch: p, at: dist };
        } else if (p - out.pitch).abs() <= 1e-12 && dist > out.at {
            out.at = dist;
        }
    }
    out
}

/// The pitch at which a foot with one end at `pivot` (on the ground) rests on the ground on
/// its other side: toward the toe ahead of a heel pivot, or (`on_toe`) toward the heel behind a
/// toe pivot ([`rest`] over the whole foot).
pub(crate) fn slope_at(f: &FootParams, course: &Course, pivot: Vec2, on_toe: bool) -> f64 {
    rest(course, pivot, f.length, !on_toe).pitch
}

/// Most passes of [`rest`]'s chord: enough for round-off on slopes to about 20°.
const SLOPE_PASSES: usize = 12;

/// The stance foot this step (with feet).
pub(crate) struct StanceFoot {
    /// Its points.
    pub points: FootPoints,
    /// Its roll.
    pub roll: Roll,
    /// The point that carries the body, m.
    pub pivot: Vec2,
    /// It carries the body on its toe, or after heel off on the ground's corner under its sole
    /// (a stair nosing): `along` says where.
    pub on_toe: bool,
    /// How far the pivot is from the heel along the sole, m (0 on the heel, the foot's length
    /// on its toe).
    pub along: f64,
}

/// The stance foot under a shank at `shank`: its roll by [`FootParams::stance_roll`] on the
/// ground under its pivot ([`rest`]); at heel off the pivot moves to the flat foot's foremost
/// contact with the ground (its toe, or a nosing its toe hangs over), the foot not moving; once
/// off the heel the foot rolls about that point ([`roll_about`]).
/// The foot's pivot is at `pivot` on `course`, `along` m from the heel along the sole.
pub(crate) fn stance_foot(f: &FootParams, course: &Course, pivot: Vec2, on_toe: bool, along: f64, shank: f64, ankle_max: f64) -> StanceFoot {
    if on_toe {
        return roll_about(f, course, pivot, along, shank, ankle_max);
    }
    let r = rest(course, pivot, f.length, true);
    match f.stance_roll(shank, r.pitch) {
        Roll::Toe(_) => {
            let contact = pivot + Vec2::new(libm::cos(r.pitch), libm::sin(r.pitch)) * r.at;
            roll_about(f, course, contact, r.at, shank, ankle_max)
        }
        roll => StanceFoot { points: f.stance(roll, pivot), roll, pivot, on_toe: false, along: 0.0 },
    }
}

/// Off the heel: the foot rolls about its pivot `along` m from the heel with the ankle at
/// `heel_off` dorsiflexion, its heel never below the ground behind ([`rest`]); where the part
/// ahead of the pivot (a toe over a nosing) comes down onto the ground, the pivot moves to that
/// contact (the foot not moving).
fn roll_about(f: &FootParams, course: &Course, pivot: Vec2, along: f64, shank: f64, ankle_max: f64) -> StanceFoot {
    let behind = rest(course, pivot, along, false);
    let mut pitch = (shank + ankle_max).min(behind.pitch);
    let (mut pivot, mut along) = (pivot, along);
    if along < f.length - 1e-9 {
        let ahead = rest(course, pivot, f.length - along, true);
        if pitch < ahead.pitch {
            pitch = ahead.pitch;
            pivot = pivot + Vec2::new(libm::cos(pitch), libm::sin(pitch)) * ahead.at;
            along = (along + ahead.at).min(f.length);
        }
    }
    let roll = Roll::Toe(pitch);
    StanceFoot { points: f.stance_about(pitch, pivot, along), roll, pivot, on_toe: true, along }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heel_off_moves_the_pivot_to_the_toe_without_moving_the_foot() {
        let (f, c) = (FootParams::default(), Course::flat());
        let (mut pivot, mut on_toe, mut along) = (Vec2::new(1.0, 0.0), false, 0.0);
        let mut prev: Option<StanceFoot> = None;
        let mut switched = 0;
        for i in 0..=80 {
            let shank = 0.3 - 0.01 * i as f64;
            let foot = stance_foot(&f, &c, pivot, on_toe, along, shank, f.heel_off);
            if let Some(p) = prev {
                // The foot turns a little each step; at the switch it does not jump.
                assert!((foot.points.heel - p.points.heel).length() < 0.01 && (foot.points.toe - p.points.toe).length() < 0.01, "{i}");
                switched += (foot.on_toe && !p.on_toe) as usize;
            }
            assert!(foot.points.heel.y >= -1e-12 && foot.points.toe.y >= -1e-12, "{i}: in the ground");
            (pivot, on_toe, along) = (foot.pivot, foot.on_toe, foot.along);
            prev = Some(foot);
        }
        assert_eq!(switched, 1);
        assert!(on_toe && (pivot.x - (1.0 + f.length)).abs() < 1e-12, "{pivot:?}");
    }

    #[test]
    fn a_foot_across_a_nosing_rests_on_it_and_rolls_about_it() {
        use crate::terrain::Segment;
        // A tread at 0 to x = 1.1, then 0.15 m down.
        let c = Course::from_segments(&[Segment::Flat { length: 1.1 }, Segment::Stairs { count: 3, rise: -0.15, run: 0.3 }]);
        let f = FootParams::default();
        let heel = Vec2::new(1.0, 0.0);
        // The chord to the ground under the toe would dip ~30°; the sole rests on the nosing.
        let r = rest(&c, heel, f.length, true);
        assert!(r.pitch.abs() < 1e-12 && (r.at - f.length).abs() > 0.1 && (r.at - 0.1).abs() < 1e-9, "{r:?}");
        // Flat on the tread, then off the heel it rolls about the nosing, never through it.
        let flat = stance_foot(&f, &c, heel, false, 0.0, -0.05, f.heel_off);
        assert!(!flat.on_toe && flat.roll == Roll::Flat(0.0));
        let off = stance_foot(&f, &c, heel, false, 0.0, -0.3, f.heel_off);
        assert!(off.on_toe && (off.along - 0.1).abs() < 1e-9 && (off.pivot - Vec2::new(1.1, 0.0)).length() < 1e-9, "pivot {:?} along {}", off.pivot, off.along);
        for shank in [-0.3, -0.5, -0.8, -1.2] {
            let p = stance_foot(&f, &c, off.pivot, true, off.along, shank, f.heel_off);
            let depth = (c.height(p.points.heel.x) - p.points.heel.y).max(c.height(p.points.toe.x) - p.points.toe.y).max(c.depth_under_segment(p.points.heel, p.points.toe));
            assert!(depth <= 1e-9, "shank {shank}: {depth} m in the ground");
        }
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
