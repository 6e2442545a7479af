//! Gait timing measured from the points of a trajectory (issue 10): which feet are on the
//! ground at each sample, and from that the double-support fraction (both feet down), each
//! foot's stance fraction (its duty factor) and the flight fraction (neither down).
//!
//! People walking at about 1.3 m/s: both feet down about 20 % of the cycle, each foot about
//! 60 % (stance = 50 % + half the double support), never neither (Perry, *Gait Analysis*,
//! 1992; Winter 2009).
//!
//! The one contact rule (docs/metrics.md, "Contact"): a foot point is *down* in a sample when
//! it is within [`CONTACT_HEIGHT_M`] of the ground under it and the slower of its speeds into
//! and out of that sample is at most [`CONTACT_SPEED_MPS`]; a foot is down while its heel or
//! its toe is. `metrics.json` (`human.rs`), `gait_cycle.csv` and the tests all use it.
//!
//! Pure: it reads points and heights, not the model's own contact flags.

/// A foot point this close above the ground under it (or below it) can be down, m. It only
/// separates a foot on the ground from one in the air; the speed decides the rest.
pub const CONTACT_HEIGHT_M: f64 = 0.005;

/// A foot point moving faster than this both into and out of a sample is not down, m/s: a
/// swing toe skimming the ground at walking speed (metres a second) is not a contact, a
/// resting heel or toe (0) is, and a point that lands (or lifts) is down from its first
/// (until its last) sample.
pub const CONTACT_SPEED_MPS: f64 = 0.25;

/// Whether a foot point `height` m above the ground under it, moving at `speed` m/s (the
/// slower of its speeds into and out of the sample, [`slower_speed`]), is down.
pub fn point_down(height: f64, speed: f64) -> bool {
    height <= CONTACT_HEIGHT_M && speed <= CONTACT_SPEED_MPS
}

/// The slower of a point's speeds into and out of sample `i` of `n` (a point that lands is
/// down from its first sample, one that lifts off until its last), m/s; `t(k)` is sample k's
/// time, `dist(a, b)` how far the point moved from sample a to b. One sample: 0.
pub fn slower_speed(n: usize, i: usize, t: impl Fn(usize) -> f64, dist: impl Fn(usize, usize) -> f64) -> f64 {
    let between = |a: usize, b: usize| {
        let dt = t(b) - t(a);
        if dt > 0.0 { dist(a, b) / dt } else { f64::INFINITY }
    };
    match (i > 0, i + 1 < n) {
        (true, true) => between(i - 1, i).min(between(i, i + 1)),
        (true, false) => between(i - 1, i),
        (false, true) => between(i, i + 1),
        (false, false) => 0.0,
    }
}

/// Timing over a run of samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Timing {
    /// Fraction of samples with both feet on the ground.
    pub double_support: f64,
    /// Fraction of samples each foot (left, right) is on the ground: its duty factor.
    pub stance: [f64; 2],
    /// Fraction of samples with neither foot on the ground.
    pub flight: f64,
    /// Number of samples.
    pub samples: usize,
}

/// Timing of a sequence of (left, right) contacts; `None` for no samples.
pub fn timing(contacts: impl IntoIterator<Item = [bool; 2]>) -> Option<Timing> {
    let (mut n, mut both, mut none, mut down) = (0usize, 0usize, 0usize, [0usize; 2]);
    for c in contacts {
        n += 1;
        both += (c[0] && c[1]) as usize;
        none += (!c[0] && !c[1]) as usize;
        for f in 0..2 {
            down[f] += c[f] as usize;
        }
    }
    if n == 0 {
        return None;
    }
    let frac = |k: usize| k as f64 / n as f64;
    Some(Timing { double_support: frac(both), stance: [frac(down[0]), frac(down[1])], flight: frac(none), samples: n })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One human-like cycle of 100 samples: left down 0..60, right down 50..100 and 0..10.
    fn cycle() -> Vec<[bool; 2]> {
        (0..100).map(|i| [i < 60, !(10..50).contains(&i)]).collect()
    }

    #[test]
    fn a_human_cycle_has_twenty_percent_double_support() {
        let t = timing(cycle()).unwrap();
        assert_eq!(t.samples, 100);
        assert!((t.double_support - 0.20).abs() < 1e-12, "{t:?}");
        assert!((t.stance[0] - 0.60).abs() < 1e-12 && (t.stance[1] - 0.60).abs() < 1e-12);
        assert_eq!(t.flight, 0.0);
    }

    #[test]
    fn a_point_footed_alternation_has_none_and_a_run_has_flight() {
        let walk: Vec<[bool; 2]> = (0..100).map(|i| [i < 50, i >= 50]).collect();
        let t = timing(walk).unwrap();
        assert_eq!((t.double_support, t.stance, t.flight), (0.0, [0.5, 0.5], 0.0));
        let run: Vec<[bool; 2]> = (0..100).map(|i| [i < 30, (50..80).contains(&i)]).collect();
        let t = timing(run).unwrap();
        assert!((t.flight - 0.4).abs() < 1e-12 && t.double_support == 0.0);
        assert!(timing(Vec::new()).is_none());
    }

    #[test]
    fn a_point_is_down_near_the_ground_and_at_rest() {
        assert!(point_down(0.0, 0.0) && point_down(-0.01, 0.0) && point_down(CONTACT_HEIGHT_M, CONTACT_SPEED_MPS));
        // In the air, or skimming the ground at a swing's speed: not down.
        assert!(!point_down(CONTACT_HEIGHT_M + 1e-4, 0.0));
        assert!(!point_down(0.0005, 6.0));
    }

    #[test]
    fn a_landing_point_is_down_from_its_first_sample() {
        // Positions 0, 1, 1, 1, 2 (m) at 1 s apart: moving into sample 1 but not out of it.
        let x: [f64; 5] = [0.0, 1.0, 1.0, 1.0, 2.0];
        let v: Vec<f64> = (0..5).map(|i| slower_speed(5, i, |k| k as f64, |a, b| (x[b] - x[a]).abs())).collect();
        assert_eq!(v, vec![1.0, 0.0, 0.0, 0.0, 1.0]);
        assert_eq!(slower_speed(1, 0, |_| 0.0, |_, _| 1.0), 0.0);
        // Two samples at the same time: no finite speed between them.
        assert_eq!(slower_speed(2, 0, |_| 0.0, |_, _| 1.0), f64::INFINITY);
    }
}
