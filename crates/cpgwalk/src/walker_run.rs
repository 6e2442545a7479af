//! Running a walker to the end: the sampled trajectory and the gait metrics.

use crate::metrics::{self, Metrics};
use crate::model::Model;
use crate::layout::Layout;
use crate::run::{column, push_pg_columns, Run, RunError};
use crate::walker::{step, Touchdown, WalkerModel, WalkerState, FOOT_NAMES};
use crate::oscillator::VAR_NAMES;
use crate::vec2::Vec2;
use crate::human::{self, Measures};
use serde::Serialize;

/// Writes the gait rules of the step about to be taken into the model when it has style ramps
/// (`style_ramp.rs`; nothing before the first ramp starts, nor without ramps), and under `auto`
/// the controller values of the ramp in force. Never allocates.
pub fn apply_style_ramps(m: &mut WalkerModel, s: &WalkerState) {
    if let Some(r) = crate::style_ramp::latest(&m.gait_ramps, s.net.step) {
        m.gait = r.gait_at(s.net.step);
        if let (Some(a), crate::walker::Control::Auto(_)) = (r.auto, m.control) {
            m.control = crate::walker::Control::Auto(a);
        }
    }
}

/// Column names of a walker trajectory ([`Layout::walker`]).
pub fn columns() -> Vec<String> {
    Layout::walker().names()
}

/// Appends the sampled row of a walker state, in the order of [`Layout::walker`].
pub fn push_row(m: &WalkerModel, s: &WalkerState, out: &mut Vec<f64>) {
    let p = s.pose(m);
    out.push(s.t(m));
    for v in p.points() {
        out.push(v.x);
        out.push(v.y);
    }
    out.extend_from_slice(&s.angles.values());
    out.push(s.stance as f64);
    // A foot is in contact while it carries the body or, in double support, trails.
    let down = |f: usize| (s.stance == f || (s.trail.is_some() && s.swing() == f)) as u8 as f64;
    out.extend_from_slice(&[down(0), down(1)]);
    out.push(m.terrain.course(0).height(p.toe[0].x));
    out.push(m.terrain.course(1).height(p.toe[1].x));
    push_pg_columns(&m.net, &s.net, out);
    for pg in 0..4 {
        let q = s.net.params[pg];
        out.extend_from_slice(&[q.pg.c, q.joint.k, q.joint.b]);
    }
}

/// One touchdown, as written to `metrics.json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StepRecord {
    /// Time, s.
    pub t: f64,
    /// `"l"` or `"r"`.
    pub foot: &'static str,
    /// Where, m.
    pub x: f64,
    /// Ground height there, m.
    pub y: f64,
}

/// Gait metrics of a walker run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WalkerMetrics {
    /// Every touchdown.
    pub steps: Vec<StepRecord>,
    /// Start of the steady part, s.
    pub steady_from_s: f64,
    /// Number of touchdowns in the steady part.
    pub steady_steps: usize,
    /// Mean distance between consecutive touchdowns in the steady part, m.
    pub step_length_m: Option<f64>,
    /// Coefficient of variation of those step lengths.
    pub step_length_cv: Option<f64>,
    /// Steps per minute in the steady part.
    pub cadence_spm: Option<f64>,
    /// Mean forward speed of the hip in the steady part, m/s.
    pub speed_mps: f64,
    /// Forward travel of the hip over the whole run, m.
    pub distance_m: f64,
    /// Rise of the hip over the whole run, m.
    pub height_gain_m: f64,
    /// Deepest any toe, knee or shank went below the ground, m.
    pub max_penetration_m: f64,
    /// Largest movement of a stance toe from where it landed, m.
    pub max_stance_slip_m: f64,
    /// Largest backward travel of the hip within one step, m.
    pub max_backward_travel_m_per_step: f64,
    /// Swings in which the PG-driven toe or shank would have run into a riser (the knee
    /// reflex or a block then keeps it out: it is reported, never drawn through).
    pub riser_hits: usize,
    /// Time steps (of `dt`, not walking steps) in which the no-backward-travel constraint held
    /// the stance hip.
    pub held_steps: usize,
    /// Whether there was no touchdown for 2 s at some point.
    pub stalled: bool,
    /// The human measures from the trajectory's points (double support, joint peaks, arm
    /// swing, toe clearance, hip excursion; [`crate::human`]).
    #[serde(flatten)]
    pub human: Measures,
    /// The PG metrics (frequency, amplitude, phases).
    #[serde(flatten)]
    pub pg: Metrics,
}

