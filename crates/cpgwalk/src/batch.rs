//! Many walkers stepped together: their PG networks lane-parallel (SIMD, [`crate::batch_rk4`]),
//! everything else per walker through the walker's own phases.
//!
//! A step of the batch is, for each group of [`LANES`] walkers: [`walker::step_begin`] per
//! walker, the network inputs per walker, one RK4 step of all the group's networks at once
//! (gathered into structure-of-arrays and scattered back), the step count and finiteness
//! check per walker, then [`walker::step_end`] per walker. The batch holds no copy of the
//! walker's logic: whatever the walker's phases become, each walker of a batch runs them, and
//! its state is equal bit for bit to the same walker stepped alone by [`walker::step`]
//! (tests/batch.rs checks it over every terrain kind and both controls).
//!
//! A group whose networks cannot share lanes (an Euler or Hopf network, more than
//! [`MAX_PG`] PGs or [`MAX_LINKS`] links, links that differ, a faulted walker) and the last
//! walkers when fewer than [`LANES`] remain are stepped one by one. `CPGWALK_SIMD=off` in the
//! environment (read by [`Batch::new`]) steps every walker one by one.

use crate::batch_rk4::{Lanes, LANES, MAX_LINKS, MAX_PG};
use crate::integrator;
use crate::model::{Integrator, Model};
use crate::walker::{self, Before, WalkerModel, WalkerState};

/// How the batch steps the networks of its walkers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Simd {
    /// Every walker by [`walker::step`]'s own network step.
    Off,
    /// Groups of [`LANES`] networks at once (the AVX2 build when the CPU has it).
    Lanes,
    /// Groups of [`LANES`] networks at once in the baseline build only (what a CPU without
    /// AVX2 runs: SSE2 on x86-64).
    Baseline,
}

/// The stepper of a batch of walkers. Holds no walker state (the caller owns its walkers),
/// only the lanes' buffers.
#[derive(Clone, Debug)]
pub struct Batch {
    simd: Simd,
    avx2: bool,
    lanes: Box<Lanes>,
}

impl Default for Batch {
    fn default() -> Self {
        Batch::new()
    }
}

impl Batch {
    /// Lanes, unless the environment has `CPGWALK_SIMD=off`.
    pub fn new() -> Batch {
        let off = std::env::var("CPGWALK_SIMD").is_ok_and(|v| v.eq_ignore_ascii_case("off"));
        Batch::with(if off { Simd::Off } else { Simd::Lanes })
    }

    /// A batch that steps as told.
    pub fn with(simd: Simd) -> Batch {
        Batch { simd, avx2: simd == Simd::Lanes && crate::simd::avx2(), lanes: Box::default() }
    }

    /// How this batch steps.
    pub fn simd(&self) -> Simd {
        self.simd
    }

