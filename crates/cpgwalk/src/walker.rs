//! The walking character: the paper's 4-PG network driving a 2D kinematic biped.
//!
//! Each step: the PG network advances (hips and shoulders with their spring-damper joints);
//! the knees follow the knee rule through a stiff PD; the stance leg is solved with its toe
//! pinned; the swing leg follows its PG, with a knee reflex that keeps it out of the ground;
//! a valid touchdown swaps the legs.
//!
//! **No backward sliding.** The hip never moves backward. While the stance leg's PG would
//! flex it forward (after an early touchdown on a slope, stairs or uneven ground), the stance
//! hip angle is instead solved by inverse kinematics so that the hip holds its place, and that
//! ground-constrained angle is written back into the hip PG's joint state: the joint angle
//! fed back to the PG as `f` is the one the ground allows, so the terrain acts on the
//! oscillator (paper §2-3) and its rhythm yields instead of the body sliding back.

use crate::auto::{self, AutoParams, AutoState};
use crate::body::{Angles, BodyParams, Pose};
use crate::gait::{GaitParams, WindowMax};
use crate::model::Model;
use crate::oscillator::{OMEGA, THETA};
use crate::state::State;
use crate::terrain::Terrain;
use crate::stairs::{step_up_ahead, stop_over_lower_tread, swing_onto};
use crate::swing::{check_swing, lift_swing_leg, Swing, LANDING_TOLERANCE, STEP_DOWN_MIN};
use crate::vec2::Vec2;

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
    /// Gait rules.
    pub gait: GaitParams,
    /// Ground under each foot.
    pub terrain: Terrain,
    /// Manual or automatic parameter control.
    pub control: Control,
    /// Foot that starts as the stance foot (0 = left, 1 = right).
    pub first_stance: usize,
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
    /// Where the stance toe is pinned, m.
    pub stance_toe: Vec2,
    /// Hip position, m.
    pub hip: Vec2,
    /// Joint angles.
    pub angles: Angles,
    /// Knee flexion velocities, rad/s.
    pub knee_vel: [f64; 2],
    /// Time since the last touchdown, s.
    pub swing_time: f64,
    /// Events of the last step.
    pub events: StepEvents,
    /// Whether the body became non-finite (the network's own fault is in `net.fault`).
    pub body_fault: bool,
    offset_max: [WindowMax; 2],
    /// Current hip offsets (left, right), rad.
    pub offset: [f64; 2],
    /// State of the terrain-adaptive controller.
    pub auto: AutoState,
    /// How deep the legs are in the ground after the last step, m (≤ 0 when clear).
    depth: f64,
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
            hip: Vec2::default(),
            angles: Angles::default(),
            knee_vel: [0.0; 2],
            swing_time: 0.0,
            events: StepEvents::default(),
            body_fault: false,
            offset_max: [WindowMax::new(m.gait.offset_window, dt), WindowMax::new(m.gait.offset_window, dt)],
            offset: [0.0; 2],
            auto: AutoState::default(),
            depth: 0.0,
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
        self.stance = m.first_stance;
        self.stance_toe = Vec2::new(0.0, m.terrain.course(self.stance).height(0.0));
        if let Control::Auto(p) = m.control {
            auto::init(m, self, &p);
        }
        let dt = m.net.dt;
        let pre = (m.gait.preroll / dt).round() as u64;
        let extra = (1.0 / dt).round() as u64;
        let st = self.stance;
        let mut prev_phi = f64::INFINITY;
        for i in 0..pre + extra {
            crate::integrator::free_step(&m.net, &mut self.net);
            update_offsets(m, self);
            let phi = hip_angle(self, st);
            if i >= pre && prev_phi > 0.0 && phi <= 0.0 {
                break;
            }
            prev_phi = phi;
        }
        self.angles = Angles::default();
        enforce_hip_limits(m, self);
        for leg in 0..2 {
            self.angles.hip[leg] = hip_angle(self, leg);
            self.angles.knee[leg] = knee_rule(m, self, leg, 0.0);
        }
        set_arms(m, self);
        self.hip = self.stance_toe - m.body.leg(self.angles.hip[st], self.angles.knee[st]);
        // A swing leg that starts in the ground (extreme parameters put it far back) is moved
        // toward the stance leg — whose toe is on the ground — until it is clear, and its PG
        // feels the moved angle.
        let sw = 1 - st;
        let (phi0, k0) = (self.angles.hip[sw], self.angles.knee[sw]);
        let (phi1, k1) = (self.angles.hip[st], self.angles.knee[st]);
        self.depth = legs_depth(m, self.hip, &self.angles);
        if self.depth > 0.0 {
            for i in 1..=START_TRIES {
                let u = i as f64 / START_TRIES as f64;
                self.angles.hip[sw] = phi0 + u * (phi1 - phi0);
                self.angles.knee[sw] = k0 + u * (k1 - k0);
                self.depth = legs_depth(m, self.hip, &self.angles);
                if self.depth <= 0.0 {
                    break;
                }
            }
            impose_hip(self, sw, self.angles.hip[sw]);
        }
        self.knee_vel = [0.0; 2];
        self.swing_time = 0.0;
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
        Pose::from_angles(&m.body, self.hip, &self.angles)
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
pub(crate) fn impose_hip(s: &mut WalkerState, leg: usize, phi: f64) {
    s.net.y[leg][THETA] = phi - s.offset[leg];
}

