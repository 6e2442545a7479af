//! Validating a walker scenario (`[walker]`, `[terrain]`) into a [`WalkerModel`].

use crate::analysis;
use crate::auto::AutoParams;
use crate::body::BodyParams;
use crate::compile::{compile, in_range, unit_of};
use crate::error::ScenarioError;
use crate::foot::FootParams;
use crate::gait::GaitParams;
use crate::style_ramp::{ramp_from, GaitRamp};
use crate::model::Model;
use crate::params::Param;
use crate::speed_control::SpeedParams;
use crate::spec::{CouplingSpec, OscillatorSpec, Spec, Target};
use crate::terrain::{Course, Segment, Terrain};
use crate::terrain_random::{self, RandomTerrain};
use crate::walker::{Control, WalkerModel, PG_NAMES};
use crate::walker_spec::{RandomTerrainSpec, SegmentSpec, WalkerPgSpec, WalkerSpec};
use crate::spec::JointSpec;

type R<T> = Result<T, ScenarioError>;

/// Default start of a walker's steady part: after the start-up steps, s.
pub const STARTUP_S: f64 = 2.0;

/// Target groups of a walker scenario.
pub const GROUPS: [(&str, &[&str]); 2] = [("hips", &["LH", "RH"]), ("shoulders", &["LS", "RS"])];

/// The documented cold start of the walker's PGs: the hips and the shoulders start on
/// opposite neurons (LH and RS on neuron 1, RH and LS on neuron 2), which breaks the
/// left/right symmetry in the direction of the gait's own phase pattern.
pub const DEFAULT_INIT: [[f64; 2]; 4] = [[0.1, 0.0], [0.0, 0.1], [0.0, 0.1], [0.1, 0.0]];

pub(crate) fn expand_groups(t: &Target) -> Target {
    let expand = |n: &str| -> Vec<String> {
        GROUPS.iter().find(|(g, _)| *g == n).map(|(_, m)| m.iter().map(|s| s.to_string()).collect()).unwrap_or_else(|| vec![n.to_string()])
    };
    match t {
        Target::One(s) if s == "*" => t.clone(),
        Target::One(s) => {
            let v = expand(s);
            if v.len() == 1 {
                Target::One(v[0].clone())
            } else {
                Target::Many(v)
            }
        }
        Target::Many(v) => Target::Many(v.iter().flat_map(|s| expand(s)).collect()),
    }
}

fn opt(key: &str, v: Option<f64>, default: f64, range: (f64, f64), unit: &str) -> R<f64> {
    in_range(key, v.unwrap_or(default), range, unit)
}

fn deg(key: &str, v: Option<f64>, default_rad: f64, range_deg: (f64, f64)) -> R<f64> {
    Ok(opt(key, v, default_rad.to_degrees(), range_deg, "degrees")?.to_radians())
}

/// The feet, if `[walker.body] feet = true` (default false: the paper's point-footed body),
/// with their roll angles.
fn foot(w: &WalkerSpec) -> R<Option<FootParams>> {
    let b = w.body.unwrap_or_default();
    if !w.has_feet() {
        return Ok(None);
    }
    let d = FootParams::default();
    Ok(Some(FootParams {
        heel_off: deg("walker.body.heel_off_deg", b.heel_off_deg, d.heel_off, (0.0, 30.0))?,
        push_off: deg("walker.body.push_off_deg", b.push_off_deg, d.push_off, (0.0, 45.0))?,
        swing_dorsiflexion: deg("walker.body.swing_dorsiflexion_deg", b.swing_dorsiflexion_deg, d.swing_dorsiflexion, (0.0, 30.0))?,
        load_flexion: deg("walker.body.load_flexion_deg", b.load_flexion_deg, d.load_flexion, (0.0, 45.0))?,
        load_time: opt("walker.body.load_time", b.load_time, d.load_time, (0.01, 2.0), "s")?,
        stance_knee_max: deg("walker.body.stance_knee_max_deg", b.stance_knee_max_deg, d.stance_knee_max, (5.0, 180.0))?,
        ..d
    }))
}

