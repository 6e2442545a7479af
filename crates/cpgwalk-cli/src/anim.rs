//! The animation outputs of `cpgwalk run` for walker scenarios: `--bvh`, `--glb`, `--gif`.
//!
//! They are resampled from the simulation itself, not from the sampled trajectory: the rows
//! of the two steps around each frame time, linearly interpolated.

use crate::Failure;
use cpgwalk::walker::{step, WalkerModel, WalkerState};
use cpgwalk::walker_run;
use cpgwalk_export::clip::{Clip, FPS_CHOICES};
use cpgwalk_export::skeleton::{Skeleton, SkeletonOptions};
use std::path::PathBuf;

/// The animation options of `cpgwalk run`.
#[derive(Clone, Debug, Default)]
pub struct AnimOptions {
    /// Where to write the BVH file.
    pub bvh: Option<PathBuf>,
    /// Where to write the binary glTF file.
    pub glb: Option<PathBuf>,
    /// Where to write the animated GIF.
    pub gif: Option<PathBuf>,
    /// Frames per second of the BVH and glTF animation (24, 30, 60 or 120).
    pub fps: u32,
    /// Remove the root's forward travel.
    pub in_place: bool,
    /// Length unit factor (1 = metres, 100 = centimetres).
    pub scale: f64,
}

impl AnimOptions {
    /// Whether any animation output was asked for.
    pub fn any(&self) -> bool {
        self.bvh.is_some() || self.glb.is_some() || self.gif.is_some()
    }

    /// Checks the values (before anything runs): bad input is exit code 2.
    pub fn validate(&self) -> Result<(), Failure> {
        if !FPS_CHOICES.contains(&self.fps) {
            return Err(Failure::input(format!("--fps = {}: must be 24, 30, 60 or 120", self.fps)));
        }
        if !(self.scale.is_finite() && self.scale >= 0.001 && self.scale <= 1000.0) {
            return Err(Failure::input(format!("--scale = {}: must be from 0.001 to 1000 (1 = metres, 100 = centimetres)", self.scale)));
        }
        Ok(())
    }

    /// The option names given, for the error about a network scenario.
    pub fn names(&self) -> String {
        let mut v = Vec::new();
        for (flag, set) in [("--bvh", self.bvh.is_some()), ("--glb", self.glb.is_some()), ("--gif", self.gif.is_some())] {
            if set {
                v.push(flag);
            }
        }
        v.join(", ")
    }
}

/// Trajectory rows (as in `WalkerRun`) at just the simulation steps around every frame time
/// `i·frame_time`: the step at or before it and the one after, so that [`Clip::every`]
/// interpolates across one `dt`. The walker is run again for this — it is deterministic, and
/// a run is milliseconds per simulated second — which keeps memory proportional to the frames
/// instead of to every step.
pub fn rows_around_frames(m: &WalkerModel, frame_time: f64) -> (Vec<String>, Vec<f64>) {
    let (dt, n) = (m.net.dt, m.net.n_steps);
    let mut wanted: Vec<u64> = Vec::new();
    let mut i = 0u64;
    loop {
        let k = (i as f64 * frame_time / dt + 1e-9).floor() as u64;
        if k > n {
            break;
        }
        wanted.extend([k, (k + 1).min(n)]);
        i += 1;
    }
    wanted.sort_unstable();
    wanted.dedup();
    let columns = walker_run::columns();
    let mut data = Vec::with_capacity(wanted.len() * columns.len());
    let mut s = WalkerState::new(m);
    let mut next = wanted.iter().peekable();
    for k in 0..=n {
        if k > 0 {
            step(m, &mut s);
        }
        if next.peek() == Some(&&k) {
            walker_run::push_row(m, &s, &mut data);
            next.next();
        }
    }
    (columns, data)
}

/// The requested animation files of walker `m` (already run once without a fault).
pub fn files(m: &WalkerModel, opt: &AnimOptions) -> Result<Vec<(PathBuf, Vec<u8>)>, Failure> {
    let internal = |e: &dyn std::fmt::Display| Failure::internal(e.to_string());
    let mut files = Vec::new();
    if opt.bvh.is_some() || opt.glb.is_some() {
        let (columns, data) = rows_around_frames(m, 1.0 / opt.fps as f64);
        let clip = Clip::at_fps(&columns, &data, opt.fps).map_err(|e| internal(&e))?;
        let sk = Skeleton::new(&m.body, SkeletonOptions { scale: opt.scale, in_place: opt.in_place });
        if let Some(p) = &opt.bvh {
            files.push((p.clone(), cpgwalk_export::bvh::bvh(&sk, &clip).into_bytes()));
        }
        if let Some(p) = &opt.glb {
            let name = if m.net.name.is_empty() { "cpgwalk walk" } else { &m.net.name };
            files.push((p.clone(), cpgwalk_export::gltf::glb(&sk, &clip, name)));
        }
    }
    if let Some(p) = &opt.gif {
        let delay = cpgwalk_export::gif::delay_cs(opt.fps);
        let (columns, data) = rows_around_frames(m, delay as f64 / 100.0);
        let clip = Clip::every(&columns, &data, delay as f64 / 100.0).map_err(|e| internal(&e))?;
        let bytes = cpgwalk_export::gif::gif(m, &clip, delay, &Default::default()).map_err(|e| internal(&e))?;
        files.push((p.clone(), bytes));
    }
    Ok(files)
}
