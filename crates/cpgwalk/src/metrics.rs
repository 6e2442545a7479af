//! Metrics of a finished run: frequency, amplitude, phase relations and disturbance recovery,
//! measured on the full-rate θ_out traces over the steady part of the run.

use crate::analysis;
use crate::model::Model;
use crate::run::Run;
use serde::Serialize;

/// Upward zero crossings of a uniformly sampled signal (`x[j]` at `t0 + j·h`), linearly
/// interpolated. Hysteresis: a crossing counts only after the signal has been below `-band`.
pub fn crossings(x: &[f64], t0: f64, h: f64, band: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut armed = false;
    for j in 1..x.len() {
        if x[j - 1] < -band {
            armed = true;
        }
        if armed && x[j - 1] < 0.0 && x[j] >= 0.0 {
            let u = -x[j - 1] / (x[j] - x[j - 1]);
            out.push(t0 + (j as f64 - 1.0 + u) * h);
            armed = false;
        }
    }
    out
}

/// Half the peak-to-peak range.
pub fn amplitude(x: &[f64]) -> f64 {
    let (lo, hi) = x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| (lo.min(v), hi.max(v)));
    if x.is_empty() {
        0.0
    } else {
        0.5 * (hi - lo)
    }
}

/// Mean frequency from a list of crossing times, Hz (`None` with fewer than 2 crossings).
pub fn frequency(cross: &[f64]) -> Option<f64> {
    (cross.len() >= 2).then(|| (cross.len() - 1) as f64 / (cross[cross.len() - 1] - cross[0]))
}

/// Phase lag of `b` behind `a` at each crossing of `b`: `(t, degrees in [0, 360))`, using the
/// latest crossing of `a` at or before it and the period `period` (s).
pub fn phase_series(a: &[f64], b: &[f64], period: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut i = 0;
    for &tb in b {
        while i + 1 < a.len() && a[i + 1] <= tb {
            i += 1;
        }
        if a.is_empty() || a[i] > tb {
            continue;
        }
        out.push((tb, wrap360(360.0 * (tb - a[i]) / period)));
    }
    out
}

/// Circular mean of angles in degrees, in [0, 360).
pub fn circular_mean_deg(angles: impl Iterator<Item = f64>) -> Option<f64> {
    let (mut s, mut c, mut n) = (0.0, 0.0, 0);
    for a in angles {
        let r = a.to_radians();
        s += libm::sin(r);
        c += libm::cos(r);
        n += 1;
    }
    (n > 0).then(|| wrap360(libm::atan2(s, c).to_degrees()))
}

/// Maps degrees into [0, 360).
pub fn wrap360(d: f64) -> f64 {
    let r = d.rem_euclid(360.0);
    if r >= 360.0 {
        0.0
    } else {
        r
    }
}

/// Maps degrees into (−180, 180].
pub fn wrap180(d: f64) -> f64 {
    let r = wrap360(d);
    if r > 180.0 {
        r - 360.0
    } else {
        r
    }
}

/// Metrics of one PG.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PgMetrics {
    /// PG name.
    pub name: String,
    /// Whether it sustains an oscillation over the steady part.
    pub oscillating: bool,
    /// Measured frequency over the steady part, Hz (`null` when not oscillating).
    pub frequency_hz: Option<f64>,
    /// Half peak-to-peak of θ_out over the steady part, rad.
    pub amplitude: f64,
    /// Phase lag behind the first PG, degrees in [0, 360).
    pub phase_deg: Option<f64>,
    /// Matsuoka's estimate of the free (no feedback) frequency at the final parameters, Hz.
    pub predicted_frequency_hz: Option<f64>,
    /// Whether Matsuoka's oscillation condition holds (for the PG without feedback).
    pub matsuoka_condition: bool,
}

/// Phase relation of one coupled pair.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PairMetrics {
    /// Source PG.
    pub from: String,
    /// Receiving PG.
    pub to: String,
    /// Coupling weight.
    pub w: f64,
    /// Phase lag of `to` behind `from`, degrees in [0, 360).
    pub phase_deg: Option<f64>,
}

/// Recovery after one disturbance.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DisturbanceMetrics {
    /// Index in the scenario's `[[disturbance]]` list.
    pub index: usize,
    /// Target PG.
    pub target: String,
    /// Window start, s.
    pub start: f64,
    /// Window end, s.
    pub end: f64,
    /// Periods after the end until θ_out stays within 5 % of the amplitude of the
    /// (phase-shifted) steady cycle; `null` if it did not recover before the run ended.
    pub recovery_periods: Option<f64>,
    /// Shift of the zero crossings against the undisturbed cycle, degrees in (−180, 180];
    /// positive = later (a lag).
    pub residual_phase_deg: Option<f64>,
}

