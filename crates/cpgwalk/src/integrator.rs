//! The allocation-free step of a PG network: schedule, disturbances, then RK4 or Euler.

use crate::model::{Integrator, Model};
use crate::oscillator::{self, Coeffs, OMEGA, STATE_LEN, THETA, X1, X2};
use crate::schedule;
use crate::state::{Fault, State};

/// Derivative of the whole network state `y` into `dy`.
#[inline]
fn network_derivative(model: &Model, coeffs: &[Coeffs], dist: &[f64], y: &[f64], dy: &mut [f64]) {
    for (i, pg) in model.pgs.iter().enumerate() {
        let (mut s1, mut s2) = (0.0, 0.0);
        for j in model.in_start[i]..model.in_start[i + 1] {
            let from = model.in_from[j] * STATE_LEN;
            let w = model.in_w[j];
            s1 += w * y[from + X1].max(0.0);
            s2 += w * y[from + X2].max(0.0);
        }
        let s = &y[i * STATE_LEN..(i + 1) * STATE_LEN];
        let f = oscillator::feedback_value(s, pg.feedback, dist[i]);
        oscillator::derivative(&coeffs[i], s, s1, s2, f, &mut dy[i * STATE_LEN..(i + 1) * STATE_LEN]);
    }
}

/// Advances `state` by one time step `model.dt`.
///
/// Never allocates and never fails: parameters were validated by `compile()`. If the state
/// becomes non-finite, [`State::fault`] is set and further calls do nothing.
pub fn step(model: &Model, state: &mut State) {
    if state.fault.is_some() {
        return;
    }
    let n = state.step;
    schedule::apply(model, state, n);
    for (i, d) in state.dist.iter_mut().enumerate() {
        *d = model.disturbance_at(i, n) + state.external[i];
    }
    let dt = model.dt;
    let State { y, coeffs, dist, k, tmp, .. } = state;
    let [k1, k2, k3, k4] = k;
    match model.integrator {
        Integrator::Rk4 => {
            network_derivative(model, coeffs, dist, y, k1);
            axpy(tmp, y, 0.5 * dt, k1);
            network_derivative(model, coeffs, dist, tmp, k2);
            axpy(tmp, y, 0.5 * dt, k2);
            network_derivative(model, coeffs, dist, tmp, k3);
            axpy(tmp, y, dt, k3);
            network_derivative(model, coeffs, dist, tmp, k4);
            let h6 = dt / 6.0;
            for j in 0..y.len() {
                y[j] += h6 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]);
            }
        }
        Integrator::Euler => {
            network_derivative(model, coeffs, dist, y, k1);
            for (yi, ki) in y.chunks_exact_mut(STATE_LEN).zip(k1.chunks_exact(STATE_LEN)) {
                for v in [X1, X2, 2, 3, OMEGA] {
                    yi[v] += dt * ki[v];
                }
                yi[THETA] += dt * yi[OMEGA];
            }
        }
    }
    state.step = n + 1;
    if !state.y.iter().sum::<f64>().is_finite() {
        let bad = state.y.iter().position(|v| !v.is_finite()).unwrap_or_else(|| {
            // Every value finite but the sum overflowed: report the largest one.
            (0..state.y.len()).fold(0, |b, j| if state.y[j].abs() > state.y[b].abs() { j } else { b })
        });
        state.fault = Some(Fault { step: n, t: model.time(n + 1), pg: bad / STATE_LEN, var: bad % STATE_LEN });
    }
}

/// `out = y + h·k`.
#[inline(always)]
fn axpy(out: &mut [f64], y: &[f64], h: f64, k: &[f64]) {
    for ((o, &a), &b) in out.iter_mut().zip(y).zip(k) {
        *o = a + h * b;
    }
}
