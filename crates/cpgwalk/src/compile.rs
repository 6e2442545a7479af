//! `compile()`: validates a [`Spec`] once and builds the immutable [`Model`].

use crate::analysis;
use crate::error::ScenarioError;
use crate::model::{DisturbanceModel, Integrator, Link, Model, PgModel, ScheduleSlot};
use crate::oscillator::{STATE_LEN, VAR_NAMES};
use crate::params::{JointParams, Param, PgJointParams, PgParams};
use crate::spec::{Spec, Target};

/// Allowed range of `duration`, s.
pub const DURATION_RANGE: (f64, f64) = (0.001, 3600.0);
/// Allowed range of `dt`, s (the stability check may ask for less).
pub const DT_RANGE: (f64, f64) = (1e-6, 0.05);
/// Allowed range of a coupling weight `w`.
pub const W_RANGE: (f64, f64) = (-10.0, 10.0);
/// Allowed range of a disturbance value, rad.
pub const DISTURBANCE_RANGE: (f64, f64) = (-100.0, 100.0);
/// Allowed range of an initial state value.
pub const INIT_RANGE: (f64, f64) = (-100.0, 100.0);
/// Most PGs in one network.
pub const MAX_PGS: usize = 1000;

type R<T> = Result<T, ScenarioError>;

/// Checks that `v` is finite and within `[lo, hi]`.
pub(crate) fn in_range(key: &str, v: f64, (lo, hi): (f64, f64), unit: &str) -> R<f64> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(v)
    } else {
        let unit = if unit.is_empty() { String::new() } else { format!(" {unit}") };
        Err(ScenarioError::invalid(key, v, format!("must be a finite number from {lo} to {hi}{unit}")))
    }
}

fn param(key: &str, v: Option<f64>, p: Param, default: f64) -> R<f64> {
    in_range(key, v.unwrap_or(default), p.range(), unit_of(p))
}

/// The unit of a parameter, for messages and docs.
pub fn unit_of(p: Param) -> &'static str {
    match p {
        Param::T1 | Param::T2 => "s",
        Param::M => "kg·m²",
        Param::K => "N·m/rad",
        Param::Damping => "N·m·s/rad",
        Param::B | Param::W | Param::C => "",
    }
}

/// The deterministic default initial state of PG `i` of `n`: `x1 = 0.1`, `x2 = 0.1·i/n`,
/// the rest 0. It breaks the left/right symmetry of each PG and differs between PGs, since a
/// network whose PGs all start alike sits on a dead equilibrium.
pub fn default_init(i: usize, n: usize) -> [f64; STATE_LEN] {
    [0.1, 0.1 * i as f64 / n as f64, 0.0, 0.0, 0.0, 0.0]
}

/// Resolves a target (name, list of names or `"*"`) to PG indices.
pub(crate) fn resolve_target(key: &str, t: &Target, names: &[&str]) -> R<Vec<usize>> {
    let one = |n: &str| -> R<usize> {
        names.iter().position(|m| *m == n).ok_or_else(|| {
            ScenarioError::invalid(key, format!("\"{n}\""), format!("must name an oscillator: one of {}, or \"*\"", names.join(", ")))
        })
    };
    let out = match t {
        Target::One(s) if s == "*" => (0..names.len()).collect(),
        Target::One(s) => vec![one(s)?],
        Target::Many(v) if v.is_empty() => return Err(ScenarioError::invalid(key, "[]", "must name at least one oscillator")),
        Target::Many(v) => {
            let mut out = Vec::new();
            for s in v {
                let i = one(s)?;
                if out.contains(&i) {
                    return Err(ScenarioError::invalid(key, format!("\"{s}\""), "is listed twice"));
                }
                out.push(i);
            }
            out
        }
    };
    Ok(out)
}

