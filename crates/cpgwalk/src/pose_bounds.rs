//! The human-pose bounds by terrain (issue 10, "Acceptance"; the bounds of
//! crates/cpgwalk/tests/human_terrain.rs): how far a walk's stance knee goes over the bound of
//! the terrain its stance toe stands on, and how far its swing toe rises over the ground near it
//! beyond [`TOE_LIFT_M`]. Pure: the trajectory's rows (read by column name through [`Layout`])
//! and the terrain in, two numbers out; the angles are measured from the points
//! ([`crate::human::knee`]), the stance leg and contact from the `stance` and `contact_l/r`
//! columns. Not part of metrics.json: the tuner sums it (`--goal pose`, the auto's training).

use crate::human::{frames, knee};
use crate::layout::Layout;
use crate::terrain::{Course, Terrain};

/// Stance knee bound on slopes and the level, °.
pub const SLOPE_KNEE_DEG: f64 = 35.0;
/// Stance knee bound on uneven footing (the two feet's grounds differ within a metre), °.
pub const UNEVEN_KNEE_DEG: f64 = 55.0;
/// Stance knee bound within a tread of a rising face, °.
pub const STAIRS_UP_KNEE_DEG: f64 = 75.0;
/// Stance knee bound within a tread of a falling face, °.
pub const STAIRS_DOWN_KNEE_DEG: f64 = 95.0;
/// The swing toe may be at most this far above the highest ground near it, m.
pub const TOE_LIFT_M: f64 = 0.25;
/// "Near" the swing toe: within this distance of it, m.
pub const NEAR_M: f64 = 0.15;

/// How far a walk goes beyond the bounds (0 when every sample is inside).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PoseExcess {
    /// Largest stance knee flexion over the local bound, ° (≥ 0).
    pub stance_knee_over_deg: f64,
    /// Largest height of the swing toe above the ground near it beyond [`TOE_LIFT_M`], m (≥ 0).
    pub toe_lift_over_m: f64,
}

/// The stance knee bound where the stance toe of `leg` stands at `x`: stairs within a tread
/// (0.45 m) of a face of its course (up or down by the nearest face), uneven where the two
/// feet's grounds differ by over 2 cm within a metre, else slopes, °.
pub fn knee_bound(t: &Terrain, leg: usize, x: f64) -> f64 {
    let c = t.course(leg);
    let near = c.faces_in(x - 0.45, x + 0.45).min_by(|a, b| (a.0 - x).abs().total_cmp(&(b.0 - x).abs()));
    if let Some((_, _, _, rises)) = near {
        return if rises { STAIRS_UP_KNEE_DEG } else { STAIRS_DOWN_KNEE_DEG };
    }
    let other = t.course(1 - leg);
    let differ = (-10..=10).any(|i| {
        let xi = x + 0.1 * f64::from(i);
        (c.height(xi) - other.height(xi)).abs() > 0.02
    });
    if differ {
        UNEVEN_KNEE_DEG
    } else {
        SLOPE_KNEE_DEG
    }
}

/// Highest ground of `c` within [`NEAR_M`] of `x` (the ends and every vertex between), m.
pub fn ground_near(c: &Course, x: f64) -> f64 {
    let ends = c.height(x - NEAR_M).max(c.height(x + NEAR_M));
    c.vertices_in(x - NEAR_M, x + NEAR_M).map(|v| v.y).fold(ends, f64::max)
}

