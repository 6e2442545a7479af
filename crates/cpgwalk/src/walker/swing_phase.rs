//! The walker's swing-leg phase (a part of `walker.rs`, split out for length): the trailing
//! foot in double support, the swing leg following its PG over stairs and ground (the pure
//! `swing.rs`, `stairs.rs`, `trail.rs`, `toe_lift.rs`, `landing.rs` say what to do), the swing
//! sole's pitch, and touchdown.

use super::{hip_angle, impose_hip, leg_points, Touchdown, WalkerModel, WalkerState};
use crate::foot::FootParams;
use crate::foot_stance::slope_at;
use crate::stairs::{stop_over_lower_tread, swing_onto, StepUp};
use crate::swing::{self, check_swing, Lift, Sole, Swing, SwingLeg, LANDING_TOLERANCE};
use crate::vec2::Vec2;

/// Time constant with which the swing sole turns to its pitch ([`FootParams::swing_pitch`])
/// from where it was (at toe off, plantarflexed), s.
const SWING_PITCH_TAU: f64 = 0.06;

/// Swing ankle dorsiflexion before a step up, rad: 20°, about the ankle's full dorsiflexion
/// (Perry 1992).
const STAIR_DORSIFLEXION: f64 = 0.349;

/// With feet, the most swing dorsiflexion where the stance knee's bound is off (near a
/// vertical face, a slow walk; `WalkerState::stance_knee_bound`), rad: 20°, session 6's
/// default. The bound's 26° (`FootParams::swing_dorsiflexion`) is what its thigh extension
/// needs on flat ground (20° cleared the ground by 0.7–1.1 cm at mid swing); on stairs down,
/// where the bound is off, it tilted the stance shank on 0.18 × 0.27 m stairs under `auto` to
/// 86.5° (83.6° with 20°, 84.6° with 22°) and on 0.18 × 0.36 m to 82.0° (79.2°).
const UNBOUND_DORSIFLEXION: f64 = 0.349;

/// The swing sole's pitch this step at hip angle `phi`: from its last pitch toward
/// [`FootParams::swing_pitch`] of its shank.
fn next_swing_pitch(m: &WalkerModel, s: &WalkerState, f: &FootParams, phi: f64) -> f64 {
    let sw = s.swing();
    let shank = phi - s.angles.knee[sw];
    // Before a step up the swing foot is held at the ankle's full dorsiflexion, so its toe
    // clears the nosing under a flexed knee.
    // Where the stance knee's bound is off (near a face, a slow walk) at most 20°.
    let f = if s.stance_knee_bound(m).is_none() { FootParams { swing_dorsiflexion: f.swing_dorsiflexion.min(UNBOUND_DORSIFLEXION), ..*f } } else { *f };
    let target = if s.step_up { shank + STAIR_DORSIFLEXION } else { f.swing_pitch(shank) };
    s.pitch[sw] + (target - s.pitch[sw]) * (m.net.dt / SWING_PITCH_TAU).min(1.0)
}

/// With feet, the swing sole's pitch this step ([`next_swing_pitch`]).
pub(super) fn set_swing_pitch(m: &WalkerModel, s: &mut WalkerState) {
    if let Some(f) = m.foot {
        let sw = s.swing();
        s.pitch[sw] = next_swing_pitch(m, s, &f, s.angles.hip[sw]);
    }
}

/// With feet, where the swing foot's heel and toe are from its ankle (zero for point feet).
fn swing_sole(m: &WalkerModel, s: &WalkerState, phi: f64) -> Sole {
    m.foot.map_or(Sole::default(), |f| {
        let p = f.points(Vec2::default(), next_swing_pitch(m, s, &f, phi));
        Sole { heel: p.heel, toe: p.toe }
    })
}

/// Double support: the trailing foot's toe stays pinned, its thigh following its PG, the knee
/// and ankle closing the chain ([`trail::trail`]), until toe off. Whether it is still down.
pub(super) fn trail_swing_leg(m: &WalkerModel, s: &mut WalkerState) -> bool {
    let (Some(f), Some(toe)) = (m.foot, s.trail) else { return false };
    let sw = s.swing();
    let phi = extended_thigh(m, s);
    // A trailing thigh its PG has swung past the stance thigh is in its swing: toe off.
    // Without this a slow, short gait (tempo 0.65, stride 0.6) kept the trailing toe pinned
    // for 2.3 s while its thigh swung to 18° (the stance thigh at -6°) and back, and never
    // stepped.
    if phi > s.angles.hip[s.stance] {
        toe_off(s);
        return false;
    }
    let slope = slope_at(&f, m.terrain.course(sw), toe, true);
    match crate::trail::trail(&m.body, &f, s.hip, phi, toe, slope, s.pitch[sw]) {
        Some(t) => {
            s.angles.hip[sw] = t.phi;
            if t.imposed {
                impose_hip(s, sw, t.phi);
            }
            s.angles.knee[sw] = t.kappa;
            s.knee_vel[sw] = 0.0;
            s.pitch[sw] = t.pitch;
            true
        }
        None => {
            toe_off(s);
            false
        }
    }
}

