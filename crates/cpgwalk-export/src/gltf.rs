//! Binary glTF 2.0 (`.glb`) of a walk: the [`Skeleton`] as a node hierarchy (rest pose in the
//! nodes' TRS; `Root` at the origin, the figure standing on it), a skinned box body bound to
//! it, and one animation `walk` with a rotation channel per joint (unit quaternions) and the
//! translations of `Root` (the root motion) and `Hips` (relative to `Root`), all `LINEAR`.
//! The animation's `extras` carry what the caller gives (the foot contacts, see
//! [`crate::contacts`]).
//!
//! The document is built with `serde_json` (sorted keys) and the binary chunk from
//! little-endian `f32`/`u16`/`u8` data, so the same clip gives the same bytes.

use crate::clip::Clip;
use crate::gltf_mesh::{body_meshes, GroupMesh};
use crate::quat::Quat;
use crate::skeleton::{joint, Skeleton};
use crate::regions::Regions;
use serde_json::{json, Value};
use std::io::{Seek, Write};

const FLOAT: u32 = 5126;
const UNSIGNED_SHORT: u32 = 5123;
const UNSIGNED_BYTE: u32 = 5121;
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;

/// Colours of the left side, right side and centre (linear RGBA).
const COLOURS: [[f64; 4]; 3] = [[0.10, 0.30, 0.85, 1.0], [0.85, 0.15, 0.10, 1.0], [0.55, 0.55, 0.55, 1.0]];

/// The binary chunk under construction, with its buffer views and accessors.
#[derive(Default)]
struct Bin {
    /// The data of the views made in memory (the mesh, the bind matrices), first in the chunk.
    bytes: Vec<u8>,
    /// Bytes of the views after them, streamed from the clip ([`Bin::streamed`]).
    streamed: usize,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

impl Bin {
    /// Appends a buffer view of `data` (4-byte aligned) and returns its index.
    fn view(&mut self, data: &[u8], target: Option<u32>) -> usize {
        assert_eq!(self.streamed, 0, "the views made in memory come first");
        while self.bytes.len() & 3 != 0 {
            self.bytes.push(0);
        }
        let mut v = json!({ "buffer": 0, "byteOffset": self.bytes.len(), "byteLength": data.len() });
        if let Some(t) = target {
            v["target"] = json!(t);
        }
        self.bytes.extend_from_slice(data);
        self.views.push(v);
        self.views.len() - 1
    }

    /// A float accessor of `n`-component elements (`kind` "SCALAR", "VEC3", …); with
    /// `bounds`, its per-component min and max.
    fn floats(&mut self, data: &[f32], n: usize, kind: &str, target: Option<u32>, bounds: bool) -> usize {
        let bytes: Vec<u8> = data.iter().flat_map(|v| v.to_le_bytes()).collect();
        let view = self.view(&bytes, target);
        let mut a = json!({ "bufferView": view, "componentType": FLOAT, "count": data.len() / n, "type": kind });
        if bounds {
            let mut lo = vec![f32::INFINITY; n];
            let mut hi = vec![f32::NEG_INFINITY; n];
            for e in data.chunks_exact(n) {
                for k in 0..n {
                    lo[k] = lo[k].min(e[k]);
                    hi[k] = hi[k].max(e[k]);
                }
            }
            a["min"] = json!(lo.iter().map(|&v| v as f64).collect::<Vec<_>>());
            a["max"] = json!(hi.iter().map(|&v| v as f64).collect::<Vec<_>>());
        }
        self.accessors.push(a);
        self.accessors.len() - 1
    }

    /// A float accessor of `count` `n`-component elements whose data is written later, at the
    /// returned byte offset in the chunk (4-byte aligned: floats only follow).
    fn streamed(&mut self, count: usize, n: usize, kind: &str) -> (usize, usize) {
        while self.bytes.len() & 3 != 0 {
            self.bytes.push(0);
        }
        let offset = self.bytes.len() + self.streamed;
        self.streamed += count * n * 4;
        self.views.push(json!({ "buffer": 0, "byteOffset": offset, "byteLength": count * n * 4 }));
        self.accessors.push(json!({ "bufferView": self.views.len() - 1, "componentType": FLOAT, "count": count, "type": kind }));
        (self.accessors.len() - 1, offset)
    }

