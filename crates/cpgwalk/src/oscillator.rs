//! The oscillator seam: what the network and the integrators know of a pattern generator
//! (PG), whatever its kind. Each kind lives in its own module ([`crate::matsuoka`],
//! [`crate::hopf`]); this one dispatches to them and adds the joint they all drive.
//!
//! State of one PG: [`STATE_LEN`] slots. The first four belong to the oscillator
//! (Matsuoka: `x1, x2, v1, v2`; Hopf: `x, y` in `x1, x2`, then two unused slots at 0); the
//! last two are the joint, the same for every kind:
//!
//! ```text
//! M·dω/dt = k·(θ_out − θ) − b·ω,  dθ/dt = ω          f = θ (+ disturbance), or 0 without feedback
//! ```
//!
//! Towards the network a PG offers its θ_out and a coupling output `(o1, o2)`: a link of
//! weight `w` adds `w·o1` to the receiver's input `s1` and `w·o2` to `s2`.

use crate::hopf::{self, HopfParams};
use crate::matsuoka;
use crate::params::{Param, PgJointParams};

pub use crate::pg_state::{relu, State, OMEGA, STATE_LEN, THETA, V1, V2, VAR_NAMES, X1, X2};

/// The kind of oscillator of a PG, with the parameters only that kind has (the ones every
/// kind shares, `c` and the joint, are in [`PgJointParams`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Kind {
    /// Matsuoka's two neurons with adaptation (`T1, T2, B, W, c`). The default.
    #[default]
    Matsuoka,
    /// The Hopf normal form: amplitude `c`, its own frequency and convergence rate.
    Hopf(HopfParams),
}

impl Kind {
    /// Every kind's name in scenario files.
    pub const KEYS: [&'static str; 2] = ["matsuoka", "hopf"];

    /// The name used in scenario files (`kind = "…"`).
    pub fn key(&self) -> &'static str {
        match self {
            Kind::Matsuoka => "matsuoka",
            Kind::Hopf(_) => "hopf",
        }
    }

    /// Whether parameter `p` means anything to this kind (the joint's and `c` do to all).
    pub fn has_param(&self, p: Param) -> bool {
        match self {
            Kind::Matsuoka => true,
            Kind::Hopf(_) => matches!(p, Param::C | Param::M | Param::K | Param::Damping),
        }
    }

    /// A bound on the largest |eigenvalue| (1/s) of the oscillator's own variables with
    /// their inputs, for the time step's stability check. `init` is the initial state.
    pub fn rate(&self, p: &PgJointParams, feedback: bool, input_weight: f64, init: &State) -> f64 {
        match self {
            Kind::Matsuoka => matsuoka::neuron_rate(&p.pg, feedback, input_weight),
            Kind::Hopf(h) => hopf::rate(h, &p.pg, feedback, input_weight, init),
        }
    }

    /// The free (no feedback, no coupling) frequency the kind predicts, Hz: Matsuoka's
    /// estimate, or the Hopf oscillator's exact frequency.
    pub fn predicted_frequency_hz(&self, p: &PgJointParams) -> Option<f64> {
        match self {
            Kind::Matsuoka => matsuoka::frequency_hz(&p.pg),
            Kind::Hopf(h) => Some(h.frequency),
        }
    }
}

/// Precomputed coefficients of one PG (reciprocals instead of divisions in the hot loop).
/// Rebuilt from [`PgJointParams`] whenever a schedule changes a parameter. Flat rather than
/// an enum: a network of Matsuoka PGs reads only the first eight values, laid out as before
/// there were kinds, and never the kind (see [`derivative`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coeffs {
    m: matsuoka::Coeffs,
    k_over_m: f64,
    b_over_m: f64,
    /// 1 when the joint angle is fed back, 0 when not.
    fb: f64,
    h: hopf::Coeffs,
    hopf: bool,
}

impl Default for Coeffs {
    fn default() -> Self {
        Coeffs::new(&Kind::Matsuoka, &PgJointParams::default(), true)
    }
}

impl Coeffs {
    /// Coefficients for a PG of this kind with the given parameters.
    pub fn new(kind: &Kind, p: &PgJointParams, feedback: bool) -> Self {
        let (m, h, hopf) = match kind {
            Kind::Matsuoka => (matsuoka::Coeffs::new(&p.pg), hopf::Coeffs::default(), false),
            Kind::Hopf(hp) => (matsuoka::Coeffs::default(), hopf::Coeffs::new(hp, &p.pg), true),
        };
        Coeffs { m, k_over_m: p.joint.k / p.joint.m, b_over_m: p.joint.b / p.joint.m, fb: if feedback { 1.0 } else { 0.0 }, h, hopf }
    }

