//! The foot (issue 10, first part): segment proportions from an anthropometric table, and the
//! foot's geometry — ankle, heel and toe — with the three stance rolls (about the heel, flat,
//! about the toe) in which the point that carries the body does not move.
//!
//! Proportions of body height `H` (Winter, *Biomechanics and Motor Control of Human Movement*,
//! 4th ed., 2009, Fig. 4.1, after Drillis & Contini 1966): thigh (hip–knee) 0.245 H, leg
//! (knee–ankle) 0.246 H, ankle height above the sole 0.039 H, foot length 0.152 H. The
//! horizontal distance from the heel to the ankle is not in that table: a quarter of the foot
//! length is this project's choice (the ankle sits over the rear of the foot).
//!
//! Pure: no walker state. Angles in radians; `pitch` is the sole's angle from the horizontal,
//! + = toe up.

use crate::vec2::Vec2;

/// Winter's proportions of body height.
pub mod winter {
    /// Thigh, hip to knee.
    pub const THIGH: f64 = 0.245;
    /// Leg (shank), knee to ankle.
    pub const SHANK: f64 = 0.246;
    /// Ankle above the sole.
    pub const ANKLE_HEIGHT: f64 = 0.039;
    /// Foot length, heel to toe.
    pub const FOOT_LENGTH: f64 = 0.152;
}

/// Body height whose Winter hip height (thigh + shank + ankle height) is the paper's 0.90 m
/// leg, m.
pub const DEFAULT_HEIGHT: f64 = 0.90 / (winter::THIGH + winter::SHANK + winter::ANKLE_HEIGHT);

/// Dimensions of a foot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FootParams {
    /// Heel to toe, m. Default 0.152 × 1.698 m = 0.258 m (Winter).
    pub length: f64,
    /// Ankle joint above the sole, m. Default 0.039 × 1.698 m = 0.066 m (Winter).
    pub ankle_height: f64,
    /// Ankle joint ahead of the heel, along the sole, m. Default a quarter of the length.
    pub heel_back: f64,
    /// Ankle dorsiflexion at heel off, rad: the foot lies flat while the shank tilts forward
    /// by up to this much, then the heel rises. Default 10.5° (0.183 rad; Perry 1992: peak
    /// stance dorsiflexion about 10° at heel off). With the terminal swing's knee (the walker)
    /// 10.5° rather than 10° leaves each foot down 58.4–59.0 % of the time on flat ground
    /// instead of 58.1–58.7 % (people 58–64 %); 11° and 12° more (58.5–59.6 %), but the swing
    /// foot's clearance at mid swing falls to 1.1 cm and 0.8 cm.
    pub heel_off: f64,
    /// Swing ankle dorsiflexion while the shank is behind the vertical, rad: the foot is held
    /// up off neutral to clear the ground, easing to neutral as the shank comes forward for
    /// the heel strike (see [`FootParams::swing_pitch`]). Default 26° (0.454 rad, since
    /// session 7, with the stance knee's bound; was 20°). Where the bound is off (near a
    /// vertical face, a slow walk) the walker uses at most 20° (`walker/swing_phase.rs`). With
    /// the bound (20°) the foot's lowest point clears flat ground by 1.8–2.1 cm at mid swing
    /// (people 1–2 cm); 20° left 0.7–1.1 cm (the thigh starts its swing behind its PG's
    /// angle), 22–25° kept every flat range of `tests/feet.rs` too. Without the bound 20° cleared
    /// 1.4–1.7 cm; 10° left 0.5–1 cm, the toe skimming the ground.
    pub swing_dorsiflexion: f64,
    /// Ankle plantarflexion at toe off, rad: in double support the trailing foot leaves the
    /// ground when its ankle has plantarflexed this far. Default 28° (0.489 rad). Perry 1992
    /// gives about 20° at toe off; with 20° the trailing foot left too early (double support
    /// 15 %, each foot 57 % on flat ground, stairs up stalled at the second tread); 28° gives
    /// 17 % and 58–59 % and climbs `terrain/stairs_up`, the ankle range staying 37° (people
    /// 22–40°).
    pub push_off: f64,
    /// Stance knee flexion after heel strike (the loading response), rad: the stance knee's
    /// target is at least a half sine of this height over `load_time`, so the knee bends as
    /// the foot takes the body's weight and straightens by mid-stance. Default 25° (0.436 rad):
    /// through the knee's PD the measured peak is about 21° (people: 15–20°, Perry 1992;
    /// issue 10 asks 8–25°), and it lowers the hip in double support, which brings the hip's
    /// vertical excursion from 1.6 cm to 3.1 cm (people 3–6 cm). 15° gave 13° and 1.9 cm.
    pub load_flexion: f64,
    /// How long after heel strike the loading flexion lasts, s. Default 0.30 (it peaks at
    /// 0.15 s, about 15 % of a 1 s cycle).
    pub load_time: f64,
    /// The most the stance knee flexes in single support, rad, or off (180°). Default 20°
    /// (0.349 rad, since session 7; was off). Set, the stance knee's target (the knee rule with the step-down and bounce yields) is
    /// capped there and its yield (`stance.rs`) bounded there; where the hip would still fall
    /// short, the stance thigh extends past its PG's angle instead (the body vaults over a
    /// straighter knee), not fed back to the PG and carried into the trailing leg and its
    /// swing, easing out with a 60 ms time constant. The bound is off while the walk is slow
    /// (under 0.6 m/s, easing in from 50° to the bound up to 0.9 m/s) and near a vertical face
    /// of the ground (`walker.rs`, `WalkerState::stance_knee_bound`). Off,
    /// the knee yields up to 50° and the hip is held past that (sessions 5–6). Measured with 20°
    /// and 26° of swing dorsiflexion (Fig. 8 values): the stance knee at the other heel strike
    /// 18.8–19.3° instead of 38–40°, every flat range of `tests/feet.rs` kept; 5° downhill
    /// 22.6° and rough ground 26.1° instead of 49° (docs/feet.md, "Session 7").
    pub stance_knee_max: f64,
}

