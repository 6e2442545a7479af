//! The walking character: the paper's 4-PG network driving a 2D kinematic biped.
//!
//! Each step: the PG network advances (hips and shoulders with their spring-damper joints);
//! the knees follow the knee rule through a stiff PD; the stance leg is solved with its toe
//! pinned; the swing leg follows its PG, with a knee reflex that keeps it out of the ground;
//! a valid touchdown swaps the legs.
//!
//! `step` is a sequence of named phases over pure modules: `stance.rs` (the stance leg: no
//! backward sliding, the wait on stairs up), `swing.rs` (clearance checks and the knee reflex,
//! returning a `Lift`), `stairs.rs` (the swing toe onto the next tread), `auto.rs` (the
//! terrain-adaptive controller, returning a `Setting`). They return what to do; this module
//! applies it — including feeding every ground-constrained hip angle back to its PG as the
//! joint angle (paper §2-3), so the terrain acts on the oscillators.

use crate::auto::{self, AutoParams, AutoState, Setting};
use crate::speed_control::{self, SpeedState};
use crate::body::{Angles, BodyParams, Leg, Pose};
use crate::foot::{FootParams, Roll};
use crate::gait::{GaitParams, WindowMax};
use crate::model::Model;
use crate::oscillator::{OMEGA, THETA};
use crate::params::Param;
use crate::stairs::step_up_ahead;
use crate::state::State;
use crate::terrain::Terrain;
use crate::vec2::Vec2;

mod knee_phase;
mod stance_phase;
mod swing_phase;
use stance_phase::{place_stance_leg, start_stance_foot};
use swing_phase::{drive_swing_leg, set_swing_pitch, settle_swing_leg, touch_down, trail_swing_leg};

/// PG indices in the walker network.
pub const LH: usize = 0;
/// Right hip PG.
pub const RH: usize = 1;
/// Left shoulder PG.
pub const LS: usize = 2;
/// Right shoulder PG.
pub const RS: usize = 3;
/// PG names, in network order.
pub const PG_NAMES: [&str; 4] = ["LH", "RH", "LS", "RS"];
/// Foot names (0 = left, 1 = right).
pub const FOOT_NAMES: [&str; 2] = ["l", "r"];

/// How the walker's PG parameters are set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Control {
    /// The user's values and schedule only.
    Manual,
    /// Terrain-adaptive: `c`, `k`, `b` of each hip set from the ground ahead (paper §3-2).
    Auto(AutoParams),
}

/// The compiled walker.
#[derive(Clone, Debug, PartialEq)]
pub struct WalkerModel {
    /// The 4-PG network (LH, RH, LS, RS) with its schedule and disturbances.
    pub net: Model,
    /// Body dimensions and joint ranges.
    pub body: BodyParams,
    /// The feet (`None`: the paper's point feet, the shank's end being the toe). With feet the
    /// shank ends at the ankle.
    pub foot: Option<FootParams>,
    /// Gait rules.
    pub gait: GaitParams,
    /// Ground under each foot.
    pub terrain: Terrain,
    /// Manual or automatic parameter control.
    pub control: Control,
    /// Foot that starts as the stance foot (0 = left, 1 = right).
    pub first_stance: usize,
    /// Blends of the gait rules (scheduled or live style changes), sorted by start; the
    /// drivers write the blended rules into `gait` before each step (`style_ramp.rs`).
    pub gait_ramps: Vec<crate::style_ramp::GaitRamp>,
}

impl WalkerModel {
    /// Every point of the body from the hip and the joint angles, the feet pitched by the
    /// ankle angles (the sole's pitch = dorsiflexion + the shank's angle): what a clip's frame is
    /// drawn from. For a state's own hip and angles it is [`WalkerState::pose`] (to round-off).
    pub fn pose_of(&self, hip: Vec2, a: &Angles) -> Pose {
        let mut p = Pose::from_angles(&self.body, hip, a);
        if let Some(f) = self.foot {
            for leg in 0..2 {
                let fp = f.points(p.ankle[leg], a.ankle[leg] + (a.hip[leg] - a.knee[leg]));
                (p.heel[leg], p.toe[leg]) = (fp.heel, fp.toe);
            }
        }
        p
    }
}

/// A touchdown: the swing foot landed and became the stance foot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Touchdown {
    /// Time, s.
    pub t: f64,
    /// Foot that landed (0 = left, 1 = right).
    pub foot: usize,
    /// Where it landed, m.
    pub at: Vec2,
}

