//! What the module keeps besides the C ABI's handles: the crowds (viewer only) in a
//! thread-local registry addressed by a `u32` handle (slot index + 1; 0 means none), the one
//! output buffer strings and files leave in, and the ground outline's point buffer.

use crate::crowd::Crowd;
use std::cell::RefCell;

#[derive(Default)]
/// Every live crowd, by handle (index + 1), and the shared output buffers.
pub(crate) struct Registry {
    pub(crate) crowds: Vec<Option<Crowd>>,
    pub(crate) out: Vec<u8>,
    /// The points of the last `cw_sim_terrain`.
    pub(crate) pts: Vec<f64>,
}

thread_local! {
    static REG: RefCell<Registry> = RefCell::new(Registry::default());
}

pub(crate) fn with<T>(f: impl FnOnce(&mut Registry) -> T) -> T {
    REG.with(|r| f(&mut r.borrow_mut()))
}

impl Registry {
    /// Leaves `s` in the output buffer; returns its length.
    pub(crate) fn say(&mut self, s: &str) -> usize {
        self.out.clear();
        self.out.extend_from_slice(s.as_bytes());
        self.out.len()
    }

    /// The crowd of handle `h`.
    pub(crate) fn crowd(&mut self, h: u32) -> Option<&mut Crowd> {
        self.crowds.get_mut((h as usize).checked_sub(1)?)?.as_mut()
    }
}

/// Puts `v` in the first free slot; returns its handle.
pub(crate) fn insert<T>(slots: &mut Vec<Option<T>>, v: T) -> u32 {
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
