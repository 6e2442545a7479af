//! Gait rules of the walker (docs/model.md §5): hip offset, knee rule, elbows, stance/swing.

/// Parameters of the gait rules.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaitParams {
    /// Knee rule gain `k_f`, s: knee flexion target `k_f·(ω_hip + a_f)`. Default 0.35 s.
    pub k_f: f64,
    /// Knee rule bias `a_f`, rad/s. Default 0.3.
    pub a_f: f64,
    /// Smallest knee flexion the knee rule asks for, rad (a crouch; see `docs/styles.md`).
    /// Default 0.
    pub knee_min: f64,
    /// Hip offset as a fraction of the recent maximum of the hip PG's θ_out (the paper's
    /// 25 %). Default 0.25.
    pub hip_offset: f64,
    /// Length of the sliding window over which that maximum is taken, s. Default 1.5.
    pub offset_window: f64,
    /// Shortest swing before a touchdown counts, s. Default 0.15.
    pub min_swing: f64,
    /// How far ahead of the stance toe a touchdown must be, m. Default 0.05.
    pub touchdown_ahead: f64,
    /// Knee PD stiffness, 1/s². Default 900 (natural frequency 30 rad/s).
    pub knee_kp: f64,
    /// Knee PD damping, 1/s. Default 60 (critically damped).
    pub knee_kd: f64,
    /// Elbow flexion per radian of shoulder angle. Default 0.8.
    pub elbow_gain: f64,
    /// Elbow flexion at a vertical upper arm, rad. Default 0.25.
    pub elbow_base: f64,
    /// Clearance the swing toe keeps when the knee reflex lifts it, m. Default 0.005.
    pub clearance: f64,
    /// Free run of the PG network before t = 0, s, so the walk starts on the limit cycle.
    /// Default 3.0.
    pub preroll: f64,
    /// Stance knee flexion per metre of gap between the swing toe and lower ground ahead
    /// (stepping down), rad/m. Default 6.
    pub step_down_gain: f64,
    /// Stairs up: how far the hip may move ahead of the stance toe before the swing foot has
    /// landed on the next tread, m. Default 0.2 (without it risers of 0.18 m on runs of 0.30 m
    /// or less were not climbed: the hip was too low when the swing foot got there).
    pub stair_lean: f64,
    /// Bounce, 0–1: the fraction of the stiff stance leg's hip rise (above its height at the
    /// ends of the stance) that is kept; below 1 the stance knee flexes around mid-stance to
    /// flatten the hip's path (`bounce.rs`, `docs/styles.md`). Default 1 (the knee rule alone).
    pub bounce: f64,
    /// Trunk lean, rad: the torso's angle from the upward vertical, + = forward (posture only:
    /// the neck, head and arms follow it; `docs/styles.md`). Default 0 (upright).
    pub trunk_lean: f64,
}

impl Default for GaitParams {
    fn default() -> Self {
        GaitParams {
            k_f: 0.35,
            a_f: 0.3,
            knee_min: 0.0,
            hip_offset: 0.25,
            offset_window: 1.5,
            min_swing: 0.15,
            touchdown_ahead: 0.05,
            knee_kp: 900.0,
            knee_kd: 60.0,
            elbow_gain: 0.8,
            elbow_base: 0.25,
            clearance: 0.005,
            preroll: 3.0,
            step_down_gain: 6.0,
            stair_lean: 0.2,
            bounce: 1.0,
            trunk_lean: 0.0,
        }
    }
}

/// Sliding maximum over a fixed time window, in buckets: O(1) per sample, no allocation
/// after construction. The window covers the last `buckets` completed buckets plus the
/// current one.
#[derive(Clone, Debug, PartialEq)]
pub struct WindowMax {
    buckets: Vec<f64>,
    per_bucket: u32,
    filled: u32,
    head: usize,
    current: f64,
    cached: f64,
}

impl WindowMax {
    /// A window of `window` seconds sampled every `dt`, in 30 buckets.
    pub fn new(window: f64, dt: f64) -> WindowMax {
        let n = 30usize;
        let per = ((window / dt) / n as f64).round().max(1.0) as u32;
        WindowMax { buckets: vec![f64::NEG_INFINITY; n], per_bucket: per, filled: 0, head: 0, current: f64::NEG_INFINITY, cached: f64::NEG_INFINITY }
    }

    /// Adds a sample.
    pub fn push(&mut self, v: f64) {
        self.current = self.current.max(v);
        self.filled += 1;
        if self.filled == self.per_bucket {
            self.buckets[self.head] = self.current;
            self.head = (self.head + 1) % self.buckets.len();
            self.current = f64::NEG_INFINITY;
            self.filled = 0;
            self.cached = self.buckets.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        }
    }

    /// The maximum over the window (−∞ before the first sample).
    pub fn max(&self) -> f64 {
        self.cached.max(self.current)
    }

    /// Forgets every sample.
    pub fn clear(&mut self) {
        self.buckets.iter_mut().for_each(|b| *b = f64::NEG_INFINITY);
        self.filled = 0;
        self.head = 0;
        self.current = f64::NEG_INFINITY;
        self.cached = f64::NEG_INFINITY;
    }
}

impl GaitParams {
    /// A gait rule by its scenario key (`k_f`, `a_f`, … as in `[walker.gait]`).
    pub fn get(&self, key: &str) -> Option<f64> {
        Some(match key {
            "k_f" => self.k_f,
            "a_f" => self.a_f,
            "hip_offset" => self.hip_offset,
            "offset_window" => self.offset_window,
            "min_swing" => self.min_swing,
            "touchdown_ahead" => self.touchdown_ahead,
            "knee_kp" => self.knee_kp,
            "knee_kd" => self.knee_kd,
            "elbow_gain" => self.elbow_gain,
            "elbow_base" => self.elbow_base,
            "clearance" => self.clearance,
            "preroll" => self.preroll,
            "step_down_gain" => self.step_down_gain,
            "stair_lean" => self.stair_lean,
            "bounce" => self.bounce,
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_forgets_old_peaks() {
        let mut w = WindowMax::new(1.5, 0.001);
        for i in 0..1000 {
            w.push(if i == 10 { 5.0 } else { 1.0 });
        }
        assert_eq!(w.max(), 5.0);
        for _ in 0..1600 {
            w.push(0.5);
        }
        assert_eq!(w.max(), 0.5, "a peak older than the window is gone");
    }
}
