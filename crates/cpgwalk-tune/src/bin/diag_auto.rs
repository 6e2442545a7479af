//! Diagnosis of the terrain-adaptive controller on random courses: per course that is not
//! walked end to end cleanly, every riser contact (when, which foot, where the swing toe and
//! knee were, the face it met: its x, height and whether it rises, the step's tread) and the
//! longest time without a touchdown (where the walker stalled).
//!
//! `diag_auto [--first SEED] [--count N] [--preset rules|learned] [--all] [--ground] [--set "KEY = V"]...` (default:
//! the 200 held-out courses under the learned preset; `--all` also lists the clean ones,
//! `--ground` the ground's corners near each contact and the longest gap).

use cpgwalk::walker::{step, WalkerModel, WalkerState};
use cpgwalk::Compiled;
use cpgwalk_tune::courses::{self, HELD_OUT_SEEDS};
use rayon::prelude::*;
use std::process::ExitCode;

/// One riser contact's onset.
struct Contact {
    t: f64,
    foot: usize,
    toe: (f64, f64),
    knee: (f64, f64),
    stance_x: f64,
    swing_time: f64,
    /// The nearest face to the toe: x, bottom, top, rises.
    face: Option<(f64, f64, f64, bool)>,
    c: f64,
    k: f64,
}

/// What happened on one course.
struct Diagnosis {
    seed: u64,
    clean: bool,
    contacts: Vec<Contact>,
    /// Longest gap between touchdowns: its start, length, and the hip's x then.
    gap: (f64, f64, f64),
    end_x: f64,
    feature_end: f64,
    /// The ground's corners near each contact and near the longest gap (with `--ground`).
    ground: Vec<String>,
}

/// The corners of both courses within [x0, x1] (where the ground changes), as text.
fn corners(m: &WalkerModel, x0: f64, x1: f64) -> String {
    let side = |f: usize| m.terrain.course(f).points().iter().filter(|p| p.x >= x0 && p.x <= x1).map(|p| format!("({:.2},{:.3})", p.x, p.y)).collect::<Vec<_>>().join(" ");
    format!("    L: {}\n    R: {}", side(0), side(1))
}

fn nearest_face(m: &WalkerModel, foot: usize, x: f64) -> Option<(f64, f64, f64, bool)> {
    m.terrain.course(foot).faces_in(x - 0.4, x + 0.6).min_by(|a, b| (a.0 - x).abs().total_cmp(&(b.0 - x).abs()))
}

fn walk(m: &WalkerModel) -> (Vec<Contact>, (f64, f64, f64), f64) {
    let mut s = WalkerState::new(m);
    let (mut contacts, mut in_contact) = (Vec::new(), false);
    let (mut last_td, mut last_x, mut gap) = (0.0, s.hip.x, (0.0, 0.0, 0.0));
    for _ in 0..m.net.n_steps {
        step(m, &mut s);
        let ev = s.events;
        if let Some(td) = ev.touchdown {
            if td.t - last_td > gap.1 {
                gap = (last_td, td.t - last_td, last_x);
            }
            (last_td, last_x, in_contact) = (td.t, s.hip.x, false);
        }
        if ev.riser_contact && !in_contact {
            in_contact = true;
            let sw = s.swing();
            let (knee, toe) = m.body.knee_toe(s.hip, s.angles.hip[sw], s.angles.knee[sw]);
            let p = s.net.params[sw];
            contacts.push(Contact { t: s.t(m), foot: sw, toe: (toe.x, toe.y), knee: (knee.x, knee.y), stance_x: s.stance_toe.x, swing_time: s.swing_time, face: nearest_face(m, sw, toe.x), c: p.pg.c, k: p.joint.k });
        }
        if s.faulted() {
            break;
        }
    }
    let t_end = s.t(m);
    if t_end - last_td > gap.1 {
        gap = (last_td, t_end - last_td, last_x);
    }
    (contacts, gap, s.hip.x)
}