/// Time constant with which a trailing thigh's extension past its PG's angle eases out, s.
/// Measured on flat ground (Fig. 8 values, `stance_knee_max_deg` 20): 10 ms gave 14.5 %
/// double support, 30 ms 15.1 %, 60 ms 16.6 %, 120 ms 18.1 % but the swing foot 3 mm above the
/// ground at mid swing (its thigh starting the swing behind its PG's angle).
const TRAIL_EXTENSION_TAU: f64 = 0.06;

/// The trailing (and then swing) thigh's angle: its PG's, plus the extension it carried from
/// stance ([`WalkerState::trail_extension`]), easing out through double support into the
/// swing. Without it the thigh jumped forward by the extension (about 5°) at the other heel
/// strike; dropping what was left at toe off, 4.9° there.
fn extended_thigh(m: &WalkerModel, s: &mut WalkerState) -> f64 {
    let phi = hip_angle(s, s.swing());
    if s.trail_extension == 0.0 {
        return phi;
    }
    s.trail_extension -= s.trail_extension * (m.net.dt / TRAIL_EXTENSION_TAU).min(1.0);
    phi + s.trail_extension
}

/// Toe off: the trailing foot leaves the ground, and its swing (timed from here) begins.
fn toe_off(s: &mut WalkerState) {
    s.trail = None;
    s.swing_time = 0.0;
}

/// Swing leg: follows its PG. On stairs (`stairs.rs`) the toe lands on the next tread: going
/// down the swing hip stops where the toe reaches that tread's far end; going up the toe
/// follows a path over the riser. Constrained angles are fed back to the swing hip's PG.
/// Returns the swing hip angle.
pub(super) fn drive_swing_leg(m: &WalkerModel, s: &mut WalkerState, up: Option<&StepUp>) -> f64 {
    let (body, sw) = (&m.body, s.swing());
    let course = m.terrain.course(sw);
    let mut phi_sw = extended_thigh(m, s);
    // With feet the point that must stop at the lower tread's far end is the foot's toe (the
    // hip passed shifted by the toe's offset from the ankle), so the foot lands on the tread:
    // stopping the ankle there left the foot across the next nosing.
    let tip = m.foot.map_or(Vec2::default(), |f| Vec2::new(f.points(Vec2::default(), s.pitch[sw]).toe.x, 0.0));
    let leg = leg_points(s, sw, phi_sw, s.angles.knee[sw]);
    if let Some(phi) = stop_over_lower_tread(body, course, s.stance_toe, s.hip + tip, &leg, m.foot.is_some()) {
        phi_sw = phi;
        s.trail_extension = 0.0;
        impose_hip(s, sw, phi);
    }
    // With feet the path over the riser is the foot's: the point at its toe's x and its
    // lowest point's height (the hip shifted by that offset from the ankle) follows it.
    let reach = m.foot.map_or(Vec2::default(), |f| {
        let p = f.points(Vec2::default(), s.pitch[sw]);
        Vec2::new(p.toe.x, p.toe.y.min(p.heel.y))
    });
    let leg = leg_points(s, sw, phi_sw, s.angles.knee[sw]);
    if let Some((phi, kappa)) = up.and_then(|up| swing_onto(body, course, up, s.hip + reach, &leg)) {
        phi_sw = phi;
        s.trail_extension = 0.0;
        s.angles.knee[sw] = kappa;
        s.knee_vel[sw] = 0.0;
        impose_hip(s, sw, phi);
    } else if let Some(k) = crate::landing::landing_knee(course, (s.hip + leg.vector(body)).x, s.angles.knee[sw], phi_sw, s.angles.hip[s.stance], s.swing_time, m.gait.min_swing, body.landing_knee_max) {
        s.angles.knee[sw] = k;
        s.knee_vel[sw] = s.knee_vel[sw].min(0.0);
    }
    let leg = leg_points(s, sw, phi_sw, s.angles.knee[sw]);
    if let Some(k) = crate::toe_lift::lowered_knee(body, course, s.hip + reach, &leg, body.toe_lift_max) {
        s.angles.knee[sw] = k;
        s.knee_vel[sw] = s.knee_vel[sw].min(0.0);
    }
    phi_sw
}

