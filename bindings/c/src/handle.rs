//! The handle: one [`Sim`] with the buffers the C side reads through pointers (column names,
//! the row scratch, the last error), and the two ways a function reaches it.

use crate::ffi::{guard, write_err, Fail};
use cpgwalk::Sim;
use cpgwalk_export::foot_shape::FootShape;
use cpgwalk_export::skeleton::{Skeleton, SkeletonOptions};
use std::ffi::CString;
use std::os::raw::{c_char, c_int};
use std::sync::Mutex;

/// A live simulation (a walker or a network). Opaque to C: made by `cpgwalk_sim_new`,
/// released by `cpgwalk_sim_free`.
pub struct CpgwalkSim {
    /// The simulation.
    pub(crate) sim: Sim,
    /// Column names of a row, NUL-terminated, as in `trajectory.csv`.
    pub(crate) columns: Vec<CString>,
    /// Scratch for `Sim::row` (behind a lock so that the `const` readers may run at once).
    pub(crate) row: Mutex<Vec<f64>>,
    /// The humanoid skeleton of a walker's body (None for a network): with feet, as the BVH and
    /// glb exports have it, `LeftFoot` at the ankle and `LeftToeBase` at the toe.
    pub(crate) skeleton: Option<Skeleton>,
    /// Bone names of the skeleton, NUL-terminated.
    pub(crate) joint_names: Vec<CString>,
    /// The message of the last failed call on this handle.
    pub(crate) last_error: Mutex<CString>,
    /// The session's rows when recording (`record.rs`); None by default.
    pub(crate) record: Option<crate::record::Record>,
}

// Handles move between threads and `const` readers may share one: both must hold.
const _: () = {
    const fn send_sync<T: Send + Sync>() {}
    send_sync::<CpgwalkSim>();
};

/// A C string of `s` (a NUL inside, which C cannot see, is written as `\0`).
pub(crate) fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

/// The walker's foot shape (`None` with point feet), measured from its first row as the clip
/// exporters measure it (the foot is rigid: any row gives the same shape).
fn foot_shape(sim: &Sim) -> Option<FootShape> {
    let mut row = Vec::new();
    sim.row(&mut row);
    FootShape::of_row(&sim.layout(), &row)
}

impl CpgwalkSim {
    /// The handle of a new simulation, with its buffers sized once.
    pub(crate) fn new(sim: Sim) -> CpgwalkSim {
        let columns: Vec<CString> = sim.columns().iter().map(|c| c_string(c)).collect();
        let skeleton = match &sim {
            Sim::Walker { model, .. } => Some(Skeleton::new(&model.body, SkeletonOptions::default()).with_foot(foot_shape(&sim))),
            Sim::Network { .. } => None,
        };
        let joint_names = skeleton.iter().flat_map(|s| s.joints.iter().map(|j| c_string(j.name))).collect();
        let row = Mutex::new(Vec::with_capacity(columns.len()));
        CpgwalkSim { sim, columns, row, skeleton, joint_names, last_error: Mutex::new(CString::default()), record: None }
    }

    /// Keeps `f`'s message for `cpgwalk_sim_last_error`.
    pub(crate) fn remember(&self, f: &Fail) {
        let mut e = self.last_error.lock().unwrap_or_else(|p| p.into_inner());
        *e = c_string(&f.message());
    }

    /// The walker's skeleton, or an error for a network.
    pub(crate) fn skeleton(&self) -> Result<&Skeleton, Fail> {
        self.skeleton.as_ref().ok_or_else(|| Fail::Invalid("this is a network scenario: the skeleton pose belongs to a walker".into()))
    }
}

/// Runs `f` on the handle `sim` (mutably) under the panic guard; a failure's message goes to
/// `err` (if given) and to the handle's last error. Returns the code.
///
/// # Safety
/// `sim` must be NULL or a live handle not used by another thread during the call; `err` NULL
/// or `err_len` writable bytes.
pub(crate) unsafe fn with_mut(sim: *mut CpgwalkSim, err: *mut c_char, err_len: usize, f: impl FnOnce(&mut CpgwalkSim) -> Result<(), Fail>) -> c_int {
    // SAFETY: the caller's contract.
    let r = guard(|| f(unsafe { sim.as_mut() }.ok_or(Fail::Null("sim"))?));
    // SAFETY: as above; the borrow inside `f` has ended.
    unsafe { finish(sim, r, err, err_len) }
}

/// Like [`with_mut`] for the readers, which take the handle as `const`.
///
/// # Safety
/// `sim` must be NULL or a live handle not being changed by another thread during the call;
/// `err` as in [`with_mut`].
pub(crate) unsafe fn with_ref(sim: *const CpgwalkSim, err: *mut c_char, err_len: usize, f: impl FnOnce(&CpgwalkSim) -> Result<(), Fail>) -> c_int {
    // SAFETY: the caller's contract.
    let r = guard(|| f(unsafe { sim.as_ref() }.ok_or(Fail::Null("sim"))?));
    // SAFETY: as above.
    unsafe { finish(sim, r, err, err_len) }
}

/// # Safety
/// As [`with_ref`].
unsafe fn finish(sim: *const CpgwalkSim, r: Result<(), Fail>, err: *mut c_char, err_len: usize) -> c_int {
    match r {
        Ok(()) => crate::CPGWALK_OK,
        Err(f) => {
            // SAFETY: the caller's contract.
            if let Some(s) = unsafe { sim.as_ref() } {
                s.remember(&f);
            }
            // SAFETY: the caller's contract.
            unsafe { write_err(err, err_len, &f.message()) };
            f.code()
        }
    }
}
