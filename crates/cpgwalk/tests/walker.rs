//! Walker acceptance properties: flat ground, parameter monotonicity, slopes, a push,
//! left/right uneven footing, stairs up at the paper's and this project's stair values, riser
//! hits reported, stairs up and down of several sizes, the automatic controller on the mixed
//! course.

use cpgwalk::walker_run::{run_walker, WalkerMetrics};
use cpgwalk::Compiled;

/// Penetration, stance slip and backward travel of a clean walk: round-off only (measured
/// 0 – 1.1e-15 m in every test here; the last-resort stop alone would allow 1 mm).
const ROUND_OFF: f64 = 1e-9;

fn walk(text: &str) -> WalkerMetrics {
    let (_s, c) = cpgwalk::compile_scenario_toml(text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    let Compiled::Walker(m) = c else { panic!("not a walker scenario") };
    run_walker(&m, |_, _| {}).unwrap().metrics
}

/// SplitMix64: a tiny deterministic generator for random cold starts.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn flat(extra: &str) -> String {
    format!("duration = 9.0\n[walker]\n{extra}\n")
}

/// A scenario with the paper's point-footed body (`[walker.body] feet = false`), for the tests
/// of the paper's own claims (its figures use that body), whatever the default body is.
fn paper_body(text: &str) -> String {
    format!("{text}\n[walker.body]\nfeet = false\n")
}

fn assert_flat_gait(m: &WalkerMetrics, label: &str) {
    let steps = &m.steps;
    let after: Vec<_> = steps.iter().filter(|s| s.t >= m.steady_from_s).collect();
    assert!(after.len() >= 10, "{label}: {} steps after start-up", after.len());
    assert!(after.windows(2).all(|w| w[0].foot != w[1].foot), "{label}: steps do not alternate");
    let cv = m.step_length_cv.unwrap();
    let cad = m.cadence_spm.unwrap();
    eprintln!("{label}: step cv {cv:.3e}, penetration {:.3e} m, slip {:.3e} m, backward {:.3e} m, {} steps", m.max_penetration_m, m.max_stance_slip_m, m.max_backward_travel_m_per_step, after.len());
    // Measured: cv 2.0e-4 – 2.2e-4 over the reference and five cold starts; penetration
    // 5.6e-17 m and slip 1.8e-15 m (round-off), backward travel 0.
    assert!(cv < 0.002, "{label}: step cv {cv}");
    assert!(m.speed_mps > 0.5, "{label}: speed {}", m.speed_mps);
    assert!((90.0..=150.0).contains(&cad), "{label}: cadence {cad}");
    assert!(m.max_penetration_m < ROUND_OFF, "{label}: penetration {}", m.max_penetration_m);
    assert!(m.max_stance_slip_m < ROUND_OFF, "{label}: slip {}", m.max_stance_slip_m);
    assert!(m.max_backward_travel_m_per_step < ROUND_OFF, "{label}: backward {}", m.max_backward_travel_m_per_step);
    assert!(!m.stalled, "{label}: stalled");
}

#[test]
fn flat_ground_reference_gait() {
    let m = walk(&flat("c = 1.0\nk = 5.0"));
    assert_flat_gait(&m, "reference start");
    eprintln!("flat: step {:.3} m cv {:.4} cadence {:.1} speed {:.3}", m.step_length_m.unwrap(), m.step_length_cv.unwrap(), m.cadence_spm.unwrap(), m.speed_mps);
}

#[test]
fn flat_ground_from_random_cold_starts() {
    let mut rng = Rng(42);
    for i in 0..5 {
        let mut extra = String::from("c = 1.0\nk = 5.0\n");
        for pg in ["LH", "RH", "LS", "RS"] {
            extra += &format!("[walker.pg.{pg}]\ninit = {{ x1 = {:.4}, x2 = {:.4}, v1 = {:.4}, v2 = {:.4} }}\n", rng.next() * 0.5, rng.next() * 0.5, rng.next() * 0.3, rng.next() * 0.3);
        }
        let m = walk(&flat(&extra));
        assert_flat_gait(&m, &format!("cold start {i}"));
    }
}

