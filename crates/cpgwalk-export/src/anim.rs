//! A walker's animation file (BVH or binary glTF) at a frame rate: the one pipeline behind
//! `cpgwalk run --bvh/--glb` and the viewer's downloads, so both write the same bytes.
//!
//! The frames are resampled from the simulation itself (the rows of the two steps around each
//! frame time, see [`cpgwalk::walker_run::rows_around_frames`]), not from the sampled
//! trajectory.

use crate::clip::{Clip, ClipError, COLUMNS};
use crate::skeleton::{Skeleton, SkeletonOptions};
use cpgwalk::walker::WalkerModel;
use cpgwalk::RunError;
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
}

/// The animation of walker `m` in `format` at `fps` (24, 30, 60 or 120), on the skeleton
/// `options` describe.
pub fn animation(m: &WalkerModel, format: Format, fps: u32, options: SkeletonOptions) -> Result<Vec<u8>, AnimError> {
    Ok(animations(m, &[format], fps, options)?.pop().unwrap_or_default())
}

/// [`animation`] in several formats from one resampled clip (one run of the walker instead of
/// one per format), in the order of `formats`.
pub fn animations(m: &WalkerModel, formats: &[Format], fps: u32, options: SkeletonOptions) -> Result<Vec<Vec<u8>>, AnimError> {
    if !crate::clip::FPS_CHOICES.contains(&fps) {
        return Err(ClipError::Fps(fps).into());
    }
    let (columns, data) = clip_rows(m, 1.0 / fps as f64)?;
    let clip = Clip::at_fps(&columns, &data, fps)?;
    drop(data);
    let sk = Skeleton::new(&m.body, options);
    let name = if m.net.name.is_empty() { "cpgwalk walk" } else { &m.net.name };
    Ok(formats
        .iter()
        .map(|f| match f {
            Format::Bvh => crate::bvh::bvh(&sk, &clip).into_bytes(),
            Format::Glb => crate::gltf::glb(&sk, &clip, name),
        })
        .collect())
}

/// The rows of [`cpgwalk::walker_run::rows_around_frames`] with only the columns a [`Clip`]
/// reads (11 of 80: the full rows of a one-hour walk at 120 fps took 550 MB).
pub fn clip_rows(m: &WalkerModel, frame_time: f64) -> Result<(Vec<String>, Vec<f64>), AnimError> {
    let all = cpgwalk::walker_run::columns();
    let mut idx = Vec::with_capacity(COLUMNS.len());
    for name in COLUMNS {
        idx.push(all.iter().position(|c| c == name).ok_or(ClipError::MissingColumn(name))?);
    }
    let mut data = Vec::new();
    cpgwalk::walker_run::each_row_around_frames(m, frame_time, |row| data.extend(idx.iter().map(|&i| row[i])))?;
    Ok((COLUMNS.iter().map(|c| c.to_string()).collect(), data))
}
