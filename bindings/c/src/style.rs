//! Walking styles and the live state an engine's UI shows: a blend to a style or to speed and
//! cadence targets while walking, a style set at once (before the first step: the walk starts
//! afresh with it), the value of a gait rule, and whether the walker is under auto control.
//! The style's form is the scenario file's (`docs/styles.md`): the TOML of a `[walker]`
//! table's `style`, `speed` and `cadence` keys.

use crate::ffi::{text, Fail};
use crate::handle::{with_mut, with_ref, CpgwalkSim};
use cpgwalk::Sim;
use std::os::raw::{c_char, c_int};

/// Blends the walker over `ramp` s (0 to 60; 0: at once) to the style and targets given as
/// TOML, from the next step on: `style = "tired"`, or `style = { preset = "tired", stride =
/// 1.1 }`, and/or `speed = 1.4` (m/s), `cadence = 110` (steps/min). The blend is recorded in
/// the session like a `[[schedule]]` style entry (its scenario replays it bit for bit). 0, or an
/// error code with the message (naming the key) in `err`; on error nothing changes.
///
/// # Safety
/// `sim` NULL or a live handle used by no other thread; `style_toml` NULL or NUL-terminated;
/// `err` NULL or `err_len` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_blend_style(sim: *mut CpgwalkSim, style_toml: *const c_char, ramp: f64, err: *mut c_char, err_len: usize) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        with_mut(sim, err, err_len, |h| {
            let t = text(style_toml, "style_toml")?;
            h.flush();
            Ok(h.sim.blend_style_toml(t, ramp)?)
        })
    }
}

/// Sets the style and targets of the same TOML as [`cpgwalk_sim_blend_style`] at once. Before
/// the first step the walk starts afresh with them, exactly as a scenario with that `[walker]
/// style` would (and the recorded rows start again). 0, or an error code with the message in
/// `err`; on error nothing changes.
///
/// # Safety
/// As [`cpgwalk_sim_blend_style`].
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_start_style(sim: *mut CpgwalkSim, style_toml: *const c_char, err: *mut c_char, err_len: usize) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        with_mut(sim, err, err_len, |h| {
            let t = text(style_toml, "style_toml")?;
            let fresh = h.sim.steps_taken() == 0;
            if !fresh {
                h.flush();
            }
            h.sim.start_style_toml(t)?;
            if fresh {
                // The walk starts afresh: its row at t = 0 is the new one.
                h.restart_record();
            }
            Ok(())
        })
    }
}

/// Writes into `*out` the value gait rule `walker.gait.KEY` has in the running model (its
/// default if the scenario leaves it out; docs/scenario.md). 0, or an error code with the
/// message in `err` (no such rule, or not a walker).
///
/// # Safety
/// `sim` NULL or a live handle; `key` NULL or NUL-terminated; `out` NULL or writable; `err` as
/// in [`cpgwalk_sim_blend_style`].
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_gait(sim: *const CpgwalkSim, key: *const c_char, out: *mut f64, err: *mut c_char, err_len: usize) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        with_ref(sim, err, err_len, |h| {
            let k = text(key, "key")?;
            let out = out.as_mut().ok_or(Fail::Null("out"))?;
            *out = h.sim.gait(k)?;
            Ok(())
        })
    }
}

/// 1 if the walker is under auto control (the terrain-adaptive controller sets `c`, `k`, `b`),
/// 0 under manual control, for a network, or for NULL.
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_is_auto(sim: *const CpgwalkSim) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        crate::sim::read(sim, 0, |h| match &h.sim {
            Sim::Walker { model, .. } => c_int::from(matches!(model.control, cpgwalk::walker::Control::Auto(_))),
            Sim::Network { .. } => 0,
        })
    }
}
