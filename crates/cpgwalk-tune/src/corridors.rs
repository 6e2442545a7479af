//! The `human` goal: the corridors of human flat-ground walking (issue 10's acceptance, from
//! Perry, Winter and Tudor-Locke 2011; docs/metrics.md) and the penalty for leaving them.

use crate::goal::metric;
use serde_json::Value;

/// One corridor: a metric of `metrics.json` (or the derived `ankle_range_deg`) and its range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Corridor {
    /// Metric key.
    pub key: &'static str,
    /// Lowest human value.
    pub lo: f64,
    /// Highest human value.
    pub hi: f64,
}

const fn c(key: &'static str, lo: f64, hi: f64) -> Corridor {
    Corridor { key, lo, hi }
}

/// Flat ground, the default walker: both feet down 16–28 % of the time, each 58–64 %, cadence
/// 100–130 steps/min, speed 1.0–1.6 m/s, knee peaks 55–70° (swing) and 8–25° (after heel
/// strike), thigh from −25…−5° to +15…+40°, ankle range 22–40°, hip bob 3–6 cm, arm swing
/// 20–45°.
pub const CORRIDORS: [Corridor; 12] = [
    c("double_support_fraction", 0.16, 0.28),
    c("stance_fraction", 0.58, 0.64),
    c("cadence_spm", 100.0, 130.0),
    c("speed_mps", 1.0, 1.6),
    c("knee_peak_swing_deg", 55.0, 70.0),
    c("knee_peak_stance_deg", 8.0, 25.0),
    c("hip_extension_peak_deg", -25.0, -5.0),
    c("hip_flexion_peak_deg", 15.0, 40.0),
    c("ankle_range_deg", 22.0, 40.0),
    c("hip_vertical_excursion_m", 0.03, 0.06),
    c("arm_swing_deg", 20.0, 45.0),
    c("toe_clearance_min_m", 0.005, 0.05),
];

/// A metric, with `ankle_range_deg` = dorsiflexion peak − plantarflexion peak.
fn value(metrics: &Value, key: &str) -> Option<f64> {
    match key {
        "ankle_range_deg" => Some(metric(metrics, "ankle_dorsiflexion_peak_deg")? - metric(metrics, "ankle_plantarflexion_peak_deg")?),
        _ => metric(metrics, key),
    }
}

/// How far `v` is outside the corridor, in corridor widths (0 inside).
pub fn excess(k: &Corridor, v: f64) -> f64 {
    ((k.lo - v).max(v - k.hi)).max(0.0) / (k.hi - k.lo)
}

/// The `human` penalty: the sum over [`CORRIDORS`] of [`excess`], 1 for a missing metric (no
/// steady strides, or no ankle with point feet). 0 when every measure is human.
pub fn penalty(metrics: &Value) -> f64 {
    CORRIDORS.iter().map(|k| value(metrics, k.key).map_or(1.0, |v| excess(k, v))).sum()
}

/// The corridors a run misses, as `key = value (lo..hi)`, for the tuner's report.
pub fn misses(metrics: &Value) -> Vec<String> {
    CORRIDORS
        .iter()
        .filter_map(|k| match value(metrics, k.key) {
            Some(v) if excess(k, v) == 0.0 => None,
            Some(v) => Some(format!("{} = {v:.3} ({}..{})", k.key, k.lo, k.hi)),
            None => Some(format!("{} missing ({}..{})", k.key, k.lo, k.hi)),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn person() -> Value {
        json!({"double_support_fraction": 0.2, "stance_fraction": 0.6, "cadence_spm": 112.0, "speed_mps": 1.3,
            "knee_peak_swing_deg": 62.0, "knee_peak_stance_deg": 15.0, "hip_extension_peak_deg": -12.0, "hip_flexion_peak_deg": 25.0,
            "ankle_dorsiflexion_peak_deg": 10.0, "ankle_plantarflexion_peak_deg": -18.0, "hip_vertical_excursion_m": 0.045,
            "arm_swing_deg": 30.0, "toe_clearance_min_m": 0.015})
    }

    #[test]
    fn a_person_is_inside_every_corridor() {
        assert_eq!(penalty(&person()), 0.0);
        assert!(misses(&person()).is_empty());
    }

    #[test]
    fn leaving_a_corridor_costs_its_distance_in_widths() {
        let mut m = person();
        m["double_support_fraction"] = json!(0.0); // 0.16 below, width 0.12
        assert!((penalty(&m) - 0.16 / 0.12).abs() < 1e-12);
        m["ankle_dorsiflexion_peak_deg"] = Value::Null; // point feet: no ankle range
        assert!((penalty(&m) - 0.16 / 0.12 - 1.0).abs() < 1e-12);
        assert_eq!(misses(&m).len(), 2);
        let mut far = person();
        far["knee_peak_swing_deg"] = json!(100.0);
        let mut near = person();
        near["knee_peak_swing_deg"] = json!(75.0);
        assert!(penalty(&far) > penalty(&near) && penalty(&near) > 0.0);
    }
}
