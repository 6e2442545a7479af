//! `[walker] style`, `[walker.style]`, `speed` and `cadence` of a scenario: read and checked
//! into a [`Style`], then written into the walker's own keys (per-PG values and gait rules)
//! before the walker is compiled. A scenario without them is left untouched.


use crate::limits::in_range;
use crate::error::ScenarioError;
use crate::gait::GaitParams;
use crate::params::{JointParams, PgParams};
use crate::spec::{ScheduleSpec, Spec};
use crate::style::{arm_factor, limp_factors, map, preset, preset_names, Levers, Style, KNOBS};
use crate::style_target::{resolve_for, table};
use crate::walker::PG_NAMES;
use crate::walker_spec::{AutoSpec, GaitSpec, WalkerSpec};

type R<T> = Result<T, ScenarioError>;

pub use crate::style_toml::{StyleSpec, StyleValue};

fn knob_names() -> String {
    KNOBS.iter().map(|k| k.0).collect::<Vec<_>>().join(", ")
}

fn named_preset(key: &str, name: &str) -> R<Style> {
    preset(name).ok_or_else(|| ScenarioError::invalid(key, format!("\"{name}\""), format!("unknown preset: use one of {}", preset_names())))
}

/// The style a walker spec asks for (`None` when it names none).
pub fn style_of(w: &WalkerSpec) -> R<Option<Style>> {
    w.style.as_ref().map(|s| style_from("walker.style", s)).transpose()
}

/// The style a `style` value under `key` names.
pub fn style_from(key: &str, spec: &StyleSpec) -> R<Style> {
    let table = match spec {
        StyleSpec::Preset(name) => return named_preset(key, name),
        StyleSpec::Table(t) => t,
    };
    let mut style = match table.get("preset") {
        None => Style::default(),
        Some(StyleValue::Name(n)) => named_preset(&format!("{key}.preset"), n)?,
        Some(StyleValue::Number(v)) => return Err(ScenarioError::invalid(format!("{key}.preset"), v, format!("must be a preset name: one of {}", preset_names()))),
    };
    let prefix = key;
    for (knob, v) in table.iter().filter(|(k, _)| k.as_str() != "preset") {
        let key = format!("{prefix}.{knob}");
        let Some(&(_, range, unit)) = KNOBS.iter().find(|k| k.0 == knob) else {
            return Err(ScenarioError::invalid(key, "…", format!("unknown style knob: use `preset` or one of {}", knob_names())));
        };
        let v = match v {
            StyleValue::Number(v) => in_range(&key, *v, range, unit)?,
            StyleValue::Name(n) => return Err(ScenarioError::invalid(key, format!("\"{n}\""), format!("must be a number from {} to {} {unit}", range.0, range.1))),
        };
        style.set(knob, v);
    }
    Ok(style)
}

/// Keys a speed or cadence target cannot be combined with: the inverse map was fitted with
/// the reference PGs.
fn check_reference_pgs(w: &WalkerSpec, target: &str) -> R<()> {
    let top = [("c", w.c), ("k", w.k), ("b", w.b), ("M", w.M), ("T1", w.T1), ("T2", w.T2), ("B", w.B), ("W", w.W)];
    let mut set: Vec<(String, f64)> = top.iter().filter_map(|(k, v)| v.map(|v| (format!("walker.{k}"), v))).collect();
    for (name, p) in &w.pg {
        let each = [("c", p.c), ("k", p.k), ("b", p.b), ("M", p.M), ("T1", p.T1), ("T2", p.T2), ("B", p.B), ("W", p.W)];
        set.extend(each.iter().filter_map(|(k, v)| v.map(|v| (format!("walker.pg.{name}.{k}"), v))));
    }
    match set.first() {
        Some((key, v)) => Err(ScenarioError::invalid(key.clone(), v, format!("`{target}` sets the PGs itself (its map is fitted with the reference PGs): remove this key or the target"))),
        None => Ok(()),
    }
}

/// The style with the scenario's speed and cadence targets resolved into stride and tempo.
fn with_targets(w: &WalkerSpec, style: Style) -> R<Style> {
    targets_at("walker", w, style, w.speed, w.cadence)
}

/// The style with `speed` and `cadence` (given under `prefix`) resolved into stride and tempo.
fn targets_at(prefix: &str, w: &WalkerSpec, style: Style, speed: Option<f64>, cadence: Option<f64>) -> R<Style> {
    if speed.is_none() && cadence.is_none() {
        return Ok(style);
    }
    let target = if speed.is_some() { "speed" } else { "cadence" };
    check_reference_pgs(w, &format!("{prefix}.{target}"))?;
    // The speed table of this walker's body (point feet or feet).
    let tb = table(w.has_feet());
    resolve_for(tb, &style, speed, cadence).map_err(|u| {
        let (value, unit) = if u.key == "speed" { (speed, "m/s") } else { (cadence, "steps/min") };
        let note = if u.key == "cadence" { format!(" (tempo {}–{} × {})", KNOBS[1].1 .0, KNOBS[1].1 .1, tb.cadence_ref) } else { String::new() };
        ScenarioError::invalid(format!("{prefix}.{}", u.key), value.unwrap_or(f64::NAN), format!("out of the reachable range {:.3}–{:.3} {unit} on flat ground{note}", u.range.0, u.range.1))
    })
}