/// A finished walker run.
#[derive(Clone, Debug)]
pub struct WalkerRun {
    /// Column names.
    pub columns: Vec<String>,
    /// Sampled rows, row-major.
    pub data: Vec<f64>,
    /// The touchdowns.
    pub steps: Vec<Touchdown>,
    /// The metrics.
    pub metrics: WalkerMetrics,
}

impl WalkerRun {
    /// One sampled column by name.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        column(&self.columns, &self.data, name)
    }
}

/// Steps per minute of `touchdowns` touchdowns spread over `span` seconds (first to last);
/// `None` for fewer than two or no time between them. The run's `cadence_spm` and the live
/// [`crate::live::GaitStats::cadence`] both come from here.
pub fn cadence_spm(touchdowns: usize, span: f64) -> Option<f64> {
    (touchdowns >= 2 && span > 0.0).then(|| 60.0 * (touchdowns - 1) as f64 / span)
}

/// Time without a touchdown that counts as a stall, s.
pub const STALL_S: f64 = 2.0;

/// The fault of a walker state as a [`RunError`], if it has one.
fn fault_of(m: &WalkerModel, s: &WalkerState) -> Option<RunError> {
    if let Some(f) = s.net.fault {
        return Some(RunError::NonFinite { t: f.t, pg: m.net.pgs[f.pg].name.clone(), var: VAR_NAMES[f.var] });
    }
    s.body_fault.then(|| RunError::NonFinite { t: s.t(m), pg: "body".into(), var: "hip" })
}

/// Trajectory rows (the columns of [`columns`]) at just the steps around every frame time
/// `i·frame_time`: the step at or before it and the one after, so that an animation clip can
/// interpolate across one `dt`. The walker is run again from its start for this — it is
/// deterministic, and a run is milliseconds per simulated second — which keeps memory
/// proportional to the frames instead of to every step. `cpgwalk run --bvh/--glb/--gif` and the
/// viewer's downloads both take their rows from here, so their files are the same bytes.
pub fn rows_around_frames(m: &WalkerModel, frame_time: f64) -> Result<(Vec<String>, Vec<f64>), RunError> {
    let columns = columns();
    let mut data = Vec::new();
    each_row_around_frames(m, frame_time, |row| data.extend_from_slice(row))?;
    Ok((columns, data))
}

/// The rows of [`rows_around_frames`], handed to `f` one at a time instead of kept, so that
/// a caller keeps only what it needs (the animation exports keep 11 of the columns).
pub fn each_row_around_frames(m: &WalkerModel, frame_time: f64, f: impl FnMut(&[f64])) -> Result<(), RunError> {
    let (dt, n) = (m.net.dt, m.net.n_steps);
    let mut times: Vec<f64> = Vec::new();
    let mut i = 0u64;
    loop {
        let t = i as f64 * frame_time;
        if (t / dt + 1e-9).floor() as u64 > n {
            break;
        }
        times.push(t);
        i += 1;
    }
    each_row_around_times(m, &times, f)
}

/// Trajectory rows at just the steps around each of `times` (s since the start, any order):
/// the step at or before each time and the one after, as [`rows_around_frames`] does for
/// evenly spaced frames. Times past the run's end get its last step.
pub fn rows_around_times(m: &WalkerModel, times: &[f64]) -> Result<(Vec<String>, Vec<f64>), RunError> {
    let columns = columns();
    let mut data = Vec::new();
    each_row_around_times(m, times, |row| data.extend_from_slice(row))?;
    Ok((columns, data))
}

