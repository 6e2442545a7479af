//! Metrics of a finished run: frequency, amplitude, phase relations and disturbance recovery,
//! measured on the full-rate θ_out traces over the steady part of the run.

use crate::analysis;
use crate::model::Model;
use crate::run::Run;
use serde::Serialize;

/// Upward zero crossings of a uniformly sampled signal (`x[j]` at `t0 + j·h`), linearly
/// interpolated. Hysteresis: a crossing counts only after the signal has been below `-band`.
pub fn crossings(x: &[f64], t0: f64, h: f64, band: f64) -> Vec<f64> {
    crossing_iter(x, t0, h, band).map(|(_, t)| t).collect()
}

/// The crossings of [`crossings`], lazily, each with the index `j` of the sample at or after
/// it (the crossing lies between `x[j - 1]` and `x[j]`).
fn crossing_iter(x: &[f64], t0: f64, h: f64, band: f64) -> impl Iterator<Item = (usize, f64)> + '_ {
    let mut armed = false;
    (1..x.len()).filter_map(move |j| {
        if x[j - 1] < -band {
            armed = true;
        }
        if !armed {
            return None;
        }
        if let Some(t) = crossing_time(x[j - 1], x[j], j as u64, t0, h) {
            armed = false;
            return Some((j, t));
        }
        None
    })
}

/// The upward zero crossing between sample `j − 1` (value `a`) and sample `j` (value `b`) of a
/// signal sampled at `t0 + j·h`, linearly interpolated; `None` if it does not cross upward
/// there. Shared by [`crossings`] and the live [`crate::phase::PhaseTracker`].
pub fn crossing_time(a: f64, b: f64, j: u64, t0: f64, h: f64) -> Option<f64> {
    (a < 0.0 && b >= 0.0).then(|| {
        let u = -a / (b - a);
        t0 + (j as f64 - 1.0 + u) * h
    })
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
    /// Whether Matsuoka's oscillation condition holds (for the PG without feedback); `null`
    /// for a PG of another kind, where it means nothing.
    pub matsuoka_condition: Option<bool>,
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
                matsuoka_condition: matches!(pg.kind, crate::oscillator::Kind::Matsuoka).then(|| analysis::oscillation_condition(&p.pg)),
            }
        })
        .collect();
    let couplings = model
        .links
        .iter()
        .map(|l| PairMetrics { from: model.pgs[l.from].name.clone(), to: model.pgs[l.to].name.clone(), w: l.w, phase_deg: phase(l.from, l.to) })
        .collect();
    let disturbances = disturbance_metrics(model, &traces, &st);
    Metrics { scenario: model.name.clone(), steady_from_s: model.steady_from, oscillators, couplings, disturbances }
}

/// Linear interpolation of `x` (sampled every `h` from 0) at time `t`.
fn sample(x: &[f64], h: f64, t: f64) -> f64 {
    let u = t / h;
    let j = (u.floor() as usize).min(x.len() - 2);
    let a = u - j as f64;
    x[j] + a * (x[j + 1] - x[j])
}

/// One entry per (disturbance, target), in the order of `model.disturbances`.
///
/// Linear in the run's length and the number of disturbances (100 000 disturbances used to
/// take over a minute): each disturbance's window reaches to the next start on its PG, found
/// by binary search, and disturbances that share that next start share one [`Window`].
fn disturbance_metrics(model: &Model, traces: &[Vec<f64>], st: &[Steady]) -> Vec<DisturbanceMetrics> {
    let n_pg = model.pgs.len();
    let mut starts: Vec<Vec<f64>> = vec![Vec::new(); n_pg];
    for d in &model.disturbances {
        starts[d.pg].push(d.start);
    }
    starts.iter_mut().for_each(|s| s.sort_unstable_by(f64::total_cmp));
    let mut pgs: Vec<Option<PgRecovery>> = (0..n_pg).map(|i| st[i].freq.map(|f| PgRecovery::new(&traces[i], model.dt, 1.0 / f, st[i].amp))).collect();
    let mut out = Vec::with_capacity(model.disturbances.len());
    for d in &model.disturbances {
        let s = &starts[d.pg];
        let next_start = s.get(s.partition_point(|&x| x < d.end)).map_or(model.duration, |&x| x.min(model.duration));
        let (rec, res) = match &mut pgs[d.pg] {
            Some(r) => r.recovery(d.start, d.end, next_start),
            None => (None, None),
        };
        out.push(DisturbanceMetrics { index: d.source, target: model.pgs[d.pg].name.clone(), start: d.start, end: d.end, recovery_periods: rec, residual_phase_deg: res });
    }
    out
}

