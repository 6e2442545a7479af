//! End-to-end tests of `cpgwalk run --bvh/--glb/--gif`: the glTF read back with an
//! independent reader (the `gltf` crate, our own node-transform evaluation) matches the
//! simulation's positions (a full-rate trajectory of the same scenario, interpolated at the
//! frame times) within 1 cm at every frame for every paper walker scenario; the GIF
//! decodes; the options' bad values and unwritable paths are exit code 2 with nothing
//! written; outputs are deterministic and leave the ordinary outputs unchanged.
//! (Blender's BVH import and the Khronos validator run in `make test-export`.)

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cpgwalk-export-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn cpgwalk(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cpgwalk")).args(args).output().unwrap()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The walker scenarios of scenarios/paper/ (those with a `[walker]` table).
fn paper_walkers() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join("scenarios/paper"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml") && std::fs::read_to_string(p).unwrap().lines().any(|l| l.trim() == "[walker]"))
        .collect();
    v.sort();
    v
}

/// The reference positions: the same scenario with `sample_rate = 1/dt`, so that its
/// trajectory.csv has a row for every simulation step (the dynamics do not depend on the
/// sampling; checked here: the ordinary run's rows are every n-th of these).
fn full_rate_reference(scenario: &Path, ordinary_csv: &Path, dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(scenario).unwrap();
    let value = |key: &str| {
        text.lines().find_map(|l| l.strip_prefix(key).and_then(|r| r.trim_start().strip_prefix('=')).map(|v| v.split('#').next().unwrap().trim().to_string()))
    };
    let dt: f64 = value("dt").expect("a dt line").parse().unwrap();
    let rate = (1.0 / dt).round();
    let every = (rate / value("sample_rate").map_or(200.0, |v| v.parse().unwrap())).round() as usize;
    let body: String = text.lines().filter(|l| !l.starts_with("sample_rate")).map(|l| format!("{l}\n")).collect();
    let copy = dir.join("full_rate.toml");
    std::fs::write(&copy, format!("sample_rate = {rate}\n{body}")).unwrap();
    let out = dir.join("full_rate");
    let o = cpgwalk(&["run", s(&copy), "--out", s(&out), "--quiet"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = out.join("trajectory.csv");
    let full = std::fs::read_to_string(&csv).unwrap();
    let ordinary = std::fs::read_to_string(ordinary_csv).unwrap();
    let thinned: Vec<&str> = full.lines().skip(1).step_by(every).collect();
    assert!(ordinary.lines().skip(1).eq(thinned.iter().copied()), "the full-rate run differs from the ordinary one");
    csv
}

/// trajectory.csv as columns of numbers (the `stance` labels are skipped).
struct Trajectory(HashMap<String, Vec<f64>>);

impl Trajectory {
    fn read(path: &Path) -> Trajectory {
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines = text.lines();
        let names: Vec<&str> = lines.next().unwrap().split(',').collect();
        let mut cols: HashMap<String, Vec<f64>> = names.iter().map(|n| (n.to_string(), Vec::new())).collect();
        for line in lines {
            for (n, v) in names.iter().zip(line.split(',')) {
                if let Ok(v) = v.parse() {
                    cols.get_mut(*n).unwrap().push(v);
                }
            }
        }
        Trajectory(cols)
    }

    /// Column `name` linearly interpolated at time `t`.
    fn at(&self, name: &str, t: f64) -> f64 {
        let ts = &self.0["t"];
        let v = &self.0[name];
        let j = ts.partition_point(|&x| x <= t).clamp(1, ts.len() - 1) - 1;
        let u = ((t - ts[j]) / (ts[j + 1] - ts[j])).clamp(0.0, 1.0);
        v[j] + (v[j + 1] - v[j]) * u
    }
}

// --- a small independent evaluation of glTF node transforms ---

type M4 = [[f64; 4]; 4];

fn trs(t: [f32; 3], r: [f32; 4], sc: [f32; 3]) -> M4 {
    let [x, y, z, w] = r.map(f64::from);
    let n = (x * x + y * y + z * z + w * w).sqrt();
    let (x, y, z, w) = (x / n, y / n, z / n, w / n);
    let rot = [
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)],
        [2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)],
        [2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)],
    ];
    let mut m = [[0.0; 4]; 4];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = rot[i][j] * sc[j] as f64;
        }
        m[i][3] = t[i] as f64;
    }
    m[3][3] = 1.0;
    m
}

