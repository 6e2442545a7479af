//! Human gait measures from the trajectory's points (docs/metrics.md, "Human measures").
//!
//! Pure: rows in (read by column name through [`Layout`]), numbers out. Nothing here reads the
//! model's own angle variables or contact flags: a foot is *down* by the one contact rule of
//! [`crate::gait_timing`] (a heel or toe near the ground and at rest); every angle is measured
//! from the segment directions between points.
//! The same functions serve `metrics.json`, `gait_cycle.csv` ([`crate::gait_cycle`]) and any
//! caller with rows (the viewer through the wasm).

use crate::gait_timing::{point_down, slower_speed};
use crate::layout::Layout;
use crate::vec2::Vec2;
use serde::Serialize;

/// A foot shorter than this (heel to toe) is a point foot: it has no ankle angle, m.
pub const POINT_FOOT_M: f64 = 1e-3;

/// The points of one sampled row that the measures use (m; index 0 = left, 1 = right).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Frame {
    /// Time, s.
    pub t: f64,
    /// Hip.
    pub hip: Vec2,
    /// Neck (the shoulders).
    pub neck: Vec2,
    /// Knees.
    pub knee: [Vec2; 2],
    /// Ankles (the shank's lower end).
    pub ankle: [Vec2; 2],
    /// Heels.
    pub heel: [Vec2; 2],
    /// Toes (the tip of the foot).
    pub toe: [Vec2; 2],
    /// Elbows.
    pub elbow: [Vec2; 2],
}

/// The column indices of a [`Frame`] in a row.
struct Cols {
    t: usize,
    single: [(usize, usize); 2],
    pairs: [[(usize, usize); 2]; 5],
}

fn point(l: &Layout, name: &str) -> Option<(usize, usize)> {
    Some((l.index(&format!("{name}_x"))?, l.index(&format!("{name}_y"))?))
}

impl Cols {
    fn of(l: &Layout) -> Option<Cols> {
        let pair = |n: &str| Some([point(l, &format!("{n}_l"))?, point(l, &format!("{n}_r"))?]);
        Some(Cols {
            t: l.index("t")?,
            single: [point(l, "hip")?, point(l, "neck")?],
            pairs: [pair("knee")?, pair("ankle")?, pair("heel")?, pair("toe")?, pair("elbow")?],
        })
    }

    fn frame(&self, row: &[f64]) -> Frame {
        let p = |(x, y): (usize, usize)| Vec2::new(row[x], row[y]);
        let two = |k: usize| [p(self.pairs[k][0]), p(self.pairs[k][1])];
        Frame { t: row[self.t], hip: p(self.single[0]), neck: p(self.single[1]), knee: two(0), ankle: two(1), heel: two(2), toe: two(3), elbow: two(4) }
    }
}

/// The frames of `rows` (row-major, `layout.len()` values each); `None` if the layout is not a
/// walker's (it lacks a point the measures need).
pub fn frames(layout: &Layout, rows: &[f64]) -> Option<Vec<Frame>> {
    let c = Cols::of(layout)?;
    let n = layout.len().max(1);
    Some(rows.chunks_exact(n).map(|r| c.frame(r)).collect())
}

fn signed_angle(from: Vec2, to: Vec2) -> f64 {
    libm::atan2(from.x * to.y - from.y * to.x, from.x * to.x + from.y * to.y)
}

/// Angle of the segment `a → b` from the downward vertical, + forward, rad.
pub fn from_vertical(a: Vec2, b: Vec2) -> f64 {
    let d = b - a;
    libm::atan2(d.x, -d.y)
}

/// Thigh angle of leg `s` from the vertical, + forward (flexion), rad.
pub fn thigh(f: &Frame, s: usize) -> f64 {
    from_vertical(f.hip, f.knee[s])
}

/// Knee flexion of leg `s`: the angle from the shank to the thigh's line, + when the shank is
/// behind it, rad (0 straight).
pub fn knee(f: &Frame, s: usize) -> f64 {
    signed_angle(f.ankle[s] - f.knee[s], f.knee[s] - f.hip)
}

/// Ankle angle of leg `s`: the foot (heel → toe) against the perpendicular to the shank, +
/// dorsiflexion, rad; `None` for a point foot.
pub fn ankle(f: &Frame, s: usize) -> Option<f64> {
    let foot = f.toe[s] - f.heel[s];
    let down = f.ankle[s] - f.knee[s];
    (foot.length() >= POINT_FOOT_M).then(|| signed_angle(Vec2::new(-down.y, down.x), foot))
}

