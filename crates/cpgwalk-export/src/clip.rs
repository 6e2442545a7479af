//! An animation clip: the walker's root position and joint angles resampled at a fixed frame
//! rate from the simulation's trajectory rows (linear interpolation between the two rows
//! around each frame time; with a full-rate run those rows are one `dt` apart).

use cpgwalk::body::Angles;
use thiserror::Error;

/// The frame rates an animation can be written at, frames per second.
pub const FPS_CHOICES: [u32; 4] = [24, 30, 60, 120];

/// Why a clip could not be made.
#[derive(Debug, Error, PartialEq)]
pub enum ClipError {
    /// A frame rate other than [`FPS_CHOICES`].
    #[error("fps = {0}: must be 24, 30, 60 or 120")]
    Fps(u32),
    /// A frame interval that is not a positive finite number of seconds.
    #[error("frame interval {0} s: must be positive and finite")]
    Interval(f64),
    /// The run lacks a column the clip needs.
    #[error("the trajectory has no column `{0}`")]
    MissingColumn(&'static str),
    /// Fewer than two rows, or times that do not increase.
    #[error("the trajectory needs at least two rows with increasing times")]
    TooShort,
}

/// One frame: time, the hip (pelvis) position, the ground under it and every joint angle of
/// the 2D body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// Time since the start of the run, s.
    pub t: f64,
    /// Hip position in the sagittal plane (x forward, y up), m.
    pub hip: [f64; 2],
    /// Height of the ground under the hip (where the `Root` bone stands), m; 0 until
    /// [`Clip::set_ground`] is called.
    pub ground: f64,
    /// Joint angles, rad (conventions of `cpgwalk::body`).
    pub angles: Angles,
}

/// Frames at a fixed interval, the first at the run's first row.
#[derive(Clone, Debug, PartialEq)]
pub struct Clip {
    /// Time between frames, s.
    pub frame_time: f64,
    /// The frames.
    pub frames: Vec<Frame>,
}

/// The trunk lean's column, read when present (0 otherwise).
pub const TRUNK: &str = "trunk";

/// The trajectory columns a clip reads.
pub const COLUMNS: [&str; 13] = ["t", "hip_x", "hip_y", "hip_l", "hip_r", "knee_l", "knee_r", "shoulder_l", "shoulder_r", "elbow_l", "elbow_r", "ankle_l", "ankle_r"];

impl Clip {
    /// A walker trajectory (`columns` and row-major `data`, as in `WalkerRun`) resampled at
    /// `fps`, one of [`FPS_CHOICES`].
    pub fn at_fps(columns: &[String], data: &[f64], fps: u32) -> Result<Clip, ClipError> {
        if !FPS_CHOICES.contains(&fps) {
            return Err(ClipError::Fps(fps));
        }
        Clip::every(columns, data, 1.0 / fps as f64)
    }

    /// A walker trajectory resampled every `frame_time` seconds from `t0` for `frames` frames
    /// (`span = Some((t0, frames))`), or from its first row to its last (`None`, that is
    /// [`Clip::every`]). Frames outside the rows take the nearest row.
    pub fn span(columns: &[String], data: &[f64], span: Option<(f64, usize)>, frame_time: f64) -> Result<Clip, ClipError> {
        let Some((t0, n)) = span else { return Clip::every(columns, data, frame_time) };
        if !(frame_time.is_finite() && frame_time > 0.0) {
            return Err(ClipError::Interval(frame_time));
        }
        let w = columns.len().max(1);
        let mut cols: Vec<Vec<f64>> = Vec::with_capacity(COLUMNS.len());
        for name in COLUMNS {
            let c = columns.iter().position(|c| c == name).ok_or(ClipError::MissingColumn(name))?;
            cols.push(data.chunks_exact(w).map(|row| row[c]).collect());
        }
        // The trunk lean: 0 (upright) in a trajectory written before it was a column.
        let trunk = columns.iter().position(|c| c == TRUNK);
        cols.push(data.chunks_exact(w).map(|row| trunk.map_or(0.0, |c| row[c])).collect());
        let t = &cols[0];
        if t.len() < 2 || t.windows(2).any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater)) {
            return Err(ClipError::TooShort);
        }
        let frames = (0..n)
            .map(|i| {
                let ti = t0 + i as f64 * frame_time;
                // The row at or before ti, and the weight of the one after it.
                let j = t.partition_point(|&x| x <= ti).clamp(1, t.len() - 1) - 1;
                let u = ((ti - t[j]) / (t[j + 1] - t[j])).clamp(0.0, 1.0);
                let v = |c: usize| cols[c][j] + (cols[c][j + 1] - cols[c][j]) * u;
                Frame { t: ti, hip: [v(1), v(2)], ground: 0.0, angles: Angles { hip: [v(3), v(4)], knee: [v(5), v(6)], shoulder: [v(7), v(8)], elbow: [v(9), v(10)], ankle: [v(11), v(12)], trunk: v(13) } }
            })
            .collect();
        Ok(Clip { frame_time, frames })
    }

    /// Sets every frame's [`Frame::ground`] to `height(hip x)`.
    pub fn set_ground(&mut self, height: impl Fn(f64) -> f64) {
        for f in &mut self.frames {
            f.ground = height(f.hip[0]);
        }
    }

    /// Duration from the first to the last frame, s.
    pub fn duration(&self) -> f64 {
        self.frames.len().saturating_sub(1) as f64 * self.frame_time
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cpgwalk::walker_run::columns;

    /// Rows whose every column is a linear function of time: interpolation must be exact.
    fn linear_rows(rows: usize, dt: f64) -> (Vec<String>, Vec<f64>) {
        let columns = columns();
        let mut data = Vec::new();
        for i in 0..rows {
            let t = i as f64 * dt;
            data.extend((0..columns.len()).map(|c| if c == 0 { t } else { 0.01 * c as f64 + t * (c as f64 - 20.0) * 0.1 }));
        }
        (columns, data)
    }

    #[test]
    fn resamples_linear_motion_exactly() {
        let (cols, data) = linear_rows(1001, 0.001);
        let clip = Clip::at_fps(&cols, &data, 30).unwrap();
        assert_eq!(clip.frames.len(), 31); // 0 .. 1 s inclusive
        let hip_x = cols.iter().position(|c| c == "hip_x").unwrap() as f64;
        for f in &clip.frames {
            let want = 0.01 * hip_x + f.t * (hip_x - 20.0) * 0.1;
            assert!((f.hip[0] - want).abs() < 1e-12, "{} {} {}", f.t, f.hip[0], want);
        }
        assert!((clip.duration() - 1.0).abs() < 1e-12);
        assert_eq!(Clip::at_fps(&cols, &data, 25), Err(ClipError::Fps(25)));
        assert_eq!(Clip::every(&cols, &data, 0.0), Err(ClipError::Interval(0.0)));
        let (c1, d1) = linear_rows(1, 0.001);
        assert_eq!(Clip::at_fps(&c1, &d1, 30), Err(ClipError::TooShort));
        assert_eq!(Clip::at_fps(&cols[1..], &data, 30), Err(ClipError::MissingColumn("t")));
    }
}
