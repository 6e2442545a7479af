//! Biovision Hierarchy (BVH) text of a walk: the [`Skeleton`] as `HIERARCHY`, the clip as
//! `MOTION`.
//!
//! The root (`Root`, at ground level) and `Hips` have six channels `Xposition Yposition
//! Zposition Zrotation Xrotation Yrotation`, every other joint three, `Zrotation Xrotation
//! Yrotation` (the rotation is `Rz·Rx·Ry`, Y applied first), in degrees; leaves end in an
//! `End Site`. The `OFFSET` of both translating joints is zero, so their position channels
//! are the root's world position and the hips' position relative to the root however a
//! reader combines offset and channels. Numbers are plain decimals with six places (never
//! exponents, never `-0`); the frame time has eight.

use crate::clip::Clip;
use crate::skeleton::{joint, Skeleton};
use std::fmt::Write;
use std::io::Write as _;

/// BVH text of `clip` on `skeleton` (in memory: what the viewer downloads; tests).
pub fn bvh(skeleton: &Skeleton, clip: &Clip) -> String {
    let mut v = Vec::with_capacity(2048 + clip.frames.len() * skeleton.joints.len() * 33);
    // Writing into a Vec cannot fail; the text is ASCII.
    let _ = write_bvh(skeleton, clip, &mut v);
    String::from_utf8(v).unwrap_or_default()
}

/// [`bvh`] written into `w` one frame at a time (`cpgwalk run` streams it into its file, so an
/// hour at 120 fps, 200 MB of text, is never held in memory).
pub fn write_bvh(skeleton: &Skeleton, clip: &Clip, w: &mut impl std::io::Write) -> std::io::Result<()> {
    let mut w = std::io::BufWriter::with_capacity(1 << 16, w);
    let mut s = String::with_capacity(2048);
    s.push_str("HIERARCHY\n");
    write_joint(&mut s, skeleton, 0, 0);
    let _ = writeln!(s, "MOTION\nFrames: {}\nFrame Time: {:.8}", clip.frames.len(), clip.frame_time);
    w.write_all(s.as_bytes())?;
    let order = hierarchy_order(skeleton, 0);
    let mut line = String::with_capacity(skeleton.joints.len() * 33);
    for f in &clip.frames {
        let pose = skeleton.pose(f);
        line.clear();
        for (i, q) in order.iter().map(|&i| (i, &pose.local[i])) {
            let position = match i {
                joint::ROOT => Some(pose.root),
                joint::HIPS => Some(pose.hips),
                _ => None,
            };
            for v in position.into_iter().flatten() {
                push_num(&mut line, v);
            }
            let (z, x, y) = q.to_euler_zxy();
            for a in [z, x, y] {
                push_num(&mut line, a.to_degrees());
            }
        }
        w.write_all(line.trim_start().as_bytes())?;
        w.write_all(b"\n")?;
    }
    w.flush()
}

/// Joint `i` and its subtree in the order `HIERARCHY` lists them (depth first, children in
/// index order), which is the order of the channels in `MOTION`. With point feet it is the
/// index order; the toe bases, appended last, come right after their feet.
fn hierarchy_order(sk: &Skeleton, i: usize) -> Vec<usize> {
    let mut out = vec![i];
    for c in (i + 1..sk.joints.len()).filter(|&c| sk.joints[c].parent == Some(i)) {
        out.extend(hierarchy_order(sk, c));
    }
    out
}

/// Writes joint `i` and its subtree (children follow their parent in index order).
fn write_joint(s: &mut String, sk: &Skeleton, i: usize, depth: usize) {
    let j = &sk.joints[i];
    let pad = "\t".repeat(depth);
    let _ = writeln!(s, "{pad}{} {}", if j.parent.is_none() { "ROOT" } else { "JOINT" }, j.name);
    let _ = writeln!(s, "{pad}{{");
    let translating = i == joint::ROOT || i == joint::HIPS;
    let _ = writeln!(s, "{pad}\tOFFSET {}", triple(if translating { [0.0; 3] } else { j.offset }));
    if translating {
        let _ = writeln!(s, "{pad}\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation");
    } else {
        let _ = writeln!(s, "{pad}\tCHANNELS 3 Zrotation Xrotation Yrotation");
    }
    let children: Vec<usize> = (i + 1..sk.joints.len()).filter(|&c| sk.joints[c].parent == Some(i)).collect();
    for c in &children {
        write_joint(s, sk, *c, depth + 1);
    }
    if children.is_empty() {
        let end = j.end.unwrap_or([0.0; 3]);
        let _ = writeln!(s, "{pad}\tEnd Site\n{pad}\t{{\n{pad}\t\tOFFSET {}\n{pad}\t}}", triple(end));
    }
    let _ = writeln!(s, "{pad}}}");
}