/// The rows of [`rows_around_times`], handed to `f` one at a time.
pub fn each_row_around_times(m: &WalkerModel, times: &[f64], mut f: impl FnMut(&[f64])) -> Result<(), RunError> {
    let (dt, n) = (m.net.dt, m.net.n_steps);
    let mut wanted: Vec<u64> = Vec::with_capacity(2 * times.len());
    for &t in times {
        let k = ((t.max(0.0) / dt + 1e-9).floor() as u64).min(n);
        wanted.extend([k, (k + 1).min(n)]);
    }
    wanted.sort_unstable();
    wanted.dedup();
    let mut row = Vec::with_capacity(columns().len());
    let mut s = WalkerState::new(m);
    let mut next = wanted.iter().peekable();
    let mut own = m.clone();
    for k in 0..=n {
        if k > 0 {
            apply_style_ramps(&mut own, &s);
            let m = &own;
            step(m, &mut s);
            if let Some(e) = fault_of(m, &s) {
                return Err(e);
            }
        }
        if next.peek() == Some(&&k) {
            row.clear();
            push_row(m, &s, &mut row);
            f(&row);
            next.next();
        }
    }
    Ok(())
}

/// What a walker run measures as it goes, one step at a time.
struct Tally {
    steps: Vec<Touchdown>,
    pen: f64,
    slip: f64,
    back: f64,
    back_run_max: f64,
    riser_hits: usize,
    held_steps: usize,
    in_contact: bool,
    start_hip: Vec2,
    steady_hip: Option<(f64, f64)>,
}

impl Tally {
    fn new(s: &WalkerState) -> Self {
        Tally { steps: Vec::new(), pen: 0.0, slip: 0.0, back: 0.0, back_run_max: s.hip.x, riser_hits: 0, held_steps: 0, in_contact: false, start_hip: s.hip, steady_hip: None }
    }

    /// Takes in the state after a step: touchdowns, riser contacts, holds, backward travel,
    /// stance slip, penetration, and the hip where the steady part starts.
    fn observe(&mut self, m: &WalkerModel, s: &WalkerState) {
        let ev = s.events;
        if let Some(td) = ev.touchdown {
            self.steps.push(td);
            self.back_run_max = s.hip.x;
            self.in_contact = false;
        }
        if ev.riser_contact && !self.in_contact {
            self.riser_hits += 1;
            self.in_contact = true;
        }
        self.held_steps += ev.held as usize;
        self.back_run_max = self.back_run_max.max(s.hip.x);
        self.back = self.back.max(self.back_run_max - s.hip.x);
        // The point that carries the body: the toe (point feet), or with feet the heel before
        // heel off, then the toe (or a nosing under the sole).
        let carry = s.carrying_point(m);
        self.slip = self.slip.max((carry - s.stance_toe).length());
        self.pen = self.pen.max(s.depth());
        if self.steady_hip.is_none() && s.t(m) >= m.net.steady_from {
            self.steady_hip = Some((s.t(m), s.hip.x));
        }
    }