/// The swing leg at hip angle `phi_sw` against the ground (its toe at `prev_toe` a step
/// before): the knee reflex keeps it clear, and where it lands, if it does this step.
pub(super) fn settle_swing_leg(m: &WalkerModel, s: &mut WalkerState, phi_sw: f64, prev_toe: Vec2, horizon: f64) -> Option<Vec2> {
    let (body, gait, sw) = (&m.body, &m.gait, s.swing());
    let course = m.terrain.course(sw);
    let prev_phi = s.angles.hip[sw];
    let sole = swing_sole(m, s, phi_sw);
    let leg = leg_points(s, sw, phi_sw, s.angles.knee[sw]);
    let Swing { clear, hit, touching, toe } = check_swing(body, course, s.hip, &leg, prev_toe, 0.0, horizon, sole);
    s.angles.hip[sw] = phi_sw;
    // With feet a swing foot lands heel first (a toe pointing down is lifted clear instead),
    // unless the swing has lasted twice its minimum (then it lands as it can).
    let heel_first = sole.heel.y <= sole.toe.y || s.swing_time >= 2.0 * gait.min_swing;
    let land = touching && !hit && heel_first && in_front(m, s, toe) && s.swing_time >= gait.min_swing;
    if clear || land {
        return land.then_some(toe);
    }
    s.events.reflex = true;
    // A riser contact: the PG-driven leg would run into a riser (what the reflex or a block
    // then does keeps it out; it is never drawn through). A shank grazing ground with no
    // riser near (a ramp's or a bump's corner, as a trailing leg lifts off a steep ramp) is
    // ground the reflex lifts the leg off, not a riser: only a hit near a face counts.
    s.events.riser_contact = hit && near_a_face(course, prev_toe, toe, s.hip);
    let descending = toe.y < prev_toe.y;
    let leg = SwingLeg { hip: s.hip, phi: phi_sw, kappa: s.angles.knee[sw], prev_phi, prev_toe, horizon, sole };
    let lift = swing::lift(body, course, gait.clearance, &leg);
    apply_lift(s, lift);
    // A descending foot pressed into the ground ahead that no knee flexion can lift lands
    // (after half the minimum swing time): the ground decides. Only a foot that is really
    // on the ground lands (a blocked foot may be held in the air, against a riser).
    let held_toe = s.hip + leg_points(s, sw, s.angles.hip[sw], s.angles.knee[sw]).vector(body);
    let on_ground = sole.depth(course, held_toe).abs() < LANDING_TOLERANCE;
    let land = !lift.cleared() && !hit && in_front(m, s, held_toe) && descending && on_ground && s.swing_time >= 0.5 * gait.min_swing;
    land.then_some(held_toe)
}

/// How far from the swing leg (its toe's path and its hip's x) a face still counts as near,
/// m: a foot's length and more, so that with feet a sole against a riser counts.
const FACE_NEAR: f64 = 0.3;

/// Whether a vertical face of `course` is near a swing leg whose toe moved from `prev_toe`
/// to `toe`, its hip at `hip` (a shank spans the ground between the toe and the knee, which
/// is between the toe and the hip).
fn near_a_face(course: &crate::terrain::Course, prev_toe: Vec2, toe: Vec2, hip: Vec2) -> bool {
    let lo = prev_toe.x.min(toe.x).min(hip.x) - FACE_NEAR;
    let hi = prev_toe.x.max(toe.x).max(hip.x) + FACE_NEAR;
    course.faces_in(lo, hi).next().is_some()
}

/// A foot lands only in front: ahead of the stance toe, and with its leg swung past the
/// stance leg (otherwise a toe grazing rising ground early in the swing would shuffle).
/// With feet "ahead" is of the stance ankle (the shank's end), not of its pivot: once on its
/// toe the pivot is 0.19 m ahead of the ankle, and a swing foot onto a higher footing or the
/// first tread, held short of that, never landed (the mixed course stalled at 6.1 m).
fn in_front(m: &WalkerModel, s: &WalkerState, toe: Vec2) -> bool {
    let st = s.stance;
    let behind = m.foot.map_or(s.stance_toe.x, |_| (s.hip + m.body.leg(s.angles.hip[st], s.angles.knee[st])).x);
    toe.x >= behind + m.gait.touchdown_ahead && s.angles.hip[s.swing()] > s.angles.hip[s.stance]
}

/// Applies the knee reflex's [`Lift`] to the swing leg.
fn apply_lift(s: &mut WalkerState, lift: Lift) {
    let sw = s.swing();
    match lift {
        Lift::Flexed(k) => {
            s.angles.knee[sw] = k;
            s.knee_vel[sw] = s.knee_vel[sw].max(0.0);
        }
        Lift::Extended(k) => {
            s.angles.knee[sw] = k;
            s.knee_vel[sw] = s.knee_vel[sw].min(0.0);
        }
        Lift::Blocked { hip, knee, penetration } => {
            s.angles.hip[sw] = hip;
            s.angles.knee[sw] = knee;
            s.knee_vel[sw] = 0.0;
            impose_hip(s, sw, hip);
            s.events.penetration = penetration;
        }
    }
}

