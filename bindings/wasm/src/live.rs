//! Live control of one simulation: PG parameters, pushes, gait rules, control mode and terrain
//! (each validated by the core, an error says why), and the session's scenario as TOML.

use crate::registry::{fallible, with};
use crate::strings::text;
use cpgwalk::Sim;

/// Sets `param` of the PGs `target` names ([`Sim::set`]). 0, or 1 with the error.
///
/// # Safety
/// The two strings must be written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_sim_set(
    h: u32,
    tp: *const u8,
    tl: usize,
    pp: *const u8,
    pl: usize,
    value: f64,
) -> u32 {
    // SAFETY: forwarded from the caller.
    let args = unsafe { text(tp, tl).and_then(|t| Ok((t, text(pp, pl)?))) };
    fallible(h, |e| {
        let (t, p) = args?;
        e.sim.set(t, p, value).map_err(|e| e.to_string())
    })
}

/// The current value of `param` of PG `pg` ([`Sim::get`]); NaN with the error if there is none.
///
/// # Safety
/// The two strings must be written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_sim_get(
    h: u32,
    tp: *const u8,
    tl: usize,
    pp: *const u8,
    pl: usize,
) -> f64 {
    // SAFETY: forwarded from the caller.
    let args = unsafe { text(tp, tl).and_then(|t| Ok((t, text(pp, pl)?))) };
    let mut v = f64::NAN;
    fallible(h, |e| {
        let (t, p) = args?;
        v = e.sim.get(t, p).map_err(|e| e.to_string())?;
        Ok(())
    });
    v
}

/// Pushes the PGs `target` names: `value` (rad) added to their feedback for `duration` s
/// ([`Sim::push`]). 0, or 1 with the error.
///
/// # Safety
/// The string must be written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_sim_push(
    h: u32,
    tp: *const u8,
    tl: usize,
    value: f64,
    duration: f64,
) -> u32 {
    // SAFETY: forwarded from the caller.
    let t = unsafe { text(tp, tl) };
    fallible(h, |e| {
        e.sim.push(t?, value, duration).map_err(|e| e.to_string())
    })
}

/// Sets a gait rule `walker.gait.KEY` ([`Sim::set_gait`]). 0, or 1 with the error.
///
/// # Safety
/// The string must be written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_sim_set_gait(h: u32, kp: *const u8, kl: usize, value: f64) -> u32 {
    // SAFETY: forwarded from the caller.
    let k = unsafe { text(kp, kl) };
    fallible(h, |e| e.sim.set_gait(k?, value).map_err(|e| e.to_string()))
}

/// The current value of gait rule `KEY` as the scenario states it, or NaN if it is left at its
/// default (the viewer then shows the documented default).
///
/// # Safety
/// The string must be written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_sim_gait(h: u32, kp: *const u8, kl: usize) -> f64 {
    // SAFETY: forwarded from the caller.
    let k = unsafe { text(kp, kl) }.unwrap_or("");
    with(|r| {
        let Some(e) = r.sim(h) else { return f64::NAN };
        let gait = e.sim.spec().walker.as_ref().and_then(|w| w.gait);
        let table = gait.and_then(|g| toml::Table::try_from(g).ok());
        table
            .and_then(|t| t.get(k).and_then(|v| v.as_float()))
            .unwrap_or(f64::NAN)
    })
}

/// Switches the walker to `"manual"` or `"auto"` control ([`Sim::set_control`]).
///
/// # Safety
/// The string must be written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_sim_set_control(h: u32, cp: *const u8, cl: usize) -> u32 {
    // SAFETY: forwarded from the caller.
    let c = unsafe { text(cp, cl) };
    fallible(h, |e| e.sim.set_control(c?).map_err(|e| e.to_string()))
}

/// 1 if the walker is under auto control.
#[no_mangle]
pub extern "C" fn cw_sim_is_auto(h: u32) -> u32 {
    with(|r| match r.sim(h).map(|e| &e.sim) {
        Some(Sim::Walker { model, .. }) => {
            matches!(model.control, cpgwalk::walker::Control::Auto(_)) as u32
        }
        _ => 0,
    })
}

/// Replaces the terrain with a `[terrain]` table in TOML ([`Sim::set_terrain_toml`]).
///
/// # Safety
/// The string must be written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_sim_set_terrain(h: u32, tp: *const u8, tl: usize) -> u32 {
    // SAFETY: forwarded from the caller.
    let t = unsafe { text(tp, tl) };
    fallible(h, |e| e.sim.set_terrain_toml(t?).map_err(|e| e.to_string()))
}

/// The scenario as it stands ([`Sim::spec`], with live gait, control and terrain changes folded
/// in) as TOML, in the output buffer, with `duration` set to `duration` and the schedule changes
/// and disturbances that start at or after it left out (within the session they never acted).
/// The viewer appends the session's live changes as `[[schedule]]`/`[[disturbance]]` entries.
#[no_mangle]
pub extern "C" fn cw_sim_spec_toml(h: u32, duration: f64) -> usize {
    with(|r| {
        let text = match r.sim(h) {
            Some(e) => {
                let mut spec = e.sim.spec().clone();
                spec.duration = duration;
                spec.schedule.retain(|s| s.at < duration);
                spec.disturbances.retain(|d| d.start < duration);
                for d in &mut spec.disturbances {
                    d.end = d.end.min(duration);
                }
                toml::to_string(&spec)
                    .unwrap_or_else(|e| format!("# could not write the scenario: {e}\n"))
            }
            None => String::new(),
        };
        r.say(&text)
    })
}
