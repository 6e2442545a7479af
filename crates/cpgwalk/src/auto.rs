//! Terrain-adaptive control (paper §3-2): `c` of all four PGs, `k` and `b` of each hip PG, set
//! from the ground under the stance foot and where the swing foot will land, smoothly.
//!
//! The paper gives hand-found values only: 5° uphill `c` 1.0 → 1.5; stairs 0.15 × 0.30
//! `k = 13`, `c = 1.7`; a left/right height difference `b = 0.4` on the hip of the higher
//! footing and 1.0 on the lower. The slope and left/right values carry over to this project's
//! reference oscillator. The stair values climb the paper's 0.15 × 0.30 stairs here too (in
//! manual control), but under this controller on stairs of other sizes the fast `k = 13`
//! rhythm folds the loaded knee (see README), so the stair defaults are the ones measured to
//! climb every tested size: `c = 2.0, k = 5` up, `c = 1.5, k = 5` down.
//! This controller generalises them:
//! - it looks at the ground over the next step (`lookahead` metres ahead of the stance toe)
//!   and measures the grade (rise over run) and the largest vertical face there;
//! - uphill, `c` rises linearly with the grade from `c_flat` to `c_uphill5` at 5° (capped at
//!   twice that grade), downhill likewise toward `c_downhill5` (equal to `c_flat` in the hand
//!   rules); stairs (a face of at least `face_min` ahead) use the stair values, up or down,
//!   the `c` up changed by `c_stairs_rise` per metre of riser above 0.15 m (0 in the rules);
//!   a rising face up to `up_behind` behind the stance toe makes them "up" whatever the grade
//!   ahead (the top of a flight; 0 in the rules: the grade alone decides);
//! - `b` of each hip is lowered toward `b_high` for the foot whose footing is higher than the
//!   other's by more than `side_min`;
//! - every value moves toward its target with time constant `tau`, so changes are smooth.
//!
//! Two sets of constants: the hand rules ([`AutoParams::default`], `preset = "rules"`, the
//! default) and the learned ones (`preset = "learned"`; trained by `make train-auto` on random
//! courses, see `auto_learned.rs`).
//!
//! Pure: [`targets`] reads the ground, [`toward`] returns the next [`Setting`]; the walker
//! writes it into its PGs.

use crate::params::Param;
use crate::speed_control::SpeedParams;
use crate::terrain::Terrain;
use crate::vec2::Vec2;

/// Parameters of the terrain-adaptive controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AutoParams {
    /// How far ahead of the stance toe the ground is read, m. Default 0.7.
    pub lookahead: f64,
    /// Time constant of the parameter changes, s. Default 0.3.
    pub tau: f64,
    /// `c` on level ground. Default 1.0.
    pub c_flat: f64,
    /// `c` on a 5° uphill grade (0.0875), the paper's value. Default 1.5.
    pub c_uphill5: f64,
    /// `k` on level ground and slopes. Default 5.0.
    pub k_flat: f64,
    /// `c` on stairs up. Default 2.0 (with `k_stairs = 5`; the paper's 1.7 with k = 13 climbs
    /// 0.15 × 0.30 but not the other sizes tested).
    pub c_stairs: f64,
    /// `k` on stairs up. Default 5.0.
    pub k_stairs: f64,
    /// `c` on stairs down. Default 1.5.
    pub c_stairs_down: f64,
    /// `k` on stairs down. Default 5.0.
    pub k_stairs_down: f64,
    /// Smallest vertical face that counts as a stair, m. Default 0.05.
    pub face_min: f64,
    /// `b` of the hip on the higher footing. Default 0.4.
    pub b_high: f64,
    /// `b` of the hip on the lower footing, and everywhere else. Default 1.0.
    pub b_low: f64,
    /// Left/right height difference that counts as uneven footing, m. Default 0.05.
    pub side_min: f64,
    /// Change of the stairs-up `c` per metre of riser height above 0.15 m (the paper's riser),
    /// 1/m. Default 0 (the hand rules use one `c` for every riser).
    pub c_stairs_rise: f64,
    /// `c` on a 5° downhill grade (scaled linearly with the grade up to 10°). Default 1.0
    /// (= `c_flat`: the hand rules do not change `c` downhill).
    pub c_downhill5: f64,
    /// How far behind the stance toe a rising face (of at least `face_min`) still makes the
    /// stairs "up", m: at the top of a flight the trailing foot has the last riser still to
    /// clear, while the level ground ahead reads as "not uphill". Default 0 (the hand rules:
    /// stairs are up or down by the grade ahead alone, so the top of a flight gets the
    /// stairs-down values).
    pub up_behind: f64,
    /// The shoulders' `c` as a multiple of the hips' `c` the controller sets (a style's arm
    /// swing, `docs/styles.md`). Default 1.
    pub arm_scale: f64,
    /// Multiplier of each hip's `b` target (left, right): a style's limp. Default (1, 1).
    pub b_scale: [f64; 2],
    /// The online speed controller (`speed_control.rs`), on when the walker has a speed
    /// target (`[walker] speed`); it scales every `c` target. Default `None` (off).
    pub speed: Option<SpeedParams>,
}