/// What happened during the last step (read by callers; reset every step).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepEvents {
    /// The swing foot landed.
    pub touchdown: Option<Touchdown>,
    /// The swing toe or shank ran into a vertical face (a riser) this step.
    pub riser_contact: bool,
    /// The knee reflex had to lift the swing toe out of the ground this step.
    pub reflex: bool,
    /// The stance hip was held by the no-backward-travel constraint this step.
    pub held: bool,
    /// Penetration of the swing toe that even the reflex could not avoid, m.
    pub penetration: f64,
}

/// Mutable state of a walker.
#[derive(Clone, Debug)]
pub struct WalkerState {
    /// The PG network state.
    pub net: State,
    /// Stance foot (0 = left, 1 = right).
    pub stance: usize,
    /// Where the stance foot is pinned, m: the toe for point feet; with feet the point that
    /// carries the body (the heel, or after heel off the toe: see `on_toe`).
    pub stance_toe: Vec2,
    /// With feet: the stance foot carries the body on its toe (after heel off), or on the
    /// ground's corner under its sole (a stair nosing its toe hangs over): see `stance_along`.
    pub on_toe: bool,
    /// With feet: how far the point that carries the body (`stance_toe`) is from the stance
    /// foot's heel along its sole, m (0 on the heel, the foot's length on the toe).
    pub stance_along: f64,
    /// With feet: each sole's pitch, rad (+ = toe up; 0 for point feet).
    pub pitch: [f64; 2],
    /// With feet, in double support: where the trailing (swing) foot's toe is pinned until toe
    /// off, m.
    pub trail: Option<Vec2>,
    /// With feet: the stance foot's dorsiflexion beyond neutral that its landing brought, rad
    /// (≥ 0), easing out on the heel (`walker/stance_phase.rs`); 0 once the foot is down.
    pub land_dorsi: f64,
    /// With feet and `stance_knee_max` set: how far the stance thigh is extended past its PG's
    /// angle this step (rad, ≤ 0; `stance.rs`), 0 otherwise.
    pub stance_extension: f64,
    /// With feet: the trailing (then swing) thigh's extension past its PG's angle, rad, the
    /// stance extension it had at the other heel strike easing out (`walker/swing_phase.rs`).
    pub trail_extension: f64,
    /// With feet: the stance foot's ankle angle (dorsiflexion, rad, + up) when it landed toe
    /// first, +∞ after a heel strike: on a tread with a drop ahead (stairs down) the heel comes
    /// down from there (`walker/stance_phase.rs`).
    pub land_ankle: f64,
    /// Hip position, m.
    pub hip: Vec2,
    /// The hip's forward speed, low-passed over [`HIP_SPEED_TAU`], m/s: with feet, the speed
    /// the stance knee's yield keeps a fraction of ([`place_on_foot`]).
    pub hip_speed: f64,
    /// Joint angles.
    pub angles: Angles,
    /// Knee flexion velocities, rad/s.
    pub knee_vel: [f64; 2],
    /// Time since the last touchdown, s.
    pub swing_time: f64,
    /// Time since the stance foot landed (its heel strike), s.
    pub stance_time: f64,
    /// A step up is ahead of the stance foot (this step).
    step_up: bool,
    /// Events of the last step.
    pub events: StepEvents,
    /// Whether the body became non-finite (the network's own fault is in `net.fault`).
    pub body_fault: bool,
    offset_max: [WindowMax; 2],
    /// Current hip offsets (left, right), rad.
    pub offset: [f64; 2],
    /// State of the terrain-adaptive controller.
    pub auto: AutoState,
    /// State of the online speed controller (factor 1 without a speed target).
    pub speed: SpeedState,
    /// How deep the legs are in the ground after the last step, m (≤ 0 when clear).
    depth: f64,
    /// Each leg's segment directions at the angles it was last looked at ([`leg_points`]).
    legs: [Leg; 2],
}

