//! The allowed ranges of a network scenario's values and the range check every compile phase
//! uses (re-exported by [`crate::compile`], whose phases in `compile_pg.rs` and
//! `compile_links.rs` use them without importing `compile` back).

use crate::error::ScenarioError;
use crate::params::Param;

type R<T> = Result<T, ScenarioError>;

/// Allowed range of `duration`, s.
pub const DURATION_RANGE: (f64, f64) = (0.001, 3600.0);
/// Allowed range of `dt`, s (the stability check may ask for less).
pub const DT_RANGE: (f64, f64) = (1e-6, 0.05);
/// Allowed range of a coupling weight `w`.
pub const W_RANGE: (f64, f64) = (-10.0, 10.0);
/// Allowed range of a disturbance value, rad.
pub const DISTURBANCE_RANGE: (f64, f64) = (-100.0, 100.0);
/// Allowed range of an initial state value.
pub const INIT_RANGE: (f64, f64) = (-100.0, 100.0);
/// Most PGs in one network.
pub const MAX_PGS: usize = 1000;

/// Checks that `v` is finite and within `[lo, hi]`.
pub(crate) fn in_range(key: &str, v: f64, (lo, hi): (f64, f64), unit: &str) -> R<f64> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(v)
    } else {
        let unit = if unit.is_empty() { String::new() } else { format!(" {unit}") };
        Err(ScenarioError::invalid(key, v, format!("must be a finite number from {lo} to {hi}{unit}")))
    }
}

/// The unit of a parameter, for messages and docs.
pub fn unit_of(p: Param) -> &'static str {
    match p {
        Param::T1 | Param::T2 => "s",
        Param::M => "kg·m²",
        Param::K => "N·m/rad",
        Param::Damping => "N·m·s/rad",
        Param::B | Param::W | Param::C => "",
    }
}