/// Arms: shoulders follow their PGs' joint angles, elbows a multiple of them.
fn set_arms(m: &WalkerModel, s: &mut WalkerState) {
    for side in 0..2 {
        let psi = s.net.pg(LS + side)[THETA];
        s.angles.shoulder[side] = psi;
        s.angles.elbow[side] = (m.gait.elbow_base + m.gait.elbow_gain * psi).clamp(0.0, m.body.elbow_max);
    }
}

/// Steps from the swing leg's start pose to the stance leg's, for a start in the ground.
const START_TRIES: usize = 24;

/// How far a leg may be in the ground before the body is stopped, m.
const DEPTH_TOLERANCE: f64 = 0.001;

/// How deep any point of either leg (knee, toe, shank) is in its ground, m (≤ 0 when clear).
fn legs_depth(m: &WalkerModel, hip: Vec2, a: &Angles) -> f64 {
    let mut depth = f64::NEG_INFINITY;
    for leg in 0..2 {
        let c = m.terrain.course(leg);
        let (knee, toe) = m.body.knee_toe(hip, a.hip[leg], a.knee[leg]);
        depth = depth.max(c.height(toe.x) - toe.y).max(c.height(knee.x) - knee.y).max(c.depth_under_segment(knee, toe));
    }
    depth
}

