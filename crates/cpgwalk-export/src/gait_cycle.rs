//! `gait_cycle.csv` and the normative band behind `gait_cycle.svg`.
//!
//! The curves come from the core ([`cpgwalk::gait_cycle`]); the band is the published mean ±
//! s.d. of Schwartz, Rozumalski and Trost (2008), "The effect of walking speed on the gait of
//! typically developing children", J Biomech 41(8):1639–1650, at self-selected ("Free") speed,
//! committed as `data/schwartz2008_free.csv` with how it was taken (docs/metrics.md).

use cpgwalk::gait_cycle::{Curve, GaitCycle, PERCENTS};
use std::fmt::Write;

/// The committed normative table (every 2 % of the cycle; see its header comment).
pub const NORMATIVE_CSV: &str = include_str!("../data/schwartz2008_free.csv");

/// The source of the band, for figure captions and docs.
pub const NORMATIVE_SOURCE: &str = "Schwartz, Rozumalski & Trost 2008 (J Biomech 41:1639), typically developing children, free speed; mean ± 1 s.d.";

/// One normative angle over the cycle, °: `(percent, mean, sd)` rows.
pub type BandCurve = Vec<(f64, f64, f64)>;

/// The normative band of the hip (as the thigh's angle from the vertical), knee and ankle.
#[derive(Clone, Debug, PartialEq)]
pub struct Band {
    /// Thigh from the vertical: published hip flexion minus anterior pelvic tilt (means; the
    /// s.d. is the hip's, as the covariance with the tilt is not published).
    pub hip: BandCurve,
    /// Knee flexion.
    pub knee: BandCurve,
    /// Ankle dorsiflexion (+).
    pub ankle: BandCurve,
}

/// The band, parsed from [`NORMATIVE_CSV`].
pub fn normative() -> Band {
    let mut b = Band { hip: Vec::new(), knee: Vec::new(), ankle: Vec::new() };
    for line in NORMATIVE_CSV.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.trim().parse().expect("the committed normative table is numeric")).collect();
        b.hip.push((v[0], v[1] - v[3], v[2]));
        b.knee.push((v[0], v[5], v[6]));
        b.ankle.push((v[0], v[7], v[8]));
    }
    b
}

fn cell(s: &mut String, c: Option<&Curve>, i: usize) {
    match c {
        Some(c) => {
            let _ = write!(s, ",{},{}", c.mean[i], c.sd[i]);
        }
        None => s.push_str(",,"),
    }
}

/// `gait_cycle.csv`: `percent` 0…100, then the mean and s.d. (°) of the left leg's hip (thigh
/// from the vertical, + flexion), knee (flexion) and ankle (+ dorsiflexion; empty cells with
/// point feet) over the steady strides. Only the header when there is no steady stride.
pub fn csv(c: Option<&GaitCycle>) -> String {
    let mut s = String::from("percent,hip_mean_deg,hip_sd_deg,knee_mean_deg,knee_sd_deg,ankle_mean_deg,ankle_sd_deg\n");
    if let Some(c) = c {
        for i in 0..PERCENTS {
            let _ = write!(s, "{i}");
            cell(&mut s, Some(&c.hip), i);
            cell(&mut s, Some(&c.knee), i);
            cell(&mut s, c.ankle.as_ref(), i);
            s.push('\n');
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_band_is_the_published_table() {
        let b = normative();
        assert_eq!(b.knee.len(), 51);
        assert_eq!(b.knee.first().unwrap().0, 0.0);
        assert_eq!(b.knee.last().unwrap().0, 100.0);
        // Schwartz 2008, free speed: knee about 5.6° at heel strike, its swing peak about 60°
        // near 72 %; ankle plantarflexed at toe-off; the thigh forward at heel strike.
        let peak = b.knee.iter().cloned().fold((0.0, f64::MIN, 0.0), |a, r| if r.1 > a.1 { r } else { a });
        assert!((peak.1 - 60.0).abs() < 3.0 && (66.0..=76.0).contains(&peak.0), "{peak:?}");
        assert!(b.ankle.iter().any(|r| r.1 < -10.0));
        assert!(b.hip[0].1 > 15.0 && b.hip[0].1 < 35.0, "{:?}", b.hip[0]);
        assert!(b.knee.iter().chain(&b.hip).chain(&b.ankle).all(|r| r.2 > 0.0 && r.2 < 12.0));
    }

    #[test]
    fn csv_has_a_row_per_percent_and_empty_ankle_cells_for_point_feet() {
        let curve = |v: f64| Curve { mean: vec![v; PERCENTS], sd: vec![0.5; PERCENTS] };
        let c = GaitCycle { strides: 3, hip: curve(10.0), knee: curve(20.0), ankle: None };
        let text = csv(Some(&c));
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 1 + PERCENTS);
        assert_eq!(lines[1], "0,10,0.5,20,0.5,,");
        assert_eq!(lines[101], "100,10,0.5,20,0.5,,");
        assert_eq!(csv(None).lines().count(), 1);
    }
}