fn body(w: &WalkerSpec) -> R<BodyParams> {
    let d = if foot(w)?.is_some() { BodyParams::with_feet() } else { BodyParams::default() };
    let b = w.body.unwrap_or_default();
    let len = (0.05, 3.0);
    let body = BodyParams {
        thigh: opt("walker.body.thigh", b.thigh, d.thigh, len, "m")?,
        shank: opt("walker.body.shank", b.shank, d.shank, len, "m")?,
        torso: opt("walker.body.torso", b.torso, d.torso, len, "m")?,
        neck: opt("walker.body.neck", b.neck, d.neck, (0.0, 1.0), "m")?,
        head_radius: opt("walker.body.head_radius", b.head_radius, d.head_radius, (0.01, 0.5), "m")?,
        upper_arm: opt("walker.body.upper_arm", b.upper_arm, d.upper_arm, len, "m")?,
        forearm: opt("walker.body.forearm", b.forearm, d.forearm, len, "m")?,
        knee_max: deg("walker.body.knee_max_deg", b.knee_max_deg, d.knee_max, (10.0, 150.0))?,
        hip_range: (deg("walker.body.hip_min_deg", b.hip_min_deg, d.hip_range.0, (-90.0, 0.0))?, deg("walker.body.hip_max_deg", b.hip_max_deg, d.hip_range.1, (0.0, 120.0))?),
        elbow_max: deg("walker.body.elbow_max_deg", b.elbow_max_deg, d.elbow_max, (0.0, 160.0))?,
        arm_swing_max: deg("walker.body.arm_swing_max_deg", b.arm_swing_max_deg, d.arm_swing_max, (0.0, 180.0))?,
        hand_below_neck: opt("walker.body.hand_below_neck", b.hand_below_neck, d.hand_below_neck, (0.0, 0.5), "m")?,
        landing_knee_max: deg("walker.body.landing_knee_max_deg", b.landing_knee_max_deg, d.landing_knee_max, (0.0, 180.0))?,
        toe_lift_max: opt("walker.body.toe_lift_max", b.toe_lift_max, d.toe_lift_max, (0.02, 3.0), "m")?,
    };
    Ok(body)
}

fn gait(w: &WalkerSpec, dt: f64) -> R<GaitParams> {
    let d = GaitParams::default();
    let g = w.gait.unwrap_or_default();
    let gait = GaitParams {
        k_f: opt("walker.gait.k_f", g.k_f, d.k_f, (0.0, 2.0), "s")?,
        a_f: opt("walker.gait.a_f", g.a_f, d.a_f, (-5.0, 5.0), "rad/s")?,
        knee_min: deg("walker.gait.knee_min_deg", g.knee_min_deg, d.knee_min, (0.0, 90.0))?,
        hip_offset: opt("walker.gait.hip_offset", g.hip_offset, d.hip_offset, (0.0, 1.0), "")?,
        offset_window: opt("walker.gait.offset_window", g.offset_window, d.offset_window, (0.1, 10.0), "s")?,
        min_swing: opt("walker.gait.min_swing", g.min_swing, d.min_swing, (0.0, 2.0), "s")?,
        touchdown_ahead: opt("walker.gait.touchdown_ahead", g.touchdown_ahead, d.touchdown_ahead, (0.0, 1.0), "m")?,
        knee_kp: opt("walker.gait.knee_kp", g.knee_kp, d.knee_kp, (1.0, 1e5), "1/s²")?,
        knee_kd: opt("walker.gait.knee_kd", g.knee_kd, d.knee_kd, (0.0, 1e4), "1/s")?,
        elbow_gain: opt("walker.gait.elbow_gain", g.elbow_gain, d.elbow_gain, (-5.0, 5.0), "")?,
        elbow_base: opt("walker.gait.elbow_base", g.elbow_base, d.elbow_base, (-1.0, 2.0), "rad")?,
        clearance: opt("walker.gait.clearance", g.clearance, d.clearance, (0.0, 0.1), "m")?,
        preroll: opt("walker.gait.preroll", g.preroll, d.preroll, (0.0, 60.0), "s")?,
        step_down_gain: opt("walker.gait.step_down_gain", g.step_down_gain, d.step_down_gain, (0.0, 100.0), "rad/m")?,
        stair_lean: opt("walker.gait.stair_lean", g.stair_lean, d.stair_lean, (0.0, 2.0), "m")?,
        bounce: opt("walker.gait.bounce", g.bounce, d.bounce, (0.0, 1.0), "")?,
        trunk_lean: deg("walker.gait.trunk_lean_deg", g.trunk_lean_deg, d.trunk_lean, (-30.0, 45.0))?,
    };
    // The knee PD is integrated with semi-implicit Euler: Jury's conditions (as for the joints).
    let (a, q) = (dt * gait.knee_kd, dt * dt * gait.knee_kp);
    if !(a < 2.0 && q < 4.0 - 2.0 * a) {
        return Err(ScenarioError::invalid("walker.gait.knee_kp", gait.knee_kp, format!("too stiff for dt = {dt} s with knee_kd = {}: need dt·kd < 2 and dt²·kp < 4 − 2·dt·kd", gait.knee_kd)));
    }
    Ok(gait)
}

