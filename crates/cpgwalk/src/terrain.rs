//! Ground courses: a polyline of heights over x, built from flat, slope, stairs and profile
//! segments. A course starts at x = 0, height 0, and continues flat after its last point.
//! Stairs make vertical faces (two points with the same x); at such an x the ground is the
//! height beyond the face (the upper one for a riser, the lower one for a drop).

use crate::vec2::Vec2;

/// One segment of a course, as compiled.
#[derive(Clone, Debug, PartialEq)]
pub enum Segment {
    /// Level ground of a horizontal length, m.
    Flat {
        /// Horizontal length, m.
        length: f64,
    },
    /// A slope of `angle_deg` (positive uphill) over a horizontal length, m.
    Slope {
        /// Angle, degrees, positive = uphill.
        angle_deg: f64,
        /// Horizontal length, m.
        length: f64,
    },
    /// `count` steps, each a vertical face of `rise` (negative = down) then a tread of `run`.
    Stairs {
        /// Number of steps.
        count: u32,
        /// Height of each step, m (negative = down).
        rise: f64,
        /// Depth of each tread, m.
        run: f64,
    },
    /// A polyline relative to the segment start, x strictly increasing.
    Profile {
        /// Points `(dx, dy)`, m.
        points: Vec<(f64, f64)>,
    },
}

/// A ground course: points with non-decreasing x (equal x = a vertical face).
#[derive(Clone, Debug, PartialEq)]
pub struct Course {
    points: Vec<Vec2>,
}

impl Default for Course {
    fn default() -> Self {
        Course::flat()
    }
}

impl Course {
    /// Level ground everywhere.
    pub fn flat() -> Course {
        Course { points: vec![Vec2::new(0.0, 0.0)] }
    }

    /// Builds a course from its segments, starting at (0, 0).
    pub fn from_segments(segments: &[Segment]) -> Course {
        let mut p = vec![Vec2::new(0.0, 0.0)];
        let mut at = Vec2::new(0.0, 0.0);
        for s in segments {
            match s {
                Segment::Flat { length } => {
                    at = Vec2::new(at.x + length, at.y);
                    p.push(at);
                }
                Segment::Slope { angle_deg, length } => {
                    at = Vec2::new(at.x + length, at.y + length * libm::tan(angle_deg.to_radians()));
                    p.push(at);
                }
                Segment::Stairs { count, rise, run } => {
                    for _ in 0..*count {
                        at = Vec2::new(at.x, at.y + rise);
                        p.push(at);
                        at = Vec2::new(at.x + run, at.y);
                        p.push(at);
                    }
                }
                Segment::Profile { points } => {
                    let base = at;
                    for &(dx, dy) in points {
                        at = Vec2::new(base.x + dx, base.y + dy);
                        p.push(at);
                    }
                }
            }
        }
        // Drop zero-length repeats so every pair of points is a real edge.
        p.dedup_by(|b, a| a.x == b.x && a.y == b.y);
        Course { points: p }
    }

    /// The polyline's points.
    pub fn points(&self) -> &[Vec2] {
        &self.points
    }

    /// Index of the last point with `x <= x` (0 if before the start).
    fn index(&self, x: f64) -> usize {
        self.points.partition_point(|p| p.x <= x).saturating_sub(1)
    }

