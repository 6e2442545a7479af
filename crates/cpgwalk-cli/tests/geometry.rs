//! The walker's geometry recomputed from the points in `trajectory.csv`, for every walker
//! scenario in `scenarios/`, against the scenario's terrain built here from its `[terrain]`
//! segments (not the library's terrain code) and the body's segment lengths:
//!
//! - every segment (thighs, shanks, torso, neck, upper arms, forearms) has its length in
//!   every row, and the leg points follow from the hip and the joint angles in the same row;
//! - no toe, knee or point of a shank or thigh is below its foot's ground (beyond round-off),
//!   and the hip, neck and head are well above both grounds.
//!
//! The penetration metric of `metrics.json` reads the leg depth the ground stop itself uses;
//! this test does not, so a stop that measured the wrong thing would show here.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Deepest a leg point may be below the ground. The last-resort stop would allow 1 mm, but no
/// shipped scenario needs it: measured at most 1.3e-15 m (round-off) over all of them.
const DEPTH_TOL_M: f64 = 1e-9;
/// Segment lengths and forward kinematics agree to round-off (measured at most 3.6e-15 m).
const LENGTH_TOL_M: f64 = 1e-9;

/// A ground course as a polyline `(x, y)`, vertical faces as two points at the same x; level
/// before its first point and after its last.
struct Ground(Vec<(f64, f64)>);

impl Ground {
    /// Built from the `[terrain]` segments as docs/scenario.md defines them.
    fn new(segments: &[cpgwalk::walker_spec::SegmentSpec]) -> Ground {
        let mut p = vec![(0.0, 0.0)];
        for s in segments {
            let (x, y) = *p.last().unwrap();
            if let Some(l) = s.flat {
                p.push((x + l, y));
            } else if let Some(a) = s.slope {
                let l = s.length.unwrap();
                p.push((x + l, y + l * a.to_radians().tan()));
            } else if let Some(n) = s.stairs {
                let (rise, run) = (s.rise.unwrap(), s.run.unwrap());
                for i in 0..n {
                    let (x0, y0) = (x + i as f64 * run, y + i as f64 * rise);
                    p.push((x0, y0 + rise));
                    p.push((x0 + run, y0 + rise));
                }
            } else if let Some(pts) = &s.profile {
                p.extend(pts.iter().map(|[dx, dy]| (x + dx, y + dy)));
            } else {
                panic!("unknown segment {s:?}");
            }
        }
        Ground(p)
    }

    /// The ground height at `x`: on a vertical face the lower of its two heights (a point on
    /// the face itself is not in the ground), elsewhere the polyline.
    fn height(&self, x: f64) -> f64 {
        let p = &self.0;
        if x <= p[0].0 {
            return p[0].1;
        }
        let mut h = f64::INFINITY;
        let mut found = false;
        for w in p.windows(2) {
            let ((x0, y0), (x1, y1)) = (w[0], w[1]);
            if x < x0 || x > x1 {
                continue;
            }
            found = true;
            let y = if x1 == x0 { y0.min(y1) } else { y0 + (y1 - y0) * (x - x0) / (x1 - x0) };
            h = h.min(y);
        }
        if found {
            h
        } else {
            p[p.len() - 1].1
        }
    }
}

