//! `compile()`: validates a [`Spec`] once and builds the immutable [`Model`].

use crate::analysis;
use crate::compile_links::{compile_links, resolve_in, Names};
use crate::compile_pg::compile_pgs;
use crate::error::ScenarioError;
use crate::model::{DisturbanceModel, Integrator, Model, PgModel, ScheduleSlot};
use crate::params::{Param, PgJointParams};
use crate::spec::Spec;

pub(crate) use crate::compile_links::resolve_target;
pub use crate::compile_pg::default_init;

pub use crate::limits::{unit_of, DISTURBANCE_RANGE, DT_RANGE, DURATION_RANGE, INIT_RANGE, MAX_PGS, W_RANGE};
pub(crate) use crate::limits::in_range;

type R<T> = Result<T, ScenarioError>;

/// Validates `spec` and builds the model. Errors name the key (as a dotted path); use
/// [`crate::compile_toml`] to also get line numbers.
///
/// The phases, in order: the network-only guard, timing, oscillators (and the run's size),
/// links, disturbances, schedule, the steady part, then the stability of the time step.
pub fn compile(spec: &Spec) -> R<Model> {
    network_only(spec)?;
    let t = compile_timing(spec)?;
    let pgs = compile_pgs(spec)?;
    check_run_size(t.n_steps, t.dt, t.sample_every, 1 + pgs.len() * crate::run::PG_COLUMNS.len(), pgs.len())?;
    let names = Names::new(pgs.iter().map(|p| p.name.as_str()).collect());
    let links = compile_links(spec, &names)?;
    let (disturbances, quiet_d) = compile_disturbances(spec, &t, &names)?;
    let (schedule, quiet_s) = compile_schedule(spec, &t, &names, &pgs)?;
    let quiet_from = quiet_d.max(quiet_s);
    let steady_from = match spec.metrics.and_then(|m| m.steady_from) {
        Some(v) => in_range("metrics.steady_from", v, (0.0, t.duration), "s")?,
        None => (quiet_from + 0.5 * (t.duration - quiet_from)).max(0.5 * t.duration),
    };
    let mut model = Model {
        name: spec.name.clone().unwrap_or_default(),
        duration: t.duration,
        dt: t.dt,
        n_steps: t.n_steps,
        sample_every: t.sample_every,
        integrator: t.integrator,
        pgs,
        links,
        disturbances,
        schedule,
        steady_from,
        in_start: Vec::new(),
        in_from: Vec::new(),
        in_w: Vec::new(),
        pg_lanes: None,
        dist_index: Default::default(),
    };
    model.index_links();
    model.index_disturbances();
    check_stability(&model)?;
    Ok(model)
}

/// A walker's or a terrain's table has no place in a network scenario.
fn network_only(spec: &Spec) -> R<()> {
    if spec.walker.is_some() {
        return Err(ScenarioError::invalid("walker", "[walker]", "this is a walker scenario: compile it with walker_compile::compile_walker (or compile_scenario)"));
    }
    if spec.terrain.is_some() {
        return Err(ScenarioError::invalid("terrain", "[terrain]", "terrain needs a [walker] table: a network of oscillators has no ground"));
    }
    Ok(())
}

/// The time base of a run.
struct Timing {
    duration: f64,
    dt: f64,
    integrator: Integrator,
    sample_every: u64,
    n_steps: u64,
}

/// `duration`, `dt`, `integrator` and `sample_rate` (a whole number of steps per row).
fn compile_timing(spec: &Spec) -> R<Timing> {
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
    Ok(Timing { duration, dt, integrator, sample_every: sample_every as u64, n_steps: (duration / dt).round() as u64 })
}

/// The `[[disturbance]]` tables, one entry per target PG, and the time the last one ends.
fn compile_disturbances(spec: &Spec, t: &Timing, names: &Names) -> R<(Vec<DisturbanceModel>, f64)> {
    let (duration, dt) = (t.duration, t.dt);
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
        for pg in resolve_in(&key("target"), &d.target, names)? {
            disturbances.push(DisturbanceModel { source: j, pg, start, end, start_step: to_step(start, dt), end_step: to_step(end, dt), value });
        }
    }
    Ok((disturbances, quiet_from))
}

/// Longest `[[schedule]]` ramp in a run shorter than it, s.
pub const MAX_RAMP_S: f64 = 3600.0;

/// The `[[schedule]]` tables, one slot per target PG and parameter, sorted by start step
/// (stable), and the time the last change is complete. A parameter the target's kind does
/// not have is refused.
fn compile_schedule(spec: &Spec, t: &Timing, names: &Names, pgs: &[PgModel]) -> R<(Vec<ScheduleSlot>, f64)> {
    let (duration, dt) = (t.duration, t.dt);
    let mut schedule = Vec::new();
    let mut quiet_from: f64 = 0.0;
    for (j, s) in spec.schedule.iter().enumerate() {
        let key = |k: &str| format!("schedule[{j}].{k}");
        let at = in_range(&key("at"), s.at, (0.0, duration), "s")?;
        // A ramp may outlast the run (a saved live session can end mid-blend): up to an hour.
        let ramp = in_range(&key("ramp"), s.ramp.unwrap_or(0.0), (0.0, MAX_RAMP_S.max(duration)), "s")?;
        let targets = resolve_in(&key("target"), &s.target, names)?;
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
                if !pgs[pg].kind.has_param(p) {
                    let kind = pgs[pg].kind.key();
                    return Err(ScenarioError::invalid(key(&format!("set.{k}")), v, format!("not a parameter of '{}', a {kind} oscillator", pgs[pg].name)));
                }
                schedule.push(ScheduleSlot { source: j, pg, param: p, value: v, at_step: to_step(at, dt), ramp_steps: (ramp / dt).round() as u64 });
            }
        }
    }
    schedule.sort_by_key(|s| s.at_step);
    Ok((schedule, quiet_from))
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

/// Rejects a `dt` too coarse for the stiffest values each PG takes (its initial parameters
/// and every scheduled value, combined worst-case; one pass over the schedule).
fn check_stability(model: &Model) -> R<()> {
    let mut worst: Vec<PgJointParams> = model.pgs.iter().map(|p| p.params).collect();
    for s in &model.schedule {
        let (v, w) = (s.value, &mut worst[s.pg]);
        match s.param {
            Param::T1 => w.pg.t1 = w.pg.t1.min(v),
            Param::T2 => w.pg.t2 = w.pg.t2.min(v),
            Param::B => w.pg.b_adapt = w.pg.b_adapt.max(v),
            Param::W => w.pg.w_mutual = w.pg.w_mutual.max(v),
            Param::C => w.pg.c = w.pg.c.max(v),
            Param::M => w.joint.m = w.joint.m.min(v),
            Param::K => w.joint.k = w.joint.k.max(v),
            Param::Damping => w.joint.b = w.joint.b.max(v),
        }
    }
    for (i, pg) in model.pgs.iter().enumerate() {
        let margin = analysis::pg_step_margin(model.integrator, pg, &worst[i], model.input_weight(i), model.dt);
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
