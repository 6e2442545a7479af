//! Gait timing of a walker measured from the points of its trajectory (issue 10). Today's
//! walker is point-footed (the toe is the shank's end): this measures where it stands against
//! the human values (both feet down about 20 % of the cycle, each foot about 60 %).

use cpgwalk::gait_timing::timing;
use cpgwalk::walker_run::run_walker;
use cpgwalk::Compiled;

fn run(path: &str) -> cpgwalk::walker_run::WalkerRun {
    let text = std::fs::read_to_string(format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let (_s, c) = cpgwalk::compile_scenario_toml(&text).unwrap();
    let Compiled::Walker(m) = c else { panic!("not a walker") };
    run_walker(&m, |_, _| {}).unwrap()
}

/// Which feet are down in each row of a run by the one contact rule (`gait_timing`: a heel
/// or toe within 5 mm of the ground and at rest), read off the trajectory's points.
fn contacts(r: &cpgwalk::walker_run::WalkerRun, ground: impl Fn(usize, f64) -> f64) -> Vec<[bool; 2]> {
    let frames = cpgwalk::human::frames(&cpgwalk::Layout::walker(), &r.data).unwrap();
    cpgwalk::human::contacts(&frames, ground)
}

#[test]
fn timing_from_the_points_of_a_flat_walk() {
    let r = run("scenarios/paper/fig08_flat_arms.toml");
    let col = |n: &str| r.column(n).unwrap();
    let (t, flag) = (col("t"), [col("contact_l"), col("contact_r")]);
    let steady: Vec<usize> = (0..t.len()).filter(|&i| t[i] >= 2.0).collect();
    assert!(steady.len() > 1000, "{} steady samples", steady.len());
    let all = contacts(&r, |_, _| 0.0);
    let points: Vec<[bool; 2]> = steady.iter().map(|&i| all[i]).collect();
    let m = timing(points.iter().copied()).unwrap();
    // The measure reads the points: the stance foot (the model's flag) is on the ground in
    // every sample, and the two agree in nearly all (a swing toe grazing the ground is the
    // difference).
    let mut agree = 0;
    for (k, &i) in steady.iter().enumerate() {
        for f in 0..2 {
            if flag[f][i] == 1.0 {
                assert!(points[k][f], "t = {}: stance foot {f} not on the ground by its points", t[i]);
            }
            agree += (points[k][f] == (flag[f][i] == 1.0)) as usize;
        }
    }
    let agreement = agree as f64 / (2 * steady.len()) as f64;
    eprintln!("flat, point feet: double support {:.3}, stance l {:.3} r {:.3}, flight {:.3}, flag agreement {agreement:.3}", m.double_support, m.stance[0], m.stance[1], m.flight);
    assert!(agreement >= 0.9, "{agreement}");
    assert_eq!(m.flight, 0.0, "a walker always has a foot on the ground");
}

fn run_text(text: &str) -> cpgwalk::walker_run::WalkerRun {
    let (_s, c) = cpgwalk::compile_scenario_toml(text).unwrap();
    let Compiled::Walker(m) = c else { panic!("not a walker") };
    run_walker(&m, |_, _| {}).unwrap()
}

/// The Fig. 8 flat walk with `[walker.body] feet = true`.
fn flat_with_feet() -> cpgwalk::walker_run::WalkerRun {
    let base = std::fs::read_to_string(format!("{}/../../scenarios/paper/fig08_flat_arms.toml", env!("CARGO_MANIFEST_DIR"))).unwrap();
    run_text(&with_feet(&base))
}

/// A scenario's text with feet: a paper scenario's explicit `feet = false` turned on, or (a
/// scenario without a `[walker.body]` table) the table added.
fn with_feet(base: &str) -> String {
    if base.contains("feet = false") {
        base.replace("feet = false", "feet = true")
    } else {
        format!("{base}\n[walker.body]\nfeet = true\n")
    }
}

/// Which of a stance foot's points are on the (flat) ground: heel, toe.
fn down(heel_y: f64, toe_y: f64) -> (bool, bool) {
    (heel_y.abs() <= 1e-6, toe_y.abs() <= 1e-6)
}

#[test]
fn with_feet_the_stance_foot_rolls_heel_flat_toe_and_its_carrying_point_never_slides() {
    let r = flat_with_feet();
    let col = |n: &str| r.column(n).unwrap();
    let (t, stance) = (col("t"), col("stance"));
    let heel = [[col("heel_l_x"), col("heel_l_y")], [col("heel_r_x"), col("heel_r_y")]];
    let toe = [[col("toe_l_x"), col("toe_l_y")], [col("toe_r_x"), col("toe_r_y")]];
    let ankle_y = [col("ankle_l_y"), col("ankle_r_y")];
    let mut phases = [0usize; 3];
    let mut rolls_in_order = 0;
    let mut last_phase = 0;
    for i in 1..t.len() {
        let f = stance[i] as usize;
        // No point of either foot in the ground; the ankle above the sole.
        for g in 0..2 {
            assert!(heel[g][1][i] >= -1e-9 && toe[g][1][i] >= -1e-9, "t = {}: foot {g} in the ground", t[i]);
            assert!(ankle_y[g][i] > 0.05, "t = {}: ankle {g} at {}", t[i], ankle_y[g][i]);
        }
        let (h, o) = down(heel[f][1][i], toe[f][1][i]);
        assert!(h || o, "t = {}: the stance foot {f} has no point on the ground", t[i]);
        let phase = match (h, o) { (true, false) => 0, (true, true) => 1, _ => 2 };
        phases[phase] += 1;
        if stance[i - 1] as usize == f {
            // Same stance: the phases only go forward, and the point that carries stays put.
            assert!(phase >= last_phase, "t = {}: roll went back from {last_phase} to {phase}", t[i]);
            let (hp, op) = down(heel[f][1][i - 1], toe[f][1][i - 1]);
            let moved = |p: &[Vec<f64>; 2]| ((p[0][i] - p[0][i - 1]).powi(2) + (p[1][i] - p[1][i - 1]).powi(2)).sqrt();
            if h && hp {
                assert!(moved(&heel[f]) < 1e-9, "t = {}: the heel slid {}", t[i], moved(&heel[f]));
            } else if o && op {
                assert!(moved(&toe[f]) < 1e-9, "t = {}: the toe slid {}", t[i], moved(&toe[f]));
            }
        } else {
            // A new stance starts with a heel strike; the last one ended on its toe.
            assert_eq!(phase, 0, "t = {}: the landing foot is not on its heel", t[i]);
            rolls_in_order += (last_phase == 2) as usize;
        }
        last_phase = phase;
    }
    eprintln!("feet, flat: stance samples on the heel {} flat {} on the toe {}; {rolls_in_order} stances ended on the toe", phases[0], phases[1], phases[2]);
    assert!(phases.iter().all(|&n| n > 100), "{phases:?}");
    assert!(rolls_in_order >= 10, "{rolls_in_order}");
}

/// Slopes (Fig. 11 uphill at c = 1.5, 5° downhill), rough ground, stairs down, the random
/// course (seed 7) and the mixed course with feet (it stalled at 5.0 m, then 6.1 m, before the
/// stairs wait and the touchdown measured from the stance foot's pivot and ankle): walked through without a stall, no backward travel (10 µm a step), no heel, toe or ankle more than 1 mm in the ground (read off the points
/// against the scenario's own terrain), and the stance foot's carrying point never slides.
#[test]
fn with_feet_slopes_and_rough_ground_stay_clean() {
    for path in ["scenarios/paper/fig11_slope_c15.toml", "scenarios/terrain/downhill_5deg.toml", "scenarios/terrain/rough.toml", "scenarios/terrain/stairs_down.toml", "scenarios/terrain/random_course.toml", "scenarios/terrain/mixed_course.toml"] {
        let base = std::fs::read_to_string(format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR"))).unwrap();
        let (_s, c) = cpgwalk::compile_scenario_toml(&with_feet(&base)).unwrap();
        let Compiled::Walker(m) = c else { panic!("not a walker") };
        let r = run_walker(&m, |_, _| {}).unwrap();
        let col = |n: &str| r.column(n).unwrap();
        let mut deepest = f64::NEG_INFINITY;
        for (f, side) in ["l", "r"].iter().enumerate() {
            let course = m.terrain.course(f);
            for p in ["heel", "toe", "ankle"] {
                let (x, y) = (col(&format!("{p}_{side}_x")), col(&format!("{p}_{side}_y")));
                deepest = x.iter().zip(&y).map(|(x, y)| course.height(*x) - y).fold(deepest, f64::max);
            }
        }
        eprintln!("{path} with feet: deepest foot point {deepest:.4} m, {} steps, slip {:.1e} m, distance {:.2} m", r.metrics.steps.len(), r.metrics.max_stance_slip_m, r.metrics.distance_m);
        assert!(deepest <= 1e-3, "{path}: a foot point {deepest} m in the ground");
        assert!(!r.metrics.stalled && r.metrics.distance_m > 3.0, "{path}: stalled");
        assert!(r.metrics.max_stance_slip_m < 1e-9, "{path}: slip {}", r.metrics.max_stance_slip_m);
        // Regression: the slope under a flat foot from 3 fixed passes left its toe, pinned at
        // heel off, 5 nm in a 5° slope; now round-off, as with point feet.
        assert!(r.metrics.max_penetration_m < 1e-9, "{path}: penetration {}", r.metrics.max_penetration_m);
        // Regression: 4 fixed stance passes let the hip slide back up to 7.5 mm in a step;
        // then placing the foot once more after the solve moved the hip back by the solve's
        // residual (1-40 nm on flat ground, up to 3 µm on stairs). Now round-off, as with point feet.
        assert!(r.metrics.max_backward_travel_m_per_step < 1e-9, "{path}: backward {}", r.metrics.max_backward_travel_m_per_step);
    }
}

/// Double support with feet on flat ground, from the points, by the one contact rule (a heel
/// or toe within 5 mm of the ground and at rest). People (issue 10): both feet down 16–28 % of
/// the time, each foot 58–64 %. Reached since the terminal swing's knee (docs/feet.md): 17.3 %
/// and 58.4–59.0 % (was 10.1 % and 55 %; point feet 0.4 % and 50 %). The rule counts the trailing toe exactly while it is pinned: it
/// agrees with the points lying on the ground (within 1 µm), so a toe skimming the ground after
/// toe off is not double support. While the trailing foot is down its toe does not move.
#[test]
fn with_feet_the_trailing_foot_stays_down_into_double_support() {
    let r = flat_with_feet();
    let col = |n: &str| r.column(n).unwrap();
    let (t, stance) = (col("t"), col("stance"));
    let heel_y = [col("heel_l_y"), col("heel_r_y")];
    let toe = [[col("toe_l_x"), col("toe_l_y")], [col("toe_r_x"), col("toe_r_y")]];
    let flag = [col("contact_l"), col("contact_r")];
    let steady: Vec<usize> = (0..t.len()).filter(|&i| t[i] >= 2.0).collect();
    let all = contacts(&r, |_, _| 0.0);
    let points: Vec<[bool; 2]> = steady.iter().map(|&i| all[i]).collect();
    let on_it: Vec<[bool; 2]> = steady.iter().map(|&i| [0, 1].map(|f| heel_y[f][i].min(toe[f][1][i]) <= 1e-6)).collect();
    let m = timing(points.iter().copied()).unwrap();
    let lying = timing(on_it.iter().copied()).unwrap();
    eprintln!("flat, feet: double support {:.3} (lying within 1 µm: {:.3}), stance l {:.3} r {:.3}, flight {:.3}", m.double_support, lying.double_support, m.stance[0], m.stance[1], m.flight);
    assert_eq!(m.flight, 0.0);
    assert!((0.16..=0.28).contains(&m.double_support), "double support {}", m.double_support);
    for f in 0..2 {
        assert!((0.58..=0.64).contains(&m.stance[f]), "foot {f} down {}", m.stance[f]);
    }
    let same = points.iter().zip(&on_it).filter(|(a, b)| a == b).count();
    assert!(same as f64 >= 0.99 * steady.len() as f64, "the rule and the points lying on the ground agree in {same} of {}", steady.len());
    // The model's contact flags say the same as the points.
    let agree = steady.iter().zip(&points).filter(|(&i, p)| (0..2).all(|f| p[f] == (flag[f][i] == 1.0))).count();
    assert!(agree as f64 >= 0.97 * steady.len() as f64, "{agree} of {}", steady.len());
    // The trailing (non-stance) foot down on its toe: the toe stays where it is.
    let mut trailing = 0;
    for w in steady.windows(2) {
        let (a, b) = (w[0], w[1]);
        let f = 1 - stance[b] as usize;
        if stance[a] == stance[b] && flag[f][a] == 1.0 && flag[f][b] == 1.0 {
            trailing += 1;
            let d = ((toe[f][0][b] - toe[f][0][a]).powi(2) + (toe[f][1][b] - toe[f][1][a]).powi(2)).sqrt();
            assert!(d < 1e-9, "t = {}: the trailing toe slid {d}", t[b]);
        }
    }
    assert!(trailing > 100, "{trailing} trailing samples");
}

/// The flat-ground measures of issue 10, each computed from the trajectory's points (never
/// the model's own angle columns): a foot is down by the one contact rule (`gait_timing`);
/// angles are those of the segments between the points.
struct FlatGait {
    double_support: f64,
    stance: [f64; 2],
    cadence: f64,
    speed: f64,
    knee_swing_peak: [f64; 2],
    /// The smallest and largest over the strides of the knee's peak flexion in the 0.2 cycle
    /// after that foot's heel strike, degrees.
    knee_loading: [(f64, f64); 2],
    thigh: [(f64, f64); 2],
    ankle: [(f64, f64); 2],
    hip_excursion: f64,
    /// The least and largest over the swings of the swing foot's lowest point (heel or toe)
    /// above the ground at mid swing (its ankle passing the stance ankle), m.
    mid_swing_clearance: (f64, f64),
}

/// The swing foot's lowest point above flat ground at each mid swing (the swing ankle
/// passing the stance ankle, the stance leg unchanged), from the points, m.
fn mid_swing_clearances(r: &cpgwalk::walker_run::WalkerRun, steady: &[usize]) -> Vec<f64> {
    let col = |n: &str| r.column(n).unwrap();
    let stance = col("stance");
    let p = |name: &str, side: &str| col(&format!("{name}_{side}"));
    let (ankle_x, heel_y, toe_y) = ([p("ankle", "l_x"), p("ankle", "r_x")], [p("heel", "l_y"), p("heel", "r_y")], [p("toe", "l_y"), p("toe", "r_y")]);
    let ahead = |i: usize, sw: usize| ankle_x[sw][i] - ankle_x[1 - sw][i];
    steady.iter().copied().filter(|&i| i > 0 && stance[i] == stance[i - 1]).filter_map(|i| {
        let sw = 1 - stance[i] as usize;
        (ahead(i - 1, sw) < 0.0 && ahead(i, sw) >= 0.0).then(|| heel_y[sw][i].min(toe_y[sw][i]))
    }).collect()
}

/// Angle of the segment a → b from the downward vertical, + = b ahead of a, rad.
fn from_vertical(ax: f64, ay: f64, bx: f64, by: f64) -> f64 {
    (bx - ax).atan2(-(by - ay))
}

fn flat_gait(r: &cpgwalk::walker_run::WalkerRun) -> FlatGait {
    let col = |n: &str| r.column(n).unwrap();
    let (t, stance, hip_x, hip_y) = (col("t"), col("stance"), col("hip_x"), col("hip_y"));
    let steady: Vec<usize> = (0..t.len()).filter(|&i| t[i] >= 2.0).collect();
    let (n, dur) = (steady.len() as f64, t[*steady.last().unwrap()] - t[steady[0]]);
    let strikes: Vec<usize> = steady.iter().copied().skip(1).filter(|&i| stance[i] != stance[i - 1]).collect();
    let cycle = 2.0 * dur / strikes.len() as f64;
    let mut g = FlatGait { double_support: 0.0, stance: [0.0; 2], cadence: strikes.len() as f64 / dur * 60.0, speed: (hip_x[*steady.last().unwrap()] - hip_x[steady[0]]) / dur, knee_swing_peak: [0.0; 2], knee_loading: [(f64::INFINITY, f64::NEG_INFINITY); 2], thigh: [(0.0, 0.0); 2], ankle: [(0.0, 0.0); 2], hip_excursion: 0.0, mid_swing_clearance: (0.0, 0.0) };
    let downs = contacts(r, |_, _| 0.0);
    for (f, side) in ["l", "r"].iter().enumerate() {
        let p = |name: &str| (col(&format!("{name}_{side}_x")), col(&format!("{name}_{side}_y")));
        let (knee, ankle, heel, toe) = (p("knee"), p("ankle"), p("heel"), p("toe"));
        let thigh: Vec<f64> = (0..t.len()).map(|i| from_vertical(hip_x[i], hip_y[i], knee.0[i], knee.1[i]).to_degrees()).collect();
        let shank: Vec<f64> = (0..t.len()).map(|i| from_vertical(knee.0[i], knee.1[i], ankle.0[i], ankle.1[i]).to_degrees()).collect();
        let flex: Vec<f64> = (0..t.len()).map(|i| thigh[i] - shank[i]).collect();
        let dorsi: Vec<f64> = (0..t.len()).map(|i| (toe.1[i] - heel.1[i]).atan2(toe.0[i] - heel.0[i]).to_degrees() - shank[i]).collect();
        let range = |v: &[f64]| steady.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &i| (lo.min(v[i]), hi.max(v[i])));
        g.thigh[f] = range(&thigh);
        g.ankle[f] = range(&dorsi);
        g.knee_swing_peak[f] = steady.iter().filter(|&&i| !downs[i][f]).map(|&i| flex[i]).fold(f64::NEG_INFINITY, f64::max);
        let window = (0.2 * cycle / (t[1] - t[0])) as usize;
        for &i in strikes.iter().filter(|&&i| stance[i] as usize == f && i + window < t.len()) {
            let peak = flex[i..i + window].iter().copied().fold(f64::NEG_INFINITY, f64::max);
            g.knee_loading[f] = (g.knee_loading[f].0.min(peak), g.knee_loading[f].1.max(peak));
        }
    }
    g.double_support = steady.iter().filter(|&&i| downs[i][0] && downs[i][1]).count() as f64 / n;
    g.stance = [0, 1].map(|f| steady.iter().filter(|&&i| downs[i][f]).count() as f64 / n);
    let (lo, hi) = steady.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &i| (lo.min(hip_y[i]), hi.max(hip_y[i])));
    g.hip_excursion = hi - lo;
    let clear = mid_swing_clearances(r, &steady);
    assert!(clear.len() >= 10, "{} mid swings", clear.len());
    g.mid_swing_clearance = clear.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &c| (lo.min(c), hi.max(c)));
    g
}

