//! Walking styles: a handful of knobs mapped deterministically onto the PGs' `c`, `b`, time
//! constants and inertia (per side), the gait rules and the knee posture (see
//! `docs/styles.md` for the mapping and why).
//!
//! The central fact used here: the walker's equations are invariant under a change of time
//! scale. Dividing `T1`, `T2`, `b` and every gait time by `s`, `M` by `s²`, and multiplying
//! the knee PD gains by `s²` and `s` (with `k`, `c`, `B`, `W` and the geometry unchanged)
//! gives the same walk `s` times faster: cadence × `s`, step length unchanged. So *tempo*
//! is exact and independent of *stride*, which is the hips' `c` (the PG amplitude scales
//! exactly with `c`, docs/model.md §1). Everything here is a pure function of its inputs.

use crate::walker::{LH, LS, RH, RS};

/// The style knobs. Each one is a multiplier of the reference gait (1 = unchanged), an
/// angle, or a documented −1..1 scale; [`Style::default`] is the reference walk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    /// Stride: multiplier of the hips' excitation `c` (the hip swing amplitude, and so the
    /// step length: 0.61 m at 1, 0.50 m at 0.8, 0.71 m at 1.2). Range 0.4–2.0, default 1.
    pub stride: f64,
    /// Tempo: multiplier of the whole rhythm (time scale of PGs, joints and gait rules):
    /// cadence × tempo at the same step length (128 steps/min at 1). Range 0.6–1.5, default 1.
    pub tempo: f64,
    /// Arm swing: multiplier of the shoulders' `c` relative to the hips' `c`, so the arms
    /// also swing wider with a longer stride. Range 0.2–2.0, default 1.
    pub arm_swing: f64,
    /// Knee bend (crouch): smallest knee flexion of both legs at all times, degrees (lowers the
    /// hip: 50° ≈ 8 % lower). Range 0–60, default 0.
    pub knee_bend_deg: f64,
    /// Knee lift: multiplier of the knee rule's gain `k_f` (the swing knee's flexion per
    /// hip velocity), at the same constant part `k_f·a_f`. Range 0.5–2.0, default 1.
    pub knee_lift: f64,
    /// Limp: left/right asymmetry, −1..1. Positive favours the left leg (shorter left
    /// stance): the left hip's damping `b` is multiplied by `1 − 0.5·limp`, the right one's by
    /// `1 + 0.5·limp`; negative mirrors it. Default 0.
    pub limp: f64,
    /// Trunk lean: the torso's forward lean from the vertical, degrees (negative leans back).
    /// Posture: the neck, head and arms follow it. Range −15–30, default 0.
    pub trunk_lean_deg: f64,
    /// Bounce, 0–1: the fraction of the stiff stance leg's vertical hip excursion kept (the
    /// stance knee flexes at mid-stance to flatten the rest; it also shortens the step, and
    /// below 0.5 the lowered hip lands the swing foot early). Range 0.5–1, default 1.
    pub bounce: f64,
    /// Vigour, 0–1 (0.5 = the reference): the effort in the movement, as `v = vigour − 0.5`:
    /// the shoulders' `c` × (1 + 0.8·v), the knee rule's `k_f` × (1 + 0.4·v) (at the same
    /// constant part), the elbows' bend at a vertical upper arm × (1 + 1.2·v). Default 0.5.
    pub vigour: f64,
}

impl Default for Style {
    fn default() -> Self {
        Style { stride: 1.0, tempo: 1.0, arm_swing: 1.0, knee_bend_deg: 0.0, knee_lift: 1.0, limp: 0.0, trunk_lean_deg: 0.0, bounce: 1.0, vigour: 0.5 }
    }
}