fn triple(v: [f64; 3]) -> String {
    let mut s = String::new();
    for x in v {
        push_num(&mut s, x);
    }
    s.trim_start().to_string()
}

/// Appends ` v` with six decimals; a value that rounds to zero is written `0.000000`.
fn push_num(s: &mut String, v: f64) {
    let v = if v.abs() < 5e-7 { 0.0 } else { v };
    let _ = write!(s, " {v:.6}");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::clip::Frame;
    use crate::skeleton::SkeletonOptions;
    use cpgwalk::body::{Angles, BodyParams};

    fn clip() -> Clip {
        let frames = (0..5)
            .map(|i| {
                let t = i as f64 / 30.0;
                Frame { t, hip: [1.3 * t, 0.88], ground: 0.08, angles: Angles { hip: [0.3 - t, -0.2 + t], knee: [0.1, 0.6 * t], shoulder: [-0.2, 0.2], elbow: [0.3, 0.3] , ..Angles::default() } }
            })
            .collect();
        Clip { frame_time: 1.0 / 30.0, frames }
    }

    #[test]
    fn structure_and_number_format() {
        let sk = Skeleton::new(&BodyParams::default(), SkeletonOptions::default());
        let text = bvh(&sk, &clip());
        assert!(text.starts_with(
            "HIERARCHY\nROOT Root\n{\n\tOFFSET 0.000000 0.000000 0.000000\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n\tJOINT Hips\n\t{\n\t\tOFFSET 0.000000 0.000000 0.000000\n\t\tCHANNELS 6 Xposition"
        ));
        assert_eq!(text.matches("JOINT ").count(), 16);
        assert_eq!(text.matches("End Site").count(), 5);
        assert_eq!(text.matches('{').count(), text.matches('}').count());
        assert!(text.contains("MOTION\nFrames: 5\nFrame Time: 0.03333333\n"));
        let motion: Vec<&str> = text.split("Frame Time: 0.03333333\n").nth(1).unwrap().lines().collect();
        assert_eq!(motion.len(), 5);
        for line in &motion {
            let vals: Vec<&str> = line.split(' ').collect();
            assert_eq!(vals.len(), 6 + 6 + 3 * 15);
            for v in vals {
                assert!(!v.contains('e') && !v.contains('E') && v != "-0.000000", "{v}");
                assert_eq!(v.split('.').nth(1).map(str::len), Some(6), "{v}");
                v.parse::<f64>().unwrap();
            }
        }
        // The root's world position: the hip's ground projection, x → Z; the hips above it.
        let last: Vec<f64> = motion[4].split(' ').map(|v| v.parse().unwrap()).collect();
        assert_eq!(&last[..3], &[0.0, 0.08, 0.173333]);
        assert_eq!(&last[6..9], &[0.0, 0.8, 0.0]);
        // The left hip joint (first after the hips) turns about X by minus the hip angle.
        assert!((last[13] - (-(0.3 - 4.0 / 30.0f64).to_degrees())).abs() < 1e-6, "{}", last[13]);
    }

    #[test]
    fn same_clip_same_bytes() {
        let sk = Skeleton::new(&BodyParams::default(), SkeletonOptions { scale: 100.0, in_place: true });
        assert_eq!(bvh(&sk, &clip()), bvh(&sk, &clip()));
        assert!(bvh(&sk, &clip()).contains("OFFSET 9.000000 0.000000 0.000000"));
    }

    /// With feet the toe bases come right after their feet in HIERARCHY and in MOTION (they are
    /// appended last to the joints): a toe base's channels are its identity rotation, where the
    /// index order would have put the right hip's.
    #[test]
    fn toe_bases_follow_their_feet_in_hierarchy_and_motion() {
        let shape = crate::foot_shape::FootShape { shank: 0.42, heel: [-0.05, -0.06], toe: [0.15, -0.06] };
        let sk = Skeleton::new(&BodyParams::default(), SkeletonOptions::default()).with_foot(Some(shape));
        let text = bvh(&sk, &clip());
        let names: Vec<&str> = text.lines().filter_map(|l| l.trim().strip_prefix("JOINT ")).collect();
        assert_eq!(&names[..5], ["Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase"]);
        assert_eq!(names.len(), 18);
        let motion: Vec<f64> = text.lines().last().unwrap().split_whitespace().map(|v| v.parse().unwrap()).collect();
        assert_eq!(motion.len(), 12 + 3 * 17);
        // Root 6, Hips 6, LeftUpLeg 3, LeftLeg 3, LeftFoot 3, then LeftToeBase.
        assert!(motion[21..24].iter().all(|v| *v == 0.0), "{:?}", &motion[18..27]);
        assert!(motion[24..27].iter().any(|v| *v != 0.0), "the right hip after the toe base");
    }
}
