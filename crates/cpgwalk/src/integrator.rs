//! The allocation-free step of a PG network: schedule, disturbances, then RK4 or Euler.
//!
//! It knows PGs only through the oscillator seam ([`crate::oscillator`]): coupling outputs,
//! derivatives and the Euler update, whatever the kind. It is compiled twice: for networks of
//! Matsuoka PGs only (no dispatch on the kind, the same code as before there were kinds) and
//! for mixed ones.

use crate::model::{Integrator, Model};
use crate::oscillator::{self, Coeffs, STATE_LEN};
use crate::schedule;
use crate::state::{Fault, State};

type Pg = oscillator::State;

/// Derivative of PG `i` of the network state `y`. `MIXED = false`: every PG is a Matsuoka PG
/// (see [`oscillator::coupling_output`]).
#[inline(always)]
fn pg_derivative<const MIXED: bool>(model: &Model, coeffs: &[Coeffs], d: f64, y: &[Pg], i: usize) -> Pg {
    let k = &coeffs[i];
    let (mut s1, mut s2) = (0.0, 0.0);
    let starts = &model.in_start[..y.len() + 1];
    let (lo, hi) = (starts[i], starts[i + 1]);
    for (&from, &w) in model.in_from[lo..hi].iter().zip(&model.in_w[lo..hi]) {
        // Matsuoka only: the source's kind is known, its coefficients are not even looked up.
        let o = if MIXED { oscillator::coupling_output::<true>(&coeffs[from], &y[from]) } else { oscillator::coupling_output::<false>(k, &y[from]) };
        s1 += w * o[0];
        s2 += w * o[1];
    }
    let f = oscillator::feedback_of(k, &y[i], d);
    let mut ds = [0.0; STATE_LEN];
    oscillator::derivative::<MIXED>(k, &y[i], s1, s2, f, &mut ds);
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
    integrate(model, state);
    state.step = n + 1;
    check_finite(model, state, n);
}

/// The first part of [`step`] for the batch ([`crate::batch`]): the inputs of the step
/// (schedule, disturbances). Returns whether the state is to be integrated (not faulted).
pub(crate) fn step_inputs(model: &Model, state: &mut State) -> bool {
    if state.fault.is_some() {
        return false;
    }
    inputs(model, state, state.step, true);
    true
}

/// The last part of [`step`] for the batch: the step counted and the finiteness check, after
/// [`step_inputs`] and the integration (by [`integrate`] or the batch's lanes).
pub(crate) fn step_count(model: &Model, state: &mut State) {
    let n = state.step;
    state.step = n + 1;
    check_finite(model, state, n);
}

/// Whether networks that fit are stepped with their PGs in lanes: where the target has SIMD
/// registers (x86-64: SSE2, AVX2 at run time; aarch64: NEON; wasm with `+simd128`). Without
/// them the lanes are plain scalar code with a gather and a scatter more: the results are the
/// same bits either way. `CPGWALK_SIMD=off` turns them off ([`crate::simd::forced_off`]).
const PG_LANES: bool = cfg!(any(target_arch = "x86_64", target_arch = "aarch64", target_feature = "simd128"));

/// The state's PGs, coefficients and inputs as the PG lanes take them (`None`: not
/// [`crate::batch_rk4::LANES`] PGs, which a network whose links fit the lanes always has).
#[allow(clippy::type_complexity)]
fn pgs_in_lanes(state: &mut State) -> Option<(&mut crate::pg_lanes::Pgs4, &[Coeffs; 4], &[f64; 4])> {
    Some(((&mut state.y[..]).try_into().ok()?, (&state.coeffs[..]).try_into().ok()?, (&state.dist[..]).try_into().ok()?))
}