    /// The chunk's length: a multiple of 4, as the streamed views are floats after aligned data.
    fn len(&self) -> usize {
        self.bytes.len() + self.streamed
    }

    /// An integer accessor from raw little-endian bytes.
    fn ints(&mut self, bytes: &[u8], component: u32, count: usize, kind: &str, target: Option<u32>) -> usize {
        let view = self.view(bytes, target);
        self.accessors.push(json!({ "bufferView": view, "componentType": component, "count": count, "type": kind }));
        self.accessors.len() - 1
    }
}

/// One primitive of a group mesh: positions, normals, joints and weights, indices.
fn primitive(bin: &mut Bin, g: &GroupMesh, material: usize) -> Value {
    let flat = |v: &[[f32; 3]]| v.iter().flatten().copied().collect::<Vec<f32>>();
    let pos = bin.floats(&flat(&g.positions), 3, "VEC3", Some(ARRAY_BUFFER), true);
    let nor = bin.floats(&flat(&g.normals), 3, "VEC3", Some(ARRAY_BUFFER), false);
    let joints: Vec<u8> = g.joints.iter().flat_map(|&j| [j, 0, 0, 0]).collect();
    let jnt = bin.ints(&joints, UNSIGNED_BYTE, g.joints.len(), "VEC4", Some(ARRAY_BUFFER));
    let weights: Vec<f32> = g.joints.iter().flat_map(|_| [1.0, 0.0, 0.0, 0.0]).collect();
    let wgt = bin.floats(&weights, 4, "VEC4", Some(ARRAY_BUFFER), false);
    let idx: Vec<u8> = g.indices.iter().flat_map(|i| i.to_le_bytes()).collect();
    let ind = bin.ints(&idx, UNSIGNED_SHORT, g.indices.len(), "SCALAR", Some(ELEMENT_ARRAY_BUFFER));
    json!({
        "attributes": { "POSITION": pos, "NORMAL": nor, "JOINTS_0": jnt, "WEIGHTS_0": wgt },
        "indices": ind,
        "material": material,
        "mode": 4
    })
}

/// `.glb` bytes of `clip` on `skeleton` (in memory: what the viewer downloads; tests).
pub fn glb(skeleton: &Skeleton, clip: &Clip, name: &str, extras: &Value) -> Vec<u8> {
    let mut out = std::io::Cursor::new(Vec::new());
    // Writing into a Vec cannot fail.
    let _ = write_glb(skeleton, clip, name, extras, &mut out);
    out.into_inner()
}

/// The nodes: joints 0..n (index = joint index), the skinned body node n.
fn nodes(skeleton: &Skeleton) -> Vec<Value> {
    let n = skeleton.joints.len();
    let mut nodes: Vec<Value> = skeleton
        .joints
        .iter()
        .map(|j| {
            let mut node = json!({ "name": j.name });
            if j.parent.is_some() {
                node["translation"] = json!(j.offset);
            }
            node
        })
        .collect();
    for (i, node) in nodes.iter_mut().enumerate() {
        let children: Vec<usize> = (0..n).filter(|&c| skeleton.joints[c].parent == Some(i)).collect();
        if !children.is_empty() {
            node["children"] = json!(children);
        }
    }
    nodes.push(json!({ "name": "Body", "mesh": 0, "skin": 0 }));
    nodes
}

/// The animation's accessors (all streamed): the key times (with their bounds), the
/// translations of `Root` and `Hips`, a rotation per joint; with its samplers and channels, and
/// where each accessor's data starts in the chunk.
fn animation(bin: &mut Bin, skeleton: &Skeleton, clip: &Clip) -> (Vec<Value>, Vec<Value>, Vec<usize>) {
    let frames = clip.frames.len();
    let (input, t_at) = bin.streamed(frames, 1, "SCALAR");
    let (lo, hi) = (0..frames).map(|i| key_time(clip, i)).fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), t| (lo.min(t), hi.max(t)));
    bin.accessors[input]["min"] = json!([lo as f64]);
    bin.accessors[input]["max"] = json!([hi as f64]);
    let mut starts = vec![t_at];
    let (mut samplers, mut channels) = (Vec::new(), Vec::new());
    let tracks = [(joint::ROOT, "translation", 3, "VEC3"), (joint::HIPS, "translation", 3, "VEC3")];
    let rotations = (0..skeleton.joints.len()).map(|j| (j, "rotation", 4, "VEC4"));
    for (node, path, width, kind) in tracks.into_iter().chain(rotations) {
        let (output, at) = bin.streamed(frames, width, kind);
        starts.push(at);
        samplers.push(json!({ "input": input, "output": output, "interpolation": "LINEAR" }));
        channels.push(json!({ "sampler": samplers.len() - 1, "target": { "node": node, "path": path } }));
    }
    (samplers, channels, starts)
}