/// The levers of a walker spec: its own values, or the defaults.
fn levers(w: &WalkerSpec) -> Levers {
    let (p, j, g) = (PgParams::default(), JointParams::default(), GaitParams::default());
    let gs = w.gait.unwrap_or_default();
    let mut l = Levers {
        c: [0.0; 4],
        b: [0.0; 4],
        T1: [0.0; 4],
        T2: [0.0; 4],
        M: [0.0; 4],
        k_f: gs.k_f.unwrap_or(g.k_f),
        a_f: gs.a_f.unwrap_or(g.a_f),
        knee_min: gs.knee_min_deg.map(f64::to_radians).unwrap_or(g.knee_min),
        knee_kp: gs.knee_kp.unwrap_or(g.knee_kp),
        knee_kd: gs.knee_kd.unwrap_or(g.knee_kd),
        times: [gs.min_swing.unwrap_or(g.min_swing), gs.offset_window.unwrap_or(g.offset_window), gs.preroll.unwrap_or(g.preroll)],
        elbow_base: gs.elbow_base.unwrap_or(g.elbow_base),
        bounce: gs.bounce.unwrap_or(g.bounce),
        trunk_lean: gs.trunk_lean_deg.map(f64::to_radians).unwrap_or(g.trunk_lean),
    };
    for (i, name) in PG_NAMES.iter().enumerate() {
        let o = w.pg.get(*name).cloned().unwrap_or_default();
        l.c[i] = o.c.or(w.c).unwrap_or(p.c);
        l.b[i] = o.b.or(w.b).unwrap_or(j.b);
        l.T1[i] = o.T1.or(w.T1).unwrap_or(p.t1);
        l.T2[i] = o.T2.or(w.T2).unwrap_or(p.t2);
        l.M[i] = o.M.or(w.M).unwrap_or(j.m);
    }
    l
}

/// The walker's `[walker.gait]` keys (`own`, or none) with the styled levers' gait rules.
fn gait_spec(own: Option<GaitSpec>, l: &Levers) -> GaitSpec {
    let mut g = own.unwrap_or_default();
    (g.k_f, g.a_f, g.knee_min_deg, g.knee_kp, g.knee_kd) = (Some(l.k_f), Some(l.a_f), Some(l.knee_min.to_degrees()), Some(l.knee_kp), Some(l.knee_kd));
    (g.min_swing, g.offset_window, g.preroll) = (Some(l.times[0]), Some(l.times[1]), Some(l.times[2]));
    (g.elbow_base, g.bounce, g.trunk_lean_deg) = (Some(l.elbow_base), Some(l.bounce), Some(l.trunk_lean.to_degrees()));
    g
}

/// Writes styled levers back into the walker's keys (and, under `control = "auto"`, scales
/// the controller's `c` by the stride and its damping and time constant by the tempo, and
/// hands it the speed target to hold online).
fn write(w: &mut WalkerSpec, l: &Levers, style: &Style, speed: Option<f64>) {
    for (i, name) in PG_NAMES.iter().enumerate() {
        let o = w.pg.entry(name.to_string()).or_default();
        (o.c, o.b, o.T1, o.T2, o.M) = (Some(l.c[i]), Some(l.b[i]), Some(l.T1[i]), Some(l.T2[i]), Some(l.M[i]));
    }
    w.gait = Some(gait_spec(w.gait, l));
    if w.control.as_deref() == Some("auto") {
        w.auto = Some(styled_auto(w, style, speed));
    }
}

/// The controller's values under `style` (from the walker's own `[walker.auto]`, or the
/// preset's): its `c` scaled by the stride, its damping and time constant by the tempo, the
/// style's arm share and limp kept, and the speed target handed to it to hold online.
fn styled_auto(w: &WalkerSpec, style: &Style, speed: Option<f64>) -> AutoSpec {
    let mut a = w.auto.unwrap_or_default();
    let d = crate::auto_learned::preset(a.preset.unwrap_or_default()).unwrap_or_default();
    let (c, s) = (style.stride, style.tempo);
    a.c_flat = Some(a.c_flat.unwrap_or(d.c_flat) * c);
    a.c_uphill5 = Some(a.c_uphill5.unwrap_or(d.c_uphill5) * c);
    a.c_downhill5 = Some(a.c_downhill5.unwrap_or(d.c_downhill5) * c);
    a.c_stairs_rise = Some(a.c_stairs_rise.unwrap_or(d.c_stairs_rise) * c);
    a.c_stairs = Some(a.c_stairs.unwrap_or(d.c_stairs) * c);
    a.c_stairs_down = Some(a.c_stairs_down.unwrap_or(d.c_stairs_down) * c);
    a.b_high = Some(a.b_high.unwrap_or(d.b_high) / s);
    a.b_low = Some(a.b_low.unwrap_or(d.b_low) / s);
    a.tau = Some(a.tau.unwrap_or(d.tau) / s);
    // The controller sets the hips' c and b; the style keeps the arms' share and the limp.
    let limp = limp_factors(style);
    a.arm_scale = Some(a.arm_scale.unwrap_or(d.arm_scale) * arm_factor(style));
    a.b_scale_left = Some(a.b_scale_left.unwrap_or(d.b_scale[0]) * limp[0]);
    a.b_scale_right = Some(a.b_scale_right.unwrap_or(d.b_scale[1]) * limp[1]);
    // A speed target is also held online (slopes): `speed_control.rs`.
    a.speed = a.speed.or(speed);
    a
}