/// The [`PoseExcess`] of a walker's rows (row-major, `layout.len()` values each) on `terrain`;
/// zero for a layout without the walker's points and columns.
pub fn excess(layout: &Layout, rows: &[f64], terrain: &Terrain) -> PoseExcess {
    let (Some(fr), Some(st), Some(cl), Some(cr)) = (frames(layout, rows), layout.index("stance"), layout.index("contact_l"), layout.index("contact_r")) else {
        return PoseExcess::default();
    };
    let mut out = PoseExcess::default();
    for (f, row) in fr.iter().zip(rows.chunks_exact(layout.len().max(1))) {
        let stance = row[st] as usize;
        for (s, contact) in [row[cl], row[cr]].into_iter().enumerate() {
            let toe = f.toe[s];
            if contact <= 0.5 {
                out.toe_lift_over_m = out.toe_lift_over_m.max(toe.y - ground_near(terrain.course(s), toe.x) - TOE_LIFT_M);
            }
            if s == stance {
                out.stance_knee_over_deg = out.stance_knee_over_deg.max(knee(f, s).to_degrees() - knee_bound(terrain, s, toe.x));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::terrain::Segment;

    fn stairs(rise: f64) -> Course {
        Course::from_segments(&[Segment::Flat { length: 2.0 }, Segment::Stairs { count: 3, rise, run: 0.3 }, Segment::Flat { length: 5.0 }])
    }

    #[test]
    fn the_bound_follows_the_terrain_under_the_stance_toe() {
        let up = Terrain { left: stairs(0.15), right: stairs(0.15) };
        let down = Terrain { left: stairs(-0.15), right: stairs(-0.15) };
        assert_eq!(knee_bound(&up, 0, 0.5), SLOPE_KNEE_DEG);
        assert_eq!(knee_bound(&up, 0, 2.2), STAIRS_UP_KNEE_DEG);
        assert_eq!(knee_bound(&down, 1, 2.2), STAIRS_DOWN_KNEE_DEG);
        let uneven = Terrain { left: Course::from_segments(&[Segment::Flat { length: 1.0 }, Segment::Profile { points: vec![(0.0, 0.0), (0.2, 0.05), (0.4, 0.0)] }, Segment::Flat { length: 5.0 }]), right: Course::flat() };
        assert_eq!(knee_bound(&uneven, 0, 0.8), UNEVEN_KNEE_DEG);
        assert_eq!(knee_bound(&uneven, 0, 4.0), SLOPE_KNEE_DEG);
    }

    /// One walker row: the right leg in stance, its knee bent `knee_deg`; the left in swing with
    /// its toe `toe_y` up, over flat ground.
    fn row(l: &Layout, knee_deg: f64, toe_y: f64) -> Vec<f64> {
        let mut r = vec![0.0; l.len()];
        let mut set = |n: &str, x: f64, y: f64| {
            r[l.index(&format!("{n}_x")).unwrap()] = x;
            r[l.index(&format!("{n}_y")).unwrap()] = y;
        };
        let a = knee_deg.to_radians();
        set("hip", 0.0, 0.9);
        set("neck", 0.0, 1.4);
        set("knee_r", 0.0, 0.45);
        set("ankle_r", -0.45 * a.sin(), 0.45 - 0.45 * a.cos());
        set("heel_r", -0.45 * a.sin(), 0.0);
        set("toe_r", -0.45 * a.sin(), 0.0);
        set("knee_l", 0.2, 0.5);
        set("ankle_l", 0.2, toe_y);
        set("heel_l", 0.2, toe_y);
        set("toe_l", 0.2, toe_y);
        r[l.index("stance").unwrap()] = 1.0;
        r[l.index("contact_r").unwrap()] = 1.0;
        r
    }

    #[test]
    fn the_excess_is_zero_inside_and_grows_outside() {
        let (l, t) = (Layout::walker(), Terrain { left: Course::flat(), right: Course::flat() });
        let inside = [row(&l, 20.0, 0.1), row(&l, 30.0, 0.2)].concat();
        assert_eq!(excess(&l, &inside, &t), PoseExcess::default());
        let out = excess(&l, &[row(&l, 20.0, 0.1), row(&l, 45.0, 0.3)].concat(), &t);
        assert!((out.stance_knee_over_deg - 10.0).abs() < 1e-9, "{out:?}");
        assert!((out.toe_lift_over_m - 0.05).abs() < 1e-9, "{out:?}");
    }
}
