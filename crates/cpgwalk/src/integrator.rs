//! The allocation-free step of a PG network: schedule, disturbances, then RK4 or Euler.
//!
//! It knows PGs only through the oscillator seam ([`crate::oscillator`]): coupling outputs,
//! derivatives and the Euler update, whatever the kind.

use crate::model::{Integrator, Model};
use crate::oscillator::{self, Coeffs, STATE_LEN};
use crate::schedule;
use crate::state::{Fault, State};

type Pg = oscillator::State;
type Out = [f64; 2];

/// Derivative of PG `i` of the network state `y`, whose coupling outputs are `out`.
#[inline(always)]
fn pg_derivative(model: &Model, k: &Coeffs, d: f64, y: &[Pg], out: &[Out], i: usize) -> Pg {
    let (mut s1, mut s2) = (0.0, 0.0);
    let starts = &model.in_start[..y.len() + 1];
    let (lo, hi) = (starts[i], starts[i + 1]);
    for (&from, &w) in model.in_from[lo..hi].iter().zip(&model.in_w[lo..hi]) {
        let o = &out[from];
        s1 += w * o[0];
        s2 += w * o[1];
    }
    let f = oscillator::feedback_of(k, &y[i], d);
    let mut ds = [0.0; STATE_LEN];
    oscillator::derivative(k, &y[i], s1, s2, f, &mut ds);
    ds
}

/// Advances `state` by one time step `model.dt`.
///
/// Never allocates and never fails: parameters were validated by `compile()`. If the state
/// becomes non-finite, [`State::fault`] is set and further calls do nothing.
pub fn step(model: &Model, state: &mut State) {
    advance(model, state, true);
}

/// Advances `state` by one step without the schedule and the disturbances, and without
/// counting the step (time stays where it is): a free run of the network, used to bring it
/// onto its limit cycle before t = 0.
pub fn free_step(model: &Model, state: &mut State) {
    let n = state.step;
    advance(model, state, false);
    state.step = n;
}

fn advance(model: &Model, state: &mut State, events: bool) {
    if state.fault.is_some() {
        return;
    }
    let n = state.step;
    inputs(model, state, n, events);
    match model.integrator {
        Integrator::Rk4 => rk4(model, state),
        Integrator::Euler => euler(model, state),
    }
    state.step = n + 1;
    check_finite(model, state, n);
}

/// The inputs held for the step: scheduled parameter values, then the disturbances plus the
/// external input of every PG.
#[inline(always)]
fn inputs(model: &Model, state: &mut State, n: u64, events: bool) {
    if events && !model.schedule.is_empty() {
        schedule::apply(model, state, n);
    }
    if !events || model.disturbances.is_empty() {
        state.dist.copy_from_slice(&state.external);
    } else {
        for (i, d) in state.dist.iter_mut().enumerate() {
            *d = model.disturbance_at(i, n) + state.external[i];
        }
    }
}

/// The coupling outputs of the network state `y` into `out`, when the network has links.
#[inline(always)]
fn outputs(model: &Model, coeffs: &[Coeffs], y: &[Pg], out: &mut [Out]) {
    if !model.in_from.is_empty() {
        oscillator::coupling_outputs(coeffs, y, out);
    }
}