impl WalkerState {
    /// The documented start: the network run freely from its initial state to a mid-stance of
    /// the first stance leg (see [`WalkerState::reset`]), that foot's toe pinned on the ground
    /// at x = 0, the other leg where its PG puts it.
    pub fn new(m: &WalkerModel) -> WalkerState {
        let net = State::new(&m.net);
        let dt = m.net.dt;
        let mut s = WalkerState {
            net,
            stance: m.first_stance,
            stance_toe: Vec2::default(),
            on_toe: false,
            stance_along: 0.0,
            pitch: [0.0; 2],
            trail: None,
            land_dorsi: 0.0,
            stance_extension: 0.0,
            trail_extension: 0.0,
            land_ankle: f64::INFINITY,
            hip: Vec2::default(),
            hip_speed: 0.0,
            angles: Angles::default(),
            knee_vel: [0.0; 2],
            swing_time: 0.0,
            stance_time: 0.0,
            step_up: false,
            events: StepEvents::default(),
            body_fault: false,
            offset_max: [WindowMax::new(m.gait.offset_window, dt), WindowMax::new(m.gait.offset_window, dt)],
            offset: [0.0; 2],
            auto: AutoState::default(),
            speed: SpeedState::default(),
            depth: 0.0,
            legs: [Leg::at(0.0, 0.0); 2],
        };
        s.reset(m);
        s
    }

    /// Back to the start without allocating: the network is first run freely for
    /// `gait.preroll` seconds (then on to the next mid-stance of the first stance leg, at most
    /// one more second) so the walk starts on the limit cycle, not in the oscillators'
    /// start-up transient; then the body is placed with the first stance toe at x = 0.
    pub fn reset(&mut self, m: &WalkerModel) {
        self.net.reset(&m.net);
        self.offset_max.iter_mut().for_each(WindowMax::clear);
        self.auto = AutoState::default();
        self.speed = SpeedState::default();
        self.stance = m.first_stance;
        self.stance_toe = Vec2::new(0.0, m.terrain.course(self.stance).height(0.0));
        if let Control::Auto(p) = m.control {
            follow_auto(m, self, &p, 1.0);
        }
        preroll(m, self);
        self.angles = Angles::default();
        enforce_hip_limits(m, self);
        for leg in 0..2 {
            self.angles.hip[leg] = hip_angle(self, leg);
            self.angles.knee[leg] = knee_rule(m, self, leg, 0.0);
        }
        set_arms(m, self);
        let st = self.stance;
        self.on_toe = false;
        self.stance_along = 0.0;
        self.trail = None;
        self.land_dorsi = 0.0;
        self.land_ankle = f64::INFINITY;
        (self.stance_extension, self.trail_extension) = (0.0, 0.0);
        let ankle = match m.foot {
            Some(f) => start_stance_foot(m, self, &f),
            None => self.stance_toe,
        };
        self.hip = ankle - m.body.leg(self.angles.hip[st], self.angles.knee[st]);
        if let Some(f) = m.foot {
            let sw = self.swing();
            self.pitch[sw] = f.swing_pitch(self.angles.hip[sw] - self.angles.knee[sw]);
        }
        self.depth = legs_depth(m, self);
        if self.depth > 0.0 {
            lift_start_swing_leg(m, self);
        }
        self.angles.ankle = self.ankle_angles(m);
        self.knee_vel = [0.0; 2];
        self.hip_speed = 0.0;
        self.swing_time = 0.0;
        // The walk starts at mid-stance, past the loading response.
        self.stance_time = m.foot.map_or(0.0, |f| f.load_time);
        self.events = StepEvents::default();
        self.body_fault = false;
    }

    /// Current time, s.
    pub fn t(&self, m: &WalkerModel) -> f64 {
        self.net.t(&m.net)
    }

    /// Swing foot (0 = left, 1 = right).
    pub fn swing(&self) -> usize {
        1 - self.stance
    }

    /// Every point of the body now.
    pub fn pose(&self, m: &WalkerModel) -> Pose {
        let mut p = Pose::from_angles(&m.body, self.hip, &self.angles);
        if let Some(f) = m.foot {
            for leg in 0..2 {
                let fp = f.points(p.ankle[leg], self.pitch[leg]);
                (p.heel[leg], p.toe[leg]) = (fp.heel, fp.toe);
            }
        }
        p
    }

    /// The point of the stance foot that carries the body, from the pose: the heel, the toe,
    /// or the point of the sole `stance_along` from the heel (the toe for point feet). It is
    /// `stance_toe` to round-off: it never slides.
    pub fn carrying_point(&self, m: &WalkerModel) -> Vec2 {
        let (p, st) = (self.pose(m), self.stance);
        match m.foot {
            Some(f) => p.heel[st] + (p.toe[st] - p.heel[st]) * (self.stance_along / f.length),
            None => p.toe[st],
        }
    }

