//! The `[[oscillator]]` tables into [`PgModel`]s: names, kinds, parameters, initial state.

use crate::limits::{in_range, unit_of, INIT_RANGE, MAX_PGS};
use crate::error::ScenarioError;
use crate::hopf::{self, HopfParams};
use crate::model::PgModel;
use crate::oscillator::{Kind, STATE_LEN, V1, V2, VAR_NAMES};
use crate::params::{JointParams, Param, PgJointParams, PgParams};
use crate::spec::{OscillatorSpec, Spec};
use std::collections::HashMap;

type R<T> = Result<T, ScenarioError>;

/// The deterministic default initial state of PG `i` of `n`: `x1 = 0.1`, `x2 = 0.1·i/n`,
/// the rest 0. It breaks the left/right symmetry of each PG and differs between PGs, since a
/// network whose PGs all start alike sits on a dead equilibrium.
pub fn default_init(i: usize, n: usize) -> [f64; STATE_LEN] {
    [0.1, 0.1 * i as f64 / n as f64, 0.0, 0.0, 0.0, 0.0]
}

/// The PGs of a network scenario, in file order (1 to [`MAX_PGS`], unique names).
pub(crate) fn compile_pgs(spec: &Spec) -> R<Vec<PgModel>> {
    let n = spec.oscillators.len();
    if n == 0 {
        return Err(ScenarioError::invalid("oscillator", "[]", "at least one [[oscillator]] table is required"));
    }
    if n > MAX_PGS {
        return Err(ScenarioError::invalid("oscillator", n, format!("at most {MAX_PGS} oscillators")));
    }
    let mut seen: HashMap<&str, usize> = HashMap::with_capacity(n);
    let mut pgs = Vec::with_capacity(n);
    for (i, o) in spec.oscillators.iter().enumerate() {
        check_name(i, o, &mut seen)?;
        pgs.push(compile_pg(i, n, o)?);
    }
    Ok(pgs)
}

/// A name is non-empty, has no whitespace, comma, quote or `*`, and is not taken.
fn check_name<'a>(i: usize, o: &'a OscillatorSpec, seen: &mut HashMap<&'a str, usize>) -> R<()> {
    let key = format!("oscillator[{i}].name");
    if o.name.is_empty() || o.name.contains(|c: char| c.is_whitespace() || c == ',' || c == '"' || c == '*') {
        return Err(ScenarioError::invalid(key, format!("\"{}\"", o.name), "must be non-empty, without spaces, commas, quotes or '*'"));
    }
    if let Some(prev) = seen.insert(&o.name, i) {
        return Err(ScenarioError::invalid(key, format!("\"{}\"", o.name), format!("duplicate: oscillator[{prev}] has the same name")));
    }
    Ok(())
}

fn param(key: &str, v: Option<f64>, p: Param, default: f64) -> R<f64> {
    in_range(key, v.unwrap_or(default), p.range(), unit_of(p))
}

/// Oscillator `i` of `n`.
fn compile_pg(i: usize, n: usize, o: &OscillatorSpec) -> R<PgModel> {
    let key = |k: &str| format!("oscillator[{i}].{k}");
    let kind = compile_kind(i, o)?;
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
    if let Some(spec_init) = &o.init {
        for (slot, (v, name)) in spec_init.values().into_iter().zip(VAR_NAMES).enumerate() {
            let Some(v) = v else { continue };
            if matches!(kind, Kind::Hopf(_)) && (slot == V1 || slot == V2) {
                return Err(ScenarioError::invalid(key(&format!("init.{name}")), v, "a hopf oscillator has no v1, v2 (its state is x1 = x, x2 = y)"));
            }
            init[slot] = in_range(&key(&format!("init.{name}")), v, INIT_RANGE, "")?;
        }
    }
    Ok(PgModel { name: o.name.clone(), kind, params: PgJointParams { pg, joint }, feedback: o.feedback.unwrap_or(true), init })
}

/// The `kind` key with its own parameters; a key of the other kind is refused.
fn compile_kind(i: usize, o: &OscillatorSpec) -> R<Kind> {
    let key = |k: &str| format!("oscillator[{i}].{k}");
    let foreign = |name: &str, v: f64, kind: &str, has: &str| ScenarioError::invalid(key(name), v, format!("not a parameter of a {kind} oscillator (it takes {has})"));
    match o.kind.as_deref().unwrap_or("matsuoka") {
        "matsuoka" => {
            for (name, v) in [("frequency", o.frequency), ("rate", o.rate)] {
                if let Some(v) = v {
                    return Err(foreign(name, v, "matsuoka", "T1, T2, B, W, c; frequency and rate belong to kind = \"hopf\""));
                }
            }
            Ok(Kind::Matsuoka)
        }
        "hopf" => {
            for (name, v) in [("T1", o.T1), ("T2", o.T2), ("B", o.B), ("W", o.W)] {
                if let Some(v) = v {
                    return Err(foreign(name, v, "hopf", "c = amplitude, frequency, rate"));
                }
            }
            let d = HopfParams::REFERENCE;
            Ok(Kind::Hopf(HopfParams {
                frequency: in_range(&key("frequency"), o.frequency.unwrap_or(d.frequency), hopf::FREQUENCY_RANGE, "Hz")?,
                rate: in_range(&key("rate"), o.rate.unwrap_or(d.rate), hopf::RATE_RANGE, "1/(rad²·s)")?,
            }))
        }
        other => Err(ScenarioError::invalid(key("kind"), format!("\"{other}\""), format!("must be one of \"{}\"", Kind::KEYS.join("\", \"")))),
    }
}
