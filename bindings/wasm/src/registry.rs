//! Handles: every simulation and crowd lives in a thread-local registry, addressed by a `u32`
//! handle (slot index + 1; 0 means none), with the one output buffer strings and files leave in.

use crate::crowd::Crowd;
use crate::sim::Entry;
use std::cell::RefCell;

#[derive(Default)]
/// Every live simulation and crowd, by handle (index + 1), and the shared output buffer.
pub(crate) struct Registry {
    pub(crate) sims: Vec<Option<Entry>>,
    pub(crate) crowds: Vec<Option<Crowd>>,
    pub(crate) out: Vec<u8>,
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

    /// The simulation of handle `h`.
    pub(crate) fn sim(&mut self, h: u32) -> Option<&mut Entry> {
        self.sims.get_mut((h as usize).checked_sub(1)?)?.as_mut()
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

/// Runs a fallible operation on a sim: 0 on success; 1 with the message in the output buffer.
pub(crate) fn fallible(h: u32, f: impl FnOnce(&mut Entry) -> Result<(), String>) -> u32 {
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
