//! The Matsuoka pattern generator with its spring-damper joint (docs/model.md §1–2).
//!
//! State of one PG, in this order: `x1, x2` (firing rates), `v1, v2` (adaptation),
//! `theta` (joint angle, rad), `omega` (joint angular velocity, rad/s).
//!
//! ```text
//! T1·dx1/dt = −x1 − B·v1 − W·y2 − [f]+ + c + s1      y_i = max(x_i, 0)
//! T1·dx2/dt = −x2 − B·v2 − W·y1 − [f]− + c + s2      [f]+ = max(f, 0), [f]− = −min(f, 0)
//! T2·dv_i/dt = −v_i + y_i                            θ_out = y1 − y2
//! M·dω/dt = k·(θ_out − θ) − b·ω,  dθ/dt = ω          f = θ (+ disturbance), or 0 without feedback
//! ```

use crate::params::PgJointParams;

/// Number of state variables of one PG (neurons and joint).
pub const STATE_LEN: usize = 6;
/// Index of `x1` in a PG's state.
pub const X1: usize = 0;
/// Index of `x2`.
pub const X2: usize = 1;
/// Index of `v1`.
pub const V1: usize = 2;
/// Index of `v2`.
pub const V2: usize = 3;
/// Index of the joint angle `theta`.
pub const THETA: usize = 4;
/// Index of the joint angular velocity `omega`.
pub const OMEGA: usize = 5;
/// Names of the state variables, as in scenario `init` tables and CSV columns.
pub const VAR_NAMES: [&str; STATE_LEN] = ["x1", "x2", "v1", "v2", "theta", "omega"];

/// Precomputed coefficients of one PG (reciprocals instead of divisions in the hot loop).
/// Rebuilt from [`PgJointParams`] whenever a schedule changes a parameter.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Coeffs {
    inv_t1: f64,
    inv_t2: f64,
    b_adapt: f64,
    w_mutual: f64,
    c: f64,
    k_over_m: f64,
    b_over_m: f64,
    /// 1 when the joint angle is fed back, 0 when not.
    fb: f64,
}

impl Coeffs {
    /// Coefficients for the given parameters.
    pub fn new(p: &PgJointParams, feedback: bool) -> Self {
        Coeffs {
            inv_t1: 1.0 / p.pg.t1,
            inv_t2: 1.0 / p.pg.t2,
            b_adapt: p.pg.b_adapt,
            w_mutual: p.pg.w_mutual,
            c: p.pg.c,
            k_over_m: p.joint.k / p.joint.m,
            b_over_m: p.joint.b / p.joint.m,
            fb: if feedback { 1.0 } else { 0.0 },
        }
    }
}

/// `[x]+ = max(x, 0)`, as one compare-and-select (`f64::max` also handles NaN, which costs
/// extra instructions in the hot loop; a NaN here is caught by the step's finiteness check).
#[inline(always)]
pub fn relu(x: f64) -> f64 {
    if x > 0.0 {
        x
    } else {
        0.0
    }
}

/// θ_out = max(x1, 0) − max(x2, 0) of a PG state.
#[inline(always)]
pub fn theta_out(s: &[f64]) -> f64 {
    relu(s[X1]) - relu(s[X2])
}

/// The feedback value `f` seen by the neurons: the joint angle when `feedback` is on
/// (0 when off), plus the external disturbance `d`.
#[inline(always)]
pub fn feedback_value(s: &[f64], feedback: bool, d: f64) -> f64 {
    (if feedback { s[THETA] } else { 0.0 }) + d
}

/// [`feedback_value`] with the feedback switch taken from the coefficients.
#[inline(always)]
pub fn feedback_of(k: &Coeffs, s: &[f64; STATE_LEN], d: f64) -> f64 {
    if k.fb != 0.0 {
        s[THETA] + d
    } else {
        d
    }
}

/// Time derivative of one PG state `s` into `ds`, given the coupling inputs `s1, s2`
/// and the feedback value `f` (see [`feedback_value`]).
#[inline(always)]
pub fn derivative(k: &Coeffs, s: &[f64; STATE_LEN], s1: f64, s2: f64, f: f64, ds: &mut [f64; STATE_LEN]) {
    let y1 = relu(s[X1]);
    let y2 = relu(s[X2]);
    let f_pos = relu(f);
    let f_neg = relu(-f);
    // Grouped as a shallow tree (drive minus inhibition) to shorten the dependency chain.
    ds[X1] = ((k.c + s1 - s[X1]) - (k.b_adapt * s[V1] + (k.w_mutual * y2 + f_pos))) * k.inv_t1;
    ds[X2] = ((k.c + s2 - s[X2]) - (k.b_adapt * s[V2] + (k.w_mutual * y1 + f_neg))) * k.inv_t1;
    ds[V1] = (y1 - s[V1]) * k.inv_t2;
    ds[V2] = (y2 - s[V2]) * k.inv_t2;
    ds[THETA] = s[OMEGA];
    ds[OMEGA] = k.k_over_m * (y1 - y2 - s[THETA]) - k.b_over_m * s[OMEGA];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn output_is_rectified_difference() {
        assert_eq!(theta_out(&[0.3, -0.2, 0.0, 0.0, 0.0, 0.0]), 0.3);
        assert_eq!(theta_out(&[-0.3, 0.2, 0.0, 0.0, 0.0, 0.0]), -0.2);
        assert_eq!(theta_out(&[0.5, 0.2, 0.0, 0.0, 0.0, 0.0]), 0.5 - 0.2);
    }

    #[test]
    fn positive_feedback_inhibits_neuron_one_only() {
        let k = Coeffs::new(&PgJointParams::default(), true);
        let s = [0.0; STATE_LEN];
        let mut d0 = [0.0; STATE_LEN];
        let mut d1 = [0.0; STATE_LEN];
        derivative(&k, &s, 0.0, 0.0, 0.0, &mut d0);
        derivative(&k, &s, 0.0, 0.0, 0.4, &mut d1);
        assert!((d0[X1] - d1[X1] - 0.4 / 0.05).abs() < 1e-12);
        assert_eq!(d0[X2], d1[X2]);
        derivative(&k, &s, 0.0, 0.0, -0.4, &mut d1);
        assert_eq!(d0[X1], d1[X1]);
        assert!((d0[X2] - d1[X2] - 0.4 / 0.05).abs() < 1e-12);
    }

    #[test]
    fn joint_is_a_spring_damper_toward_theta_out() {
        let k = Coeffs::new(&PgJointParams::default(), true);
        let s = [0.5, 0.0, 0.0, 0.0, 0.1, 0.2];
        let mut d = [0.0; STATE_LEN];
        derivative(&k, &s, 0.0, 0.0, 0.0, &mut d);
        assert_eq!(d[THETA], 0.2);
        let expect = (5.0 * (0.5 - 0.1) - 1.0 * 0.2) / 0.2;
        assert!((d[OMEGA] - expect).abs() < 1e-12);
    }
}
