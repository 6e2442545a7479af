//! Integration tests of `walker_run` (the gait metrics) and `auto` (the terrain-adaptive
//! controller) through the public API only (`compile_scenario_toml`, `run_walker`, the
//! trajectory columns), so that they hold across refactors of those modules.
//!
//! - The gait metrics are recomputed here from the run's own touchdowns and trajectory rows
//!   (their definitions in docs/scenario.md), for walks on several terrains.
//! - `auto`: on flat ground it holds the flat values exactly; on a 5° slope, stairs up, stairs
//!   down and a raised footing it reaches the documented targets (`c_uphill5`, `c_stairs`,
//!   `c_stairs_down`, `b_high`) with its time constant, never overshoots, and never moves a
//!   value faster than `dt/tau` of the gap per step; `[walker.auto]` keys change the targets.

use cpgwalk::walker_run::{run_walker, WalkerRun};
use cpgwalk::Compiled;

fn walk(text: &str) -> WalkerRun {
    let (_s, c) = cpgwalk::compile_scenario_toml(text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    let Compiled::Walker(m) = c else { panic!("not a walker scenario") };
    run_walker(&m, |_, _| {}).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn col(r: &WalkerRun, name: &str) -> Vec<f64> {
    r.column(name).unwrap_or_else(|| panic!("no column {name}"))
}

fn scenario(name: &str) -> String {
    std::fs::read_to_string(format!("{}/../../scenarios/{name}.toml", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// The gait metrics of `r`, recomputed from its touchdowns and rows, must equal its own.
fn assert_metrics_recomputed(r: &WalkerRun, label: &str) {
    let m = &r.metrics;
    let (t, hip_x, hip_y) = (col(r, "t"), col(r, "hip_x"), col(r, "hip_y"));
    let close = |a: f64, b: f64, what: &str| assert!((a - b).abs() <= 1e-9 * (1.0 + b.abs()), "{label}: {what} {a} vs recomputed {b}");
    // The touchdowns are the metrics' steps, one per stance change in the rows.
    assert_eq!(r.steps.len(), m.steps.len(), "{label}: touchdowns");
    let stance = col(r, "stance");
    let changes = stance.windows(2).filter(|w| w[0] != w[1]).count();
    assert_eq!(changes, m.steps.len(), "{label}: stance changes in the rows vs touchdowns");
    for s in &m.steps {
        // After the touchdown the stance foot is the one that landed.
        let j = t.iter().position(|&ti| ti > s.t + 1e-9).unwrap_or(t.len() - 1);
        let want = if s.foot == "l" { 0.0 } else { 1.0 };
        if j + 1 < t.len() && s.t + 0.01 < t[t.len() - 1] {
            assert_eq!(stance[j], want, "{label}: stance after the touchdown at {}", s.t);
        }
    }
    // Steady part: touchdowns from steady_from on.
    let steady: Vec<_> = m.steps.iter().filter(|s| s.t >= m.steady_from_s).collect();
    assert_eq!(m.steady_steps, steady.len(), "{label}: steady_steps");
    let lengths: Vec<f64> = steady.windows(2).map(|w| w[1].x - w[0].x).collect();
    if lengths.is_empty() {
        assert_eq!(m.step_length_m, None, "{label}");
    } else {
        let n = lengths.len() as f64;
        let mean = lengths.iter().sum::<f64>() / n;
        close(m.step_length_m.unwrap(), mean, "step_length_m");
        // The sample standard deviation (n − 1) over the mean; none from a single length.
        if lengths.len() >= 2 {
            let var = lengths.iter().map(|l| (l - mean).powi(2)).sum::<f64>() / (n - 1.0);
            close(m.step_length_cv.unwrap(), var.sqrt() / mean, "step_length_cv");
        }
        let span = steady[steady.len() - 1].t - steady[0].t;
        close(m.cadence_spm.unwrap(), 60.0 * n / span, "cadence_spm");
    }
    // Whole run: hip travel and rise from the first to the last row.
    close(m.distance_m, hip_x[hip_x.len() - 1] - hip_x[0], "distance_m");
    close(m.height_gain_m, hip_y[hip_y.len() - 1] - hip_y[0], "height_gain_m");
    // Speed over the steady part, from the rows (sampled: within one row's travel).
    let j0 = t.iter().position(|&ti| ti >= m.steady_from_s).unwrap();
    let speed = (hip_x[hip_x.len() - 1] - hip_x[j0]) / (t[t.len() - 1] - t[j0]);
    assert!((m.speed_mps - speed).abs() < 0.01 * speed.abs().max(0.1), "{label}: speed_mps {} vs {speed}", m.speed_mps);
    // Stalled: 2 s or more without a touchdown (from the start, between touchdowns, to the end).
    let mut times: Vec<f64> = vec![t[0]];
    times.extend(m.steps.iter().map(|s| s.t));
    times.push(t[t.len() - 1]);
    let longest = times.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
    assert_eq!(m.stalled, longest >= 2.0 + 1e-9, "{label}: stalled {} but longest gap {longest} s", m.stalled);
    eprintln!("{label}: {} touchdowns, step {:?} m, cv {:?}, cadence {:?}, speed {:.3}, longest gap {longest:.2} s", m.steps.len(), m.step_length_m, m.step_length_cv, m.cadence_spm, m.speed_mps);
}

#[test]
fn gait_metrics_equal_their_definitions() {
    for name in ["paper/fig08_flat_arms", "paper/fig09_c_change", "paper/fig11_slope_c10", "paper/fig12_stairs", "paper/fig13_uneven", "terrain/stairs_down", "terrain/rough"] {
        assert_metrics_recomputed(&walk(&scenario(name)), name);
    }
    // A walk that stalls (the flat values at a riser) is reported as stalled.
    let stall = walk("duration = 12.0\n[walker]\nc = 1.0\nk = 5.0\n[terrain]\ncourse = [{ flat = 1.5 }, { stairs = 20, rise = 0.15, run = 0.30 }]\n");
    assert!(stall.metrics.stalled);
    assert_metrics_recomputed(&stall, "flat values on stairs");
}

#[test]
fn steady_from_moves_the_steady_part() {
    let base = "duration = 9.0\n[walker]\n";
    let a = walk(base);
    let b = walk(&format!("{base}[metrics]\nsteady_from = 5.0\n"));
    assert_eq!(b.metrics.steady_from_s, 5.0);
    assert!(b.metrics.steady_steps < a.metrics.steady_steps, "{} vs {}", b.metrics.steady_steps, a.metrics.steady_steps);
    assert_eq!(a.metrics.steps, b.metrics.steps, "the walk itself is the same");
    assert_metrics_recomputed(&b, "steady from 5 s");
}

/// An `auto` walk over `course` (both feet) for `duration` s under the hand rules
/// (`[walker.auto] preset = "rules"`, pinned: these tests check the rules' own constants, not
/// whichever preset is the default), with `extra` more `[walker.auto]` lines.
fn auto(course: &str, duration: f64, extra: &str) -> WalkerRun {
    walk(&format!("duration = {duration}\n[walker]\ncontrol = \"auto\"\n[walker.auto]\npreset = \"rules\"\n{extra}\n[terrain]\ncourse = [{course}]\n"))
}

/// Rows of `r` from the first time the hip is past `x` plus `after` seconds.
fn rows_after(r: &WalkerRun, x: f64, after: f64) -> std::ops::Range<usize> {
    let (t, hip) = (col(r, "t"), col(r, "hip_x"));
    let j = hip.iter().position(|&h| h > x).unwrap_or_else(|| panic!("the hip never passed x = {x}"));
    let k = t.iter().position(|&ti| ti >= t[j] + after).unwrap_or_else(|| panic!("no rows {after} s after x = {x}"));
    k..t.len()
}

/// The parameter columns never move by more than `dt/tau` of the largest gap per step, so
/// per row (`steps` steps) by at most `1 − (1 − dt/tau)^steps` of it.
fn assert_smooth(r: &WalkerRun, tau: f64, gap: f64, label: &str) {
    let t = col(r, "t");
    let steps = ((t[1] - t[0]) / 1e-3).round();
    let bound = (1.0 - (1.0 - 1e-3 / tau).powf(steps)) * gap + 1e-12;
    for name in ["LH.c", "RH.c", "LS.c", "RS.c", "LH.k", "RH.k", "LH.b", "RH.b"] {
        let v = col(r, name);
        let worst = v.windows(2).map(|w| (w[1] - w[0]).abs()).fold(0.0, f64::max);
        assert!(worst <= bound, "{label}: {name} moved {worst} in one row, more than {bound}");
    }
}

/// Pinned to `[walker.auto] preset = "rules"`: it asserts the hand rules' own constants.
#[test]
fn auto_holds_the_flat_values_on_flat_ground() {
    let r = auto("{ flat = 30.0 }", 6.0, "");
    for (name, want) in [("LH.c", 1.0), ("RS.c", 1.0), ("LH.k", 5.0), ("RH.k", 5.0), ("LH.b", 1.0), ("RH.b", 1.0)] {
        assert!(col(&r, name).iter().all(|&v| v == want), "{name} is not {want} throughout");
    }
    // [walker.auto] c_flat changes the value held.
    let r = auto("{ flat = 30.0 }", 4.0, "c_flat = 1.2\n");
    assert!(col(&r, "LH.c").iter().all(|&v| v == 1.2));
}

/// Pinned to `[walker.auto] preset = "rules"`: it asserts the hand rules' own constants.
#[test]
fn auto_raises_c_on_a_5_degree_slope_to_c_uphill5() {
    let r = auto("{ flat = 1.0 }, { slope = 5.0, length = 30.0 }", 8.0, "");
    let c = col(&r, "LH.c");
    // From the flat value toward 1.5, never past it.
    assert!(c.iter().all(|&v| (1.0 - 1e-12..=1.5 + 1e-12).contains(&v)), "c left [1, 1.5]");
    // Once the stance toe and the lookahead are on the slope (hip 0.6 m in), five time
    // constants later c is within e^-5 of the gap from 1.5.
    for j in rows_after(&r, 1.6, 5.0 * 0.3) {
        assert!((c[j] - 1.5).abs() <= 0.5 * (-5f64).exp() + 1e-9, "c = {} at row {j}", c[j]);
    }
    assert!(col(&r, "LH.k").iter().all(|&v| v == 5.0));
    assert_smooth(&r, 0.3, 0.5, "5° up");
    // A faster time constant gets there sooner; a different c_uphill5 is the new target.
    let fast = auto("{ flat = 1.0 }, { slope = 5.0, length = 30.0 }", 8.0, "tau = 0.1\nc_uphill5 = 1.3\n");
    let c = col(&fast, "LH.c");
    for j in rows_after(&fast, 1.6, 5.0 * 0.1) {
        assert!((c[j] - 1.3).abs() <= 0.3 * (-5f64).exp() + 1e-9, "tau 0.1: c = {} at row {j}", c[j]);
    }
    assert_smooth(&fast, 0.1, 0.3, "5° up, tau 0.1");
}

/// Pinned to `[walker.auto] preset = "rules"`: it asserts the hand rules' own constants.
#[test]
fn auto_uses_the_stair_values_on_stairs_up_and_down() {
    let up = auto("{ flat = 1.7 }, { stairs = 12, rise = 0.15, run = 0.30 }", 10.0, "");
    let down = auto("{ flat = 1.7 }, { stairs = 12, rise = -0.15, run = 0.30 }", 10.0, "");
    for (r, c_want, label) in [(&up, 2.0, "up"), (&down, 1.5, "down")] {
        let (c, k) = (col(r, "LH.c"), col(r, "LH.k"));
        // On the flight (hip past its first face + 0.3 m), after five time constants.
        let rows = rows_after(r, 2.0, 1.5);
        let hip = col(r, "hip_x");
        let on: Vec<usize> = rows.filter(|&j| hip[j] < 1.7 + 12.0 * 0.3 - 0.7).collect();
        assert!(on.len() > 100, "{label}: {} rows on the flight", on.len());
        for j in on {
            assert!((c[j] - c_want).abs() <= 1.0 * (-5f64).exp() + 1e-9, "stairs {label}: c = {} at row {j}", c[j]);
            assert!((k[j] - 5.0).abs() < 1e-9, "stairs {label}: k = {}", k[j]);
        }
        assert_smooth(r, 0.3, 1.0, label);
    }
    // k_stairs and c_stairs are the targets on the way up.
    let paper = walk("duration = 8.0\n[walker]\ncontrol = \"auto\"\n[walker.auto]\npreset = \"rules\"\nc_stairs = 1.7\nk_stairs = 13.0\n[terrain]\ncourse = [{ flat = 1.7 }, { stairs = 12, rise = 0.15, run = 0.30 }]\n");
    let (c, k) = (col(&paper, "LH.c"), col(&paper, "LH.k"));
    let j = rows_after(&paper, 2.0, 1.5).start;
    assert!((c[j] - 1.7).abs() < 0.01 && (k[j] - 13.0).abs() < 0.1, "c {} k {}", c[j], k[j]);
}

/// Pinned to `[walker.auto] preset = "rules"`: it asserts the hand rules' own constants.
#[test]
fn auto_lowers_b_of_the_hip_on_the_higher_footing() {
    let text = "duration = 8.0\n[walker]\ncontrol = \"auto\"\n[walker.auto]\npreset = \"rules\"\n[terrain.left]\ncourse = [{ flat = 1.0 }, { profile = [[0.4, 0.1]] }, { flat = 40.0 }]\n[terrain.right]\ncourse = [{ flat = 41.0 }]\n";
    let r = walk(text);
    let (bl, br) = (col(&r, "LH.b"), col(&r, "RH.b"));
    assert!(br.iter().all(|&v| v == 1.0), "the lower side keeps b_low");
    assert!(bl.iter().all(|&v| (0.4 - 1e-12..=1.0 + 1e-12).contains(&v)));
    for j in rows_after(&r, 2.0, 1.5) {
        assert!((bl[j] - 0.4).abs() <= 0.6 * (-5f64).exp() + 1e-9, "LH.b = {} at row {j}", bl[j]);
    }
    assert_smooth(&r, 0.3, 0.6, "raised left footing");
    // The same walk in manual control keeps b where the file puts it.
    let manual = walk(&text.replace("control = \"auto\"", "control = \"manual\""));
    assert!(col(&manual, "LH.b").iter().all(|&v| v == 1.0));
}