/// Validates `spec` and builds the model. Errors name the key (as a dotted path); use
/// [`crate::compile_toml`] to also get line numbers.
pub fn compile(spec: &Spec) -> R<Model> {
    if spec.walker.is_some() {
        return Err(ScenarioError::invalid("walker", "[walker]", "this is a walker scenario: compile it with walker_compile::compile_walker (or compile_scenario)"));
    }
    if spec.terrain.is_some() {
        return Err(ScenarioError::invalid("terrain", "[terrain]", "terrain needs a [walker] table: a network of oscillators has no ground"));
    }
    let duration = in_range("duration", spec.duration, DURATION_RANGE, "s")?;
    let dt = in_range("dt", spec.dt.unwrap_or(0.001), DT_RANGE, "s")?;
    if dt > duration {
        return Err(ScenarioError::invalid("dt", dt, format!("must not exceed duration = {duration} s")));
    }
    let integrator = match spec.integrator.as_deref().unwrap_or("rk4") {
        "rk4" => Integrator::Rk4,
        "euler" => Integrator::Euler,
        other => return Err(ScenarioError::invalid("integrator", format!("\"{other}\""), "must be \"rk4\" or \"euler\"")),
    };
    let sample_rate = in_range("sample_rate", spec.sample_rate.unwrap_or(200.0), (0.01, 1.0 / dt), "Hz (at most 1/dt)")?;
    let every = 1.0 / (sample_rate * dt);
    let sample_every = every.round();
    if (every - sample_every).abs() > 1e-6 * every || sample_every < 1.0 {
        return Err(ScenarioError::invalid(
            "sample_rate",
            sample_rate,
            format!("1/sample_rate must be a whole number of steps of dt = {dt} s (e.g. {} Hz)", 1.0 / (dt * every.round().max(1.0))),
        ));
    }
    let n_steps = (duration / dt).round() as u64;

    let pgs = compile_pgs(spec)?;
    check_run_size(n_steps, dt, sample_every as u64, 1 + pgs.len() * crate::run::PG_COLUMNS.len(), pgs.len())?;
    let names: Vec<&str> = pgs.iter().map(|p| p.name.as_str()).collect();
    let links = compile_links(spec, &names)?;

    let mut disturbances = Vec::new();
    let mut quiet_from: f64 = 0.0;
    for (j, d) in spec.disturbances.iter().enumerate() {
        let key = |k: &str| format!("disturbance[{j}].{k}");
        let start = in_range(&key("start"), d.start, (0.0, duration), "s")?;
        let end = in_range(&key("end"), d.end, (0.0, duration), "s")?;
        if end <= start {
            return Err(ScenarioError::invalid(key("end"), end, format!("must be later than start = {start} s")));
        }
        let value = in_range(&key("value"), d.value, DISTURBANCE_RANGE, "rad")?;
        quiet_from = quiet_from.max(end);
        for pg in resolve_target(&key("target"), &d.target, &names)? {
            disturbances.push(DisturbanceModel { source: j, pg, start, end, start_step: to_step(start, dt), end_step: to_step(end, dt), value });
        }
    }

    let mut schedule = Vec::new();
    for (j, s) in spec.schedule.iter().enumerate() {
        let key = |k: &str| format!("schedule[{j}].{k}");
        let at = in_range(&key("at"), s.at, (0.0, duration), "s")?;
        let ramp = in_range(&key("ramp"), s.ramp.unwrap_or(0.0), (0.0, duration), "s")?;
        let targets = resolve_target(&key("target"), &s.target, &names)?;
        if s.set.is_empty() {
            return Err(ScenarioError::invalid(key("set"), "{}", "must set at least one parameter"));
        }
        quiet_from = quiet_from.max(at + ramp);
        for (k, &v) in &s.set {
            let Some(p) = Param::from_key(k) else {
                let all: Vec<&str> = Param::ALL.iter().map(|p| p.key()).collect();
                return Err(ScenarioError::invalid(key(&format!("set.{k}")), v, format!("unknown parameter; allowed: {}", all.join(", "))));
            };
            let v = in_range(&key(&format!("set.{k}")), v, p.range(), unit_of(p))?;
            for &pg in &targets {
                schedule.push(ScheduleSlot { source: j, pg, param: p, value: v, at_step: to_step(at, dt), ramp_steps: (ramp / dt).round() as u64 });
            }
        }
    }
    schedule.sort_by_key(|s| s.at_step);

    let steady_from = match spec.metrics.and_then(|m| m.steady_from) {
        Some(v) => in_range("metrics.steady_from", v, (0.0, duration), "s")?,
        None => (quiet_from + 0.5 * (duration - quiet_from)).max(0.5 * duration),
    };

    let mut model = Model {
        name: spec.name.clone().unwrap_or_default(),
        duration,
        dt,
        n_steps,
        sample_every: sample_every as u64,
        integrator,
        pgs,
        links,
        disturbances,
        schedule,
        steady_from,
        in_start: Vec::new(),
        in_from: Vec::new(),
        in_w: Vec::new(),
        dist_index: Default::default(),
    };
    model.index_links();
    model.index_disturbances();
    check_stability(&model)?;
    Ok(model)
}

