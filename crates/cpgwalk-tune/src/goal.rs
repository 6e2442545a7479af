//! Goals: what a tuned scenario should do, each a penalty computed from the run's metrics
//! (0 when met; lower is better). A tuner minimises the sum of its goals' penalties.

use crate::TuneError;
use serde_json::Value;

/// One goal (`--goal`).
#[derive(Clone, Debug, PartialEq)]
pub enum Goal {
    /// No riser hit, no stall, no penetration and no backward travel beyond 1 mm. Penalty: the
    /// number of riser hits, +1 for a stall, + each excess in mm.
    Clean,
    /// The walker gets past the last change of ground height (the top of the stairs, the end of
    /// a slope). Penalty: how far short the last touchdown is, m.
    ReachEnd,
    /// Walk like a person: every human measure inside its corridor on flat ground
    /// ([`crate::corridors::CORRIDORS`]). Penalty: the sum of the distances outside, each in
    /// corridor widths (1 for a missing measure).
    Human,
    /// Inside the human-pose bounds by terrain ([`cpgwalk::pose_bounds`]: the stance knee ≤
    /// 35° on slopes, 55° uneven, 75° / 95° on stairs up / down; the swing toe ≤ 0.25 m above
    /// the ground near it). Penalty: the toe's largest excess in 2 cm units plus the knee's in
    /// 100° units, each at most 1, the sum quartered (0–0.5 per course, so a failed course,
    /// 1–2, weighs more than any pose). The toe weighs most: the hand rules keep it inside on
    /// every course while no preset keeps the knee inside its 35° on a 10° slope (measured
    /// 12–36° over on random courses under the rules), so the knee only breaks ties.
    Pose,
    /// Both `clean` and `reach_end`, as a pass/fail count for training over many courses.
    /// Penalty: 0 when met, else 1 + the fraction of the way to the end that is missing.
    Finish,
    /// A scalar metric close to a value (`speed_mps=1.4`, `cadence_spm=110`,
    /// `step_length_m=0.7`, or any metric key). Penalty: the relative error |got − want| / |want|
    /// (1 when the metric is missing, e.g. no steady steps).
    Target {
        /// Metric key (dotted; `oscillators.LH.frequency_hz` picks a list entry by name).
        key: String,
        /// Wanted value.
        value: f64,
    },
    /// As small as possible (`min:KEY`). Penalty: the metric itself (1e3 when missing).
    Min(String),
    /// As large as possible (`max:KEY`). Penalty: minus the metric (1e3 when missing).
    Max(String),
}

/// What `--goal` accepts, for messages.
pub const GOALS: &str = "clean, reach_end, finish, human, pose, speed_mps=V, cadence_spm=V, step_length_m=V, KEY=V, min:KEY, max:KEY (KEY a scalar metric of metrics.json)";

/// The penalty of a run that failed (could not compile or became non-finite).
pub const FAILED: f64 = 1e6;

impl Goal {
    /// Parses one `--goal`.
    pub fn parse(s: &str) -> Result<Goal, TuneError> {
        let s = s.trim();
        let bad = |why: String| TuneError::Input(format!("--goal {s:?}: {why}; allowed: {GOALS}"));
        match s {
            "clean" => return Ok(Goal::Clean),
            "reach_end" => return Ok(Goal::ReachEnd),
            "human" => return Ok(Goal::Human),
            "finish" => return Ok(Goal::Finish),
            "pose" => return Ok(Goal::Pose),
            _ => {}
        }
        if let Some(k) = s.strip_prefix("min:") {
            return if k.is_empty() { Err(bad("no metric after min:".into())) } else { Ok(Goal::Min(k.to_string())) };
        }
        if let Some(k) = s.strip_prefix("max:") {
            return if k.is_empty() { Err(bad("no metric after max:".into())) } else { Ok(Goal::Max(k.to_string())) };
        }
        let (key, v) = s.split_once('=').ok_or_else(|| bad("unknown goal".into()))?;
        let value = v.trim().parse::<f64>().ok().filter(|x| x.is_finite() && *x != 0.0).ok_or_else(|| bad(format!("{v:?} is not a finite, non-zero number")))?;
        Ok(Goal::Target { key: key.trim().to_string(), value })
    }

