//! The 3D humanoid skeleton the 2D walk is mapped onto, shared by the BVH and glTF writers.
//!
//! Axes: Y up, the character faces +Z, its left is +X (glTF's convention: right-handed,
//! "+Z forward, −X right"); units are metres times [`SkeletonOptions::scale`]. The motion is
//! sagittal: the simulation's x becomes Z, its y becomes Y, and every joint keeps a constant
//! X (±[`HIP_HALF_WIDTH`] for the legs, ±[`SHOULDER_HALF_WIDTH`] for the arms, 0 otherwise).
//!
//! Rest pose: a standing T-pose — legs straight down, torso, neck and head straight up, arms
//! straight out to the sides (left arm along +X), feet pointing forward (+Z) — with every
//! joint's rest rotation the identity, so a joint's rest offset is also its direction in the
//! world. The root is `Root`, at ground level: in the rest pose at the origin with `Hips`
//! (the pelvis, the simulation's hip point) a leg length above it. In a pose, `Root` is the
//! hip's ground projection (x of the hip, height of the ground there) facing +Z, and carries
//! the forward travel (root motion); `Hips` moves relative to it (the bob and the lean-free
//! height above the ground).

use crate::clip::Frame;
use crate::foot_shape::FootShape;
use crate::quat::Quat;
use cpgwalk::body::BodyParams;
use std::f64::consts::FRAC_PI_2;

/// Half the distance between the hip joints, m (before scaling).
pub const HIP_HALF_WIDTH: f64 = 0.09;
/// Half the distance between the shoulder joints, m (before scaling).
pub const SHOULDER_HALF_WIDTH: f64 = 0.18;
/// Length of the display-only foot stub ahead of the toe (the `LeftFoot` end site), m.
pub const FOOT_STUB: f64 = 0.10;
/// Length of the display-only toe stub ahead of the toe point (the `LeftToeBase` end site,
/// with feet), m.
pub const TOE_STUB: f64 = 0.05;
/// Length of the display-only hand stub (the `LeftHand` end site), m.
pub const HAND_STUB: f64 = 0.08;

/// Joint indices, parents before children (the depth-first order of the BVH hierarchy).
pub mod joint {
    /// The ground-level root: the hip's ground projection, carrying the forward travel.
    pub const ROOT: usize = 0;
    /// The pelvis (the simulation's hip point).
    pub const HIPS: usize = 1;
    /// Left hip joint.
    pub const LEFT_UP_LEG: usize = 2;
    /// Left knee.
    pub const LEFT_LEG: usize = 3;
    /// Left foot: the shank's end — the toe with point feet, the ankle with feet.
    pub const LEFT_FOOT: usize = 4;
    /// Right hip joint.
    pub const RIGHT_UP_LEG: usize = 5;
    /// Right knee.
    pub const RIGHT_LEG: usize = 6;
    /// Right toe.
    pub const RIGHT_FOOT: usize = 7;
    /// Mid-torso.
    pub const SPINE: usize = 8;
    /// Top of the torso, at shoulder height.
    pub const NECK: usize = 9;
    /// Head centre.
    pub const HEAD: usize = 10;
    /// Left shoulder.
    pub const LEFT_ARM: usize = 11;
    /// Left elbow.
    pub const LEFT_FORE_ARM: usize = 12;
    /// Left hand (wrist).
    pub const LEFT_HAND: usize = 13;
    /// Right shoulder.
    pub const RIGHT_ARM: usize = 14;
    /// Right elbow.
    pub const RIGHT_FORE_ARM: usize = 15;
    /// Right hand.
    pub const RIGHT_HAND: usize = 16;
    /// Number of joints with point feet.
    pub const COUNT: usize = 17;
    /// Left toe base (the toe point, where the foot rolls off), child of `LeftFoot`; only with
    /// feet. Appended after the point-foot joints so their indices never change.
    pub const LEFT_TOE_BASE: usize = 17;
    /// Right toe base; only with feet.
    pub const RIGHT_TOE_BASE: usize = 18;
    /// Number of joints with feet.
    pub const COUNT_WITH_FEET: usize = 19;
    /// Names of the toe bases, left then right.
    pub const TOE_NAMES: [&str; 2] = ["LeftToeBase", "RightToeBase"];
    /// Bone names, in index order.
    pub const NAMES: [&str; COUNT] = [
        "Root",
        "Hips",
        "LeftUpLeg",
        "LeftLeg",
        "LeftFoot",
        "RightUpLeg",
        "RightLeg",
        "RightFoot",
        "Spine",
        "Neck",
        "Head",
        "LeftArm",
        "LeftForeArm",
        "LeftHand",
        "RightArm",
        "RightForeArm",
        "RightHand",
    ];
}

