//! Walking styles for the viewer's Style panel: the core's presets, knobs and target bounds as
//! JSON ([`cw_style_info`]). The live blend and the style set at once are the C ABI's
//! (`cpgwalk_sim_blend_style`, `cpgwalk_sim_start_style`), which the viewer calls.

use crate::registry::with;
use cpgwalk::style::{Style, KNOBS, PRESETS};
use cpgwalk::style_target::target_bounds;
use serde_json::{json, Map, Value};

fn knobs_of(s: &Style) -> Map<String, Value> {
    KNOBS.iter().map(|k| (k.0.to_string(), json!(s.get(k.0)))).collect()
}

/// The styles as JSON, in the output buffer; returns its length:
/// `{"knobs": [{"name", "min", "max", "unit", "default"}, …], "presets": [{"name", "knobs":
/// {knob: value}}, …], "speed": [lo, hi], "cadence": [lo, hi], "max_ramp"}` (m/s, steps/min, s).
#[no_mangle]
pub extern "C" fn cw_style_info() -> usize {
    let d = Style::default();
    let knobs: Vec<Value> = KNOBS.iter().map(|(n, (lo, hi), unit)| json!({"name": n, "min": lo, "max": hi, "unit": unit, "default": d.get(n)})).collect();
    let presets: Vec<Value> = PRESETS.iter().map(|(n, s)| json!({"name": n, "knobs": knobs_of(s)})).collect();
    let (speed, cadence) = target_bounds();
    let v = json!({"knobs": knobs, "presets": presets, "speed": [speed.0, speed.1], "cadence": [cadence.0, cadence.1], "max_ramp": cpgwalk::live_style::MAX_RAMP});
    with(|r| r.say(&v.to_string()))
}
