//! The walker's stance-leg phase (a part of `walker.rs`, split out for length): the stance
//! leg placed with its toe pinned — with feet, through the rolling foot (heel, flat, toe) —
//! by the pure `stance.rs` and `foot_stance.rs`; what they return is applied here.

use super::{hip_angle, impose_hip, leg_points, WalkerModel, WalkerState};
use crate::foot::FootParams;
use crate::foot_stance::{self, StanceFoot};
use crate::stairs::StepUp;
use crate::stance::{self, StanceLeg};
use crate::vec2::Vec2;

/// Most fixed-point passes of the stance solve with feet (the ankle moves with the shank as the
/// foot rolls, so the hip angle the constraints want is solved again from the moved ankle),
/// and the ankle's move below which the solve has converged, m. A fixed 4 passes left up to
/// 7.5 mm of backward travel in a step where the hip was held with the knee deeply bent.
const FOOT_PASSES: usize = 12;
const FOOT_CONVERGED: f64 = 1e-9;

/// Stance leg: toe pinned (with feet: the heel, then after heel off the toe — the ankle where
/// the foot's roll puts it), the hip where [`stance::place`] puts it; a constrained hip angle
/// is fed back to the stance hip's PG.
pub(super) fn place_stance_leg(m: &WalkerModel, s: &mut WalkerState, up: Option<&StepUp>) {
    let st = s.stance;
    let (phi, kappa) = (hip_angle(s, st), s.angles.knee[st]);
    let points = leg_points(s, st, phi, kappa);
    let leg = StanceLeg { toe: s.stance_toe, prev_hip: s.hip, phi, kappa, points, prev_phi: s.angles.hip[st], advance: None, knee_bound: s.stance_knee_bound(m) };
    let out = match m.foot {
        None => stance::place(&m.body, m.gait.stair_lean, &leg, up),
        Some(f) => {
            ease_landing(m, s);
            place_on_foot(m, s, &f, leg, up)
        }
    };
    if out.straightened || out.yielded {
        s.angles.knee[st] = out.kappa;
        s.knee_vel[st] = 0.0;
    }
    if out.imposed {
        impose_hip(s, st, out.phi);
    }
    // An extended thigh's excess over its PG's angle, carried into the trailing leg.
    s.stance_extension = if out.extended { out.phi - hip_angle(s, st) } else { 0.0 };
    s.events.held |= out.held;
    s.angles.hip[st] = out.phi;
    s.hip = out.hip;
}

/// The stance foot under a shank at `shank` ([`foot_stance::stance_foot`]), the landing's
/// dorsiflexion not yet eased out ([`WalkerState::land_dorsi`]) added to the shank's angle: on
/// its heel the foot lowers from its landing pitch instead of snapping to neutral.
fn stance_foot(m: &WalkerModel, s: &WalkerState, f: &FootParams, shank: f64) -> StanceFoot {
    foot_stance::stance_foot(f, m.terrain.course(s.stance), s.stance_toe, s.on_toe, s.stance_along, shank + s.land_dorsi, toe_ankle_max(m, s, f))
}

/// Going down stairs, the ankle's dorsiflexion before the heel of a foot on its toe lifts,
/// rad: 30°. People descending put the forefoot on the tread and lower the heel onto it as
/// the knee takes the weight. With `heel_off` (10.5°) the foot stayed on its toe, pitched
/// 45–77° down as the knee flexed, and the stance shank tilted to 88° (bound 80° on stairs).
/// Measured on `terrain/stairs_down.toml` with feet (the stance shank on the flight): 20° →
/// 85°, 26° → 82°, 30° → 80.3° (73.6° with the stops of `stairs.rs`: the toe at the tread's
/// end, the last step a tread long). With those stops 34° gave 70.8° there but 81.1° on
/// 0.18 × 0.27 m under `auto`, 37° left a leg 0.5 mm in the ground, 40–43° stalled flights.
const DOWN_DORSI: f64 = 0.52;

/// Time constant with which the heel comes down from a toe-first landing, s (about 0.15 s to
/// the tread).
const DOWN_HEEL_TAU: f64 = 0.06;

/// The most dorsiflexion the ankle of a foot rolling about its toe takes before the heel
/// lifts, rad: `heel_off`, but on a tread with a drop just ahead (stairs down,
/// [`crate::stairs::step_down_ahead`]) the heel comes down onto the tread, easing from the
/// landing's ankle ([`WalkerState::land_ankle`]) toward [`DOWN_DORSI`].
fn toe_ankle_max(m: &WalkerModel, s: &WalkerState, f: &FootParams) -> f64 {
    if crate::stairs::step_down_ahead(m.terrain.course(s.stance), s.stance_toe, crate::stairs::DOWN_LOOK).is_none() {
        return f.heel_off;
    }
    let a0 = s.land_ankle.min(DOWN_DORSI);
    DOWN_DORSI + (a0 - DOWN_DORSI) * libm::exp(-s.stance_time / DOWN_HEEL_TAU)
}