impl FootParams {
    /// The stance knee's bound in single support if [`FootParams::stance_knee_max`] is set
    /// (below 180°), rad.
    pub fn stance_knee_bound(&self) -> Option<f64> {
        (self.stance_knee_max < core::f64::consts::PI).then_some(self.stance_knee_max)
    }

    /// The foot of a person `height` m tall (Winter's proportions).
    pub fn winter(height: f64) -> FootParams {
        let length = winter::FOOT_LENGTH * height;
        FootParams { length, ankle_height: winter::ANKLE_HEIGHT * height, heel_back: 0.25 * length, heel_off: 10.5f64.to_radians(), swing_dorsiflexion: 26f64.to_radians(), push_off: 28f64.to_radians(), load_flexion: 25f64.to_radians(), load_time: 0.30, stance_knee_max: 20f64.to_radians() }
    }
}

impl Default for FootParams {
    fn default() -> Self {
        FootParams::winter(DEFAULT_HEIGHT)
    }
}

/// The points of a foot, m.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FootPoints {
    /// Ankle joint.
    pub ankle: Vec2,
    /// Heel (rear end of the sole).
    pub heel: Vec2,
    /// Toe (front end of the sole).
    pub toe: Vec2,
}

/// How the stance foot lies on the ground.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Roll {
    /// After heel strike: on the heel, the toe up by this pitch (≥ 0), rad.
    Heel(f64),
    /// Foot flat: heel and toe on the ground (of this slope, rad).
    Flat(f64),
    /// Heel off: on the toe, the heel up (pitch ≤ 0), rad.
    Toe(f64),
}

impl Roll {
    /// The sole's pitch, rad.
    pub fn pitch(self) -> f64 {
        match self {
            Roll::Heel(p) | Roll::Flat(p) | Roll::Toe(p) => p,
        }
    }
}

