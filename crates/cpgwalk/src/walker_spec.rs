//! The `[walker]` and `[terrain]` tables of a scenario file, mirrored 1:1 (see
//! `docs/scenario.md`). Validated by [`crate::walker_compile`].

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

use crate::init_spec::InitSpec;

/// The `[walker]` table.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct WalkerSpec {
    /// `"manual"` (default) or `"auto"`.
    pub control: Option<String>,
    /// Excitation of all four PGs unless overridden. Default 1.0.
    pub c: Option<f64>,
    /// Joint stiffness of all four PGs. Default 5.0.
    pub k: Option<f64>,
    /// Joint damping of all four PGs. Default 1.0.
    pub b: Option<f64>,
    /// Joint inertia of all four PGs. Default 0.2.
    pub M: Option<f64>,
    /// `T1` of all four PGs. Default 0.05.
    pub T1: Option<f64>,
    /// `T2` of all four PGs. Default 0.6.
    pub T2: Option<f64>,
    /// `B` of all four PGs. Default 2.5.
    pub B: Option<f64>,
    /// `W` of all four PGs. Default 2.0.
    pub W: Option<f64>,
    /// Coupling weight of the four links (LH–RH, LS–RS, LH–LS, RH–RS). Default −1.
    pub w: Option<f64>,
    /// Foot that starts on the ground as the stance foot: `"l"` or `"r"` (default).
    pub first_stance: Option<String>,
    /// Per-PG overrides, keyed `LH`, `RH`, `LS`, `RS`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub pg: BTreeMap<String, WalkerPgSpec>,
    /// Body dimensions and joint ranges.
    pub body: Option<BodySpec>,
    /// Gait rules.
    pub gait: Option<GaitSpec>,
    /// Parameters of `control = "auto"`.
    pub auto: Option<AutoSpec>,
    /// Walking style: a preset name or a `[walker.style]` table (see `docs/styles.md`).
    pub style: Option<crate::style_toml::StyleSpec>,
    /// Target walking speed on flat ground, m/s (sets stride and tempo; `docs/styles.md`).
    pub speed: Option<f64>,
    /// Target cadence, steps/min (sets the tempo).
    pub cadence: Option<f64>,
}

/// A `[walker.pg.NAME]` table: overrides for one PG.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct WalkerPgSpec {
    /// Excitation.
    pub c: Option<f64>,
    /// Joint stiffness.
    pub k: Option<f64>,
    /// Joint damping.
    pub b: Option<f64>,
    /// Joint inertia.
    pub M: Option<f64>,
    /// `T1`.
    pub T1: Option<f64>,
    /// `T2`.
    pub T2: Option<f64>,
    /// `B`.
    pub B: Option<f64>,
    /// `W`.
    pub W: Option<f64>,
    /// Initial state.
    pub init: Option<InitSpec>,
}