/// The scenario with its style and targets written into the walker's own keys, or `None`
/// when it has neither (it is then compiled as it is, byte for byte). `check` compiles the
/// scenario without the style first, so that the user's own values are checked under their
/// own keys before they are styled.
pub fn styled(spec: &Spec, check: impl Fn(&Spec) -> R<()>) -> R<Option<Spec>> {
    let Some(w) = &spec.walker else { return Ok(None) };
    let scheduled = spec.schedule.iter().any(|s| s.style.is_some() || s.speed.is_some() || s.cadence.is_some());
    if w.style.is_none() && w.speed.is_none() && w.cadence.is_none() && !scheduled {
        return Ok(None);
    }
    let own = style_of(w)?.unwrap_or_default();
    let style = with_targets(w, own)?;
    let mut plain = w.clone();
    (plain.style, plain.speed, plain.cadence) = (None, None, None);
    let base = levers(&plain);
    let mut out = Spec { walker: Some(plain.clone()), ..spec.clone() };
    expand_schedule(&mut out, &base, w, own)?;
    check(&out)?;
    if style != Style::default() || w.speed.is_some() || w.cadence.is_some() {
        write(&mut plain, &map(&style, &base), &style, w.speed);
    }
    out.walker = Some(plain);
    Ok(Some(out))
}

/// `[[schedule]]` entries with a `style`: each becomes one entry per PG that sets (with the
/// entry's ramp) the PG values the style maps the scenario's own values to. The first takes
/// the entry's place, so later entries keep their index in messages, and carries the style's
/// gait rules, which blend over the same ramp (`style_ramp.rs`). Under `auto` the controller
/// owns `c` and `b`: the entries set the rest, and the first carries the style's controller
/// values instead.
fn expand_schedule(spec: &mut Spec, base: &Levers, w: &WalkerSpec, own: Style) -> R<()> {
    let auto = w.control.as_deref() == Some("auto");
    let n = spec.schedule.len();
    for j in 0..n {
        let e = &mut spec.schedule[j];
        let (speed, cadence) = (e.speed.take(), e.cadence.take());
        let st = e.style.take();
        if st.is_none() && speed.is_none() && cadence.is_none() {
            continue;
        }
        check_style_entry(&spec.schedule[j], j)?;
        // The entry's style, or the walker's own, with the entry's targets.
        let style = match &st {
            Some(st) => style_from(&format!("schedule[{j}].style"), st)?,
            None => own,
        };
        let style = targets_at(&format!("schedule[{j}]"), w, style, speed, cadence)?;
        let l = map(&style, base);
        let entry = |pg: usize| {
            let all = [("c", l.c[pg]), ("b", l.b[pg]), ("T1", l.T1[pg]), ("T2", l.T2[pg]), ("M", l.M[pg])];
            let set = all.into_iter().filter(|(k, _)| !(auto && matches!(*k, "c" | "b"))).map(|(k, v)| (k.to_string(), v)).collect();
            ScheduleSpec { target: crate::spec::Target::One(PG_NAMES[pg].to_string()), set, ..spec.schedule[j].clone() }
        };
        let rest: Vec<ScheduleSpec> = (1..4).map(entry).collect();
        // The gait rules blend over the same ramp (`style_ramp.rs`), from the scenario's own.
        let controller = auto.then(|| Box::new(styled_auto(w, &style, speed)));
        spec.schedule[j] = ScheduleSpec { gait: Some(Box::new(gait_spec(w.gait, &l))), auto: controller, ..entry(0) };
        spec.schedule.extend(rest);
    }
    Ok(())
}

/// A style entry sets no parameters itself and applies to all four PGs.
fn check_style_entry(e: &ScheduleSpec, j: usize) -> R<()> {
    if !e.set.is_empty() {
        return Err(ScenarioError::invalid(format!("schedule[{j}].set"), "{…}", "give either `style`/`speed`/`cadence` or `set` in one entry"));
    }
    if e.target != crate::spec::Target::all() {
        return Err(ScenarioError::invalid(format!("schedule[{j}].target"), "…", "a style applies to all four PGs: leave `target` out"));
    }
    Ok(())
}