impl FootParams {
    /// Ankle → heel and ankle → toe at `pitch`.
    fn offsets(&self, pitch: f64) -> (Vec2, Vec2) {
        let (s, c) = libm::sincos(pitch);
        // Sole direction (heel to toe) and the sole's normal (up).
        let (along, up) = (Vec2::new(c, s), Vec2::new(-s, c));
        let heel = along * -self.heel_back + up * -self.ankle_height;
        let toe = along * (self.length - self.heel_back) + up * -self.ankle_height;
        (heel, toe)
    }

    /// The foot's points with its ankle at `ankle` and its sole at `pitch`.
    pub fn points(&self, ankle: Vec2, pitch: f64) -> FootPoints {
        let (h, t) = self.offsets(pitch);
        FootPoints { ankle, heel: ankle + h, toe: ankle + t }
    }

    /// The stance foot in `roll` about `pivot`: the heel for [`Roll::Heel`] and
    /// [`Roll::Flat`], the toe for [`Roll::Toe`]. The pivot is where that point is, whatever
    /// the pitch: rolling about it does not move it.
    pub fn stance(&self, roll: Roll, pivot: Vec2) -> FootPoints {
        let (h, t) = self.offsets(roll.pitch());
        let ankle = match roll {
            Roll::Heel(_) | Roll::Flat(_) => pivot - h,
            Roll::Toe(_) => pivot - t,
        };
        FootPoints { ankle, heel: ankle + h, toe: ankle + t }
    }

    /// The foot at `pitch` with the point `along` m from the heel along its sole at `pivot`:
    /// [`FootParams::stance`] about any point of the sole (0 = the heel, `length` = the toe),
    /// such as a stair nosing under the sole. Rolling about it does not move it.
    pub fn stance_about(&self, pitch: f64, pivot: Vec2, along: f64) -> FootPoints {
        let (h, t) = self.offsets(pitch);
        let ankle = pivot - (h + (t - h) * (along / self.length));
        FootPoints { ankle, heel: ankle + h, toe: ankle + t }
    }
}

impl FootParams {
    /// How the stance foot lies, from the shank's angle `shank` (from the downward vertical,
    /// + = its lower end ahead of the knee) on ground of slope `slope` (rad, + = rising): the
    /// ankle at neutral (sole perpendicular to the shank), the foot is on its heel while
    /// `shank > slope`; it lies flat while `slope − heel_off ≤ shank ≤ slope` (the ankle
    /// dorsiflexing by up to `heel_off`); beyond, the heel rises and the foot rolls about its
    /// toe with the ankle held at `heel_off`. The pitch is continuous across the changes.
    pub fn stance_roll(&self, shank: f64, slope: f64) -> Roll {
        if shank > slope {
            Roll::Heel(shank)
        } else if shank >= slope - self.heel_off {
            Roll::Flat(slope)
        } else {
            Roll::Toe(shank + self.heel_off)
        }
    }
}

/// Shank angle behind the vertical (rad) from which the swing foot is held at its full
/// dorsiflexion; between it and the vertical the dorsiflexion eases linearly to neutral.
const SWING_EASE: f64 = 0.2;

impl FootParams {
    /// The swing foot's sole pitch under a shank at `shank` (rad from the downward vertical, +
    /// = lower end ahead): neutral plus `swing_dorsiflexion` while the shank is behind the
    /// vertical by `SWING_EASE` or more, easing to neutral at the vertical and staying neutral
    /// ahead of it — so the landing pitch is the stance's [`Roll::Heel`] pitch and heel strike
    /// does not turn the foot.
    pub fn swing_pitch(&self, shank: f64) -> f64 {
        shank + self.swing_dorsiflexion * (-shank / SWING_EASE).clamp(0.0, 1.0)
    }

