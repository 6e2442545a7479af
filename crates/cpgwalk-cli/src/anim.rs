//! The animation outputs of `cpgwalk run` for walker scenarios: `--bvh`, `--glb`,
//! `--contacts` (with `--loop`, `--in-place`, `--fps`, `--scale`) and `--gif`.
//!
//! They are resampled from the simulation itself, not from the sampled trajectory: the rows
//! of the two steps around each frame time, linearly interpolated.

use crate::progress::Progress;
use crate::run::{put, write_failure};
use crate::Failure;
use cpgwalk_export::FileSet;
use cpgwalk::walker::WalkerModel;
use cpgwalk_export::anim::{clip_every, walk, AnimError, ClipOptions, Format};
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
    /// Where to write the foot contacts (JSON) of the BVH/glTF clip.
    pub contacts: Option<PathBuf>,
    /// BVH/glTF/contacts: one steady gait cycle that loops, instead of the whole run.
    pub looped: bool,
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
        self.bvh.is_some() || self.glb.is_some() || self.gif.is_some() || self.contacts.is_some()
    }

    /// Checks the values (before anything runs): bad input is exit code 2.
    pub fn validate(&self) -> Result<(), Failure> {
        if !FPS_CHOICES.contains(&self.fps) {
            return Err(Failure::input(format!("--fps = {}: must be 24, 30, 60 or 120", self.fps)));
        }
        if self.looped && self.bvh.is_none() && self.glb.is_none() && self.contacts.is_none() {
            return Err(Failure::input("--loop: applies to --bvh, --glb and --contacts; none was given"));
        }
        if !(self.scale.is_finite() && self.scale >= 0.001 && self.scale <= 1000.0) {
            return Err(Failure::input(format!("--scale = {}: must be from 0.001 to 1000 (1 = metres, 100 = centimetres)", self.scale)));
        }
        Ok(())
    }

    /// The option names given, for the error about a network scenario.
    pub fn names(&self) -> String {
        let mut v = Vec::new();
        for (flag, set) in [("--bvh", self.bvh.is_some()), ("--glb", self.glb.is_some()), ("--gif", self.gif.is_some()), ("--contacts", self.contacts.is_some())] {
            if set {
                v.push(flag);
            }
        }
        v.join(", ")
    }
}

/// Writes the requested animation files of walker `m` (already run once without a fault) into
/// `set`, each streamed into its file; returns for a loop a line about its cycle. A walk
/// without a closing cycle is bad input (exit code 2).
pub fn files(m: &WalkerModel, opt: &AnimOptions, progress: &Progress, set: &mut FileSet) -> Result<Option<String>, Failure> {
    let internal = |e: &dyn std::fmt::Display| Failure::internal(e.to_string());
    let mut note = None;
    let options = SkeletonOptions { scale: opt.scale, in_place: opt.in_place };
    if opt.bvh.is_some() || opt.glb.is_some() || opt.contacts.is_some() {
        let names: Vec<&str> = [(opt.bvh.is_some(), "BVH"), (opt.glb.is_some(), "glTF"), (opt.contacts.is_some(), "contacts")].into_iter().filter_map(|(on, n)| on.then_some(n)).collect();
        progress.phase(&names.join(" and "), None, "");
        let w = walk(m, ClipOptions { fps: opt.fps, looped: opt.looped }).map_err(|e| match e {
            AnimError::Cycle(_) => Failure::input(e.to_string()),
            _ => internal(&e),
        })?;
        for (path, format) in [(&opt.bvh, Format::Bvh), (&opt.glb, Format::Glb)] {
            if let Some(p) = path {
                set.write(p, |f| w.write_file(m, format, options, f)).map_err(write_failure)?;
            }
        }
        if let Some(p) = &opt.contacts {
            put(set, p.clone(), cpgwalk_export::json::pretty(&w.contacts_json()).as_bytes())?;
        }
        note = w.cycle.map(|c| loop_note(&c, &w.clip));
    }
    if let Some(p) = &opt.gif {
        progress.phase("GIF frames", None, "");
        let delay = cpgwalk_export::gif::delay_cs(opt.fps);
        let clip = clip_every(m, delay as f64 / 100.0).map_err(|e| internal(&e))?;
        progress.phase("GIF encoding", Some(clip.frames.len() as u64), "frames");
        set.write(p, |f| cpgwalk_export::gif::write_gif(m, &clip, delay, &Default::default(), |done, _| progress.update(done), f)).map_err(write_failure)?;
    }
    Ok(note)
}

/// The summary's line about a loop's cycle.
fn loop_note(c: &cpgwalk_export::cycle::Cycle, clip: &Clip) -> String {
    format!(
        "  loop: {:.3} s to {:.3} s ({:.3} s, {} frames at {:.3} fps), root displacement {:.4} m forward, {:.4} m up; first and last frame {:.3}° and {:.2} mm apart\n",
        c.start,
        c.end,
        c.end - c.start,
        clip.frames.len(),
        1.0 / clip.frame_time,
        c.root_displacement[0],
        c.root_displacement[1],
        c.closure.angle_deg,
        c.closure.position_m * 1000.0
    )
}
