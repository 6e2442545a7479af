//! Writers for cpgwalk runs. Each format is a pure function to bytes, or (the large ones:
//! trajectory CSV, BVH, glb, GIF) writes into any `io::Write`; an [`atomic::FileSet`] streams
//! them into their files and puts them in place all-or-nothing.

#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod anim;
pub mod atomic;
pub mod targets;
pub mod bvh;
pub mod clip;
pub mod contacts;
#[cfg(feature = "figures")]
pub mod convergence;
pub mod csv;
pub mod foot_shape;
pub mod cycle;
pub mod gait_cycle;
#[cfg(feature = "figures")]
pub mod gait_cycle_svg;
#[cfg(feature = "figures")]
pub mod gif;
pub mod gltf;
pub mod gltf_mesh;
pub mod json;
#[cfg(feature = "figures")]
pub mod png;
pub mod quat;
pub mod regions;
pub mod resample;
pub mod skeleton;
#[cfg(feature = "figures")]
pub mod strobe;
#[cfg(feature = "figures")]
pub mod svg;
pub mod title;

pub use atomic::{write_files, FileSet, ExportError};
pub use targets::check_targets;
