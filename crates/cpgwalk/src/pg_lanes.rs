//! One network's PGs in lanes: the RK4 step of a network of [`LANES`] Matsuoka PGs, each with
//! the same number of incoming links (the walker's 4-PG network), with
//! every value a [`V`] of one number per PG, so that one SIMD operation does a step's
//! arithmetic for all its PGs at once.
//!
//! The arithmetic is the batch's ([`crate::batch_rk4::neurons`], [`rk4_points`]), operation for
//! operation that of [`crate::integrator`]'s scalar RK4: each PG's coupling inputs are summed
//! from `0.0` over its links in the network's link order, whatever lane the source is in, so
//! the step is equal bit for bit to the scalar one (tested in `integrator.rs`).

use crate::batch_rk4::{neurons, rk4_points, Derivative, LANES, V};
use crate::oscillator::{Coeffs, STATE_LEN, X1, X2};

/// The PG states of a network the lanes take.
pub(crate) type Pgs4 = [[f64; STATE_LEN]; LANES];

/// Most incoming links per PG the lanes take.
const MAX_SLOTS: usize = 4;

/// A network's links as the lanes read them: the `k`-th incoming link of PG `i` comes from the
/// PG `j` whose `sel[k][j]` is 1 in lane `i` (0 in the others), with weight `w[k]` in lane `i`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PgLanes {
    n_pg: usize,
    slots: usize,
    sel: [[V; LANES]; MAX_SLOTS],
    w: [V; MAX_SLOTS],
}

impl PgLanes {
    /// The layout of a network of `n_pg` PGs with the incoming links of PG `i` at
    /// `start[i]..start[i + 1]` of `from` (source PG) and `w` (weight); `None` when it does not
    /// fit the lanes (other than [`LANES`] PGs, more than [`MAX_SLOTS`] links into a PG, or PGs
    /// with different numbers of incoming links).
    pub(crate) fn new(n_pg: usize, start: &[usize], from: &[usize], w: &[f64]) -> Option<PgLanes> {
        if n_pg != LANES || start.len() != n_pg + 1 {
            return None;
        }
        let slots = start[1] - start[0];
        if slots > MAX_SLOTS || (0..n_pg).any(|i| start[i + 1] - start[i] != slots) {
            return None;
        }
        let mut p = PgLanes { n_pg, slots, sel: [[V::default(); LANES]; MAX_SLOTS], w: [V::default(); MAX_SLOTS] };
        for i in 0..n_pg {
            for k in 0..slots {
                p.sel[k][from[start[i] + k]].0[i] = 1.0;
                p.w[k].0[i] = w[start[i] + k];
            }
        }
        Some(p)
    }
}

/// Per lane `i`: lane `j` of `x` where `sel[j]` is 1 in lane `i`, as `Σ_j sel[j]·x_j`: exact,
/// for `x` finite and ≥ 0 (coupling outputs): the one term `1·x_j` plus `+0`s. (A shuffle by
/// indices known only at run time is scalar code; this is a few SIMD operations.) An infinite
/// output would give NaN in the other lanes, but a step starts from states within
/// [`crate::integrator::RUNAWAY`] (1e12) and its stages stay far from overflow.
#[inline(always)]
fn pick(x: V, sel: &[V; LANES]) -> V {
    let mut r = sel[0] * V::splat(x.0[0]);
    for j in 1..LANES {
        r = r + sel[j] * V::splat(x.0[j]);
    }
    r
}

/// What the derivative of the PGs in lanes reads: the links, and the PGs' coefficients and
/// disturbances per lane.
struct Pgs<'a> {
    links: &'a PgLanes,
    k: [V; 8],
    dist: V,
}

impl Derivative<1> for Pgs<'_> {
    #[inline(always)]
    fn at(&self, q: &[[V; STATE_LEN]; 1], _: usize) -> [V; STATE_LEN] {
        let p = self.links;
        let (o1, o2) = (q[0][X1].relu(), q[0][X2].relu());
        let (mut s1, mut s2) = (V::splat(0.0), V::splat(0.0));
        for j in 0..p.slots.min(MAX_SLOTS) {
            s1 = s1 + p.w[j] * pick(o1, &p.sel[j]);
            s2 = s2 + p.w[j] * pick(o2, &p.sel[j]);
        }
        neurons(&self.k, &q[0], self.dist, s1, s2)
    }
}

/// One RK4 step with time step `dt` of the PG states `y` (their coefficients `coeffs`, their
/// disturbances plus external inputs `dist`), the network's links laid out in `p`.
#[inline(always)]
pub(crate) fn rk4(p: &PgLanes, dt: f64, y: &mut Pgs4, coeffs: &[Coeffs; LANES], dist: &[f64; LANES]) {
    let k4 = coeffs.map(|c| c.lane_values());
    let mut pt = [std::array::from_fn(|v| V(std::array::from_fn(|i| y[i][v])))];
    let pgs = Pgs { links: p, k: std::array::from_fn(|c| V(std::array::from_fn(|i| k4[i][c]))), dist: V(*dist) };
    let [mut acc, mut a, mut b] = [[[V::default(); STATE_LEN]; 1]; 3];
    // In memory (`black_box`), not split into scalars: the compiler then keeps every value a
    // SIMD register of the lanes (measured: 40 % fewer instructions).
    use std::hint::black_box as memory;
    rk4_points(memory(&mut pt), [memory(&mut acc), memory(&mut a), memory(&mut b)], 1, V::splat(dt), memory(&pgs));
    *y = std::array::from_fn(|i| std::array::from_fn(|v| pt[0][v].0[i]));
}
