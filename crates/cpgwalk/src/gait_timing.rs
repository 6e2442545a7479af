//! Gait timing measured from the points of a trajectory (issue 10): which feet are on the
//! ground at each sample, and from that the double-support fraction (both feet down), each
//! foot's stance fraction (its duty factor) and the flight fraction (neither down).
//!
//! People walking at about 1.3 m/s: both feet down about 20 % of the cycle, each foot about
//! 60 % (stance = 50 % + half the double support), never neither (Perry, *Gait Analysis*,
//! 1992; Winter 2009).
//!
//! Pure: it reads heights, not the model's own contact flags.

/// How close to the ground a foot point counts as on it, m.
pub const ON_GROUND: f64 = 0.002;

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

/// Whether a foot whose lowest point is `y` over ground at `ground` is on the ground (within
/// `tol`, m).
pub fn on_ground(y: f64, ground: f64, tol: f64) -> bool {
    y - ground <= tol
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
    fn on_ground_within_the_tolerance() {
        assert!(on_ground(0.101, 0.1, ON_GROUND));
        assert!(on_ground(0.09, 0.1, ON_GROUND));
        assert!(!on_ground(0.103, 0.1, ON_GROUND));
    }
}