/// Upper-arm angle of arm `s` from the vertical, + forward, rad.
pub fn shoulder(f: &Frame, s: usize) -> f64 {
    from_vertical(f.neck, f.elbow[s])
}

/// Whether each foot is down in each frame by the contact rule ([`point_down`]: its heel or
/// toe near the ground and at rest); `ground(foot, x)` is the ground height under `x` on that
/// foot's course, m.
pub fn contacts(frames: &[Frame], ground: impl Fn(usize, f64) -> f64) -> Vec<[bool; 2]> {
    let down = |i: usize, s: usize, at: &dyn Fn(&Frame) -> Vec2| {
        let p = at(&frames[i]);
        point_down(p.y - ground(s, p.x), slower_speed(frames.len(), i, |k| frames[k].t, |a, b| (at(&frames[b]) - at(&frames[a])).length()))
    };
    (0..frames.len()).map(|i| [0, 1].map(|s| down(i, s, &|f: &Frame| f.heel[s]) || down(i, s, &|f: &Frame| f.toe[s]))).collect()
}

/// The steady strides of foot `s`: `(first, next)` frame indices of consecutive touchdowns
/// (a frame where the foot is down and was not in the frame before) at or after `from` s.
pub fn strides(frames: &[Frame], down: &[[bool; 2]], s: usize, from: f64) -> Vec<(usize, usize)> {
    let td: Vec<usize> = (1..frames.len()).filter(|&i| down[i][s] && !down[i - 1][s] && frames[i].t >= from).collect();
    td.windows(2).map(|w| (w[0], w[1])).collect()
}

/// The human measures of `metrics.json` (docs/metrics.md): each a mean over the steady strides
/// of both legs (`null` when there are fewer than two touchdowns of a foot in the steady
/// part; the ankle peaks also with point feet). Fractions are of the time, angles in degrees.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Measures {
    /// Fraction of the time both feet are down.
    pub double_support_fraction: Option<f64>,
    /// Fraction of the time a foot is down (mean of the two feet).
    pub stance_fraction: Option<f64>,
    /// Peak knee flexion in swing, °.
    pub knee_peak_swing_deg: Option<f64>,
    /// Peak knee flexion in the first half of stance (after heel strike), °.
    pub knee_peak_stance_deg: Option<f64>,
    /// Largest thigh angle forward of the vertical, °.
    pub hip_flexion_peak_deg: Option<f64>,
    /// Smallest thigh angle (negative: behind the vertical), °.
    pub hip_extension_peak_deg: Option<f64>,
    /// Largest ankle angle (+ dorsiflexion), °.
    pub ankle_dorsiflexion_peak_deg: Option<f64>,
    /// Smallest ankle angle (negative: plantarflexion), °.
    pub ankle_plantarflexion_peak_deg: Option<f64>,
    /// Range of the upper arm's angle within a stride, °.
    pub arm_swing_deg: Option<f64>,
    /// Smallest height of the swing toe above the ground in the middle half of a swing, over
    /// every steady swing, m.
    pub toe_clearance_min_m: Option<f64>,
    /// Range of the hip's height within a stride after removing its straight-line trend, m.
    pub hip_vertical_excursion_m: Option<f64>,
}

fn mean(v: impl IntoIterator<Item = f64>) -> Option<f64> {
    let (mut s, mut n) = (0.0, 0usize);
    for x in v {
        s += x;
        n += 1;
    }
    (n > 0).then(|| s / n as f64)
}

fn range_of(v: impl Iterator<Item = f64>) -> (f64, f64) {
    v.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| (lo.min(x), hi.max(x)))
}

/// One stride of one leg: its frames and where its stance ends.
struct Stride<'a> {
    leg: usize,
    f: &'a [Frame],
    down: &'a [[bool; 2]],
    /// Frames of the stance from the touchdown (index 0) on.
    stance: usize,
}

impl<'a> Stride<'a> {
    fn new(leg: usize, frames: &'a [Frame], down: &'a [[bool; 2]], (a, b): (usize, usize)) -> Self {
        let (f, down) = (&frames[a..b], &down[a..b]);
        let stance = down.iter().position(|d| !d[leg]).unwrap_or(f.len());
        Stride { leg, f, down, stance }
    }

    fn max(&self, v: impl Fn(&Frame) -> f64) -> f64 {
        range_of(self.f.iter().map(v)).1
    }

    fn min(&self, v: impl Fn(&Frame) -> f64) -> f64 {
        range_of(self.f.iter().map(v)).0
    }

