//! The visible body of the glTF export: one box per bone, each bound rigidly (weight 1) to
//! its joint, in three groups — left side, right side, centre — for three colours.

use crate::skeleton::{joint::*, Skeleton};

/// Which colour group a box belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// Left limbs.
    Left = 0,
    /// Right limbs.
    Right = 1,
    /// Pelvis, torso, neck and head.
    Centre = 2,
}

/// Triangle geometry of one group, in the skeleton's rest pose (model space).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GroupMesh {
    /// Vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// Vertex normals (flat per face).
    pub normals: Vec<[f32; 3]>,
    /// The joint each vertex follows.
    pub joints: Vec<u8>,
    /// Triangles, counter-clockwise seen from outside.
    pub indices: Vec<u16>,
}

/// One box: on `joint`, from `a` to `b` (in the joint's frame, scaled), half-thickness `w`.
struct Bone {
    joint: usize,
    a: [f64; 3],
    b: [f64; 3],
    w: f64,
    group: Group,
}

fn bones(sk: &Skeleton) -> Vec<Bone> {
    let s = sk.options.scale;
    let j = &sk.joints;
    let end = |i: usize| j[i].end.unwrap_or([0.0; 3]);
    let mut out = vec![
        Bone { joint: HIPS, a: j[LEFT_UP_LEG].offset, b: j[RIGHT_UP_LEG].offset, w: 0.06 * s, group: Group::Centre },
        Bone { joint: HIPS, a: [0.0; 3], b: j[SPINE].offset, w: 0.10 * s, group: Group::Centre },
        Bone { joint: SPINE, a: [0.0; 3], b: j[NECK].offset, w: 0.12 * s, group: Group::Centre },
        Bone { joint: SPINE, a: j[LEFT_ARM].offset, b: j[RIGHT_ARM].offset, w: 0.05 * s, group: Group::Centre },
        Bone { joint: NECK, a: [0.0; 3], b: j[HEAD].offset, w: 0.035 * s, group: Group::Centre },
    ];
    let r = end(HEAD)[1];
    out.push(Bone { joint: HEAD, a: [0.0, -r, 0.0], b: [0.0, r, 0.0], w: 0.8 * r, group: Group::Centre });
    for (up, arm, group) in [(LEFT_UP_LEG, LEFT_ARM, Group::Left), (RIGHT_UP_LEG, RIGHT_ARM, Group::Right)] {
        out.push(Bone { joint: up, a: [0.0; 3], b: j[up + 1].offset, w: 0.06 * s, group });
        out.push(Bone { joint: up + 1, a: [0.0; 3], b: j[up + 2].offset, w: 0.05 * s, group });
        let f = 0.03 * s;
        match sk.foot {
            // With feet: the foot from the heel to the toe point on `LeftFoot`, the toes on
            // `LeftToeBase`, their lower faces on the sole.
            Some(shape) => {
                let toe = LEFT_TOE_BASE + (up - LEFT_UP_LEG) / (RIGHT_UP_LEG - LEFT_UP_LEG);
                let (h, t) = ([0.0, (shape.heel[1] * s) + f, shape.heel[0] * s], [0.0, shape.toe[1] * s + f, shape.toe[0] * s]);
                out.push(Bone { joint: up + 2, a: h, b: t, w: f, group });
                out.push(Bone { joint: toe, a: [0.0, f, 0.0], b: [0.0, f, end(toe)[2]], w: f, group });
            }
            // The foot's sole at the toe's height, so a toe on the ground shows no sinking foot.
            None => out.push(Bone { joint: up + 2, a: [0.0, f, -f], b: [0.0, f, end(up + 2)[2]], w: f, group }),
        }
        out.push(Bone { joint: arm, a: [0.0; 3], b: j[arm + 1].offset, w: 0.045 * s, group });
        out.push(Bone { joint: arm + 1, a: [0.0; 3], b: j[arm + 2].offset, w: 0.04 * s, group });
        out.push(Bone { joint: arm + 2, a: [0.0; 3], b: end(arm + 2), w: 0.035 * s, group });
    }
    out
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn scaled(a: [f64; 3], k: f64) -> [f64; 3] {
    [a[0] * k, a[1] * k, a[2] * k]
}
fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    scaled(a, 1.0 / n)
}

/// The three group meshes (left, right, centre) of the skeleton's rest pose with the root
/// joint at `root` (the bind pose of the skin).
pub fn body_meshes(sk: &Skeleton, root: [f64; 3]) -> [GroupMesh; 3] {
    let rest: Vec<[f64; 3]> = sk.rest_positions().iter().map(|p| [p[0] + root[0], p[1] + root[1], p[2] + root[2]]).collect();
    let mut groups: [GroupMesh; 3] = Default::default();
    for bone in bones(sk) {
        let g = &mut groups[bone.group as usize];
        let base = rest[bone.joint];
        let along = sub(bone.b, bone.a);
        let d = unit(along);
        let reference = if d[1].abs() > 0.9 { [0.0, 0.0, 1.0] } else { [0.0, 1.0, 0.0] };
        let u = unit(cross(reference, d));
        let v = cross(d, u);
        // Half-axes of the box; (d, u, v) is right-handed.
        let e = [scaled(along, 0.5), scaled(u, bone.w), scaled(v, bone.w)];
        let c = [0, 1, 2].map(|k| base[k] + 0.5 * (bone.a[k] + bone.b[k]));
        for k in 0..3 {
            for sign in [1.0, -1.0] {
                let n = scaled(e[k], sign);
                let (t1, t2) = if sign > 0.0 { (e[(k + 1) % 3], e[(k + 2) % 3]) } else { (e[(k + 2) % 3], e[(k + 1) % 3]) };
                let first = g.positions.len() as u16;
                for (p, q) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                    g.positions.push([0, 1, 2].map(|i| (c[i] + n[i] + p * t1[i] + q * t2[i]) as f32));
                    g.normals.push(unit(n).map(|x| x as f32));
                    g.joints.push(bone.joint as u8);
                }
                g.indices.extend([0, 1, 2, 0, 2, 3].map(|i| first + i));
            }
        }
    }
    groups
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skeleton::SkeletonOptions;
    use cpgwalk::body::BodyParams;

    #[test]
    fn boxes_are_closed_and_face_outwards() {
        let sk = Skeleton::new(&BodyParams::default(), SkeletonOptions::default());
        let groups = body_meshes(&sk, [0.0; 3]);
        let total: usize = groups.iter().map(|g| g.positions.len()).sum();
        assert_eq!(total, 18 * 24);
        for g in &groups {
            assert_eq!(g.indices.len() % 3, 0);
            for tri in g.indices.chunks(3) {
                let p = [0, 1, 2].map(|k| g.positions[tri[k] as usize].map(f64::from));
                let n = cross(sub(p[1], p[0]), sub(p[2], p[0]));
                let want = g.normals[tri[0] as usize].map(f64::from);
                assert!(n[0] * want[0] + n[1] * want[1] + n[2] * want[2] > 0.0, "triangle winding against its normal");
            }
        }
        // The left leg's boxes are at +X, the right leg's at −X.
        assert!(groups[0].positions.iter().all(|p| p[0] > 0.0));
        assert!(groups[1].positions.iter().all(|p| p[0] < 0.0));
    }
}