    /// Ground height at `x`, m. Before the course: the start height; after: the last height;
    /// exactly at a vertical face: the height beyond it.
    pub fn height(&self, x: f64) -> f64 {
        let i = self.index(x);
        let a = self.points[i];
        match self.points.get(i + 1) {
            Some(b) if b.x > a.x && x >= a.x => a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x),
            _ => a.y,
        }
    }

    /// Vertical faces (risers and drops) whose x lies in `[x0, x1]`: `(x, low, high, rises)`,
    /// `rises` true when the ground is higher beyond the face (a riser), false for a drop.
    pub fn faces_in(&self, x0: f64, x1: f64) -> impl Iterator<Item = (f64, f64, f64, bool)> + '_ {
        let start = self.points.partition_point(|p| p.x < x0).saturating_sub(1);
        self.points[start..]
            .windows(2)
            .take_while(move |w| w[0].x <= x1)
            .filter(move |w| w[0].x == w[1].x && w[0].x >= x0)
            .map(|w| (w[0].x, w[0].y.min(w[1].y), w[0].y.max(w[1].y), w[1].y > w[0].y))
    }

    /// Corner points (polyline vertices) with x in `[x0, x1]`.
    pub fn vertices_in(&self, x0: f64, x1: f64) -> impl Iterator<Item = Vec2> + '_ {
        let start = self.points.partition_point(|p| p.x < x0);
        self.points[start..].iter().take_while(move |p| p.x <= x1).copied()
    }

    /// How far the highest ground vertex strictly between the ends of segment `a`–`b` (in x)
    /// rises above the segment, m (≤ 0 when the segment passes above every vertex). This is
    /// how a shank cuts a stair nosing while both its ends are above the ground.
    pub fn depth_under_segment(&self, a: Vec2, b: Vec2) -> f64 {
        let dx = b.x - a.x;
        self.vertices_in(a.x.min(b.x), a.x.max(b.x))
            .filter_map(|v| {
                let u = if dx.abs() < 1e-12 { 1.0 } else { (v.x - a.x) / dx };
                (u > 0.0 && u < 1.0).then(|| v.y - (a.y + u * (b.y - a.y)))
            })
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Horizontal extent of the defined part, m.
    pub fn end_x(&self) -> f64 {
        self.points.last().map_or(0.0, |p| p.x)
    }
}

/// The ground under each foot: one shared course or one per foot (the paper's Fig. 13).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Terrain {
    /// Course under the left foot.
    pub left: Course,
    /// Course under the right foot.
    pub right: Course,
}

impl Terrain {
    /// The course of a foot (0 = left, 1 = right).
    pub fn course(&self, foot: usize) -> &Course {
        if foot == 0 {
            &self.left
        } else {
            &self.right
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heights_of_a_mixed_course() {
        let c = Course::from_segments(&[
            Segment::Flat { length: 1.0 },
            Segment::Slope { angle_deg: 45.0, length: 1.0 },
            Segment::Stairs { count: 2, rise: 0.15, run: 0.3 },
            Segment::Profile { points: vec![(0.0, 0.0), (0.5, 0.05), (1.0, 0.0)] },
        ]);
        assert_eq!(c.height(-1.0), 0.0);
        assert_eq!(c.height(0.5), 0.0);
        assert!((c.height(1.5) - 0.5).abs() < 1e-12);
        // First riser at x = 2: the upper height from x = 2 on.
        assert!((c.height(1.9999) - 0.9999).abs() < 1e-9);
        assert!((c.height(2.0) - 1.15).abs() < 1e-12);
        assert!((c.height(2.3) - 1.30).abs() < 1e-12);
        assert!((c.height(2.6 + 0.25) - 1.325).abs() < 1e-12);
        assert!((c.height(10.0) - 1.30).abs() < 1e-12);
        let faces: Vec<_> = c.faces_in(0.0, 5.0).collect();
        assert_eq!(faces.len(), 2);
        assert_eq!(faces[0].0, 2.0);
        assert!((faces[0].2 - faces[0].1 - 0.15).abs() < 1e-12);
    }

    #[test]
    fn stairs_down() {
        let c = Course::from_segments(&[Segment::Flat { length: 1.0 }, Segment::Stairs { count: 3, rise: -0.15, run: 0.3 }]);
        assert!((c.height(1.0) + 0.15).abs() < 1e-12);
        assert!((c.height(0.999) - 0.0).abs() < 1e-12);
        assert!((c.height(2.0) + 0.45).abs() < 1e-12);
    }
}
