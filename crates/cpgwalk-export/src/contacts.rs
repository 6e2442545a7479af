//! Foot contacts of an animation clip, for engines (footstep events, foot locking): each
//! foot's contact intervals and the gait-cycle phase of every frame. They become the
//! `--contacts` JSON sidecar and the `extras` of the glTF animation.
//!
//! The walker stands on one foot at a time and changes its stance foot only at a touchdown
//! (see `cpgwalk::walker`), so a foot's contact is constant between touchdowns: the intervals
//! are built from the trajectory's `contact_l`/`contact_r` columns at the start and at every
//! touchdown. An interval `[start, end]` means the foot is in contact for `start <= t < end`;
//! at `end` the other foot has landed. The last interval of a clip ends at its last frame;
//! that instant belongs to it for a whole run, and for a loop (whose last frame is its first,
//! a left touchdown) to the interval that starts at 0.
//! Times are clip times, s: 0 at the clip's first frame.

use serde_json::{json, Value};

/// The foot contacts of a clip.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Contacts {
    /// Contact intervals of the left (0) and the right (1) foot, clip time, s.
    pub intervals: [Vec<[f64; 2]>; 2],
    /// Gait-cycle phase of every frame in [0, 1] (0 at a left touchdown, 1 at the next), or
    /// `None` before the first and after the last complete cycle.
    pub phase: Vec<Option<f64>>,
}

/// The contact intervals, clip time, over the clip `[t0, t1]` (simulation time, s).
/// `changes` are the simulation times at which contact may change (the run's start and every
/// touchdown, increasing) with the feet's contact flags from then on.
pub fn intervals(changes: &[(f64, [bool; 2])], t0: f64, t1: f64) -> [Vec<[f64; 2]>; 2] {
    let mut out: [Vec<[f64; 2]>; 2] = Default::default();
    for (foot, list) in out.iter_mut().enumerate() {
        let mut push = |a: f64, b: f64| {
            let (a, b) = (a.max(t0), b.min(t1));
            if b > a {
                list.push([a - t0, b - t0]);
            }
        };
        let mut start: Option<f64> = None;
        for &(t, flags) in changes {
            match (flags[foot], start) {
                (true, None) => start = Some(t),
                (false, Some(a)) => {
                    push(a, t);
                    start = None;
                }
                _ => {}
            }
        }
        if let Some(a) = start {
            push(a, f64::INFINITY);
        }
    }
    out
}

/// The gait-cycle phase at each of `times` (simulation time, s) for the cycles between
/// consecutive `left_touchdowns` (increasing): `(t - a) / (b - a)` in the cycle `[a, b)`
/// that holds `t`, `None` outside every cycle.
pub fn phases(times: impl Iterator<Item = f64>, left_touchdowns: &[f64]) -> Vec<Option<f64>> {
    times
        .map(|t| {
            let k = left_touchdowns.partition_point(|&a| a <= t);
            (k >= 1 && k < left_touchdowns.len()).then(|| {
                let (a, b) = (left_touchdowns[k - 1], left_touchdowns[k]);
                (t - a) / (b - a)
            })
        })
        .collect()
}

impl Contacts {
    /// The intervals as JSON: `{"left": [[start, end], ...], "right": [...]}`, s.
    pub fn intervals_json(&self) -> Value {
        json!({ "left": self.intervals[0], "right": self.intervals[1] })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alternating_stance_gives_alternating_intervals() {
        // Left stance from 0, right lands at 0.5, left at 1.0, right at 1.6; run to 2 s.
        let changes = [(0.0, [true, false]), (0.5, [false, true]), (1.0, [true, false]), (1.6, [false, true])];
        let iv = intervals(&changes, 0.0, 2.0);
        assert_eq!(iv[0], vec![[0.0, 0.5], [1.0, 1.6]]);
        assert_eq!(iv[1], vec![[0.5, 1.0], [1.6, 2.0]]);
        // A clip from 0.7 to 1.3: cut and shifted to clip time.
        let iv = intervals(&changes, 0.7, 1.3);
        assert_eq!(iv[0].len(), 1);
        assert!((iv[0][0][0] - 0.3).abs() < 1e-12 && (iv[0][0][1] - 0.6).abs() < 1e-12);
        assert!((iv[1][0][0]).abs() < 1e-12 && (iv[1][0][1] - 0.3).abs() < 1e-12);
        // A foot that lands again while already in contact (both flags stay): one interval.
        let iv = intervals(&[(0.0, [true, false]), (0.4, [true, false])], 0.0, 1.0);
        assert_eq!(iv, [vec![[0.0, 1.0]], vec![]]);
        // Double support (both feet down) is kept per foot.
        let iv = intervals(&[(0.0, [true, true]), (0.4, [false, true])], 0.0, 1.0);
        assert_eq!(iv, [vec![[0.0, 0.4]], vec![[0.0, 1.0]]]);
    }

    #[test]
    fn phase_runs_from_zero_to_one_within_each_cycle() {
        let td = [1.0, 2.0, 4.0];
        let p = phases([0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0].into_iter(), &td);
        assert_eq!(p, vec![None, Some(0.0), Some(0.5), Some(0.0), Some(0.5), None, None]);
    }
}
