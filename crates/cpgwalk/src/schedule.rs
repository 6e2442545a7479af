//! Applying timed parameter changes (steps and linear ramps) at the start of a step.
//!
//! A slot starts at its `at_step`, remembering the value the parameter had then; during its
//! ramp the value moves linearly to the target; a step change (`ramp_steps = 0`) applies at
//! once. A slot that starts on the same PG and parameter as an earlier, still-running slot
//! takes over from it (the earlier one stops).

use crate::model::Model;
use crate::state::{State, ACTIVE, DONE, PENDING};

/// Advances the schedule to step `n` (called by `step` before integrating).
///
/// Running slots move first, so a slot starting now records the value the parameter has at
/// this very step (for example, the current point of a ramp it takes over from).
pub(crate) fn apply(model: &Model, state: &mut State, n: u64) {
    let slots = &model.schedule;
    for s in state.active_lo..state.next_slot {
        if state.slot_status[s] == ACTIVE {
            advance(model, state, s, n);
        }
    }
    while state.next_slot < slots.len() && slots[state.next_slot].at_step <= n {
        let s = state.next_slot;
        let slot = slots[s];
        for e in state.active_lo..s {
            if state.slot_status[e] == ACTIVE && slots[e].pg == slot.pg && slots[e].param == slot.param {
                state.slot_status[e] = DONE;
            }
        }
        state.slot_start[s] = state.params[slot.pg].get(slot.param);
        state.slot_status[s] = ACTIVE;
        state.next_slot += 1;
        advance(model, state, s, n);
    }
    while state.active_lo < state.next_slot && state.slot_status[state.active_lo] == DONE {
        state.active_lo += 1;
    }
    debug_assert!(state.slot_status[state.next_slot..].iter().all(|&s| s == PENDING));
}

/// Writes the value of running slot `s` at step `n`; a slot that has reached its end is done.
fn advance(model: &Model, state: &mut State, s: usize, n: u64) {
    let slot = model.schedule[s];
    let elapsed = n.saturating_sub(slot.at_step);
    let v = if elapsed >= slot.ramp_steps {
        state.slot_status[s] = DONE;
        slot.value
    } else {
        let u = elapsed as f64 / slot.ramp_steps as f64;
        state.slot_start[s] + (slot.value - state.slot_start[s]) * u
    };
    state.write_param(slot.pg, slot.param, v);
}

/// A live change of `param` of PG `pg` takes over from a running slot of the same PG and
/// parameter (that slot stops), as a step-change slot starting now would.
pub(crate) fn take_over(model: &Model, state: &mut State, pg: usize, param: crate::params::Param) {
    for s in state.active_lo..state.next_slot {
        let slot = model.schedule[s];
        if state.slot_status[s] == ACTIVE && slot.pg == pg && slot.param == param {
            state.slot_status[s] = DONE;
        }
    }
}
