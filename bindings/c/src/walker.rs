//! What only the walker has: terrain, control mode, gait rules (the walk's style) and the
//! gait numbers of the last steps. Each change is validated like the scenario file, applies
//! from the next step and changes nothing on error.

use crate::ffi::{text, Fail};
use crate::handle::{with_mut, with_ref, CpgwalkSim};
use std::os::raw::{c_char, c_int};

/// Gait numbers over the last few touchdowns (zeros before two touchdowns, or for a network).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CpgwalkGaitStats {
    /// Touchdowns counted (up to 6 are kept).
    pub steps: usize,
    /// Length of the last step (x distance between the last two touchdowns), m.
    pub step_length: f64,
    /// Steps per minute.
    pub cadence: f64,
    /// Forward speed, m/s.
    pub speed: f64,
}

/// Replaces the walker's terrain with a `[terrain]` table given as TOML text, with the keys of
/// a scenario file (`[terrain]` then `course = [...]`, or `[terrain.left]` and
/// `[terrain.right]`), without restarting the walk. 0, or an error code with the message
/// (naming the key as in a scenario file) in `err`.
///
/// # Safety
/// `sim` NULL or a live handle used by no other thread; `terrain_toml` NULL or NUL-terminated;
/// `err` NULL or `err_len` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_set_terrain(sim: *mut CpgwalkSim, terrain_toml: *const c_char, err: *mut c_char, err_len: usize) -> c_int {
    // SAFETY: forwarded.
    unsafe { with_mut(sim, err, err_len, |h| {
            let t = text(terrain_toml, "terrain_toml")?;
            h.flush();
            Ok(h.sim.set_terrain_toml(t)?)
        }) }
}

/// Switches the walker's control between `"manual"` and `"auto"` (the terrain-adaptive
/// controller that sets `c`, `k`, `b` itself). 0, or an error code with the message in `err`.
///
/// # Safety
/// As `cpgwalk_sim_set_terrain`.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_set_control(sim: *mut CpgwalkSim, control: *const c_char, err: *mut c_char, err_len: usize) -> c_int {
    // SAFETY: forwarded.
    unsafe { with_mut(sim, err, err_len, |h| {
            let c = text(control, "control")?;
            h.flush();
            Ok(h.sim.set_control(c)?)
        }) }
}

/// Sets the gait rule `walker.gait.KEY` (e.g. `hip_offset`, `k_f`, `knee_kp`, `elbow_gain`:
/// the walk's style; see docs/scenario.md) from the next step on. 0, or an error code with the
/// message in `err`.
///
/// # Safety
/// As `cpgwalk_sim_set_terrain`.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_set_gait(sim: *mut CpgwalkSim, key: *const c_char, value: f64, err: *mut c_char, err_len: usize) -> c_int {
    // SAFETY: forwarded.
    unsafe { with_mut(sim, err, err_len, |h| {
            let k = text(key, "key")?;
            h.flush();
            Ok(h.sim.set_gait(k, value)?)
        }) }
}

/// Writes the gait numbers of the last touchdowns into `*out`. 0, or `CPGWALK_ERR_NULL`.
///
/// # Safety
/// `sim` NULL or a live handle; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_gait_stats(sim: *const CpgwalkSim, out: *mut CpgwalkGaitStats) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        with_ref(sim, std::ptr::null_mut(), 0, |h| {
            let out = out.as_mut().ok_or(Fail::Null("out"))?;
            let g = h.sim.gait_stats();
            *out = CpgwalkGaitStats { steps: g.steps, step_length: g.step_length, cadence: g.cadence, speed: g.speed };
            Ok(())
        })
    }
}