fn mul(a: &M4, b: &M4) -> M4 {
    let mut m = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            m[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

/// Per node: its animated translation/rotation keyframes (times, values), if any.
#[derive(Default)]
struct Tracks {
    translation: Option<(Vec<f32>, Vec<[f32; 3]>)>,
    rotation: Option<(Vec<f32>, Vec<[f32; 4]>)>,
}

fn key<const N: usize>(track: &Option<(Vec<f32>, Vec<[f32; N]>)>, frame: usize, t: f32) -> Option<[f32; N]> {
    track.as_ref().map(|(times, vals)| {
        assert!((times[frame] - t).abs() < 1e-6, "keyframe {frame} at {} s, expected {t}", times[frame]);
        vals[frame]
    })
}

/// World positions of every named node at every keyframe of the one animation, and the
/// keyframe times.
fn glb_world_positions(bytes: &[u8]) -> (Vec<f32>, HashMap<String, Vec<[f64; 3]>>) {
    let (times, _, out) = glb_world(bytes);
    (times, out)
}

/// Keyframe times; per keyframe the world matrix of every node (by index); per node name
/// its world positions.
#[allow(clippy::type_complexity)]
fn glb_world(bytes: &[u8]) -> (Vec<f32>, Vec<HashMap<usize, M4>>, HashMap<String, Vec<[f64; 3]>>) {
    let doc = gltf::Gltf::from_slice(bytes).expect("a valid glb");
    let blob = doc.blob.as_deref().expect("a BIN chunk");
    let anims: Vec<_> = doc.animations().collect();
    assert_eq!(anims.len(), 1, "one animation");
    let mut tracks: HashMap<usize, Tracks> = HashMap::new();
    let mut times: Vec<f32> = Vec::new();
    for ch in anims[0].channels() {
        assert_eq!(ch.sampler().interpolation(), gltf::animation::Interpolation::Linear);
        let reader = ch.reader(|b| (b.index() == 0).then_some(blob));
        let input: Vec<f32> = reader.read_inputs().unwrap().collect();
        if times.is_empty() {
            times = input.clone();
        }
        let tr = tracks.entry(ch.target().node().index()).or_default();
        match reader.read_outputs().unwrap() {
            gltf::animation::util::ReadOutputs::Translations(v) => tr.translation = Some((input, v.collect())),
            gltf::animation::util::ReadOutputs::Rotations(v) => {
                let q: Vec<[f32; 4]> = v.into_f32().collect();
                for r in &q {
                    let n = r.iter().map(|c| c * c).sum::<f32>().sqrt();
                    assert!((n - 1.0).abs() < 1e-5, "rotation not a unit quaternion: {r:?}");
                }
                tr.rotation = Some((input, q));
            }
            other => panic!("unexpected channel {:?}", std::mem::discriminant(&other)),
        }
    }
    let scene = doc.default_scene().or_else(|| doc.scenes().next()).unwrap();
    let mut out: HashMap<String, Vec<[f64; 3]>> = HashMap::new();
    let mut matrices = Vec::with_capacity(times.len());
    for (f, &t) in times.iter().enumerate() {
        let mut frame: HashMap<usize, M4> = HashMap::new();
        let mut stack: Vec<(gltf::Node, M4)> =
            scene.nodes().map(|n| (n, [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]])).collect();
        while let Some((node, parent)) = stack.pop() {
            let (t0, r0, s0) = node.transform().decomposed();
            let tr = tracks.get(&node.index());
            let tt = tr.and_then(|x| key(&x.translation, f, t)).unwrap_or(t0);
            let rr = tr.and_then(|x| key(&x.rotation, f, t)).unwrap_or(r0);
            let world = mul(&parent, &trs(tt, rr, s0));
            if let Some(name) = node.name() {
                out.entry(name.to_string()).or_default().push([world[0][3], world[1][3], world[2][3]]);
            }
            frame.insert(node.index(), world);
            stack.extend(node.children().map(|c| (c, world)));
        }
        matrices.push(frame);
    }
    (times, matrices, out)
}

fn apply(m: &M4, v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] + m[i][3])
}

