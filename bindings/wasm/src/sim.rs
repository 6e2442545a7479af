//! One simulation: create, step, reset, and read it — time, the trajectory row, gait stats,
//! phase, the ground outline, why it stopped — through buffers owned by its handle; and the
//! session's trajectory (the rows at every sample time) for Save CSV.

use crate::registry::{insert, with};
use crate::strings::text;
use cpgwalk::Sim;

/// Most rows a session keeps for Save CSV (10 min at 200 Hz); later rows are dropped and
/// [`cw_sim_csv_truncated`] says so.
pub const MAX_ROWS: usize = 120_000;

/// One live simulation and its buffers.
pub(crate) struct Entry {
    pub(crate) sim: Sim,
    pub(crate) row: Vec<f64>,
    pub(crate) pts: Vec<f64>,
    pub(crate) stats: [f64; 4],
    /// The session's rows at every sample time since the start or the last reset, row-major.
    pub(crate) rows: Vec<f64>,
    pub(crate) truncated: bool,
    /// Values per row.
    pub(crate) cols: usize,
    /// Whether the current row (of a sample time) is still to be kept: it is kept just before
    /// the next step, a parameter, gait, control or terrain change, or Save CSV — after a push,
    /// so that, as in `cpgwalk run`, a row shows the parameters from before the changes made at
    /// its time and the disturbances acting from its time.
    pub(crate) pending: bool,
}

impl Entry {
    fn new(sim: Sim) -> Entry {
        let cols = sim.layout().len();
        Entry { sim, row: Vec::with_capacity(cols), pts: Vec::new(), stats: [0.0; 4], rows: Vec::new(), truncated: false, cols, pending: true }
    }

    /// Keeps the current row for Save CSV if it is pending (up to [`MAX_ROWS`] rows).
    pub(crate) fn flush(&mut self) {
        if !std::mem::take(&mut self.pending) {
            return;
        }
        if self.rows.len() / self.cols.max(1) >= MAX_ROWS {
            self.truncated = true;
            return;
        }
        self.sim.row(&mut self.row);
        self.rows.extend_from_slice(&self.row);
    }

    /// After a push: if the current row (of a sample time) is already kept — a parameter change
    /// at the same time kept it — its PG columns take the push in, as `cpgwalk run`'s row of the
    /// disturbance's start time shows it.
    pub(crate) fn after_push(&mut self) {
        let se = self.sim.net_model().sample_every.max(1);
        if self.pending || !self.sim.steps_taken().is_multiple_of(se) || self.rows.len() < self.cols {
            return;
        }
        self.sim.row(&mut self.row);
        let g = self.sim.layout().group(cpgwalk::layout::Group::PgStates);
        let last = self.rows.len() - self.cols;
        self.rows[last + g.start..last + g.end].copy_from_slice(&self.row[g]);
    }

    /// Steps `n` times, keeping the row of every sample time (as `cpgwalk run` samples them).
    fn advance(&mut self, mut n: u64) {
        let se = self.sim.net_model().sample_every.max(1);
        while n > 0 && !self.sim.faulted() {
            self.flush();
            let k = n.min(se - self.sim.steps_taken() % se);
            self.sim.step(k);
            n -= k;
            self.pending = self.sim.steps_taken().is_multiple_of(se) && !self.sim.faulted();
        }
    }
}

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
            insert(&mut r.sims, Entry::new(sim))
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
            e.advance(n as u64);
            e.sim.faulted() as u32
        }
        None => 1,
    })
}

/// Back to the start of the scenario (see [`Sim::reset`]); the session (its live changes and
/// its rows) starts again.
#[no_mangle]
pub extern "C" fn cw_sim_reset(h: u32) {
    with(|r| {
        if let Some(e) = r.sim(h) {
            e.sim.reset();
            e.rows.clear();
            e.truncated = false;
            e.pending = true;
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
/// last zero crossings ([`Sim::phase_deg`]; NaN until measured, or for a lone PG).
#[no_mangle]
pub extern "C" fn cw_sim_phase(h: u32) -> f64 {
    with(|r| r.sim(h).map_or(f64::NAN, |e| e.sim.phase_deg()))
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

/// Why the simulation stopped (in the output buffer; length 0 if it did not).
#[no_mangle]
pub extern "C" fn cw_sim_fault(h: u32) -> usize {
    with(|r| {
        let f = r.sim(h).and_then(|e| e.sim.fault()).unwrap_or_default();
        r.say(&f)
    })
}

/// The session's trajectory as `trajectory.csv` (the rows at every sample time since the start
/// or the last reset, written by `cpgwalk-export`'s CSV writer, as `cpgwalk run` writes them), in
/// the output buffer; returns its length.
#[no_mangle]
pub extern "C" fn cw_sim_csv(h: u32) -> usize {
    with(|r| {
        let text = r
            .sim(h)
            .map(|e| {
                e.flush();
                cpgwalk_export::csv::trajectory(&e.sim.layout(), &e.rows)
            })
            .unwrap_or_default();
        r.say(&text)
    })
}

/// 1 if the session outgrew [`MAX_ROWS`] and [`cw_sim_csv`] lacks its later rows.
#[no_mangle]
pub extern "C" fn cw_sim_csv_truncated(h: u32) -> u32 {
    with(|r| r.sim(h).is_some_and(|e| e.truncated) as u32)
}
