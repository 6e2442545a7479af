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
    /// More scenarios the same keys are set in (training over many courses); each one's
    /// penalties add to the base's.
    more: Vec<DocumentMut>,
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

/// The key of a walker run's stance knee excess over the pose bounds in the metrics the
/// tuner scores ([`cpgwalk::pose_bounds::PoseExcess`]), °.
pub const POSE_KNEE: &str = "pose_stance_knee_over_deg";
/// The key of a walker run's swing toe lift beyond the pose bound, m.
pub const POSE_TOE: &str = "pose_toe_lift_over_m";

/// Runs a scenario text: its metrics as JSON, where its ground ends, and whether it is a walker.
pub(crate) fn run_text(text: &str) -> Result<(Value, f64, bool), String> {
    let (_, compiled) = cpgwalk::compile_scenario_toml(text).map_err(|e| e.to_string())?;
    match &compiled {
        Compiled::Walker(m) => {
            let run = cpgwalk::walker_run::run_walker(m, |_, _| {}).map_err(|e| e.to_string())?;
            let mut v = serde_json::to_value(&run.metrics).map_err(|e| e.to_string())?;
            // The pose bounds' excess (not in metrics.json; the `pose` goal reads it here).
            let pose = cpgwalk::pose_bounds::excess(&cpgwalk::layout::Layout::walker(), &run.data, &m.terrain);
            if let Value::Object(o) = &mut v {
                o.insert(POSE_KNEE.into(), pose.stance_knee_over_deg.into());
                o.insert(POSE_TOE.into(), pose.toe_lift_over_m.into());
            }
            Ok((v, feature_end(&m.terrain), true))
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
        let p = Problem { base: keys::parse_base(base_text)?, more: Vec::new(), vary, goals };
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

    /// A problem over several scenarios (the first is the base, checked as in [`new`](Self::new);
    /// the others must parse): every point is run in each, the penalties of each goal summed.
    /// The metrics reported are the first scenario's.
    pub fn over(texts: &[String], vary: Vec<Vary>, goals: Vec<Goal>) -> Result<Problem, TuneError> {
        let first = texts.first().ok_or_else(|| TuneError::Input("no scenario to tune over".into()))?;
        let mut p = Problem::new(first, vary, goals)?;
        p.more = texts[1..].iter().map(|t| keys::parse_base(t)).collect::<Result<_, _>>()?;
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

    /// Runs the scenario (every scenario of [`over`](Self::over)) at `values` and scores it.
    /// Never fails: a scenario that does not compile or run costs [`FAILED`].
    pub fn evaluate(&self, values: &[f64]) -> Evaluation {
        use rayon::prelude::*;
        let docs: Vec<&DocumentMut> = std::iter::once(&self.base).chain(&self.more).collect();
        let runs: Vec<Result<(Value, f64, bool), String>> = docs.par_iter().map(|d| keys::apply(d, &self.vary, values).map_err(|e| e.to_string()).and_then(|t| run_text(&t))).collect();
        let (mut penalties, mut first) = (Vec::new(), None);
        for ran in runs {
            match ran {
                Ok((metrics, end, _)) => {
                    let own = self.goals.iter().map(|g| g.penalty(&metrics, end));
                    if first.is_none() {
                        // The first run's penalties as they are (a lone scenario scores as before).
                        penalties = own.collect();
                        first = Some(metrics);
                    } else {
                        penalties.iter_mut().zip(own).for_each(|(p, q)| *p += q);
                    }
                }
                Err(e) => return Evaluation { values: values.to_vec(), cost: FAILED, penalties: Vec::new(), metrics: None, error: Some(e) },
            }
        }
        let cost = penalties.iter().sum::<f64>();
        Evaluation { values: values.to_vec(), cost: if cost.is_finite() { cost } else { FAILED }, penalties, metrics: first, error: None }
    }
}
