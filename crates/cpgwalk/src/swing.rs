//! The swing leg against the ground: clearance checks (toe, risers, shank, a riser looming
//! ahead), two-link inverse kinematics, and the knee reflex that lifts or blocks the foot.
//!
//! Pure: the reflex returns a [`Lift`]; the walker applies it.

use crate::body::{BodyParams, Leg};
use crate::terrain::Course;
use crate::vec2::Vec2;

/// Checks the swing leg `leg` (its angles and their directions) from `hip`, its toe having been at `prev_toe` a
/// step before: whether it is clear (the toe at least `margin` above the ground, not run into
/// a face since `prev_toe`, no ground vertex above the shank, no riser looming just ahead),
/// whether a face (a riser, or a drop walked backward into) or the shank is the obstacle, and
/// whether the toe touches the ground. Risers beyond `horizon` do not loom (on stairs up the
/// toe lands before the next riser: see `stairs.rs`). With feet the leg's end is the ankle
/// and `sole` where the foot's heel and toe are from it (zero for point feet): the ground
/// tests are of the leg's end and both of them, a face crossing of the foot's lowest point.
// The leg's shape and the limits it is checked against, each a plain number: bundling them
// would only rename them.
#[allow(clippy::too_many_arguments)]
pub(crate) fn check_swing(body: &BodyParams, course: &Course, hip: Vec2, leg: &Leg, prev_toe: Vec2, margin: f64, horizon: f64, sole: Sole) -> Swing {
    let (knee, toe) = leg.knee_toe(body, hip);
    let low = sole.low();
    let (x0, x1) = (prev_toe.x.min(toe.x), prev_toe.x.max(toe.x));
    let forward = toe.x >= prev_toe.x;
    let face = course.faces_in(x0, x1).any(|(x, _, top, rises)| {
        // Height of the toe's path where it crosses the face.
        let u = if (toe.x - prev_toe.x).abs() < 1e-15 { 1.0 } else { (x - prev_toe.x) / (toe.x - prev_toe.x) };
        let y = prev_toe.y + u * (toe.y - prev_toe.y);
        rises == forward && y < top - low - NOSING_TOLERANCE && x != prev_toe.x
    });
    let shank = course.depth_under_segment(knee, toe) > 1e-9;
    let above = sole.above(course, toe, margin);
    // Anticipation: a riser just ahead of a toe moving forward must be cleared before the toe
    // gets there (people lift the foot over a step they see, they do not stub it first).
    let tip = toe.x + sole.toe.x.max(0.0);
    let reach = ANTICIPATION + (toe.x - prev_toe.x).max(0.0) * ANTICIPATION_STEPS;
    let looming = forward && course.faces_in(tip, (tip + reach).min(horizon)).any(|(x, _, top, rises)| rises && x > tip && toe.y < top - low + margin);
    let clear = above && !face && !shank && !looming;
    Swing { clear, hit: face || shank, touching: sole.touching(course, toe), toe }
}

/// Where a foot's heel and toe are from the leg's end (the ankle), m; zero for point feet.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Sole {
    /// Ankle to heel.
    pub heel: Vec2,
    /// Ankle to toe.
    pub toe: Vec2,
}

impl Sole {
    /// The foot's lowest point below the leg's end (≤ 0), m.
    fn low(&self) -> f64 {
        self.heel.y.min(self.toe.y).min(0.0)
    }

    /// The three points: the leg's end at `end`, the heel and the toe; for point feet (a zero
    /// sole) only the first is looked at (the other two are the same point).
    fn points(&self, end: Vec2) -> [Vec2; 3] {
        [end, end + self.heel, end + self.toe]
    }

    /// How many of [`Sole::points`] are distinct enough to test: 1 for point feet, else 3.
    fn tested(&self) -> usize {
        if *self == Sole::default() {
            1
        } else {
            3
        }
    }

    /// How deep the deepest of the leg's end at `end`, the heel and the toe is in the ground,
    /// m (< 0: clear by that much).
    pub(crate) fn depth(&self, course: &Course, end: Vec2) -> f64 {
        self.points(end)[..self.tested()].iter().map(|p| course.height(p.x) - p.y).fold(self.corner(course, end), f64::max)
    }

    /// How far a corner of the ground (a stair nosing) rises above the sole between heel and
    /// toe, m (−∞ for point feet or none): with feet a heel on the top of a flight and the toe
    /// below its edge cut the nosing by 3–4 cm while both points were clear.
    fn corner(&self, course: &Course, end: Vec2) -> f64 {
        if self.heel == self.toe {
            return f64::NEG_INFINITY;
        }
        course.depth_under_segment(end + self.heel, end + self.toe)
    }

    /// Whether all three (and the sole between heel and toe) are at least `margin` above the
    /// ground.
    fn above(&self, course: &Course, end: Vec2, margin: f64) -> bool {
        self.points(end)[..self.tested()].iter().all(|p| p.y >= course.height(p.x) + margin) && self.corner(course, end) <= -margin
    }

    /// Whether any of the three is at or below the ground (or a corner touches the sole).
    fn touching(&self, course: &Course, end: Vec2) -> bool {
        self.points(end)[..self.tested()].iter().any(|p| p.y <= course.height(p.x)) || self.corner(course, end) >= 0.0
    }
}

/// What [`check_swing`] found.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Swing {
    /// Clear of the ground, of faces, of vertices above the shank, and of a looming riser.
    pub clear: bool,
    /// A face or the shank is the obstacle.
    pub hit: bool,
    /// The toe is at or below the ground at its x (a touchdown candidate).
    pub touching: bool,
    /// Where the toe is.
    pub toe: Vec2,
}

