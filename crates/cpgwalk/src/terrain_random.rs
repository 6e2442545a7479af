//! Seeded random courses (`[terrain] random = { seed = 7, ... }`): flat ground broken by
//! slopes, flights of stairs (up and down), uneven left/right footing and rough patches, drawn
//! from documented ranges. The same seed and knobs give the same course on every machine and
//! in every version: the generator is SplitMix64 (Steele, Lea, Flood 2014), written out here
//! rather than taken from a crate so that no dependency upgrade can ever change a stream.

use crate::terrain::{Course, Segment, Terrain};

/// What a random course is drawn from. Ranges are `[lo, hi]`, drawn uniformly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RandomTerrain {
    /// Seed of the course. Default 1.
    pub seed: u64,
    /// Horizontal length of the features part, m (flat ground continues after it). Default 30.
    pub length: f64,
    /// Level ground before the first feature, m. Default 1.5.
    pub flat_start: f64,
    /// Level ground between features, m. Default [0.6, 2.0].
    pub flat_between: [f64; 2],
    /// Relative frequency of slopes (0 = none). Default 1.
    pub slopes: f64,
    /// Relative frequency of flights of stairs. Default 1.
    pub stairs: f64,
    /// Relative frequency of uneven left/right footing. Default 1.
    pub uneven: f64,
    /// Relative frequency of rough patches. Default 1.
    pub rough: f64,
    /// Slope angle magnitude, degrees (up or down with equal chance). Default [2, 10].
    pub slope_deg: [f64; 2],
    /// Horizontal length of a slope, m. Default [2, 5].
    pub slope_length: [f64; 2],
    /// Step height magnitude, m (a flight goes up or down with equal chance). Default [0.08, 0.19].
    pub rise: [f64; 2],
    /// Tread depth, m. Default [0.26, 0.38].
    pub run: [f64; 2],
    /// Steps in a flight. Default [3, 10].
    pub steps: [u32; 2],
    /// Height of the raised footing under one foot, m (left or right with equal chance). Default [0.05, 0.25].
    pub uneven_height: [f64; 2],
    /// Length of the raised footing, m. Default [1.5, 4].
    pub uneven_length: [f64; 2],
    /// Largest bump of a rough patch, m. Default 0.04.
    pub roughness: f64,
    /// Length of a rough patch, m. Default [2, 5].
    pub rough_length: [f64; 2],
}

impl Default for RandomTerrain {
    fn default() -> Self {
        RandomTerrain {
            seed: 1,
            length: 30.0,
            flat_start: 1.5,
            flat_between: [0.6, 2.0],
            slopes: 1.0,
            stairs: 1.0,
            uneven: 1.0,
            rough: 1.0,
            slope_deg: [2.0, 10.0],
            slope_length: [2.0, 5.0],
            rise: [0.08, 0.19],
            run: [0.26, 0.38],
            steps: [3, 10],
            uneven_height: [0.05, 0.25],
            uneven_length: [1.5, 4.0],
            roughness: 0.04,
            rough_length: [2.0, 5.0],
        }
    }
}

/// SplitMix64: a 64-bit state, one add and three xor-shift-multiplies per number.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), 53 bits.
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    fn range(&mut self, r: [f64; 2]) -> f64 {
        r[0] + (r[1] - r[0]) * self.unit()
    }

    fn coin(&mut self) -> bool {
        self.next() >> 63 == 1
    }
}

/// The segments under each foot for one feature (both lists cover the same horizontal length).
fn feature(r: &RandomTerrain, g: &mut SplitMix64) -> (Vec<Segment>, Vec<Segment>) {
    let weights = [r.slopes, r.stairs, r.uneven, r.rough];
    let total: f64 = weights.iter().sum();
    let mut pick = g.unit() * total;
    let kind = weights.iter().position(|w| {
        pick -= w;
        pick < 0.0
    });
    let sign = |g: &mut SplitMix64| if g.coin() { 1.0 } else { -1.0 };
    let both = |s: Vec<Segment>| (s.clone(), s);
    match kind.unwrap_or(3) {
        0 => both(vec![Segment::Slope { angle_deg: sign(g) * g.range(r.slope_deg), length: g.range(r.slope_length) }]),
        1 => {
            let count = r.steps[0] + (g.next() % u64::from(r.steps[1] - r.steps[0] + 1)) as u32;
            both(vec![Segment::Stairs { count, rise: sign(g) * g.range(r.rise), run: g.range(r.run) }])
        }
        2 => {
            let (h, len, ramp) = (g.range(r.uneven_height), g.range(r.uneven_length), 0.4);
            let raised = vec![Segment::Profile { points: vec![(ramp, h), (ramp + len, h), (2.0 * ramp + len, 0.0)] }];
            let level = vec![Segment::Flat { length: 2.0 * ramp + len }];
            if g.coin() {
                (raised, level)
            } else {
                (level, raised)
            }
        }
        _ => {
            let len = g.range(r.rough_length);
            let mut points = Vec::new();
            // Bumps 0.3-0.8 m apart, back to the level at the end (never closer than 0.3 m).
            let mut x = 0.0;
            loop {
                let next = x + g.range([0.3, 0.8]);
                if next > len - 0.3 {
                    break;
                }
                points.push((next, r.roughness * (2.0 * g.unit() - 1.0)));
                x = next;
            }
            points.push((len.max(x + 0.3), 0.0));
            both(vec![Segment::Profile { points }])
        }
    }
}

