//! The 2D sagittal body: segment lengths, joint ranges, and forward kinematics.
//!
//! Angles are from the downward vertical, positive = forward. Knee flexion `κ ≥ 0` turns the
//! shank backward (shank angle = hip angle − κ); elbow flexion `ε ≥ 0` turns the forearm
//! forward (forearm angle = shoulder angle + ε). The torso is upright.

use crate::vec2::Vec2;

/// Segment lengths and joint ranges of the body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyParams {
    /// Thigh length (hip to knee), m. Default 0.45.
    pub thigh: f64,
    /// Shank length (knee to toe; the foot is the shank's end point), m. Default 0.45.
    pub shank: f64,
    /// Torso length (hip to neck), m. Default 0.60.
    pub torso: f64,
    /// Neck to head centre, m. Default 0.15.
    pub neck: f64,
    /// Head radius, m. Default 0.11.
    pub head_radius: f64,
    /// Upper arm (shoulder to elbow), m. Default 0.30.
    pub upper_arm: f64,
    /// Forearm (elbow to hand), m. Default 0.28.
    pub forearm: f64,
    /// Largest knee flexion, rad. Default 90° (1.571 rad): enough to lift the toe over a
    /// 0.18 m riser from under the hip (with 75° only about half of such stairs were climbed).
    pub knee_max: f64,
    /// Hip angle range, rad: (most extended, most flexed). Default (−40°, +70°).
    pub hip_range: (f64, f64),
    /// Largest elbow flexion, rad. Default 100° (1.745 rad).
    pub elbow_max: f64,
    /// Largest arm swing (most forward minus most backward shoulder angle), rad. Default 60°
    /// (1.047 rad): people swing 20–45° on flat ground; the shoulder PGs at the paper's stair
    /// values (k = 13, c = 1.7) would swing 139° (`arms.rs`).
    pub arm_swing_max: f64,
    /// How far the hands stay below the neck (the shoulders) at least, m. Default 0.05.
    pub hand_below_neck: f64,
    /// Highest the swing toe may be above the highest ground within 0.15 m of it, m. Default
    /// 0.25 (the knee rule alone lifted it 0.57 m at the paper's stair values; `toe_lift.rs`).
    pub toe_lift_max: f64,
    /// Largest knee flexion of a swing leg in front of the stance leg (terminal swing), rad.
    /// Default 180° (π: off). 20° lands straighter (`landing.rs`, where its measured gains and
    /// what it breaks are listed), so it is not the default yet.
    pub landing_knee_max: f64,
}

impl Default for BodyParams {
    fn default() -> Self {
        BodyParams {
            thigh: 0.45,
            shank: 0.45,
            torso: 0.60,
            neck: 0.15,
            head_radius: 0.11,
            upper_arm: 0.30,
            forearm: 0.28,
            knee_max: 90f64.to_radians(),
            hip_range: (-40f64.to_radians(), 70f64.to_radians()),
            elbow_max: 100f64.to_radians(),
            arm_swing_max: 60f64.to_radians(),
            hand_below_neck: 0.05,
            toe_lift_max: 0.25,
            landing_knee_max: std::f64::consts::PI,
        }
    }
}

impl BodyParams {
    /// The default body with feet: thigh and shank (knee to ankle) from Winter's proportions
    /// of the height whose hip is at the paper's 0.90 m with the ankle 0.066 m above the sole
    /// (0.416 m and 0.418 m; see `foot.rs`).
    pub fn with_feet() -> BodyParams {
        use crate::foot::{winter, DEFAULT_HEIGHT};
        BodyParams { thigh: winter::THIGH * DEFAULT_HEIGHT, shank: winter::SHANK * DEFAULT_HEIGHT, ..BodyParams::default() }
    }

    /// Knee and toe of a leg hanging from `hip` with hip angle `phi` and knee flexion `kappa`.
    pub fn knee_toe(&self, hip: Vec2, phi: f64, kappa: f64) -> (Vec2, Vec2) {
        Leg::at(phi, kappa).knee_toe(self, hip)
    }