fn diagnose(seed: u64, auto: &str) -> Result<Diagnosis, String> {
    let (_, compiled) = cpgwalk::compile_scenario_toml(&courses::scenario(seed, auto)).map_err(|e| e.to_string())?;
    let Compiled::Walker(m) = compiled else { return Err("not a walker".into()) };
    let clean = courses::walk(seed, 1, auto).map_err(|e| e.to_string())?[0].clean;
    let (contacts, gap, end_x) = walk(&m);
    let end = |c: &cpgwalk::terrain::Course| c.points().windows(2).filter(|w| w[1].y != w[0].y).map(|w| w[1].x).fold(0.0, f64::max);
    let mut ground: Vec<String> = contacts.iter().map(|c| corners(&m, c.toe.0 - 0.8, c.toe.0 + 1.2)).collect();
    ground.push(corners(&m, gap.2 - 1.0, gap.2 + 1.5));
    Ok(Diagnosis { seed, clean, contacts, gap, end_x, feature_end: end(&m.terrain.left).max(end(&m.terrain.right)), ground })
}

fn print(d: &Diagnosis, ground: bool) {
    println!("seed {}: {}  hip reached x = {:.2} (features end {:.2}); longest gap without touchdown {:.2} s from t = {:.2} at hip x = {:.2}", d.seed, if d.clean { "clean" } else { "NOT CLEAN" }, d.end_x, d.feature_end, d.gap.1, d.gap.0, d.gap.2);
    for (i, c) in d.contacts.iter().enumerate() {
        let face = c.face.map_or("no face near".to_string(), |(x, lo, hi, up)| format!("face x {x:.3} {lo:.3}->{hi:.3} ({} {:.3})", if up { "up" } else { "down" }, hi - lo));
        println!("  riser contact t {:.3} foot {} swing {:.3} s  toe ({:.3}, {:.3}) knee ({:.3}, {:.3})  stance toe x {:.3}  {face}  c {:.2} k {:.1}", c.t, ["L", "R"][c.foot], c.swing_time, c.toe.0, c.toe.1, c.knee.0, c.knee.1, c.stance_x, c.c, c.k);
        if ground {
            println!("{}", d.ground[i]);
        }
    }
    if ground {
        println!("  ground near the longest gap:\n{}", d.ground[d.contacts.len()]);
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let get = |flag: &str| args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1));
    let num = |flag: &str, d: u64| get(flag).map_or(Some(d), |v| v.parse().ok());
    let (Some(first), Some(count)) = (num("--first", HELD_OUT_SEEDS), num("--count", 200)) else {
        eprintln!("error: --first and --count take whole numbers");
        return ExitCode::from(2);
    };
    let preset = get("--preset").map_or("learned", String::as_str);
    if preset != "rules" && preset != "learned" {
        eprintln!("error: --preset = {preset:?}: allowed: rules, learned");
        return ExitCode::from(2);
    }
    // `--set "key = value"` (repeatable): more `[walker.auto]` lines over the preset.
    let sets: Vec<&String> = args.iter().enumerate().filter(|(_, a)| *a == "--set").filter_map(|(i, _)| args.get(i + 1)).collect();
    let auto = sets.iter().fold(format!("preset = \"{preset}\""), |acc, l| format!("{acc}\n{l}"));
    let all = args.iter().any(|a| a == "--all");
    let ground = args.iter().any(|a| a == "--ground");
    let seeds: Vec<u64> = (first..first + count).collect();
    let ds: Vec<Result<Diagnosis, String>> = seeds.par_iter().map(|&s| diagnose(s, &auto)).collect();
    let mut bad = 0;
    for d in &ds {
        match d {
            Ok(d) if d.clean && !all => {}
            Ok(d) => {
                bad += usize::from(!d.clean);
                print(d, ground);
            }
            Err(e) => {
                bad += 1;
                println!("error: {e}");
            }
        }
    }
    println!("{bad} of {count} not clean ({preset})");
    ExitCode::SUCCESS
}