/// The length a feature's segments cover, m.
fn span(segs: &[Segment]) -> f64 {
    segs.iter()
        .map(|s| match s {
            Segment::Flat { length } | Segment::Slope { length, .. } => *length,
            Segment::Stairs { count, run, .. } => f64::from(*count) * run,
            Segment::Profile { points } => points.last().map_or(0.0, |p| p.0),
        })
        .sum()
}

/// The course of `r`: `flat_start`, then features separated by level ground until `length` is
/// covered, then 50 m of level ground. Pure and deterministic.
pub fn generate(r: &RandomTerrain) -> Terrain {
    let mut g = SplitMix64(r.seed);
    let (mut left, mut right) = (vec![Segment::Flat { length: r.flat_start }], vec![Segment::Flat { length: r.flat_start }]);
    let mut x = 0.0;
    while x < r.length {
        let (l, rt) = feature(r, &mut g);
        x += span(&l);
        left.extend(l);
        right.extend(rt);
        let gap = g.range(r.flat_between);
        x += gap;
        left.push(Segment::Flat { length: gap });
        right.push(Segment::Flat { length: gap });
    }
    left.push(Segment::Flat { length: 50.0 });
    right.push(Segment::Flat { length: 50.0 });
    Terrain { left: Course::from_segments(&left), right: Course::from_segments(&right) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_seed_gives_the_same_course_and_another_seed_another() {
        let a = generate(&RandomTerrain { seed: 7, ..Default::default() });
        assert_eq!(a, generate(&RandomTerrain { seed: 7, ..Default::default() }));
        assert_ne!(a, generate(&RandomTerrain { seed: 8, ..Default::default() }));
    }

    /// The stream is fixed for good: a scenario names its course by its seed.
    #[test]
    fn the_stream_is_splitmix64() {
        let mut g = SplitMix64(1234567);
        let first: Vec<u64> = (0..3).map(|_| g.next()).collect();
        assert_eq!(first, vec![6457827717110365317, 3203168211198807973, 9817491932198370423]);
    }

    #[test]
    fn features_stay_in_their_ranges_and_the_feet_line_up() {
        for seed in 0..200 {
            let r = RandomTerrain { seed, ..Default::default() };
            let t = generate(&r);
            for c in [&t.left, &t.right] {
                let p = c.points();
                assert!(p.windows(2).all(|w| w[1].x >= w[0].x));
                for w in p.windows(2).filter(|w| w[1].x == w[0].x) {
                    let rise = (w[1].y - w[0].y).abs();
                    assert!(rise >= r.rise[0] - 1e-12 && rise <= r.rise[1] + 1e-12, "riser {rise}");
                }
                for w in p.windows(2).filter(|w| w[1].x > w[0].x) {
                    let deg = ((w[1].y - w[0].y) / (w[1].x - w[0].x)).atan().to_degrees().abs();
                    assert!(deg <= 40.0, "seed {seed}: {deg} degrees");
                }
                assert!(c.end_x() >= r.length + 50.0);
            }
            assert!((t.left.end_x() - t.right.end_x()).abs() < 1e-9, "seed {seed}");
        }
    }

    #[test]
    fn a_kind_with_zero_weight_never_appears() {
        for seed in 0..50 {
            let t = generate(&RandomTerrain { seed, stairs: 0.0, uneven: 0.0, rough: 0.0, ..Default::default() });
            assert!(t.left.points().windows(2).all(|w| w[1].x > w[0].x), "a vertical face without stairs");
            assert_eq!(t.left, t.right);
        }
    }
}