fn auto_params(w: &WalkerSpec) -> R<AutoParams> {
    let a = w.auto.unwrap_or_default();
    let d = crate::auto_learned::preset(a.preset.unwrap_or_default())?;
    let (c, k, b) = (Param::C.range(), Param::K.range(), Param::Damping.range());
    Ok(AutoParams {
        lookahead: opt("walker.auto.lookahead", a.lookahead, d.lookahead, (0.1, 5.0), "m")?,
        tau: opt("walker.auto.tau", a.tau, d.tau, (0.001, 10.0), "s")?,
        c_flat: opt("walker.auto.c_flat", a.c_flat, d.c_flat, c, "")?,
        c_uphill5: opt("walker.auto.c_uphill5", a.c_uphill5, d.c_uphill5, c, "")?,
        k_flat: opt("walker.auto.k_flat", a.k_flat, d.k_flat, k, "N·m/rad")?,
        c_stairs: opt("walker.auto.c_stairs", a.c_stairs, d.c_stairs, c, "")?,
        k_stairs: opt("walker.auto.k_stairs", a.k_stairs, d.k_stairs, k, "N·m/rad")?,
        c_stairs_down: opt("walker.auto.c_stairs_down", a.c_stairs_down, d.c_stairs_down, c, "")?,
        k_stairs_down: opt("walker.auto.k_stairs_down", a.k_stairs_down, d.k_stairs_down, k, "N·m/rad")?,
        face_min: opt("walker.auto.face_min", a.face_min, d.face_min, (0.0, 1.0), "m")?,
        b_high: opt("walker.auto.b_high", a.b_high, d.b_high, b, "N·m·s/rad")?,
        b_low: opt("walker.auto.b_low", a.b_low, d.b_low, b, "N·m·s/rad")?,
        side_min: opt("walker.auto.side_min", a.side_min, d.side_min, (0.0, 2.0), "m")?,
        c_stairs_rise: opt("walker.auto.c_stairs_rise", a.c_stairs_rise, d.c_stairs_rise, (-20.0, 20.0), "1/m")?,
        c_downhill5: opt("walker.auto.c_downhill5", a.c_downhill5, d.c_downhill5, c, "")?,
        up_behind: opt("walker.auto.up_behind", a.up_behind, d.up_behind, (0.0, 2.0), "m")?,
        arm_scale: opt("walker.auto.arm_scale", a.arm_scale, d.arm_scale, (0.0, 10.0), "")?,
        b_scale: [
            opt("walker.auto.b_scale_left", a.b_scale_left, d.b_scale[0], (0.01, 10.0), "")?,
            opt("walker.auto.b_scale_right", a.b_scale_right, d.b_scale[1], (0.01, 10.0), "")?,
        ],
        speed: match a.speed {
            Some(v) => Some(SpeedParams { target: opt("walker.auto.speed", Some(v), 0.0, (0.1, 5.0), "m/s")?, ..SpeedParams::default() }),
            None => None,
        },
    })
}