/// The columns of a trajectory.csv by name (`stance` as 0 for `l`, 1 for `r`).
struct Csv {
    names: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Csv {
    fn read(path: &Path) -> Csv {
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines = text.lines();
        let names: Vec<String> = lines.next().unwrap().split(',').map(str::to_string).collect();
        let rows = lines
            .map(|l| {
                l.split(',')
                    .map(|v| match v {
                        "l" => 0.0,
                        "r" => 1.0,
                        v => v.parse::<f64>().unwrap_or_else(|e| panic!("{}: {v:?}: {e}", path.display())),
                    })
                    .collect()
            })
            .collect();
        Csv { names, rows }
    }
    fn col(&self, name: &str) -> usize {
        self.names.iter().position(|n| n == name).unwrap_or_else(|| panic!("no column {name}"))
    }
}

fn walker_scenarios() -> Vec<PathBuf> {
    let mut out = Vec::new();
    for dir in ["paper", "terrain", "networks"] {
        let Ok(entries) = std::fs::read_dir(root().join("scenarios").join(dir)) else { continue };
        for e in entries {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "toml") && std::fs::read_to_string(&p).unwrap().lines().any(|l| l.trim() == "[walker]") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// What one scenario's check measured.
#[derive(Default)]
struct Found {
    rows: usize,
    worst_length: f64,
    worst_fk: f64,
    deepest_leg: f64,
    lowest_upper: f64,
}

type Point = (usize, usize);

/// Checks one scenario's trajectory; returns the measurements, panics with the row on failure.
fn check(scenario: &Path, csv: &Csv) -> Found {
    let text = std::fs::read_to_string(scenario).unwrap();
    let spec = cpgwalk::parse_toml(&text).unwrap();
    let terrain = spec.terrain.clone().unwrap_or_default();
    let (left, right) = match (&terrain.course, &terrain.left, &terrain.right) {
        (Some(c), _, _) => (c.clone(), c.clone()),
        (None, Some(l), Some(r)) => (l.course.clone(), r.course.clone()),
        _ => (Vec::new(), Vec::new()),
    };
    let grounds = [Ground::new(&left), Ground::new(&right)];
    let body = spec.walker.as_ref().and_then(|w| w.body).unwrap_or_default();
    let thigh = body.thigh.unwrap_or(0.45);
    let shank = body.shank.unwrap_or(0.45);
    let lengths = [
        ("hip", "knee_l", thigh),
        ("hip", "knee_r", thigh),
        ("knee_l", "toe_l", shank),
        ("knee_r", "toe_r", shank),
        ("hip", "neck", body.torso.unwrap_or(0.60)),
        ("neck", "head", body.neck.unwrap_or(0.15)),
        ("neck", "elbow_l", body.upper_arm.unwrap_or(0.30)),
        ("neck", "elbow_r", body.upper_arm.unwrap_or(0.30)),
        ("elbow_l", "hand_l", body.forearm.unwrap_or(0.28)),
        ("elbow_r", "hand_r", body.forearm.unwrap_or(0.28)),
    ];
    let pt = |n: &str| -> Point { (csv.col(&format!("{n}_x")), csv.col(&format!("{n}_y"))) };
    let label = scenario.strip_prefix(root()).unwrap_or(scenario).display().to_string();
    let mut f = Found { rows: csv.rows.len(), lowest_upper: f64::INFINITY, ..Found::default() };
    let t = csv.col("t");
    for row in &csv.rows {
        let at = |p: Point| (row[p.0], row[p.1]);
        for (a, b, l) in lengths {
            let (pa, pb) = (at(pt(a)), at(pt(b)));
            let d = ((pa.0 - pb.0).powi(2) + (pa.1 - pb.1).powi(2)).sqrt();
            f.worst_length = f.worst_length.max((d - l).abs());
            assert!((d - l).abs() < LENGTH_TOL_M, "{label} t = {}: {a}–{b} is {d} m long, not {l}", row[t]);
        }
        let hip = at(pt("hip"));
        for (side, ground) in [("l", &grounds[0]), ("r", &grounds[1])] {
            // Forward kinematics from the joint angles: angles from the downward vertical,
            // + forward; the knee column is flexion, which turns the shank back.
            let (a, k) = (row[csv.col(&format!("hip_{side}"))], row[csv.col(&format!("knee_{side}"))]);
            let knee = at(pt(&format!("knee_{side}")));
            let toe = at(pt(&format!("toe_{side}")));
            let knee_fk = (hip.0 + thigh * a.sin(), hip.1 - thigh * a.cos());
            let toe_fk = (knee.0 + shank * (a - k).sin(), knee.1 - shank * (a - k).cos());
            let fk = (knee.0 - knee_fk.0).hypot(knee.1 - knee_fk.1).max((toe.0 - toe_fk.0).hypot(toe.1 - toe_fk.1));
            f.worst_fk = f.worst_fk.max(fk);
            assert!(fk < LENGTH_TOL_M, "{label} t = {}: leg {side} points are {fk} m from the joint angles' forward kinematics", row[t]);
            // Every point of the thigh and shank, 32 per segment, against this foot's ground.
            for (p, q) in [(hip, knee), (knee, toe)] {
                for i in 0..=32 {
                    let u = i as f64 / 32.0;
                    let (x, y) = (p.0 + u * (q.0 - p.0), p.1 + u * (q.1 - p.1));
                    let depth = ground.height(x) - y;
                    f.deepest_leg = f.deepest_leg.max(depth);
                    assert!(depth <= DEPTH_TOL_M, "{label} t = {}: leg {side} point ({x}, {y}) is {depth} m below the ground", row[t]);
                }
            }
        }
        for n in ["hip", "neck", "head"] {
            let (x, y) = at(pt(n));
            let above = y - grounds[0].height(x).max(grounds[1].height(x));
            f.lowest_upper = f.lowest_upper.min(above);
            assert!(above > 0.3, "{label} t = {}: {n} only {above} m above the ground", row[t]);
        }
    }
    f
}

#[test]
fn every_walker_trajectory_has_its_segment_lengths_and_stays_out_of_the_ground() {
    let scenarios = walker_scenarios();
    assert!(scenarios.len() >= 12, "only {} walker scenarios found", scenarios.len());
    let dir = std::env::temp_dir().join(format!("cpgwalk-geometry-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for s in &scenarios {
        let out = dir.join(s.file_stem().unwrap());
        let o = Command::new(env!("CARGO_BIN_EXE_cpgwalk")).arg("run").arg(s).arg("--out").arg(&out).arg("--quiet").output().unwrap();
        assert!(o.status.success(), "{}: {}", s.display(), String::from_utf8_lossy(&o.stderr));
        let csv = Csv::read(&out.join("trajectory.csv"));
        let f = check(s, &csv);
        eprintln!(
            "{}: {} rows, segment lengths within {:.1e} m, FK within {:.1e} m, deepest leg point {:.2e} m, hip/neck/head at least {:.3} m up",
            s.file_stem().unwrap().to_string_lossy(),
            f.rows,
            f.worst_length,
            f.worst_fk,
            f.deepest_leg,
            f.lowest_upper
        );
        assert!(f.rows > 100, "{}: only {} rows", s.display(), f.rows);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_ground_built_here_matches_the_docs() {
    use cpgwalk::walker_spec::SegmentSpec;
    let flat = |l| SegmentSpec { flat: Some(l), ..SegmentSpec::default() };
    let stairs = SegmentSpec { stairs: Some(2), rise: Some(0.15), run: Some(0.3), ..SegmentSpec::default() };
    let slope = SegmentSpec { slope: Some(45.0), length: Some(1.0), ..SegmentSpec::default() };
    let g = Ground::new(&[flat(1.0), stairs, slope]);
    assert_eq!(g.height(-1.0), 0.0);
    assert_eq!(g.height(0.5), 0.0);
    assert_eq!(g.height(1.0), 0.0); // on the first riser: the lower height
    assert_eq!(g.height(1.1), 0.15);
    assert_eq!(g.height(1.3), 0.15); // on the second riser
    assert_eq!(g.height(1.4), 0.30);
    assert!((g.height(2.1) - 0.80).abs() < 1e-12); // 45° up from (1.6, 0.3)
    assert!((g.height(9.0) - 1.30).abs() < 1e-12); // level after the end
}

#[test]
fn the_check_finds_a_point_in_the_ground_and_a_stretched_segment() {
    let s = root().join("scenarios/terrain/stairs_up.toml");
    let out = std::env::temp_dir().join(format!("cpgwalk-geometry-bad-{}", std::process::id()));
    let o = Command::new(env!("CARGO_BIN_EXE_cpgwalk")).arg("run").arg(&s).arg("--out").arg(&out).arg("--quiet").output().unwrap();
    assert!(o.status.success());
    let csv = Csv::read(&out.join("trajectory.csv"));
    let _ = std::fs::remove_dir_all(&out);
    // The whole body 5 cm lower in one row: a toe is in the ground, lengths unchanged.
    let mut sunk = Csv { names: csv.names.clone(), rows: csv.rows.clone() };
    let j = sunk.rows.len() / 2;
    for n in ["hip_y", "knee_l_y", "toe_l_y", "knee_r_y", "toe_r_y", "neck_y", "head_y", "elbow_l_y", "elbow_r_y", "hand_l_y", "hand_r_y"] {
        let c = sunk.col(n);
        sunk.rows[j][c] -= 0.05;
    }
    let r = std::panic::catch_unwind(|| check(&s, &sunk));
    assert!(r.is_err(), "a body pushed into the ground passed the check");
    // A shank 1 µm too long.
    let mut long = Csv { names: csv.names.clone(), rows: csv.rows.clone() };
    let c = long.col("toe_r_y");
    long.rows[j][c] -= 1e-6;
    let r = std::panic::catch_unwind(|| check(&s, &long));
    assert!(r.is_err(), "a stretched shank passed the check");
    // The unchanged trajectory passes.
    check(&s, &csv);
}