/// Advances the walker by one time step. Never allocates, never fails: a non-finite state
/// sets `body_fault` (or the network's fault) and further calls do nothing.
pub fn step(m: &WalkerModel, s: &mut WalkerState) {
    if s.faulted() {
        return;
    }
    let dt = m.net.dt;
    let (body, gait) = (&m.body, &m.gait);
    s.events = StepEvents::default();
    if let Control::Auto(p) = m.control {
        auto::update(m, s, &p);
    }
    // Where the swing toe was at the end of the last step (for the face-crossing test).
    let prev_toe = s.hip + body.leg(s.angles.hip[s.swing()], s.angles.knee[s.swing()]);
    let (prev_hip, prev_angles, prev_depth) = (s.hip, s.angles, s.depth);
    crate::integrator::step(&m.net, &mut s.net);
    if s.net.fault.is_some() {
        return;
    }
    s.swing_time += dt;
    let (st, sw) = (s.stance, s.swing());

    update_offsets(m, s);
    enforce_hip_limits(m, s);

    // Stepping down: when the swing foot is in front over ground lower than the stance foot
    // and still above it, the stance knee yields in proportion to the gap, lowering the body
    // until the foot can reach (the knee rule alone keeps the stance leg straight, and the
    // foot would hover over a lower step for ever).
    let lower = {
        let toe = prev_toe;
        let below = m.terrain.course(sw).height(toe.x);
        let front = toe.x > s.stance_toe.x && s.angles.hip[sw] > s.angles.hip[st] && s.swing_time >= gait.min_swing;
        if front && below < s.stance_toe.y - STEP_DOWN_MIN {
            gait.step_down_gain * (toe.y - below).max(0.0)
        } else {
            0.0
        }
    };
    // Knees: the knee rule through a stiff PD, clamped to the flexion range.
    for leg in 0..2 {
        let extra = if leg == st { lower } else { 0.0 };
        let target = knee_rule(m, s, leg, extra);
        let k = &mut s.angles.knee[leg];
        let v = &mut s.knee_vel[leg];
        *v += dt * (gait.knee_kp * (target - *k) - gait.knee_kd * *v);
        *k += dt * *v;
        if *k < 0.0 || *k > body.knee_max {
            *k = k.clamp(0.0, body.knee_max);
            *v = 0.0;
        }
    }

    // Stance leg: toe pinned; the hip may not move backward.
    let prev_phi = s.angles.hip[st];
    let phi_pg = hip_angle(s, st);
    let mut phi = phi_pg;
    let mut hip = s.stance_toe - body.leg(phi, s.angles.knee[st]);
    if hip.x < s.hip.x {
        s.events.held = true;
        let d = s.stance_toe.x - s.hip.x;
        let mut kappa = s.angles.knee[st];
        if body.chord(kappa) < d.abs() {
            // The flexed knee cannot reach back to the held hip: straighten it just enough.
            kappa = body.knee_for_chord(d.abs());
            s.angles.knee[st] = kappa;
            s.knee_vel[st] = 0.0;
        }
        // (The held angle may stray a fraction of a degree past the hip range: holding the body
        // wins over the range, or clamping would let the hip slide back.)
        phi = body.hip_angle_for(d, kappa, phi_pg).unwrap_or(prev_phi);
        hip = s.stance_toe - body.leg(phi, kappa);
        // The ground-constrained angle is the hip joint's angle: feed it back to the PG. Only
        // the angle is constrained; the joint keeps its own velocity (writing the constrained
        // rate, or zero, instead injects velocity jumps that tear the hips out of anti-phase:
        // measured, it turns a regular uphill gait into an irregular one).
        impose_hip(s, st, phi);
    }
    // Stairs up: the body waits over the stance foot (at most `stair_lean` ahead of it) until
    // the swing foot is up, so the hip stays high enough to put that foot on the next tread;
    // the held angle is fed back to the stance hip's PG.
    let course = m.terrain.course(sw);
    let up = step_up_ahead(course, s.stance_toe);
    let lean = gait.stair_lean;
    if hip.x > s.stance_toe.x + lean && up.is_some() {
        let kappa = s.angles.knee[st];
        if let Some(p) = body.hip_angle_for(s.stance_toe.x - (s.stance_toe.x + lean).max(s.hip.x), kappa, phi) {
            phi = p;
            hip = s.stance_toe - body.leg(phi, kappa);
            impose_hip(s, st, phi);
        }
    }
    s.angles.hip[st] = phi;
    s.hip = hip;

    // Swing leg: follows its PG; the knee reflex keeps it clear of the ground. On stairs
    // (`stairs.rs`) the toe lands on the next tread: going down the swing hip stops where the
    // toe reaches that tread's far end; going up the toe follows a path over the riser.
    let prev_sw_phi = s.angles.hip[sw];
    let mut phi_sw = hip_angle(s, sw);
    if let Some(phi) = stop_over_lower_tread(body, course, s.stance_toe, s.hip, phi_sw, s.angles.knee[sw]) {
        phi_sw = phi;
        impose_hip(s, sw, phi);
    }
    let horizon = up.map_or(f64::INFINITY, |u| u.x + 1e-9);
    if let Some(up) = up {
        if let Some((phi, kappa)) = swing_onto(body, course, &up, s.hip, phi_sw, s.angles.knee[sw]) {
            phi_sw = phi;
            s.angles.knee[sw] = kappa;
            s.knee_vel[sw] = 0.0;
            impose_hip(s, sw, phi);
        }
    }
    let Swing { clear, hit, touching, mut toe } = check_swing(body, course, s.hip, phi_sw, s.angles.knee[sw], prev_toe, 0.0, horizon);
    s.angles.hip[sw] = phi_sw;
    // A foot lands only in front: ahead of the stance toe, and with its leg swung past the
    // stance leg (otherwise a toe grazing rising ground early in the swing would shuffle).
    let in_front = |s: &WalkerState, toe: Vec2| toe.x >= s.stance_toe.x + gait.touchdown_ahead && s.angles.hip[sw] > s.angles.hip[st];
    let ahead = in_front(s, toe);
    let mut land = touching && !hit && ahead && s.swing_time >= gait.min_swing;
    if !clear && !land {
        s.events.reflex = true;
        // A riser contact: the PG-driven leg would run into a riser (what the reflex or a block
        // then does keeps it out; it is never drawn through).
        s.events.riser_contact = hit;
        let descending = toe.y < prev_toe.y;
        let lifted = lift_swing_leg(m, s, sw, phi_sw, prev_sw_phi, prev_toe, horizon);
        // A descending foot pressed into the ground ahead that no knee flexion can lift lands
        // (after half the minimum swing time): the ground decides. Only a foot that is really
        // on the ground lands (a blocked foot may be held in the air, against a riser).
        let held_toe = s.hip + body.leg(s.angles.hip[sw], s.angles.knee[sw]);
        let on_ground = (held_toe.y - course.height(held_toe.x)).abs() < LANDING_TOLERANCE;
        toe = held_toe;
        let held_ahead = in_front(s, held_toe);
        land = !lifted && !hit && held_ahead && descending && on_ground && s.swing_time >= 0.5 * gait.min_swing;
    }
    if land {
        // Touchdown: pin the toe on the ground where it landed; the legs swap.
        let at = Vec2::new(toe.x, course.height(toe.x));
        // The toe is within one step's travel of the ground: move the body by that sliver
        // so the new stance toe sits exactly on it (a landing toe below the ground is still
        // reported as this step's penetration).
        s.events.penetration = s.events.penetration.max(at.y - toe.y);
        s.hip = s.hip + (at - toe);
        s.events.touchdown = Some(Touchdown { t: s.t(m), foot: sw, at });
        s.stance = sw;
        s.stance_toe = at;
        s.swing_time = 0.0;
    }

    // Last resort: a body that was clear of the ground and would now go into it (beyond a
    // millimetre) stops where it was this step — the legs keep their angles, fed back to the
    // hip PGs, and the rhythm goes on against them. A stall is reported; a leg drawn through
    // a step is not allowed.
    s.depth = legs_depth(m, s.hip, &s.angles);
    if s.events.touchdown.is_none() && s.depth > DEPTH_TOLERANCE && prev_depth <= DEPTH_TOLERANCE {
        s.hip = prev_hip;
        s.angles = prev_angles;
        s.knee_vel = [0.0; 2];
        for leg in 0..2 {
            impose_hip(s, leg, s.angles.hip[leg]);
        }
        s.events.held = true;
        s.depth = prev_depth;
    }

    set_arms(m, s);

    let finite = s.hip.x.is_finite() && s.hip.y.is_finite() && s.angles.knee.iter().chain(&s.angles.hip).all(|a| a.is_finite());
    if !finite {
        s.body_fault = true;
    }
}

