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
use serde_json::{json, Value};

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
    bytes: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

impl Bin {
    /// Appends a buffer view of `data` (4-byte aligned) and returns its index.
    fn view(&mut self, data: &[u8], target: Option<u32>) -> usize {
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

/// `.glb` bytes of `clip` on `skeleton`; `name` becomes the scene's and the file's title;
/// `extras` (unless null) becomes the animation's `extras`.
pub fn glb(skeleton: &Skeleton, clip: &Clip, name: &str, extras: &Value) -> Vec<u8> {
    let mut bin = Bin::default();
    let n = skeleton.joints.len();
    let rest = skeleton.rest_positions();
    // Joint nodes 0..n (index = joint index); the skinned body is node n.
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

    let primitives: Vec<Value> = body_meshes(skeleton, [0.0; 3]).iter().enumerate().map(|(m, g)| primitive(&mut bin, g, m)).collect();
    // Inverse bind matrices: rest rotations are the identity, so each is a translation by
    // minus the joint's rest position (column-major).
    let ibm: Vec<f32> = rest
        .iter()
        .flat_map(|p| [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -p[0], -p[1], -p[2], 1.0].map(|v| v as f32))
        .collect();
    let ibm = bin.floats(&ibm, 16, "MAT4", None, false);

    // The animation: every frame is a keyframe.
    let times: Vec<f32> = (0..clip.frames.len()).map(|i| (i as f64 * clip.frame_time) as f32).collect();
    let input = bin.floats(&times, 1, "SCALAR", None, true);
    let poses: Vec<_> = clip.frames.iter().map(|f| skeleton.pose(f)).collect();
    let mut samplers = Vec::new();
    let mut channels = Vec::new();
    for (node, at) in [(joint::ROOT, (|p: &crate::skeleton::SkeletonPose| p.root) as fn(&_) -> [f64; 3]), (joint::HIPS, |p| p.hips)] {
        let v: Vec<f32> = poses.iter().flat_map(|p| at(p).map(|v| v as f32)).collect();
        samplers.push(json!({ "input": input, "output": bin.floats(&v, 3, "VEC3", None, false), "interpolation": "LINEAR" }));
        channels.push(json!({ "sampler": samplers.len() - 1, "target": { "node": node, "path": "translation" } }));
    }
    for j in 0..n {
        let mut prev = Quat::IDENTITY;
        let mut q = Vec::with_capacity(poses.len() * 4);
        for p in &poses {
            prev = p.local[j].normalized_near(prev);
            q.extend([prev.x, prev.y, prev.z, prev.w].map(|v| v as f32));
        }
        let output = bin.floats(&q, 4, "VEC4", None, false);
        samplers.push(json!({ "input": input, "output": output, "interpolation": "LINEAR" }));
        channels.push(json!({ "sampler": samplers.len() - 1, "target": { "node": j, "path": "rotation" } }));
    }

    let materials: Vec<Value> = ["left", "right", "centre"]
        .iter()
        .zip(COLOURS)
        .map(|(m, c)| json!({ "name": m, "pbrMetallicRoughness": { "baseColorFactor": c, "metallicFactor": 0.0, "roughnessFactor": 0.8 } }))
        .collect();
    while bin.bytes.len() & 3 != 0 {
        bin.bytes.push(0);
    }
    let mut animation = json!({ "name": "walk", "channels": channels, "samplers": samplers });
    if !extras.is_null() {
        animation["extras"] = extras.clone();
    }
    let doc = json!({
        "asset": { "version": "2.0", "generator": concat!("cpgwalk ", env!("CARGO_PKG_VERSION")) },
        "scene": 0,
        "scenes": [{ "name": name, "nodes": [0, n] }],
        "nodes": nodes,
        "meshes": [{ "name": "Body", "primitives": primitives }],
        "materials": materials,
        "skins": [{ "name": "Skeleton", "joints": (0..n).collect::<Vec<_>>(), "skeleton": 0, "inverseBindMatrices": ibm }],
        "animations": [animation],
        "buffers": [{ "byteLength": bin.bytes.len() }],
        "bufferViews": bin.views,
        "accessors": bin.accessors,
    });
    container(&doc.to_string(), &bin.bytes)
}

/// The GLB container: 12-byte header, JSON chunk (space-padded), BIN chunk (zero-padded).
fn container(json: &str, bin: &[u8]) -> Vec<u8> {
    let mut j = json.as_bytes().to_vec();
    while j.len() & 3 != 0 {
        j.push(b' ');
    }
    let total = 12 + 8 + j.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(j.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&j);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(bin);
    out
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
