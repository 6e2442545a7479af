//! The live phase tracker: the phase lag of PG 1 behind PG 0 (RH behind LH for the walker),
//! updated step by step for the live plot. It measures what the run's metrics measure over the
//! steady part (`couplings[].phase_deg`): upward zero crossings of θ_out interpolated by
//! [`metrics::crossing_time`] (the same function [`metrics::crossings`] uses), and the lag as a
//! fraction of PG 0's last period, in `[0, 360)` ([`metrics::wrap360`]).

use crate::metrics;

/// Phase lag of PG 1 behind PG 0 from their latest upward zero crossings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhaseTracker {
    prev: [f64; 2],
    cross: [f64; 2],
    period: f64,
    deg: f64,
}

impl Default for PhaseTracker {
    fn default() -> Self {
        PhaseTracker { prev: [f64::NAN; 2], cross: [f64::NAN; 2], period: f64::NAN, deg: f64::NAN }
    }
}

impl PhaseTracker {
    /// After step `step` (time `step·dt`), with the two θ_out values now.
    pub fn update(&mut self, step: u64, dt: f64, out: [f64; 2]) {
        for (i, &b) in out.iter().enumerate() {
            if let Some(tc) = metrics::crossing_time(self.prev[i], b, step, 0.0, dt) {
                if i == 0 {
                    if self.cross[0].is_finite() {
                        self.period = tc - self.cross[0];
                    }
                } else if self.cross[0].is_finite() && self.period > 0.0 {
                    self.deg = metrics::wrap360(360.0 * (tc - self.cross[0]) / self.period);
                }
                self.cross[i] = tc;
            }
            self.prev[i] = b;
        }
    }

    /// The lag, degrees in `[0, 360)`; NaN until PG 0 has completed a period and PG 1 crossed
    /// after it.
    pub fn deg(&self) -> f64 {
        self.deg
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quarter_period_lag_reads_90_degrees() {
        // Two sines of period 1 s, the second 0.25 s behind, sampled at 1 ms.
        let dt = 0.001;
        let mut p = PhaseTracker::default();
        for k in 0..=5000u64 {
            let t = k as f64 * dt;
            let s = |t: f64| libm::sin(2.0 * std::f64::consts::PI * t);
            p.update(k, dt, [s(t + 0.1), s(t + 0.1 - 0.25)]);
        }
        assert!((p.deg() - 90.0).abs() < 0.05, "{}", p.deg());
        let fresh = PhaseTracker::default();
        assert!(fresh.deg().is_nan());
    }
}
