//! The row layout for the viewer: the core's [`cpgwalk::Layout`] as JSON, read once per
//! simulation (and once at startup for the walker's pose), so that TypeScript looks columns and
//! pose values up by name and never by a number of its own.

use crate::registry::with;
use crate::sim::on;
use cpgwalk::Layout;
use cpgwalk_c::CpgwalkSim;

fn json(l: &Layout) -> String {
    serde_json::to_string(l).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
}

/// The layout of the C ABI's `cpgwalk_sim_row` as JSON — `{"columns": [{"name", "unit",
/// "group", "labels"?}, …], "pose": [names]}` — in the output buffer; returns its length (0 for
/// NULL). The C ABI gives the column names alone; the viewer also wants units, groups and labels.
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cw_sim_layout(sim: *mut CpgwalkSim) -> usize {
    // SAFETY: forwarded.
    let text = unsafe { on(sim, String::new(), |h| json(&h.sim().layout())) };
    with(|r| r.say(&text))
}

/// The walker's layout (as [`cw_sim_layout`] gives it for a walker), with the pose of
/// [`crate::cw_crowd_poses`], in the output buffer; returns its length.
#[no_mangle]
pub extern "C" fn cw_walker_layout() -> usize {
    let text = json(&Layout::walker());
    with(|r| r.say(&text))
}

/// Values per walker in [`crate::cw_crowd_poses`] (the length of the walker layout's pose).
#[no_mangle]
pub extern "C" fn cw_pose_len() -> u32 {
    Layout::walker().pose_len() as u32
}
