//! The swing leg against the ground: clearance checks (toe, risers, shank, a riser looming
//! ahead), two-link inverse kinematics, and the knee reflex that lifts or blocks the foot.

use crate::body::BodyParams;
use crate::terrain::Course;
use crate::vec2::Vec2;
use crate::walker::{WalkerModel, WalkerState};

/// Checks the swing leg at (`phi`, `kappa`) from `hip`, its toe having been at `prev_toe` a
/// step before: whether it is clear (the toe at least `margin` above the ground, not run into
/// a face since `prev_toe`, no ground vertex above the shank, no riser looming just ahead),
/// whether a face (a riser, or a drop walked backward into) or the shank is the obstacle, and
/// whether the toe touches the ground. Risers beyond `horizon` do not loom (on stairs up the
/// toe lands before the next riser: see `stairs.rs`).
pub(crate) fn check_swing(body: &BodyParams, course: &Course, hip: Vec2, phi: f64, kappa: f64, prev_toe: Vec2, margin: f64, horizon: f64) -> Swing {
    let (knee, toe) = body.knee_toe(hip, phi, kappa);
    let (x0, x1) = (prev_toe.x.min(toe.x), prev_toe.x.max(toe.x));
    let forward = toe.x >= prev_toe.x;
    let face = course.faces_in(x0, x1).any(|(x, _, top, rises)| {
        // Height of the toe's path where it crosses the face.
        let u = if (toe.x - prev_toe.x).abs() < 1e-15 { 1.0 } else { (x - prev_toe.x) / (toe.x - prev_toe.x) };
        let y = prev_toe.y + u * (toe.y - prev_toe.y);
        rises == forward && y < top - NOSING_TOLERANCE && x != prev_toe.x
    });
    let shank = course.depth_under_segment(knee, toe) > 1e-9;
    let above = toe.y >= course.height(toe.x) + margin;
    // Anticipation: a riser just ahead of a toe moving forward must be cleared before the toe
    // gets there (people lift the foot over a step they see, they do not stub it first).
    let reach = ANTICIPATION + (toe.x - prev_toe.x).max(0.0) * ANTICIPATION_STEPS;
    let looming = forward && course.faces_in(toe.x, (toe.x + reach).min(horizon)).any(|(x, _, top, rises)| rises && x > toe.x && toe.y < top + margin);
    let clear = above && !face && !shank && !looming;
    Swing { clear, hit: face || shank, touching: toe.y <= course.height(toe.x), toe }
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

/// The knee reflex: the least extra knee flexion that clears the ground (a coarse scan, then
/// bisection). If even full flexion does not, a knee extension that does (a coarse scan; over
/// a drop, straightening swings the shank off the nosing). Failing both, the leg is blocked:
/// its toe stays where it was (two-link IK from the new hip position), and the blocked hip angle is fed back to its
/// PG. What cannot be avoided even so is reported as penetration, never hidden. Returns
/// whether the reflex cleared the ground.
pub(crate) fn lift_swing_leg(m: &WalkerModel, s: &mut WalkerState, sw: usize, phi: f64, prev_phi: f64, prev_toe: Vec2, horizon: f64) -> bool {
    let (body, gait) = (&m.body, &m.gait);
    let course = m.terrain.course(sw);
    let k0 = s.angles.knee[sw];
    let hip = s.hip;
    let ok = |k: f64| check_swing(body, course, hip, phi, k, prev_toe, gait.clearance, horizon).clear;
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
            s.angles.knee[sw] = hi;
            s.knee_vel[sw] = s.knee_vel[sw].max(0.0);
            return true;
        }
        lo = k;
    }
    // Over a drop, straightening the knee swings the shank forward, off the nosing.
    for i in 1..=12 {
        let k = k0 * (1.0 - i as f64 / 12.0);
        if ok(k) {
            s.angles.knee[sw] = k;
            s.knee_vel[sw] = s.knee_vel[sw].min(0.0);
            return true;
        }
    }
    // Blocked: the toe stays where it was.
    let reach = (prev_toe - hip).length();
    let (phi_b, k_b) = match leg_ik(body, prev_toe - hip) {
        Some((p, k)) if k <= body.knee_max => (p, k),
        // Out of reach: too close, fold the knee fully; too far, keep the leg's last shape.
        _ if reach < body.chord(body.knee_max) => (prev_phi, body.knee_max),
        _ => (prev_phi, k0),
    };
    let phi_b = phi_b.clamp(body.hip_range.0, body.hip_range.1);
    s.angles.hip[sw] = phi_b;
    s.angles.knee[sw] = k_b;
    s.knee_vel[sw] = 0.0;
    crate::walker::impose_hip(s, sw, phi_b);
    let toe = hip + body.leg(phi_b, k_b);
    s.events.penetration = (course.height(toe.x) - toe.y).max(0.0);
    false
}
