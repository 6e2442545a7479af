//! Analytic facts about a PG: Matsuoka's oscillation condition and frequency estimate
//! (re-exported from [`crate::matsuoka`]), and the stability limit of the fixed time step.

use crate::model::{Integrator, PgModel};
use crate::params::PgJointParams;

pub use crate::matsuoka::{frequency_hz as matsuoka_frequency_hz, neuron_rate, oscillation_condition};

/// The joint's eigenvalues `s` of `M·s² + b·s + k = 0` as (real, imaginary) of the one with
/// the larger magnitude.
pub fn joint_eigenvalue(p: &PgJointParams) -> (f64, f64) {
    let (m, k, b) = (p.joint.m, p.joint.k, p.joint.b);
    let disc = b * b - 4.0 * m * k;
    if disc >= 0.0 {
        (-(b + disc.sqrt()) / (2.0 * m), 0.0)
    } else {
        (-b / (2.0 * m), (-disc).sqrt() / (2.0 * m))
    }
}

/// Radius of a disc inside RK4's stability region in the left half-plane (the region
/// reaches 2.785 on the negative real axis and 2.828 on the imaginary axis).
pub const RK4_RADIUS: f64 = 2.5;

/// Stability margin of the time step for one PG: how many times larger `dt` could be before
/// the integration becomes unstable (≥ 1 is stable; `compile()` rejects < 1).
///
/// RK4: `RK4_RADIUS / (dt·ρ)` with ρ the larger of [`neuron_rate`] and |joint eigenvalue|.
/// Semi-implicit Euler: explicit Euler needs `dt·ρ_neuron < 2`; its joint update is stable for
/// `a = dt·b/M < 2` and `q = dt²·k/M < 4 − 2a` (Jury's conditions on the 2×2 update).
///
/// This is the margin of a Matsuoka PG; [`pg_step_margin`] that of a PG of any kind.
pub fn step_margin(integrator: Integrator, p: &PgJointParams, feedback: bool, input_weight: f64, dt: f64) -> f64 {
    margin_with_rate(integrator, neuron_rate(&p.pg, feedback, input_weight), p, dt)
}

/// [`step_margin`] of the PG `pg` (of any kind) with parameters `p` (its own, or the worst a
/// schedule gives it), with `ρ` from [`crate::oscillator::Kind::rate`].
pub fn pg_step_margin(integrator: Integrator, pg: &PgModel, p: &PgJointParams, input_weight: f64, dt: f64) -> f64 {
    margin_with_rate(integrator, pg.kind.rate(p, pg.feedback, input_weight, &pg.init), p, dt)
}

/// The margin, given the bound `rn` on the oscillator's eigenvalues.
fn margin_with_rate(integrator: Integrator, rn: f64, p: &PgJointParams, dt: f64) -> f64 {
    match integrator {
        Integrator::Rk4 => {
            let (re, im) = joint_eigenvalue(p);
            let rho = rn.max(re.hypot(im));
            RK4_RADIUS / (dt * rho)
        }
        Integrator::Euler => {
            let neuron = 2.0 / (dt * rn);
            let (m, k, b) = (p.joint.m, p.joint.k, p.joint.b);
            // Both joint conditions scale with dt (a linearly, q quadratically): find the
            // largest factor s such that dt·s still satisfies them, by bisection.
            let ok = |h: f64| {
                let a = h * b / m;
                let q = h * h * k / m;
                a < 2.0 && q < 4.0 - 2.0 * a
            };
            let (mut lo, mut hi) = (0.0, 1.0);
            while ok(dt * hi) && hi < 1e12 {
                lo = hi;
                hi *= 2.0;
            }
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if ok(dt * mid) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            neuron.min(lo)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::PgParams;

    #[test]
    fn reference_condition_and_estimate() {
        let p = PgParams::REFERENCE;
        assert!(oscillation_condition(&p));
        let f = matsuoka_frequency_hz(&p).unwrap();
        assert!((f - 1.036).abs() < 1e-3, "{f}");
        for w in [1.0, 3.6] {
            assert!(!oscillation_condition(&PgParams { w_mutual: w, ..p }));
        }
        for w in [1.2, 3.3] {
            assert!(oscillation_condition(&PgParams { w_mutual: w, ..p }));
        }
    }

    #[test]
    fn margins_shrink_with_dt() {
        let p = PgJointParams::default();
        for integ in [Integrator::Rk4, Integrator::Euler] {
            let a = step_margin(integ, &p, true, 0.0, 0.001);
            let b = step_margin(integ, &p, true, 0.0, 0.002);
            assert!(a > 1.0 && (a / b - 2.0).abs() < 1e-6, "{integ:?} {a} {b}");
        }
        // A very stiff, light joint makes a coarse step unstable.
        let stiff = PgJointParams { joint: crate::params::JointParams { m: 0.01, k: 1000.0, b: 0.0 }, ..p };
        assert!(step_margin(Integrator::Rk4, &stiff, true, 0.0, 0.01) < 1.0);
        assert!(step_margin(Integrator::Euler, &stiff, true, 0.0, 0.01) < 1.0);
    }
}
