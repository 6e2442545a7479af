//! Online speed controller (issue 11 item 3): under `control = "auto"` with a `[walker] speed`
//! target, the terrain controller's `c` is multiplied by a factor that this controller sets
//! from the speed the hip actually travelled.
//!
//! At every touchdown the hip's x is recorded; the measured speed is the hip's travel over the
//! last two steps (one stride, so a left/right difference cancels) divided by their time.
//! The factor then moves in log space by `gain · ln(target / measured)`, each update bounded
//! by `max_step` and the factor itself by `range`. It changes only at touchdowns, and the
//! terrain controller moves `c` toward its (scaled) target with its time constant, so `c`
//! changes smoothly. On flat ground the inverse table already puts the walker at its target,
//! and the factor stays near 1; on slopes it supplies what the slope rules miss.
//!
//! Pure: [`on_touchdown`] returns the next [`SpeedState`]; the walker stores it and scales
//! the `c` targets by its factor. Fixed-size state: nothing allocates.

/// Parameters of the online speed controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedParams {
    /// Target forward (horizontal) hip speed, m/s. Default 1.3.
    pub target: f64,
    /// Fraction of the log speed error corrected per touchdown. Default 0.12.
    pub gain: f64,
    /// Largest change of the log factor per touchdown. Default 0.03 (about 3 %).
    pub max_step: f64,
    /// Bounds of the factor on `c` (low, high). Default (0.4, 2.0).
    pub range: (f64, f64),
}

impl Default for SpeedParams {
    fn default() -> Self {
        SpeedParams { target: 1.3, gain: 0.12, max_step: 0.03, range: (0.4, 2.0) }
    }
}

/// Touchdowns kept: the measure spans `WINDOW - 1` steps.
const WINDOW: usize = 3;

/// The controller's state: the last touchdowns (time s, hip x m) and the factor on `c`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedState {
    /// Factor on the terrain controller's `c` targets.
    pub factor: f64,
    /// Last measured speed, m/s (0 until `WINDOW` touchdowns are seen).
    pub measured: f64,
    /// The last touchdowns, oldest first: (time, hip x).
    recent: [(f64, f64); WINDOW],
    /// How many of `recent` are filled.
    seen: usize,
}

impl Default for SpeedState {
    fn default() -> Self {
        SpeedState { factor: 1.0, measured: 0.0, recent: [(0.0, 0.0); WINDOW], seen: 0 }
    }
}

/// The state after a touchdown at time `t` with the hip at x = `hip_x`.
pub fn on_touchdown(p: &SpeedParams, s: &SpeedState, t: f64, hip_x: f64) -> SpeedState {
    let mut out = *s;
    out.recent.copy_within(1.., 0);
    out.recent[WINDOW - 1] = (t, hip_x);
    out.seen = (s.seen + 1).min(WINDOW);
    if out.seen < WINDOW {
        return out;
    }
    let (t0, x0) = out.recent[0];
    let dt = t - t0;
    let v = (hip_x - x0) / dt;
    if !(dt > 0.0 && v.is_finite()) {
        return out;
    }
    out.measured = v;
    // A stalled or backward walker asks for the largest step up.
    let err = if v > 0.0 { libm::log(p.target / v) } else { p.max_step / p.gain.max(1e-9) };
    let step = (p.gain * err).clamp(-p.max_step, p.max_step);
    let (lo, hi) = p.range;
    out.factor = libm::exp(libm::log(s.factor) + step).clamp(lo, hi);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn walk(p: &SpeedParams, v: f64, n: usize) -> SpeedState {
        let mut s = SpeedState::default();
        for i in 0..n {
            let t = 0.47 * i as f64;
            s = on_touchdown(p, &s, t, v * t);
        }
        s
    }

    #[test]
    fn on_target_keeps_the_factor() {
        let p = SpeedParams { target: 1.2, ..Default::default() };
        assert_eq!(walk(&p, 1.2, 10).factor, 1.0);
    }

    #[test]
    fn too_slow_raises_and_too_fast_lowers_within_bounds() {
        let p = SpeedParams { target: 1.2, ..Default::default() };
        let slow = walk(&p, 1.0, 4);
        assert!(slow.factor > 1.0 && slow.factor <= libm::exp(2.0 * p.max_step) + 1e-12, "{slow:?}");
        let fast = walk(&p, 1.5, 4);
        assert!(fast.factor < 1.0, "{fast:?}");
        assert_eq!(walk(&p, 0.1, 100).factor, p.range.1);
        assert_eq!(walk(&p, 10.0, 100).factor, p.range.0);
    }

    #[test]
    fn nothing_before_a_stride_is_measured() {
        let p = SpeedParams::default();
        assert_eq!(walk(&p, 0.5, 2).factor, 1.0);
        assert_eq!(walk(&p, 0.5, 2).measured, 0.0);
    }
}
