//! The rigid foot of a walker with feet, measured from a trajectory row's points, for the
//! skeleton's `LeftFoot` (at the ankle) and `LeftToeBase` (at the toe point, where the foot
//! rolls off: the ball of the foot) bones.
//!
//! The foot's frame turns with the shank and the ankle angle: `forward` is the shank's
//! perpendicular (pointing +x when the shank hangs straight down) turned by the ankle angle
//! (+ dorsiflexion, toe up), `up` is `forward` turned a quarter to the up side. The heel and the
//! toe have fixed coordinates in that frame, whatever the pose.

use cpgwalk::layout::Layout;
use cpgwalk::vec2::Vec2;

/// A foot shorter than this (heel to toe) is a point foot, m.
pub const POINT_FOOT_M: f64 = 1e-3;

/// Where the heel and the toe sit relative to the ankle, in the foot's frame (m, unscaled).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FootShape {
    /// Knee to ankle, m.
    pub shank: f64,
    /// Heel: `[forward, up]` from the ankle, m.
    pub heel: [f64; 2],
    /// Toe: `[forward, up]` from the ankle, m.
    pub toe: [f64; 2],
}

/// The foot frame's `(forward, up)` axes for a shank pointing `down` (unit, knee → ankle) and
/// an ankle angle `ankle` (rad).
pub fn axes(down: Vec2, ankle: f64) -> (Vec2, Vec2) {
    let p = Vec2::new(-down.y, down.x);
    let (s, c) = libm::sincos(ankle);
    let f = Vec2::new(p.x * c - p.y * s, p.x * s + p.y * c);
    (f, Vec2::new(-f.y, f.x))
}

impl FootShape {
    /// The left foot's shape in one walker row (`layout`'s columns); `None` for point feet or
    /// rows without the foot's points.
    pub fn of_row(layout: &Layout, row: &[f64]) -> Option<FootShape> {
        let v = |n: &str| Some(*row.get(layout.index(n)?)?);
        let p = |n: &str| Some(Vec2::new(v(&format!("{n}_x"))?, v(&format!("{n}_y"))?));
        let (knee, ankle, heel, toe) = (p("knee_l")?, p("ankle_l")?, p("heel_l")?, p("toe_l")?);
        let shank = (ankle - knee).length();
        if (toe - heel).length() < POINT_FOOT_M || shank <= 0.0 {
            return None;
        }
        let (f, u) = axes((ankle - knee) * (1.0 / shank), v("ankle_l")?);
        let at = |q: Vec2| {
            let d = q - ankle;
            [d.x * f.x + d.y * f.y, d.x * u.x + d.y * u.y]
        };
        Some(FootShape { shank, heel: at(heel), toe: at(toe) })
    }

    /// The heel and toe of a foot whose ankle is at `ankle_at`, its shank pointing `down`, at
    /// ankle angle `ankle` (rad).
    pub fn points(&self, ankle_at: Vec2, down: Vec2, ankle: f64) -> (Vec2, Vec2) {
        let (f, u) = axes(down, ankle);
        let at = |c: [f64; 2]| ankle_at + f * c[0] + u * c[1];
        (at(self.heel), at(self.toe))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A row of the walker layout with the left leg's points set.
    fn row(knee: Vec2, ankle: Vec2, heel: Vec2, toe: Vec2, angle: f64) -> (Layout, Vec<f64>) {
        let l = Layout::walker();
        let mut r = vec![0.0; l.len()];
        for (n, p) in [("knee_l", knee), ("ankle_l", ankle), ("heel_l", heel), ("toe_l", toe)] {
            r[l.index(&format!("{n}_x")).unwrap()] = p.x;
            r[l.index(&format!("{n}_y")).unwrap()] = p.y;
        }
        r[l.index("ankle_l").unwrap()] = angle;
        (l, r)
    }

    #[test]
    fn a_foot_drawn_by_hand_is_measured_back() {
        // Shank straight down, 0.42 m; neutral ankle: the sole is level, the heel 5 cm behind
        // and 6 cm below the ankle, the toe 15 cm ahead and 6 cm below.
        let (knee, ankle) = (Vec2::new(1.0, 0.5), Vec2::new(1.0, 0.08));
        let (l, r) = row(knee, ankle, Vec2::new(0.95, 0.02), Vec2::new(1.15, 0.02), 0.0);
        let s = FootShape::of_row(&l, &r).unwrap();
        assert!((s.shank - 0.42).abs() < 1e-12);
        for (got, want) in [(s.heel, [-0.05, -0.06]), (s.toe, [0.15, -0.06])] {
            assert!((got[0] - want[0]).abs() < 1e-12 && (got[1] - want[1]).abs() < 1e-12, "{got:?} {want:?}");
        }
        // The same foot dorsiflexed 90°: the toe straight up, 15 cm above the ankle and 6 cm
        // ahead of it; measured from that pose it is the same shape.
        let (l, r) = row(knee, ankle, Vec2::new(1.06, 0.03), Vec2::new(1.06, 0.23), std::f64::consts::FRAC_PI_2);
        let t = FootShape::of_row(&l, &r).unwrap();
        assert!((t.toe[0] - 0.15).abs() < 1e-12 && (t.toe[1] + 0.06).abs() < 1e-12 && (t.heel[0] + 0.05).abs() < 1e-12, "{t:?}");
        let (h, q) = t.points(ankle, Vec2::new(0.0, -1.0), std::f64::consts::FRAC_PI_2);
        assert!((h - Vec2::new(1.06, 0.03)).length() < 1e-12 && (q - Vec2::new(1.06, 0.23)).length() < 1e-12);
        // Point feet: no shape.
        let (l, r) = row(knee, ankle, ankle, ankle, 0.0);
        assert_eq!(FootShape::of_row(&l, &r), None);
    }
}