/// Skins the body at every keyframe (vertex = Σ weight · joint world · inverse bind · bind
/// position) and returns the largest distance of a vertex from the joint it follows, and the
/// largest change of that distance from the bind pose (0 for a rigid binding).
fn skinned_body_spread(bytes: &[u8]) -> (f64, f64) {
    let doc = gltf::Gltf::from_slice(bytes).unwrap();
    let blob = doc.blob.as_deref().unwrap();
    let (_, matrices, _) = glb_world(bytes);
    let node = doc.nodes().find(|n| n.skin().is_some()).expect("a skinned mesh node");
    let skin = node.skin().unwrap();
    let joints: Vec<usize> = skin.joints().map(|j| j.index()).collect();
    let ibm: Vec<M4> = skin
        .reader(|b| (b.index() == 0).then_some(blob))
        .read_inverse_bind_matrices()
        .unwrap()
        .map(|m| {
            // Column-major [[f32; 4]; 4] → row-major M4.
            let mut r = [[0.0; 4]; 4];
            for (c, col) in m.iter().enumerate() {
                for (i, v) in col.iter().enumerate() {
                    r[i][c] = *v as f64;
                }
            }
            r
        })
        .collect();
    let (mut far, mut stretch) = (0.0f64, 0.0f64);
    let mut vertices = 0;
    for prim in node.mesh().unwrap().primitives() {
        let r = prim.reader(|b| (b.index() == 0).then_some(blob));
        let pos: Vec<[f32; 3]> = r.read_positions().unwrap().collect();
        let jnt: Vec<[u16; 4]> = r.read_joints(0).unwrap().into_u16().collect();
        let wgt: Vec<[f32; 4]> = r.read_weights(0).unwrap().into_f32().collect();
        vertices += pos.len();
        for i in 0..pos.len() {
            let main = (0..4).max_by(|&a, &b| wgt[i][a].total_cmp(&wgt[i][b])).unwrap();
            let bound = joints[jnt[i][main] as usize];
            let bind = pos[i].map(f64::from);
            let bind_joint = apply(&ibm[jnt[i][main] as usize], bind);
            let bind_dist = bind_joint.iter().map(|c| c * c).sum::<f64>().sqrt();
            for frame in &matrices {
                let mut v = [0.0; 3];
                for k in 0..4 {
                    let m = mul(&frame[&joints[jnt[i][k] as usize]], &ibm[jnt[i][k] as usize]);
                    let p = apply(&m, bind);
                    for c in 0..3 {
                        v[c] += wgt[i][k] as f64 * p[c];
                    }
                }
                let j = &frame[&bound];
                let d = (0..3).map(|c| (v[c] - j[c][3]).powi(2)).sum::<f64>().sqrt();
                far = far.max(d);
                stretch = stretch.max((d - bind_dist).abs());
            }
        }
    }
    assert!(vertices > 100, "{vertices} vertices");
    (far, stretch)
}

/// The bones checked against trajectory points, with their constant lateral X (left = +X).
const CHECKS: [(&str, &str, f64); 9] = [
    ("Hips", "hip", 0.0),
    ("LeftLeg", "knee_l", 0.09),
    ("RightLeg", "knee_r", -0.09),
    ("LeftFoot", "toe_l", 0.09),
    ("RightFoot", "toe_r", -0.09),
    ("Neck", "neck", 0.0),
    ("Head", "head", 0.0),
    ("LeftHand", "hand_l", 0.18),
    ("RightHand", "hand_r", -0.18),
];

/// Largest distance (per axis, m) between the glb's joints and the trajectory.
fn glb_fk_error(glb: &Path, csv: &Path, fps: f64, scale: f64, in_place: bool) -> (f64, usize) {
    let (times, world) = glb_world_positions(&std::fs::read(glb).unwrap());
    let sim = Trajectory::read(csv);
    let t_end = *sim.0["t"].last().unwrap();
    assert_eq!(times.len(), (t_end * fps + 1e-9).floor() as usize + 1, "one keyframe per frame");
    let mut worst = 0.0f64;
    for f in 0..times.len() {
        let t = f as f64 / fps;
        assert!((times[f] as f64 - t).abs() < 1e-5);
        let dz = if in_place { sim.at("hip_x", t) } else { 0.0 };
        for (bone, point, x) in CHECKS {
            let p = world[bone][f];
            let want = [x, sim.at(&format!("{point}_y"), t), sim.at(&format!("{point}_x"), t) - dz];
            for k in 0..3 {
                worst = worst.max((p[k] / scale - want[k]).abs());
            }
        }
    }
    (worst, times.len())
}

