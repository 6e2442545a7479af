//! The cpgwalk core compiled to `wasm32-unknown-unknown`, with plain `extern "C"` exports (no
//! wasm-bindgen): the viewer (`viewer/src/wasm.ts`) calls them through `WebAssembly.instantiate`.
//!
//! Everything here is plumbing around [`cpgwalk::Sim`]: handles, strings in and out of linear
//! memory, and preallocated `f64`/`f32` buffers the caller reads through typed-array views. No
//! simulation logic lives here or in TypeScript: every number the viewer shows comes from the
//! same Rust code as the `cpgwalk` command line.
//!
//! Conventions of the ABI:
//! - Strings in: the caller allocates `len` bytes with [`cw_alloc`], writes UTF-8, passes
//!   `(ptr, len)`, and frees them with [`cw_free`].
//! - Strings out (errors, column names, TOML): a function returns their length in bytes and
//!   leaves them in one shared output buffer at [`cw_out_ptr`], valid until the next call.
//! - Fallible calls return 0 on success and 1 on error; the error message is then in the output
//!   buffer (its length from [`cw_out_len`]). Creators return a handle > 0, or 0 on error.
//! - Numbers out: functions return a pointer to a buffer owned by the handle (`f64` or `f32`);
//!   it stays put until the next call on that handle that says it may move it. The caller must
//!   re-create its typed-array views whenever `memory.buffer` changed (memory growth detaches
//!   them).
//!
//! The exports are ordinary Rust functions too: natively they are tested by `tests/abi.rs`.

use cpgwalk::Sim;
use std::cell::RefCell;

pub mod export;
pub use export::{cw_export_bvh, cw_export_glb};

/// One live simulation and its buffers.
struct Entry {
    sim: Sim,
    row: Vec<f64>,
    pts: Vec<f64>,
    stats: [f64; 4],
    phase: Phase,
}

/// The phase lag of PG 1 behind PG 0 (RH behind LH for the walker), from the upward zero
/// crossings of their θ_out, linearly interpolated between steps: a display value for the live
/// plot, updated by [`cw_sim_step`] (`cpgwalk run` reports the same quantity over the steady
/// part in `metrics.json`, `couplings[].phase_deg`).
#[derive(Clone, Copy, Debug)]
struct Phase {
    prev: [f64; 2],
    cross: [f64; 2],
    period: f64,
    deg: f64,
}

impl Default for Phase {
    fn default() -> Self {
        Phase {
            prev: [f64::NAN; 2],
            cross: [f64::NAN; 2],
            period: f64::NAN,
            deg: f64::NAN,
        }
    }
}

impl Phase {
    /// After one step: `t` is the time now, `out` the two θ_out values.
    fn update(&mut self, t: f64, dt: f64, out: [f64; 2]) {
        for (i, &b) in out.iter().enumerate() {
            let a = self.prev[i];
            if a < 0.0 && b >= 0.0 {
                let tc = t - dt + dt * (-a) / (b - a);
                if i == 0 {
                    if self.cross[0].is_finite() {
                        self.period = tc - self.cross[0];
                    }
                } else if self.cross[0].is_finite() && self.period > 0.0 {
                    self.deg = ((tc - self.cross[0]) / self.period * 360.0).rem_euclid(360.0);
                }
                self.cross[i] = tc;
            }
            self.prev[i] = b;
        }
    }
}

/// A batch of walkers stepped together (crowd mode) and their poses.
struct Crowd {
    sims: Vec<Sim>,
    row: Vec<f64>,
    poses: Vec<f32>,
    hips: Vec<f64>,
}

/// Values per walker in [`cw_crowd_poses`]: 11 body points (x, y) then `contact_l, contact_r`.
pub const POSE_LEN: usize = 24;

#[derive(Default)]
struct Registry {
    sims: Vec<Option<Entry>>,
    crowds: Vec<Option<Crowd>>,
    out: Vec<u8>,
}

thread_local! {
    static REG: RefCell<Registry> = RefCell::new(Registry::default());
}

fn with<T>(f: impl FnOnce(&mut Registry) -> T) -> T {
    REG.with(|r| f(&mut r.borrow_mut()))
}