    /// Hip-to-toe vector of a leg with hip angle `phi` and knee flexion `kappa`.
    pub fn leg(&self, phi: f64, kappa: f64) -> Vec2 {
        Leg::at(phi, kappa).vector(self)
    }

    /// Hip–toe distance of a leg with knee flexion `kappa`, m.
    pub fn chord(&self, kappa: f64) -> f64 {
        let (l1, l2) = (self.thigh, self.shank);
        (l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * libm::cos(kappa)).max(0.0).sqrt()
    }

    /// The knee flexion whose chord is `r` (clamped to what the leg can do).
    pub fn knee_for_chord(&self, r: f64) -> f64 {
        let (l1, l2) = (self.thigh, self.shank);
        let c = ((r * r - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
        libm::acos(c)
    }

    /// The hip angle that puts the toe at horizontal offset `dx` (toe x − hip x) for knee
    /// flexion `kappa`, on the branch nearest `near`; `None` if the leg cannot reach.
    ///
    /// `L1·sin φ + L2·sin(φ − κ) = R·sin(φ − β)` with `R` the hip–toe chord and
    /// `β = atan2(L2·sin κ, L1 + L2·cos κ)`.
    pub fn hip_angle_for(&self, dx: f64, kappa: f64, near: f64) -> Option<f64> {
        let (l1, l2) = (self.thigh, self.shank);
        let (sk, ck) = libm::sincos(kappa);
        let a = l1 + l2 * ck;
        let b = l2 * sk;
        let r = libm::hypot(a, b);
        let beta = libm::atan2(b, a);
        let u = dx / r;
        if !(-1.0 - 1e-12..=1.0 + 1e-12).contains(&u) {
            return None;
        }
        // A chord made exactly to fit (`knee_for_chord`) may miss by an ulp.
        let u = u.clamp(-1.0, 1.0);
        let p1 = beta + libm::asin(u);
        let p2 = beta + std::f64::consts::PI - libm::asin(u);
        Some(if (p1 - near).abs() <= (p2 - near).abs() { p1 } else { p2 })
    }
}


/// A leg's two segment directions at one pair of angles (its two `sin`/`cos` pairs), computed
/// once and shared by the phases of a walker step that look at the leg at those angles (the
/// stance solve, the swing checks, the ground checks, the next step's swing toe): the same
/// bits as computing them again. The directions do not depend on the body's lengths.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leg {
    /// Hip angle, rad.
    pub phi: f64,
    /// Knee flexion, rad.
    pub kappa: f64,
    /// The thigh's unit vector, hip to knee: [`Vec2::down_at`] of `phi`.
    pub thigh: Vec2,
    /// The shank's unit vector, knee to toe (to the ankle with feet): [`Vec2::down_at`] of
    /// `phi - kappa`.
    pub shank: Vec2,
}

impl Leg {
    /// The leg at hip angle `phi` and knee flexion `kappa`.
    pub fn at(phi: f64, kappa: f64) -> Leg {
        Leg { phi, kappa, thigh: Vec2::down_at(phi), shank: Vec2::down_at(phi - kappa) }
    }

    /// The same thigh with knee flexion `kappa` (only the shank computed again).
    pub fn with_knee(&self, kappa: f64) -> Leg {
        Leg { kappa, shank: Vec2::down_at(self.phi - kappa), ..*self }
    }

    /// Whether this is the leg at exactly these angles (bit for bit: a signed zero or a NaN
    /// is a different angle).
    pub fn is_at(&self, phi: f64, kappa: f64) -> bool {
        self.phi.to_bits() == phi.to_bits() && self.kappa.to_bits() == kappa.to_bits()
    }

    /// Knee and toe of `body`'s leg hanging from `hip` ([`BodyParams::knee_toe`]).
    pub fn knee_toe(&self, body: &BodyParams, hip: Vec2) -> (Vec2, Vec2) {
        let knee = hip + self.thigh * body.thigh;
        (knee, knee + self.shank * body.shank)
    }

