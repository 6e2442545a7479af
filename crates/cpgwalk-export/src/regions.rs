//! Several regions of one seekable output filled at the same time, each front to back: the
//! glb's animation stores each channel's keyframes contiguously (all times, then all root
//! translations, …), while a clip is made frame by frame. Each region has a small buffer that
//! is written to its place in the file when full, so nothing the size of the file is held.

use std::io::{self, Seek, SeekFrom, Write};

/// Bytes buffered per region before they are written.
const CHUNK: usize = 1 << 16;

/// Regions starting at fixed byte offsets of the output.
pub struct Regions {
    /// Where the next byte of each region goes.
    at: Vec<u64>,
    buf: Vec<Vec<u8>>,
}

impl Regions {
    /// Regions that start at `starts` (byte offsets in the output).
    pub fn new(starts: &[u64]) -> Self {
        Regions { at: starts.to_vec(), buf: starts.iter().map(|_| Vec::with_capacity(CHUNK)).collect() }
    }

    /// Appends `v` (little-endian) to region `k`.
    pub fn push_f32(&mut self, k: usize, v: &[f32], out: &mut (impl Write + Seek)) -> io::Result<()> {
        for x in v {
            self.buf[k].extend_from_slice(&x.to_le_bytes());
        }
        if self.buf[k].len() >= CHUNK {
            self.flush(k, out)?;
        }
        Ok(())
    }

    fn flush(&mut self, k: usize, out: &mut (impl Write + Seek)) -> io::Result<()> {
        if !self.buf[k].is_empty() {
            out.seek(SeekFrom::Start(self.at[k]))?;
            out.write_all(&self.buf[k])?;
            self.at[k] += self.buf[k].len() as u64;
            self.buf[k].clear();
        }
        Ok(())
    }

    /// Writes what is still buffered and leaves the output positioned at `end`.
    pub fn finish(mut self, end: u64, out: &mut (impl Write + Seek)) -> io::Result<()> {
        for k in 0..self.at.len() {
            self.flush(k, out)?;
        }
        out.seek(SeekFrom::Start(end))?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two regions filled alternately, across several chunks, hold what each was given in order.
    #[test]
    fn interleaved_pushes_land_in_their_regions() {
        let n = 3 * CHUNK / 4 + 7;
        let mut out = io::Cursor::new(Vec::new());
        let mut r = Regions::new(&[0, 4 * n as u64]);
        for i in 0..n {
            r.push_f32(0, &[i as f32], &mut out).unwrap();
            r.push_f32(1, &[-(i as f32)], &mut out).unwrap();
        }
        r.finish(8 * n as u64, &mut out).unwrap();
        let v = out.into_inner();
        assert_eq!(v.len(), 8 * n);
        let at = |k: usize| f32::from_le_bytes(v[4 * k..4 * k + 4].try_into().unwrap());
        assert!((0..n).all(|i| at(i) == i as f32 && at(n + i) == -(i as f32)));
    }
}
