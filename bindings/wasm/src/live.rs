//! Live control of one simulation: PG parameters, pushes, gait rules, control mode and terrain
//! (each validated by the core, an error says why), and the session's scenario as TOML (the
//! core's [`Sim::session_toml`]).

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
        e.flush();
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
        e.sim.push(t?, value, duration).map_err(|e| e.to_string())?;
        e.after_push();
        Ok(())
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
    fallible(h, |e| {
        e.flush();
        e.sim.set_gait(k?, value).map_err(|e| e.to_string())
    })
}

/// The value gait rule `KEY` has in the running model ([`Sim::gait`]: its default if the
/// scenario leaves it out), or NaN with the error if there is no such rule or no walker.
///
/// # Safety
/// The string must be written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_sim_gait(h: u32, kp: *const u8, kl: usize) -> f64 {
    // SAFETY: forwarded from the caller.
    let k = unsafe { text(kp, kl) };
    let mut v = f64::NAN;
    fallible(h, |e| {
        v = e.sim.gait(k?).map_err(|e| e.to_string())?;
        Ok(())
    });
    v
}

/// Switches the walker to `"manual"` or `"auto"` control ([`Sim::set_control`]).
///
/// # Safety
/// The string must be written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_sim_set_control(h: u32, cp: *const u8, cl: usize) -> u32 {
    // SAFETY: forwarded from the caller.
    let c = unsafe { text(cp, cl) };
    fallible(h, |e| {
        e.flush();
        e.sim.set_control(c?).map_err(|e| e.to_string())
    })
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
    fallible(h, |e| {
        e.flush();
        e.sim.set_terrain_toml(t?).map_err(|e| e.to_string())
    })
}

/// The session's scenario as TOML ([`Sim::session_toml`]: the scenario as it stands, cut at
/// the session's length, with every live change as a `[[schedule]]` or `[[disturbance]]` entry),
/// in the output buffer; returns its length (0 for an unknown handle). What Save TOML downloads.
#[no_mangle]
pub extern "C" fn cw_sim_session_toml(h: u32) -> usize {
    with(|r| {
        let text = r.sim(h).map(|e| e.sim.session_toml()).unwrap_or_default();
        r.say(&text)
    })
}

/// 1 if the session scenario replays the whole session (no gait, control or terrain change
/// after the start: [`cpgwalk::session::SessionLog::exact`]).
#[no_mangle]
pub extern "C" fn cw_sim_session_exact(h: u32) -> u32 {
    with(|r| r.sim(h).is_some_and(|e| e.sim.session().exact()) as u32)
}
