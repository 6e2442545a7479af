//! The Hopf oscillator: the normal form of a supercritical Hopf bifurcation, a limit cycle
//! of known amplitude and frequency (see `docs/oscillators.md`).
//!
//! Its two variables sit in state slots `x1` (= x, the output) and `x2` (= y, the
//! quadrature); slots `v1, v2` stay 0:
//!
//! ```text
//! dx/dt = α·(μ − r²)·x − ω·y + (s1 − s2) − f        r² = x² + y²,  μ = c²
//! dy/dt = α·(μ − r²)·y + ω·x                         ω = 2π·frequency
//! θ_out = x
//! ```
//!
//! Without inputs (`s1 = s2 = f = 0`) every start but the origin converges to the circle
//! `r = c` (radial rate `2αc²`), travelled at exactly `frequency` Hz: θ_out = c·cos(ωt + φ).
//!
//! Its coupling output is `(max(x, 0), max(−x, 0))`, the two rectified halves of θ_out, so
//! that a receiving PG of either kind sees it as it would a Matsuoka PG with the same θ_out;
//! and it takes `s1 − s2` (= Σ w·θ_out of its sources) into `dx/dt`.

use crate::pg_state::{relu, State, V1, V2, X1, X2};
use crate::params::PgParams;

/// Allowed range of `frequency`, Hz.
pub const FREQUENCY_RANGE: (f64, f64) = (0.01, 20.0);
/// Allowed range of `rate` (α), 1/(rad²·s).
pub const RATE_RANGE: (f64, f64) = (0.01, 1000.0);

/// The Hopf oscillator's own parameters (its amplitude is the PG's `c`, rad).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HopfParams {
    /// Frequency of the limit cycle, Hz (ω = 2π·frequency). Default 1.0 Hz.
    pub frequency: f64,
    /// Convergence rate α onto the limit cycle, 1/(rad²·s): an amplitude error decays as
    /// `exp(−2·α·c²·t)`. Default 10.
    pub rate: f64,
}

impl Default for HopfParams {
    fn default() -> Self {
        Self::REFERENCE
    }
}

impl HopfParams {
    /// The defaults: 1 Hz, α = 10.
    pub const REFERENCE: HopfParams = HopfParams { frequency: 1.0, rate: 10.0 };
}

/// Precomputed coefficients.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Coeffs {
    alpha: f64,
    mu: f64,
    omega: f64,
}

impl Coeffs {
    /// Coefficients for the Hopf parameters and the PG's `c` (the amplitude).
    pub fn new(h: &HopfParams, p: &PgParams) -> Self {
        Coeffs { alpha: h.rate, mu: p.c * p.c, omega: 2.0 * std::f64::consts::PI * h.frequency }
    }
}

/// θ_out = x.
#[inline(always)]
pub fn theta_out(s: &State) -> f64 {
    s[X1]
}

/// The coupling output `(max(x, 0), max(−x, 0))`.
#[inline(always)]
pub fn coupling_output(s: &State) -> [f64; 2] {
    [relu(s[X1]), relu(-s[X1])]
}

/// Time derivatives of `x, y` (and 0 for the unused slots) into `ds`, given the coupling
/// inputs `s1, s2` and the feedback value `f`. Returns θ_out.
#[inline(always)]
pub fn neurons(k: &Coeffs, s: &State, s1: f64, s2: f64, f: f64, ds: &mut State) -> f64 {
    let (x, y) = (s[X1], s[X2]);
    let g = k.alpha * (k.mu - (x * x + y * y));
    ds[X1] = g * x - k.omega * y + (s1 - s2) - f;
    ds[X2] = g * y + k.omega * x;
    ds[V1] = 0.0;
    ds[V2] = 0.0;
    x
}

/// Largest |eigenvalue| (1/s) of the `x, y` block with its inputs, bounded by Gershgorin's
/// theorem over the disc `r² ≤ R²`, `R² = max(c², r0²)` (`r0` the initial radius): the row sums
/// are at most `α·(4R² − c²) + ω + [feedback] + Σ|w_in|`.
pub fn rate(h: &HopfParams, p: &PgParams, feedback: bool, input_weight: f64, init: &State) -> f64 {
    let mu = p.c * p.c;
    let r2 = mu.max(init[X1] * init[X1] + init[X2] * init[X2]);
    let fb = if feedback { 1.0 } else { 0.0 };
    h.rate * (4.0 * r2 - mu) + 2.0 * std::f64::consts::PI * h.frequency + fb + input_weight
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_circle_of_radius_c_is_travelled_at_omega() {
        let p = PgParams { c: 0.5, ..PgParams::default() };
        let h = HopfParams { frequency: 2.0, rate: 3.0 };
        let k = Coeffs::new(&h, &p);
        let w = 2.0 * std::f64::consts::PI * 2.0;
        for a in [0.0, 0.7, 2.0, 4.5] {
            let s = [0.5 * f64::cos(a), 0.5 * f64::sin(a), 0.0, 0.0, 0.0, 0.0];
            let mut ds = [9.0; 6];
            let out = neurons(&k, &s, 0.0, 0.0, 0.0, &mut ds);
            assert_eq!(out, s[X1]);
            // On the circle the flow is a pure rotation: (−ω·y, ω·x).
            assert!((ds[X1] + w * s[X2]).abs() < 1e-12 && (ds[X2] - w * s[X1]).abs() < 1e-12, "{ds:?}");
            assert_eq!((ds[V1], ds[V2]), (0.0, 0.0));
        }
        // Inside the circle the radius grows, outside it shrinks.
        let mut ds = [0.0; 6];
        neurons(&k, &[0.2, 0.0, 0.0, 0.0, 0.0, 0.0], 0.0, 0.0, 0.0, &mut ds);
        assert!(ds[X1] > 0.0);
        neurons(&k, &[0.8, 0.0, 0.0, 0.0, 0.0, 0.0], 0.0, 0.0, 0.0, &mut ds);
        assert!(ds[X1] < 0.0);
    }

    #[test]
    fn inputs_enter_dx_as_s1_minus_s2_minus_f() {
        let k = Coeffs::new(&HopfParams::default(), &PgParams::default());
        let s = [0.3, -0.4, 0.0, 0.0, 0.0, 0.0];
        let (mut d0, mut d1) = ([0.0; 6], [0.0; 6]);
        neurons(&k, &s, 0.0, 0.0, 0.0, &mut d0);
        neurons(&k, &s, 0.5, 0.2, 0.1, &mut d1);
        assert!((d1[X1] - d0[X1] - (0.5 - 0.2 - 0.1)).abs() < 1e-12);
        assert_eq!(d1[X2], d0[X2]);
        assert_eq!(coupling_output(&s), [0.3, 0.0]);
        assert_eq!(coupling_output(&[-0.3, 0.0, 0.0, 0.0, 0.0, 0.0]), [0.0, 0.3]);
    }
}
