//! Issue 16 item 4: the disturbance metrics are linear in the number of disturbances. The
//! old quadratic algorithm is kept here, in test code, as the reference: the fast one must
//! give the same numbers bit for bit, for disturbances that overlap, touch, share their end,
//! nest, and sit on several PGs.

use cpgwalk::metrics::{crossings, wrap180};
use proptest::prelude::*;

fn sample(x: &[f64], h: f64, t: f64) -> f64 {
    let u = t / h;
    let j = (u.floor() as usize).min(x.len() - 2);
    let a = u - j as f64;
    x[j] + a * (x[j + 1] - x[j])
}

/// The recovery of the quadratic version (before issue 16), unchanged.
#[allow(clippy::too_many_arguments)]
fn reference_recovery(x: &[f64], h: f64, start: f64, end: f64, until: f64, period: f64, amp: f64) -> (Option<f64>, Option<f64>) {
    let t_last = until - period;
    if t_last - end < period {
        return (None, None);
    }
    let tol = 0.05 * amp;
    let mut t_rec = end;
    let j0 = (end / h).ceil() as usize;
    let j1 = (t_last / h).floor() as usize;
    for j in j0..=j1 {
        let t = j as f64 * h;
        let n = ((t_last - t) / period).ceil();
        let r = sample(x, h, t + n * period);
        if (x[j] - r).abs() > tol {
            t_rec = t;
        }
    }
    let recovered = t_rec < t_last - period;
    let rec = recovered.then(|| (t_rec - end) / period);
    let band = 0.1 * amp;
    let pre = crossings(&x[..((start / h) as usize).min(x.len())], 0.0, h, band);
    let j_last = (t_last / h) as usize;
    let post = crossings(&x[j_last.min(x.len())..], j_last as f64 * h, h, band);
    let res = match (pre.last(), post.first(), recovered) {
        (Some(&a), Some(&b), true) => Some(wrap180(360.0 * (b - a) / period)),
        _ => None,
    };
    (rec, res)
}

fn scenario(ds: &[(usize, f64, f64, f64)]) -> String {
    let mut t = String::from("duration = 30.0\ndt = 0.005\nsample_rate = 20\n");
    for name in ["a", "b"] {
        t += &format!("[[oscillator]]\nname = \"{name}\"\nfeedback = true\njoint = {{ M = 0.2, k = 5.0, b = 1.0 }}\ninit = {{ x1 = 0.1 }}\n");
    }
    for &(pg, start, len, value) in ds {
        let target = ["a", "b", "*"][pg];
        t += &format!("[[disturbance]]\ntarget = \"{target}\"\nstart = {start}\nend = {}\nvalue = {value}\n", start + len);
    }
    t
}

fn bits(v: Option<f64>) -> Option<u64> {
    v.map(f64::to_bits)
}

/// One drawn set of disturbances: compares every entry; returns how many recovered.
fn compare(raw: &[(usize, u32, u32, f64)]) -> Result<usize, TestCaseError> {
    // Starts and lengths on a 0.25 s grid so that windows share ends and touch.
    let ds: Vec<_> = raw.iter().map(|&(pg, s, l, v)| (pg, s as f64 * 0.25, l as f64 * 0.25, v)).collect();
    let text = scenario(&ds);
    let (_s, model) = cpgwalk::compile_toml(&text).unwrap();
    let run = cpgwalk::run(&model, |_, _| {}).unwrap();
    let m = cpgwalk::metrics::compute(&model, &run);
    prop_assert_eq!(m.disturbances.len(), model.disturbances.len());
    let mut recovered = 0;
    for (d, got) in model.disturbances.iter().zip(&m.disturbances) {
        let x = run.out_trace(d.pg);
        let pg = &m.oscillators[d.pg];
        let want = match pg.frequency_hz {
            Some(f) => {
                let next = model.disturbances.iter().filter(|e| e.pg == d.pg && e.start >= d.end).map(|e| e.start).fold(model.duration, f64::min);
                reference_recovery(&x, model.dt, d.start, d.end, next, 1.0 / f, pg.amplitude)
            }
            None => (None, None),
        };
        recovered += usize::from(want.0.is_some() && want.1.is_some());
        prop_assert_eq!((bits(got.recovery_periods), bits(got.residual_phase_deg)), (bits(want.0), bits(want.1)), "disturbance {:?}", d);
    }
    Ok(recovered)
}

#[test]
fn linear_disturbance_metrics_equal_the_quadratic_reference() {
    let strategy = proptest::collection::vec((0usize..3, 0u32..50, prop_oneof![Just(5u32), 1u32..40], prop_oneof![Just(0.5), -1.0f64..1.0]), 1..30);
    let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig { cases: 24, ..ProptestConfig::default() });
    let recovered = std::cell::Cell::new(0);
    runner.run(&strategy, |raw| compare(&raw).map(|n| recovered.set(recovered.get() + n))).unwrap();
    // Not a comparison of `null`s only: many drawn disturbances recover.
    assert!(recovered.get() >= 24, "only {} recovered disturbances compared", recovered.get());
}