/// Issue 10's flat-ground acceptance with feet (Fig. 8 values), measured from the points, a
/// foot down by the one contact rule: both feet down 16–28 % of the time, each foot 58–64 %,
/// cadence 100–130 /min, speed 1.0–1.6 m/s, knee peak swing flexion 55–70°, knee flexion after
/// heel strike 8–25°, thigh from vertical reaching −25…−5° and +15…+40°, ankle range 22–40°, hip
/// vertical excursion 3–6 cm; and (the brief of session 6) a regular gait (step length cv ≤
/// 0.02) and the swing foot at least 1 cm above the ground at mid swing (people 1–2 cm) — all
/// reached since the terminal swing's knee (double support 17.3 %, each foot 58.4–59.0 %, step
/// cv 0.008, clearance 1.30–1.48 cm; before 10.1 %, 55 % and 3–5 mm: docs/feet.md).
#[test]
fn with_feet_flat_ground_meets_the_human_ranges_measured_from_the_points() {
    assert_flat_ranges(&flat_with_feet());
}

/// The same ranges with the stance knee bounded at 20° in single support (`stance_knee_max_deg`,
/// docs/feet.md "Session 7") and 26° of swing dorsiflexion (with 20° the swing foot cleared the
/// ground by only 0.5–1.0 cm at mid swing, the thigh starting its swing behind its PG's angle).
/// Measured: double support 16.7 %, each foot 58.5 / 58.2 %, step cv 0.0087, clearance
/// 1.8–2.1 cm, knee after heel strike ≤ 23°, swing knee 56.1–56.2°, 1.24 m/s.
#[test]
fn with_feet_and_a_stance_knee_bound_flat_ground_meets_the_human_ranges() {
    let base = std::fs::read_to_string(format!("{}/../../scenarios/paper/fig08_flat_arms.toml", env!("CARGO_MANIFEST_DIR"))).unwrap();
    assert_flat_ranges(&run_text(&base.replace("feet = false", "feet = true\nstance_knee_max_deg = 20\nswing_dorsiflexion_deg = 26")));
}