/// `[walker.body]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    /// Thigh, m.
    pub thigh: Option<f64>,
    /// Shank, m.
    pub shank: Option<f64>,
    /// Torso, m.
    pub torso: Option<f64>,
    /// Neck to head centre, m.
    pub neck: Option<f64>,
    /// Head radius, m.
    pub head_radius: Option<f64>,
    /// Upper arm, m.
    pub upper_arm: Option<f64>,
    /// Forearm, m.
    pub forearm: Option<f64>,
    /// Largest knee flexion, degrees.
    pub knee_max_deg: Option<f64>,
    /// Most extended hip angle, degrees (negative = behind).
    pub hip_min_deg: Option<f64>,
    /// Most flexed hip angle, degrees.
    pub hip_max_deg: Option<f64>,
    /// Largest elbow flexion, degrees.
    pub elbow_max_deg: Option<f64>,
    /// Feet (issue 10): an ankle and a foot per leg rolling heel -> flat -> toe in stance.
    /// Default false (the paper's point-footed body).
    pub feet: Option<bool>,
    /// With feet: ankle dorsiflexion at heel off, degrees (default 10).
    pub heel_off_deg: Option<f64>,
    /// With feet: trailing ankle plantarflexion at toe off, degrees (default 28).
    pub push_off_deg: Option<f64>,
    /// With feet: swing ankle dorsiflexion while the shank is behind the vertical, degrees
    /// (default 26; at most 20 where the stance knee's bound is off).
    pub swing_dorsiflexion_deg: Option<f64>,
    /// With feet: stance knee flexion in the loading response after heel strike, degrees
    /// (default 25).
    pub load_flexion_deg: Option<f64>,
    /// With feet: how long the loading response lasts after heel strike, s (default 0.30).
    pub load_time: Option<f64>,
    /// With feet: the most the stance knee flexes in single support, degrees (default 20;
    /// 180 is off; see `FootParams::stance_knee_max`).
    pub stance_knee_max_deg: Option<f64>,
    /// Largest arm swing, degrees.
    pub arm_swing_max_deg: Option<f64>,
    /// Hands at least this far below the neck, m.
    pub hand_below_neck: Option<f64>,
    /// Swing toe at most this far above the ground near it, m.
    pub toe_lift_max: Option<f64>,
    /// Largest swing knee flexion in front of the stance leg, degrees.
    pub landing_knee_max_deg: Option<f64>,
}

/// `[walker.gait]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaitSpec {
    /// Knee rule gain, s.
    pub k_f: Option<f64>,
    /// Knee rule bias, rad/s.
    pub a_f: Option<f64>,
    /// Smallest knee flexion, degrees.
    pub knee_min_deg: Option<f64>,
    /// Hip offset fraction.
    pub hip_offset: Option<f64>,
    /// Offset window, s.
    pub offset_window: Option<f64>,
    /// Minimum swing time, s.
    pub min_swing: Option<f64>,
    /// Touchdown distance ahead of the stance toe, m.
    pub touchdown_ahead: Option<f64>,
    /// Knee PD stiffness, 1/s².
    pub knee_kp: Option<f64>,
    /// Knee PD damping, 1/s.
    pub knee_kd: Option<f64>,
    /// Elbow flexion per radian of shoulder angle.
    pub elbow_gain: Option<f64>,
    /// Elbow flexion at a vertical upper arm, rad.
    pub elbow_base: Option<f64>,
    /// Swing toe clearance kept by the knee reflex, m.
    pub clearance: Option<f64>,
    /// Free run of the network before t = 0, s.
    pub preroll: Option<f64>,
    /// Stance knee flexion per metre of step-down gap, rad/m.
    pub step_down_gain: Option<f64>,
    /// Stairs up: how far the hip may lead the stance toe before the swing foot lands, m.
    pub stair_lean: Option<f64>,
    /// Bounce: fraction of the stiff stance leg's hip rise kept, 0–1.
    pub bounce: Option<f64>,
    /// Trunk lean, degrees (+ = forward).
    pub trunk_lean_deg: Option<f64>,
}