#[test]
fn step_length_grows_with_c_at_equal_cadence() {
    let ms: Vec<_> = [0.9, 1.0, 1.5].iter().map(|c| walk(&paper_body(&flat(&format!("c = {c}"))))).collect();
    let len: Vec<f64> = ms.iter().map(|m| m.step_length_m.unwrap()).collect();
    let cad: Vec<f64> = ms.iter().map(|m| m.cadence_spm.unwrap()).collect();
    assert!(len[0] < len[1] && len[1] < len[2], "{len:?}");
    // Measured: the three cadences agree to 2e-16 (c scales the amplitude, not the rhythm).
    for c in &cad {
        assert!((c / cad[1] - 1.0).abs() < 1e-9, "{cad:?}");
    }
    eprintln!("c 0.9/1.0/1.5: step {len:?} cadence {cad:?}");
}

#[test]
fn cadence_grows_with_k() {
    let cad: Vec<f64> = [2.0, 5.0, 9.0].iter().map(|k| walk(&paper_body(&flat(&format!("k = {k}")))).cadence_spm.unwrap()).collect();
    assert!(cad[0] < cad[1] && cad[1] < cad[2], "{cad:?}");
    eprintln!("k 2/5/9: cadence {cad:?}");
}

fn slope(angle: f64, c: f64) -> WalkerMetrics {
    walk(&format!("duration = 9.0\n[walker]\nc = {c}\n[terrain]\ncourse = [{{ flat = 1.0 }}, {{ slope = {angle}, length = 30.0 }}]\n"))
}

#[test]
fn uphill_shortens_steps_without_sliding_back() {
    let flat_len = walk(&flat("c = 1.0")).step_length_m.unwrap();
    let up10 = slope(5.0, 1.0);
    let up15 = slope(5.0, 1.5);
    let up10_len = up10.step_length_m.unwrap();
    assert!(up10_len < flat_len, "uphill {up10_len} vs flat {flat_len}");
    assert!(up10.max_backward_travel_m_per_step < ROUND_OFF, "{}", up10.max_backward_travel_m_per_step);
    assert!(up10.height_gain_m > 0.2 && !up10.stalled);
    assert!(up15.step_length_m.unwrap() >= flat_len, "c = 1.5 uphill {} vs flat {flat_len}", up15.step_length_m.unwrap());
    assert!(up15.max_backward_travel_m_per_step < ROUND_OFF);
    for m in [&up10, &up15] {
        assert!(m.max_penetration_m < ROUND_OFF && m.max_stance_slip_m < ROUND_OFF);
    }
    eprintln!("5° up: c=1.0 step {up10_len:.3}, c=1.5 step {:.3}, flat {flat_len:.3}", up15.step_length_m.unwrap());
}

#[test]
fn downhill_walks() {
    let m = slope(-5.0, 1.0);
    assert!(m.steady_steps >= 10 && !m.stalled, "{} steps", m.steady_steps);
    assert!(m.height_gain_m < -0.3, "{}", m.height_gain_m);
    assert!(m.max_penetration_m < ROUND_OFF && m.max_backward_travel_m_per_step < ROUND_OFF);
}

#[test]
fn a_push_into_the_hips_is_recovered() {
    let m = walk("duration = 12.0\n[walker]\n[[disturbance]]\ntarget = \"hips\"\nstart = 5.0\nend = 5.2\nvalue = 0.6\n");
    assert!(!m.stalled);
    let before: Vec<f64> = m.steps.windows(2).filter(|w| w[1].t > 2.0 && w[1].t < 5.0).map(|w| w[1].x - w[0].x).collect();
    let mean = before.iter().sum::<f64>() / before.len() as f64;
    let after: Vec<f64> = m.steps.windows(2).filter(|w| w[1].t > 5.2).map(|w| w[1].x - w[0].x).collect();
    eprintln!("push: steady {mean:.3} m, steps after {after:?}");
    // Recovered within two steps: from the second step after the push within 5 % of the
    // steady step length, from the sixth within 1 %.
    for (i, l) in after.iter().enumerate().skip(1) {
        let tol = if i >= 5 { 0.01 } else { 0.05 };
        assert!((l / mean - 1.0).abs() < tol, "step {} after the push: {l} vs {mean}", i + 1);
    }
}

#[test]
fn walker_scenarios_are_deterministic() {
    let text = flat("c = 1.2");
    let (_s, c) = cpgwalk::compile_scenario_toml(&text).unwrap();
    let Compiled::Walker(m) = c else { unreachable!() };
    let a = run_walker(&m, |_, _| {}).unwrap();
    let b = run_walker(&m, |_, _| {}).unwrap();
    assert_eq!(a.data.len(), b.data.len());
    assert!(a.data.iter().zip(&b.data).all(|(x, y)| x.to_bits() == y.to_bits()));
}

