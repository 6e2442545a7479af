//! The batch's numeric core: one RK4 step of [`LANES`] networks of Matsuoka PGs at once, in
//! structure-of-arrays layout (every value a [`V`] of one number per lane).
//!
//! It is the same arithmetic as [`crate::integrator`]'s RK4 with
//! [`crate::oscillator::derivative`] and [`crate::matsuoka::neurons`], operation for
//! operation in the same order (no fused multiply-add: Rust never contracts `a * b + c`), so
//! each lane is equal bit for bit to the network stepped alone. Element-wise IEEE operations
//! on a fixed-size array are what the compiler turns into SIMD instructions: SSE2 in the
//! baseline build, AVX2 in the build [`crate::simd`] calls after checking the CPU, SIMD128 in
//! a wasm build with `+simd128`.

use crate::oscillator::{OMEGA, STATE_LEN, THETA, V1, V2, X1, X2};
use std::ops::{Add, Mul, Neg, Sub};

/// Walkers stepped together.
pub(crate) const LANES: usize = 4;
/// Most PGs in a network the lanes take (the walker's network has 4).
pub(crate) const MAX_PG: usize = 4;
/// Most links in a network the lanes take.
pub(crate) const MAX_LINKS: usize = 16;

/// One number per lane.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(32))]
pub(crate) struct V(pub [f64; LANES]);

impl V {
    #[inline(always)]
    pub(crate) fn map2(self, o: V, f: impl Fn(f64, f64) -> f64) -> V {
        let mut r = [0.0; LANES];
        for l in 0..LANES {
            r[l] = f(self.0[l], o.0[l]);
        }
        V(r)
    }

    #[inline(always)]
    pub(crate) fn splat(x: f64) -> V {
        V([x; LANES])
    }

    /// [`crate::oscillator::relu`] per lane.
    #[inline(always)]
    pub(crate) fn relu(self) -> V {
        self.map2(self, |x, _| if x > 0.0 { x } else { 0.0 })
    }

    /// Per lane: `a` where `self` is not 0, else `b`.
    #[inline(always)]
    fn select(self, a: V, b: V) -> V {
        let mut r = [0.0; LANES];
        for l in 0..LANES {
            r[l] = if self.0[l] != 0.0 { a.0[l] } else { b.0[l] };
        }
        V(r)
    }
}

impl Add for V {
    type Output = V;
    #[inline(always)]
    fn add(self, o: V) -> V {
        self.map2(o, |a, b| a + b)
    }
}

impl Sub for V {
    type Output = V;
    #[inline(always)]
    fn sub(self, o: V) -> V {
        self.map2(o, |a, b| a - b)
    }
}

impl Mul for V {
    type Output = V;
    #[inline(always)]
    fn mul(self, o: V) -> V {
        self.map2(o, |a, b| a * b)
    }
}

impl Neg for V {
    type Output = V;
    #[inline(always)]
    fn neg(self) -> V {
        self.map2(self, |a, _| -a)
    }
}

/// Index of each coefficient in [`Lanes::k`] (the order of
/// [`crate::oscillator::Coeffs::lane_values`]).
const IT1: usize = 0;
const IT2: usize = 1;
const B: usize = 2;
const W: usize = 3;
const C: usize = 4;
const KM: usize = 5;
const BM: usize = 6;
const FB: usize = 7;

/// A network state per lane.
pub(crate) type Point = [[V; STATE_LEN]; MAX_PG];

/// The networks of [`LANES`] walkers, gathered for one RK4 step: their states and what
/// drives them.
#[derive(Clone, Debug, Default)]
pub(crate) struct Lanes {
    /// PG states.
    pub y: Point,
    /// Everything but the states.
    pub net: Net,
    /// RK4 scratch: the weighted sum of the stage derivatives and two stage points (kept
    /// here so that a step does not clear them).
    acc: Point,
    a: Point,
    b: Point,
}

/// Every lane's network has the same links (`start`, `from`); weights, coefficients, inputs
/// and `dt` are per lane.
#[derive(Clone, Debug, Default)]
pub(crate) struct Net {
    /// Coefficients of each PG ([`crate::oscillator::Coeffs::lane_values`]).
    pub k: [[V; 8]; MAX_PG],
    /// Disturbance plus external input of each PG during the step.
    pub dist: [V; MAX_PG],
    /// Weight of each link.
    pub w: [V; MAX_LINKS],
    /// Source PG of each link (links into PG `i` are `start[i]..start[i + 1]`).
    pub from: [usize; MAX_LINKS],
    /// Start of each PG's incoming links.
    pub start: [usize; MAX_PG + 1],
    /// Number of PGs.
    pub n_pg: usize,
    /// Time step, s.
    pub dt: V,
}

