//! Gait-cycle curves: the left leg's hip, knee and ankle angle at each percent of the cycle,
//! mean and standard deviation over the steady strides (docs/metrics.md, "Gait cycle").
//!
//! Pure, from the trajectory's points like [`crate::human`]: a cycle runs from a touchdown of
//! the left foot (its first point down, the heel when it has one) to its next touchdown; each
//! stride is resampled at 0, 1, …, 100 % of its duration by linear interpolation between
//! rows, and the strides are averaged. Angles in degrees: hip = thigh from the vertical
//! (+ flexion), knee = flexion, ankle = + dorsiflexion (`None` with point feet).

use crate::human::{self, Frame};
use crate::layout::Layout;
use serde::Serialize;

/// Samples per cycle: 0, 1, …, 100 %.
pub const PERCENTS: usize = 101;

/// The leg the cycle is of (`"l"`).
pub const LEG: &str = "l";

/// One angle over the cycle, °.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Curve {
    /// Mean over the strides at each percent.
    pub mean: Vec<f64>,
    /// Sample standard deviation over the strides at each percent (0 for one stride).
    pub sd: Vec<f64>,
}

/// The gait cycle of the left leg.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GaitCycle {
    /// Number of steady strides averaged.
    pub strides: usize,
    /// Thigh angle from the vertical, + flexion, °.
    pub hip: Curve,
    /// Knee flexion, °.
    pub knee: Curve,
    /// Ankle angle, + dorsiflexion, °; `None` with point feet.
    pub ankle: Option<Curve>,
}

/// `value` resampled over the stride `a..=b` at each percent of its duration.
fn resample(frames: &[Frame], (a, b): (usize, usize), value: &impl Fn(&Frame) -> f64) -> Vec<f64> {
    let (t0, t1) = (frames[a].t, frames[b].t);
    let mut j = a;
    (0..PERCENTS)
        .map(|p| {
            let t = t0 + (t1 - t0) * p as f64 / (PERCENTS - 1) as f64;
            while j + 1 < b && frames[j + 1].t <= t {
                j += 1;
            }
            let (f, g) = (&frames[j], &frames[j + 1]);
            let w = if g.t > f.t { ((t - f.t) / (g.t - f.t)).clamp(0.0, 1.0) } else { 0.0 };
            value(f) * (1.0 - w) + value(g) * w
        })
        .collect()
}

fn curve(frames: &[Frame], strides: &[(usize, usize)], value: impl Fn(&Frame) -> f64) -> Curve {
    let all: Vec<Vec<f64>> = strides.iter().map(|&w| resample(frames, w, &value)).collect();
    let n = all.len() as f64;
    let mean: Vec<f64> = (0..PERCENTS).map(|p| all.iter().map(|s| s[p]).sum::<f64>() / n).collect();
    let sd = (0..PERCENTS)
        .map(|p| if all.len() < 2 { 0.0 } else { (all.iter().map(|s| (s[p] - mean[p]).powi(2)).sum::<f64>() / (n - 1.0)).sqrt() })
        .collect();
    Curve { mean, sd }
}

/// The left leg's [`GaitCycle`] over the steady strides of `rows` (from `steady_from` s), with
/// the ground `ground(foot, x)`; `None` without a complete steady stride or walker points.
pub fn gait_cycle(layout: &Layout, rows: &[f64], steady_from: f64, ground: impl Fn(usize, f64) -> f64) -> Option<GaitCycle> {
    let frames = human::frames(layout, rows)?;
    let down = human::contacts(&frames, ground);
    let strides = human::strides(&frames, &down, 0, steady_from);
    if strides.is_empty() {
        return None;
    }
    let point_feet = frames.iter().any(|f| human::ankle(f, 0).is_none());
    Some(GaitCycle {
        strides: strides.len(),
        hip: curve(&frames, &strides, |f| human::thigh(f, 0).to_degrees()),
        knee: curve(&frames, &strides, |f| human::knee(f, 0).to_degrees()),
        ankle: (!point_feet).then(|| curve(&frames, &strides, |f| human::ankle(f, 0).unwrap_or(0.0).to_degrees())),
    })
}