fn assert_flat_ranges(r: &cpgwalk::walker_run::WalkerRun) {
    let g = flat_gait(r);
    let cv = r.metrics.step_length_cv.unwrap();
    eprintln!(
        "flat, feet: double support {:.3}, stance {:.3} {:.3}, cadence {:.1}, speed {:.3}, knee swing {:.1} {:.1}, loading {:?}, thigh {:?}, ankle {:?}, hip excursion {:.4}, step cv {cv:.4}, mid-swing clearance {:?}",
        g.double_support, g.stance[0], g.stance[1], g.cadence, g.speed, g.knee_swing_peak[0], g.knee_swing_peak[1], g.knee_loading, g.thigh, g.ankle, g.hip_excursion, g.mid_swing_clearance
    );
    assert!(cv <= 0.02, "step length cv {cv}");
    // Was 3-5 mm (the toe skimming the ground); people 1-2 cm.
    assert!(g.mid_swing_clearance.0 >= 0.01 && g.mid_swing_clearance.1 <= 0.03, "mid-swing clearance {:?} m", g.mid_swing_clearance);
    let within = |v: f64, lo: f64, hi: f64, what: &str| assert!((lo..=hi).contains(&v), "{what} = {v}, outside {lo}..{hi}");
    within(g.cadence, 100.0, 130.0, "cadence, steps/min");
    within(g.speed, 1.0, 1.6, "speed, m/s");
    within(g.hip_excursion, 0.03, 0.06, "hip vertical excursion, m");
    for f in 0..2 {
        within(g.knee_swing_peak[f], 55.0, 70.0, "knee peak swing flexion, deg");
        within(g.knee_loading[f].0, 8.0, 25.0, "knee flexion after heel strike (least stride), deg");
        within(g.knee_loading[f].1, 8.0, 25.0, "knee flexion after heel strike (most stride), deg");
        within(g.thigh[f].0, -25.0, -5.0, "thigh extension, deg");
        within(g.thigh[f].1, 15.0, 40.0, "thigh flexion, deg");
        within(g.ankle[f].1 - g.ankle[f].0, 22.0, 40.0, "ankle range, deg");
        within(g.stance[f], 0.58, 0.64, "foot down, fraction");
    }
    within(g.double_support, 0.16, 0.28, "both feet down, fraction");
}

