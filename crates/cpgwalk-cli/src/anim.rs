//! The animation outputs of `cpgwalk run` for walker scenarios: `--bvh`, `--glb`, `--gif`.
//!
//! They are resampled from a full-rate run (one row per `dt`); the trajectory and the strobe
//! picture are made from the same run thinned to the scenario's `sample_rate`, which gives
//! exactly the rows of an ordinary run.

use crate::Failure;
use cpgwalk::walker::WalkerModel;
use cpgwalk::walker_run::WalkerRun;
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

/// `m` sampling every step.
pub fn full_rate(m: &WalkerModel) -> WalkerModel {
    let mut full = m.clone();
    full.net.sample_every = 1;
    full
}

/// The ordinary run's rows: every `every`-th row of a full-rate run.
pub fn thin(full: &WalkerRun, every: u64) -> WalkerRun {
    let w = full.columns.len();
    let data = full.data.chunks_exact(w).step_by(every.max(1) as usize).flatten().copied().collect();
    WalkerRun { columns: full.columns.clone(), data, steps: full.steps.clone(), metrics: full.metrics.clone() }
}

/// The requested animation files, from a full-rate run of `m`.
pub fn files(m: &WalkerModel, full: &WalkerRun, opt: &AnimOptions) -> Result<Vec<(PathBuf, Vec<u8>)>, Failure> {
    let internal = |e: &dyn std::fmt::Display| Failure::internal(e.to_string());
    let mut files = Vec::new();
    if opt.bvh.is_some() || opt.glb.is_some() {
        let clip = Clip::at_fps(&full.columns, &full.data, opt.fps).map_err(|e| internal(&e))?;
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
        let clip = Clip::every(&full.columns, &full.data, delay as f64 / 100.0).map_err(|e| internal(&e))?;
        let bytes = cpgwalk_export::gif::gif(m, &clip, delay, &Default::default()).map_err(|e| internal(&e))?;
        files.push((p.clone(), bytes));
    }
    Ok(files)
}
