//! What the viewer reads of one simulation beyond the C ABI: the handle is the C ABI's
//! [`CpgwalkSim`] (made by `cpgwalk_sim_new`, stepped, changed and read by the `cpgwalk_sim_*`
//! functions of `bindings/c`, exported from this module too), and these functions take the same
//! pointer. They stay here because they hand the browser what C has no use for, or in a form
//! only JavaScript wants: the session's rows kept for Save CSV ([`cw_sim_record`],
//! [`cw_sim_csv`]), the phase, the head radius, the ground outline as a point buffer, and
//! strings (why it stopped) in the shared output buffer.

use crate::registry::with;
use cpgwalk::Sim;
use cpgwalk_c::CpgwalkSim;

/// Most rows a session keeps for Save CSV (10 min at 200 Hz); later rows are dropped and
/// [`cw_sim_csv_truncated`] says so.
pub const MAX_ROWS: usize = 120_000;

/// Runs `f` on the handle `sim`, or returns `fallback` for NULL.
///
/// # Safety
/// `sim` NULL or a live handle from `cpgwalk_sim_new`.
pub(crate) unsafe fn on<T>(sim: *mut CpgwalkSim, fallback: T, f: impl FnOnce(&mut CpgwalkSim) -> T) -> T {
    // SAFETY: the caller's contract (the module is single-threaded: no other call runs).
    match unsafe { sim.as_mut() } {
        Some(h) => f(h),
        None => fallback,
    }
}

/// Starts keeping the session's rows (every sample time, as `cpgwalk run` samples them, up to
/// [`MAX_ROWS`]) from the current row on: the C ABI's stepping and changes then keep them.
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cw_sim_record(sim: *mut CpgwalkSim) {
    // SAFETY: forwarded.
    unsafe { on(sim, (), |h| h.record(MAX_ROWS)) }
}

/// Phase lag of the second PG behind the first (RH behind LH), degrees in [0, 360), from the
/// last zero crossings ([`Sim::phase_deg`]; NaN until measured, or for a lone PG).
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cw_sim_phase(sim: *mut CpgwalkSim) -> f64 {
    // SAFETY: forwarded.
    unsafe { on(sim, f64::NAN, |h| h.sim().phase_deg()) }
}

/// The walker's head radius, m (0 for a network).
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cw_sim_head_radius(sim: *mut CpgwalkSim) -> f64 {
    // SAFETY: forwarded.
    unsafe {
        on(sim, 0.0, |h| match h.sim() {
            Sim::Walker { model, .. } => model.body.head_radius,
            Sim::Network { .. } => 0.0,
        })
    }
}

/// The ground outline under foot `foot` (0 = left, 1 = right) as `x0, y0, x1, y1, …` (m):
/// returns the number of points; the values are at [`cw_points_ptr`]. The ground continues
/// level after the last point. 0 for a network.
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cw_sim_terrain(sim: *mut CpgwalkSim, foot: u32) -> usize {
    // SAFETY: forwarded.
    let pts: Vec<f64> = unsafe {
        on(sim, Vec::new(), |h| match h.sim() {
            Sim::Walker { model, .. } => model.terrain.course(foot.min(1) as usize).points().iter().flat_map(|p| [p.x, p.y]).collect(),
            Sim::Network { .. } => Vec::new(),
        })
    };
    with(|r| {
        r.pts = pts;
        r.pts.len() / 2
    })
}

/// Where [`cw_sim_terrain`] left its points (moves with every call of it).
#[no_mangle]
pub extern "C" fn cw_points_ptr() -> *const f64 {
    with(|r| r.pts.as_ptr())
}

/// Why the simulation stopped (in the output buffer; length 0 if it did not).
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cw_sim_fault(sim: *mut CpgwalkSim) -> usize {
    // SAFETY: forwarded.
    let f = unsafe { on(sim, None, |h| h.sim().fault()) }.unwrap_or_default();
    with(|r| r.say(&f))
}

/// The session's trajectory as `trajectory.csv` (the rows kept since [`cw_sim_record`] or the
/// last reset, written by `cpgwalk-export`'s CSV writer, as `cpgwalk run` writes them), in the
/// output buffer; returns its length.
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cw_sim_csv(sim: *mut CpgwalkSim) -> usize {
    // SAFETY: forwarded.
    let text = unsafe {
        on(sim, String::new(), |h| {
            let layout = h.sim().layout();
            cpgwalk_export::csv::trajectory(&layout, h.recorded().0)
        })
    };
    with(|r| r.say(&text))
}

/// 1 if the session outgrew [`MAX_ROWS`] and [`cw_sim_csv`] lacks its later rows.
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cw_sim_csv_truncated(sim: *mut CpgwalkSim) -> u32 {
    // SAFETY: forwarded.
    unsafe { on(sim, 0, |h| h.recorded().1 as u32) }
}
