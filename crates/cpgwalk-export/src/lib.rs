//! Writers for cpgwalk runs. Each format is a pure function to bytes; [`atomic::write_files`]
//! puts them on disk all-or-nothing.

#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod atomic;
pub mod bvh;
pub mod clip;
pub mod csv;
pub mod gif;
pub mod gltf;
pub mod gltf_mesh;
pub mod json;
pub mod png;
pub mod quat;
pub mod skeleton;
pub mod strobe;
pub mod svg;

pub use atomic::{write_files, ExportError};