/// Ground this much lower under the swing foot than under the stance foot counts as a step
/// down, m.
pub(crate) const STEP_DOWN_MIN: f64 = 0.03;

/// How close to the ground a blocked swing toe must be to count as landed, m.
pub(crate) const LANDING_TOLERANCE: f64 = 0.005;

/// A toe crossing a riser this little below its top catches the (rounded) nosing and lands
/// on the tread instead of hitting the face, m.
const NOSING_TOLERANCE: f64 = 0.005;

/// Distance ahead of the swing toe within which a riser must already be cleared, m.
const ANTICIPATION: f64 = 0.03;
/// ... plus this many steps of the toe's current forward travel.
const ANTICIPATION_STEPS: f64 = 40.0;

/// Two-link inverse kinematics: hip angle and knee flexion (≥ 0) that put the toe at
/// `hip + d`; `None` when out of reach.
pub(crate) fn leg_ik(body: &BodyParams, d: Vec2) -> Option<(f64, f64)> {
    let r = d.length();
    if r > body.thigh + body.shank || r < (body.thigh - body.shank).abs() {
        return None;
    }
    let kappa = body.knee_for_chord(r);
    let (l1, l2) = (body.thigh, body.shank);
    let (sk, ck) = libm::sincos(kappa);
    let beta = libm::atan2(l2 * sk, l1 + l2 * ck);
    Some((beta + libm::atan2(d.x, -d.y), kappa))
}

/// The swing leg this step, as its PG and the knee rule (and the stairs) put it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SwingLeg {
    /// Hip position, m.
    pub hip: Vec2,
    /// Hip angle, rad.
    pub phi: f64,
    /// Knee flexion, rad.
    pub kappa: f64,
    /// Hip angle a step before, rad.
    pub prev_phi: f64,
    /// Where the toe was a step before, m.
    pub prev_toe: Vec2,
    /// Risers beyond this x do not loom (see [`check_swing`]), m.
    pub horizon: f64,
    /// The foot's heel and toe from the leg's end (see [`check_swing`]).
    pub sole: Sole,
}

/// What the knee reflex does to the swing leg.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Lift {
    /// Flexing the knee to this angle (rad) clears the ground; the knee may not be moving
    /// back down (its velocity becomes ≥ 0).
    Flexed(f64),
    /// Extending the knee to this angle (rad) clears the ground (over a drop); its velocity
    /// becomes ≤ 0.
    Extended(f64),
    /// Nothing clears: the toe stays where it was, with this hip angle and knee flexion
    /// (rad; the knee stops, and the hip angle is fed back to its PG); `penetration` is what
    /// even so is in the ground, m.
    Blocked { hip: f64, knee: f64, penetration: f64 },
}

impl Lift {
    /// Whether the reflex cleared the ground.
    pub(crate) fn cleared(&self) -> bool {
        !matches!(self, Lift::Blocked { .. })
    }
}

/// The knee reflex: the least extra knee flexion that clears the ground by `clearance` (a
/// coarse scan, then bisection). If even full flexion does not, a knee extension that does (a
/// coarse scan; over a drop, straightening swings the shank off the nosing). Failing both,
/// the leg is blocked: its toe stays where it was (two-link IK from the new hip position).
/// What cannot be avoided even so is reported as penetration, never hidden.
pub(crate) fn lift(body: &BodyParams, course: &Course, clearance: f64, leg: &SwingLeg) -> Lift {
    let SwingLeg { hip, phi, kappa: k0, prev_phi, prev_toe, horizon, sole } = *leg;
    // The thigh's direction is the same for every knee tried.
    let thigh = Leg::at(phi, k0);
    let ok = |k: f64| check_swing(body, course, hip, &thigh.with_knee(k), prev_toe, clearance, horizon, sole).clear;
    if let Some(k) = least_flexion(body, k0, ok) {
        return Lift::Flexed(k);
    }
    // Over a drop, straightening the knee swings the shank forward, off the nosing.
    for i in 1..=12 {
        let k = k0 * (1.0 - i as f64 / 12.0);
        if ok(k) {
            return Lift::Extended(k);
        }
    }
    blocked(body, course, hip, prev_phi, k0, prev_toe, sole)
}

/// The least knee flexion from `k0` up to the knee's range that is `ok`: a coarse scan, then
/// bisection toward the flexion before the first one found.
fn least_flexion(body: &BodyParams, k0: f64, ok: impl Fn(f64) -> bool) -> Option<f64> {
    let steps = 24;
    let mut lo = k0;
    for i in 1..=steps {
        let k = k0 + (body.knee_max - k0) * i as f64 / steps as f64;
        if ok(k) {
            let mut hi = k;
            for _ in 0..12 {
                let mid = 0.5 * (lo + hi);
                if ok(mid) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return Some(hi);
        }
        lo = k;
    }
    None
}

/// A blocked swing leg: the toe stays at `prev_toe` (two-link IK from `hip`), the hip angle
/// within its range.
fn blocked(body: &BodyParams, course: &Course, hip: Vec2, prev_phi: f64, k0: f64, prev_toe: Vec2, sole: Sole) -> Lift {
    let reach = (prev_toe - hip).length();
    let (phi_b, k_b) = match leg_ik(body, prev_toe - hip) {
        Some((p, k)) if k <= body.knee_max => (p, k),
        // Out of reach: too close, fold the knee fully; too far, keep the leg's last shape.
        _ if reach < body.chord(body.knee_max) => (prev_phi, body.knee_max),
        _ => (prev_phi, k0),
    };
    let phi_b = phi_b.clamp(body.hip_range.0, body.hip_range.1);
    let toe = hip + body.leg(phi_b, k_b);
    Lift::Blocked { hip: phi_b, knee: k_b, penetration: sole.depth(course, toe).max(0.0) }
}