/// One RK4 step. Four stages, each fused with the update it feeds: stage s reads the
/// previous stage's point (all PGs, for the couplings) and writes the next one.
#[inline(always)]
fn rk4(model: &Model, state: &mut State) {
    let dt = model.dt;
    let State { y, coeffs, dist, acc, tmp_a, tmp_b, out, .. } = state;
    // Re-slicing every buffer to the same length lets the compiler drop the bounds checks.
    let n_pg = y.len();
    let (y, acc, tmp_a, tmp_b, out) = (&mut y[..n_pg], &mut acc[..n_pg], &mut tmp_a[..n_pg], &mut tmp_b[..n_pg], &mut out[..n_pg]);
    let (coeffs, dist) = (&coeffs[..n_pg], &dist[..n_pg]);
    let (hh, h6) = (0.5 * dt, dt / 6.0);
    outputs(model, coeffs, y, out);
    for i in 0..n_pg {
        let d = pg_derivative(model, &coeffs[i], dist[i], y, out, i);
        for v in 0..STATE_LEN {
            acc[i][v] = d[v];
            tmp_a[i][v] = y[i][v] + hh * d[v];
        }
    }
    outputs(model, coeffs, tmp_a, out);
    for i in 0..n_pg {
        let d = pg_derivative(model, &coeffs[i], dist[i], tmp_a, out, i);
        for v in 0..STATE_LEN {
            acc[i][v] += 2.0 * d[v];
            tmp_b[i][v] = y[i][v] + hh * d[v];
        }
    }
    outputs(model, coeffs, tmp_b, out);
    for i in 0..n_pg {
        let d = pg_derivative(model, &coeffs[i], dist[i], tmp_b, out, i);
        for v in 0..STATE_LEN {
            acc[i][v] += 2.0 * d[v];
            tmp_a[i][v] = y[i][v] + dt * d[v];
        }
    }
    outputs(model, coeffs, tmp_a, out);
    for i in 0..n_pg {
        let d = pg_derivative(model, &coeffs[i], dist[i], tmp_a, out, i);
        for v in 0..STATE_LEN {
            y[i][v] += h6 * (acc[i][v] + d[v]);
        }
    }
}

/// One semi-implicit Euler step.
#[inline(always)]
fn euler(model: &Model, state: &mut State) {
    let State { y, coeffs, dist, acc, out, .. } = state;
    let n_pg = y.len();
    let (y, acc, out, coeffs, dist) = (&mut y[..n_pg], &mut acc[..n_pg], &mut out[..n_pg], &coeffs[..n_pg], &dist[..n_pg]);
    outputs(model, coeffs, y, out);
    for i in 0..n_pg {
        acc[i] = pg_derivative(model, &coeffs[i], dist[i], y, out, i);
    }
    for (yi, ki) in y.iter_mut().zip(acc.iter()) {
        oscillator::euler_update(yi, ki, model.dt);
    }
}

/// One max-abs pass catches NaN (every comparison with it fails), ±∞ and runaway values;
/// the first bad one sets the fault.
#[inline(always)]
fn check_finite(model: &Model, state: &mut State, n: u64) {
    let mut ok = true;
    for s in state.y.iter() {
        for v in s {
            ok &= v.abs() <= RUNAWAY;
        }
    }
    if !ok {
        let flat = state.y.iter().flat_map(|s| s.iter().copied());
        let bad = flat.clone().position(|v| !(v.abs() <= RUNAWAY)).unwrap_or(0);
        state.fault = Some(Fault { step: n, t: model.time(n + 1), pg: bad / STATE_LEN, var: bad % STATE_LEN });
    }
}

/// Magnitude beyond which a state value counts as a fault: far above anything a valid model
/// reaches (firing rates are bounded by roughly c plus the initial values), so it only
/// catches a run that is diverging, before it turns into ∞ or NaN.
pub const RUNAWAY: f64 = 1e12;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_state_sets_the_fault_and_stops() {
        let (_s, m) = crate::compile_toml("duration = 1.0\n[[oscillator]]\nname = \"a\"\n[[oscillator]]\nname = \"b\"\n").unwrap();
        let mut st = State::new(&m);
        step(&m, &mut st);
        assert!(st.fault.is_none());
        st.y[1][crate::oscillator::THETA] = f64::NAN;
        step(&m, &mut st);
        let f = st.fault.expect("fault");
        assert_eq!((f.pg, f.step), (1, 1));
        let frozen = st.step;
        step(&m, &mut st);
        assert_eq!(st.step, frozen, "a faulted state does not advance");
    }
}