    /// The gait metrics at the end of the run (final state `s`), with the network's `pg`.
    fn metrics(&self, m: &WalkerModel, s: &WalkerState, pg: Metrics, human: Measures) -> WalkerMetrics {
        let steady_from = m.net.steady_from;
        let t_end = s.t(m);
        let steady: Vec<&Touchdown> = self.steps.iter().filter(|t| t.t >= steady_from).collect();
        let lengths: Vec<f64> = steady.windows(2).map(|w| w[1].at.x - w[0].at.x).collect();
        let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
        let step_length_m = mean(&lengths);
        let step_length_cv = step_length_m.filter(|_| lengths.len() >= 2).map(|mu| {
            let var = lengths.iter().map(|l| (l - mu) * (l - mu)).sum::<f64>() / (lengths.len() - 1) as f64;
            var.sqrt() / mu.abs().max(1e-12)
        });
        let cadence_spm = steady.last().and_then(|last| cadence_spm(steady.len(), last.t - steady[0].t));
        let (t0, x0) = self.steady_hip.unwrap_or((t_end, s.hip.x));
        let speed_mps = if t_end > t0 { (s.hip.x - x0) / (t_end - t0) } else { 0.0 };
        let mut last = 0.0;
        let mut stalled = false;
        for t in self.steps.iter().map(|t| t.t).chain(std::iter::once(t_end)) {
            stalled |= t - last > STALL_S;
            last = t;
        }
        WalkerMetrics {
            steps: self.steps.iter().map(|t| StepRecord { t: t.t, foot: FOOT_NAMES[t.foot], x: t.at.x, y: t.at.y }).collect(),
            steady_from_s: steady_from,
            steady_steps: steady.len(),
            step_length_m,
            step_length_cv,
            cadence_spm,
            speed_mps,
            distance_m: s.hip.x - self.start_hip.x,
            height_gain_m: s.hip.y - self.start_hip.y,
            max_penetration_m: self.pen.max(0.0),
            max_stance_slip_m: self.slip,
            max_backward_travel_m_per_step: self.back,
            riser_hits: self.riser_hits,
            held_steps: self.held_steps,
            stalled,
            human,
            pg,
        }
    }
}

/// Runs a walker from its cold start to the end of its duration.
pub fn run_walker(m: &WalkerModel, mut progress: impl FnMut(u64, u64)) -> Result<WalkerRun, RunError> {
    let mut s = WalkerState::new(m);
    let mut r = Recorder::new(m, &s);
    let mut own = m.clone();
    for k in 1..=m.net.n_steps {
        apply_style_ramps(&mut own, &s);
        let m = &own;
        step(m, &mut s);
        r.observe(m, &s, k)?;
        if k % 4096 == 0 {
            progress(k, m.net.n_steps);
        }
    }
    progress(m.net.n_steps, m.net.n_steps);
    Ok(r.finish(m, &s))
}

/// What is recorded of a walker run in progress. [`run_walker`] steps its walker alone;
/// [`crate::batch_run`] steps many in a batch.
pub(crate) struct Recorder {
    data: Vec<f64>,
    trace: Vec<f64>,
    tally: Tally,
}

impl Recorder {
    /// The record of a walker at its cold start `s`: its first row and θ_out.
    pub fn new(m: &WalkerModel, s: &WalkerState) -> Recorder {
        let net: &Model = &m.net;
        let mut data = Vec::with_capacity((net.n_steps / net.sample_every + 1) as usize * Layout::walker().len());
        let mut trace = Vec::with_capacity((net.n_steps as usize + 1) * 4);
        push_row(m, s, &mut data);
        trace.extend((0..4).map(|i| s.net.theta_out(i)));
        Recorder { data, trace, tally: Tally::new(s) }
    }

    /// Takes in the walker `s` after its step `k` (1-based); a fault ends the run.
    pub fn observe(&mut self, m: &WalkerModel, s: &WalkerState, k: u64) -> Result<(), RunError> {
        if let Some(e) = fault_of(m, s) {
            return Err(e);
        }
        self.tally.observe(m, s);
        self.trace.extend((0..4).map(|i| s.net.theta_out(i)));
        if k % m.net.sample_every == 0 {
            push_row(m, s, &mut self.data);
        }
        Ok(())
    }

    /// The finished run (`s` the walker at its end).
    pub fn finish(self, m: &WalkerModel, s: &WalkerState) -> WalkerRun {
        let net_run = Run { columns: Vec::new(), data: Vec::new(), trace: self.trace, n_pgs: 4 };
        let pg = metrics::compute(&m.net, &net_run);
        let human = human::measures(&Layout::walker(), &self.data, m.net.steady_from, |foot, x| m.terrain.course(foot).height(x));
        let metrics = self.tally.metrics(m, s, pg, human);
        WalkerRun { columns: columns(), data: self.data, steps: self.tally.steps, metrics }
    }
}