fn segment(key: &str, s: &SegmentSpec) -> R<Segment> {
    let kinds = [s.flat.is_some(), s.slope.is_some(), s.stairs.is_some(), s.profile.is_some()];
    if kinds.iter().filter(|&&k| k).count() != 1 {
        return Err(ScenarioError::invalid(key, "{…}", "each segment needs exactly one of `flat`, `slope`, `stairs`, `profile`"));
    }
    let stray = |name: &str, present: bool| -> R<()> {
        if present {
            Err(ScenarioError::invalid(format!("{key}.{name}"), "…", "does not belong to this kind of segment"))
        } else {
            Ok(())
        }
    };
    if let Some(l) = s.flat {
        stray("length", s.length.is_some())?;
        stray("rise", s.rise.is_some())?;
        stray("run", s.run.is_some())?;
        return Ok(Segment::Flat { length: in_range(&format!("{key}.flat"), l, (0.0, 1000.0), "m")? });
    }
    if let Some(a) = s.slope {
        stray("rise", s.rise.is_some())?;
        stray("run", s.run.is_some())?;
        let angle_deg = in_range(&format!("{key}.slope"), a, (-30.0, 30.0), "degrees")?;
        let length = in_range(&format!("{key}.length"), s.length.ok_or_else(|| ScenarioError::invalid(format!("{key}.length"), "missing", "a slope needs `length` (horizontal, m)"))?, (0.0, 1000.0), "m")?;
        return Ok(Segment::Slope { angle_deg, length });
    }
    if let Some(n) = s.stairs {
        stray("length", s.length.is_some())?;
        if n == 0 || n > 1000 {
            return Err(ScenarioError::invalid(format!("{key}.stairs"), n, "must be a step count from 1 to 1000"));
        }
        let need = |name: &str, v: Option<f64>| v.ok_or_else(|| ScenarioError::invalid(format!("{key}.{name}"), "missing", "stairs need `rise` and `run` (m)"));
        let rise = in_range(&format!("{key}.rise"), need("rise", s.rise)?, (-0.5, 0.5), "m")?;
        let run = in_range(&format!("{key}.run"), need("run", s.run)?, (0.05, 5.0), "m")?;
        return Ok(Segment::Stairs { count: n, rise, run });
    }
    let pts = s.profile.as_ref().map(|p| p.as_slice()).unwrap_or(&[]);
    if pts.is_empty() {
        return Err(ScenarioError::invalid(format!("{key}.profile"), "[]", "needs at least one [dx, dy] point"));
    }
    let mut prev = f64::NEG_INFINITY;
    let mut points = Vec::with_capacity(pts.len());
    for (i, p) in pts.iter().enumerate() {
        let k = format!("{key}.profile[{i}]");
        let dx = in_range(&k, p[0], (0.0, 1000.0), "m (dx)")?;
        let dy = in_range(&k, p[1], (-100.0, 100.0), "m (dy)")?;
        if dx <= prev && i > 0 {
            return Err(ScenarioError::invalid(k, format!("[{dx}, {dy}]"), format!("dx must increase (previous {prev})")));
        }
        prev = dx;
        points.push((dx, dy));
    }
    Ok(Segment::Profile { points })
}

fn course(key: &str, segs: &[SegmentSpec]) -> R<Course> {
    let s: R<Vec<Segment>> = segs.iter().enumerate().map(|(i, s)| segment(&format!("{key}[{i}]"), s)).collect();
    Ok(Course::from_segments(&s?))
}

/// A `[lo, hi]` range of a random course: both in `range`, `lo <= hi`.
fn span_of(key: &str, v: Option<[f64; 2]>, default: [f64; 2], range: (f64, f64), unit: &str) -> R<[f64; 2]> {
    let [lo, hi] = v.unwrap_or(default);
    let (lo, hi) = (in_range(&format!("{key}[0]"), lo, range, unit)?, in_range(&format!("{key}[1]"), hi, range, unit)?);
    if lo > hi {
        return Err(ScenarioError::invalid(key, format!("[{lo}, {hi}]"), "a [lo, hi] range with lo <= hi"));
    }
    Ok([lo, hi])
}