/// The time of key `i`, s (every frame is a keyframe).
fn key_time(clip: &Clip, i: usize) -> f32 {
    (i as f64 * clip.frame_time) as f32
}

/// The skinned body's primitives and inverse bind matrices, made in memory (first in the chunk).
fn body(bin: &mut Bin, skeleton: &Skeleton) -> (Vec<Value>, usize) {
    let primitives: Vec<Value> = body_meshes(skeleton, [0.0; 3]).iter().enumerate().map(|(m, g)| primitive(bin, g, m)).collect();
    // Inverse bind matrices: rest rotations are the identity, so each is a translation by
    // minus the joint's rest position (column-major).
    let ibm: Vec<f32> = skeleton
        .rest_positions()
        .iter()
        .flat_map(|p| [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -p[0], -p[1], -p[2], 1.0].map(|v| v as f32))
        .collect();
    (primitives, bin.floats(&ibm, 16, "MAT4", None, false))
}

/// [`glb`] written into `out`: the JSON chunk (the binary chunk's length is known from the
/// frame count), then the binary chunk with the animation streamed frame by frame into its
/// places ([`Regions`]), so neither the poses nor the bytes of a long clip are held.
pub fn write_glb(skeleton: &Skeleton, clip: &Clip, name: &str, extras: &Value, out: &mut (impl Write + Seek)) -> std::io::Result<()> {
    let mut bin = Bin::default();
    let n = skeleton.joints.len();
    let (primitives, ibm) = body(&mut bin, skeleton);
    let (samplers, channels, starts) = animation(&mut bin, skeleton, clip);
    let materials: Vec<Value> = ["left", "right", "centre"]
        .iter()
        .zip(COLOURS)
        .map(|(m, c)| json!({ "name": m, "pbrMetallicRoughness": { "baseColorFactor": c, "metallicFactor": 0.0, "roughnessFactor": 0.8 } }))
        .collect();
    let mut animation = json!({ "name": "walk", "channels": channels, "samplers": samplers });
    if !extras.is_null() {
        animation["extras"] = extras.clone();
    }
    let doc = json!({
        "asset": { "version": "2.0", "generator": concat!("cpgwalk ", env!("CARGO_PKG_VERSION")) },
        "scene": 0,
        "scenes": [{ "name": name, "nodes": [0, n] }],
        "nodes": nodes(skeleton),
        "meshes": [{ "name": "Body", "primitives": primitives }],
        "materials": materials,
        "skins": [{ "name": "Skeleton", "joints": (0..n).collect::<Vec<_>>(), "skeleton": 0, "inverseBindMatrices": ibm }],
        "animations": [animation],
        "buffers": [{ "byteLength": bin.len() }],
        "bufferViews": bin.views,
        "accessors": bin.accessors,
    });
    let bin_at = write_head(&doc.to_string(), &bin.bytes, bin.len(), out)?;
    let starts: Vec<u64> = starts.iter().map(|&s| (bin_at + s) as u64).collect();
    let mut regions = Regions::new(&starts);
    write_keys(skeleton, clip, &mut regions, out)?;
    regions.finish((bin_at + bin.len()) as u64, out)
}

