//! A tuning problem: the base scenario, the varied keys and the goals; evaluating one point.

use crate::goal::{Goal, FAILED};
use crate::keys::{self, Vary};
use crate::TuneError;
use cpgwalk::terrain::{Course, Terrain};
use cpgwalk::Compiled;
use serde_json::Value;
use toml_edit::DocumentMut;

/// What to tune.
#[derive(Clone, Debug)]
pub struct Problem {
    base: DocumentMut,
    /// The varied keys, in the order of every value vector.
    pub vary: Vec<Vary>,
    /// The goals; the cost is the sum of their penalties.
    pub goals: Vec<Goal>,
}

/// One evaluated point.
#[derive(Clone, Debug)]
pub struct Evaluation {
    /// The values of the varied keys.
    pub values: Vec<f64>,
    /// Sum of the penalties (`goal::FAILED` for a run that failed).
    pub cost: f64,
    /// Each goal's penalty, in the order of the goals (empty for a failed run).
    pub penalties: Vec<f64>,
    /// The run's metrics (as in metrics.json), if it ran.
    pub metrics: Option<Value>,
    /// Why it failed, if it did (the scenario's error message).
    pub error: Option<String>,
}

/// Where the ground last changes height under either foot, m (0 on flat ground).
fn feature_end(t: &Terrain) -> f64 {
    let end = |c: &Course| c.points().windows(2).filter(|w| w[1].y != w[0].y).map(|w| w[1].x).fold(0.0, f64::max);
    end(&t.left).max(end(&t.right))
}

/// Runs a scenario text: its metrics as JSON, where its ground ends, and whether it is a walker.
fn run_text(text: &str) -> Result<(Value, f64, bool), String> {
    let (_, compiled) = cpgwalk::compile_scenario_toml(text).map_err(|e| e.to_string())?;
    match &compiled {
        Compiled::Walker(m) => {
            let run = cpgwalk::walker_run::run_walker(m, |_, _| {}).map_err(|e| e.to_string())?;
            Ok((serde_json::to_value(&run.metrics).map_err(|e| e.to_string())?, feature_end(&m.terrain), true))
        }
        Compiled::Network(m) => {
            let run = cpgwalk::run(m, |_, _| {}).map_err(|e| e.to_string())?;
            Ok((serde_json::to_value(cpgwalk::metrics::compute(m, &run)).map_err(|e| e.to_string())?, 0.0, false))
        }
    }
}

impl Problem {
    /// A problem from the base scenario's text. Checks that the base runs, that every key can
    /// be set and compiles at both ends of its range, and that every goal's metric exists.
    pub fn new(base_text: &str, vary: Vec<Vary>, goals: Vec<Goal>) -> Result<Problem, TuneError> {
        if vary.is_empty() {
            return Err(TuneError::Input("nothing to tune: give at least one --vary KEY=LO:HI".into()));
        }
        if goals.is_empty() {
            return Err(TuneError::Input(format!("no goal: give at least one --goal ({})", crate::goal::GOALS)));
        }
        for (i, v) in vary.iter().enumerate() {
            if vary[..i].iter().any(|w| w.key == v.key) {
                return Err(TuneError::Input(format!("--vary {}: the key is given twice", v.key)));
            }
        }
        let p = Problem { base: keys::parse_base(base_text)?, vary, goals };
        let (metrics, _, walker) = run_text(base_text).map_err(|e| TuneError::Input(format!("the base scenario: {e}")))?;
        for g in &p.goals {
            g.check(&metrics, walker)?;
        }
        for v in &p.vary {
            for end in [v.lo, v.hi] {
                let mut d = p.base.clone();
                keys::set(&mut d, &v.key, end)?;
                cpgwalk::compile_scenario_toml(&d.to_string()).map_err(|e| TuneError::Input(format!("--vary {}={}:{}: at {end}: {e}", v.key, v.lo, v.hi)))?;
            }
        }
        Ok(p)
    }

    /// The base's own value of each key (None where the base does not set it).
    pub fn base_values(&self) -> Vec<Option<f64>> {
        self.vary.iter().map(|v| keys::get(&self.base, &v.key)).collect()
    }

    /// The base text with the keys set to `values`.
    pub fn scenario(&self, values: &[f64]) -> Result<String, TuneError> {
        keys::apply(&self.base, &self.vary, values)
    }

    /// Runs the scenario at `values` and scores it. Never fails: a scenario that does not
    /// compile or run costs [`FAILED`].
    pub fn evaluate(&self, values: &[f64]) -> Evaluation {
        let ran = self.scenario(values).map_err(|e| e.to_string()).and_then(|t| run_text(&t));
        match ran {
            Ok((metrics, end, _)) => {
                let penalties: Vec<f64> = self.goals.iter().map(|g| g.penalty(&metrics, end)).collect();
                let cost = penalties.iter().sum::<f64>();
                Evaluation { values: values.to_vec(), cost: if cost.is_finite() { cost } else { FAILED }, penalties, metrics: Some(metrics), error: None }
            }
            Err(e) => Evaluation { values: values.to_vec(), cost: FAILED, penalties: Vec::new(), metrics: None, error: Some(e) },
        }
    }
}