fn random_terrain(r: &RandomTerrainSpec) -> R<Terrain> {
    let d = RandomTerrain::default();
    let k = |name: &str| format!("terrain.random.{name}");
    let steps = r.steps.unwrap_or(d.steps);
    if steps[0] < 1 || steps[1] > 50 || steps[0] > steps[1] {
        return Err(ScenarioError::invalid(k("steps"), format!("{steps:?}"), "a [lo, hi] step count with 1 <= lo <= hi <= 50"));
    }
    let weight = |name: &str, v: Option<f64>, d: f64| opt(&k(name), v, d, (0.0, 1000.0), "(relative frequency)");
    let t = RandomTerrain {
        seed: r.seed.unwrap_or(d.seed),
        length: opt(&k("length"), r.length, d.length, (0.0, 10_000.0), "m")?,
        flat_start: opt(&k("flat_start"), r.flat_start, d.flat_start, (0.5, 100.0), "m")?,
        flat_between: span_of(&k("flat_between"), r.flat_between, d.flat_between, (0.1, 100.0), "m")?,
        slopes: weight("slopes", r.slopes, d.slopes)?,
        stairs: weight("stairs", r.stairs, d.stairs)?,
        uneven: weight("uneven", r.uneven, d.uneven)?,
        rough: weight("rough", r.rough, d.rough)?,
        slope_deg: span_of(&k("slope_deg"), r.slope_deg, d.slope_deg, (0.0, 30.0), "degrees")?,
        slope_length: span_of(&k("slope_length"), r.slope_length, d.slope_length, (0.1, 1000.0), "m")?,
        rise: span_of(&k("rise"), r.rise, d.rise, (0.0, 0.5), "m")?,
        run: span_of(&k("run"), r.run, d.run, (0.05, 5.0), "m")?,
        steps,
        uneven_height: span_of(&k("uneven_height"), r.uneven_height, d.uneven_height, (0.0, 1.0), "m")?,
        uneven_length: span_of(&k("uneven_length"), r.uneven_length, d.uneven_length, (0.1, 100.0), "m")?,
        roughness: opt(&k("roughness"), r.roughness, d.roughness, (0.0, 0.2), "m")?,
        rough_length: span_of(&k("rough_length"), r.rough_length, d.rough_length, (0.7, 100.0), "m")?,
    };
    if t.slopes + t.stairs + t.uneven + t.rough <= 0.0 {
        return Err(ScenarioError::invalid(k("slopes"), 0, "at least one of slopes, stairs, uneven, rough must have a weight above 0"));
    }
    Ok(terrain_random::generate(&t))
}

fn terrain(spec: &Spec) -> R<Terrain> {
    let Some(t) = &spec.terrain else { return Ok(Terrain::default()) };
    if let Some(r) = &t.random {
        if t.course.is_some() || t.left.is_some() || t.right.is_some() {
            return Err(ScenarioError::invalid("terrain.random", "{…}", "give either `random` or a course (`course`, or [terrain.left] and [terrain.right]), not both"));
        }
        return random_terrain(r);
    }
    match (&t.course, &t.left, &t.right) {
        (Some(c), None, None) => {
            let c = course("terrain.course", c)?;
            Ok(Terrain { left: c.clone(), right: c })
        }
        (None, Some(l), Some(r)) => Ok(Terrain { left: course("terrain.left.course", &l.course)?, right: course("terrain.right.course", &r.course)? }),
        (None, None, None) => Ok(Terrain::default()),
        (Some(_), _, _) => Err(ScenarioError::invalid("terrain.course", "[…]", "give either `course` (both feet) or [terrain.left] and [terrain.right], not both")),
        (None, l, _) => Err(ScenarioError::invalid(if l.is_some() { "terrain.right" } else { "terrain.left" }, "missing", "per-foot terrain needs both [terrain.left] and [terrain.right]")),
    }
}

/// Validates a walker scenario and builds the model: the `[walker]` table's own checks, the
/// 4-PG network it stands for (compiled like any network, errors under the walker's keys),
/// then the body, gait, terrain and the automatic controller's constraints.
pub fn compile_walker(spec: &Spec) -> R<WalkerModel> {
    if let Some(styled) = crate::style_spec::styled(spec, |s| compile_walker(s).map(|_| ()))? {
        return compile_walker(&styled);
    }
    let w = walker_table(spec)?;
    let control = control(w)?;
    let first_stance = match w.first_stance.as_deref().unwrap_or("r") {
        "l" => 0,
        "r" => 1,
        other => return Err(ScenarioError::invalid("walker.first_stance", format!("\"{other}\""), "must be \"l\" or \"r\"")),
    };
    let net = network(spec, w)?;
    let gait = gait(w, net.dt)?;
    if let Control::Auto(a) = control {
        check_auto(spec, &a, &net)?;
    }
    let gait_ramps = gait_ramps(spec, w, &net, &gait)?;
    Ok(WalkerModel { net, body: body(w)?, foot: foot(w)?, gait, terrain: terrain(spec)?, control, first_stance, gait_ramps })
}