/// The most values a run may keep in memory in either of its tables (the sampled trajectory,
/// and the full-rate θ_out trace the metrics read): 10⁸ (800 MB).
pub const MAX_RUN_VALUES: u64 = 100_000_000;

/// How many values a run keeps: its trajectory (`n_steps / sample_every + 1` rows of
/// `columns`) and its full-rate trace (`n_steps + 1` rows of `pgs`).
pub fn run_values(n_steps: u64, sample_every: u64, columns: usize, pgs: usize) -> (u64, u64) {
    let rows = n_steps / sample_every.max(1) + 1;
    (rows.saturating_mul(columns as u64), (n_steps + 1).saturating_mul(pgs as u64))
}

/// Rejects a run whose trajectory or full-rate trace ([`run_values`]) would not fit in
/// [`MAX_RUN_VALUES`].
pub(crate) fn check_run_size(n_steps: u64, dt: f64, sample_every: u64, columns: usize, pgs: usize) -> R<()> {
    let sample_rate = 1.0 / (sample_every as f64 * dt);
    let rows = n_steps / sample_every.max(1) + 1;
    let (table, trace) = run_values(n_steps, sample_every, columns, pgs);
    if table > MAX_RUN_VALUES {
        return Err(ScenarioError::invalid(
            "sample_rate",
            sample_rate,
            format!("gives {rows} rows × {columns} columns = {table} values, more than the {MAX_RUN_VALUES} a run may hold: lower sample_rate or duration"),
        ));
    }
    if trace > MAX_RUN_VALUES {
        return Err(ScenarioError::invalid(
            "dt",
            dt,
            format!("gives {n_steps} steps × {pgs} PGs = {trace} full-rate values, more than the {MAX_RUN_VALUES} a run may hold: raise dt or shorten duration"),
        ));
    }
    Ok(())
}

/// The first step whose start time is at or after `t` (with a tolerance for rounding).
pub(crate) fn to_step(t: f64, dt: f64) -> u64 {
    (t / dt - 1e-9).ceil().max(0.0) as u64
}

fn compile_pgs(spec: &Spec) -> R<Vec<PgModel>> {
    let n = spec.oscillators.len();
    if n == 0 {
        return Err(ScenarioError::invalid("oscillator", "[]", "at least one [[oscillator]] table is required"));
    }
    if n > MAX_PGS {
        return Err(ScenarioError::invalid("oscillator", n, format!("at most {MAX_PGS} oscillators")));
    }
    let mut pgs: Vec<PgModel> = Vec::with_capacity(n);
    for (i, o) in spec.oscillators.iter().enumerate() {
        let key = |k: &str| format!("oscillator[{i}].{k}");
        if o.name.is_empty() || o.name.contains(|c: char| c.is_whitespace() || c == ',' || c == '"' || c == '*') {
            return Err(ScenarioError::invalid(key("name"), format!("\"{}\"", o.name), "must be non-empty, without spaces, commas, quotes or '*'"));
        }
        if let Some(prev) = pgs.iter().position(|p| p.name == o.name) {
            return Err(ScenarioError::invalid(key("name"), format!("\"{}\"", o.name), format!("duplicate: oscillator[{prev}] has the same name")));
        }
        let r = PgParams::REFERENCE;
        let pg = PgParams {
            t1: param(&key("T1"), o.T1, Param::T1, r.t1)?,
            t2: param(&key("T2"), o.T2, Param::T2, r.t2)?,
            b_adapt: param(&key("B"), o.B, Param::B, r.b_adapt)?,
            w_mutual: param(&key("W"), o.W, Param::W, r.w_mutual)?,
            c: param(&key("c"), o.c, Param::C, r.c)?,
        };
        let j = o.joint.unwrap_or_default();
        let jr = JointParams::REFERENCE;
        let joint = JointParams {
            m: param(&key("joint.M"), j.M, Param::M, jr.m)?,
            k: param(&key("joint.k"), j.k, Param::K, jr.k)?,
            b: param(&key("joint.b"), j.b, Param::Damping, jr.b)?,
        };
        let mut init = default_init(i, n);
        if let Some(spec_init) = o.init {
            for (v, (slot, name)) in spec_init.values().into_iter().zip(init.iter_mut().zip(VAR_NAMES)) {
                if let Some(v) = v {
                    *slot = in_range(&key(&format!("init.{name}")), v, INIT_RANGE, "")?;
                }
            }
        }
        pgs.push(PgModel { name: o.name.clone(), params: PgJointParams { pg, joint }, feedback: o.feedback.unwrap_or(true), init });
    }
    Ok(pgs)
}

