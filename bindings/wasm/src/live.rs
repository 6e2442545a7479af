//! Live control beyond the C ABI (whose `cpgwalk_sim_set`, `_get`, `_push`, `_set_gait`,
//! `_gait`, `_set_control`, `_is_auto`, `_set_terrain` and the style blends the viewer calls
//! directly): the session's scenario as TOML (the core's [`cpgwalk::Sim::session_toml`]),
//! which is the viewer's Save TOML.

use crate::registry::with;
use crate::sim::on;
use cpgwalk_c::CpgwalkSim;

/// The session's scenario as TOML ([`cpgwalk::Sim::session_toml`]: the scenario as it stands, cut at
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