/// How far the glb's joints (forward kinematics of its skeleton, read by the `gltf` crate)
/// may be from the simulation: about 10× the worst measured, 2.0e-5 m (fig13_uneven; 1.2e-6 –
/// 1.7e-5 m in the other paper walkers), mostly the reference's linear interpolation between
/// full-rate rows and f32 storage.
const GLB_FK_TOL_M: f64 = 2e-4;

#[test]
fn glb_matches_the_simulation_for_every_paper_walker() {
    let walkers = paper_walkers();
    assert!(walkers.len() >= 6, "{walkers:?}");
    let dir = scratch("paper");
    let mut report = Vec::new();
    for sc in &walkers {
        let name = sc.file_stem().unwrap().to_str().unwrap();
        let out = dir.join(name);
        let glb = out.join("walk.glb");
        let o = cpgwalk(&["run", s(sc), "--out", s(&out), "--quiet", "--glb", s(&glb)]);
        assert!(o.status.success(), "{name}: {}", String::from_utf8_lossy(&o.stderr));
        let reference = full_rate_reference(sc, &out.join("trajectory.csv"), &out);
        let (err, frames) = glb_fk_error(&glb, &reference, 30.0, 1.0, false);
        report.push(format!("{name}: {frames} frames, max error {err:.2e} m"));
        assert!(err < GLB_FK_TOL_M, "{name}: glTF joints {err} m from the simulation");
        // The body follows its skeleton: every box stays on its bone (the longest bone, the
        // thigh, is 0.45 m; boxes are at most 0.12 m thick) and does not deform.
        let (far, stretch) = skinned_body_spread(&std::fs::read(&glb).unwrap());
        assert!(far < 0.6 && stretch < 1e-4, "{name}: skinned vertex {far} m from its joint, distance changed by {stretch} m");
    }
    eprintln!("{}", report.join("\n"));
}

