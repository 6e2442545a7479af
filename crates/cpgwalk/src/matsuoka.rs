//! The Matsuoka oscillator (docs/model.md §1): two mutually inhibiting neurons with adaptation.
//!
//! Its four variables sit in state slots `x1, x2, v1, v2` (see [`crate::oscillator`]):
//!
//! ```text
//! T1·dx1/dt = −x1 − B·v1 − W·y2 − [f]+ + c + s1      y_i = max(x_i, 0)
//! T1·dx2/dt = −x2 − B·v2 − W·y1 − [f]− + c + s2      [f]+ = max(f, 0), [f]− = −min(f, 0)
//! T2·dv_i/dt = −v_i + y_i                            θ_out = y1 − y2
//! ```
//!
//! Its coupling output is `(y1, y2)`: neuron i of a receiving PG gets `w·y_i`.

use crate::pg_state::{relu, State, V1, V2, X1, X2};
use crate::params::PgParams;

/// Precomputed coefficients (reciprocals instead of divisions in the hot loop).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Coeffs {
    inv_t1: f64,
    inv_t2: f64,
    b_adapt: f64,
    w_mutual: f64,
    c: f64,
}

impl Coeffs {
    /// Coefficients for the given parameters.
    pub fn new(p: &PgParams) -> Self {
        Coeffs { inv_t1: 1.0 / p.t1, inv_t2: 1.0 / p.t2, b_adapt: p.b_adapt, w_mutual: p.w_mutual, c: p.c }
    }

    /// `[1/T1, 1/T2, B, W, c]`, for the batch's lanes ([`crate::batch_rk4`]).
    pub(crate) fn values(&self) -> [f64; 5] {
        [self.inv_t1, self.inv_t2, self.b_adapt, self.w_mutual, self.c]
    }
}

/// θ_out = max(x1, 0) − max(x2, 0).
#[inline(always)]
pub fn theta_out(s: &State) -> f64 {
    relu(s[X1]) - relu(s[X2])
}

/// The coupling output `(y1, y2)`.
#[inline(always)]
pub fn coupling_output(s: &State) -> [f64; 2] {
    [relu(s[X1]), relu(s[X2])]
}

/// Time derivatives of the four neuron variables into `ds`, given the coupling inputs
/// `s1, s2` and the feedback value `f`. Returns θ_out (what the joint follows).
#[inline(always)]
pub fn neurons(k: &Coeffs, s: &State, s1: f64, s2: f64, f: f64, ds: &mut State) -> f64 {
    let y1 = relu(s[X1]);
    let y2 = relu(s[X2]);
    let f_pos = relu(f);
    let f_neg = relu(-f);
    // Grouped as a shallow tree (drive minus inhibition) to shorten the dependency chain.
    ds[X1] = ((k.c + s1 - s[X1]) - (k.b_adapt * s[V1] + (k.w_mutual * y2 + f_pos))) * k.inv_t1;
    ds[X2] = ((k.c + s2 - s[X2]) - (k.b_adapt * s[V2] + (k.w_mutual * y1 + f_neg))) * k.inv_t1;
    ds[V1] = (y1 - s[V1]) * k.inv_t2;
    ds[V2] = (y2 - s[V2]) * k.inv_t2;
    y1 - y2
}

/// Largest |eigenvalue| (1/s) of the neuron block, bounded by Gershgorin's theorem: the
/// system is piecewise linear, and every piece's row sum is at most
/// `(1 + B + W + [feedback] + Σ|w_in|) / T1` for `x` and `2/T2` for `v`.
pub fn neuron_rate(p: &PgParams, feedback: bool, input_weight: f64) -> f64 {
    let fb = if feedback { 1.0 } else { 0.0 };
    ((1.0 + p.b_adapt + p.w_mutual + fb + input_weight) / p.t1).max(2.0 / p.t2)
}

/// Matsuoka's condition for sustained oscillation of the PG *without* feedback
/// (Matsuoka 2011): `1 + T1/T2 < W < 1 + B`.
pub fn oscillation_condition(p: &PgParams) -> bool {
    1.0 + p.t1 / p.t2 < p.w_mutual && p.w_mutual < 1.0 + p.b_adapt
}

/// Matsuoka's estimate of the free (no feedback) oscillation frequency, Hz:
/// `sqrt(((T1 + T2)·B − T1·W) / (T1·W)) / (2π·T2)`. `None` when the expression is undefined.
/// It is an estimate (about 17 % high at the reference values), never the result.
pub fn frequency_hz(p: &PgParams) -> Option<f64> {
    let num = (p.t1 + p.t2) * p.b_adapt - p.t1 * p.w_mutual;
    let den = p.t1 * p.w_mutual;
    if den <= 0.0 || num <= 0.0 {
        return None;
    }
    Some((num / den).sqrt() / (2.0 * std::f64::consts::PI * p.t2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn output_is_rectified_difference() {
        assert_eq!(theta_out(&[0.3, -0.2, 0.0, 0.0, 0.0, 0.0]), 0.3);
        assert_eq!(theta_out(&[-0.3, 0.2, 0.0, 0.0, 0.0, 0.0]), -0.2);
        assert_eq!(theta_out(&[0.5, 0.2, 0.0, 0.0, 0.0, 0.0]), 0.5 - 0.2);
        assert_eq!(coupling_output(&[0.5, -0.2, 0.0, 0.0, 0.0, 0.0]), [0.5, 0.0]);
    }

    #[test]
    fn positive_feedback_inhibits_neuron_one_only() {
        let k = Coeffs::new(&PgParams::default());
        let s = [0.0; 6];
        let mut d0 = [0.0; 6];
        let mut d1 = [0.0; 6];
        neurons(&k, &s, 0.0, 0.0, 0.0, &mut d0);
        neurons(&k, &s, 0.0, 0.0, 0.4, &mut d1);
        assert!((d0[X1] - d1[X1] - 0.4 / 0.05).abs() < 1e-12);
        assert_eq!(d0[X2], d1[X2]);
        neurons(&k, &s, 0.0, 0.0, -0.4, &mut d1);
        assert_eq!(d0[X1], d1[X1]);
        assert!((d0[X2] - d1[X2] - 0.4 / 0.05).abs() < 1e-12);
    }
}