impl Default for AutoParams {
    fn default() -> Self {
        AutoParams {
            lookahead: 0.7,
            tau: 0.3,
            c_flat: 1.0,
            c_uphill5: 1.5,
            k_flat: 5.0,
            c_stairs: 2.0,
            k_stairs: 5.0,
            c_stairs_down: 1.5,
            k_stairs_down: 5.0,
            face_min: 0.05,
            b_high: 0.4,
            b_low: 1.0,
            side_min: 0.05,
            c_stairs_rise: 0.0,
            c_downhill5: 1.0,
            up_behind: 0.0,
            arm_scale: 1.0,
            b_scale: [1.0, 1.0],
            speed: None,
        }
    }
}

/// The controller's current targets (what the parameters move toward).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AutoState {
    /// Grade ahead (rise over run).
    pub grade: f64,
    /// Whether stairs are ahead.
    pub stairs: bool,
    /// Target `c`, `k` for the hips and `b` per hip.
    pub target: [f64; 4],
    /// Target `c` of the shoulders (the hips' `c` × `arm_scale`).
    pub arm_c: f64,
}

/// Targets for the ground ahead of a stance toe at `stance_toe`.
pub(crate) fn targets(terrain: &Terrain, stance_toe: Vec2, p: &AutoParams) -> AutoState {
    let x0 = stance_toe.x;
    let x1 = x0 + p.lookahead;
    let mut grade_sum = 0.0;
    let mut face = 0.0f64;
    let mut rise = 0.0f64;
    let mut side = [0.0; 2];
    for foot in 0..2 {
        let c = terrain.course(foot);
        grade_sum += (c.height(x1) - c.height(x0)) / p.lookahead;
        face = c.faces_in(x0 - 0.2, x1).map(|(_, lo, hi, _)| hi - lo).fold(face, f64::max);
        if p.up_behind > 0.0 {
            rise = c.faces_in(x0 - p.up_behind, x1).filter(|f| f.3).map(|(_, lo, hi, _)| hi - lo).fold(rise, f64::max);
        }
        side[foot] = c.height(0.5 * (x0 + x1));
    }
    let rising = rise >= p.face_min;
    let stairs = face >= p.face_min || rising;
    let grade = 0.5 * grade_sum;
    let up5 = libm::tan(5f64.to_radians());
    let (c, k) = if stairs && (grade > 0.0 || rising) {
        (p.c_stairs + p.c_stairs_rise * (face.max(rise) - 0.15), p.k_stairs)
    } else if stairs {
        (p.c_stairs_down, p.k_stairs_down)
    } else if grade > 0.0 {
        (p.c_flat + (p.c_uphill5 - p.c_flat) * (grade / up5).min(2.0), p.k_flat)
    } else {
        (p.c_flat + (p.c_downhill5 - p.c_flat) * (-grade / up5).min(2.0), p.k_flat)
    };
    let mut b = [p.b_low; 2];
    if (side[0] - side[1]).abs() >= p.side_min {
        let high = if side[0] > side[1] { 0 } else { 1 };
        b[high] = p.b_high;
    }
    let (lo, hi) = Param::C.range();
    let (b_lo, b_hi) = Param::Damping.range();
    let b = [0, 1].map(|h| (b[h] * p.b_scale[h]).clamp(b_lo, b_hi));
    let c = c.clamp(lo, hi);
    AutoState { grade, stairs, target: [c, k, b[0], b[1]], arm_c: (c * p.arm_scale).clamp(lo, hi) }
}

/// The parameters the controller sets: `c` of each PG (network order), `k` and `b` of each
/// hip (left, right).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Setting {
    /// `c` of each PG.
    pub c: [f64; 4],
    /// `k` of each hip, N·m/rad.
    pub hip_k: [f64; 2],
    /// `b` of each hip, N·m·s/rad.
    pub hip_b: [f64; 2],
}

/// Fraction of the way to the targets covered in one step of `dt` (1 = at once).
pub(crate) fn rate(p: &AutoParams, dt: f64) -> f64 {
    (dt / p.tau).min(1.0)
}

/// The setting a fraction `a` of the way from `now` toward the targets of `s`.
pub(crate) fn toward(s: &AutoState, now: &Setting, a: f64) -> Setting {
    let [c, k, b_l, b_r] = s.target;
    let mv = |from: f64, to: f64| from + a * (to - from);
    let to = [c, c, s.arm_c, s.arm_c];
    Setting { c: [0, 1, 2, 3].map(|pg| mv(now.c[pg], to[pg])), hip_k: now.hip_k.map(|v| mv(v, k)), hip_b: [mv(now.hip_b[0], b_l), mv(now.hip_b[1], b_r)] }
}