/// The knobs: name, allowed range, unit (for messages and docs).
pub const KNOBS: [(&str, (f64, f64), &str); 9] = [
    ("stride", (0.4, 2.0), "(multiplier of the hips' c)"),
    ("tempo", (0.6, 1.5), "(multiplier of the rhythm)"),
    ("arm_swing", (0.2, 2.0), "(multiplier of the shoulders' c)"),
    ("knee_bend_deg", (0.0, 60.0), "degrees"),
    ("knee_lift", (0.5, 2.0), "(multiplier of k_f)"),
    ("limp", (-1.0, 1.0), "(positive: left leg favoured)"),
    ("trunk_lean_deg", (-15.0, 30.0), "degrees (positive: forward)"),
    ("bounce", (0.5, 1.0), "(fraction of the hip's vertical excursion kept)"),
    ("vigour", (0.0, 1.0), "(0.5: the reference effort)"),
];

impl Style {
    /// A knob by name.
    pub fn get(&self, knob: &str) -> Option<f64> {
        Some(match knob {
            "stride" => self.stride,
            "tempo" => self.tempo,
            "arm_swing" => self.arm_swing,
            "knee_bend_deg" => self.knee_bend_deg,
            "knee_lift" => self.knee_lift,
            "limp" => self.limp,
            "trunk_lean_deg" => self.trunk_lean_deg,
            "bounce" => self.bounce,
            "vigour" => self.vigour,
            _ => return None,
        })
    }

    /// Sets a knob by name; `false` for an unknown name.
    pub fn set(&mut self, knob: &str, v: f64) -> bool {
        let slot = match knob {
            "stride" => &mut self.stride,
            "tempo" => &mut self.tempo,
            "arm_swing" => &mut self.arm_swing,
            "knee_bend_deg" => &mut self.knee_bend_deg,
            "knee_lift" => &mut self.knee_lift,
            "limp" => &mut self.limp,
            "trunk_lean_deg" => &mut self.trunk_lean_deg,
            "bounce" => &mut self.bounce,
            "vigour" => &mut self.vigour,
            _ => return false,
        };
        *slot = v;
        true
    }
}

/// A preset: the six gait knobs, then (trunk lean, bounce, vigour).
const fn st(stride: f64, tempo: f64, arm_swing: f64, knee_bend_deg: f64, knee_lift: f64, limp: f64, posture: (f64, f64, f64)) -> Style {
    let (trunk_lean_deg, bounce, vigour) = posture;
    Style { stride, tempo, arm_swing, knee_bend_deg, knee_lift, limp, trunk_lean_deg, bounce, vigour }
}

/// The presets, by name (their intent is in `docs/styles.md`).
pub const PRESETS: [(&str, Style); 10] = [
    ("neutral", st(1.0, 1.0, 1.0, 0.0, 1.0, 0.0, (0.0, 1.0, 0.5))),
    ("brisk", st(1.15, 1.15, 1.1, 0.0, 1.1, 0.0, (4.0, 1.0, 0.7))),
    ("stroll", st(0.9, 0.85, 0.8, 0.0, 1.0, 0.0, (0.0, 1.0, 0.4))),
    ("tired", st(0.9, 0.88, 0.6, 10.0, 0.85, 0.0, (12.0, 1.0, 0.2))),
    ("elderly", st(0.72, 0.9, 0.7, 8.0, 0.9, 0.0, (10.0, 1.0, 0.35))),
    ("proud", st(1.05, 1.0, 1.35, 0.0, 1.0, 0.0, (-5.0, 1.0, 0.6))),
    ("sneak", st(1.2, 0.8, 0.7, 42.0, 1.4, 0.0, (15.0, 1.0, 0.5))),
    ("limp_left", st(0.9, 0.9, 0.9, 0.0, 1.0, 0.35, (2.0, 1.0, 0.5))),
    ("limp_right", st(0.9, 0.9, 0.9, 0.0, 1.0, -0.35, (2.0, 1.0, 0.5))),
    ("march", st(1.0, 1.0, 1.3, 0.0, 1.4, 0.0, (-2.0, 1.0, 0.8))),
];

