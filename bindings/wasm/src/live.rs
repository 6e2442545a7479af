//! Live control beyond the C ABI (whose `cpgwalk_sim_set`, `_get`, `_push`, `_set_gait`,
//! `_set_control` and `_set_terrain` the viewer calls directly): the values of gait rules and
//! the control mode as the viewer's panels show them, and the session's scenario as TOML (the
//! core's [`cpgwalk::Sim::session_toml`]), which is the viewer's Save TOML.

use crate::registry::with;
use crate::sim::on;
use crate::strings::text;
use cpgwalk::Sim;
use cpgwalk_c::CpgwalkSim;

/// The value gait rule `KEY` has in the running model ([`Sim::gait`]: its default if the
/// scenario leaves it out), or NaN with the error in the output buffer if there is no such rule
/// or no walker.
///
/// # Safety
/// `sim` NULL or a live handle; the string written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_sim_gait(sim: *mut CpgwalkSim, kp: *const u8, kl: usize) -> f64 {
    // SAFETY: forwarded from the caller.
    let k = unsafe { text(kp, kl) };
    // SAFETY: forwarded.
    let r = unsafe { on(sim, Err("sim: NULL".to_string()), |h| h.sim().gait(k?).map_err(|e| e.to_string())) };
    r.unwrap_or_else(|m| {
        with(|r| r.say(&m));
        f64::NAN
    })
}

/// 1 if the walker is under auto control.
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cw_sim_is_auto(sim: *mut CpgwalkSim) -> u32 {
    // SAFETY: forwarded.
    unsafe {
        on(sim, 0, |h| match h.sim() {
            Sim::Walker { model, .. } => matches!(model.control, cpgwalk::walker::Control::Auto(_)) as u32,
            Sim::Network { .. } => 0,
        })
    }
}

/// The session's scenario as TOML ([`Sim::session_toml`]: the scenario as it stands, cut at
/// the session's length, with every live change as a `[[schedule]]` or `[[disturbance]]` entry),
/// in the output buffer; returns its length (0 for NULL). What Save TOML downloads.
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cw_sim_session_toml(sim: *mut CpgwalkSim) -> usize {
    // SAFETY: forwarded.
    let text = unsafe { on(sim, String::new(), |h| h.sim().session_toml()) };
    with(|r| r.say(&text))
}

/// 1 if the session scenario replays the whole session (no gait, control or terrain change
/// after the start: [`cpgwalk::session::SessionLog::exact`]).
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cw_sim_session_exact(sim: *mut CpgwalkSim) -> u32 {
    // SAFETY: forwarded.
    unsafe { on(sim, 0, |h| h.sim().session().exact() as u32) }
}