    /// Whether the penalty is never below zero (then a total of 0 means every goal is met).
    pub fn non_negative(&self) -> bool {
        !matches!(self, Goal::Min(_) | Goal::Max(_))
    }

    /// The goal as written on the command line.
    pub fn name(&self) -> String {
        match self {
            Goal::Clean => "clean".into(),
            Goal::ReachEnd => "reach_end".into(),
            Goal::Human => "human".into(),
            Goal::Finish => "finish".into(),
            Goal::Pose => "pose".into(),
            Goal::Target { key, value } => format!("{key}={value}"),
            Goal::Min(k) => format!("min:{k}"),
            Goal::Max(k) => format!("max:{k}"),
        }
    }

    /// The penalty of a run with `metrics`; `feature_end` is where the ground last changes
    /// height (m; for `reach_end`). A goal that needs a walker metric a network run lacks, or a
    /// metric name that does not exist, is caught by [`check`](Self::check) before tuning.
    pub fn penalty(&self, metrics: &Value, feature_end: f64) -> f64 {
        let num = |k: &str| metric(metrics, k);
        match self {
            Goal::Clean => {
                let mm = |k: &str| (num(k).unwrap_or(0.0) * 1000.0 - 1.0).max(0.0);
                num("riser_hits").unwrap_or(0.0) + f64::from(metrics.get("stalled").and_then(Value::as_bool).unwrap_or(false)) + mm("max_penetration_m") + mm("max_backward_travel_m_per_step")
            }
            Goal::ReachEnd => {
                let last = metrics.get("steps").and_then(Value::as_array).and_then(|s| s.iter().filter_map(|t| t.get("x")?.as_f64()).reduce(f64::max)).unwrap_or(0.0);
                (feature_end - last).max(0.0)
            }
            Goal::Human => crate::corridors::penalty(metrics),
            Goal::Pose => {
                let over = |k: &str, unit: f64| (num(k).unwrap_or(0.0) / unit).clamp(0.0, 1.0);
                0.25 * (over(crate::problem::POSE_TOE, 0.02) + over(crate::problem::POSE_KNEE, 100.0))
            }
            Goal::Finish => {
                let (dirty, short) = (Goal::Clean.penalty(metrics, feature_end), Goal::ReachEnd.penalty(metrics, feature_end));
                if dirty == 0.0 && short == 0.0 {
                    0.0
                } else {
                    1.0 + (short / feature_end.max(1.0)).min(1.0)
                }
            }
            Goal::Target { key, value } => num(key).map_or(1.0, |g| ((g - value) / value).abs()),
            Goal::Min(k) => num(k).unwrap_or(1e3),
            Goal::Max(k) => num(k).map_or(1e3, |g| -g),
        }
    }

    /// Checks on the base run's metrics that the goal can be computed (its metric exists, or is
    /// a metric that is only missing while the walk has no steady steps).
    pub fn check(&self, metrics: &Value, walker: bool) -> Result<(), TuneError> {
        let key = match self {
            Goal::Clean | Goal::ReachEnd | Goal::Human | Goal::Finish | Goal::Pose if !walker => return Err(TuneError::Input(format!("--goal {}: needs a walker scenario", self.name()))),
            Goal::Clean | Goal::ReachEnd | Goal::Human | Goal::Finish | Goal::Pose => return Ok(()),
            Goal::Target { key, .. } | Goal::Min(key) | Goal::Max(key) => key,
        };
        if lookup(metrics, key).is_some_and(|v| v.is_number() || v.is_null() || v.is_boolean()) {
            Ok(())
        } else {
            Err(TuneError::Input(format!("--goal {}: {key:?} is not a scalar metric of this scenario; allowed: {GOALS}", self.name())))
        }
    }
}

/// The JSON value at a dotted metric key; a list of objects with a `name` is indexed by it.
fn lookup<'a>(metrics: &'a Value, key: &str) -> Option<&'a Value> {
    let mut v = metrics;
    for part in key.split('.') {
        v = match v {
            Value::Object(m) => m.get(part)?,
            Value::Array(a) => a.iter().find(|e| e.get("name").and_then(Value::as_str) == Some(part)).or_else(|| a.get(part.parse::<usize>().ok()?))?,
            _ => return None,
        };
    }
    Some(v)
}

