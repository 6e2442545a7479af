//! The cpgwalk core compiled to `wasm32-unknown-unknown`, with plain `extern "C"` exports (no
//! wasm-bindgen): the viewer (`viewer/src/wasm.ts`) calls them through `WebAssembly.instantiate`.
//!
//! Everything here is plumbing around [`cpgwalk::Sim`]: handles, strings in and out of linear
//! memory, and preallocated `f64`/`f32` buffers the caller reads through typed-array views. No
//! simulation logic lives here or in TypeScript: every number the viewer shows comes from the
//! same Rust code as the `cpgwalk` command line.
//!
//! Conventions of the ABI:
//! - Strings in: the caller allocates `len` bytes with [`cw_alloc`], writes UTF-8, passes
//!   `(ptr, len)`, and frees them with [`cw_free`].
//! - Strings out (errors, column names, TOML): a function returns their length in bytes and
//!   leaves them in one shared output buffer at [`cw_out_ptr`], valid until the next call.
//! - Fallible calls return 0 on success and 1 on error; the error message is then in the output
//!   buffer (its length from [`cw_out_len`]). Creators return a handle > 0, or 0 on error.
//! - Numbers out: functions return a pointer to a buffer owned by the handle (`f64` or `f32`);
//!   it stays put until the next call on that handle that says it may move it. The caller must
//!   re-create its typed-array views whenever `memory.buffer` changed (memory growth detaches
//!   them).
//!
//! The exports are ordinary Rust functions too: natively they are tested by `tests/abi.rs`.
//!
//! Modules: `registry` (handles), [`strings`] (strings in and out), [`sim`] (one simulation and
//! its buffers), [`layout`] (the row layout as JSON), [`live`] (live control and the session scenario), [`style`] (styles and live blends), [`gait_cycle`] (the session's gait cycle and its normative band), [`crowd`] (crowd mode), [`export`] (BVH and glTF through `cpgwalk-export`).

pub mod crowd;
pub mod export;
pub mod gait_cycle;
pub mod layout;
pub mod live;
mod registry;
pub mod sim;
pub mod strings;
pub mod style;

pub use crowd::*;
pub use export::{cw_export_bvh, cw_export_glb};
pub use gait_cycle::cw_sim_gait_cycle;
pub use layout::*;
pub use live::*;
pub use sim::*;
pub use strings::*;
pub use style::*;
