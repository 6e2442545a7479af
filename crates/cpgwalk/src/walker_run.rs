//! Running a walker to the end: the sampled trajectory and the gait metrics.

use crate::metrics::{self, Metrics};
use crate::model::Model;
use crate::run::{column, push_pg_columns, Run, RunError, PG_COLUMNS};
use crate::walker::{step, Touchdown, WalkerModel, WalkerState, FOOT_NAMES, PG_NAMES};
use crate::oscillator::VAR_NAMES;
use serde::Serialize;

/// Column names of a walker trajectory.
pub fn columns() -> Vec<String> {
    let mut c: Vec<String> = ["t", "hip_x", "hip_y", "knee_l_x", "knee_l_y", "knee_r_x", "knee_r_y", "toe_l_x", "toe_l_y", "toe_r_x", "toe_r_y", "neck_x", "neck_y", "head_x", "head_y", "elbow_l_x", "elbow_l_y", "elbow_r_x", "elbow_r_y", "hand_l_x", "hand_l_y", "hand_r_x", "hand_r_y", "hip_l", "hip_r", "knee_l", "knee_r", "shoulder_l", "shoulder_r", "elbow_l", "elbow_r", "stance", "contact_l", "contact_r", "ground_l", "ground_r"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    for pg in PG_NAMES {
        c.extend(PG_COLUMNS.iter().map(|v| format!("{pg}.{v}")));
    }
    for pg in PG_NAMES {
        c.extend(["c", "k", "b"].iter().map(|v| format!("{pg}.{v}")));
    }
    c.extend(FOOT_COLUMNS.iter().map(|s| s.to_string()));
    c
}

/// The feet's columns (issue 10), last: heel and ankle points (m) and the ankle angles (rad, +
/// = dorsiflexion). For point feet heel and ankle are the toe and the angles 0.
pub const FOOT_COLUMNS: [&str; 10] = ["heel_l_x", "heel_l_y", "heel_r_x", "heel_r_y", "ankle_l_x", "ankle_l_y", "ankle_r_x", "ankle_r_y", "ankle_l", "ankle_r"];

/// Index of the `stance` column (stored as 0 = left, 1 = right; written as `l`/`r`).
pub const STANCE_COLUMN: usize = 31;

/// Appends the sampled row of a walker state.
pub fn push_row(m: &WalkerModel, s: &WalkerState, out: &mut Vec<f64>) {
    let p = s.pose(m);
    out.push(s.t(m));
    for v in [p.hip, p.knee[0], p.knee[1], p.toe[0], p.toe[1], p.neck, p.head, p.elbow[0], p.elbow[1], p.hand[0], p.hand[1]] {
        out.push(v.x);
        out.push(v.y);
    }
    let a = &s.angles;
    out.extend_from_slice(&[a.hip[0], a.hip[1], a.knee[0], a.knee[1], a.shoulder[0], a.shoulder[1], a.elbow[0], a.elbow[1]]);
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
    for v in [p.heel[0], p.heel[1], p.ankle[0], p.ankle[1]] {
        out.push(v.x);
        out.push(v.y);
    }
    out.extend_from_slice(&s.ankle_angles(m));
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
    let (dt, n) = (m.net.dt, m.net.n_steps);
    let mut wanted: Vec<u64> = Vec::new();
    let mut i = 0u64;
    loop {
        let k = (i as f64 * frame_time / dt + 1e-9).floor() as u64;
        if k > n {
            break;
        }
        wanted.extend([k, (k + 1).min(n)]);
        i += 1;
    }
    wanted.sort_unstable();
    wanted.dedup();
    let columns = columns();
    let mut data = Vec::with_capacity(wanted.len() * columns.len());
    let mut s = WalkerState::new(m);
    let mut next = wanted.iter().peekable();
    for k in 0..=n {
        if k > 0 {
            step(m, &mut s);
            if let Some(e) = fault_of(m, &s) {
                return Err(e);
            }
        }
        if next.peek() == Some(&&k) {
            push_row(m, &s, &mut data);
            next.next();
        }
    }
    Ok((columns, data))
}

/// Runs a walker from its cold start to the end of its duration.
pub fn run_walker(m: &WalkerModel, mut progress: impl FnMut(u64, u64)) -> Result<WalkerRun, RunError> {
    let net: &Model = &m.net;
    let mut s = WalkerState::new(m);
    let columns = columns();
    let mut data = Vec::with_capacity((net.n_steps / net.sample_every + 1) as usize * columns.len());
    let mut trace = Vec::with_capacity((net.n_steps as usize + 1) * 4);
    push_row(m, &s, &mut data);
    trace.extend((0..4).map(|i| s.net.theta_out(i)));
    let mut steps: Vec<Touchdown> = Vec::new();
    let (mut pen, mut slip, mut back, mut back_run_max) = (0.0f64, 0.0f64, 0.0f64, s.hip.x);
    let (mut riser_hits, mut held_steps, mut in_contact) = (0usize, 0usize, false);
    let start_hip = s.hip;
    let mut steady_hip = None;
    let steady_from = m.net.steady_from;
    for k in 1..=net.n_steps {
        step(m, &mut s);
        if let Some(e) = fault_of(m, &s) {
            return Err(e);
        }
        let ev = s.events;
        if let Some(td) = ev.touchdown {
            steps.push(td);
            back_run_max = s.hip.x;
            in_contact = false;
        }
        if ev.riser_contact && !in_contact {
            riser_hits += 1;
            in_contact = true;
        }
        held_steps += ev.held as usize;
        back_run_max = back_run_max.max(s.hip.x);
        back = back.max(back_run_max - s.hip.x);
        let p = s.pose(m);
        // The point that carries the body: the toe (point feet: heel = toe), or the heel before
        // heel off.
        let carry = if s.on_toe { p.toe[s.stance] } else { p.heel[s.stance] };
        slip = slip.max((carry - s.stance_toe).length());
        pen = pen.max(s.depth());
        if steady_hip.is_none() && s.t(m) >= steady_from {
            steady_hip = Some((s.t(m), s.hip.x));
        }
        trace.extend((0..4).map(|i| s.net.theta_out(i)));
        if k % net.sample_every == 0 {
            push_row(m, &s, &mut data);
        }
        if k % 4096 == 0 {
            progress(k, net.n_steps);
        }
    }
    progress(net.n_steps, net.n_steps);
    let net_run = Run { columns: Vec::new(), data: Vec::new(), trace, n_pgs: 4 };
    let pg = metrics::compute(net, &net_run);
    let t_end = s.t(m);
    let steady: Vec<&Touchdown> = steps.iter().filter(|t| t.t >= steady_from).collect();
    let lengths: Vec<f64> = steady.windows(2).map(|w| w[1].at.x - w[0].at.x).collect();
    let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
    let step_length_m = mean(&lengths);
    let step_length_cv = step_length_m.filter(|_| lengths.len() >= 2).map(|mu| {
        let var = lengths.iter().map(|l| (l - mu) * (l - mu)).sum::<f64>() / (lengths.len() - 1) as f64;
        var.sqrt() / mu.abs().max(1e-12)
    });
    let cadence_spm = (steady.len() >= 2).then(|| 60.0 * (steady.len() - 1) as f64 / (steady[steady.len() - 1].t - steady[0].t));
    let (t0, x0) = steady_hip.unwrap_or((t_end, s.hip.x));
    let speed_mps = if t_end > t0 { (s.hip.x - x0) / (t_end - t0) } else { 0.0 };
    let mut last = 0.0;
    let mut stalled = false;
    for t in steps.iter().map(|t| t.t).chain(std::iter::once(t_end)) {
        stalled |= t - last > STALL_S;
        last = t;
    }
    let metrics = WalkerMetrics {
        steps: steps.iter().map(|t| StepRecord { t: t.t, foot: FOOT_NAMES[t.foot], x: t.at.x, y: t.at.y }).collect(),
        steady_from_s: steady_from,
        steady_steps: steady.len(),
        step_length_m,
        step_length_cv,
        cadence_spm,
        speed_mps,
        distance_m: s.hip.x - start_hip.x,
        height_gain_m: s.hip.y - start_hip.y,
        max_penetration_m: pen.max(0.0),
        max_stance_slip_m: slip,
        max_backward_travel_m_per_step: back,
        riser_hits,
        held_steps,
        stalled,
        pg,
    };
    Ok(WalkerRun { columns, data, steps, metrics })
}