/// The blends of the gait rules of scheduled styles, sorted by start, each with the style's
/// controller values under `auto`. A style whose rules or controller values go out of range is
/// reported under its entry (`schedule[j].style`, the rule named in the message).
fn gait_ramps(spec: &Spec, w: &WalkerSpec, net: &crate::model::Model, start: &GaitParams) -> R<Vec<GaitRamp>> {
    let mut entries: Vec<(u64, u64, GaitParams, Option<AutoParams>)> = Vec::new();
    for (j, s) in spec.schedule.iter().enumerate() {
        if let Some(g) = s.gait.as_deref() {
            let under = |e: ScenarioError| scheduled_style_key(j, e);
            let to = gait(&WalkerSpec { gait: Some(*g), ..w.clone() }, net.dt).map_err(under)?;
            let auto = match s.auto.as_deref() {
                Some(a) => {
                    let a = auto_params(&WalkerSpec { auto: Some(*a), ..w.clone() }).map_err(under)?;
                    check_auto_margin(&a, net).map_err(under)?;
                    Some(a)
                }
                None => None,
            };
            let steps = (s.ramp.unwrap_or(0.0).max(0.0) / net.dt).round() as u64;
            entries.push((crate::compile::to_step(s.at, net.dt), steps, to, auto));
        }
    }
    entries.sort_by_key(|e| e.0);
    let mut ramps: Vec<GaitRamp> = Vec::with_capacity(entries.len());
    for (at, steps, to, auto) in entries {
        let r = ramp_from(&ramps, start, at, steps, to, auto);
        ramps.push(r);
    }
    Ok(ramps)
}

/// An error about the rules a scheduled style (entry `j`) maps to, reported under the entry.
fn scheduled_style_key(j: usize, e: ScenarioError) -> ScenarioError {
    match e {
        ScenarioError::Invalid { key, value, allowed, line } => {
            ScenarioError::Invalid { key: format!("schedule[{j}].style"), value, allowed: format!("the style maps `{key}` out of range: {allowed}"), line }
        }
        e => e,
    }
}

/// The `[walker]` table, in a scenario without `[[oscillator]]` or `[[coupling]]` and with
/// known PG names only.
fn walker_table(spec: &Spec) -> R<&WalkerSpec> {
    let w = spec.walker.as_ref().ok_or_else(|| ScenarioError::invalid("walker", "missing", "a walker scenario needs a [walker] table"))?;
    if !spec.oscillators.is_empty() {
        return Err(ScenarioError::invalid("oscillator", "[…]", "a walker scenario defines its own four PGs (LH, RH, LS, RS): use [walker] and [walker.pg.NAME] instead of [[oscillator]]"));
    }
    if !spec.couplings.is_empty() {
        return Err(ScenarioError::invalid("coupling", "[…]", "a walker scenario has its own couplings: set their weight with walker.w"));
    }
    for name in w.pg.keys() {
        if !PG_NAMES.contains(&name.as_str()) {
            return Err(ScenarioError::invalid(format!("walker.pg.{name}"), format!("\"{name}\""), "unknown PG: use LH, RH, LS or RS"));
        }
    }
    Ok(w)
}

fn control(w: &WalkerSpec) -> R<Control> {
    match w.control.as_deref().unwrap_or("manual") {
        "manual" => Ok(Control::Manual),
        "auto" => Ok(Control::Auto(auto_params(w)?)),
        other => Err(ScenarioError::invalid("walker.control", format!("\"{other}\""), "must be \"manual\" or \"auto\"")),
    }
}

/// The four PGs' `[[oscillator]]` entries: walker-level values, each checked under its own
/// key, then per-PG overrides, and the documented cold start.
fn pg_oscillators(w: &WalkerSpec) -> R<Vec<OscillatorSpec>> {
    let level = |p: Param, v: Option<f64>| -> R<Option<f64>> { v.map(|v| in_range(&format!("walker.{}", p.key()), v, p.range(), unit_of(p))).transpose() };
    let top = [level(Param::T1, w.T1)?, level(Param::T2, w.T2)?, level(Param::B, w.B)?, level(Param::W, w.W)?, level(Param::C, w.c)?, level(Param::M, w.M)?, level(Param::K, w.k)?, level(Param::Damping, w.b)?];
    let mut oscillators = Vec::new();
    for (i, name) in PG_NAMES.iter().enumerate() {
        let o = w.pg.get(*name).cloned().unwrap_or_default();
        let each = |p: Param, v: Option<f64>, j: usize| -> R<Option<f64>> {
            match v {
                Some(v) => Ok(Some(in_range(&format!("walker.pg.{name}.{}", p.key()), v, p.range(), unit_of(p))?)),
                None => Ok(top[j]),
            }
        };
        let WalkerPgSpec { c, k, b, M, T1, T2, B, W, init } = o;
        let mut init = init.unwrap_or_default();
        init.x1 = init.x1.or(Some(DEFAULT_INIT[i][0]));
        init.x2 = init.x2.or(Some(DEFAULT_INIT[i][1]));
        oscillators.push(OscillatorSpec {
            name: name.to_string(),
            T1: each(Param::T1, T1, 0)?,
            T2: each(Param::T2, T2, 1)?,
            B: each(Param::B, B, 2)?,
            W: each(Param::W, W, 3)?,
            c: each(Param::C, c, 4)?,
            feedback: Some(true),
            joint: Some(JointSpec { M: each(Param::M, M, 5)?, k: each(Param::K, k, 6)?, b: each(Param::Damping, b, 7)? }),
            init: Some(Box::new(init)),
            ..OscillatorSpec::default()
        });
    }
    Ok(oscillators)
}