/// All metrics of a run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Metrics {
    /// Scenario name.
    pub scenario: String,
    /// Start of the steady part, s.
    pub steady_from_s: f64,
    /// One entry per PG, in file order.
    pub oscillators: Vec<PgMetrics>,
    /// One entry per directed coupling link.
    pub couplings: Vec<PairMetrics>,
    /// One entry per (disturbance, target).
    pub disturbances: Vec<DisturbanceMetrics>,
}

/// Steady-part analysis of one trace.
struct Steady {
    cross: Vec<f64>,
    amp: f64,
    freq: Option<f64>,
    oscillating: bool,
}

fn steady(x: &[f64], dt: f64, from: f64) -> Steady {
    let j0 = ((from / dt).ceil() as usize).min(x.len());
    let w = &x[j0..];
    let amp = amplitude(w);
    let cross = crossings(w, j0 as f64 * dt, dt, 0.1 * amp);
    let q = w.len() / 4;
    let decaying = q > 0 && amplitude(&w[w.len() - q..]) < 0.5 * amplitude(&w[..q]);
    let oscillating = amp > 1e-3 && cross.len() >= 3 && !decaying;
    Steady { freq: if oscillating { frequency(&cross) } else { None }, cross, amp, oscillating }
}

/// Computes the metrics of a finished run of `model`.
pub fn compute(model: &Model, run: &Run) -> Metrics {
    let dt = model.dt;
    let traces: Vec<Vec<f64>> = (0..model.pgs.len()).map(|i| run.out_trace(i)).collect();
    let st: Vec<Steady> = traces.iter().map(|x| steady(x, dt, model.steady_from)).collect();
    let phase = |a: usize, b: usize| -> Option<f64> {
        let fa = st[a].freq?;
        st[b].freq?;
        circular_mean_deg(phase_series(&st[a].cross, &st[b].cross, 1.0 / fa).into_iter().map(|p| p.1))
    };
    let oscillators = model
        .pgs
        .iter()
        .enumerate()
        .map(|(i, pg)| {
            // Parameters at the end of the run (after every schedule entry).
            let mut p = pg.params;
            for s in model.schedule.iter().filter(|s| s.pg == i) {
                p.set(s.param, s.value);
            }
            PgMetrics {
                name: pg.name.clone(),
                oscillating: st[i].oscillating,
                frequency_hz: st[i].freq,
                amplitude: st[i].amp,
                phase_deg: phase(0, i),
                predicted_frequency_hz: pg.kind.predicted_frequency_hz(&p),
                matsuoka_condition: analysis::oscillation_condition(&p.pg),
            }
        })
        .collect();
    let couplings = model
        .links
        .iter()
        .map(|l| PairMetrics { from: model.pgs[l.from].name.clone(), to: model.pgs[l.to].name.clone(), w: l.w, phase_deg: phase(l.from, l.to) })
        .collect();
    let disturbances = model
        .disturbances
        .iter()
        .map(|d| {
            let next_start = model
                .disturbances
                .iter()
                .filter(|e| e.pg == d.pg && e.start >= d.end)
                .map(|e| e.start)
                .fold(model.duration, f64::min);
            let (rec, res) = match st[d.pg].freq {
                Some(f) => recovery(&traces[d.pg], dt, d.start, d.end, next_start, 1.0 / f, st[d.pg].amp),
                None => (None, None),
            };
            DisturbanceMetrics { index: d.source, target: model.pgs[d.pg].name.clone(), start: d.start, end: d.end, recovery_periods: rec, residual_phase_deg: res }
        })
        .collect();
    Metrics { scenario: model.name.clone(), steady_from_s: model.steady_from, oscillators, couplings, disturbances }
}

/// Linear interpolation of `x` (sampled every `h` from 0) at time `t`.
fn sample(x: &[f64], h: f64, t: f64) -> f64 {
    let u = t / h;
    let j = (u.floor() as usize).min(x.len() - 2);
    let a = u - j as f64;
    x[j] + a * (x[j + 1] - x[j])
}

/// Recovery after a disturbance acting during `[start, end)`, judged against the steady
/// cycle of period `period` found in the last period before `until`.
///
/// The template is that last cycle, extended backward with the period: it is the steady
/// cycle with whatever phase shift the disturbance left. The recovery time is the last time
/// after `end` at which θ_out differs from it by more than 5 % of `amp`.
fn recovery(x: &[f64], h: f64, start: f64, end: f64, until: f64, period: f64, amp: f64) -> (Option<f64>, Option<f64>) {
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
    // Still off the cycle in its last period before `until`: not recovered.
    let recovered = t_rec < t_last - period;
    let rec = recovered.then(|| (t_rec - end) / period);
    // Residual phase: the last crossing before the disturbance, carried forward with the
    // period, against the first crossing in the template cycle.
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
