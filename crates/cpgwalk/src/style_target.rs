//! Speed and cadence targets: the inverse of the style map on flat ground.
//!
//! Cadence is exact: a tempo `s` multiplies the cadence by `s` (see [`crate::style`]), so
//! `tempo = cadence / CADENCE_REF`. Speed is cadence × step length, and step length depends
//! on the hips' `c` only (not on tempo), so the speed at `c` and tempo `s` is
//! `SPEED[c]·s`, with `SPEED` measured once on the reference walker (table below; the test
//! `style_targets` in `tests/styles.rs` re-measures every entry, so a change of the walker
//! that makes it stale fails). Without a cadence target the style's own walk ratio (step
//! length / cadence) is kept, as people do over their range of walking speeds: both grow
//! with √(speed ratio).

use crate::style::{Style, KNOBS};

/// Steps per minute of the reference walker on flat ground (tempo 1, any `c` in the table).
pub const CADENCE_REF: f64 = 128.31;

/// The hips' `c` of [`SPEED_TABLE`]: 0.4, 0.5, … 2.0.
pub const C_TABLE: [f64; 17] = [0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9, 2.0];

/// Mean forward speed of the hip from 3 s to 12 s on flat ground (dt = 1 ms, reference PGs,
/// all four at that `c`, tempo 1), m/s.
pub const SPEED_TABLE: [f64; 17] = [0.5157, 0.6759, 0.8141, 0.9424, 1.0651, 1.1839, 1.2992, 1.4115, 1.5206, 1.6267, 1.7296, 1.8293, 1.9254, 2.0181, 2.1073, 2.1942, 2.2785];

fn lerp(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let i = xs.windows(2).position(|w| x <= w[1]).unwrap_or(xs.len() - 2);
    let u = (x - xs[i]) / (xs[i + 1] - xs[i]);
    ys[i] + u * (ys[i + 1] - ys[i])
}

/// Flat-ground speed at the hips' `c` and tempo 1 (`c` clamped to the table), m/s.
pub fn speed_at(c: f64) -> f64 {
    lerp(&C_TABLE, &SPEED_TABLE, c.clamp(C_TABLE[0], C_TABLE[16]))
}

/// The hips' `c` that walks at `v` m/s at tempo 1, if `v` is within the table.
pub fn c_for(v: f64) -> Option<f64> {
    (SPEED_TABLE[0]..=SPEED_TABLE[16]).contains(&v).then(|| lerp(&SPEED_TABLE, &C_TABLE, v))
}

/// Which target could not be reached, and the reachable range.
#[derive(Clone, Debug, PartialEq)]
pub struct Unreachable {
    /// `"speed"` or `"cadence"`.
    pub key: &'static str,
    /// Reachable range (low, high) in the target's unit.
    pub range: (f64, f64),
}

const TEMPO: (f64, f64) = KNOBS[1].1;

/// The style with its stride and tempo replaced so that it walks at `speed` (m/s) and/or
/// `cadence` (steps/min) on flat ground. The style's stride is taken as the hips' `c`
/// (targets need the reference PGs).
pub fn resolve(style: &Style, speed: Option<f64>, cadence: Option<f64>) -> Result<Style, Unreachable> {
    let mut out = *style;
    if let Some(f) = cadence {
        let range = (TEMPO.0 * CADENCE_REF, TEMPO.1 * CADENCE_REF);
        if !(f >= range.0 && f <= range.1) {
            return Err(Unreachable { key: "cadence", range });
        }
        out.tempo = f / CADENCE_REF;
    }
    let Some(v) = speed else { return Ok(out) };
    let (v_lo, v_hi) = (SPEED_TABLE[0], SPEED_TABLE[16]);
    if cadence.is_some() {
        let s = out.tempo;
        let c = c_for(v / s).ok_or(Unreachable { key: "speed", range: (v_lo * s, v_hi * s) })?;
        out.stride = c;
        return Ok(out);
    }
    // Keep the walk ratio: tempo and step speed both grow with √(v / v_style).
    let v_style = speed_at(style.stride) * style.tempo;
    let r = v / v_style;
    let range = {
        let t = style.tempo;
        let lo = ((v_lo * t).powi(2) / v_style).max(v_style * (TEMPO.0 / t).powi(2));
        let hi = ((v_hi * t).powi(2) / v_style).min(v_style * (TEMPO.1 / t).powi(2));
        (lo, hi)
    };
    if !(r.is_finite() && r > 0.0) {
        return Err(Unreachable { key: "speed", range });
    }
    let s = style.tempo * r.sqrt();
    match c_for(v / s) {
        Some(c) if (TEMPO.0..=TEMPO.1).contains(&s) => {
            out.tempo = s;
            out.stride = c;
            Ok(out)
        }
        _ => Err(Unreachable { key: "speed", range }),
    }
}

/// The widest speed (m/s) and cadence (steps/min) targets can ask for on flat ground, over
/// every style: bounds for an input field (whether one style reaches a speed is for
/// [`resolve`] to say).
pub fn target_bounds() -> ((f64, f64), (f64, f64)) {
    ((SPEED_TABLE[0] * TEMPO.0, SPEED_TABLE[16] * TEMPO.1), (TEMPO.0 * CADENCE_REF, TEMPO.1 * CADENCE_REF))
}
