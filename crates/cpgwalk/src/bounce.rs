//! Bounce: how much of the stiff stance leg's vertical hip excursion is kept.
//!
//! With the knee rule alone the stance knee is nearly straight, so the hip rides on an arc
//! (an inverted pendulum): it is highest at mid-stance and lowest at the ends of the stance.
//! A bounce below 1 flexes the stance knee around mid-stance so that the hip rises only
//! `bounce` times as far above its height at the ends of the stance (one of the classic
//! "determinants of gait": stance knee flexion flattens the path of the body). Pure: it
//! returns the stance knee's flexion target; the walker drives the knee there through its PD.

use crate::body::BodyParams;

/// The hip angle at the start of the stance in the reference walk, rad (the hip goes from
/// +0.40 to −0.23 rad in stance; the hip is lowest at the touchdown): the arc whose rise a
/// bounce below 1 takes away is taken as ±this.
pub const HALF_ANGLE: f64 = 0.4;

/// The stance knee's flexion target for a `bounce` (0–1) at stance hip angle `phi`, from the
/// knee rule's target `kappa`.
///
/// The straight leg's rise over its arc is `rise = (thigh + shank)·(1 − cos HALF_ANGLE)`. At
/// mid-stance (a vertical thigh) the knee flexes by `κ₀` with `shank·(1 − cos κ₀) =
/// (1 − bounce)·rise`, which lowers the hip by that fraction of the rise; the flexion fades
/// out towards the ends with the weight `w = (cos φ − cos HALF_ANGLE)/(1 − cos HALF_ANGLE)`
/// (0 beyond), so the target is smooth in `φ`. A smooth approximation, not an exact
/// flattening (the hip also drops where the swing foot lands); the measured excursion is in
/// `docs/styles.md`.
pub(crate) fn stance_knee(body: &BodyParams, bounce: f64, phi: f64, kappa: f64) -> f64 {
    if bounce >= 1.0 {
        return kappa;
    }
    let c_end = libm::cos(HALF_ANGLE);
    let rise = (body.thigh + body.shank) * (1.0 - c_end);
    let k0 = libm::acos((1.0 - (1.0 - bounce) * rise / body.shank).clamp(-1.0, 1.0));
    let w = ((libm::cos(phi) - c_end) / (1.0 - c_end)).clamp(0.0, 1.0);
    (kappa + k0 * w).min(body.knee_max.max(kappa))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hip height above the toe of a leg with hip angle `phi` and knee flexion `kappa`, m.
    fn height(body: &BodyParams, phi: f64, kappa: f64) -> f64 {
        body.thigh * libm::cos(phi) + body.shank * libm::cos(phi - kappa)
    }

    #[test]
    fn bounce_one_is_the_knee_rule() {
        let b = BodyParams::default();
        assert_eq!(stance_knee(&b, 1.0, 0.1, 0.05), 0.05);
    }

    #[test]
    fn a_vertical_leg_is_lowered_by_the_asked_fraction_of_the_rise() {
        let b = BodyParams::default();
        let rise = (b.thigh + b.shank) * (1.0 - libm::cos(HALF_ANGLE));
        for bounce in [0.0, 0.3, 0.7] {
            let k = stance_knee(&b, bounce, 0.0, 0.0);
            let kept = height(&b, 0.0, k) - (b.thigh + b.shank - rise);
            assert!((kept - bounce * rise).abs() < 1e-12, "bounce {bounce}: rise {rise} kept {kept}");
        }
        // Nothing beyond the ends of the arc, and less towards them.
        assert_eq!(stance_knee(&b, 0.0, -HALF_ANGLE, 0.02), 0.02);
        let mid = stance_knee(&b, 0.2, 0.0, 0.0);
        assert!(stance_knee(&b, 0.2, 0.2, 0.0) < mid && stance_knee(&b, 0.2, -0.2, 0.0) < mid);
    }
}