/// The recovery analysis of one oscillating PG's trace `x` (sampled every `h`), steady
/// period `period` and amplitude `amp`.
struct PgRecovery<'a> {
    x: &'a [f64],
    h: f64,
    period: f64,
    amp: f64,
    /// Every crossing of the whole trace (hysteresis band 10 % of `amp`), with its index.
    cross: Vec<(usize, f64)>,
    /// The windows seen so far, by the bits of their end time `until`.
    windows: std::collections::BTreeMap<u64, Window>,
}

/// What the disturbances whose window ends at one `until` share: the template cycle is the
/// last period before `until`, so the deviation from it is scanned once, backward from its end.
struct Window {
    /// Lowest index compared so far, going down from the last one, `(until - period) / h`
    /// (one above it: none yet).
    lo: usize,
    /// The latest index off the template, once found.
    bad: Option<usize>,
    /// First crossing from the template cycle on, once looked for.
    post: Option<Option<f64>>,
}

impl<'a> PgRecovery<'a> {
    fn new(x: &'a [f64], h: f64, period: f64, amp: f64) -> Self {
        let cross = crossing_iter(x, 0.0, h, 0.1 * amp).collect();
        PgRecovery { x, h, period, amp, cross, windows: Default::default() }
    }

    /// Recovery after a disturbance acting during `[start, end)`, judged against the steady
    /// cycle found in the last period before `until`.
    ///
    /// The template is that last cycle, extended backward with the period: it is the steady
    /// cycle with whatever phase shift the disturbance left. The recovery time is the last
    /// time after `end` at which θ_out differs from it by more than 5 % of `amp`.
    fn recovery(&mut self, start: f64, end: f64, until: f64) -> (Option<f64>, Option<f64>) {
        let (h, period) = (self.h, self.period);
        let t_last = until - period;
        if t_last - end < period {
            return (None, None);
        }
        let j0 = (end / h).ceil() as usize;
        let t_rec = match self.last_off_template(until, j0) {
            Some(j) => j as f64 * h,
            None => end,
        };
        // Still off the cycle in its last period before `until`: not recovered.
        let recovered = t_rec < t_last - period;
        if !recovered {
            return (None, None);
        }
        let rec = Some((t_rec - end) / period);
        // Residual phase: the last crossing before the disturbance, carried forward with the
        // period, against the first crossing in the template cycle.
        let before = ((start / h) as usize).min(self.x.len());
        let pre = self.cross[..self.cross.partition_point(|&(j, _)| j < before)].last().map(|c| c.1);
        let res = match (pre, self.first_crossing_after(until)) {
            (Some(a), Some(b)) => Some(wrap180(360.0 * (b - a) / period)),
            _ => None,
        };
        (rec, res)
    }

    /// The window ending at `until`.
    fn window(&mut self, until: f64) -> &mut Window {
        let j1 = ((until - self.period) / self.h).floor() as usize;
        self.windows.entry(until.to_bits()).or_insert(Window { lo: j1 + 1, bad: None, post: None })
    }

    /// The latest index in `j0..=j1` of the window ending at `until` where θ_out is off the
    /// template by more than 5 % of the amplitude.
    fn last_off_template(&mut self, until: f64, j0: usize) -> Option<usize> {
        let (x, h, period, tol) = (self.x, self.h, self.period, 0.05 * self.amp);
        let t_last = until - period;
        let w = self.window(until);
        if let Some(b) = w.bad {
            return (b >= j0).then_some(b);
        }
        while w.lo > j0 {
            w.lo -= 1;
            let t = w.lo as f64 * h;
            let n = ((t_last - t) / period).ceil();
            if (x[w.lo] - sample(x, h, t + n * period)).abs() > tol {
                w.bad = Some(w.lo);
                return w.bad;
            }
        }
        None
    }

    /// The first crossing in the template cycle of the window ending at `until`.
    fn first_crossing_after(&mut self, until: f64) -> Option<f64> {
        let (x, h, band) = (self.x, self.h, 0.1 * self.amp);
        let j_last = ((until - self.period) / h) as usize;
        let w = self.window(until);
        *w.post.get_or_insert_with(|| crossing_iter(&x[j_last.min(x.len())..], j_last as f64 * h, h, band).next().map(|c| c.1))
    }
}
