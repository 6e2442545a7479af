//! Live control (`cpgwalk::Sim`): a live change equals the scenario entry that records it,
//! changes are validated like a scenario file and leave nothing changed on error, and live
//! gait, control and terrain changes act on the running walk.

use cpgwalk::Sim;

const FLAT: &str = "duration = 12.0\n[walker]\nc = 1.0\nk = 5.0\nb = 1.0\n";

/// The row after each of `n` steps; `each(sim, i)` runs before step `i`, between the rows
/// of times `i·dt` and `(i+1)·dt`.
fn rows(sim: &mut Sim, n: u64, each: impl FnMut(&mut Sim, u64)) -> Vec<f64> {
    rows_at(sim, n, false, each)
}

/// As [`rows`], or, with `before`, the row at time `i·dt` taken after `each` (a row reports
/// the disturbance acting on the coming step, so a push shows in the row of its start time).
fn rows_at(sim: &mut Sim, n: u64, before: bool, mut each: impl FnMut(&mut Sim, u64)) -> Vec<f64> {
    let mut all = Vec::new();
    let mut row = Vec::new();
    for i in 0..n {
        each(sim, i);
        if before {
            sim.row(&mut row);
            all.extend_from_slice(&row);
        }
        sim.step(1);
        if !before {
            sim.row(&mut row);
            all.extend_from_slice(&row);
        }
    }
    all
}

#[test]
fn live_set_equals_schedule_step_change() {
    let n = 6000;
    let mut live = Sim::from_toml(FLAT).unwrap();
    let a = rows(&mut live, n, |s, i| {
        if i == 3000 {
            s.set("*", "c", 1.4).unwrap();
        }
        if i == 4500 {
            s.set("hips", "k", 7.0).unwrap();
        }
    });
    let text = format!("{FLAT}[[schedule]]\nat = 3.0\ntarget = \"*\"\nset = {{ c = 1.4 }}\n[[schedule]]\nat = 4.5\ntarget = \"hips\"\nset = {{ k = 7.0 }}\n");
    let mut scheduled = Sim::from_toml(&text).unwrap();
    let b = rows(&mut scheduled, n, |_, _| {});
    assert_eq!(a.len(), b.len());
    let first = a.iter().zip(&b).position(|(x, y)| x.to_bits() != y.to_bits());
    assert_eq!(first, None, "live and scheduled runs differ (first differing value at {first:?})");
    // And the change did something.
    let mut plain = Sim::from_toml(FLAT).unwrap();
    let c = rows(&mut plain, n, |_, _| {});
    assert_ne!(a, c);
}

#[test]
fn live_push_equals_disturbance() {
    let n = 5000;
    let mut live = Sim::from_toml(FLAT).unwrap();
    let a = rows_at(&mut live, n, true, |s, i| {
        if i == 2500 {
            s.push("hips", 1.5, 0.2).unwrap();
        }
    });
    let text = format!("{FLAT}[[disturbance]]\ntarget = \"hips\"\nstart = 2.5\nend = 2.7\nvalue = 1.5\n");
    let mut dist = Sim::from_toml(&text).unwrap();
    let b = rows_at(&mut dist, n, true, |_, _| {});
    let first = a.iter().zip(&b).position(|(x, y)| x.to_bits() != y.to_bits());
    assert_eq!(first, None, "live push and disturbance differ (row {:?})", first.map(|i| i / live.columns().len()));
    let mut plain = Sim::from_toml(FLAT).unwrap();
    assert_ne!(a, rows(&mut plain, n, |_, _| {}));
}

#[test]
fn network_sim_matches_batch_run() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/networks/biped4.toml")).unwrap();
    let mut sim = Sim::from_toml(&text).unwrap();
    assert!(!sim.is_walker());
    let (_s, model) = cpgwalk::compile_toml(&text).unwrap();
    let mut state = cpgwalk::State::new(&model);
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for _ in 0..2000 {
        sim.step(1);
        cpgwalk::step(&model, &mut state);
    }
    sim.row(&mut a);
    cpgwalk::run::push_row(&model, &state, &mut b);
    assert_eq!(a, b);
    assert_eq!(sim.columns(), cpgwalk::run::columns(&model));
}