    /// Whether this is a PG of another kind than Matsuoka.
    pub fn is_other_kind(&self) -> bool {
        self.hopf
    }

    /// A Matsuoka PG's coefficients as the batch's lanes read them ([`crate::batch_rk4`]):
    /// `[1/T1, 1/T2, B, W, c, k/M, b/M, fb]`.
    pub(crate) fn lane_values(&self) -> [f64; 8] {
        let [it1, it2, b, w, c] = self.m.values();
        [it1, it2, b, w, c, self.k_over_m, self.b_over_m, self.fb]
    }
}


/// θ_out of a PG state: the angle its joint follows, rad.
#[inline(always)]
pub fn theta_out(k: &Coeffs, s: &State) -> f64 {
    if k.hopf {
        hopf::theta_out(s)
    } else {
        matsuoka::theta_out(s)
    }
}

/// The coupling output `(o1, o2)` of a PG state. `MIXED = false` promises that every PG of
/// the network is a Matsuoka PG (the integrators then skip the dispatch on the kind).
#[inline(always)]
pub fn coupling_output<const MIXED: bool>(k: &Coeffs, s: &State) -> [f64; 2] {
    if MIXED && k.hopf {
        hopf::coupling_output(s)
    } else {
        matsuoka::coupling_output(s)
    }
}

/// The feedback value `f` seen by the oscillator: the joint angle when `feedback` is on
/// (0 when off), plus the external disturbance `d`.
#[inline(always)]
pub fn feedback_value(s: &[f64], feedback: bool, d: f64) -> f64 {
    (if feedback { s[THETA] } else { 0.0 }) + d
}

/// [`feedback_value`] with the feedback switch taken from the coefficients.
#[inline(always)]
pub fn feedback_of(k: &Coeffs, s: &State, d: f64) -> f64 {
    if k.fb != 0.0 {
        s[THETA] + d
    } else {
        d
    }
}

/// Time derivative of one PG state `s` into `ds`, given the coupling inputs `s1, s2`
/// and the feedback value `f` (see [`feedback_value`]). `MIXED` as in [`coupling_output`].
#[inline(always)]
pub fn derivative<const MIXED: bool>(k: &Coeffs, s: &State, s1: f64, s2: f64, f: f64, ds: &mut State) {
    let out = if MIXED && k.hopf { hopf::neurons(&k.h, s, s1, s2, f, ds) } else { matsuoka::neurons(&k.m, s, s1, s2, f, ds) };
    ds[THETA] = s[OMEGA];
    ds[OMEGA] = k.k_over_m * (out - s[THETA]) - k.b_over_m * s[OMEGA];
}

/// One semi-implicit Euler update of a PG state with its derivative `d`: every variable
/// explicitly, then θ from the new ω.
#[inline(always)]
pub fn euler_update(s: &mut State, d: &State, dt: f64) {
    for v in [X1, X2, V1, V2, OMEGA] {
        s[v] += dt * d[v];
    }
    s[THETA] += dt * s[OMEGA];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joint_is_a_spring_damper_toward_theta_out() {
        let k = Coeffs::new(&Kind::Matsuoka, &PgJointParams::default(), true);
        let s = [0.5, 0.0, 0.0, 0.0, 0.1, 0.2];
        let mut d = [0.0; STATE_LEN];
        derivative::<true>(&k, &s, 0.0, 0.0, 0.0, &mut d);
        assert_eq!(d[THETA], 0.2);
        let expect = (5.0 * (0.5 - 0.1) - 1.0 * 0.2) / 0.2;
        assert!((d[OMEGA] - expect).abs() < 1e-12);
        // A Hopf PG's joint follows x (θ_out) the same way, with x2 (y) < 0 rectified away.
        let h = Coeffs::new(&Kind::Hopf(HopfParams::default()), &PgJointParams::default(), true);
        let s = [0.5, -0.3, 0.0, 0.0, 0.1, 0.2];
        derivative::<true>(&h, &s, 0.0, 0.0, 0.0, &mut d);
        assert!((d[OMEGA] - expect).abs() < 1e-12);
        assert_eq!(theta_out(&h, &s), 0.5);
    }

    #[test]
    fn hopf_takes_only_c_and_the_joint() {
        let h = Kind::Hopf(HopfParams::default());
        let taken: Vec<&str> = Param::ALL.into_iter().filter(|p| h.has_param(*p)).map(|p| p.key()).collect();
        assert_eq!(taken, ["c", "M", "k", "b"]);
        assert!(Param::ALL.into_iter().all(|p| Kind::Matsuoka.has_param(p)));
    }
}