/// Reads a UTF-8 string the caller wrote into linear memory.
///
/// # Safety
/// `ptr..ptr+len` must be a readable allocation (from [`cw_alloc`]); `len = 0` is always fine.
unsafe fn text<'a>(ptr: *const u8, len: usize) -> Result<&'a str, String> {
    if len == 0 {
        return Ok("");
    }
    // SAFETY: the caller guarantees ptr..ptr+len is readable.
    let bytes = unsafe { std::slice::from_raw_parts(ptr, len) };
    std::str::from_utf8(bytes).map_err(|e| format!("text is not UTF-8: {e}"))
}

impl Registry {
    fn say(&mut self, s: &str) -> usize {
        self.out.clear();
        self.out.extend_from_slice(s.as_bytes());
        self.out.len()
    }
    fn sim(&mut self, h: u32) -> Option<&mut Entry> {
        self.sims.get_mut((h as usize).checked_sub(1)?)?.as_mut()
    }
    fn crowd(&mut self, h: u32) -> Option<&mut Crowd> {
        self.crowds.get_mut((h as usize).checked_sub(1)?)?.as_mut()
    }
}

fn insert<T>(slots: &mut Vec<Option<T>>, v: T) -> u32 {
    let i = match slots.iter().position(Option::is_none) {
        Some(i) => {
            slots[i] = Some(v);
            i
        }
        None => {
            slots.push(Some(v));
            slots.len() - 1
        }
    };
    (i + 1) as u32
}

/// Runs a fallible operation on a sim: 0 on success; 1 with the message in the output buffer.
fn fallible(h: u32, f: impl FnOnce(&mut Entry) -> Result<(), String>) -> u32 {
    with(|r| {
        let res = match r.sim(h) {
            Some(e) => f(e),
            None => Err(format!("no simulation with handle {h}")),
        };
        match res {
            Ok(()) => 0,
            Err(m) => {
                r.say(&m);
                1
            }
        }
    })
}

// ---------------------------------------------------------------- memory and strings

/// Allocates `len` bytes (at least 1) for the caller to write a string into.
#[no_mangle]
pub extern "C" fn cw_alloc(len: usize) -> *mut u8 {
    let mut v = Vec::<u8>::with_capacity(len.max(1));
    let p = v.as_mut_ptr();
    std::mem::forget(v);
    p
}

/// Frees what [`cw_alloc`] returned for the same `len`.
///
/// # Safety
/// `ptr` must come from `cw_alloc(len)` and not have been freed.
#[no_mangle]
pub unsafe extern "C" fn cw_free(ptr: *mut u8, len: usize) {
    // SAFETY: the caller guarantees ptr came from cw_alloc(len), whose capacity was len.max(1).
    drop(unsafe { Vec::from_raw_parts(ptr, 0, len.max(1)) });
}

/// Where the last string output is.
#[no_mangle]
pub extern "C" fn cw_out_ptr() -> *const u8 {
    with(|r| r.out.as_ptr())
}

/// Length in bytes of the last string output.
#[no_mangle]
pub extern "C" fn cw_out_len() -> usize {
    with(|r| r.out.len())
}

// ---------------------------------------------------------------- one simulation

/// Creates a simulation from scenario TOML (a walker or a network). Returns its handle, or 0
/// with the error (with line numbers, as the command line prints it) in the output buffer.
///
/// # Safety
/// `(ptr, len)` must be a string written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_sim_new(ptr: *const u8, len: usize) -> u32 {
    // SAFETY: forwarded from the caller.
    let res = unsafe { text(ptr, len) }.and_then(|t| Sim::from_toml(t).map_err(|e| e.to_string()));
    with(|r| match res {
        Ok(sim) => {
            let cols = sim.columns().len();
            insert(
                &mut r.sims,
                Entry {
                    sim,
                    row: Vec::with_capacity(cols),
                    pts: Vec::new(),
                    stats: [0.0; 4],
                    phase: Phase::default(),
                },
            )
        }
        Err(m) => {
            r.say(&m);
            0
        }
    })
}

/// Drops a simulation (unknown handles are ignored).
#[no_mangle]
pub extern "C" fn cw_sim_free(h: u32) {
    with(|r| {
        if let Some(s) = (h as usize).checked_sub(1).and_then(|i| r.sims.get_mut(i)) {
            *s = None;
        }
    })
}

