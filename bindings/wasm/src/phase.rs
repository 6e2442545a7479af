//! The display-only phase tracker of the live plot.

/// The phase lag of PG 1 behind PG 0 (RH behind LH for the walker), from the upward zero
/// crossings of their θ_out, linearly interpolated between steps: a display value for the live
/// plot, updated by [`crate::cw_sim_step`] (`cpgwalk run` reports the same quantity over the steady
/// part in `metrics.json`, `couplings[].phase_deg`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Phase {
    prev: [f64; 2],
    cross: [f64; 2],
    period: f64,
    pub(crate) deg: f64,
}

impl Default for Phase {
    fn default() -> Self {
        Phase {
            prev: [f64::NAN; 2],
            cross: [f64::NAN; 2],
            period: f64::NAN,
            deg: f64::NAN,
        }
    }
}

impl Phase {
    /// After one step: `t` is the time now, `out` the two θ_out values.
    pub(crate) fn update(&mut self, t: f64, dt: f64, out: [f64; 2]) {
        for (i, &b) in out.iter().enumerate() {
            let a = self.prev[i];
            if a < 0.0 && b >= 0.0 {
                let tc = t - dt + dt * (-a) / (b - a);
                if i == 0 {
                    if self.cross[0].is_finite() {
                        self.period = tc - self.cross[0];
                    }
                } else if self.cross[0].is_finite() && self.period > 0.0 {
                    self.deg = ((tc - self.cross[0]) / self.period * 360.0).rem_euclid(360.0);
                }
                self.cross[i] = tc;
            }
            self.prev[i] = b;
        }
    }
}
