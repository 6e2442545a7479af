//! Walking styles for the viewer's Style panel: the core's presets, knobs and target bounds as
//! JSON ([`cw_style_info`]), and a live blend to a style ([`cw_sim_blend_style`], the core's
//! [`cpgwalk::Sim::blend_style_toml`]).

use crate::registry::with;
use crate::sim::on;
use crate::strings::text;
use cpgwalk_c::CpgwalkSim;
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

/// Runs a fallible change on `sim`: 0, or 1 with the message in the output buffer.
///
/// # Safety
/// `sim` NULL or a live handle.
unsafe fn change(sim: *mut CpgwalkSim, f: impl FnOnce(&mut CpgwalkSim) -> Result<(), String>) -> u32 {
    // SAFETY: forwarded.
    match unsafe { on(sim, Err("sim: NULL pointer".to_string()), f) } {
        Ok(()) => 0,
        Err(m) => {
            with(|r| r.say(&m));
            1
        }
    }
}

/// Blends the walker to the style and targets given as TOML (`style = { preset = "tired",
/// stride = 1.1 }`, `speed = 1.4`, `cadence = 110`) over `ramp` s, from the next step
/// ([`cpgwalk::Sim::blend_style_toml`]). 0, or 1 with the error. (Not in the C ABI yet: the
/// style's TOML form is the viewer's.)
///
/// # Safety
/// `sim` NULL or a live handle; the string written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_sim_blend_style(sim: *mut CpgwalkSim, tp: *const u8, tl: usize, ramp: f64) -> u32 {
    // SAFETY: forwarded from the caller.
    let t = unsafe { text(tp, tl) };
    // SAFETY: forwarded.
    unsafe {
        change(sim, |h| {
            let t = t?;
            h.flush();
            h.sim_mut().blend_style_toml(t, ramp).map_err(|e| e.to_string())
        })
    }
}

/// Sets the walker's style at once from the TOML a blend takes ([`cpgwalk::Sim::set_style`]
/// and [`cpgwalk::Sim::set_target`]); before the first step the walk starts afresh with it, as a
/// scenario with that `[walker] style` would (the viewer restores a shared link's style so).
///
/// # Safety
/// `sim` NULL or a live handle; the string written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_sim_start_style(sim: *mut CpgwalkSim, tp: *const u8, tl: usize) -> u32 {
    // SAFETY: forwarded from the caller.
    let t = unsafe { text(tp, tl) };
    // SAFETY: forwarded.
    unsafe {
        change(sim, |h| {
            let t = t?;
            if h.sim().steps_taken() > 0 {
                h.flush();
                return h.sim_mut().start_style_toml(t).map_err(|e| e.to_string());
            }
            // Before the first step the walk starts afresh: its row at t = 0 is the new one.
            h.sim_mut().start_style_toml(t).map_err(|e| e.to_string())?;
            h.restart_record();
            Ok(())
        })
    }
}
