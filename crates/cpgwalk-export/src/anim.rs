//! A walker's animation file (BVH or binary glTF) at a frame rate: the one pipeline behind
//! `cpgwalk run --bvh/--glb` and the viewer's downloads, so both write the same bytes.
//!
//! The frames are resampled from the simulation itself (the rows of the two steps around each
//! frame time, see [`cpgwalk::walker_run::rows_around_frames`]), not from the sampled
//! trajectory.

use crate::clip::{Clip, ClipError};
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
pub fn animation(
    m: &WalkerModel,
    format: Format,
    fps: u32,
    options: SkeletonOptions,
) -> Result<Vec<u8>, AnimError> {
    if !crate::clip::FPS_CHOICES.contains(&fps) {
        return Err(ClipError::Fps(fps).into());
    }
    let (columns, data) = cpgwalk::walker_run::rows_around_frames(m, 1.0 / fps as f64)?;
    let clip = Clip::at_fps(&columns, &data, fps)?;
    let sk = Skeleton::new(&m.body, options);
    Ok(match format {
        Format::Bvh => crate::bvh::bvh(&sk, &clip).into_bytes(),
        Format::Glb => {
            let name = if m.net.name.is_empty() {
                "cpgwalk walk"
            } else {
                &m.net.name
            };
            crate::gltf::glb(&sk, &clip, name)
        }
    })
}