/// How the walk is mapped onto the skeleton.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SkeletonOptions {
    /// Length unit factor: 1 for metres (default), 100 for centimetres.
    pub scale: f64,
    /// Remove the forward travel from the `Root` bone (it stays at Z = 0; its height, the
    /// ground's, and the hips' bob stay), for game engines that move the character
    /// themselves. Default false (the root motion is in the clip).
    pub in_place: bool,
}

impl Default for SkeletonOptions {
    fn default() -> Self {
        SkeletonOptions { scale: 1.0, in_place: false }
    }
}

/// One joint of the hierarchy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joint {
    /// Conventional humanoid bone name (`Hips`, `LeftUpLeg`, …).
    pub name: &'static str,
    /// Parent joint index; `None` for the root.
    pub parent: Option<usize>,
    /// Rest position relative to the parent joint (scaled).
    pub offset: [f64; 3],
    /// For a leaf: where its bone ends, relative to the joint (scaled; BVH's `End Site`).
    pub end: Option<[f64; 3]>,
}

/// The skeleton: joints in [`joint`] order.
#[derive(Clone, Debug, PartialEq)]
pub struct Skeleton {
    /// The joints, parents before children.
    pub joints: Vec<Joint>,
    /// The options it was built with.
    pub options: SkeletonOptions,
    /// The feet's shape with feet (then `LeftFoot` is the ankle and `LeftToeBase` the toe);
    /// `None` with point feet.
    pub foot: Option<FootShape>,
}

/// A posed skeleton: the positions of `Root` and `Hips` and every joint's rotation relative
/// to its parent.
#[derive(Clone, Debug, PartialEq)]
pub struct SkeletonPose {
    /// Position of the root joint (`Root`) in the world (scaled).
    pub root: [f64; 3],
    /// Position of `Hips` relative to `Root` (scaled); it replaces the rest offset.
    pub hips: [f64; 3],
    /// Local rotation of each joint (relative to its parent's frame), in [`joint`] order.
    pub local: Vec<Quat>,
}

impl Skeleton {
    /// The skeleton for a walker body: segment lengths from `body`, widths from the
    /// constants of this module, all times `options.scale`.
    pub fn new(body: &BodyParams, options: SkeletonOptions) -> Skeleton {
        use joint::*;
        let s = options.scale;
        let v = |x: f64, y: f64, z: f64| [x * s, y * s, z * s];
        let mut joints = [Joint { name: "", parent: None, offset: [0.0; 3], end: None }; COUNT];
        let mut set = |i: usize, parent: Option<usize>, offset, end| joints[i] = Joint { name: NAMES[i], parent, offset, end };
        set(ROOT, None, v(0.0, 0.0, 0.0), None);
        set(HIPS, Some(ROOT), v(0.0, body.thigh + body.shank, 0.0), None);
        set(SPINE, Some(HIPS), v(0.0, body.torso / 2.0, 0.0), None);
        set(NECK, Some(SPINE), v(0.0, body.torso / 2.0, 0.0), None);
        set(HEAD, Some(NECK), v(0.0, body.neck, 0.0), Some(v(0.0, body.head_radius, 0.0)));
        for (up, arm, x) in [(LEFT_UP_LEG, LEFT_ARM, 1.0), (RIGHT_UP_LEG, RIGHT_ARM, -1.0)] {
            set(up, Some(HIPS), v(x * HIP_HALF_WIDTH, 0.0, 0.0), None);
            set(up + 1, Some(up), v(0.0, -body.thigh, 0.0), None);
            set(up + 2, Some(up + 1), v(0.0, -body.shank, 0.0), Some(v(0.0, 0.0, FOOT_STUB)));
            set(arm, Some(SPINE), v(x * SHOULDER_HALF_WIDTH, body.torso / 2.0, 0.0), None);
            set(arm + 1, Some(arm), v(x * body.upper_arm, 0.0, 0.0), None);
            set(arm + 2, Some(arm + 1), v(x * body.forearm, 0.0, 0.0), Some(v(x * HAND_STUB, 0.0, 0.0)));
        }
        Skeleton { joints: joints.to_vec(), options, foot: None }
    }

