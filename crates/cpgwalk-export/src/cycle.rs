//! The looping clip (`--loop`): one steady gait cycle, from a touchdown of the left foot to
//! its next, chosen so that its first and last poses are the same.
//!
//! A cycle closes when, between its first and last pose, every joint angle differs by less
//! than [`MAX_ANGLE_DEG`] and every joint's position relative to the `Root` bone (the hip's
//! ground projection) by less than [`MAX_POSITION_M`]. Of the cycles that start at or after the
//! scenario's `steady_from`, the one with the smallest closure error (relative to these
//! limits) is taken; if even that one does not close, there is no loop (an error that says by
//! how much it missed).

use crate::clip::Frame;
use crate::skeleton::{Skeleton, SkeletonOptions};
use cpgwalk::body::BodyParams;
use thiserror::Error;

/// Largest difference of any joint angle between a loop's first and last frame, degrees.
pub const MAX_ANGLE_DEG: f64 = 0.5;
/// Largest distance of any joint between a loop's first and last frame, relative to `Root`, m.
pub const MAX_POSITION_M: f64 = 0.001;

/// How far a cycle's last pose is from its first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closure {
    /// Largest joint angle difference, degrees.
    pub angle_deg: f64,
    /// Largest joint position difference relative to `Root` (any axis), m.
    pub position_m: f64,
}

impl Closure {
    /// The error relative to the limits: below 1 closes.
    pub fn relative(&self) -> f64 {
        (self.angle_deg / MAX_ANGLE_DEG).max(self.position_m / MAX_POSITION_M)
    }
}

/// One gait cycle of the simulation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cycle {
    /// The left touchdown it starts at, simulation time, s.
    pub start: f64,
    /// The next left touchdown, s.
    pub end: f64,
    /// How far its last pose is from its first.
    pub closure: Closure,
    /// Travel of the `Root` bone over the cycle: forward (sim x) and up (ground height), m.
    pub root_displacement: [f64; 2],
}

/// Why there is no looping clip.
#[derive(Debug, Error, PartialEq)]
pub enum CycleError {
    /// Fewer than two left touchdowns at or after `steady_from`.
    #[error("--loop: the walk has no complete gait cycle (left touchdown to left touchdown) after steady_from = {steady_from} s; make the run longer or steady_from earlier")]
    NoCycle {
        /// The scenario's `steady_from`, s.
        steady_from: f64,
    },
    /// No cycle's last pose is within the limits of its first.
    #[error("--loop: no gait cycle closes: the best ({start:.3} s to {end:.3} s) ends {angle_deg:.3}° and {position_m:.4} m from its first pose (at most {MAX_ANGLE_DEG}° and {MAX_POSITION_M} m allowed); the gait does not repeat: {why}")]
    NotClosed {
        /// Start of the best cycle, s.
        start: f64,
        /// Its end, s.
        end: f64,
        /// Its angle error, degrees.
        angle_deg: f64,
        /// Its position error, m.
        position_m: f64,
        /// What in the scenario keeps the gait from repeating, as far as is known.
        why: String,
    },
}

/// The reason given when nothing more is known.
pub const UNKNOWN_CAUSE: &str = "no scheduled change or uneven ground explains it; try a longer run or a later steady_from";

/// The closure error between two frames of a walk on `body`.
pub fn closure(body: &BodyParams, a: &Frame, b: &Frame) -> Closure {
    let (aa, ba) = (&a.angles, &b.angles);
    let angles = |x: &cpgwalk::body::Angles| [x.hip[0], x.hip[1], x.knee[0], x.knee[1], x.shoulder[0], x.shoulder[1], x.elbow[0], x.elbow[1]];
    let angle_deg = angles(aa).iter().zip(angles(ba)).map(|(p, q)| (p - q).abs().to_degrees()).fold(0.0, f64::max);
    let sk = Skeleton::new(body, SkeletonOptions { scale: 1.0, in_place: true });
    let relative = |f: &Frame| {
        let pose = sk.pose(f);
        let w = sk.world_positions(&pose);
        w.iter().map(|p| [p[0] - pose.root[0], p[1] - pose.root[1], p[2] - pose.root[2]]).collect::<Vec<_>>()
    };
    let (pa, pb) = (relative(a), relative(b));
    let position_m = pa.iter().zip(&pb).flat_map(|(p, q)| (0..3).map(move |k| (p[k] - q[k]).abs())).fold(0.0, f64::max);
    Closure { angle_deg, position_m }
}

/// The best-closing cycle between consecutive `left_touchdowns` (frames at those times, in
/// order) that start at or after `steady_from`.
pub fn choose(body: &BodyParams, left_touchdowns: &[Frame], steady_from: f64) -> Result<Cycle, CycleError> {
    let cycles = left_touchdowns.windows(2).filter(|w| w[0].t >= steady_from).map(|w| Cycle {
        start: w[0].t,
        end: w[1].t,
        closure: closure(body, &w[0], &w[1]),
        root_displacement: [w[1].hip[0] - w[0].hip[0], w[1].ground - w[0].ground],
    });
    let best = cycles.min_by(|a, b| a.closure.relative().total_cmp(&b.closure.relative())).ok_or(CycleError::NoCycle { steady_from })?;
    if best.closure.relative() < 1.0 {
        Ok(best)
    } else {
        Err(CycleError::NotClosed { start: best.start, end: best.end, angle_deg: best.closure.angle_deg, position_m: best.closure.position_m, why: UNKNOWN_CAUSE.into() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cpgwalk::body::Angles;

    fn frame(t: f64, x: f64, knee: f64) -> Frame {
        Frame { t, hip: [x, 0.85], ground: 0.0, angles: Angles { hip: [0.2, -0.2], knee: [knee, 0.4], ..Angles::default() } }
    }

    #[test]
    fn chooses_the_best_closing_steady_cycle() {
        let body = BodyParams::default();
        // Same pose 1 m further: closes exactly; the travel is the root displacement.
        let c = closure(&body, &frame(0.0, 0.0, 0.3), &frame(1.0, 1.0, 0.3));
        assert!(c.angle_deg < 1e-12 && c.position_m < 1e-12, "{c:?}");
        // 0.01 rad of knee: 0.57°, too much; the toe moves by ~4.5 mm.
        let c = closure(&body, &frame(0.0, 0.0, 0.3), &frame(1.0, 1.0, 0.31));
        assert!((c.angle_deg - 0.573).abs() < 1e-3 && c.position_m > 0.004 && c.relative() > 1.0, "{c:?}");
        let tds = [frame(0.0, 0.0, 0.5), frame(1.0, 1.0, 0.3), frame(2.0, 2.1, 0.3002), frame(3.0, 3.2, 0.3)];
        let best = choose(&body, &tds, 0.5).unwrap();
        assert_eq!((best.start, best.end), (1.0, 2.0));
        assert!((best.root_displacement[0] - 1.1).abs() < 1e-12);
        assert_eq!(choose(&body, &tds, 2.5), Err(CycleError::NoCycle { steady_from: 2.5 }));
        let bad = [frame(0.0, 0.0, 0.3), frame(1.0, 1.0, 0.35)];
        assert!(matches!(choose(&body, &bad, 0.0), Err(CycleError::NotClosed { .. })));
    }
}