#[test]
fn uneven_footing_needs_the_lower_damping_on_the_high_side() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/paper/fig13_uneven.toml");
    let text = std::fs::read_to_string(path).unwrap();
    let paper = walk(&text);
    assert!(!paper.stalled && paper.steps.len() >= 12, "{} steps", paper.steps.len());
    assert!(paper.max_penetration_m < ROUND_OFF && paper.riser_hits == 0, "pen {} hits {}", paper.max_penetration_m, paper.riser_hits);
    assert!(paper.max_backward_travel_m_per_step < ROUND_OFF);
    // Both feet really walk on their own ground: left touchdowns 0.3 m up, right ones at 0.
    assert!(paper.steps.iter().filter(|s| s.foot == "l" && s.t > 2.0).all(|s| (s.y - 0.3).abs() < 1e-9));
    assert!(paper.steps.iter().filter(|s| s.foot == "r").all(|s| s.y.abs() < 1e-9));
    let equal = walk(&text.replace("[walker.pg.LH]\nb = 0.4", "[walker.pg.LH]\nb = 1.0"));
    assert!(text.contains("[walker.pg.LH]\nb = 0.4"));
    // Equal damping does worse: it stalls, or walks clearly slower and less regularly.
    let worse = equal.stalled || (equal.speed_mps < 0.9 * paper.speed_mps && equal.step_length_cv > paper.step_length_cv);
    assert!(worse, "equal b: speed {:.2} vs {:.2}, cv {:?} vs {:?}", equal.speed_mps, paper.speed_mps, equal.step_length_cv, paper.step_length_cv);
    eprintln!(
        "uneven: b 0.4/1.0 {} steps, speed {:.2}, cv {:.2}; equal b {} steps, speed {:.2}, cv {:.2}, riser hits {}, stalled {}",
        paper.steps.len(),
        paper.speed_mps,
        paper.step_length_cv.unwrap_or(f64::NAN),
        equal.steps.len(),
        equal.speed_mps,
        equal.step_length_cv.unwrap_or(f64::NAN),
        equal.riser_hits,
        equal.stalled
    );
}

/// Step lengths (touchdown to touchdown) with the time of the later touchdown.
fn step_lengths(m: &WalkerMetrics) -> Vec<(f64, f64)> {
    m.steps.windows(2).map(|w| (w[1].t, w[1].x - w[0].x)).collect()
}

/// After a change at `at`, from the third touchdown on (until `until`), steps are within
/// `tol` of the steady step length of a run with the new value throughout.
fn settles(m: &WalkerMetrics, at: f64, until: f64, target: f64, tol: f64, label: &str) {
    let after: Vec<(f64, f64)> = step_lengths(m).into_iter().filter(|(t, _)| *t > at && *t < until).collect();
    assert!(after.len() >= 4, "{label}: only {} steps", after.len());
    for (i, (t, l)) in after.iter().enumerate().skip(2) {
        assert!((l / target - 1.0).abs() < tol, "{label}: step {} at t = {t:.2}: {l:.3} m vs {target:.3} m", i + 1);
    }
}