    /// The same skeleton with feet of `shape` (`None`: point feet, unchanged): `LeftFoot` at the
    /// ankle (the shank `shape.shank` long), `LeftToeBase` at the toe point, ending in a
    /// [`TOE_STUB`] along the sole.
    pub fn with_foot(mut self, shape: Option<FootShape>) -> Skeleton {
        use joint::*;
        let Some(f) = shape else { return self };
        let s = self.options.scale;
        self.joints.truncate(COUNT);
        for (foot, name) in [LEFT_FOOT, RIGHT_FOOT].into_iter().zip(TOE_NAMES) {
            self.joints[foot].offset = [0.0, -f.shank * s, 0.0];
            self.joints[foot].end = None;
            self.joints.push(Joint { name, parent: Some(foot), offset: [0.0, f.toe[1] * s, f.toe[0] * s], end: Some([0.0, 0.0, TOE_STUB * s]) });
        }
        self.foot = Some(f);
        self
    }

    /// Rest positions of every joint in the world (`Root` at the origin, standing on it).
    pub fn rest_positions(&self) -> Vec<[f64; 3]> {
        let mut p: Vec<[f64; 3]> = Vec::with_capacity(self.joints.len());
        for j in &self.joints {
            let base = j.parent.map(|q| p[q]).unwrap_or([0.0; 3]);
            p.push([base[0] + j.offset[0], base[1] + j.offset[1], base[2] + j.offset[2]]);
        }
        p
    }

    /// The pose of one frame. World rotations: legs turn about X by minus the sagittal angle
    /// (so positive = forward, towards +Z); arms first turn down from the T-pose (about Z),
    /// then swing about X; the feet stay level with point feet and with feet turn with the
    /// shank and the ankle angle (the toe base rigidly with the foot); the hips, torso, neck and
    /// head lean by the trunk angle (about X, + = forward; the legs' and arms' world rotations
    /// are their own).
    pub fn pose(&self, f: &Frame) -> SkeletonPose {
        use joint::*;
        let a = &f.angles;
        let mut world = vec![Quat::IDENTITY; self.joints.len()];
        if a.trunk != 0.0 {
            for j in [HIPS, SPINE, NECK, HEAD] {
                world[j] = Quat::x(a.trunk);
            }
        }
        for s in 0..2 {
            let (up, arm) = if s == 0 { (LEFT_UP_LEG, LEFT_ARM) } else { (RIGHT_UP_LEG, RIGHT_ARM) };
            let down = Quat::z(if s == 0 { -FRAC_PI_2 } else { FRAC_PI_2 });
            world[up] = Quat::x(-a.hip[s]);
            world[up + 1] = Quat::x(-(a.hip[s] - a.knee[s]));
            if self.foot.is_some() {
                world[up + 2] = Quat::x(-(a.hip[s] - a.knee[s] + a.ankle[s]));
                world[LEFT_TOE_BASE + s] = world[up + 2];
            }
            world[arm] = Quat::x(-a.shoulder[s]) * down;
            world[arm + 1] = Quat::x(-(a.shoulder[s] + a.elbow[s])) * down;
            world[arm + 2] = world[arm + 1];
        }
        let local = self.joints.iter().enumerate().map(|(i, j)| match j.parent {
            Some(p) => world[p].inverse() * world[i],
            None => world[i],
        });
        let sc = self.options.scale;
        let z = if self.options.in_place { 0.0 } else { f.hip[0] * sc };
        SkeletonPose { root: [0.0, f.ground * sc, z], hips: [0.0, (f.hip[1] - f.ground) * sc, 0.0], local: local.collect() }
    }