/// Each frame's key time, root and hips translations and joint rotations, into their regions
/// (the order of [`animation`]'s accessors).
fn write_keys(skeleton: &Skeleton, clip: &Clip, regions: &mut Regions, out: &mut (impl Write + Seek)) -> std::io::Result<()> {
    let mut prev = vec![Quat::IDENTITY; skeleton.joints.len()];
    for (i, f) in clip.frames.iter().enumerate() {
        let p = skeleton.pose(f);
        regions.push_f32(0, &[key_time(clip, i)], out)?;
        regions.push_f32(1, &p.root.map(|v| v as f32), out)?;
        regions.push_f32(2, &p.hips.map(|v| v as f32), out)?;
        for (j, prev) in prev.iter_mut().enumerate() {
            *prev = p.local[j].normalized_near(*prev);
            regions.push_f32(3 + j, &[prev.x, prev.y, prev.z, prev.w].map(|v| v as f32), out)?;
        }
    }
    Ok(())
}

/// The GLB container up to the binary chunk's data: 12-byte header, JSON chunk (space-padded),
/// the BIN chunk's header and the first `head` bytes of its `len`. Returns where the chunk's
/// data starts in the file.
fn write_head(json: &str, head: &[u8], len: usize, out: &mut impl Write) -> std::io::Result<usize> {
    let mut j = json.as_bytes().to_vec();
    while j.len() & 3 != 0 {
        j.push(b' ');
    }
    let total = 12 + 8 + j.len() + 8 + len;
    let mut w = Vec::with_capacity(28 + j.len() + head.len());
    w.extend_from_slice(b"glTF");
    w.extend_from_slice(&2u32.to_le_bytes());
    w.extend_from_slice(&(total as u32).to_le_bytes());
    w.extend_from_slice(&(j.len() as u32).to_le_bytes());
    w.extend_from_slice(b"JSON");
    w.extend_from_slice(&j);
    w.extend_from_slice(&(len as u32).to_le_bytes());
    w.extend_from_slice(b"BIN\0");
    let bin_at = w.len();
    w.extend_from_slice(head);
    out.write_all(&w)?;
    Ok(bin_at)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::clip::Frame;
    use crate::skeleton::SkeletonOptions;
    use cpgwalk::body::{Angles, BodyParams};

    fn clip() -> Clip {
        let frames = (0..4)
            .map(|i| Frame { t: i as f64 / 24.0, hip: [0.05 * i as f64, 0.87], ground: 0.0, angles: Angles { hip: [0.3, -0.3], knee: [0.1, 0.5], ..Angles::default() } })
            .collect();
        Clip { frame_time: 1.0 / 24.0, frames }
    }

    #[test]
    fn container_layout() {
        let sk = Skeleton::new(&BodyParams::default(), SkeletonOptions::default());
        let bytes = glb(&sk, &clip(), "test", &json!({ "contacts": { "left": [[0.0, 0.1]] } }));
        assert_eq!(&bytes[0..4], b"glTF");
        assert_eq!(u32::from_le_bytes(bytes[8..12].try_into().unwrap()) as usize, bytes.len());
        let jlen = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
        assert_eq!(&bytes[16..20], b"JSON");
        assert_eq!(jlen % 4, 0);
        let doc: Value = serde_json::from_slice(&bytes[20..20 + jlen]).unwrap();
        let blen = u32::from_le_bytes(bytes[20 + jlen..24 + jlen].try_into().unwrap()) as usize;
        assert_eq!(&bytes[24 + jlen..28 + jlen], b"BIN\0");
        assert_eq!(doc["buffers"][0]["byteLength"].as_u64().unwrap() as usize, blen);
        assert_eq!(28 + jlen + blen, bytes.len());
        assert_eq!(doc["nodes"].as_array().unwrap().len(), 18);
        assert_eq!(doc["animations"][0]["channels"].as_array().unwrap().len(), 19);
        assert_eq!(doc["nodes"][4]["name"], "LeftFoot");
        assert_eq!(doc["nodes"][0]["name"], "Root");
        assert_eq!(doc["animations"][0]["extras"]["contacts"]["left"][0][1], 0.1);
        assert_eq!(bytes, glb(&sk, &clip(), "test", &json!({ "contacts": { "left": [[0.0, 0.1]] } })), "deterministic");
        let plain = glb(&sk, &clip(), "test", &Value::Null);
        let plen = u32::from_le_bytes(plain[12..16].try_into().unwrap()) as usize;
        let plain: Value = serde_json::from_slice(&plain[20..20 + plen]).unwrap();
        assert!(plain["animations"][0].get("extras").is_none());
    }
}
