//! Schedule semantics: step changes, linear ramps, targets (name, list, "*"), take-over of a
//! running ramp, and the effect on the run (amplitude follows c).

fn model(extra: &str) -> cpgwalk::Model {
    let text = format!("duration = 6.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\n[[oscillator]]\nname = \"c\"\n{extra}");
    cpgwalk::compile_toml(&text).unwrap().1
}

/// Steps until time `t` (s) and returns `c` of each PG.
fn c_at(m: &cpgwalk::Model, t: f64) -> Vec<f64> {
    let mut s = cpgwalk::State::new(m);
    let n = (t / m.dt).round() as u64;
    for _ in 0..n {
        cpgwalk::step(m, &mut s);
    }
    // The value applied in the step that starts at t.
    cpgwalk::step(m, &mut s);
    s.params.iter().map(|p| p.pg.c).collect()
}

#[test]
fn step_change_applies_at_its_time_to_its_targets() {
    let m = model("[[schedule]]\nat = 1.0\ntarget = [\"a\", \"c\"]\nset = { c = 1.5 }\n");
    assert_eq!(c_at(&m, 0.999), vec![1.0, 1.0, 1.0]);
    assert_eq!(c_at(&m, 1.0), vec![1.5, 1.0, 1.5]);
    assert_eq!(c_at(&m, 3.0), vec![1.5, 1.0, 1.5]);
}

#[test]
fn ramp_is_linear_from_the_value_at_its_start() {
    let m = model("[[schedule]]\nat = 1.0\ntarget = \"*\"\nset = { c = 2.0 }\nramp = 2.0\n");
    for (t, want) in [(0.5, 1.0), (1.0, 1.0), (1.5, 1.25), (2.0, 1.5), (2.5, 1.75), (3.0, 2.0), (4.0, 2.0)] {
        let got = c_at(&m, t);
        for g in got {
            assert!((g - want).abs() < 1e-9, "t = {t}: c = {g}, want {want}");
        }
    }
}

#[test]
fn a_later_change_takes_over_a_running_ramp() {
    let m = model("[[schedule]]\nat = 1.0\ntarget = \"a\"\nset = { c = 3.0 }\nramp = 2.0\n[[schedule]]\nat = 2.0\ntarget = \"a\"\nset = { c = 0.5 }\nramp = 1.0\n");
    // At 2.0 the first ramp has reached 2.0; the second ramps from there to 0.5 by 3.0.
    let v = c_at(&m, 2.5)[0];
    assert!((v - 1.25).abs() < 1e-9, "{v}");
    assert!((c_at(&m, 3.5)[0] - 0.5).abs() < 1e-9, "the first ramp must not resume");
}

#[test]
fn amplitude_follows_a_scheduled_c() {
    // c scales the amplitude exactly (positive homogeneity): after a step from 1.0 to 1.5 the
    // steady amplitude is 1.5 times the one before.
    let text = "duration = 24.0\n[[oscillator]]\nname = \"a\"\n[[schedule]]\nat = 12.0\ntarget = \"a\"\nset = { c = 1.5 }\n";
    let (_s, m) = cpgwalk::compile_toml(text).unwrap();
    let run = cpgwalk::run(&m, |_, _| {}).unwrap();
    let x = run.out_trace(0);
    let per_s = (1.0 / m.dt) as usize;
    let a1 = cpgwalk::metrics::amplitude(&x[6 * per_s..12 * per_s]);
    let a2 = cpgwalk::metrics::amplitude(&x[18 * per_s..24 * per_s]);
    assert!((a2 / a1 - 1.5).abs() < 0.01, "{a1} -> {a2}");
}
