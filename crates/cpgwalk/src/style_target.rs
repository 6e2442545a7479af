//! Speed and cadence targets: the inverse of the style map on flat ground.
//!
//! Cadence is exact: a tempo `s` multiplies the cadence by `s` (see [`crate::style`]), so
//! `tempo = cadence / CADENCE_REF`. Speed is cadence × step length, and step length depends
//! on the hips' `c` only (not on tempo), so the speed at `c` and tempo `s` is
//! `SPEED[c]·s`, with `SPEED` measured once on the reference walker (table below; the test
//! `style_targets` in `tests/styles.rs` re-measures every entry, so a change of the walker
//! that makes it stale fails). The table is one body's: the paper's point feet
//! ([`POINT_FEET`]) or the feet of issue 10 ([`FEET`]), which walk faster at the same `c` below 0.85
//! and slower above it (0.81 against 0.52 m/s at 0.4, 1.98 against 2.28 at 2.0; docs/feet.md). Without a cadence target the style's own walk ratio (step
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

/// One body's flat-ground walk: its cadence at tempo 1 and its speed at each `c` of
/// [`C_TABLE`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedTable {
    /// Steps per minute at tempo 1, steps/min.
    pub cadence_ref: f64,
    /// Mean forward speed of the hip from 3 s to 12 s at each `c` of [`C_TABLE`], m/s.
    pub speed: [f64; 17],
}

/// The paper's point-footed body ([`CADENCE_REF`], [`SPEED_TABLE`]).
pub const POINT_FEET: SpeedTable = SpeedTable { cadence_ref: CADENCE_REF, speed: SPEED_TABLE };

/// The body with feet (`[walker.body] feet = true`), measured the same way (session 7's feet
/// gait: the stance knee's bound of 20° and 26° of swing dorsiflexion, the feet defaults; the
/// cadence 128.26–128.41 steps/min over the table, its mean here). Regular over the whole
/// table (step length cv ≤ 0.013). Session 6's gait (without the bound) walked 0.6965 m/s at
/// 0.4 (cv 0.047) … 2.0012 at 2.0.
pub const FEET: SpeedTable = SpeedTable {
    cadence_ref: 128.35,
    speed: [0.8135, 0.8800, 0.9468, 1.0196, 1.0904, 1.1633, 1.2406, 1.3179, 1.3956, 1.4728, 1.5498, 1.6268, 1.6972, 1.7693, 1.8389, 1.9076, 1.9763],
};

/// The table of the body with (`feet`) or without feet.
pub fn table(feet: bool) -> &'static SpeedTable {
    if feet {
        &FEET
    } else {
        &POINT_FEET
    }
}

fn lerp(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let i = xs.windows(2).position(|w| x <= w[1]).unwrap_or(xs.len() - 2);
    let u = (x - xs[i]) / (xs[i + 1] - xs[i]);
    ys[i] + u * (ys[i + 1] - ys[i])
}

impl SpeedTable {
    /// Flat-ground speed at the hips' `c` and tempo 1 (`c` clamped to the table), m/s.
    pub fn speed_at(&self, c: f64) -> f64 {
        lerp(&C_TABLE, &self.speed, c.clamp(C_TABLE[0], C_TABLE[16]))
    }

    /// The hips' `c` that walks at `v` m/s at tempo 1, if `v` is within the table.
    pub fn c_for(&self, v: f64) -> Option<f64> {
        (self.speed[0]..=self.speed[16]).contains(&v).then(|| lerp(&self.speed, &C_TABLE, v))
    }
}

/// Flat-ground speed of the point-footed body at the hips' `c` and tempo 1, m/s.
pub fn speed_at(c: f64) -> f64 {
    POINT_FEET.speed_at(c)
}

/// The hips' `c` that walks the point-footed body at `v` m/s at tempo 1, if within the table.
pub fn c_for(v: f64) -> Option<f64> {
    POINT_FEET.c_for(v)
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

/// The style with its stride and tempo replaced so that the point-footed body walks at `speed`
/// (m/s) and/or `cadence` (steps/min) on flat ground ([`resolve_for`] of [`POINT_FEET`]).
pub fn resolve(style: &Style, speed: Option<f64>, cadence: Option<f64>) -> Result<Style, Unreachable> {
    resolve_for(&POINT_FEET, style, speed, cadence)
}

/// The style with its stride and tempo replaced so that the body of table `tb` walks at
/// `speed` (m/s) and/or `cadence` (steps/min) on flat ground. The style's stride is taken as
/// the hips' `c` (targets need the reference PGs).
pub fn resolve_for(tb: &SpeedTable, style: &Style, speed: Option<f64>, cadence: Option<f64>) -> Result<Style, Unreachable> {
    let (cadence_ref, table) = (tb.cadence_ref, &tb.speed);
    let mut out = *style;
    if let Some(f) = cadence {
        let range = (TEMPO.0 * cadence_ref, TEMPO.1 * cadence_ref);
        if !(f >= range.0 && f <= range.1) {
            return Err(Unreachable { key: "cadence", range });
        }
        out.tempo = f / cadence_ref;
    }
    let Some(v) = speed else { return Ok(out) };
    let (v_lo, v_hi) = (table[0], table[16]);
    if cadence.is_some() {
        let s = out.tempo;
        let c = tb.c_for(v / s).ok_or(Unreachable { key: "speed", range: (v_lo * s, v_hi * s) })?;
        out.stride = c;
        return Ok(out);
    }
    // Keep the walk ratio: tempo and step speed both grow with √(v / v_style).
    let v_style = tb.speed_at(style.stride) * style.tempo;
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
    match tb.c_for(v / s) {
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
/// (The point-footed body's table: the viewer's default body. With feet as the default this
/// becomes [`FEET`]'s.)
pub fn target_bounds() -> ((f64, f64), (f64, f64)) {
    ((SPEED_TABLE[0] * TEMPO.0, SPEED_TABLE[16] * TEMPO.1), (TEMPO.0 * CADENCE_REF, TEMPO.1 * CADENCE_REF))
}