/// The integration of one step with the inputs held (the middle part of [`step`]).
pub(crate) fn integrate(model: &Model, state: &mut State) {
    // A network of Matsuoka PGs only (every shipped one but hopf_pair) runs code without the
    // dispatch on the kind.
    match (model.integrator, state.mixed, &model.pg_lanes) {
        // A network that fits the lanes (the walker's): all its PGs at once (`pg_lanes.rs`).
        (Integrator::Rk4, false, Some(p)) if PG_LANES && !crate::simd::forced_off() => match pgs_in_lanes(state) {
            Some((y, coeffs, dist)) => crate::simd::rk4_pgs(p, model.dt, y, coeffs, dist, crate::simd::avx2()),
            None => rk4::<false>(model, state),
        },
        (Integrator::Rk4, false, _) => rk4::<false>(model, state),
        (Integrator::Rk4, true, _) => rk4::<true>(model, state),
        (Integrator::Euler, false, _) => euler::<false>(model, state),
        (Integrator::Euler, true, _) => euler::<true>(model, state),
    }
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

/// One RK4 step. Four stages, each fused with the update it feeds: stage s reads the
/// previous stage's point (all PGs, for the couplings) and writes the next one.
#[inline(always)]
fn rk4<const MIXED: bool>(model: &Model, state: &mut State) {
    let dt = model.dt;
    let State { y, coeffs, dist, acc, tmp_a, tmp_b, .. } = state;
    // Re-slicing every buffer to the same length lets the compiler drop the bounds checks.
    let n_pg = y.len();
    let (y, acc, tmp_a, tmp_b) = (&mut y[..n_pg], &mut acc[..n_pg], &mut tmp_a[..n_pg], &mut tmp_b[..n_pg]);
    let (coeffs, dist) = (&coeffs[..n_pg], &dist[..n_pg]);
    let (hh, h6) = (0.5 * dt, dt / 6.0);
    for i in 0..n_pg {
        let d = pg_derivative::<MIXED>(model, coeffs, dist[i], y, i);
        for v in 0..STATE_LEN {
            acc[i][v] = d[v];
            tmp_a[i][v] = y[i][v] + hh * d[v];
        }
    }
    for i in 0..n_pg {
        let d = pg_derivative::<MIXED>(model, coeffs, dist[i], tmp_a, i);
        for v in 0..STATE_LEN {
            acc[i][v] += 2.0 * d[v];
            tmp_b[i][v] = y[i][v] + hh * d[v];
        }
    }
    for i in 0..n_pg {
        let d = pg_derivative::<MIXED>(model, coeffs, dist[i], tmp_b, i);
        for v in 0..STATE_LEN {
            acc[i][v] += 2.0 * d[v];
            tmp_a[i][v] = y[i][v] + dt * d[v];
        }
    }
    for i in 0..n_pg {
        let d = pg_derivative::<MIXED>(model, coeffs, dist[i], tmp_a, i);
        for v in 0..STATE_LEN {
            y[i][v] += h6 * (acc[i][v] + d[v]);
        }
    }
}

/// One semi-implicit Euler step.
#[inline(always)]
fn euler<const MIXED: bool>(model: &Model, state: &mut State) {
    let State { y, coeffs, dist, acc, .. } = state;
    let n_pg = y.len();
    let (y, acc, coeffs, dist) = (&mut y[..n_pg], &mut acc[..n_pg], &coeffs[..n_pg], &dist[..n_pg]);
    for i in 0..n_pg {
        acc[i] = pg_derivative::<MIXED>(model, coeffs, dist[i], y, i);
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
    use proptest::prelude::*;

    /// A network of `n` PGs (c, k and feedback per PG), each linked to the next ones of
    /// `links` (weights `w`), in the scenario format.
    fn network(pgs: &[(f64, f64, bool)], links: &[(usize, usize, f64)]) -> Model {
        let mut text = String::from("duration = 1.0\n");
        for (i, (c, k, fb)) in pgs.iter().enumerate() {
            text += &format!("[[oscillator]]\nname = \"p{i}\"\nc = {c}\nfeedback = {fb}\njoint = {{ k = {k} }}\n");
        }
        for (from, to, w) in links {
            text += &format!("[[coupling]]\nfrom = \"p{from}\"\nto = \"p{to}\"\nw = {w}\n");
        }
        crate::compile_toml(&text).unwrap().1
    }

    /// One RK4 step of `y` (inputs `dist`) by the scalar code, the baseline build of the PG
    /// lanes and the build [`crate::simd`] picks (AVX2 where the CPU has it), as bits.
    fn three_ways(m: &Model, y: &[[f64; STATE_LEN]], dist: &[f64]) -> [Vec<u64>; 3] {
        let lanes = m.pg_lanes.as_ref().expect("the network fits the lanes");
        let mut st = State::new(m);
        st.y.copy_from_slice(y);
        st.dist.copy_from_slice(dist);
        let mut scalar = st.clone();
        rk4::<false>(m, &mut scalar);
        let mut base = st.clone();
        let (y, coeffs, dist) = pgs_in_lanes(&mut base).unwrap();
        crate::pg_lanes::rk4(lanes, m.dt, y, coeffs, dist);
        let (y, coeffs, dist) = pgs_in_lanes(&mut st).unwrap();
        crate::simd::rk4_pgs(lanes, m.dt, y, coeffs, dist, true);
        [scalar, base, st].map(|s| s.y.iter().flatten().map(|v| v.to_bits()).collect())
    }

    proptest! {
        #[test]
        fn the_pgs_in_lanes_step_equal_the_scalar_step_bit_for_bit(
            y in proptest::collection::vec(-3.0..3.0f64, 4 * STATE_LEN),
            dist in proptest::collection::vec(-1.0..1.0f64, 4),
            w in proptest::collection::vec(-3.0..0.5f64, 8),
            pgs in proptest::collection::vec((0.2..3.0f64, 1.0..15.0f64, any::<bool>()), 4),
        ) {
            let y: Vec<[f64; STATE_LEN]> = y.chunks(STATE_LEN).map(|c| c.try_into().unwrap()).collect();
            // The walker's links (hips, shoulders, each side: two into every PG), a one-way
            // ring (one into each, from the next lane), two pairs, and no links.
            let biped = [(0, 1, w[0]), (1, 0, w[1]), (2, 3, w[2]), (3, 2, w[3]), (0, 2, w[4]), (2, 0, w[5]), (1, 3, w[6]), (3, 1, w[7])];
            let ring = [(1, 0, w[0]), (2, 1, w[1]), (3, 2, w[2]), (0, 3, w[3])];
            for (name, links) in [("biped", &biped[..]), ("ring", &ring[..]), ("pairs", &biped[..4]), ("alone", &[][..])] {
                let m = network(&pgs, links);
                let [scalar, base, picked] = three_ways(&m, &y, &dist);
                prop_assert_eq!(&scalar, &base, "{}, baseline", name);
                prop_assert_eq!(&scalar, &picked, "{}, AVX2 if present", name);
            }
        }
    }

    #[test]
    fn networks_the_pg_lanes_cannot_take_are_left_to_the_scalar_step() {
        let p = (1.0, 5.0, true);
        // Five PGs, three; PGs with different numbers of incoming links.
        assert!(network(&[p; 5], &[]).pg_lanes.is_none());
        assert!(network(&[p; 3], &[]).pg_lanes.is_none());
        assert!(network(&[p; 4], &[(0, 1, -1.0)]).pg_lanes.is_none());
        assert!(network(&[p; 4], &[(0, 1, -1.0), (1, 0, -1.0), (2, 3, -1.0), (3, 2, -1.0)]).pg_lanes.is_some());
    }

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