    /// World positions of every joint in a pose (forward kinematics).
    pub fn world_positions(&self, pose: &SkeletonPose) -> Vec<[f64; 3]> {
        let mut rot: Vec<Quat> = Vec::with_capacity(self.joints.len());
        let mut pos: Vec<[f64; 3]> = Vec::with_capacity(self.joints.len());
        for (i, j) in self.joints.iter().enumerate() {
            let (r, p) = match j.parent {
                None => (pose.local[i], pose.root),
                Some(q) => {
                    let o = rot[q].rotate(if i == joint::HIPS { pose.hips } else { j.offset });
                    (rot[q] * pose.local[i], [pos[q][0] + o[0], pos[q][1] + o[1], pos[q][2] + o[2]])
                }
            };
            rot.push(r);
            pos.push(p);
        }
        pos
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cpgwalk::body::{Angles, Pose};
    use cpgwalk::vec2::Vec2;

    #[test]
    fn forward_kinematics_matches_the_2d_body() {
        for trunk in [0.0, 0.25, -0.1] {
            forward_kinematics_with_trunk(trunk);
        }
    }

    fn forward_kinematics_with_trunk(trunk: f64) {
        let body = BodyParams::default();
        let angles = Angles { hip: [0.4, -0.3], knee: [0.2, 0.9], shoulder: [-0.35, 0.3], elbow: [0.5, 0.1], trunk, ..Angles::default() };
        let hip = Vec2::new(2.5, 0.87);
        let p2 = Pose::from_angles(&body, hip, &angles);
        for scale in [1.0, 100.0] {
            let sk = Skeleton::new(&body, SkeletonOptions { scale, in_place: false });
            let w = sk.world_positions(&sk.pose(&Frame { t: 0.0, hip: [hip.x, hip.y], ground: 0.3, angles }));
            let check = |j: usize, x: f64, q: Vec2| {
                let want = [x * scale, q.y * scale, q.x * scale];
                let err = (0..3).map(|k| (w[j][k] - want[k]).abs()).fold(0.0, f64::max);
                assert!(err < 1e-9 * scale, "{} {:?} {:?}", sk.joints[j].name, w[j], want);
            };
            use joint::*;
            check(HIPS, 0.0, p2.hip);
            check(ROOT, 0.0, Vec2::new(hip.x, 0.3));
            check(NECK, 0.0, p2.neck);
            check(HEAD, 0.0, p2.head);
            for (s, x, xs) in [(0, HIP_HALF_WIDTH, SHOULDER_HALF_WIDTH), (1, -HIP_HALF_WIDTH, -SHOULDER_HALF_WIDTH)] {
                let (up, arm) = if s == 0 { (LEFT_UP_LEG, LEFT_ARM) } else { (RIGHT_UP_LEG, RIGHT_ARM) };
                check(up + 1, x, p2.knee[s]);
                check(up + 2, x, p2.toe[s]);
                check(arm, xs, p2.neck);
                check(arm + 1, xs, p2.elbow[s]);
                check(arm + 2, xs, p2.hand[s]);
            }
        }
    }

    /// With feet: `LeftFoot` at the ankle, `LeftToeBase` at the toe, and the heel carried by
    /// the foot bone's rotation, all where the 2D foot puts them.
    #[test]
    fn forward_kinematics_with_feet_puts_ankle_toe_and_heel_on_the_2d_foot() {
        use joint::*;
        let body = BodyParams::default();
        let shape = FootShape { shank: 0.42, heel: [-0.05, -0.06], toe: [0.15, -0.06] };
        let angles = Angles { hip: [0.4, -0.3], knee: [0.2, 0.9], ankle: [0.25, -0.35], ..Angles::default() };
        let hip = Vec2::new(2.5, 0.87);
        for scale in [1.0, 100.0] {
            let sk = Skeleton::new(&body, SkeletonOptions { scale, in_place: false }).with_foot(Some(shape));
            assert_eq!(sk.joints.len(), COUNT_WITH_FEET);
            assert_eq!(sk.joints[LEFT_TOE_BASE].name, "LeftToeBase");
            let pose = sk.pose(&Frame { t: 0.0, hip: [hip.x, hip.y], ground: 0.0, angles });
            let w = sk.world_positions(&pose);
            // World rotation of a joint: its chain of local rotations.
            let rot = |mut j: usize| {
                let mut q = pose.local[j];
                while let Some(p) = sk.joints[j].parent {
                    q = pose.local[p] * q;
                    j = p;
                }
                q
            };
            for (s, x) in [(0, HIP_HALF_WIDTH), (1, -HIP_HALF_WIDTH)] {
                let knee = hip + Vec2::down_at(angles.hip[s]) * body.thigh;
                let down = Vec2::down_at(angles.hip[s] - angles.knee[s]);
                let ankle = knee + down * shape.shank;
                let (heel, toe) = shape.points(ankle, down, angles.ankle[s]);
                let foot = [LEFT_FOOT, RIGHT_FOOT][s];
                let r = sk.joints[LEFT_TOE_BASE + s].offset;
                let h = rot(foot).rotate([0.0, shape.heel[1] * scale, shape.heel[0] * scale]);
                let heel3 = [w[foot][0] + h[0], w[foot][1] + h[1], w[foot][2] + h[2]];
                assert_eq!(r, [0.0, shape.toe[1] * scale, shape.toe[0] * scale]);
                for (got, want, what) in [(w[foot], ankle, "ankle"), (w[LEFT_TOE_BASE + s], toe, "toe"), (heel3, heel, "heel")] {
                    let want = [x * scale, want.y * scale, want.x * scale];
                    let err = (0..3).map(|k| (got[k] - want[k]).abs()).fold(0.0, f64::max);
                    assert!(err < 1e-9 * scale, "{what} {s}: {got:?} {want:?}");
                }
            }
        }
        // Point feet: the skeleton is today's.
        let sk = Skeleton::new(&body, SkeletonOptions::default());
        assert_eq!(sk.clone().with_foot(None), sk);
    }

    /// A walker whose style leans the trunk (and blends it in, scheduled): the exported
    /// skeleton's Spine, Neck and Head follow the trajectory's hip → neck → head points.
    #[test]
    fn a_leaning_walk_exports_with_the_spine_on_the_torso() {
        let text = "duration = 3.0\ndt = 0.001\nsample_rate = 100\n[walker]\nstyle = \"tired\"\n[[schedule]]\nat = 1.0\nstyle = \"proud\"\nramp = 1.0\n";
        let (_, c) = cpgwalk::compile_scenario_toml(text).unwrap();
        let cpgwalk::Compiled::Walker(m) = c else { panic!("a walker") };
        let run = cpgwalk::walker_run::run_walker(&m, |_, _| {}).unwrap();
        let clip = crate::clip::Clip::every(&run.columns, &run.data, 0.01).unwrap();
        let sk = Skeleton::new(&m.body, SkeletonOptions { scale: 1.0, in_place: false });
        let col = |n: &str| run.column(n).unwrap();
        let (nx, ny, hx, hy, trunk) = (col("neck_x"), col("neck_y"), col("head_x"), col("head_y"), col("trunk"));
        assert!(trunk[0] > 0.1 && trunk[trunk.len() - 1] < 0.0, "tired leans forward, proud back: {} {}", trunk[0], trunk[trunk.len() - 1]);
        for (i, f) in clip.frames.iter().enumerate().step_by(7) {
            let w = sk.world_positions(&sk.pose(f));
            for (j, x, y) in [(joint::NECK, nx[i], ny[i]), (joint::HEAD, hx[i], hy[i])] {
                let err = (w[j][2] - x).abs().max((w[j][1] - y).abs());
                assert!(err < 1e-6, "frame {i}: {} at {:?}, trajectory ({x}, {y})", sk.joints[j].name, w[j]);
            }
        }
    }

    #[test]
    fn names_are_the_conventional_ones_and_parents_come_first() {
        let sk = Skeleton::new(&BodyParams::default(), SkeletonOptions::default());
        assert_eq!(sk.joints.len(), joint::COUNT);
        let names: Vec<_> = sk.joints.iter().map(|j| j.name).collect();
        assert_eq!(names[joint::LEFT_FOOT], "LeftFoot");
        assert_eq!(names[joint::RIGHT_FORE_ARM], "RightForeArm");
        assert_eq!(names, joint::NAMES);
        for (i, j) in sk.joints.iter().enumerate() {
            assert!(j.parent.map_or(i == 0, |p| p < i));
        }
        assert_eq!(sk.joints[joint::HIPS].parent, Some(joint::ROOT));
        // The rest pose stands on the ground: toes at the root's height.
        let rest = sk.rest_positions();
        assert!(rest[joint::LEFT_FOOT][1].abs() < 1e-12 && rest[joint::HIPS][1] > 0.5);
        // In place: no forward travel on the root; its height is the ground's.
        let sk = Skeleton::new(&BodyParams::default(), SkeletonOptions { scale: 1.0, in_place: true });
        let pose = sk.pose(&Frame { t: 0.0, hip: [3.0, 0.9], ground: 0.2, angles: Angles::default() });
        assert_eq!(pose.root, [0.0, 0.2, 0.0]);
        assert!((pose.hips[1] - 0.7).abs() < 1e-12);
    }
}