/// 1 for a walker, 0 for a network.
#[no_mangle]
pub extern "C" fn cw_sim_is_walker(h: u32) -> u32 {
    with(|r| r.sim(h).is_some_and(|e| e.sim.is_walker()) as u32)
}

/// Advances `n` steps (fewer if the state becomes non-finite). Returns 1 if it is faulted.
#[no_mangle]
pub extern "C" fn cw_sim_step(h: u32, n: u32) -> u32 {
    with(|r| match r.sim(h) {
        Some(e) => {
            let dt = e.sim.net_model().dt;
            let two = e.sim.net_model().pgs.len() >= 2;
            for _ in 0..n {
                e.sim.step(1);
                if two {
                    let s = e.sim.net_state();
                    e.phase
                        .update(e.sim.t(), dt, [s.theta_out(0), s.theta_out(1)]);
                }
            }
            e.sim.faulted() as u32
        }
        None => 1,
    })
}

/// Back to the start of the scenario (see [`Sim::reset`]).
#[no_mangle]
pub extern "C" fn cw_sim_reset(h: u32) {
    with(|r| {
        if let Some(e) = r.sim(h) {
            e.sim.reset();
            e.phase = Phase::default();
        }
    })
}

/// Time now, s.
#[no_mangle]
pub extern "C" fn cw_sim_t(h: u32) -> f64 {
    with(|r| r.sim(h).map_or(f64::NAN, |e| e.sim.t()))
}

/// Steps taken since the start (as f64: exact up to 2^53).
#[no_mangle]
pub extern "C" fn cw_sim_steps(h: u32) -> f64 {
    with(|r| r.sim(h).map_or(f64::NAN, |e| e.sim.steps_taken() as f64))
}

/// The time step, s.
#[no_mangle]
pub extern "C" fn cw_sim_dt(h: u32) -> f64 {
    with(|r| r.sim(h).map_or(f64::NAN, |e| e.sim.net_model().dt))
}

/// Steps between two trajectory rows of `cpgwalk run` (from the scenario's `sample_rate`).
#[no_mangle]
pub extern "C" fn cw_sim_sample_every(h: u32) -> u32 {
    with(|r| {
        r.sim(h)
            .map_or(0, |e| e.sim.net_model().sample_every as u32)
    })
}

/// The column names of [`cw_sim_row`], comma-separated, in the output buffer; returns the length.
#[no_mangle]
pub extern "C" fn cw_sim_columns(h: u32) -> usize {
    with(|r| {
        let cols = r
            .sim(h)
            .map(|e| e.sim.columns().join(","))
            .unwrap_or_default();
        r.say(&cols)
    })
}

/// Fills the handle's row buffer with the current `trajectory.csv` row and returns a pointer to
/// it (`f64`; its length is the number of columns; the `stance` column is 0 = left, 1 = right).
/// The buffer does not move after the first call.
#[no_mangle]
pub extern "C" fn cw_sim_row(h: u32) -> *const f64 {
    with(|r| match r.sim(h) {
        Some(e) => {
            e.sim.row(&mut e.row);
            e.row.as_ptr()
        }
        None => std::ptr::null(),
    })
}

/// Number of values in the row.
#[no_mangle]
pub extern "C" fn cw_sim_row_len(h: u32) -> usize {
    with(|r| r.sim(h).map_or(0, |e| e.sim.columns().len()))
}

/// `[steps, step_length (m), cadence (steps/min), speed (m/s)]` over the last few touchdowns
/// ([`Sim::gait_stats`]); returns a pointer to 4 `f64`.
#[no_mangle]
pub extern "C" fn cw_sim_stats(h: u32) -> *const f64 {
    with(|r| match r.sim(h) {
        Some(e) => {
            let s = e.sim.gait_stats();
            e.stats = [s.steps as f64, s.step_length, s.cadence, s.speed];
            e.stats.as_ptr()
        }
        None => std::ptr::null(),
    })
}

/// Phase lag of the second PG behind the first (RH behind LH), degrees in [0, 360), from the
/// last zero crossings (NaN until two periods are seen, or for a lone PG).
#[no_mangle]
pub extern "C" fn cw_sim_phase(h: u32) -> f64 {
    with(|r| r.sim(h).map_or(f64::NAN, |e| e.phase.deg))
}