    /// Hip-to-toe vector of `body`'s leg ([`BodyParams::leg`]).
    pub fn vector(&self, body: &BodyParams) -> Vec2 {
        self.knee_toe(body, Vec2::default()).1
    }
}

/// Joint angles of the whole body, rad.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Angles {
    /// Hip angles (left, right).
    pub hip: [f64; 2],
    /// Knee flexions (left, right).
    pub knee: [f64; 2],
    /// Shoulder angles (left, right).
    pub shoulder: [f64; 2],
    /// Elbow flexions (left, right).
    pub elbow: [f64; 2],
    /// Ankle angles (left, right), + = dorsiflexion (the toe raised towards the shank); 0 with
    /// point feet.
    pub ankle: [f64; 2],
    /// Trunk lean: the torso's angle (hip to neck) from the upward vertical, + = forward;
    /// the neck and head follow it, the arms hang from the neck with their own (world)
    /// angles. 0 (upright) unless a style leans it (`walker.gait.trunk_lean_deg`).
    pub trunk: f64,
}

/// Every point of the body, m.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pose {
    /// Hip (pelvis) centre.
    pub hip: Vec2,
    /// Knees (left, right).
    pub knee: [Vec2; 2],
    /// Toes: the shank ends, or with feet the tips of the feet (left, right).
    pub toe: [Vec2; 2],
    /// Neck (top of the torso; the shoulders).
    pub neck: Vec2,
    /// Head centre.
    pub head: Vec2,
    /// Elbows (left, right).
    pub elbow: [Vec2; 2],
    /// Hands (left, right).
    pub hand: [Vec2; 2],
    /// Heels (left, right); the toe with point feet.
    pub heel: [Vec2; 2],
    /// Ankles (left, right), the shank's lower end with feet; the toe with point feet.
    pub ankle: [Vec2; 2],
}

impl Pose {
    /// Forward kinematics from the hip position and the joint angles.
    pub fn from_angles(body: &BodyParams, hip: Vec2, a: &Angles) -> Pose {
        let (sin, cos) = libm::sincos(a.trunk);
        let up = Vec2::new(sin, cos);
        let neck = hip + up * body.torso;
        let mut p = Pose { hip, neck, head: neck + up * body.neck, ..Pose::default() };
        for s in 0..2 {
            (p.knee[s], p.toe[s]) = body.knee_toe(hip, a.hip[s], a.knee[s]);
            p.elbow[s] = neck + Vec2::down_at(a.shoulder[s]) * body.upper_arm;
            p.hand[s] = p.elbow[s] + Vec2::down_at(a.shoulder[s] + a.elbow[s]) * body.forearm;
            (p.heel[s], p.ankle[s]) = (p.toe[s], p.toe[s]);
        }
        p
    }

    /// The points in the order of [`crate::layout::POINTS`].
    pub fn points(&self) -> [Vec2; 15] {
        let p = self;
        [p.hip, p.knee[0], p.knee[1], p.toe[0], p.toe[1], p.neck, p.head, p.elbow[0], p.elbow[1], p.hand[0], p.hand[1], p.heel[0], p.heel[1], p.ankle[0], p.ankle[1]]
    }
}

impl Angles {
    /// The angles in the order of [`crate::layout::ANGLES`].
    pub fn values(&self) -> [f64; 11] {
        let a = self;
        [a.hip[0], a.hip[1], a.knee[0], a.knee[1], a.shoulder[0], a.shoulder[1], a.elbow[0], a.elbow[1], a.ankle[0], a.ankle[1], a.trunk]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_matches_forward() {
        let b = BodyParams::default();
        for &(phi, kappa) in &[(0.3, 0.2), (-0.3, 0.0), (0.6, 1.0), (-0.1, 0.4)] {
            let dx = b.leg(phi, kappa).x;
            let back = b.hip_angle_for(dx, kappa, phi).unwrap();
            assert!((back - phi).abs() < 1e-12, "{phi} {kappa} -> {back}");
        }
        assert!(b.hip_angle_for(2.0, 0.0, 0.0).is_none());
    }

    #[test]
    fn straight_leg_points_down() {
        let b = BodyParams::default();
        let v = b.leg(0.0, 0.0);
        assert!(v.x.abs() < 1e-15 && (v.y + 0.9).abs() < 1e-15);
    }
}