/// A feet key out of its range is refused with its dotted path, the value and the range; the
/// feet keys apply only with feet.
#[test]
fn a_bad_feet_key_names_its_path_and_range() {
    let base = std::fs::read_to_string(format!("{}/../../scenarios/paper/fig08_flat_arms.toml", env!("CARGO_MANIFEST_DIR"))).unwrap();
    for (key, value) in [("push_off_deg", "60"), ("heel_off_deg", "-1"), ("load_flexion_deg", "90"), ("load_time", "0"), ("swing_dorsiflexion_deg", "31"), ("stance_knee_max_deg", "2")] {
        let err = cpgwalk::compile_scenario_toml(&base.replace("feet = false", &format!("feet = true\n{key} = {value}"))).err().unwrap_or_else(|| panic!("{key} = {value} accepted")).to_string();
        assert!(err.contains(&format!("walker.body.{key}")) && err.contains(value), "{key}: {err}");
    }
    assert!(cpgwalk::compile_scenario_toml(&base.replace("feet = false", "feet = true\npush_off_deg = 25")).is_ok());
}

/// Stairs up with feet (`terrain/stairs_up`, 20 steps of 0.15 × 0.30 m): the whole flight climbed without a
/// stall or a riser hit, the carrying point never sliding, no point of a leg or foot more than
/// 1 mm in the ground, no backward travel. (Fig. 12's values and the mixed course still stall
/// with feet: docs/feet.md.)
#[test]
fn with_feet_stairs_up_are_climbed_clean() {
    let base = std::fs::read_to_string(format!("{}/../../scenarios/terrain/stairs_up.toml", env!("CARGO_MANIFEST_DIR"))).unwrap();
    // 40 s instead of the scenario's 12: with feet the flight is climbed more slowly (1.8 m in
    // 12 s since the stairs wait is measured from the toe; point feet 2.9 m).
    let base = base.replace("duration = 12.0", "duration = 40.0");
    let r = run_text(&with_feet(&base));
    let m = &r.metrics;
    eprintln!("stairs up with feet: {} steps, distance {:.2} m, height {:.2} m, slip {:.1e}, depth {:.1e}, backward {:.1e}", m.steps.len(), m.distance_m, m.height_gain_m, m.max_stance_slip_m, m.max_penetration_m, m.max_backward_travel_m_per_step);
    assert!(!m.stalled && m.riser_hits == 0, "stalled {} riser hits {}", m.stalled, m.riser_hits);
    assert!(m.height_gain_m > 2.85, "the whole flight (3.0 m) climbed: height gained {}", m.height_gain_m);
    assert!(m.max_stance_slip_m < 1e-9 && m.max_penetration_m <= 1e-3 && m.max_backward_travel_m_per_step < 1e-9, "backward {}", m.max_backward_travel_m_per_step);
}