/// A scalar metric as a number (booleans as 0/1), `None` when missing or null.
pub fn metric(metrics: &Value, key: &str) -> Option<f64> {
    let v = lookup(metrics, key)?;
    v.as_f64().or_else(|| v.as_bool().map(f64::from)).filter(|x| x.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn goals_parse_and_refuse_naming_what_is_allowed() {
        assert_eq!(Goal::parse("speed_mps=1.4").unwrap(), Goal::Target { key: "speed_mps".into(), value: 1.4 });
        assert_eq!(Goal::parse("max:speed_mps").unwrap(), Goal::Max("speed_mps".into()));
        for s in ["fast", "speed_mps=abc", "min:", "speed_mps=0"] {
            assert!(Goal::parse(s).unwrap_err().to_string().contains("allowed: clean"), "{s}");
        }
        assert_eq!(Goal::parse("human").unwrap(), Goal::Human);
        assert_eq!(Goal::Human.name(), "human");
        assert!(Goal::Human.check(&json!({}), false).unwrap_err().to_string().contains("needs a walker"));
    }

    #[test]
    fn penalties_are_zero_when_met_and_grow_with_the_miss() {
        let clean = json!({"riser_hits": 0, "stalled": false, "max_penetration_m": 0.0005, "max_backward_travel_m_per_step": 0.0, "speed_mps": 1.3, "steps": [{"x": 7.8}]});
        let dirty = json!({"riser_hits": 2, "stalled": true, "max_penetration_m": 0.004, "max_backward_travel_m_per_step": 0.0, "speed_mps": 0.7, "steps": [{"x": 3.0}]});
        assert_eq!(Goal::Clean.penalty(&clean, 0.0), 0.0);
        assert!((Goal::Clean.penalty(&dirty, 0.0) - 6.0).abs() < 1e-9);
        assert_eq!(Goal::ReachEnd.penalty(&clean, 7.5), 0.0);
        assert!((Goal::ReachEnd.penalty(&dirty, 7.5) - 4.5).abs() < 1e-12);
        assert_eq!(Goal::Finish.penalty(&clean, 7.5), 0.0);
        assert!((Goal::Finish.penalty(&dirty, 7.5) - 1.6).abs() < 1e-12);
        assert_eq!(Goal::Finish.penalty(&clean, 9.0), 1.0 + 1.2 / 9.0);
        let speed = Goal::parse("speed_mps=1.4").unwrap();
        assert!(speed.penalty(&clean, 0.0) < speed.penalty(&dirty, 0.0));
        assert!((Goal::Max("speed_mps".into()).penalty(&clean, 0.0) + 1.3).abs() < 1e-12);
        let pose = |knee: f64, toe: f64| Goal::Pose.penalty(&json!({"pose_stance_knee_over_deg": knee, "pose_toe_lift_over_m": toe}), 0.0);
        assert_eq!(pose(0.0, 0.0), 0.0);
        assert!((pose(50.0, 0.0) - 0.125).abs() < 1e-12 && (pose(0.0, 0.01) - 0.125).abs() < 1e-12);
        assert!(pose(5.0, 0.005) < pose(10.0, 0.01) && pose(300.0, 1.0) == 0.5);
        assert_eq!(Goal::parse("pose").unwrap(), Goal::Pose);
    }

    #[test]
    fn metrics_are_found_by_dotted_key_and_list_name() {
        let m = json!({"oscillators": [{"name": "LH", "frequency_hz": 1.1}], "cadence_spm": null});
        assert_eq!(metric(&m, "oscillators.LH.frequency_hz"), Some(1.1));
        assert!(Goal::parse("cadence_spm=110").unwrap().check(&m, true).is_ok());
        assert!(Goal::parse("min:nope").unwrap().check(&m, true).unwrap_err().to_string().contains("\"nope\""));
        assert!(Goal::Clean.check(&m, false).is_err());
    }
}
