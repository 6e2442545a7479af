//! One simulation: create, free, step, reset, and read it (time, steps, the trajectory row and
//! its column names), set PG parameters and push, plus the version and the last error.

use crate::ffi::{guard, guard_value, report, text, Fail};
use crate::handle::{with_mut, with_ref, CpgwalkSim};
use cpgwalk::Sim;
use std::os::raw::{c_char, c_int};
use std::ptr;

/// The library version, e.g. `"0.1.0"` (a static string).
#[no_mangle]
pub extern "C" fn cpgwalk_version() -> *const c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()
}

/// Creates a simulation from scenario TOML text (a walker or a network, as `cpgwalk run`
/// reads it). Returns NULL on error, with the message (line number, key, value and what is
/// allowed, as the command line prints it) in `err` (`err_len` bytes, NUL-terminated, cut if
/// longer; `err` may be NULL).
///
/// # Safety
/// `scenario_toml` NULL or a NUL-terminated string; `err` NULL or `err_len` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_new(scenario_toml: *const c_char, err: *mut c_char, err_len: usize) -> *mut CpgwalkSim {
    let r = guard(|| {
        // SAFETY: the caller's contract.
        let toml = unsafe { text(scenario_toml, "scenario_toml") }?;
        Ok(Box::new(CpgwalkSim::new(Sim::from_toml(toml)?)))
    });
    match r {
        Ok(b) => Box::into_raw(b),
        Err(f) => {
            // SAFETY: the caller's contract.
            unsafe { report(Err(f), err, err_len) };
            ptr::null_mut()
        }
    }
}

/// Releases a simulation (NULL is ignored). The handle and every string it returned are
/// invalid afterwards.
///
/// # Safety
/// `sim` NULL or a handle from `cpgwalk_sim_new` not yet freed and not in use elsewhere.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_free(sim: *mut CpgwalkSim) {
    if !sim.is_null() {
        // SAFETY: made by Box::into_raw in cpgwalk_sim_new, freed once by the contract.
        let b = unsafe { Box::from_raw(sim) };
        guard_value((), move || drop(b));
    }
}

/// Advances `steps` time steps. 0 when done; `CPGWALK_ERR_FAULT` if the state became
/// non-finite (it then stopped there: see `cpgwalk_sim_last_error`), `CPGWALK_ERR_NULL` for
/// NULL. Never allocates.
///
/// # Safety
/// `sim` NULL or a live handle, used by no other thread during the call.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_step(sim: *mut CpgwalkSim, steps: u32) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        with_mut(sim, ptr::null_mut(), 0, |h| {
            h.advance(u64::from(steps));
            h.sim.fault().map_or(Ok(()), |m| Err(Fail::Fault(m)))
        })
    }
}

/// Back to the start of the scenario (live parameter changes and pushes are dropped; live
/// gait, control and terrain changes are kept). 0, or `CPGWALK_ERR_NULL`.
///
/// # Safety
/// As `cpgwalk_sim_step`.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_reset(sim: *mut CpgwalkSim) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        with_mut(sim, ptr::null_mut(), 0, |h| {
            h.sim.reset();
            h.restart_record();
            Ok(())
        })
    }
}

/// Reads a value of a live handle, or returns `fallback` for NULL (or a panic).
///
/// # Safety
/// `sim` NULL or a live handle.
pub(crate) unsafe fn read<T>(sim: *const CpgwalkSim, fallback: T, f: impl FnOnce(&CpgwalkSim) -> T) -> T {
    // SAFETY: the caller's contract.
    match unsafe { sim.as_ref() } {
        Some(h) => guard_value(fallback, || f(h)),
        None => fallback,
    }
}

/// Simulated time, s (NaN for NULL).
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_time(sim: *const CpgwalkSim) -> f64 {
    // SAFETY: forwarded.
    unsafe { read(sim, f64::NAN, |h| h.sim.t()) }
}

/// Time steps taken since the start (0 for NULL).
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_steps_taken(sim: *const CpgwalkSim) -> u64 {
    // SAFETY: forwarded.
    unsafe { read(sim, 0, |h| h.sim.steps_taken()) }
}

/// The time step `dt`, s (NaN for NULL).
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_dt(sim: *const CpgwalkSim) -> f64 {
    // SAFETY: forwarded.
    unsafe { read(sim, f64::NAN, |h| h.sim.net_model().dt) }
}

/// Time steps in the scenario's `duration` (what `cpgwalk run` simulates; 0 for NULL). A
/// live simulation may be stepped past it.
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_total_steps(sim: *const CpgwalkSim) -> u64 {
    // SAFETY: forwarded.
    unsafe { read(sim, 0, |h| h.sim.net_model().n_steps) }
}

/// `cpgwalk run` writes a row of `trajectory.csv` at step 0 and at every step that is a
/// multiple of this (0 for NULL).
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_sample_every(sim: *const CpgwalkSim) -> u64 {
    // SAFETY: forwarded.
    unsafe { read(sim, 0, |h| h.sim.net_model().sample_every) }
}