fn compile_links(spec: &Spec, names: &[&str]) -> R<Vec<Link>> {
    let mut links: Vec<(Link, usize)> = Vec::new();
    for (j, c) in spec.couplings.iter().enumerate() {
        let key = |k: &str| format!("coupling[{j}].{k}");
        let from = resolve_target(&key("from"), &Target::One(c.from.clone()), names);
        let to = resolve_target(&key("to"), &Target::One(c.to.clone()), names);
        let (from, to) = match (from, to, c.from == "*" || c.to == "*") {
            (_, _, true) => return Err(ScenarioError::invalid(key(if c.from == "*" { "from" } else { "to" }), "\"*\"", "must name one oscillator")),
            (Ok(f), Ok(t), _) => (f[0], t[0]),
            (Err(e), _, _) | (_, Err(e), _) => return Err(e),
        };
        if from == to {
            return Err(ScenarioError::invalid(key("to"), format!("\"{}\"", c.to), "must differ from `from` (no self-coupling; use W for that)"));
        }
        let w = in_range(&key("w"), c.w, W_RANGE, "")?;
        let mut add = |l: Link| -> R<()> {
            if let Some((_, prev)) = links.iter().find(|(m, _)| m.from == l.from && m.to == l.to) {
                return Err(ScenarioError::invalid(
                    key("to"),
                    format!("\"{}\"", names[l.to]),
                    format!("duplicate link {} -> {} (already made by coupling[{prev}])", names[l.from], names[l.to]),
                ));
            }
            links.push((l, j));
            Ok(())
        };
        add(Link { from, to, w })?;
        if c.symmetric.unwrap_or(false) {
            add(Link { from: to, to: from, w })?;
        }
    }
    // Boundedness: every term of dx/dt but the excitatory couplings pulls x down, so with
    // Σ w⁺ < 1 into every PG the firing rates stay bounded; at exactly 1 the adaptation
    // keeps them bounded (two PGs at w = +1 lock in phase with amplitude 1.24 rad). Above,
    // the network can grow without bound (a symmetric pair at w = +2 reaches 1e268 in 60 s).
    for to in 0..names.len() {
        let excit: f64 = links.iter().filter(|(l, _)| l.to == to && l.w > 0.0).map(|(l, _)| l.w).sum();
        if excit > 1.0 + 1e-12 {
            let (l, j) = links.iter().rev().find(|(l, _)| l.to == to && l.w > 0.0).copied().unwrap_or((links[0].0, 0));
            return Err(ScenarioError::invalid(
                format!("coupling[{j}].w"),
                l.w,
                format!("excitatory input into '{}' sums to {excit} > 1: the network could grow without bound (keep the positive weights into each oscillator at a total of 1 or less)", names[to]),
            ));
        }
    }
    Ok(links.into_iter().map(|(l, _)| l).collect())
}

/// Rejects a `dt` too coarse for the stiffest values each PG takes (its initial parameters
/// and every scheduled value, combined worst-case).
fn check_stability(model: &Model) -> R<()> {
    for (i, pg) in model.pgs.iter().enumerate() {
        let mut worst = pg.params;
        for s in model.schedule.iter().filter(|s| s.pg == i) {
            let v = s.value;
            let w = &mut worst;
            match s.param {
                Param::T1 => w.pg.t1 = w.pg.t1.min(v),
                Param::T2 => w.pg.t2 = w.pg.t2.min(v),
                Param::B => w.pg.b_adapt = w.pg.b_adapt.max(v),
                Param::W => w.pg.w_mutual = w.pg.w_mutual.max(v),
                Param::C => {}
                Param::M => w.joint.m = w.joint.m.min(v),
                Param::K => w.joint.k = w.joint.k.max(v),
                Param::Damping => w.joint.b = w.joint.b.max(v),
            }
        }
        let margin = analysis::step_margin(model.integrator, &worst, pg.feedback, model.input_weight(i), model.dt);
        if margin < 1.0 {
            let max_dt = model.dt * margin;
            return Err(ScenarioError::invalid(
                "dt",
                model.dt,
                format!(
                    "too large for oscillator '{}' with {} (stability margin {margin:.2} < 1): use dt <= {max_dt:.2e} s, for accuracy about {:.1e} s",
                    pg.name,
                    model.integrator.key(),
                    max_dt / 4.0
                ),
            ));
        }
    }
    Ok(())
}
