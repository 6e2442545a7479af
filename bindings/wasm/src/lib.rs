//! The cpgwalk core compiled to `wasm32-unknown-unknown`, with plain `extern "C"` exports (no
//! wasm-bindgen): the viewer (`viewer/src/wasm.ts`) calls them through `WebAssembly.instantiate`.
//!
//! **One C ABI.** The module exports the C ABI of `bindings/c` (the `cpgwalk_*` functions of
//! `include/cpgwalk.h`, linked in from the `cpgwalk-c` crate): a simulation is a
//! `CpgwalkSim *` from `cpgwalk_sim_new`, stepped, reset, read (time, rows, gait numbers, the
//! skeleton pose), changed (parameters, pushes, gait rules, control, terrain) and freed by the
//! same functions as in C, with the same checks and messages. What this crate adds (`cw_*`)
//! takes the same pointer and is only what the browser needs and C has no use for, or wants in
//! a form only JavaScript reads easily (docs/c-api.md, "The wasm module"):
//! - the session's rows for Save CSV and the gait-cycle plot (switched on by `cw_sim_record`;
//!   the recorder itself is in the shared handle, so the C ABI's stepping keeps it),
//! - JSON for the viewer's panels (the row layout with units and groups, styles, gait cycle),
//! - the session's scenario (Save TOML), the phase, the head radius, the ground outline,
//! - crowd mode (many walkers, `f32` poses for rendering) and BVH/glb export,
//! - strings and files out through one shared output buffer ([`cw_out_ptr`], [`cw_out_len`]),
//!   and [`cw_alloc`]/[`cw_free`] for the caller's strings and buffers in linear memory.
//!
//! Conventions of the `cw_*` functions:
//! - Strings in: the caller allocates `len` bytes with [`cw_alloc`], writes UTF-8, passes
//!   `(ptr, len)`, and frees them with [`cw_free`]. (The C ABI's functions take NUL-terminated
//!   strings and an error buffer, also from [`cw_alloc`].)
//! - Strings out (errors, JSON, TOML, CSV): a function returns their length in bytes and leaves
//!   them in the shared output buffer at [`cw_out_ptr`], valid until the next call.
//! - Fallible calls return 0 on success and 1 on error, the message in the output buffer.
//! - Numbers out: a pointer to a buffer; the caller must re-create its typed-array views
//!   whenever `memory.buffer` changed (memory growth detaches them).
//!
//! The exports are ordinary Rust functions too: natively they are tested by `tests/abi.rs`.
//!
//! Modules: `registry` (crowd handles, output buffers), [`strings`] (strings in and out),
//! [`sim`] (the session's rows and what the viewer reads beyond the C ABI), [`layout`] (the row
//! layout as JSON), [`live`] (gait values, control mode and the session scenario), [`style`]
//! (styles and live blends), [`gait_cycle`] (the session's gait cycle and its normative band),
//! [`crowd`] (crowd mode), [`export`] (BVH and glTF through `cpgwalk-export`).

pub mod crowd;
pub mod export;
pub mod gait_cycle;
pub mod layout;
pub mod live;
mod registry;
pub mod sim;
pub mod strings;
pub mod style;

/// The C ABI of `bindings/c`, exported from the module (and so linked in).
pub use cpgwalk_c::*;
pub use crowd::*;
pub use export::{cw_export_bvh, cw_export_glb};
pub use gait_cycle::cw_sim_gait_cycle;
pub use layout::*;
pub use live::*;
pub use sim::*;
pub use strings::*;
pub use style::*;