/// The walker's head radius, m (0 for a network).
#[no_mangle]
pub extern "C" fn cw_sim_head_radius(h: u32) -> f64 {
    with(|r| match r.sim(h).map(|e| &e.sim) {
        Some(Sim::Walker { model, .. }) => model.body.head_radius,
        _ => 0.0,
    })
}

/// The ground outline under foot `foot` (0 = left, 1 = right) as `x0, y0, x1, y1, …` (m):
/// returns the number of points; the values are at [`cw_sim_points_ptr`]. The ground continues
/// level after the last point. 0 for a network.
#[no_mangle]
pub extern "C" fn cw_sim_terrain(h: u32, foot: u32) -> usize {
    with(|r| match r.sim(h) {
        Some(e) => {
            e.pts.clear();
            if let Sim::Walker { model, .. } = &e.sim {
                for p in model.terrain.course(foot.min(1) as usize).points() {
                    e.pts.extend_from_slice(&[p.x, p.y]);
                }
            }
            e.pts.len() / 2
        }
        None => 0,
    })
}

/// Where [`cw_sim_terrain`] left its points (moves with every call of it).
#[no_mangle]
pub extern "C" fn cw_sim_points_ptr(h: u32) -> *const f64 {
    with(|r| r.sim(h).map_or(std::ptr::null(), |e| e.pts.as_ptr()))
}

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

/// Why the simulation stopped (in the output buffer; length 0 if it did not).
#[no_mangle]
pub extern "C" fn cw_sim_fault(h: u32) -> usize {
    with(|r| {
        let f = r.sim(h).and_then(|e| e.sim.fault()).unwrap_or_default();
        r.say(&f)
    })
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

// ---------------------------------------------------------------- crowd mode

/// Creates a crowd of `n` walkers (1–2000) from walker scenario TOML: walker `i` gets
/// `c = c_lo + (c_hi − c_lo)·u` and `k = k_lo + (k_hi − k_lo)·v` for all four PGs, with `u`
/// running over `0..1` across the crowd and `v` over `0..1` repeating every ⌈√n⌉ walkers (so both
/// spreads are covered), set live at t = 0 after the common start. Returns the handle or 0 with
/// the error (also if a value is out of range or the scenario uses auto control).
///
/// # Safety
/// `(ptr, len)` must be a string written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_crowd_new(
    ptr: *const u8,
    len: usize,
    n: u32,
    c_lo: f64,
    c_hi: f64,
    k_lo: f64,
    k_hi: f64,
) -> u32 {
    // SAFETY: forwarded from the caller.
    unsafe { cw_crowd_new_part(ptr, len, n, 0, n, c_lo, c_hi, k_lo, k_hi) }
}

/// Walkers `first .. first + count` of the crowd of `n` that [`cw_crowd_new`] describes (the
/// same `c` and `k` per walker), so that a crowd can be split over several workers.
///
/// # Safety
/// `(ptr, len)` must be a string written by the caller (see the module docs).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn cw_crowd_new_part(
    ptr: *const u8,
    len: usize,
    n: u32,
    first: u32,
    count: u32,
    c_lo: f64,
    c_hi: f64,
    k_lo: f64,
    k_hi: f64,
) -> u32 {
    // SAFETY: forwarded from the caller.
    let res = unsafe { text(ptr, len) }
        .and_then(|t| crowd(t, n, first, count, (c_lo, c_hi), (k_lo, k_hi)));
    with(|r| match res {
        Ok(c) => insert(&mut r.crowds, c),
        Err(m) => {
            r.say(&m);
            0
        }
    })
}

/// The `(c, k)` of crowd walker `i` of `n` (see [`cw_crowd_new`]).
pub fn crowd_values(i: usize, n: usize, c: (f64, f64), k: (f64, f64)) -> (f64, f64) {
    let frac = |j: usize, m: usize| {
        if m > 1 {
            j as f64 / (m - 1) as f64
        } else {
            0.5
        }
    };
    let side = (n as f64).sqrt().ceil() as usize;
    (
        c.0 + (c.1 - c.0) * frac(i, n),
        k.0 + (k.1 - k.0) * frac(i % side, side.min(n)),
    )
}

