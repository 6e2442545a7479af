//! The scenario file, mirrored 1:1 as serde structs (see `docs/scenario.md`).
//!
//! Every optional key is an `Option` here; defaults are filled in, and everything is
//! validated, by [`crate::compile`]. Unknown keys are rejected while parsing.

use serde::{Deserialize, Serialize};

// The `init` table lives below both this file's tables and the walker's (`walker_spec.rs`),
// which use it, so neither imports the other back.
pub use crate::init_spec::InitSpec;
pub use crate::set_list::SetList;

/// A whole scenario file.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Display name.
    pub name: Option<String>,
    /// Free text.
    pub description: Option<String>,
    /// Simulated time, s (required).
    pub duration: f64,
    /// Integration step, s. Default 0.001.
    pub dt: Option<f64>,
    /// Trajectory rows per second, Hz. Default 200.
    pub sample_rate: Option<f64>,
    /// `"rk4"` (default) or `"euler"`.
    pub integrator: Option<String>,
    /// The PGs; order = column order in the outputs.
    #[serde(default, rename = "oscillator", skip_serializing_if = "Vec::is_empty")]
    pub oscillators: Vec<OscillatorSpec>,
    /// Links between PGs.
    #[serde(default, rename = "coupling", skip_serializing_if = "Vec::is_empty")]
    pub couplings: Vec<CouplingSpec>,
    /// Values added to `f` over time windows.
    #[serde(default, rename = "disturbance", skip_serializing_if = "Vec::is_empty")]
    pub disturbances: Vec<DisturbanceSpec>,
    /// Timed parameter changes.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub schedule: Vec<ScheduleSpec>,
    /// Options of the metrics computed after a run.
    pub metrics: Option<MetricsSpec>,
    /// The walking character (makes this a walker scenario: no `[[oscillator]]` then).
    pub walker: Option<crate::walker_spec::WalkerSpec>,
    /// The ground of a walker scenario. Default: level ground.
    pub terrain: Option<crate::walker_spec::TerrainSpec>,
}

/// One `[[oscillator]]` table.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct OscillatorSpec {
    /// Unique name (required).
    pub name: String,
    /// Oscillator kind: `"matsuoka"` (default) or `"hopf"` (see `docs/oscillators.md`).
    pub kind: Option<String>,
    /// Hopf only: frequency of the limit cycle, Hz. Default 1.0.
    pub frequency: Option<f64>,
    /// Hopf only: convergence rate α onto the limit cycle, 1/(rad²·s). Default 10.
    pub rate: Option<f64>,
    /// Matsuoka only: rise time constant, s. Default 0.05.
    pub T1: Option<f64>,
    /// Matsuoka only: adaptation time constant, s. Default 0.6.
    pub T2: Option<f64>,
    /// Matsuoka only: adaptation gain. Default 2.5.
    pub B: Option<f64>,
    /// Matsuoka only: intra-PG inhibition. Default 2.0.
    pub W: Option<f64>,
    /// Excitation (Matsuoka), or the amplitude in rad (Hopf). Default 1.0.
    pub c: Option<f64>,
    /// Joint angle fed back as `f`. Default true.
    pub feedback: Option<bool>,
    /// Joint parameters.
    pub joint: Option<JointSpec>,
    /// Initial state; unspecified variables take the documented defaults. Boxed: rarely
    /// given, and six optional numbers inline would make every PG's spec 96 bytes larger.
    pub init: Option<Box<InitSpec>>,
}

/// The `joint = { M, k, b }` table.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct JointSpec {
    /// Inertia, kg·m². Default 0.2.
    pub M: Option<f64>,
    /// Stiffness, N·m/rad. Default 5.0.
    pub k: Option<f64>,
    /// Damping, N·m·s/rad. Default 1.0.
    pub b: Option<f64>,
}

/// One `[[coupling]]` table: neuron i of `to` receives `+ w · y_i` of `from`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CouplingSpec {
    /// Source PG name.
    pub from: String,
    /// Receiving PG name.
    pub to: String,
    /// Weight; negative inhibits. Required.
    pub w: f64,
    /// Also add the reverse link with the same weight. Default false.
    pub symmetric: Option<bool>,
}

/// A PG name, a list of names, or `"*"` for all.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Target {
    /// One name, or `"*"`.
    One(String),
    /// Several names.
    Many(Vec<String>),
}

/// Read by hand rather than as an untagged enum, so that a wrong value is reported as what a
/// target may be, not as "did not match any variant".
impl<'de> Deserialize<'de> for Target {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = Target;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a PG name (\"pg\"), a list of names ([\"a\", \"b\"]) or \"*\" for all")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Target, E> {
                Ok(Target::One(v.to_string()))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Target, A::Error> {
                let mut names = Vec::new();
                while let Some(n) = seq.next_element::<String>()? {
                    names.push(n);
                }
                Ok(Target::Many(names))
            }
        }
        d.deserialize_any(V)
    }
}

/// One `[[disturbance]]` table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DisturbanceSpec {
    /// Which PG(s).
    pub target: Target,
    /// Start time, s.
    pub start: f64,
    /// End time, s (exclusive).
    pub end: f64,
    /// Value added to `f`, rad.
    pub value: f64,
}

/// One `[[schedule]]` table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScheduleSpec {
    /// Time of the change, s.
    pub at: f64,
    /// Which PG(s). Default `"*"` (all).
    #[serde(default = "Target::all")]
    pub target: Target,
    /// Parameter keys and their new values (`T1, T2, B, W, c, M, k, b`).
    #[serde(default)]
    pub set: SetList,
    /// Ramp duration, s; 0 (default) is a step change.
    pub ramp: Option<f64>,
    /// Walker only: a walking style to change to instead of `set` (`docs/styles.md`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub style: Option<Box<crate::style_toml::StyleSpec>>,
    /// Walker only: a flat-ground speed target to change to, m/s (`docs/styles.md`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<f64>,
    /// Walker only: a cadence target to change to, steps/min.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cadence: Option<f64>,
    /// Walker only, internal: the gait rules a scheduled style blends to over the entry's ramp
    /// (written by `style_spec.rs` from the entry's `style`; not a scenario key).
    /// Boxed, as `style`: most entries have neither, and every entry is kept small.
    #[serde(skip)]
    pub gait: Option<Box<crate::walker_spec::GaitSpec>>,
    /// Walker under `auto` only, internal: the controller values a scheduled style takes over
    /// at the entry's time (written by `style_spec.rs`; not a scenario key).
    #[serde(skip)]
    pub auto: Option<Box<crate::walker_spec::AutoSpec>>,
}

impl Target {
    /// `"*"`: every PG.
    pub fn all() -> Target {
        Target::One("*".to_string())
    }
}

/// The `[metrics]` table.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MetricsSpec {
    /// Start of the steady part, s. Default: see `docs/scenario.md`.
    pub steady_from: Option<f64>,
}
