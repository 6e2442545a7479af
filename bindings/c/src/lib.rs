//! # libcpgwalk — the C ABI of cpgwalk
//!
//! Plain `extern "C"` functions over the core's live [`cpgwalk::Sim`], for game engines and
//! any language with a C FFI (the C# binding in `bindings/csharp` is one). The header
//! `include/cpgwalk.h` is generated from this crate by cbindgen; `docs/c-api.md` is the guide.
//!
//! The contract, once for every function:
//! - A [`CpgwalkSim`] is a heap handle made by [`cpgwalk_sim_new`] and released by
//!   [`cpgwalk_sim_free`]. Handles are independent (no global or thread-local registry): any
//!   number may live at once and each may be used from any thread, one call at a time per
//!   handle (the `const` readers may also run concurrently with each other).
//! - Every failure is a return code (`CPGWALK_OK` = 0, otherwise one of the `CPGWALK_ERR_*`
//!   codes) plus a message: written into the caller's `err` buffer where the function takes
//!   one, and kept by the handle for [`cpgwalk_sim_last_error`].
//! - No panic crosses the boundary (every body runs under `catch_unwind`; a panic becomes
//!   `CPGWALK_ERR_PANIC`). NULL pointers and strings that are not UTF-8 are errors naming the
//!   argument, never crashes.
//! - No model logic lives here: validation, messages, rows and the pose are the core's and the
//!   export crate's.

#![warn(missing_docs)]

pub(crate) mod ffi;
mod handle;
mod sim;
mod walker;
mod pose;
mod record;
mod style;

pub use handle::CpgwalkSim;
pub use sim::*;
pub use walker::*;
pub use pose::*;
pub use style::*;

use std::os::raw::c_int;

/// Success.
pub const CPGWALK_OK: c_int = 0;
/// A required pointer argument was NULL.
pub const CPGWALK_ERR_NULL: c_int = 1;
/// A string argument was not valid UTF-8.
pub const CPGWALK_ERR_UTF8: c_int = 2;
/// The input was rejected (the message names the key, the value and what is allowed).
pub const CPGWALK_ERR_INVALID: c_int = 3;
/// An output buffer was too small (the message says how large it must be).
pub const CPGWALK_ERR_BUFFER: c_int = 4;
/// The simulation became non-finite; stepping does nothing more until `cpgwalk_sim_reset`.
pub const CPGWALK_ERR_FAULT: c_int = 5;
/// An index was out of range.
pub const CPGWALK_ERR_RANGE: c_int = 6;
/// An internal error (a caught panic); please report it.
pub const CPGWALK_ERR_PANIC: c_int = 7;

#[cfg(test)]
mod tests;
#[cfg(test)]
mod catalogue;
#[cfg(test)]
mod style_tests;