    /// Ankle dorsiflexion (+) of each foot, rad (0 for point feet): the sole's pitch less the
    /// neutral pitch (the sole perpendicular to the shank).
    pub fn ankle_angles(&self, m: &WalkerModel) -> [f64; 2] {
        match m.foot {
            Some(_) => [0, 1].map(|leg| crate::foot::dorsiflexion(Roll::Flat(self.pitch[leg]), self.angles.hip[leg] - self.angles.knee[leg])),
            None => [0.0; 2],
        }
    }

    /// How deep any point of either leg (knee, toe, shank) is in its ground now, m (≤ 0 when
    /// clear).
    pub fn depth(&self) -> f64 {
        self.depth
    }

    /// Whether the walk has failed numerically.
    pub fn faulted(&self) -> bool {
        self.body_fault || self.net.fault.is_some()
    }
}

/// Hip offsets: a fraction of the recent maximum of each hip PG's θ_out.
fn update_offsets(m: &WalkerModel, s: &mut WalkerState) {
    for leg in 0..2 {
        s.offset_max[leg].push(s.net.theta_out(leg));
        s.offset[leg] = m.gait.hip_offset * s.offset_max[leg].max().max(0.0);
    }
}

/// The hip range is a joint limit: a hip joint driven past it stops there, and the PG feels
/// the stopped angle through its feedback like any other constraint.
fn enforce_hip_limits(m: &WalkerModel, s: &mut WalkerState) {
    let (lo, hi) = m.body.hip_range;
    for leg in 0..2 {
        let phi = hip_angle(s, leg);
        if phi < lo || phi > hi {
            impose_hip(s, leg, phi.clamp(lo, hi));
        }
    }
}

/// The hip angle the PG drives: its joint angle plus the offset (within the hip range once
/// [`enforce_hip_limits`] has run).
fn hip_angle(s: &WalkerState, leg: usize) -> f64 {
    s.net.pg(leg)[THETA] + s.offset[leg]
}

/// The knee rule: flexion target `k_f·(ω_hip + a_f) + extra`, clamped to the knee range.
fn knee_rule(m: &WalkerModel, s: &WalkerState, leg: usize, extra: f64) -> f64 {
    (m.gait.k_f * (s.net.pg(leg)[OMEGA] + m.gait.a_f) + extra).clamp(m.gait.knee_min.min(m.body.knee_max), m.body.knee_max)
}

/// A hip angle the ground, a joint limit or a rule imposes becomes the hip joint's angle in
/// its PG, which feels it through its feedback like any other constraint (paper §2-3).
fn impose_hip(s: &mut WalkerState, leg: usize, phi: f64) {
    s.net.y[leg][THETA] = phi - s.offset[leg];
}

/// Arms: shoulders follow their PGs' joint angles within the arm bounds, elbows the elbow
/// rule with the hands below the neck (`arms.rs`).
fn set_arms(m: &WalkerModel, s: &mut WalkerState) {
    for side in 0..2 {
        (s.angles.shoulder[side], s.angles.elbow[side]) = crate::arms::arm(&m.body, &m.gait, s.net.pg(LS + side)[THETA]);
    }
    s.angles.trunk = m.gait.trunk_lean;
}

/// Steps from the swing leg's start pose to the stance leg's, for a start in the ground.
const START_TRIES: usize = 24;

/// How far a leg may be in the ground before the body is stopped, m.
const DEPTH_TOLERANCE: f64 = 0.001;

/// How deep any point of either leg (knee, toe, shank; with feet also heel and toe at the
/// soles' `pitch`) is in its ground, m (≤ 0 when clear).
fn legs_depth(m: &WalkerModel, s: &mut WalkerState) -> f64 {
    let mut depth = f64::NEG_INFINITY;
    for leg in 0..2 {
        let (c, pitch) = (m.terrain.course(leg), s.pitch[leg]);
        let (knee, toe) = leg_points(s, leg, s.angles.hip[leg], s.angles.knee[leg]).knee_toe(&m.body, s.hip);
        depth = depth.max(c.height(toe.x) - toe.y).max(c.height(knee.x) - knee.y).max(c.depth_under_segment(knee, toe));
        if let Some(f) = m.foot {
            let fp = f.points(toe, pitch);
            depth = depth.max(c.height(fp.heel.x) - fp.heel.y).max(c.height(fp.toe.x) - fp.toe.y);
        }
    }
    depth
}

