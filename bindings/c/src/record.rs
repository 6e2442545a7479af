//! The session's rows, kept by a handle when switched on: the row of every sample time since the
//! start or the last reset, as `cpgwalk run` samples them (the viewer's Save CSV and gait cycle,
//! through the wasm crate, which shares this handle). Off by default: `cpgwalk_sim_step` then
//! never allocates. Rust-level only (not in the C header): the stepping and changes of the C
//! ABI keep the rows, so the wasm module needs no second set of them.

use crate::handle::CpgwalkSim;
use cpgwalk::layout::Group;

/// The kept rows and what is still to be kept.
#[derive(Debug, Default)]
pub(crate) struct Record {
    /// Rows at every sample time, row-major.
    pub(crate) rows: Vec<f64>,
    /// Most rows kept; later ones are dropped and `truncated` says so.
    pub(crate) max_rows: usize,
    pub(crate) truncated: bool,
    /// Whether the current row (of a sample time) is still to be kept: it is kept just before
    /// the next step, a parameter, gait, control or terrain change, or a read of the rows —
    /// after a push, so that, as in `cpgwalk run`, a row shows the parameters from before the
    /// changes made at its time and the disturbances acting from its time.
    pub(crate) pending: bool,
}

impl CpgwalkSim {
    /// Starts keeping the rows (at most `max_rows`), from the current one on.
    pub fn record(&mut self, max_rows: usize) {
        self.record = Some(Record { max_rows, pending: true, ..Record::default() });
    }

    /// Forgets the kept rows: the session starts again at the current row (a reset, or a new
    /// style before the first step).
    pub fn restart_record(&mut self) {
        if let Some(r) = &mut self.record {
            *r = Record { max_rows: r.max_rows, pending: true, ..Record::default() };
        }
    }

    /// Keeps the current row if it is pending (before a change or a step).
    pub fn flush(&mut self) {
        let cols = self.columns.len().max(1);
        let Some(r) = &mut self.record else { return };
        if !std::mem::take(&mut r.pending) {
            return;
        }
        if r.rows.len() / cols >= r.max_rows {
            r.truncated = true;
            return;
        }
        let row = self.row.get_mut().unwrap_or_else(|p| p.into_inner());
        self.sim.row(row);
        r.rows.extend_from_slice(row);
    }

    /// After a push: if the current row (of a sample time) is already kept — a parameter change
    /// at the same time kept it — its PG columns take the push in, as `cpgwalk run`'s row of the
    /// disturbance's start time shows it.
    pub(crate) fn after_push(&mut self) {
        let (se, cols) = (self.sim.net_model().sample_every.max(1), self.columns.len());
        let Some(r) = &mut self.record else { return };
        if r.pending || !self.sim.steps_taken().is_multiple_of(se) || r.rows.len() < cols {
            return;
        }
        let row = self.row.get_mut().unwrap_or_else(|p| p.into_inner());
        self.sim.row(row);
        let g = self.sim.layout().group(Group::PgStates);
        let last = r.rows.len() - cols;
        r.rows[last + g.start..last + g.end].copy_from_slice(&row[g]);
    }

    /// Steps `n` times; when recording, keeps the row of every sample time on the way.
    pub(crate) fn advance(&mut self, mut n: u64) {
        if self.record.is_none() {
            self.sim.step(n);
            return;
        }
        let se = self.sim.net_model().sample_every.max(1);
        while n > 0 && !self.sim.faulted() {
            self.flush();
            let k = n.min(se - self.sim.steps_taken() % se);
            self.sim.step(k);
            n -= k;
            let pending = self.sim.steps_taken().is_multiple_of(se) && !self.sim.faulted();
            if let Some(r) = &mut self.record {
                r.pending = pending;
            }
        }
    }

    /// The kept rows, row-major, with the current one if it is pending (empty when not
    /// recording), and whether later rows were dropped.
    pub fn recorded(&mut self) -> (&[f64], bool) {
        self.flush();
        self.kept()
    }

    /// The rows kept so far (without the pending one: see [`CpgwalkSim::recorded`]).
    pub fn kept(&self) -> (&[f64], bool) {
        self.record.as_ref().map_or((&[][..], false), |r| (&r.rows[..], r.truncated))
    }

    /// The simulation.
    pub fn sim(&self) -> &cpgwalk::Sim {
        &self.sim
    }

    /// The simulation, to change it (after [`CpgwalkSim::flush`], so that the kept rows show
    /// the change from the next sample time on).
    pub fn sim_mut(&mut self) -> &mut cpgwalk::Sim {
        &mut self.sim
    }
}