/// Time constant with which the landing's dorsiflexion eases out after heel strike, s: the
/// foot lowers to the ground in about 0.1 s (people: foot flat at about 8–10 % of the cycle,
/// Perry 1992).
const LAND_EASE_TAU: f64 = 0.03;

/// The landing's dorsiflexion this step, eased toward zero.
fn ease_landing(m: &WalkerModel, s: &mut WalkerState) {
    s.land_dorsi -= s.land_dorsi * (m.net.dt / LAND_EASE_TAU).min(1.0);
}

/// The first stance foot at the start: its pivot at the start's pinned point, its roll from
/// the stance shank. Returns the ankle.
pub(super) fn start_stance_foot(m: &WalkerModel, s: &mut WalkerState, f: &FootParams) -> Vec2 {
    let st = s.stance;
    let foot = stance_foot(m, s, f, s.angles.hip[st] - s.angles.knee[st]);
    // A foot starting on its toe has that toe at the start point.
    let foot = if foot.on_toe { StanceFoot { points: f.stance(foot.roll, s.stance_toe), pivot: s.stance_toe, along: f.length, ..foot } } else { foot };
    s.pitch[st] = foot.roll.pitch();
    (s.stance_toe, s.on_toe, s.stance_along) = (foot.pivot, foot.on_toe, foot.along);
    foot.points.ankle
}

/// With feet: the stance solve through the rolling foot, passes of [`stance::place`] from the
/// ankle the last pass's shank puts the foot's ankle at, until the ankle stops moving; the
/// foot's pitch and pivot are set.
fn place_on_foot(m: &WalkerModel, s: &mut WalkerState, f: &FootParams, mut leg: StanceLeg, up: Option<&StepUp>) -> stance::Stance {
    let st = s.stance;
    let mut foot = stance_foot(m, s, f, leg.phi - leg.kappa);
    // The stance knee yields rather than the hip stopping (not while waiting on stairs up).
    let advance = up.is_none().then(|| TOE_YIELD_SPEED * s.hip_speed.max(0.0) * m.net.dt);
    leg.toe = foot.points.ankle;
    leg.advance = advance;
    let mut out = stance::place(&m.body, carried_lean(m, &foot), &leg, up);
    for _ in 1..FOOT_PASSES {
        foot = stance_foot(m, s, f, out.phi - out.kappa);
        let moved = (foot.points.ankle - leg.toe).length();
        leg.toe = foot.points.ankle;
        leg.advance = advance;
        out = stance::place(&m.body, carried_lean(m, &foot), &leg, up);
        if moved < FOOT_CONVERGED {
            break;
        }
    }
    // The foot is the last pass's, whose ankle the hip was placed from: the hip is exactly
    // where `stance::place` put it (held: at the previous hip's x, so never behind it), and
    // the sole's pitch lags the final shank by the solve's residual (under a nanoradian once
    // converged). Placing the foot once more from the final shank moved the hip by that
    // residual instead: 1-40 nm back on flat ground, up to 3 µm on stairs.
    s.pitch[st] = foot.roll.pitch();
    (s.stance_toe, s.on_toe, s.stance_along) = (foot.pivot, foot.on_toe, foot.along);
    out
}

/// With feet (not waiting on stairs up): the fraction of the
/// low-passed hip speed ([`WalkerState::hip_speed`]) below which the hip does not slow, the
/// stance knee yielding (`stance.rs`). Measured on flat ground (Fig. 8 values, with the
/// terminal swing's knee, `walker.rs`): 0.5 keeps the slowest 1 % of the hip's speed at
/// 0.51 m/s and the walk at 1.26 m/s; 0.35 let it slow to 0.34 m/s (walk 1.16 m/s), 0.6–0.7
/// narrowed it further (0.62–0.78 m/s) but made the steps less regular (step cv 0.011–0.013
/// against 0.008) and the swing knee's peak fall toward 55°. (Before the terminal swing's knee
/// 0.35 was kept: 0.5 made the walk 1.71 m/s, people ≤ 1.6.)
const TOE_YIELD_SPEED: f64 = 0.5;

/// How far ahead of the stance ankle the hip may go while waiting on stairs up, m:
/// `stair_lean` ahead of the point that carries the body (the toe once the heel is off), as
/// with point feet, not of the ankle. Measured from the ankle, a foot on its toe held the hip
/// 0.19 m further back, and the swing foot hovered short of the ground (the mixed course
/// stalled at 5.0 m).
fn carried_lean(m: &WalkerModel, foot: &StanceFoot) -> f64 {
    m.gait.stair_lean + (foot.pivot.x - foot.points.ankle.x).max(0.0)
}