#[test]
fn glb_in_place_scaled_at_120_fps() {
    let dir = scratch("inplace");
    let glb = dir.join("walk.glb");
    let sc = root().join("scenarios/paper/fig11_slope_c15.toml");
    let o = cpgwalk(&["run", s(&sc), "--out", s(&dir), "--quiet", "--glb", s(&glb), "--fps", "120", "--in-place", "--scale", "100"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let reference = full_rate_reference(&sc, &dir.join("trajectory.csv"), &dir);
    let (err, frames) = glb_fk_error(&glb, &reference, 120.0, 100.0, true);
    eprintln!("fig11_slope_c15 at 120 fps in place, in cm: {frames} frames, max error {err:.2e} m");
    assert!(frames > 800 && err < GLB_FK_TOL_M, "{frames} frames, {err} m");
    // In place really removes the travel: the root stays at Z = 0 while the walk goes uphill.
    let (_, world) = glb_world_positions(&std::fs::read(&glb).unwrap());
    assert!(world["Hips"].iter().all(|p| p[2].abs() < 1e-9 && p[0].abs() < 1e-9));
    let ys: Vec<f64> = world["Hips"].iter().map(|p| p[1]).collect();
    assert!(ys.last().unwrap() - ys[0] > 50.0, "the climb (cm) stays in the root's Y");
}

#[test]
fn gif_decodes_to_a_moving_picture() {
    let dir = scratch("gif");
    let gif_path = dir.join("walk.gif");
    let sc = root().join("scenarios/paper/fig08_flat_arms.toml");
    let o = cpgwalk(&["run", s(&sc), "--out", s(&dir), "--quiet", "--gif", s(&gif_path), "--fps", "24"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = opts.read_info(std::fs::File::open(&gif_path).unwrap()).unwrap();
    let (w, h) = (dec.width() as usize, dec.height() as usize);
    assert!(w >= 320 && h >= 200, "{w}×{h}");
    // Composite the frames (each stores the changed rectangle) and look at them.
    let mut canvas = vec![0u8; w * h * 4];
    let (mut frames, mut distinct, mut prev_hash, mut ink_min) = (0usize, 0usize, 0u64, usize::MAX);
    while let Some(f) = dec.read_next_frame().unwrap() {
        assert_eq!(f.delay, 4, "24 fps: 4 cs per frame");
        for y in 0..f.height as usize {
            for x in 0..f.width as usize {
                let src = (y * f.width as usize + x) * 4;
                let dst = ((y + f.top as usize) * w + x + f.left as usize) * 4;
                canvas[dst..dst + 4].copy_from_slice(&f.buffer[src..src + 4]);
            }
        }
        frames += 1;
        // Pixels that are neither white nor the ground's grey: the body.
        let ink = canvas.chunks(4).filter(|p| p[..3] != [255, 255, 255] && p[..3] != [204, 204, 204]).count();
        ink_min = ink_min.min(ink);
        let hash = canvas.iter().fold(1469598103934665603u64, |a, &b| (a ^ b as u64).wrapping_mul(1099511628211));
        distinct += (hash != prev_hash) as usize;
        prev_hash = hash;
    }
    assert_eq!(frames, 9 * 25 + 1, "9 s at 4 cs per frame");
    assert!(ink_min > 1000, "every frame shows the body ({ink_min} px)");
    assert!(distinct > frames * 9 / 10, "the picture moves ({distinct} of {frames} frames differ)");
}

#[test]
fn animation_outputs_are_deterministic_and_leave_the_other_outputs_alone() {
    let sc = root().join("scenarios/paper/fig13_uneven.toml");
    let plain = scratch("plain");
    assert!(cpgwalk(&["run", s(&sc), "--out", s(&plain), "--quiet"]).status.success());
    let mut bytes = Vec::new();
    for k in 0..2 {
        let d = scratch(&format!("det{k}"));
        let args = [
            "run",
            s(&sc),
            "--out",
            s(&d),
            "--quiet",
            "--bvh",
            &format!("{}/a.bvh", s(&d)),
            "--glb",
            &format!("{}/a.glb", s(&d)),
            "--gif",
            &format!("{}/a.gif", s(&d)),
        ];
        let o = cpgwalk(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        bytes.push(["a.bvh", "a.glb", "a.gif", "trajectory.csv", "metrics.json", "strobe.svg"].map(|f| std::fs::read(d.join(f)).unwrap()));
    }
    assert!(bytes[0] == bytes[1], "same scenario, same bytes");
    for (i, f) in ["trajectory.csv", "metrics.json", "strobe.svg"].iter().enumerate() {
        assert!(bytes[0][3 + i] == std::fs::read(plain.join(f)).unwrap(), "{f} changed by the animation outputs");
    }
}

fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::{Digest, Sha256};
    Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

/// The BVH, glb, GIF and contacts files are streamed into their files frame by frame; before
/// (commit 77583bc) each was made whole in memory and written at the end. These SHA-256 are the
/// in-memory writer's output, so the streamed files must be the same bytes: point feet and
/// feet, stairs, uneven and mixed ground, every frame rate, a loop, in place and scaled. One
/// changed on purpose: brisk's GIF, which now leans the trunk as the style does (its clip had
/// no trunk column; `anim::tests::the_whole_run_clip_leans_the_trunk_as_the_trajectory`).
#[test]
fn streamed_animation_files_are_the_bytes_of_the_in_memory_writer() {
    let cases: [(&str, &[&str], [(&str, &str); 3]); 5] = [
        ("paper/fig08_flat_arms", &["--fps", "30"], [("a.bvh", "99a6d0c72f8ba3618fea3ba462e67848b6a4e4d99127eab1e1c27f4737a53aa2"), ("a.glb", "03955a0d8a06c295bc456dc1d1e0795ae1356a0696f5d2d097b155795b3c2828"), ("a.gif", "54e9c9035ae5d97bd1cb2cb8897f126d491f9bc3a77d843222832c71d501f3a3")]),
        ("styles/brisk", &["--fps", "60"], [("a.bvh", "f814fa782f598a0b4ba5dc6490455afc7fb3038a45a6d39f15e24ba352466169"), ("a.glb", "3d59682efd25771b1549d8a3ab8e2aa02cf242413c0e1ef45bfda9b2071b571f"), ("a.gif", "d90ed487c65df94c9a4e9bb47263879b8c68f69956365af78a7bf2fc3c79731a")]),
        ("paper/fig12_stairs", &["--fps", "24", "--in-place", "--scale", "100"], [("a.bvh", "d194bb2df3434c191f53888870ebb137290bade71d28f2d638a3edc098198de5"), ("a.glb", "47ae70dbca6e518f48c2b96c3c5be9bf77612b36065ad7c402d4d0fe966f4b27"), ("", "")]),
        ("styles/neutral", &["--fps", "120", "--loop"], [("a.bvh", "6058980746611ddf4c1c129a8e4455d2aeed520a611fd778953264f031be9b4e"), ("a.glb", "55d72704b498a4a782ab5429e62136c37156cfbf3f71996a27cf6d9682ebcca2"), ("c.json", "9aee2e340f08e38f2590ba17870bbbe8b094279991e9c9f61818ef2ba539cd0b")]),
        ("terrain/mixed_course", &["--fps", "30"], [("a.bvh", "d1e324544e0fb249c01b8cc0cbe9deb87b0ee8f94d1c2bb2026255b36c5fd613"), ("a.glb", "1659a25790e6ad4a3d545450961c00fcfc07d9877b0604910f801d75cbd6035a"), ("a.gif", "7251372a686a24a649d6acf39c6e3cf58dbfb0a1135b84bbec0a889683cdcb37")]),
    ];
    for (scenario, options, files) in cases {
        let d = scratch(&format!("stream-{}", scenario.replace('/', "_")));
        let sc = root().join(format!("scenarios/{scenario}.toml"));
        let mut args: Vec<String> = ["run", s(&sc), "--out", s(&d), "--quiet"].map(String::from).to_vec();
        for (f, _) in files.iter().filter(|(f, _)| !f.is_empty()) {
            let flag = match *f { "a.bvh" => "--bvh", "a.glb" => "--glb", "a.gif" => "--gif", _ => "--contacts" };
            args.extend([flag.to_string(), s(&d.join(f)).to_string()]);
        }
        args.extend(options.iter().map(|o| o.to_string()));
        let o = Command::new(env!("CARGO_BIN_EXE_cpgwalk")).args(&args).output().unwrap();
        assert!(o.status.success(), "{scenario}: {}", String::from_utf8_lossy(&o.stderr));
        for (f, want) in files.iter().filter(|(f, _)| !f.is_empty()) {
            assert_eq!(sha256_hex(&std::fs::read(d.join(f)).unwrap()), *want, "{scenario} {f}");
        }
    }
}

#[test]
fn bad_options_and_unwritable_paths_are_exit_2_with_nothing_written() {
    let walker = root().join("scenarios/paper/fig08_flat_arms.toml");
    let network = root().join("scenarios/paper/fig04_disturbance.toml");
    let dir = scratch("bad");
    let out = dir.join("out");
    let bvh = dir.join("walk.bvh");
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec!["--bvh".into(), s(&bvh).into(), "--fps".into(), "25".into()], "--fps = 25"),
        (vec!["--glb".into(), s(&bvh).into(), "--fps".into(), "abc".into()], "--fps"),
        (vec!["--bvh".into(), s(&bvh).into(), "--scale".into(), "0".into()], "--scale = 0"),
        (vec!["--bvh".into(), s(&bvh).into(), "--scale".into(), "NaN".into()], "--scale"),
        // A file where a directory is needed: the BVH cannot be written, and neither is anything else.
        (vec!["--bvh".into(), format!("{}/walk.bvh", s(&walker)), "--glb".into(), s(&dir.join("x.glb")).into()], "cannot write"),
        (vec!["--gif".into(), "/proc/cpgwalk-no/walk.gif".into()], "cannot write"),
    ];
    for (extra, msg) in cases {
        let mut args: Vec<String> = vec!["run".into(), s(&walker).into(), "--out".into(), s(&out).into(), "--quiet".into()];
        args.extend(extra.clone());
        let o = Command::new(env!("CARGO_BIN_EXE_cpgwalk")).args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        assert!(err.contains(msg), "{extra:?}: {err}");
        assert!(!out.exists() && !bvh.exists() && !dir.join("x.glb").exists(), "{extra:?} left files behind");
    }
    let o = cpgwalk(&["run", s(&network), "--out", s(&out), "--bvh", s(&bvh)]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--bvh need a walker scenario"), "{err}");
    assert!(!out.exists() && !bvh.exists());
    // An existing file keeps its content when a later output of the same run fails.
    std::fs::write(&bvh, "old").unwrap();
    let o = cpgwalk(&["run", s(&walker), "--out", s(&out), "--quiet", "--bvh", s(&bvh), "--glb", "/proc/cpgwalk-no/x.glb"]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&bvh).unwrap(), "old");
    let leftovers: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).filter(|n| n.to_string_lossy().starts_with('.')).collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

/// Contact intervals of the `--contacts` sidecar or the glb extras: per foot, [start, end] s.
fn intervals(v: &serde_json::Value) -> [Vec<[f64; 2]>; 2] {
    ["left", "right"].map(|f| v[f].as_array().unwrap().iter().map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()]).collect())
}

/// The glb's JSON chunk.
fn glb_json(bytes: &[u8]) -> serde_json::Value {
    let n = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    serde_json::from_slice(&bytes[20..20 + n]).unwrap()
}

/// Every full-rate row from `t0` (sim time) for `duration` s: a foot's contact column is 1
/// exactly when the row's clip time lies in one of its intervals (start <= t < end; the
/// clip's last instant is in the interval that ends there, or for a loop, whose last frame is
/// its first, in the one that starts at 0); returns the rows checked.
fn check_contacts(reference: &Trajectory, iv: &[Vec<[f64; 2]>; 2], t0: f64, duration: f64, looped: bool) -> usize {
    let ts = &reference.0["t"];
    let mut rows = 0;
    for (i, &t) in ts.iter().enumerate() {
        let mut c = t - t0;
        if c < -1e-9 || c > duration + 1e-9 {
            continue;
        }
        let end = c > duration - 1e-9;
        if looped && end {
            c = 0.0;
        }
        rows += 1;
        for (foot, col) in ["contact_l", "contact_r"].iter().enumerate() {
            let want = reference.0[*col][i] != 0.0;
            let inside = iv[foot].iter().any(|&[a, b]| c >= a - 1e-9 && (c < b - 1e-9 || (end && !looped && b >= duration - 1e-9)));
            assert_eq!(inside, want, "{col} at {t} s (clip time {c}): intervals {:?}", iv[foot]);
        }
    }
    rows
}

#[test]
fn looped_glb_closes_and_its_contacts_match_the_trajectory() {
    let dir = scratch("loop");
    let sc = root().join("scenarios/paper/fig08_flat_arms.toml");
    let (glb, bvh, json) = (dir.join("loop.glb"), dir.join("loop.bvh"), dir.join("contacts.json"));
    let o = cpgwalk(&["run", s(&sc), "--out", s(&dir), "--glb", s(&glb), "--bvh", s(&bvh), "--loop", "--contacts", s(&json)]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("loop: ") && stdout.contains("root displacement"), "{stdout}");
    let sidecar: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let bytes = std::fs::read(&glb).unwrap();
    let extras = &glb_json(&bytes)["animations"][0]["extras"];
    assert_eq!(extras["contacts"], sidecar["contacts"], "the glb carries the sidecar's intervals");
    let (t0, period) = (sidecar["start_s"].as_f64().unwrap(), sidecar["loop"]["period_s"].as_f64().unwrap());
    let frames = sidecar["frames"].as_u64().unwrap() as usize;
    let frame_time = sidecar["frame_time_s"].as_f64().unwrap();
    assert!((frame_time * (frames - 1) as f64 - period).abs() < 1e-9 && (1.0 / frame_time - 30.0).abs() < 30.0 / (frames - 1) as f64);
    // First and last frame: the same pose relative to Root, every named joint within 1 mm.
    let (times, world) = glb_world_positions(&bytes);
    assert_eq!(times.len(), frames);
    let last = frames - 1;
    let mut worst = 0.0f64;
    for (name, p) in &world {
        if name == "Body" {
            continue;
        }
        for k in 0..3 {
            worst = worst.max(((p[last][k] - world["Root"][last][k]) - (p[0][k] - world["Root"][0][k])).abs());
        }
    }
    assert!(worst < 0.001, "first and last frame {worst} m apart");
    // The root's travel over the cycle is the reported displacement; it starts at Z = 0.
    let forward = sidecar["loop"]["root_displacement_m"]["forward"].as_f64().unwrap();
    assert!(world["Root"][0][2].abs() < 1e-6 && (world["Root"][last][2] - forward).abs() < 1e-5 && forward > 0.5, "{forward}");
    // Each frame is the simulation's pose at its time, the root shifted to start at 0.
    let reference = Trajectory::read(&full_rate_reference(&sc, &dir.join("trajectory.csv"), &dir));
    let x0 = reference.at("hip_x", t0);
    #[allow(clippy::needless_range_loop)] // f indexes every bone's track
    for f in 0..frames {
        let t = t0 + f as f64 * frame_time;
        for (bone, point, x) in CHECKS {
            let p = world[bone][f];
            let want = [x, reference.at(&format!("{point}_y"), t), reference.at(&format!("{point}_x"), t) - x0];
            for k in 0..3 {
                assert!((p[k] - want[k]).abs() < 0.01, "{bone} frame {f}: {p:?} vs {want:?}");
            }
        }
    }
    // The cycle starts and ends at a left touchdown; the contacts equal the trajectory's.
    let iv = intervals(&sidecar["contacts"]);
    assert!(iv[0][0][0] == 0.0 && iv[1].len() == 1 && iv[0].len() == 1, "{iv:?}");
    let rows = check_contacts(&reference, &iv, t0, period, true);
    assert!(rows > 900, "{rows} rows");
    let phase: Vec<f64> = sidecar["phase"].as_array().unwrap().iter().map(|p| p.as_f64().unwrap()).collect();
    assert!(phase.len() == frames && phase[0] == 0.0 && phase[last] == 1.0 && phase.windows(2).all(|w| w[1] > w[0]));
    // The BVH is the same clip: as many frames, at the same frame time.
    let text = std::fs::read_to_string(&bvh).unwrap();
    assert!(text.contains(&format!("Frames: {frames}\nFrame Time: {frame_time:.8}\n")) && text.contains("ROOT Root"));
}

#[test]
fn whole_run_contacts_match_the_trajectory_and_loops_that_do_not_close_are_exit_2() {
    let dir = scratch("contacts");
    let sc = root().join("scenarios/paper/fig13_uneven.toml");
    let json = dir.join("contacts.json");
    let o = cpgwalk(&["run", s(&sc), "--out", s(&dir), "--quiet", "--contacts", s(&json), "--fps", "24"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let sidecar: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    assert!(sidecar.get("loop").is_none() && sidecar["start_s"] == 0.0);
    let reference = Trajectory::read(&full_rate_reference(&sc, &dir.join("trajectory.csv"), &dir));
    let frames = sidecar["frames"].as_u64().unwrap() as usize;
    let duration = (frames - 1) as f64 / 24.0;
    let iv = intervals(&sidecar["contacts"]);
    assert!(iv[0].len() > 5 && iv[1].len() > 5, "{iv:?}");
    assert!(check_contacts(&reference, &iv, 0.0, duration, false) > 5000);
    let phase = sidecar["phase"].as_array().unwrap();
    assert_eq!(phase.len(), frames);
    assert!(phase[0].is_null() && phase.iter().filter(|p| p.is_number()).count() > frames / 2);
    // Stairs: no cycle closes within 0.5° and 1 mm; nothing is written.
    let out = dir.join("stairs");
    let glb = dir.join("stairs.glb");
    let o = cpgwalk(&["run", s(&root().join("scenarios/paper/fig12_stairs.toml")), "--out", s(&out), "--glb", s(&glb), "--loop"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--loop: no gait cycle closes"), "{err}");
    assert!(err.contains("the gait does not repeat: the ground has stairs"), "{err}");
    // trajectory.csv and the other files were already streamed into temp files when the loop
    // failed: none is left, nor the directory made for them.
    assert!(!out.exists() && !glb.exists());
    assert!(std::fs::read_dir(&dir).unwrap().flatten().all(|e| !e.file_name().to_string_lossy().contains("cpgwalk-tmp")));
    // A schedule still changing the gait: the message names the change times.
    let o = cpgwalk(&["run", s(&root().join("scenarios/paper/fig10_k_change.toml")), "--out", s(&out), "--bvh", s(&dir.join("k.bvh")), "--loop"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("[[schedule]] changes the parameters after steady_from") && err.contains("at 3 s, 6 s"), "{err}");
    let o = cpgwalk(&["run", s(&sc), "--out", s(&out), "--loop"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--loop: applies to --bvh, --glb and --contacts"));
}