/// Leg `leg` at hip angle `phi` and knee flexion `kappa`: the directions kept from the last
/// look at it when it is still at those angles (the phases of a step look at each leg at the
/// same angles several times, and the next step begins with the legs where this one left
/// them), computed and kept otherwise.
fn leg_points(s: &mut WalkerState, leg: usize, phi: f64, kappa: f64) -> Leg {
    if !s.legs[leg].is_at(phi, kappa) {
        s.legs[leg] = Leg::at(phi, kappa);
    }
    s.legs[leg]
}

/// The network run freely for `gait.preroll` seconds, then on to the next mid-stance of the
/// first stance leg (its hip angle crossing zero going back), at most one more second.
fn preroll(m: &WalkerModel, s: &mut WalkerState) {
    let dt = m.net.dt;
    let pre = (m.gait.preroll / dt).round() as u64;
    let extra = (1.0 / dt).round() as u64;
    let st = s.stance;
    let mut prev_phi = f64::INFINITY;
    for i in 0..pre + extra {
        crate::integrator::free_step(&m.net, &mut s.net);
        update_offsets(m, s);
        let phi = hip_angle(s, st);
        if i >= pre && prev_phi > 0.0 && phi <= 0.0 {
            break;
        }
        prev_phi = phi;
    }
}

/// A swing leg that starts in the ground (extreme parameters put it far back) is moved
/// toward the stance leg — whose toe is on the ground — until it is clear, and its PG feels
/// the moved angle.
fn lift_start_swing_leg(m: &WalkerModel, s: &mut WalkerState) {
    let (st, sw) = (s.stance, s.swing());
    let (phi0, k0) = (s.angles.hip[sw], s.angles.knee[sw]);
    let (phi1, k1) = (s.angles.hip[st], s.angles.knee[st]);
    for i in 1..=START_TRIES {
        let u = i as f64 / START_TRIES as f64;
        s.angles.hip[sw] = phi0 + u * (phi1 - phi0);
        s.angles.knee[sw] = k0 + u * (k1 - k0);
        set_swing_pitch(m, s);
        s.depth = legs_depth(m, s);
        if s.depth <= 0.0 {
            break;
        }
    }
    impose_hip(s, sw, s.angles.hip[sw]);
}

/// The terrain-adaptive controller: its targets for the ground ahead, and the PG parameters
/// moved a fraction `a` of the way toward them.
fn follow_auto(m: &WalkerModel, s: &mut WalkerState, p: &AutoParams, a: f64) {
    s.auto = auto::targets(&m.terrain, s.stance_toe, p);
    if p.speed.is_some() {
        let (lo, hi) = Param::C.range();
        s.auto.target[0] = (s.auto.target[0] * s.speed.factor).clamp(lo, hi);
    }
    let cur = |pg: usize| s.net.params[pg];
    let now = Setting { c: [0, 1, 2, 3].map(|pg| cur(pg).pg.c), hip_k: [LH, RH].map(|pg| cur(pg).joint.k), hip_b: [LH, RH].map(|pg| cur(pg).joint.b) };
    let next = auto::toward(&s.auto, &now, a);
    for pg in 0..4 {
        s.net.write_param(pg, Param::C, next.c[pg]);
        if pg == LH || pg == RH {
            s.net.write_param(pg, Param::K, next.hip_k[pg - LH]);
            s.net.write_param(pg, Param::Damping, next.hip_b[pg - LH]);
        }
    }
}

/// The online speed controller (with a speed target under `auto`): at a touchdown, its next
/// factor on the `c` targets from the hip's travel.
fn follow_speed(m: &WalkerModel, s: &mut WalkerState) {
    if let (Control::Auto(AutoParams { speed: Some(p), .. }), Some(td)) = (m.control, s.events.touchdown) {
        s.speed = speed_control::on_touchdown(&p, &s.speed, td.t, s.hip.x);
    }
}

/// The body at the end of the last step, before this one moves it (kept by
/// [`step_begin`] for [`step_end`]).
pub(crate) struct Before {
    /// Where the swing toe was (for the face-crossing test), m.
    toe: Vec2,
    hip: Vec2,
    angles: Angles,
    pitch: [f64; 2],
    depth: f64,
}