/// A preset by name.
pub fn preset(name: &str) -> Option<Style> {
    PRESETS.iter().find(|(n, _)| *n == name).map(|(_, s)| *s)
}

/// The preset names, comma-separated (for messages).
pub fn preset_names() -> String {
    PRESETS.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
}

/// The values a style acts on, per PG (LH, RH, LS, RS) and for the gait rules: the
/// scenario's own values (or the defaults). [`map`] returns the same struct, styled.
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(non_snake_case)]
pub struct Levers {
    /// Excitation per PG.
    pub c: [f64; 4],
    /// Joint damping per PG, N·m·s/rad.
    pub b: [f64; 4],
    /// `T1` per PG, s.
    pub T1: [f64; 4],
    /// `T2` per PG, s.
    pub T2: [f64; 4],
    /// Joint inertia per PG, kg·m².
    pub M: [f64; 4],
    /// Knee rule gain, s.
    pub k_f: f64,
    /// Knee rule bias, rad/s.
    pub a_f: f64,
    /// Smallest knee flexion, rad.
    pub knee_min: f64,
    /// Knee PD stiffness, 1/s².
    pub knee_kp: f64,
    /// Knee PD damping, 1/s.
    pub knee_kd: f64,
    /// Gait times (minimum swing, offset window, pre-roll), s.
    pub times: [f64; 3],
    /// Elbow flexion at a vertical upper arm, rad.
    pub elbow_base: f64,
    /// Bounce (fraction of the hip's vertical excursion kept).
    pub bounce: f64,
    /// Trunk lean, rad (+ = forward).
    pub trunk_lean: f64,
}

/// The style applied to the levers: pure, deterministic, and the identity for
/// [`Style::default`] (bit for bit: every factor is then exactly 1).
pub fn map(style: &Style, l: &Levers) -> Levers {
    let s = style.tempo;
    let mut out = *l;
    let limp = limp_factors(style);
    let v = style.vigour - 0.5;
    for pg in [LH, RH, LS, RS] {
        let arm = if pg == LS || pg == RS { arm_factor(style) } else { 1.0 };
        out.c[pg] = l.c[pg] * style.stride * arm;
        let side = if pg == LH || pg == RH { limp[pg] } else { 1.0 };
        out.b[pg] = l.b[pg] / s * side;
        out.T1[pg] = l.T1[pg] / s;
        out.T2[pg] = l.T2[pg] / s;
        out.M[pg] = l.M[pg] / (s * s);
    }
    // Knee rule k_f·(ω + a_f): ω scales with s, so k_f/s keeps the swing knee's flexion;
    // knee_lift scales that part only, the constant part k_f·a_f is kept.
    let lift = style.knee_lift * (1.0 + 0.4 * v);
    if lift != 1.0 || s != 1.0 {
        out.k_f = l.k_f * lift / s;
        out.a_f = if out.k_f > 0.0 { l.k_f * l.a_f / out.k_f } else { l.a_f };
    }
    out.knee_min = l.knee_min + style.knee_bend_deg.to_radians();
    out.knee_kp = l.knee_kp * s * s;
    out.knee_kd = l.knee_kd * s;
    out.times = l.times.map(|t| t / s);
    out.elbow_base = l.elbow_base * (1.0 + 1.2 * v);
    out.bounce = l.bounce * style.bounce;
    out.trunk_lean = l.trunk_lean + style.trunk_lean_deg.to_radians();
    out
}

/// The shoulders' `c` factor relative to the hips': arm swing × (1 + 0.8·(vigour − 0.5)).
pub fn arm_factor(style: &Style) -> f64 {
    style.arm_swing * (1.0 + 0.8 * (style.vigour - 0.5))
}

/// The hips' damping factors (left, right) of a limp.
pub fn limp_factors(style: &Style) -> [f64; 2] {
    [1.0 - 0.5 * style.limp, 1.0 + 0.5 * style.limp]
}