/// The derivative of PG entry `i` at a point of `N` PG entries: what [`rk4_points`] steps.
/// (A trait, not a closure, so that it is inlined into the AVX2 build of its caller.)
pub(crate) trait Derivative<const N: usize> {
    /// The derivative of entry `i` at `p`.
    fn at(&self, p: &[[V; STATE_LEN]; N], i: usize) -> [V; STATE_LEN];
}

impl Derivative<MAX_PG> for Net {
    /// Derivative of PG `i` at the point `p` (see `pg_derivative` in [`crate::integrator`]).
    #[inline(always)]
    fn at(&self, p: &Point, i: usize) -> [V; STATE_LEN] {
        let (mut s1, mut s2) = (V::splat(0.0), V::splat(0.0));
        for j in self.start[i]..self.start[i + 1] {
            let from = &p[self.from[j]];
            s1 = s1 + self.w[j] * from[X1].relu();
            s2 = s2 + self.w[j] * from[X2].relu();
        }
        neurons(&self.k[i], &p[i], self.dist[i], s1, s2)
    }
}

/// The derivative of Matsuoka PG states `s` (coefficients `k`, disturbance `dist`, coupling
/// inputs `s1`, `s2`): [`crate::oscillator::feedback_of`], [`crate::matsuoka::neurons`] and
/// the joint of [`crate::oscillator::derivative`], per lane. The one copy of this arithmetic
/// for lanes of walkers (this module) and lanes of one network's PGs ([`crate::pg_lanes`]).
#[inline(always)]
pub(crate) fn neurons(k: &[V; 8], s: &[V; STATE_LEN], dist: V, s1: V, s2: V) -> [V; STATE_LEN] {
    let f = k[FB].select(s[THETA] + dist, dist);
    let (y1, y2, f_pos, f_neg) = (s[X1].relu(), s[X2].relu(), f.relu(), (-f).relu());
    let mut ds = [V::default(); STATE_LEN];
    ds[X1] = ((k[C] + s1 - s[X1]) - (k[B] * s[V1] + (k[W] * y2 + f_pos))) * k[IT1];
    ds[X2] = ((k[C] + s2 - s[X2]) - (k[B] * s[V2] + (k[W] * y1 + f_neg))) * k[IT1];
    ds[V1] = (y1 - s[V1]) * k[IT2];
    ds[V2] = (y2 - s[V2]) * k[IT2];
    let out = y1 - y2;
    ds[THETA] = s[OMEGA];
    ds[OMEGA] = k[KM] * (out - s[THETA]) - k[BM] * s[OMEGA];
    ds
}

/// One RK4 step of every lane (see `rk4` in [`crate::integrator`]: the same four stages).
#[inline(always)]
pub(crate) fn rk4(l: &mut Lanes) {
    let Lanes { y, net, acc, a, b } = l;
    let n = net.n_pg.min(MAX_PG);
    let dt = net.dt;
    rk4_points(y, [acc, a, b], n, dt, &*net);
}

/// One RK4 step of the first `n` PG entries of `y` with time step `dt` (per lane) and derivative
/// `deriv`; `scratch` holds the weighted sum of
/// the stage derivatives and two stage points. The four stages of `rk4` in
/// [`crate::integrator`], operation for operation.
#[inline(always)]
pub(crate) fn rk4_points<const N: usize>(y: &mut [[V; STATE_LEN]; N], scratch: [&mut [[V; STATE_LEN]; N]; 3], n: usize, dt: V, deriv: &impl Derivative<N>) {
    let [acc, a, b] = scratch;
    let n = n.min(N);
    let (hh, h6) = (V::splat(0.5) * dt, dt.map2(dt, |d, _| d / 6.0));
    let two = V::splat(2.0);
    for i in 0..n {
        let d = deriv.at(y, i);
        for v in 0..STATE_LEN {
            acc[i][v] = d[v];
            a[i][v] = y[i][v] + hh * d[v];
        }
    }
    for i in 0..n {
        let d = deriv.at(a, i);
        for v in 0..STATE_LEN {
            acc[i][v] = acc[i][v] + two * d[v];
            b[i][v] = y[i][v] + hh * d[v];
        }
    }
    for i in 0..n {
        let d = deriv.at(b, i);
        for v in 0..STATE_LEN {
            acc[i][v] = acc[i][v] + two * d[v];
            a[i][v] = y[i][v] + dt * d[v];
        }
    }
    for i in 0..n {
        let d = deriv.at(a, i);
        for v in 0..STATE_LEN {
            y[i][v] = y[i][v] + h6 * (acc[i][v] + d[v]);
        }
    }
}