    /// The instruction set of the lanes, for reports: `"avx2"`, `"baseline"` or `"off"`.
    pub fn isa(&self) -> &'static str {
        match (self.simd, self.avx2) {
            (Simd::Off, _) => "off",
            (_, true) => "avx2",
            (_, false) => "baseline",
        }
    }

    /// Advances every walker by one step: walker `i` of `states` with model `models[i]`, or
    /// with `models[0]` for all when `models` has one model. Returns how many walkers had
    /// their networks stepped in lanes. Never allocates, never fails (like
    /// [`walker::step`]); a `models` of another length than 1 or `states.len()` is a
    /// programming error (panics).
    pub fn step(&mut self, models: &[WalkerModel], states: &mut [WalkerState]) -> usize {
        assert!(models.len() == 1 || models.len() == states.len(), "one model, or one per walker");
        let model = |i: usize| if models.len() == 1 { &models[0] } else { &models[i] };
        let mut in_lanes = 0;
        let mut chunks = states.chunks_exact_mut(LANES);
        let mut first = 0;
        for group in &mut chunks {
            let ms: [&WalkerModel; LANES] = std::array::from_fn(|l| model(first + l));
            in_lanes += self.step_group(&ms, group);
            first += LANES;
        }
        for (l, s) in chunks.into_remainder().iter_mut().enumerate() {
            walker::step(model(first + l), s);
        }
        in_lanes
    }

    /// One step of [`LANES`] walkers; returns [`LANES`] when their networks shared lanes.
    fn step_group(&mut self, ms: &[&WalkerModel; LANES], ss: &mut [WalkerState]) -> usize {
        if self.simd == Simd::Off {
            ss.iter_mut().zip(ms).for_each(|(s, m)| walker::step(m, s));
            return 0;
        }
        let mut before: [Option<Before>; LANES] = std::array::from_fn(|_| None);
        for l in 0..LANES {
            before[l] = walker::step_begin(ms[l], &mut ss[l]);
            if before[l].is_some() && !integrator::step_inputs(&ms[l].net, &mut ss[l].net) {
                before[l] = None;
            }
        }
        let shared = before.iter().all(Option::is_some) && (0..LANES).all(|l| fits(&ms[0].net, &ms[l].net, ss[l].net.mixed));
        if shared {
            gather(&mut self.lanes, ms, ss);
            crate::simd::rk4(&mut self.lanes, self.avx2);
            scatter(&self.lanes, ss);
        }
        for l in 0..LANES {
            if let Some(b) = &before[l] {
                let net = &ms[l].net;
                if !shared {
                    integrator::integrate(net, &mut ss[l].net);
                }
                integrator::step_count(net, &mut ss[l].net);
                walker::step_end(ms[l], &mut ss[l], b);
            }
        }
        if shared {
            LANES
        } else {
            0
        }
    }
}

/// Whether network `m` can share lanes with `first`: Matsuoka PGs only (`mixed` false), RK4,
/// within the lanes' sizes, and the same links. A lane of the same model as `first` (a crowd's
/// walkers share one) has its links without comparing them: that compare was 2 % of a wasm
/// crowd step (`memcmp`, docs/performance.md).
fn fits(first: &Model, m: &Model, mixed: bool) -> bool {
    !mixed
        && m.integrator == Integrator::Rk4
        && m.pgs.len() <= MAX_PG
        && m.in_from.len() <= MAX_LINKS
        && (std::ptr::eq(first, m) || (m.in_start == first.in_start && m.in_from == first.in_from))
}

/// The group's networks into the lanes (structure-of-arrays).
fn gather(l: &mut Lanes, ms: &[&WalkerModel; LANES], ss: &[WalkerState]) {
    let net0 = &ms[0].net;
    let n = &mut l.net;
    n.n_pg = net0.pgs.len();
    n.start[..net0.in_start.len()].copy_from_slice(&net0.in_start);
    n.from[..net0.in_from.len()].copy_from_slice(&net0.in_from);
    for lane in 0..LANES {
        let (m, s) = (&ms[lane].net, &ss[lane].net);
        n.dt.0[lane] = m.dt;
        for (j, w) in m.in_w.iter().enumerate() {
            n.w[j].0[lane] = *w;
        }
        for i in 0..n.n_pg {
            let k = s.coeffs[i].lane_values();
            for (c, v) in n.k[i].iter_mut().zip(k) {
                c.0[lane] = v;
            }
            for (y, v) in l.y[i].iter_mut().zip(s.y[i]) {
                y.0[lane] = v;
            }
            n.dist[i].0[lane] = s.dist[i];
        }
    }
}

/// The stepped networks back into each walker.
fn scatter(l: &Lanes, ss: &mut [WalkerState]) {
    for (lane, s) in ss.iter_mut().enumerate() {
        for i in 0..l.net.n_pg {
            for (v, y) in s.net.y[i].iter_mut().zip(&l.y[i]) {
                *v = y.0[lane];
            }
        }
    }
}