#[test]
fn bad_changes_are_rejected_and_change_nothing() {
    let mut sim = Sim::from_toml(FLAT).unwrap();
    sim.step(100);
    let before = sim.net_state().params.clone();
    let msg = |r: Result<(), cpgwalk::ScenarioError>| r.unwrap_err().to_string();
    let e = msg(sim.set("*", "c", f64::NAN));
    assert!(e.contains("c") && e.contains("NaN") && e.contains("0 to 10"), "{e}");
    let e = msg(sim.set("*", "c", 11.0));
    assert!(e.contains("out of range"), "{e}");
    let e = msg(sim.set("*", "q", 1.0));
    assert!(e.contains("param") && e.contains("\"q\""), "{e}");
    let e = msg(sim.set("LX", "c", 1.0));
    assert!(e.contains("LX") && e.contains("LH"), "{e}");
    // Stiff enough to make dt = 1 ms unstable.
    let e = msg(sim.set("LH", "b", 900.0));
    assert!(e.contains("unstable") && e.contains("LH.b"), "{e}");
    let e = msg(sim.push("hips", f64::INFINITY, 0.1));
    assert!(e.contains("value"), "{e}");
    let e = msg(sim.set_gait("k_f", 7.0));
    assert!(e.contains("walker.gait.k_f") && e.contains("0 to 2"), "{e}");
    let e = msg(sim.set_gait("kf", 0.3));
    assert!(e.contains("walker.gait.kf") && e.contains("unknown"), "{e}");
    let e = msg(sim.set_gait("preroll", 1.0));
    assert!(e.contains("preroll"), "{e}");
    let e = msg(sim.set_control("fast"));
    assert!(e.contains("walker.control") && e.contains("\"fast\""), "{e}");
    let e = msg(sim.set_terrain_toml("[terrain]\ncourse = [ { slope = 45.0, length = 2.0 } ]\n"));
    assert!(e.contains("terrain.course[0].slope") && e.contains("-30 to 30"), "{e}");
    let e = msg(sim.set_terrain_toml("[terrain]\ncourse = [ { flat = 1.0, bumps = 3 } ]\n"));
    assert!(e.contains("bumps"), "{e}");
    assert_eq!(sim.net_state().params, before);
    assert_eq!(sim.spec().walker.as_ref().unwrap().gait, None);
    assert!(sim.spec().terrain.is_none());
    // Network scenarios have no gait.
    let mut net = Sim::from_toml("duration = 1.0\n[[oscillator]]\nname = \"a\"\n").unwrap();
    assert!(msg(net.set_gait("k_f", 0.3)).contains("network"));
}

#[test]
fn auto_control_owns_c_k_b() {
    let mut sim = Sim::from_toml(FLAT).unwrap();
    sim.set("*", "c", 1.2).unwrap();
    sim.set_control("auto").unwrap();
    let e = sim.set("*", "c", 1.3).unwrap_err().to_string();
    assert!(e.contains("auto"), "{e}");
    sim.set("*", "T1", 0.06).unwrap();
    // Auto moves c back toward its flat value 1.0 with its time constant.
    sim.step(3000);
    let c = sim.get("LH", "c").unwrap();
    assert!((c - 1.0).abs() < 0.01, "auto c on flat ground after 3 s: {c}");
    sim.set_control("manual").unwrap();
    sim.set("*", "c", 1.3).unwrap();
    assert_eq!(sim.get("RS", "c").unwrap(), 1.3);
}

#[test]
fn gait_stats_follow_the_walk_and_live_c_lengthens_steps() {
    let mut sim = Sim::from_toml(FLAT).unwrap();
    sim.step(5000);
    let s1 = sim.gait_stats();
    assert_eq!(s1.steps, cpgwalk::live::STATS_STEPS);
    assert!((90.0..150.0).contains(&s1.cadence), "{s1:?}");
    assert!(s1.speed > 0.5 && s1.step_length > 0.3, "{s1:?}");
    sim.set("*", "c", 1.5).unwrap();
    sim.step(5000);
    let s2 = sim.gait_stats();
    assert!(s2.step_length > s1.step_length * 1.1, "c 1.0 → 1.5: step {} → {}", s1.step_length, s2.step_length);
    assert!(!sim.faulted() && sim.fault().is_none());
}

#[test]
fn live_terrain_and_gait_changes_act_on_the_walk() {
    let mut sim = Sim::from_toml(FLAT).unwrap();
    sim.step(3000);
    let x = |s: &Sim| {
        let mut r = Vec::new();
        s.row(&mut r);
        (r[1], r[2])
    };
    let (x0, y0) = x(&sim);
    // A 5° uphill starting just ahead of the walker.
    let start = x0 + 0.5;
    sim.set_terrain_toml(&format!("[terrain]\ncourse = [ {{ flat = {start} }}, {{ slope = 5.0, length = 20.0 }} ]\n")).unwrap();
    sim.step(6000);
    let (x1, y1) = x(&sim);
    assert!(x1 > x0 + 3.0, "walked on: {x0} → {x1}");
    let expect = (x1 - start) * 5f64.to_radians().tan();
    assert!((y1 - y0 - expect).abs() < 0.15, "hip rose {} on a slope that rose {expect}", y1 - y0);
    // A gait rule changed live shows in the knee flexion.
    let mut a = Sim::from_toml(FLAT).unwrap();
    let mut b = Sim::from_toml(FLAT).unwrap();
    a.step(2000);
    b.step(2000);
    b.set_gait("k_f", 0.5).unwrap();
    assert_eq!(b.spec().walker.as_ref().unwrap().gait.unwrap().k_f, Some(0.5));
    let knee_max = |s: &mut Sim| {
        let mut m: f64 = 0.0;
        let mut r = Vec::new();
        let j = s.columns().iter().position(|c| c == "knee_l").unwrap();
        for _ in 0..2000 {
            s.step(1);
            s.row(&mut r);
            m = m.max(r[j]);
        }
        m
    };
    let (ka, kb) = (knee_max(&mut a), knee_max(&mut b));
    assert!(kb > ka + 0.05, "k_f 0.35 → 0.5: peak knee flexion {ka} → {kb}");
}

