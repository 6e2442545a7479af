//! A whole-run clip made from trajectory rows handed over one at a time: each frame is
//! interpolated as soon as the row after its time arrives, so the rows are never kept (an
//! hour's rows around 120 fps frames, all 80 columns, were 550 MB). [`Clip::every`] of rows
//! already in memory goes through it too: one path, the same frames.

use crate::clip::{Clip, ClipError, Frame, COLUMNS, TRUNK};
use cpgwalk::body::Angles;

/// How many values a frame reads from a row: [`COLUMNS`], then the trunk lean.
const N: usize = COLUMNS.len() + 1;

/// Frames every `frame_time` seconds from the first row's time to the last row's; a frame
/// between two rows is their linear interpolation.
pub struct Resampler {
    /// Where each value is in a row; `None` for a trunk lean the rows lack (0, upright: a
    /// trajectory written before it was a column).
    at: [Option<usize>; N],
    frame_time: f64,
    /// The first row's time, s.
    first: f64,
    /// The last two rows' values (the newest second).
    rows: [[f64; N]; 2],
    seen: usize,
    /// A row whose time did not increase.
    disordered: bool,
    frames: Vec<Frame>,
}

impl Resampler {
    /// A resampler of rows whose columns are `columns`.
    pub fn new(columns: &[String], frame_time: f64) -> Result<Self, ClipError> {
        if !(frame_time.is_finite() && frame_time > 0.0) {
            return Err(ClipError::Interval(frame_time));
        }
        let mut at = [None; N];
        for (k, name) in COLUMNS.iter().enumerate() {
            at[k] = Some(columns.iter().position(|c| c == name).ok_or(ClipError::MissingColumn(name))?);
        }
        at[N - 1] = columns.iter().position(|c| c == TRUNK);
        Ok(Resampler { at, frame_time, first: 0.0, rows: [[0.0; N]; 2], seen: 0, disordered: false, frames: Vec::new() })
    }

    /// Takes the next row (times must increase) and makes the frames before its time.
    pub fn push(&mut self, row: &[f64]) {
        let v: [f64; N] = std::array::from_fn(|k| self.at[k].map_or(0.0, |c| row.get(c).copied().unwrap_or(f64::NAN)));
        self.disordered |= self.seen > 0 && v[0].partial_cmp(&self.rows[1][0]) != Some(std::cmp::Ordering::Greater);
        if self.seen == 0 {
            self.first = v[0];
        }
        self.rows = [self.rows[1], v];
        self.seen += 1;
        if self.seen < 2 || self.disordered {
            return;
        }
        // Frames before this row's time (and not before the previous row's) lie between the two.
        loop {
            let ti = self.time(self.frames.len());
            if ti >= v[0] {
                break;
            }
            self.frames.push(self.frame(ti));
        }
    }

    /// The clip: the frames made so far, and those up to the last row's time (between the last
    /// two rows, the weight of the last at most 1).
    pub fn finish(mut self) -> Result<Clip, ClipError> {
        if self.seen < 2 || self.disordered {
            return Err(ClipError::TooShort);
        }
        let n = ((self.rows[1][0] - self.first) / self.frame_time + 1e-9).floor() as usize + 1;
        self.frames.truncate(n);
        while self.frames.len() < n {
            let f = self.frame(self.time(self.frames.len()));
            self.frames.push(f);
        }
        Ok(Clip { frame_time: self.frame_time, frames: self.frames })
    }

    /// The time of frame `i`, s.
    fn time(&self, i: usize) -> f64 {
        self.first + i as f64 * self.frame_time
    }

    /// The frame at `ti` between the last two rows (weight of the newer clamped to 0..1).
    fn frame(&self, ti: f64) -> Frame {
        let [a, b] = &self.rows;
        let u = ((ti - a[0]) / (b[0] - a[0])).clamp(0.0, 1.0);
        let v = |c: usize| a[c] + (b[c] - a[c]) * u;
        Frame { t: ti, hip: [v(1), v(2)], ground: 0.0, angles: Angles { hip: [v(3), v(4)], knee: [v(5), v(6)], shoulder: [v(7), v(8)], elbow: [v(9), v(10)], ankle: [v(11), v(12)], trunk: v(13) } }
    }
}

impl Clip {
    /// A walker trajectory (`columns` and row-major `data`) resampled every `frame_time`
    /// seconds, from its first row to its last.
    pub fn every(columns: &[String], data: &[f64], frame_time: f64) -> Result<Clip, ClipError> {
        let mut r = Resampler::new(columns, frame_time)?;
        for row in data.chunks_exact(columns.len().max(1)) {
            r.push(row);
        }
        r.finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cpgwalk::walker_run::columns;

    /// Rows at irregular, increasing times (gaps from a tenth of the frame time to several
    /// frame times, so some frames share a pair of rows and some pairs hold no frame).
    fn rows(seed: u64, n: usize, frame_time: f64) -> (Vec<String>, Vec<f64>) {
        let columns = columns();
        let mut s = seed;
        let mut next = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut t, mut data) = (next() * 3.0, Vec::new());
        for _ in 0..n {
            t += frame_time * (0.1 + 4.0 * next() * next());
            data.extend((0..columns.len()).map(|c| if c == 0 { t } else { (c as f64 * t).sin() + next() }));
        }
        (columns, data)
    }

    /// The rows handed over one at a time give the frames that the search over all rows
    /// ([`Clip::span`] from the first row, for as many frames) gives, bit for bit.
    #[test]
    fn streamed_frames_equal_the_search_over_all_rows() {
        for (seed, ft) in [(1, 1.0 / 30.0), (2, 0.02), (3, 1.0 / 120.0), (4, 0.5), (5, 1e-3)] {
            let (cols, data) = rows(seed, 300, ft);
            let every = Clip::every(&cols, &data, ft).unwrap();
            let t0 = data[0];
            let searched = Clip::span(&cols, &data, Some((t0, every.frames.len())), ft).unwrap();
            assert_eq!(every, searched, "seed {seed}");
            let last = data[data.len() - cols.len()];
            assert!(every.frames.last().unwrap().t <= last + 1e-9 * ft && every.frames.len() > 1);
        }
    }

    #[test]
    fn too_few_or_disordered_rows_and_bad_intervals_are_errors() {
        let (cols, mut data) = rows(7, 5, 0.02);
        assert_eq!(Clip::every(&cols, &data[..cols.len()], 0.02), Err(ClipError::TooShort));
        data[2 * cols.len()] = data[0];
        assert_eq!(Clip::every(&cols, &data, 0.02), Err(ClipError::TooShort));
        assert!(matches!(Resampler::new(&cols, f64::NAN), Err(ClipError::Interval(_))));
        assert_eq!(Resampler::new(&cols[1..], 0.02).err(), Some(ClipError::MissingColumn("t")));
    }
}