/// `[walker.auto]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AutoSpec {
    /// Which constants the keys below override: `"rules"` (default; the hand rules) or
    /// `"learned"` (trained on random courses, `crates/cpgwalk/data/auto_learned.toml`).
    pub preset: Option<AutoPreset>,
    /// Look-ahead distance, m.
    pub lookahead: Option<f64>,
    /// Time constant of parameter changes, s.
    pub tau: Option<f64>,
    /// `c` on level ground.
    pub c_flat: Option<f64>,
    /// `c` on a 5° uphill grade.
    pub c_uphill5: Option<f64>,
    /// `k` on level ground and slopes.
    pub k_flat: Option<f64>,
    /// `c` on stairs up.
    pub c_stairs: Option<f64>,
    /// `k` on stairs up.
    pub k_stairs: Option<f64>,
    /// `c` on stairs down.
    pub c_stairs_down: Option<f64>,
    /// `k` on stairs down.
    pub k_stairs_down: Option<f64>,
    /// Smallest face that counts as a stair, m.
    pub face_min: Option<f64>,
    /// `b` of the hip on the higher footing.
    pub b_high: Option<f64>,
    /// `b` of the other hip.
    pub b_low: Option<f64>,
    /// Height difference that counts as uneven footing, m.
    pub side_min: Option<f64>,
    /// Change of the stairs-up `c` per metre of riser above 0.15 m.
    pub c_stairs_rise: Option<f64>,
    /// `c` on a 5° downhill grade.
    pub c_downhill5: Option<f64>,
    /// How far behind the stance toe a rising face still makes the stairs "up", m.
    pub up_behind: Option<f64>,
    /// The shoulders' `c` as a multiple of the hips' `c` (a style's arm swing).
    pub arm_scale: Option<f64>,
    /// Multiplier of the left hip's `b` target (a style's limp).
    pub b_scale_left: Option<f64>,
    /// Multiplier of the right hip's `b` target.
    pub b_scale_right: Option<f64>,
    /// Forward speed held by the online speed controller, m/s (`speed_control.rs`); set
    /// from `[walker] speed` under `control = "auto"`. Unset: no speed controller.
    pub speed: Option<f64>,
}

/// `walker.auto.preset`: the constants of the terrain-adaptive controller.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AutoPreset {
    /// Trained by `make train-auto` on random courses.
    Learned,
    /// The hand-written rules (the paper's values, generalised; the default).
    #[default]
    Rules,
}

/// The `[terrain]` table: one course for both feet, or one per foot.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TerrainSpec {
    /// Course under both feet.
    pub course: Option<Vec<SegmentSpec>>,
    /// Course under the left foot (with `right`, instead of `course`).
    pub left: Option<CourseSpec>,
    /// Course under the right foot.
    pub right: Option<CourseSpec>,
    /// A seeded random course (instead of `course` or `left`/`right`).
    pub random: Option<RandomTerrainSpec>,
}

/// `[terrain] random = { seed = 7, ... }`: the knobs of [`crate::terrain_random::RandomTerrain`]
/// (each field's meaning, unit and default are documented there and in docs/scenario.md).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct RandomTerrainSpec {
    pub seed: Option<u64>,
    pub length: Option<f64>,
    pub flat_start: Option<f64>,
    pub flat_between: Option<[f64; 2]>,
    pub slopes: Option<f64>,
    pub stairs: Option<f64>,
    pub uneven: Option<f64>,
    pub rough: Option<f64>,
    pub slope_deg: Option<[f64; 2]>,
    pub slope_length: Option<[f64; 2]>,
    pub rise: Option<[f64; 2]>,
    pub run: Option<[f64; 2]>,
    pub steps: Option<[u32; 2]>,
    pub uneven_height: Option<[f64; 2]>,
    pub uneven_length: Option<[f64; 2]>,
    pub roughness: Option<f64>,
    pub rough_length: Option<[f64; 2]>,
}

/// `[terrain.left]` / `[terrain.right]`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CourseSpec {
    /// The segments.
    pub course: Vec<SegmentSpec>,
}

/// One course segment: exactly one of `flat`, `slope` (+ `length`), `stairs` (+ `rise`,
/// `run`), `profile`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentSpec {
    /// Level ground of this horizontal length, m.
    pub flat: Option<f64>,
    /// Slope angle, degrees, positive uphill.
    pub slope: Option<f64>,
    /// Horizontal length of a slope, m.
    pub length: Option<f64>,
    /// Number of steps.
    pub stairs: Option<u32>,
    /// Step height, m (negative = down).
    pub rise: Option<f64>,
    /// Tread depth, m.
    pub run: Option<f64>,
    /// Polyline points `[dx, dy]` relative to the segment start, m.
    pub profile: Option<Vec<[f64; 2]>>,
}

impl WalkerSpec {
    /// Whether the walker has feet (`[walker.body] feet`, default false: the paper's point
    /// feet): the one place the default is decided.
    pub(crate) fn has_feet(&self) -> bool {
        self.body.unwrap_or_default().feet.unwrap_or(false)
    }
}