/// The network a walker stands for, compiled like any network; errors about the generated
/// oscillators are reported under the walker's own keys.
fn network(spec: &Spec, w: &WalkerSpec) -> R<Model> {
    let coupling = in_range("walker.w", w.w.unwrap_or(-1.0), (-10.0, 0.0), "(inhibitory links only)")?;
    let link = |a: &str, b: &str| CouplingSpec { from: a.into(), to: b.into(), w: coupling, symmetric: Some(true) };
    let mut net_spec = Spec {
        oscillators: pg_oscillators(w)?,
        couplings: vec![link("LH", "RH"), link("LS", "RS"), link("LH", "LS"), link("RH", "RS")],
        walker: None,
        terrain: None,
        ..spec.clone()
    };
    for d in &mut net_spec.disturbances {
        d.target = expand_groups(&d.target);
    }
    for s in &mut net_spec.schedule {
        s.target = expand_groups(&s.target);
    }
    let mut net = compile(&net_spec).map_err(walker_key)?;
    if spec.metrics.and_then(|m| m.steady_from).is_none() {
        // A walker's steady part starts after the start-up steps.
        net.steady_from = STARTUP_S.min(0.5 * net.duration);
    }
    crate::compile::check_run_size(net.n_steps, net.dt, net.sample_every, crate::walker_run::columns().len(), 4)?;
    Ok(net)
}

/// An error under `oscillator[i].…` renamed to `walker.pg.NAME.…`.
fn walker_key(e: ScenarioError) -> ScenarioError {
    match e {
        ScenarioError::Invalid { key, value, allowed, line } => {
            let key = match key.strip_prefix("oscillator[").and_then(|r| r.split_once("].")) {
                Some((i, rest)) => format!("walker.pg.{}.{rest}", i.parse::<usize>().ok().and_then(|i| PG_NAMES.get(i)).unwrap_or(&"?")),
                None => key,
            };
            ScenarioError::Invalid { key, value, allowed, line }
        }
        e => e,
    }
}

/// Under the automatic controller: no schedule of the `c`, `k`, `b` it owns, and its stiffest
/// values stable at the time step.
fn check_auto(spec: &Spec, a: &AutoParams, net: &Model) -> R<()> {
    for (j, sch) in spec.schedule.iter().enumerate() {
        if let Some(key) = ["c", "k", "b"].iter().find(|k| sch.set.contains_key(**k)) {
            return Err(ScenarioError::invalid(
                format!("schedule[{j}].set.{key}"),
                sch.set[*key],
                "walker.control = \"auto\" sets c, k and b itself: schedule other parameters, or use manual control",
            ));
        }
    }
    check_auto_margin(a, net)
}

/// The controller's stiffest values stable at the time step.
fn check_auto_margin(a: &AutoParams, net: &Model) -> R<()> {
    for (i, pg) in net.pgs.iter().enumerate().take(2) {
        let mut p = pg.params;
        p.joint.k = p.joint.k.max(a.k_stairs).max(a.k_flat).max(a.k_stairs_down);
        p.joint.b = p.joint.b.max(a.b_high).max(a.b_low);
        let m = analysis::step_margin(net.integrator, &p, true, net.input_weight(i), net.dt);
        if m < 1.0 {
            let (key, v) = [("walker.auto.k_stairs", a.k_stairs), ("walker.auto.k_stairs_down", a.k_stairs_down), ("walker.auto.k_flat", a.k_flat)]
                .into_iter()
                .fold(("walker.auto.k_stairs", a.k_stairs), |best, c| if c.1 > best.1 { c } else { best });
            return Err(ScenarioError::invalid(key, v, format!("too stiff for dt = {} s (stability margin {m:.2} < 1)", net.dt)));
        }
    }
    Ok(())
}