#[test]
fn reset_restarts_the_same_walk() {
    let mut sim = Sim::from_toml(FLAT).unwrap();
    let a = rows(&mut sim, 1500, |_, _| {});
    sim.set("*", "c", 1.3).unwrap();
    sim.push("LH", 1.0, 0.5).unwrap();
    sim.step(500);
    sim.reset();
    assert_eq!(sim.t(), 0.0);
    assert_eq!(sim.get("LH", "c").unwrap(), 1.0);
    let b = rows(&mut sim, 1500, |_, _| {});
    assert_eq!(a, b);
}

#[test]
fn the_session_scenario_replays_live_changes_of_a_network() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/networks/biped4.toml")).unwrap();
    let mut sim = Sim::from_toml(&text).unwrap();
    sim.step(1500);
    sim.set("LH,RH", "c", 1.3).unwrap();
    sim.push("*", 0.5, 0.1).unwrap();
    sim.step(700);
    assert!(sim.set("*", "c", 99.0).is_err(), "a refused change is not recorded");
    sim.step(300);
    assert_eq!(sim.session().sets.len(), 1);
    assert_eq!(sim.session().pushes.len(), 1);
    assert!(sim.session().exact());
    let saved = sim.session_scenario();
    assert_eq!(saved.duration, 2500.0 * sim.net_model().dt);
    let mut replay = Sim::from_spec(saved).unwrap();
    replay.step(2500);
    let (mut a, mut b) = (Vec::new(), Vec::new());
    sim.row(&mut a);
    replay.row(&mut b);
    assert_eq!(a, b, "the replay ends where the live session is");
    // The TOML text is the same scenario.
    let again = Sim::from_toml(&sim.session_toml()).unwrap();
    assert_eq!(again.spec(), &sim.session_scenario());
    // Without the live changes the walk differs (the test can fail).
    let mut plain = Sim::from_toml(&text).unwrap();
    plain.step(2500);
    plain.row(&mut b);
    assert_ne!(a, b);
    sim.reset();
    assert!(sim.session().sets.is_empty() && sim.session().pushes.is_empty());
}

#[test]
fn rows_follow_the_layout() {
    use cpgwalk::layout::{Group, POINTS};
    let mut sim = Sim::from_toml(FLAT).unwrap();
    sim.step(1234);
    let layout = sim.layout();
    let mut row = Vec::new();
    sim.row(&mut row);
    assert_eq!(row.len(), layout.len());
    let Sim::Walker { model, state, .. } = &sim else { panic!("a walker") };
    let p = state.pose(model);
    let at = |n: &str| row[layout.index(n).unwrap()];
    assert_eq!((at("hip_x"), at("hip_y")), (p.hip.x, p.hip.y));
    assert_eq!((at("head_x"), at("head_y")), (p.head.x, p.head.y));
    assert_eq!((at("hand_r_x"), at("toe_l_y")), (p.hand[1].x, p.toe[0].y));
    assert_eq!(at("stance"), state.stance as f64);
    assert_eq!(at("hip_l"), state.angles.hip[0]);
    assert_eq!(at("LH.c"), sim.get("LH", "c").unwrap());
    assert_eq!(layout.group(Group::Points).len(), 2 * POINTS.len());
    // The pose is the points, then the contact flags, in the layout's order.
    let pose: Vec<f64> = layout.pose_indices().iter().map(|&i| row[i]).collect();
    assert_eq!(&pose[..2 * POINTS.len()], &row[layout.group(Group::Points)]);
    assert_eq!(pose[2 * POINTS.len()..], [at("contact_l"), at("contact_r")]);
    // A network's row: t and the PG columns.
    let net = Sim::from_toml("duration = 1.0\n[[oscillator]]\nname = \"a\"\n").unwrap();
    assert_eq!(net.layout().names(), ["t", "a.x1", "a.x2", "a.v1", "a.v2", "a.out", "a.theta", "a.omega", "a.f"]);
    assert!(net.layout().pose.is_empty());
}

#[test]
fn one_cadence_formula() {
    use cpgwalk::walker_run::cadence_spm;
    assert_eq!(cadence_spm(1, 1.0), None);
    assert_eq!(cadence_spm(3, 0.0), None);
    assert_eq!(cadence_spm(7, 3.0), Some(120.0));
    let mut sim = Sim::from_toml(FLAT).unwrap();
    sim.step(8000);
    let g = sim.gait_stats();
    assert!(g.steps >= 2 && g.cadence > 60.0 && g.cadence < 200.0, "{g:?}");
}