fn crowd(
    text: &str,
    n: u32,
    first: u32,
    count: u32,
    c: (f64, f64),
    k: (f64, f64),
) -> Result<Crowd, String> {
    if !(1..=2000).contains(&n) {
        return Err(format!("crowd size = {n}: must be from 1 to 2000"));
    }
    let end = first
        .checked_add(count)
        .filter(|&end| count > 0 && end <= n);
    if end.is_none() {
        return Err(format!(
            "crowd part {first} + {count}: must be a non-empty part of the {n} walkers"
        ));
    }
    let base = Sim::from_toml(text).map_err(|e| e.to_string())?;
    if !base.is_walker() {
        return Err("crowd mode needs a walker scenario".into());
    }
    let (n, first, count) = (n as usize, first as usize, count as usize);
    let mut sims = Vec::with_capacity(count);
    for i in first..first + count {
        let mut s = base.clone();
        let (ci, ki) = crowd_values(i, n, c, k);
        s.set("*", "c", ci)
            .map_err(|e| format!("crowd walker {i}: {e}"))?;
        s.set("*", "k", ki)
            .map_err(|e| format!("crowd walker {i}: {e}"))?;
        sims.push(s);
    }
    let cols = base.columns().len();
    Ok(Crowd {
        sims,
        row: Vec::with_capacity(cols),
        poses: vec![0.0; count * POSE_LEN],
        hips: vec![0.0; count],
    })
}

/// Drops a crowd.
#[no_mangle]
pub extern "C" fn cw_crowd_free(h: u32) {
    with(|r| {
        if let Some(s) = (h as usize)
            .checked_sub(1)
            .and_then(|i| r.crowds.get_mut(i))
        {
            *s = None;
        }
    })
}

/// Steps every walker of the crowd `n` times, then writes their poses (see [`cw_crowd_poses`]).
/// Returns the number of walkers that have faulted (they stand still).
#[no_mangle]
pub extern "C" fn cw_crowd_step(h: u32, n: u32) -> u32 {
    with(|r| {
        let Some(c) = r.crowd(h) else { return 0 };
        let mut faulted = 0;
        for (i, s) in c.sims.iter_mut().enumerate() {
            s.step(n as u64);
            faulted += s.faulted() as u32;
            s.row(&mut c.row);
            let p = &mut c.poses[i * POSE_LEN..(i + 1) * POSE_LEN];
            for (j, v) in c.row[1..23].iter().enumerate() {
                p[j] = *v as f32;
            }
            p[22] = c.row[32] as f32;
            p[23] = c.row[33] as f32;
            c.hips[i] = c.row[1];
        }
        faulted
    })
}

/// Pointer to the crowd's poses: [`POSE_LEN`] `f32` per walker — `hip, knee_l, knee_r, toe_l,
/// toe_r, neck, head, elbow_l, elbow_r, hand_l, hand_r` as (x, y) in m, then `contact_l,
/// contact_r`. Preallocated at creation: it never moves.
#[no_mangle]
pub extern "C" fn cw_crowd_poses(h: u32) -> *const f32 {
    with(|r| r.crowd(h).map_or(std::ptr::null(), |c| c.poses.as_ptr()))
}

/// Pointer to the walkers' hip x (`f64`, m, full precision), updated by [`cw_crowd_step`].
#[no_mangle]
pub extern "C" fn cw_crowd_hips(h: u32) -> *const f64 {
    with(|r| r.crowd(h).map_or(std::ptr::null(), |c| c.hips.as_ptr()))
}

/// Number of walkers in the crowd.
#[no_mangle]
pub extern "C" fn cw_crowd_len(h: u32) -> u32 {
    with(|r| r.crowd(h).map_or(0, |c| c.sims.len() as u32))
}

/// Replaces the terrain of every walker of the crowd (as [`cw_sim_set_terrain`]).
///
/// # Safety
/// The string must be written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_crowd_set_terrain(h: u32, tp: *const u8, tl: usize) -> u32 {
    // SAFETY: forwarded from the caller.
    let t = unsafe { text(tp, tl) };
    with(|r| {
        let res = match (t, r.crowd(h)) {
            (Ok(t), Some(c)) => c
                .sims
                .iter_mut()
                .try_for_each(|s| s.set_terrain_toml(t))
                .map_err(|e| e.to_string()),
            (Err(e), _) => Err(e),
            (_, None) => Err(format!("no crowd with handle {h}")),
        };
        res.map_or_else(
            |m| {
                r.say(&m);
                1
            },
            |()| 0,
        )
    })
}
