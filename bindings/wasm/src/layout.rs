//! The row layout for the viewer: the core's [`cpgwalk::Layout`] as JSON, read once per
//! simulation (and once at startup for the walker's pose), so that TypeScript looks columns and
//! pose values up by name and never by a number of its own.

use crate::registry::with;
use cpgwalk::Layout;

fn json(l: &Layout) -> String {
    serde_json::to_string(l).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
}

/// The layout of [`crate::cw_sim_row`] as JSON — `{"columns": [{"name", "unit", "group",
/// "labels"?}, …], "pose": [names]}` — in the output buffer; returns its length (0 for an
/// unknown handle).
#[no_mangle]
pub extern "C" fn cw_sim_layout(h: u32) -> usize {
    with(|r| {
        let text = r.sim(h).map(|e| json(&e.sim.layout())).unwrap_or_default();
        r.say(&text)
    })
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
