//! The animation outputs of `cpgwalk run` for walker scenarios: `--bvh`, `--glb`, `--gif`.
//!
//! They are resampled from the simulation itself, not from the sampled trajectory: the rows
//! of the two steps around each frame time, linearly interpolated.

use crate::progress::Progress;
use crate::Failure;
use cpgwalk::walker::WalkerModel;
use cpgwalk_export::anim::{animations, clip_rows, Format};
use cpgwalk_export::clip::{Clip, FPS_CHOICES};
use cpgwalk_export::skeleton::SkeletonOptions;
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

/// The requested animation files of walker `m` (already run once without a fault).
pub fn files(m: &WalkerModel, opt: &AnimOptions, progress: &Progress) -> Result<Vec<(PathBuf, Vec<u8>)>, Failure> {
    let internal = |e: &dyn std::fmt::Display| Failure::internal(e.to_string());
    let mut files = Vec::new();
    let options = SkeletonOptions { scale: opt.scale, in_place: opt.in_place };
    let wanted: Vec<(&PathBuf, Format)> = [(&opt.bvh, Format::Bvh), (&opt.glb, Format::Glb)].into_iter().filter_map(|(p, f)| p.as_ref().map(|p| (p, f))).collect();
    if !wanted.is_empty() {
        progress.phase(if wanted.len() == 2 { "BVH and glTF" } else if wanted[0].1 == Format::Bvh { "BVH" } else { "glTF" }, None, "");
        let formats: Vec<Format> = wanted.iter().map(|w| w.1).collect();
        let bytes = animations(m, &formats, opt.fps, options).map_err(|e| internal(&e))?;
        files.extend(wanted.iter().map(|w| w.0.clone()).zip(bytes));
    }
    if let Some(p) = &opt.gif {
        progress.phase("GIF frames", None, "");
        let delay = cpgwalk_export::gif::delay_cs(opt.fps);
        let (columns, data) = clip_rows(m, delay as f64 / 100.0).map_err(|e| internal(&e))?;
        let clip = Clip::every(&columns, &data, delay as f64 / 100.0).map_err(|e| internal(&e))?;
        drop(data);
        progress.phase("GIF encoding", Some(clip.frames.len() as u64), "frames");
        let bytes = cpgwalk_export::gif::gif_with_progress(m, &clip, delay, &Default::default(), |done, _| progress.update(done)).map_err(|e| internal(&e))?;
        files.push((p.clone(), bytes));
    }
    Ok(files)
}
