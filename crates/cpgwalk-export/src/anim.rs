//! A walker's animation file (BVH or binary glTF) at a frame rate: the one pipeline behind
//! `cpgwalk run --bvh/--glb/--contacts` and the viewer's downloads, so both write the same
//! bytes.
//!
//! The frames are resampled from the simulation itself (the rows of the two steps around each
//! frame time, see [`cpgwalk::walker_run::rows_around_times`]), not from the sampled
//! trajectory. A looping clip ([`ClipOptions::looped`]) is one steady gait cycle
//! ([`crate::cycle`]): its frame time is the cycle's period divided by a whole number of
//! frames (the nearest to the frame rate), so that its last frame falls on the cycle's end,
//! and its `Root` starts at Z = 0.

use crate::clip::{Clip, ClipError, FPS_CHOICES};
use crate::resample::Resampler;
use crate::contacts::{self, Contacts};
use crate::cycle::{Cycle, CycleError};
use crate::foot_shape::FootShape;
use crate::skeleton::{Skeleton, SkeletonOptions};
use cpgwalk::walker::WalkerModel;
use cpgwalk::walker_run::{rows_around_times, run_walker};
use cpgwalk::RunError;
use serde_json::{json, Value};
use thiserror::Error;

/// Animation file formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Biovision hierarchy text.
    Bvh,
    /// Binary glTF 2.0.
    Glb,
}