#[test]
fn paper_schedules_change_the_gait_smoothly() {
    let read = |f: &str| std::fs::read_to_string(format!("{}/../../scenarios/paper/{f}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let steady = |extra: &str| walk(&paper_body(&flat(extra))).step_length_m.unwrap();
    let fig09 = walk(&read("fig09_c_change.toml"));
    let fig10 = walk(&read("fig10_k_change.toml"));
    for (m, label) in [(&fig09, "fig09"), (&fig10, "fig10")] {
        assert!(!m.stalled && m.max_penetration_m < ROUND_OFF && m.max_backward_travel_m_per_step < ROUND_OFF, "{label}");
        assert!(m.steps.windows(2).all(|w| w[0].foot != w[1].foot), "{label}: a stumble (two steps by one foot)");
    }
    settles(&fig09, 3.0, 6.0, steady("c = 0.9"), 0.10, "fig09 c = 0.9");
    settles(&fig09, 6.0, 9.0, steady("c = 1.5"), 0.10, "fig09 c = 1.5");
    settles(&fig10, 3.0, 6.0, steady("k = 2.0"), 0.10, "fig10 k = 2");
    settles(&fig10, 6.0, 9.0, steady("k = 9.0"), 0.10, "fig10 k = 9");
}

fn stairs_text(c: f64, k: f64) -> String {
    format!("duration = 12.0\n[walker]\nc = {c}\nk = {k}\n[terrain]\ncourse = [{{ flat = 1.5 }}, {{ stairs = 20, rise = 0.15, run = 0.30 }}]\n")
}

fn stairs(c: f64, k: f64) -> WalkerMetrics {
    walk(&stairs_text(c, k))
}

/// A clean walk: no riser hit, no penetration, no backward travel, no stall.
fn assert_clean(m: &WalkerMetrics, label: &str) {
    assert_eq!(m.riser_hits, 0, "{label}: riser hits");
    assert!(
        m.max_backward_travel_m_per_step < ROUND_OFF && m.max_penetration_m < ROUND_OFF && !m.stalled,
        "{label}: back {} pen {} stalled {}",
        m.max_backward_travel_m_per_step,
        m.max_penetration_m,
        m.stalled
    );
}

/// Every touchdown past `start` is on a tread of the flight (`count` treads of `rise` × `run`
/// from x = `start`), not on a riser or in mid-air; returns the treads climbed (or descended).
fn assert_on_treads(m: &WalkerMetrics, start: f64, count: usize, rise: f64, run: f64, label: &str) -> f64 {
    for s in m.steps.iter().filter(|s| s.x > start) {
        let tread = (((s.x - start) / run).floor() + 1.0).min(count as f64);
        assert!((s.y - rise * tread).abs() < 1e-9, "{label}: touchdown at ({}, {})", s.x, s.y);
    }
    m.steps.iter().map(|s| (s.y / rise).round()).fold(0.0, f64::max)
}

/// The 20 stairs of [`stairs`] at `c`, `k`: all 20 treads, clean, every touchdown on a tread.
fn assert_climbs(c: f64, k: f64, m: WalkerMetrics) {
    let label = format!("c = {c}, k = {k}");
    assert_clean(&m, &label);
    let treads = assert_on_treads(&m, 1.5, 20, 0.15, 0.3, &label);
    assert_eq!(treads, 20.0, "{label}: climbed {treads} of the 20 treads");
    eprintln!("stairs {label}: {treads} treads, {} steps", m.steps.len());
}

#[test]
fn stairs_up_are_climbed_with_the_stair_values() {
    assert_climbs(2.0, 5.0, stairs(2.0, 5.0));
}

#[test]
fn paper_stair_values_climb_without_riser_hits() {
    // The paper's Fig. 12 values, on the paper's body.
    assert_climbs(1.7, 13.0, walk(&paper_body(&stairs_text(1.7, 13.0))));
}

#[test]
fn flat_values_on_stairs_report_their_failure_without_drawing_through() {
    // The flat values do not climb (the paper's observation): the walk stalls at the first
    // riser (the stair lean holds the body over the stance foot while the weak swing cannot
    // get the foot up), or, without the stair lean, stubs a riser. Either way it is reported.
    let m = walk(&paper_body(&stairs_text(1.0, 5.0)));
    assert!(m.riser_hits > 0 || m.stalled, "the failure must be reported");
    assert!(m.max_penetration_m < ROUND_OFF, "riser contacts are not drawn through: {}", m.max_penetration_m);
    let text = "duration = 12.0\n[walker]\nc = 1.0\nk = 5.0\n[walker.gait]\nstair_lean = 2.0\n[terrain]\ncourse = [{ flat = 1.5 }, { stairs = 20, rise = 0.15, run = 0.30 }]\n";
    let free = walk(&paper_body(text));
    assert!(free.riser_hits > 0, "without the stair lean: a riser hit");
    assert!(free.max_penetration_m < ROUND_OFF, "not drawn through: {}", free.max_penetration_m);
    eprintln!("stairs with flat values: stalled {} ({} riser hits); without the lean {} riser hits", m.stalled, m.riser_hits, free.riser_hits);
}

/// Regression (session 6): without a riser there is no riser hit. On random courses without
/// stairs (slopes, raised footing with 0.4 m ramps, rough ground) a trailing leg lifting off a
/// steep ramp grazed the ramp's corner with its shank and it was counted as a riser hit (random
/// course 3 without stairs, the hand rules: 1 hit); the reflex lifts it off like any ground,
/// and a real penetration still shows in `max_penetration_m`.
#[test]
fn courses_without_risers_report_no_riser_hits() {
    for seed in 1..=6 {
        let m = walk(&format!("duration = 45.0\nsample_rate = 10\n[walker]\ncontrol = \"auto\"\n[terrain]\nrandom = {{ seed = {seed}, length = 30.0, stairs = 0.0 }}\n"));
        assert_eq!(m.riser_hits, 0, "course {seed} without stairs: riser hits");
        assert!(m.max_penetration_m <= 1e-3, "course {seed}: penetration {}", m.max_penetration_m);
    }
}

#[test]
fn stairs_down_are_descended_tread_by_tread() {
    for c in [1.2, 1.5] {
        let m = walk(&format!("duration = 10.0\n[walker]\nc = {c}\nk = 5.0\n[terrain]\ncourse = [{{ flat = 1.5 }}, {{ stairs = 15, rise = -0.15, run = 0.30 }}]\n"));
        let label = format!("stairs down at c = {c}");
        assert_clean(&m, &label);
        let treads = assert_on_treads(&m, 1.5, 15, -0.15, 0.3, &label);
        assert_eq!(treads, 15.0, "{label}: reached tread {treads}, not the bottom");
        eprintln!("stairs down c={c}: {treads} treads below the start, {} steps", m.steps.len());
    }
}

/// `auto` over 6 treads of `rise` × `run` after 1.7 m of flat ground: clean, tread by tread,
/// to the last tread.
fn auto_flight(rise: f64, run: f64) {
    let m = walk(&format!("duration = 12.0\n[walker]\ncontrol = \"auto\"\n[walker.auto]\npreset = \"rules\"\n[terrain]\ncourse = [{{ flat = 1.7 }}, {{ stairs = 6, rise = {rise}, run = {run} }}]\n"));
    let label = format!("stairs {rise} × {run}");
    assert_clean(&m, &label);
    let treads = assert_on_treads(&m, 1.7, 6, rise, run, &label);
    assert_eq!(treads, 6.0, "{label}: reached tread {treads}");
}

#[test]
fn auto_descends_stairs_of_other_sizes() {
    for rise in [0.10, 0.15, 0.18] {
        for run in [0.27, 0.30, 0.36] {
            auto_flight(-rise, run);
        }
    }
}

#[test]
fn auto_climbs_stairs_of_other_sizes() {
    // Steeper flights (0.25 × 0.25, 45°) are not climbed yet: see README.
    for (rise, run) in [(0.10, 0.27), (0.10, 0.30), (0.10, 0.36), (0.15, 0.27), (0.15, 0.30), (0.15, 0.36), (0.18, 0.27), (0.18, 0.30), (0.18, 0.36), (0.20, 0.25), (0.22, 0.28)] {
        auto_flight(rise, run);
    }
}

#[test]
fn auto_walks_the_mixed_course_end_to_end() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/terrain/mixed_course.toml")).unwrap();
    let m = walk(&text);
    // The course: 2 + 4 + 1.8 + 2 + 1.8 + 4 + 1 + 6 + 10 m.
    assert!(m.distance_m > 32.6, "walked {} m of 32.6", m.distance_m);
    assert_clean(&m, "mixed course");
    // It went up and came back down: the highest touchdown is on the top tread (0.35 + 0.9 m).
    let top = m.steps.iter().map(|s| s.y).fold(f64::NEG_INFINITY, f64::max);
    assert!((top - (4.0 * 5f64.to_radians().tan() + 0.9)).abs() < 1e-6, "highest touchdown {top}");
}

/// Pinned to `[walker.auto] preset = "rules"`: the hand rules do not climb these (a
/// documented limitation); another preset may.
#[test]
fn steeper_stairs_fail_visibly_but_nothing_goes_through_them() {
    // Not climbed yet (README, "Walker: status"); the failure must be reported (a riser hit or
    // a stall) with no leg drawn into the steps.
    for (rise, run) in [(0.25, 0.25), (0.30, 0.25)] {
        let m = walk(&format!("duration = 12.0\n[walker]\ncontrol = \"auto\"\n[walker.auto]\npreset = \"rules\"\n[terrain]\ncourse = [{{ flat = 1.7 }}, {{ stairs = 6, rise = {rise}, run = {run} }}]\n"));
        eprintln!("steep {rise} × {run}: penetration {:e} m, riser hits {}, stalled {}", m.max_penetration_m, m.riser_hits, m.stalled);
        assert!(m.riser_hits > 0 || m.stalled, "stairs {rise} × {run}: no failure reported");
        // The last-resort stop allows 1 mm (measured 0.99997 mm and 0.99993 mm).
        assert!(m.max_penetration_m <= 1e-3, "stairs {rise} × {run}: {} m into the steps", m.max_penetration_m);
    }
}