/// 1 for a walker, 0 for a network (or NULL).
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_is_walker(sim: *const CpgwalkSim) -> c_int {
    // SAFETY: forwarded.
    unsafe { read(sim, 0, |h| c_int::from(h.sim.is_walker())) }
}

/// Number of values in a row (0 for NULL).
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_columns(sim: *const CpgwalkSim) -> usize {
    // SAFETY: forwarded.
    unsafe { read(sim, 0, |h| h.columns.len()) }
}

/// Name of column `i`, as in the header of `trajectory.csv` (owned by the handle, valid until
/// it is freed); NULL for NULL or `i` out of range.
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_column_name(sim: *const CpgwalkSim, i: usize) -> *const c_char {
    // SAFETY: forwarded.
    unsafe { read(sim, ptr::null(), |h| h.columns.get(i).map_or(ptr::null(), |c| c.as_ptr())) }
}

/// Index of the column named `name` (as in `trajectory.csv`), or -1 if there is none (or for
/// NULL or invalid UTF-8): look columns up by name, their order may grow.
///
/// # Safety
/// `sim` NULL or a live handle; `name` NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_column_index(sim: *const CpgwalkSim, name: *const c_char) -> isize {
    // SAFETY: forwarded.
    unsafe {
        read(sim, -1, |h| {
            let Ok(name) = text(name, "name") else { return -1 };
            h.columns.iter().position(|c| c.to_bytes() == name.as_bytes()).map_or(-1, |i| i as isize)
        })
    }
}

/// Writes the current row (the values `trajectory.csv` has at this step, `stance` as 0 = left,
/// 1 = right) into `out`, which holds `len >= cpgwalk_sim_columns(sim)` doubles. 0, or
/// `CPGWALK_ERR_NULL` / `CPGWALK_ERR_BUFFER` (nothing written).
///
/// # Safety
/// `sim` NULL or a live handle; `out` NULL or `len` writable doubles.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_row(sim: *const CpgwalkSim, out: *mut f64, len: usize) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        with_ref(sim, ptr::null_mut(), 0, |h| {
            if out.is_null() {
                return Err(Fail::Null("out"));
            }
            let n = h.columns.len();
            if len < n {
                return Err(Fail::Buffer("out", len, n));
            }
            let mut row = h.row.lock().unwrap_or_else(|p| p.into_inner());
            h.sim.row(&mut row);
            // SAFETY: `out` holds `len >= n` doubles by the contract.
            std::ptr::copy_nonoverlapping(row.as_ptr(), out, n.min(row.len()));
            Ok(())
        })
    }
}

/// Sets PG parameter `param` (`c`, `k`, `b`, `M`, `T1`, `T2`, `B`, `W`) of the PGs `target`
/// names (a PG name, `"*"`, for the walker `"hips"` or `"shoulders"`, several separated by
/// commas) from the next step on; checked like a scenario file (range, stability) for every PG
/// before any changes. Equals a `[[schedule]]` step change at the current time. 0, or an
/// error code with the message in `err`.
///
/// # Safety
/// `sim` NULL or a live handle used by no other thread; strings NULL or NUL-terminated; `err`
/// NULL or `err_len` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_set(sim: *mut CpgwalkSim, target: *const c_char, param: *const c_char, value: f64, err: *mut c_char, err_len: usize) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        with_mut(sim, err, err_len, |h| {
            let (target, param) = (text(target, "target")?, text(param, "param")?);
            h.flush();
            Ok(h.sim.set(target, param, value)?)
        })
    }
}

/// Reads PG parameter `param` of the one PG `pg` names into `*out`. 0, or an error code with
/// the message in `err`.
///
/// # Safety
/// As `cpgwalk_sim_set`; `out` NULL or one writable double.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_get(sim: *const CpgwalkSim, pg: *const c_char, param: *const c_char, out: *mut f64, err: *mut c_char, err_len: usize) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        with_ref(sim, err, err_len, |h| {
            let (pg, param) = (text(pg, "pg")?, text(param, "param")?);
            let out = out.as_mut().ok_or(Fail::Null("out"))?;
            *out = h.sim.get(pg, param)?;
            Ok(())
        })
    }
}

/// Adds `value` (rad) to the feedback `f` of the PGs `target` names for the next `duration`
/// seconds: a push, equal to a `[[disturbance]]` starting now. 0, or an error code with the
/// message in `err`.
///
/// # Safety
/// As `cpgwalk_sim_set`.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_push(sim: *mut CpgwalkSim, target: *const c_char, value: f64, duration: f64, err: *mut c_char, err_len: usize) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        with_mut(sim, err, err_len, |h| {
            h.sim.push(text(target, "target")?, value, duration)?;
            h.after_push();
            Ok(())
        })
    }
}

/// The message of the last failed call on this handle ("" if none; owned by the handle, valid
/// until its next failing call or until it is freed); NULL for NULL.
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_last_error(sim: *const CpgwalkSim) -> *const c_char {
    // SAFETY: forwarded.
    unsafe { read(sim, ptr::null(), |h| h.last_error.lock().unwrap_or_else(|p| p.into_inner()).as_ptr()) }
}