/// Why an animation could not be made.
#[derive(Debug, Error, PartialEq)]
pub enum AnimError {
    /// The walk became non-finite.
    #[error("{0}: there is no animation to export")]
    Run(#[from] RunError),
    /// The frame rate or the rows were unusable.
    #[error(transparent)]
    Clip(#[from] ClipError),
    /// A loop was asked for and the walk has none.
    #[error(transparent)]
    Cycle(#[from] CycleError),
}

/// Which part of the walk becomes the clip, and how often it is sampled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClipOptions {
    /// Frames per second: 24, 30, 60 or 120. Default 30.
    pub fps: u32,
    /// One steady gait cycle whose first and last frames are the same pose (`--loop`) instead
    /// of the whole run. Default false.
    pub looped: bool,
}

impl Default for ClipOptions {
    fn default() -> Self {
        ClipOptions { fps: 30, looped: false }
    }
}

/// The clip of a walk with its foot contacts, ready to be written in any format.
#[derive(Clone, Debug, PartialEq)]
pub struct Walk {
    /// The frames.
    pub clip: Clip,
    /// The feet's contact intervals and the gait phase of each frame.
    pub contacts: Contacts,
    /// For a looping clip, the gait cycle it is.
    pub cycle: Option<Cycle>,
    /// The feet's shape, measured from the first row; `None` with point feet.
    pub foot: Option<FootShape>,
}

/// The clip of walker `m` that `options` ask for.
pub fn walk(m: &WalkerModel, options: ClipOptions) -> Result<Walk, AnimError> {
    if !FPS_CHOICES.contains(&options.fps) {
        return Err(ClipError::Fps(options.fps).into());
    }
    let ground = |x: f64| ground_under(m, x);
    // The touchdowns, and the rows at the start and at each of them.
    let steps = run_walker(m, |_, _| {})?.steps;
    let times: Vec<f64> = std::iter::once(0.0).chain(steps.iter().map(|s| s.t)).collect();
    let (columns, rows) = rows_around_times(m, &times)?;
    let foot = FootShape::of_row(&cpgwalk::Layout::walker(), rows.get(..columns.len()).unwrap_or(&[]));
    let frame_at = |t: f64| -> Result<crate::clip::Frame, ClipError> {
        let mut c = Clip::span(&columns, &rows, Some((t, 1)), 1.0)?;
        c.set_ground(ground);
        Ok(c.frames[0])
    };
    let changes = contact_changes(&columns, &rows, &times)?;
    let left: Vec<f64> = steps.iter().filter(|s| s.foot == 0).map(|s| s.t).collect();
    let (clip, cycle) = if options.looped {
        let frames = left.iter().map(|&t| frame_at(t)).collect::<Result<Vec<_>, _>>()?;
        let cycle = crate::cycle::choose(&m.body, &frames, m.net.steady_from).map_err(|e| explain(m, e))?;
        (cycle_clip(m, &cycle, options.fps, ground)?, Some(cycle))
    } else {
        let mut clip = clip_every(m, 1.0 / options.fps as f64)?;
        clip.set_ground(ground);
        (clip, None)
    };
    let (t0, t1) = (clip.frames[0].t, clip.frames[clip.frames.len() - 1].t);
    let phase = match cycle {
        Some(_) => (0..clip.frames.len()).map(|i| Some(i as f64 / (clip.frames.len() - 1) as f64)).collect(),
        None => contacts::phases(clip.frames.iter().map(|f| f.t), &left),
    };
    let contacts = Contacts { intervals: contacts::intervals(&changes, t0, t1), phase };
    Ok(Walk { clip, contacts, cycle, foot })
}

/// A loop that does not close, with what in the scenario keeps the gait from repeating after
/// `steady_from`: scheduled parameter changes still under way, stairs (each step lands at a
/// different place on its tread), or ground whose slope changes under the walk.
fn explain(m: &WalkerModel, e: CycleError) -> CycleError {
    let CycleError::NotClosed { start, end, angle_deg, position_m, .. } = e else { return e };
    let dt = m.net.dt;
    let mut late: Vec<f64> = m.net.schedule.iter().filter(|s| (s.at_step + s.ramp_steps) as f64 * dt > m.net.steady_from).map(|s| s.at_step as f64 * dt).collect();
    late.dedup();
    let mut causes = Vec::new();
    if !late.is_empty() {
        let at: Vec<String> = late.iter().map(|t| format!("{} s", (t * 1e3).round() / 1e3)).collect();
        causes.push(format!("[[schedule]] changes the parameters after steady_from = {} s (at {}), so the gait is still settling", m.net.steady_from, at.join(", ")));
    }
    let points = |foot: usize| m.terrain.course(foot).points().to_vec();
    let (left, right) = (points(0), points(1));
    let vertical = left.windows(2).chain(right.windows(2)).any(|w| w[0].x == w[1].x);
    let slopes = |p: &[cpgwalk::vec2::Vec2]| p.windows(2).filter(|w| w[1].x > w[0].x).map(|w| ((w[1].y - w[0].y) / (w[1].x - w[0].x) * 1e9).round() as i64).collect::<std::collections::BTreeSet<_>>().len();
    if vertical {
        causes.push("the ground has stairs: each step lands at a different place on its tread, so no two steps are alike".to_string());
    } else if slopes(&left) > 1 || slopes(&right) > 1 || left != right {
        causes.push("the ground changes slope under the walk, so the steps differ".to_string());
    }
    let why = if causes.is_empty() { crate::cycle::UNKNOWN_CAUSE.to_string() } else { causes.join("; ") };
    CycleError::NotClosed { start, end, angle_deg, position_m, why }
}

/// The frames of one gait cycle, the `Root` starting at Z = 0.
fn cycle_clip(m: &WalkerModel, cycle: &Cycle, fps: u32, ground: impl Fn(f64) -> f64) -> Result<Clip, AnimError> {
    let period = cycle.end - cycle.start;
    let n = ((period * fps as f64).round() as usize).max(1);
    let frame_time = period / n as f64;
    let times: Vec<f64> = (0..=n).map(|i| cycle.start + i as f64 * frame_time).collect();
    let (columns, data) = rows_around_times(m, &times)?;
    let mut clip = Clip::span(&columns, &data, Some((cycle.start, n + 1)), frame_time)?;
    clip.set_ground(ground);
    let x0 = clip.frames[0].hip[0];
    for f in &mut clip.frames {
        f.hip[0] -= x0;
    }
    Ok(clip)
}

/// The contact flags at the start and at every touchdown (`times`), from the rows there.
fn contact_changes(columns: &[String], rows: &[f64], times: &[f64]) -> Result<Vec<(f64, [bool; 2])>, ClipError> {
    let col = |name: &'static str| columns.iter().position(|c| c == name).ok_or(ClipError::MissingColumn(name));
    let (t, l, r) = (col("t")?, col("contact_l")?, col("contact_r")?);
    let w = columns.len().max(1);
    let rows: Vec<&[f64]> = rows.chunks_exact(w).collect();
    Ok(times
        .iter()
        .filter_map(|&at| {
            // The row of the step at that time (touchdowns are at step times).
            let k = rows.partition_point(|row| row[t] <= at + 1e-9);
            (k > 0).then(|| (rows[k - 1][t], [rows[k - 1][l] != 0.0, rows[k - 1][r] != 0.0]))
        })
        .collect())
}

impl Walk {
    /// What engines read besides the motion: the contacts, and for a loop its cycle — the
    /// glTF animation's `extras`.
    pub fn extras(&self) -> Value {
        let mut v = json!({ "contacts": self.contacts.intervals_json(), "start_s": self.clip.frames[0].t });
        if let Some(c) = &self.cycle {
            v["loop"] = json!({
                "period_s": c.end - c.start,
                "root_displacement_m": { "forward": c.root_displacement[0], "up": c.root_displacement[1] },
                "closure_max_joint_deg": c.closure.angle_deg,
                "closure_max_position_m": c.closure.position_m,
            });
        }
        v
    }

    /// The `--contacts` sidecar: the extras plus the frame timing and each frame's phase.
    pub fn contacts_json(&self) -> Value {
        let mut v = self.extras();
        v["frame_time_s"] = json!(self.clip.frame_time);
        v["frames"] = json!(self.clip.frames.len());
        v["phase"] = json!(self.contacts.phase);
        v
    }

    /// The clip as a file in `format` on the skeleton of walker `m` that `options` describe.
    pub fn file(&self, m: &WalkerModel, format: Format, options: SkeletonOptions) -> Vec<u8> {
        let mut out = std::io::Cursor::new(Vec::new());
        // Writing into a Vec cannot fail.
        let _ = self.write_file(m, format, options, &mut out);
        out.into_inner()
    }

    /// [`Walk::file`] streamed into `out` frame by frame (`cpgwalk run` writes it into its file).
    pub fn write_file(&self, m: &WalkerModel, format: Format, options: SkeletonOptions, out: &mut (impl std::io::Write + std::io::Seek)) -> std::io::Result<()> {
        let sk = Skeleton::new(&m.body, options).with_foot(self.foot);
        match format {
            Format::Bvh => crate::bvh::write_bvh(&sk, &self.clip, out),
            Format::Glb => {
                let name = if m.net.name.is_empty() { "cpgwalk walk" } else { &m.net.name };
                crate::gltf::write_glb(&sk, &self.clip, name, &self.extras(), out)
            }
        }
    }
}

/// The animation of walker `m` (the whole run) in `format` at `fps` (24, 30, 60 or 120), on
/// the skeleton `options` describe.
pub fn animation(m: &WalkerModel, format: Format, fps: u32, options: SkeletonOptions) -> Result<Vec<u8>, AnimError> {
    Ok(walk(m, ClipOptions { fps, looped: false })?.file(m, format, options))
}

/// The whole run of walker `m` as a clip every `frame_time` seconds, resampled from the rows
/// of [`cpgwalk::walker_run::each_row_around_frames`] as they are made (the rows are not kept:
/// for a one-hour walk at 120 fps they were 550 MB).
pub fn clip_every(m: &WalkerModel, frame_time: f64) -> Result<Clip, AnimError> {
    let mut r = Resampler::new(&cpgwalk::walker_run::columns(), frame_time)?;
    cpgwalk::walker_run::each_row_around_frames(m, frame_time, |row| r.push(row))?;
    Ok(r.finish()?)
}

/// The ground height where the `Root` bone stands under a hip at `x`: the mean of the two
/// feet's courses there (they differ only on uneven footing), m. The one definition used by the
/// clips here and by the C library's live pose.
pub fn ground_under(m: &WalkerModel, x: f64) -> f64 {
    0.5 * (m.terrain.course(0).height(x) + m.terrain.course(1).height(x))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Regression: the GIF's clip was resampled from 13 columns without `trunk`, so a style that
    /// leans the trunk (tired, proud) was drawn upright in the GIF while its BVH/glb leaned.
    /// The whole-run clip now carries the trajectory's trunk lean at every frame.
    #[test]
    fn the_whole_run_clip_leans_the_trunk_as_the_trajectory() {
        let text = "duration = 2.0\ndt = 0.001\nsample_rate = 50\n[walker]\nstyle = \"tired\"\n[[schedule]]\nat = 1.0\nstyle = \"proud\"\nramp = 0.5\n";
        let (_, c) = cpgwalk::compile_scenario_toml(text).unwrap();
        let cpgwalk::Compiled::Walker(m) = c else { panic!("a walker") };
        let run = run_walker(&m, |_, _| {}).unwrap();
        let trunk = run.column("trunk").unwrap();
        let clip = clip_every(&m, 0.02).unwrap();
        assert_eq!(clip.frames.len(), trunk.len());
        assert!(trunk[0] > 0.1 && trunk[trunk.len() - 1] < 0.0, "{} {}", trunk[0], trunk[trunk.len() - 1]);
        for (f, want) in clip.frames.iter().zip(&trunk) {
            assert!((f.angles.trunk - want).abs() < 1e-9, "t = {}: {} against {want}", f.t, f.angles.trunk);
        }
    }
}