/// Touchdown: the swing toe (within one step's travel of the ground at `toe`) is pinned on
/// the ground there and the legs swap; the body moves by that sliver so the new stance toe
/// sits exactly on it (a landing toe below the ground is still reported as this step's
/// penetration).
pub(super) fn touch_down(m: &WalkerModel, s: &mut WalkerState, toe: Vec2) {
    let sw = s.swing();
    s.trail = m.foot.and_then(|f| trailing_toe(m, s, &f));
    (s.trail_extension, s.stance_extension) = (s.stance_extension, 0.0);
    let (toe, at, on_toe, along) = match m.foot {
        // With feet the foot's lowest point lands: the heel (heel strike), or a toe first, or
        // the sole across a corner of the ground (a nosing) on that corner.
        Some(f) => {
            s.pitch[sw] = next_swing_pitch(m, s, &f, s.angles.hip[sw]);
            s.land_dorsi = (s.pitch[sw] - (s.angles.hip[sw] - s.angles.knee[sw])).max(0.0);
            let fp = f.points(toe, s.pitch[sw]);
            let c = m.terrain.course(sw);
            let below = |p: Vec2| c.height(p.x) - p.y;
            let ground = |p: Vec2| Vec2::new(p.x, c.height(p.x));
            let end = if below(fp.heel) >= below(fp.toe) { (fp.heel, ground(fp.heel), false, 0.0) } else { (fp.toe, ground(fp.toe), true, f.length) };
            match corner_under(c, fp.heel, fp.toe) {
                Some((v, depth, u)) if depth > below(end.0) => (fp.heel + (fp.toe - fp.heel) * u, v, true, u * f.length),
                _ => end,
            }
        }
        None => (toe, Vec2::new(toe.x, m.terrain.course(sw).height(toe.x)), false, 0.0),
    };
    (s.on_toe, s.stance_along) = (on_toe, along);
    s.land_ankle = f64::INFINITY;
    if on_toe {
        s.land_dorsi = 0.0;
        s.land_ankle = s.pitch[sw] - (s.angles.hip[sw] - s.angles.knee[sw]);
    }
    s.events.penetration = s.events.penetration.max(at.y - toe.y);
    s.hip = s.hip + (at - toe);
    s.events.touchdown = Some(Touchdown { t: s.t(m), foot: sw, at });
    s.stance = sw;
    s.stance_toe = at;
    s.swing_time = 0.0;
    s.stance_time = 0.0;
    // The trailing leg reaches its pinned toe already in this step (the body moved by the
    // landing's sliver).
    trail_swing_leg(m, s);
}

/// The corner of the ground (a stair nosing) that rises highest above a sole from `heel` to
/// `toe`, strictly between them: the corner, how far it is above the sole (m), and where it is
/// along the sole (0 at the heel, 1 at the toe). A heel landing on the top of a flight with its
/// sole across the nosing was pinned 6.5 cm below where it was (on the floor under the heel),
/// the sole 3.2 cm through the nosing; it lands on the nosing instead.
fn corner_under(c: &crate::terrain::Course, heel: Vec2, toe: Vec2) -> Option<(Vec2, f64, f64)> {
    let dx = toe.x - heel.x;
    if dx.abs() < 1e-12 {
        return None;
    }
    let mut best: Option<(Vec2, f64, f64)> = None;
    for v in c.vertices_in(heel.x.min(toe.x), heel.x.max(toe.x)) {
        let u = (v.x - heel.x) / dx;
        let depth = v.y - (heel.y + u * (toe.y - heel.y));
        if u > 0.0 && u < 1.0 && best.is_none_or(|b| depth > b.1) {
            best = Some((v, depth, u));
        }
    }
    best
}

/// How close to the ground the stance toe must be at touchdown to stay down as the trailing
/// toe, m.
const TRAIL_ON_GROUND: f64 = 0.001;

/// At touchdown, where the (old) stance foot's toe is if it is on the ground: it stays there
/// as the trailing toe.
fn trailing_toe(m: &WalkerModel, s: &WalkerState, f: &FootParams) -> Option<Vec2> {
    let st = s.stance;
    let ankle = s.hip + m.body.leg(s.angles.hip[st], s.angles.knee[st]);
    let toe = f.points(ankle, s.pitch[st]).toe;
    let c = m.terrain.course(st);
    // Carried on the toe, the toe is pinned where it is; a foot off its heel over a nosing
    // (its toe in the air) has no toe on the ground to trail on.
    let pin = if s.on_toe && s.stance_along >= f.length - 1e-9 { s.stance_toe } else { Vec2::new(toe.x, c.height(toe.x)) };
    (toe.y - c.height(toe.x) < TRAIL_ON_GROUND).then_some(pin)
}