    fn swing(&self) -> impl Iterator<Item = (usize, &Frame)> {
        self.f.iter().enumerate().filter(|(i, _)| !self.down[*i][self.leg])
    }

    fn knee_swing(&self) -> Option<f64> {
        self.swing().map(|(_, f)| knee(f, self.leg)).reduce(f64::max)
    }

    fn knee_stance(&self) -> Option<f64> {
        self.f[..self.stance.div_ceil(2)].iter().map(|f| knee(f, self.leg)).reduce(f64::max)
    }

    fn toe_clearance(&self, ground: &impl Fn(usize, f64) -> f64) -> Option<f64> {
        let swing: Vec<&Frame> = self.swing().map(|(_, f)| f).collect();
        let (a, b) = (swing.len() / 4, (3 * swing.len()).div_ceil(4));
        swing[a..b].iter().map(|f| f.toe[self.leg].y - ground(self.leg, f.toe[self.leg].x)).reduce(f64::min)
    }

    fn hip_excursion(&self) -> f64 {
        let (first, last) = (self.f[0], self.f[self.f.len() - 1]);
        let span = (last.t - first.t).max(1e-12);
        let (lo, hi) = range_of(self.f.iter().map(|f| f.hip.y - first.hip.y - (last.hip.y - first.hip.y) * (f.t - first.t) / span));
        hi - lo
    }

    fn ankle_range(&self) -> Option<(f64, f64)> {
        let a: Option<Vec<f64>> = self.f.iter().map(|f| ankle(f, self.leg)).collect();
        a.filter(|a| !a.is_empty()).map(|a| range_of(a.into_iter()))
    }
}

/// Fraction of the frames in `from..to` where `pred` holds.
fn fraction(down: &[[bool; 2]], (from, to): (usize, usize), pred: impl Fn(&[bool; 2]) -> bool) -> f64 {
    down[from..to].iter().filter(|d| pred(d)).count() as f64 / (to - from).max(1) as f64
}

/// The [`Measures`] of `rows` over their steady part (from `steady_from` s), with the ground
/// `ground(foot, x)`; all `null` for a layout without the walker's points.
pub fn measures(layout: &Layout, rows: &[f64], steady_from: f64, ground: impl Fn(usize, f64) -> f64) -> Measures {
    let Some(frames) = frames(layout, rows) else { return Measures::default() };
    let down = contacts(&frames, &ground);
    let per_leg = [0, 1].map(|s| strides(&frames, &down, s, steady_from));
    if per_leg.iter().any(|v| v.is_empty()) {
        return Measures::default();
    }
    let span = |s: usize| (per_leg[s][0].0, per_leg[s][per_leg[s].len() - 1].1);
    let all: Vec<Stride> = [0, 1].iter().flat_map(|&s| per_leg[s].iter().map(move |&w| (s, w))).map(|(s, w)| Stride::new(s, &frames, &down, w)).collect();
    let deg = |v: Option<f64>| v.map(f64::to_degrees);
    let ankles: Option<Vec<(f64, f64)>> = all.iter().map(Stride::ankle_range).collect();
    Measures {
        double_support_fraction: Some(fraction(&down, span(0), |d| d[0] && d[1])),
        stance_fraction: mean([0, 1].map(|s| fraction(&down, span(s), |d| d[s]))),
        knee_peak_swing_deg: deg(mean(all.iter().filter_map(Stride::knee_swing))),
        knee_peak_stance_deg: deg(mean(all.iter().filter_map(Stride::knee_stance))),
        hip_flexion_peak_deg: deg(mean(all.iter().map(|w| w.max(|f| thigh(f, w.leg))))),
        hip_extension_peak_deg: deg(mean(all.iter().map(|w| w.min(|f| thigh(f, w.leg))))),
        ankle_dorsiflexion_peak_deg: deg(ankles.as_ref().and_then(|a| mean(a.iter().map(|r| r.1)))),
        ankle_plantarflexion_peak_deg: deg(ankles.as_ref().and_then(|a| mean(a.iter().map(|r| r.0)))),
        arm_swing_deg: deg(mean(all.iter().flat_map(|w| [0, 1].map(|a| w.max(|f| shoulder(f, a)) - w.min(|f| shoulder(f, a)))))),
        toe_clearance_min_m: all.iter().filter_map(|w| w.toe_clearance(&ground)).reduce(f64::min),
        hip_vertical_excursion_m: mean(per_leg[0].iter().map(|&w| Stride::new(0, &frames, &down, w).hip_excursion())),
    }
}