/// Regression: a clip's frames (hip and joint angles) were drawn with point feet, so the GIF of
/// a feet walker had no foot. `WalkerModel::pose_of` puts heel and toe where the trajectory has
/// them, from the ankle angle alone.
#[test]
fn the_pose_from_the_angles_has_the_trajectorys_feet() {
    let base = std::fs::read_to_string(format!("{}/../../scenarios/paper/fig08_flat_arms.toml", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let (_s, c) = cpgwalk::compile_scenario_toml(&with_feet(&base)).unwrap();
    let Compiled::Walker(m) = c else { panic!("not a walker") };
    let r = run_walker(&m, |_, _| {}).unwrap();
    let col = |n: &str| r.column(n).unwrap();
    let pair = |a: &str, b: &str| [col(a), col(b)];
    let (hip, knee, shoulder, elbow, ankle) = (pair("hip_l", "hip_r"), pair("knee_l", "knee_r"), pair("shoulder_l", "shoulder_r"), pair("elbow_l", "elbow_r"), pair("ankle_l", "ankle_r"));
    let (hx, hy, trunk) = (col("hip_x"), col("hip_y"), col("trunk"));
    let mut worst: f64 = 0.0;
    for i in (0..hx.len()).step_by(7) {
        let at = |v: &[Vec<f64>; 2]| [v[0][i], v[1][i]];
        let a = cpgwalk::body::Angles { hip: at(&hip), knee: at(&knee), shoulder: at(&shoulder), elbow: at(&elbow), ankle: at(&ankle), trunk: trunk[i] };
        let p = m.pose_of(cpgwalk::vec2::Vec2::new(hx[i], hy[i]), &a);
        for (leg, s) in [(0, "l"), (1, "r")] {
            for (pt, name) in [(p.heel[leg], "heel"), (p.toe[leg], "toe")] {
                let (x, y) = (col(&format!("{name}_{s}_x"))[i], col(&format!("{name}_{s}_y"))[i]);
                worst = worst.max((pt.x - x).abs()).max((pt.y - y).abs());
            }
        }
        assert!((p.toe[0] - p.heel[0]).length() > 0.2, "a foot, not a point");
    }
    assert!(worst < 1e-9, "heel/toe from the angles {worst} m from the trajectory's");
}

/// The hip's forward motion from its points at 1 kHz (Fig. 8 values, t ≥ 2 s): with point feet
/// it never stops; with feet the no-backward-travel hold stopped it in late single support
/// (21.7 % of the samples, then up to 3.5 m/s) until the stance knee yielded instead
/// (docs/feet.md, "Stop and go"): now never. The band of its speed, narrowed by the terminal
/// swing's knee and the yield at half the low-passed speed: 0.51 … 2.88 m/s (slowest 1 % …
/// fastest; was 0.44 … 3.44). The surge after heel strike is still over people's (about
/// 0.6–2.2 m/s); bounded at what is reached. Regression: the landing foot snapped from its
/// landing pitch to neutral in one step, the hip jumping 3.8 mm in 1 ms (3.85 m/s).
#[test]
fn with_feet_the_hip_does_not_stand_still() {
    let base = std::fs::read_to_string(format!("{}/../../scenarios/paper/fig08_flat_arms.toml", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let still = |text: &str| {
        let r = run_text(&text.replace("sample_rate = 200", "sample_rate = 1000"));
        let (t, x) = (r.column("t").unwrap(), r.column("hip_x").unwrap());
        let steady: Vec<usize> = (1..t.len()).filter(|&i| t[i] >= 2.0).collect();
        let v: Vec<f64> = steady.iter().map(|&i| (x[i] - x[i - 1]) / (t[i] - t[i - 1])).collect();
        let mut sorted = v.clone();
        sorted.sort_by(f64::total_cmp);
        (v.iter().filter(|v| v.abs() < 1e-9).count() as f64 / v.len() as f64, sorted[sorted.len() - 1], sorted[sorted.len() / 100])
    };
    let (point, point_max, _) = still(&base);
    let (feet, feet_max, feet_p1) = still(&with_feet(&base));
    eprintln!("hip still: point feet {point:.4} (fastest {point_max:.2} m/s), feet {feet:.4} (fastest {feet_max:.2} m/s, 1st percentile {feet_p1:.2} m/s)");
    assert_eq!(point, 0.0, "point feet: the hip stopped");
    // Was 21.7 % (the hold on the toe); with the stance knee's yield never.
    assert_eq!(feet, 0.0, "feet: the hip still in {feet} of the samples");
    // The yield keeps the hip at half its low-passed speed or more: measured 0.51 m/s in
    // the slowest 1 % (was 0, then 0.44).
    assert!(feet_p1 >= 0.45, "feet: the slowest 1 % of the hip's speed {feet_p1} m/s");
    assert!(feet_max <= 3.0, "feet: the hip surges to {feet_max} m/s");
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 12, ..proptest::prelude::ProptestConfig::default() })]
    /// Across the hip PGs' `c` and `k` (flat ground, feet, 1 kHz): the stance knee's yield keeps
    /// the hip moving in every sample — never held, never back — and the carrying point never
    /// slides. Measured over c 0.9–1.25, k 4–6: the slowest sample 0.38–0.75 m/s (0.31–0.59
    /// with the yield at 35 % of the low-passed speed).
    #[test]
    fn with_feet_the_hip_never_stands_still_across_c_and_k(c in 0.9..1.25f64, k in 4.0..6.0f64) {
        let base = std::fs::read_to_string(format!("{}/../../scenarios/paper/fig08_flat_arms.toml", env!("CARGO_MANIFEST_DIR"))).unwrap();
        let text = with_feet(&base).replace("sample_rate = 200", "sample_rate = 1000").replace("c = 1.0", &format!("c = {c}")).replace("k = 5.0", &format!("k = {k}"));
        let r = run_text(&text);
        let (t, x) = (r.column("t").unwrap(), r.column("hip_x").unwrap());
        let slowest = (1..t.len()).filter(|&i| t[i] >= 2.0).map(|i| (x[i] - x[i - 1]) / (t[i] - t[i - 1])).fold(f64::INFINITY, f64::min);
        proptest::prop_assert!(slowest > 0.3, "c {c} k {k}: the hip's slowest sample {slowest} m/s");
        proptest::prop_assert!(!r.metrics.stalled && r.metrics.max_stance_slip_m < 1e-9 && r.metrics.max_backward_travel_m_per_step < 1e-9);
    }
}

/// The terminal swing's knee and the landing (docs/feet.md, "Session 6"), from the points at
/// 1 kHz (Fig. 8 values, flat, t ≥ 2 s): every heel strike comes with the landing shank within
/// 3° of the vertical (measured −0.9 … −0.2°; with the knee rule alone, 19.9°), and in the
/// 30 ms after it the landing sole turns at most 0.5° a millisecond (measured 0.17°).
/// Regression: the landing's dorsiflexion snapped to neutral in one step, turning the foot 2.3°
/// about its heel in 1 ms and the hip 3.8 mm forward (both checked to fail with the rule or the
/// ease-out switched off; before session 6 the snap was 4.9°).
#[test]
fn with_feet_the_heel_lands_under_a_vertical_shank_and_the_foot_lowers_without_a_snap() {
    let base = std::fs::read_to_string(format!("{}/../../scenarios/paper/fig08_flat_arms.toml", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let r = run_text(&with_feet(&base).replace("sample_rate = 200", "sample_rate = 1000"));
    let col = |n: &str| r.column(n).unwrap();
    let (t, stance) = (col("t"), col("stance"));
    let side = |f: usize, name: &str| {
        let (point, axis) = name.split_once('_').unwrap();
        col(&format!("{point}_{}_{axis}", ["l", "r"][f]))
    };
    let (mut strikes, mut worst_shank, mut worst_turn) = (0, 0.0f64, 0.0f64);
    for i in (1..t.len() - 30).filter(|&i| t[i] >= 2.0 && stance[i] != stance[i - 1]) {
        let f = stance[i] as usize;
        let (kx, ky, ax, ay) = (side(f, "knee_x"), side(f, "knee_y"), side(f, "ankle_x"), side(f, "ankle_y"));
        let shank = from_vertical(kx[i], ky[i], ax[i], ay[i]).to_degrees();
        let (hx, hy, tx, ty) = (side(f, "heel_x"), side(f, "heel_y"), side(f, "toe_x"), side(f, "toe_y"));
        let pitch = |j: usize| (ty[j] - hy[j]).atan2(tx[j] - hx[j]).to_degrees();
        let turn = (i..i + 30).map(|j| (pitch(j) - pitch(j - 1)).abs()).fold(0.0, f64::max);
        (strikes, worst_shank, worst_turn) = (strikes + 1, worst_shank.max(shank.abs()), worst_turn.max(turn));
    }
    eprintln!("{strikes} heel strikes: landing shank within {worst_shank:.2}° of vertical, sole turning at most {worst_turn:.3}°/ms after");
    assert!(strikes >= 10, "{strikes} heel strikes");
    assert!(worst_shank <= 3.0, "a heel landed under a shank {worst_shank}° from vertical");
    assert!(worst_turn <= 0.5, "the landing sole turned {worst_turn}° in 1 ms");
}