    /// How far the ankle is above the foot's lowest point (heel or toe) at `pitch`, m.
    pub fn sole_depth(&self, pitch: f64) -> f64 {
        let (h, t) = self.offsets(pitch);
        -h.y.min(t.y)
    }
}

impl FootParams {
    /// The stance knee's loading flexion `t` s after heel strike, rad: a half sine of height
    /// `load_flexion` over `load_time`, zero outside it.
    pub fn load_at(&self, t: f64) -> f64 {
        if t <= 0.0 || t >= self.load_time {
            return 0.0;
        }
        self.load_flexion * libm::sin(std::f64::consts::PI * t / self.load_time)
    }
}

/// Ankle dorsiflexion (+) or plantarflexion (−) of a foot in `roll` under a shank at `shank`,
/// rad: the sole's pitch less the neutral pitch (the sole perpendicular to the shank).
pub fn dorsiflexion(roll: Roll, shank: f64) -> f64 {
    roll.pitch() - shank
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn winter_defaults_give_the_papers_leg() {
        let h = DEFAULT_HEIGHT;
        assert!((h - 1.698).abs() < 1e-3, "{h}");
        let f = FootParams::default();
        assert!((winter::THIGH * h + winter::SHANK * h + f.ankle_height - 0.90).abs() < 1e-12);
        assert!((f.length - 0.258).abs() < 1e-3 && (f.ankle_height - 0.066).abs() < 1e-3);
    }

    proptest! {
        #[test]
        fn the_sole_keeps_its_length_and_the_ankle_its_height(x in -5.0..5.0f64, y in -1.0..1.0f64, pitch in -1.2..1.2f64) {
            let f = FootParams::default();
            let p = f.points(Vec2::new(x, y), pitch);
            prop_assert!(((p.toe - p.heel).length() - f.length).abs() < 1e-12);
            // The ankle's distance from the sole's line is the ankle height.
            let along = (p.toe - p.heel) * (1.0 / f.length);
            let a = p.ankle - p.heel;
            prop_assert!(((along.x * a.y - along.y * a.x) - f.ankle_height).abs() < 1e-12);
        }

        #[test]
        fn rolling_does_not_move_the_pivot(x in -5.0..5.0f64, p0 in 0.0..0.5f64, p1 in 0.0..0.5f64) {
            let f = FootParams::default();
            let pivot = Vec2::new(x, 0.1);
            let (a, b) = (f.stance(Roll::Heel(p0), pivot), f.stance(Roll::Heel(p1), pivot));
            prop_assert!((a.heel - pivot).length() < 1e-12 && (b.heel - pivot).length() < 1e-12);
            let (a, b) = (f.stance(Roll::Toe(-p0), pivot), f.stance(Roll::Toe(-p1), pivot));
            prop_assert!((a.toe - pivot).length() < 1e-12 && (b.toe - pivot).length() < 1e-12);
            // Flat on level ground: heel and toe at the pivot's height.
            let flat = f.stance(Roll::Flat(0.0), pivot);
            prop_assert!((flat.heel.y - pivot.y).abs() < 1e-12 && (flat.toe.y - pivot.y).abs() < 1e-12);
        }
    }

    proptest! {
        #[test]
        fn the_roll_is_continuous_and_the_ankle_stays_in_range(slope in -0.15..0.15f64, s0 in -0.6..0.6f64) {
            let f = FootParams::default();
            let ds = 1e-4;
            let (a, b) = (f.stance_roll(s0, slope), f.stance_roll(s0 - ds, slope));
            prop_assert!((a.pitch() - b.pitch()).abs() <= ds + 1e-12, "{a:?} -> {b:?}");
            let d = dorsiflexion(a, s0);
            prop_assert!((-1e-12..=f.heel_off + 1e-12).contains(&d), "{d}");
        }
    }

    #[test]
    fn the_phases_come_in_order_and_heel_off_does_not_move_the_foot() {
        let f = FootParams::default();
        let slope = 0.05;
        let kinds: Vec<u8> = (0..=120).map(|i| 0.6 - 0.01 * i as f64).map(|s| match f.stance_roll(s, slope) { Roll::Heel(_) => 0, Roll::Flat(_) => 1, Roll::Toe(_) => 2 }).collect();
        assert!(kinds.windows(2).all(|w| w[0] <= w[1]) && kinds[0] == 0 && kinds[120] == 2, "{kinds:?}");
        // Flat on the slope: heel and toe on the ground line; at heel off the toe becomes the
        // pivot where the flat foot's toe already is.
        let heel = Vec2::new(1.0, 0.3);
        let flat = f.stance(Roll::Flat(slope), heel);
        assert!(((flat.toe.y - heel.y) - libm::tan(slope) * (flat.toe.x - heel.x)).abs() < 1e-12);
        let off = f.stance(f.stance_roll(slope - f.heel_off - 1e-9, slope), flat.toe);
        assert!((off.heel - flat.heel).length() < 1e-8 && (off.ankle - flat.ankle).length() < 1e-8);
    }

    proptest! {
        #[test]
        fn the_swing_foot_is_continuous_and_lands_neutral(s0 in -1.0..1.0f64) {
            let f = FootParams::default();
            let ds = 1e-5;
            prop_assert!((f.swing_pitch(s0) - f.swing_pitch(s0 + ds)).abs() <= ds * (1.0 + f.swing_dorsiflexion / SWING_EASE) + 1e-12);
            let d = f.swing_pitch(s0) - s0;
            prop_assert!((-1e-12..=f.swing_dorsiflexion + 1e-12).contains(&d), "{d}");
            if s0 >= 0.0 {
                prop_assert_eq!(f.swing_pitch(s0), s0);
            }
            // The lowest point is the heel or the toe, at least the ankle height down.
            prop_assert!(f.sole_depth(s0) >= f.ankle_height * libm::cos(s0) - 1e-12);
        }
    }

    proptest! {
        #[test]
        fn the_loading_flexion_is_a_bounded_pulse_that_ends(t in -1.0..2.0f64) {
            let f = FootParams::default();
            let k = f.load_at(t);
            prop_assert!((0.0..=f.load_flexion).contains(&k), "{k}");
            if t <= 0.0 || t >= f.load_time {
                prop_assert_eq!(k, 0.0);
            }
            // Its peak is at half the load time.
            prop_assert!(k <= f.load_at(0.5 * f.load_time) + 1e-15);
        }
    }

    proptest! {
        #[test]
        fn a_foot_about_a_point_of_its_sole_keeps_that_point(x in -5.0..5.0f64, pitch in -1.0..1.0f64, u in 0.0..1.0f64) {
            let f = FootParams::default();
            let pivot = Vec2::new(x, 0.1);
            let p = f.stance_about(pitch, pivot, u * f.length);
            let at = p.heel + (p.toe - p.heel) * u;
            prop_assert!((at - pivot).length() < 1e-12, "{at:?}");
            // At the ends it is the heel and toe stance.
            prop_assert!((f.stance_about(pitch, pivot, 0.0).ankle - f.stance(Roll::Heel(pitch), pivot).ankle).length() < 1e-12);
            prop_assert!((f.stance_about(pitch, pivot, f.length).ankle - f.stance(Roll::Toe(pitch), pivot).ankle).length() < 1e-12);
        }
    }

    #[test]
    fn heel_strike_lifts_the_toe_and_heel_off_the_heel() {
        let f = FootParams::default();
        let on_heel = f.stance(Roll::Heel(0.2), Vec2::new(0.0, 0.0));
        assert!(on_heel.toe.y > 0.04 && on_heel.toe.x > 0.0);
        let on_toe = f.stance(Roll::Toe(-0.3), Vec2::new(0.0, 0.0));
        assert!(on_toe.heel.y > 0.06 && on_toe.heel.x < 0.0);
    }
}