/// Advances the walker by one time step. Never allocates, never fails: a non-finite state
/// sets `body_fault` (or the network's fault) and further calls do nothing.
///
/// The phases, in order: the automatic controller; the PG network; the hip offsets and the
/// hip range; the knees (with the stance knee's yield when stepping down); the stance leg
/// (toe pinned, no backward travel, the wait on stairs up); the swing leg (stairs, knee
/// reflex, touchdown); the last-resort ground stop; the arms; the finiteness check.
pub fn step(m: &WalkerModel, s: &mut WalkerState) {
    if let Some(before) = step_begin(m, s) {
        crate::integrator::step(&m.net, &mut s.net);
        step_end(m, s, &before);
    }
}

/// The phases of [`step`] before the PG network: the automatic controller, and the body as
/// it is now. `None` when faulted (nothing to do). The batch ([`crate::batch`]) calls this,
/// the network step of many walkers at once, then [`step_end`], so that each of its walkers
/// runs exactly the code of [`step`].
pub(crate) fn step_begin(m: &WalkerModel, s: &mut WalkerState) -> Option<Before> {
    if s.faulted() {
        return None;
    }
    s.events = StepEvents::default();
    if let Control::Auto(p) = m.control {
        follow_auto(m, s, &p, auto::rate(&p, m.net.dt));
    }
    let sw = s.swing();
    let toe = s.hip + leg_points(s, sw, s.angles.hip[sw], s.angles.knee[sw]).vector(&m.body);
    Some(Before { toe, hip: s.hip, angles: s.angles, pitch: s.pitch, depth: s.depth })
}

/// The phases of [`step`] after the PG network (see [`step_begin`]).
pub(crate) fn step_end(m: &WalkerModel, s: &mut WalkerState, before: &Before) {
    if s.net.fault.is_some() {
        return;
    }
    let sw = s.swing();
    s.swing_time += m.net.dt;
    s.stance_time += m.net.dt;
    update_offsets(m, s);
    enforce_hip_limits(m, s);
    let lower = knee_phase::step_down_yield(m, s, before.toe) + knee_phase::bounce_yield(m, s);
    knee_phase::drive_knees(m, s, lower);
    let up = step_up_ahead(m.terrain.course(sw), s.stance_toe);
    s.step_up = up.is_some();
    place_stance_leg(m, s, up.as_ref());
    if !trail_swing_leg(m, s) {
        let phi_sw = drive_swing_leg(m, s, up.as_ref());
        let horizon = up.map_or(f64::INFINITY, |u| u.x + 1e-9);
        if let Some(toe) = settle_swing_leg(m, s, phi_sw, before.toe, horizon) {
            touch_down(m, s, toe);
        }
        if s.trail.is_none() {
            set_swing_pitch(m, s);
        }
    }
    follow_speed(m, s);
    stop_at_ground(m, s, before);
    set_arms(m, s);
    s.angles.ankle = s.ankle_angles(m);
    track_hip_speed(m, s, before.hip);
    let finite = s.hip.x.is_finite() && s.hip.y.is_finite() && s.angles.knee.iter().chain(&s.angles.hip).all(|a| a.is_finite());
    if !finite {
        s.body_fault = true;
    }
}

/// Time constant of the low-passed hip speed ([`WalkerState::hip_speed`]), s: about two steps.
pub const HIP_SPEED_TAU: f64 = 1.0;

/// The low-passed hip speed after this step (the hip was at `prev` a step before).
fn track_hip_speed(m: &WalkerModel, s: &mut WalkerState, prev: Vec2) {
    let dt = m.net.dt;
    let v = (s.hip.x - prev.x) / dt;
    s.hip_speed += (v - s.hip_speed) * (dt / HIP_SPEED_TAU).min(1.0);
}

/// Last resort: a body that was clear of the ground and would now go into it (beyond a
/// millimetre) stops where it was this step — the legs keep their angles, fed back to the
/// hip PGs, and the rhythm goes on against them. A stall is reported; a leg drawn through a
/// step is not allowed.
fn stop_at_ground(m: &WalkerModel, s: &mut WalkerState, before: &Before) {
    s.depth = legs_depth(m, s);
    if s.events.touchdown.is_none() && s.depth > DEPTH_TOLERANCE && before.depth <= DEPTH_TOLERANCE {
        s.hip = before.hip;
        s.angles = before.angles;
        s.pitch = before.pitch;
        s.knee_vel = [0.0; 2];
        for leg in 0..2 {
            impose_hip(s, leg, s.angles.hip[leg]);
        }
        s.events.held = true;
        s.depth = before.depth;
    }
}
