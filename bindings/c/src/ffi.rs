//! The boundary itself: reading C strings, writing error messages into caller buffers, and
//! running every body under `catch_unwind` so that no panic unwinds into C.

use crate::{CPGWALK_ERR_BUFFER, CPGWALK_ERR_FAULT, CPGWALK_ERR_INVALID, CPGWALK_ERR_NULL, CPGWALK_ERR_PANIC, CPGWALK_ERR_RANGE, CPGWALK_ERR_UTF8};
use std::ffi::CStr;
use std::os::raw::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Why a call failed: its return code and message.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Fail {
    /// A NULL pointer argument, by name.
    Null(&'static str),
    /// A string argument that is not UTF-8: its name and the byte where decoding failed.
    Utf8(&'static str, usize),
    /// Rejected by the core (its message names the key).
    Invalid(String),
    /// An output buffer of `got` values where `need` are required.
    Buffer(&'static str, usize, usize),
    /// The simulation diverged.
    Fault(String),
    /// An index out of range.
    Range(&'static str, usize, usize),
    /// A caught panic.
    Panic(String),
}

impl Fail {
    /// The return code.
    pub(crate) fn code(&self) -> c_int {
        match self {
            Fail::Null(_) => CPGWALK_ERR_NULL,
            Fail::Utf8(..) => CPGWALK_ERR_UTF8,
            Fail::Invalid(_) => CPGWALK_ERR_INVALID,
            Fail::Buffer(..) => CPGWALK_ERR_BUFFER,
            Fail::Fault(_) => CPGWALK_ERR_FAULT,
            Fail::Range(..) => CPGWALK_ERR_RANGE,
            Fail::Panic(_) => CPGWALK_ERR_PANIC,
        }
    }

    /// The message.
    pub(crate) fn message(&self) -> String {
        match self {
            Fail::Null(arg) => format!("{arg}: NULL pointer: must point to valid data"),
            Fail::Utf8(arg, at) => format!("{arg}: invalid UTF-8 at byte {at}: must be a NUL-terminated UTF-8 string"),
            Fail::Invalid(m) | Fail::Fault(m) => m.clone(),
            Fail::Buffer(arg, got, need) => format!("{arg}: buffer of {got} values: must hold at least {need}"),
            Fail::Range(arg, got, n) => format!("{arg} = {got}: must be less than {n}"),
            Fail::Panic(m) => format!("internal error (please report it): {m}"),
        }
    }
}

impl From<cpgwalk::ScenarioError> for Fail {
    fn from(e: cpgwalk::ScenarioError) -> Fail {
        Fail::Invalid(e.to_string())
    }
}

/// The text of a panic payload.
fn panic_text(p: Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| p.downcast_ref::<String>().cloned()).unwrap_or_else(|| "a panic".into())
}

/// Runs `f`, turning a panic into [`Fail::Panic`].
pub(crate) fn guard<T>(f: impl FnOnce() -> Result<T, Fail>) -> Result<T, Fail> {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|p| Err(Fail::Panic(panic_text(p))))
}

/// Runs `f` and returns `fallback` if it panicked (for the getters that return a value, not a
/// code).
pub(crate) fn guard_value<T>(fallback: T, f: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(fallback)
}

/// The string `p` points to, borrowed for the call.
///
/// # Safety
/// `p` must be NULL or point to a NUL-terminated string that outlives the call.
pub(crate) unsafe fn text<'a>(p: *const c_char, arg: &'static str) -> Result<&'a str, Fail> {
    if p.is_null() {
        return Err(Fail::Null(arg));
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str().map_err(|e| Fail::Utf8(arg, e.valid_up_to()))
}

/// Writes `msg` into the caller's buffer `err` of `len` bytes, NUL-terminated, cut at a
/// character boundary if it does not fit. Does nothing for a NULL buffer or `len == 0`.
///
/// # Safety
/// `err` must be NULL or point to `len` writable bytes.
pub(crate) unsafe fn write_err(err: *mut c_char, len: usize, msg: &str) {
    if err.is_null() || len == 0 {
        return;
    }
    let mut n = msg.len().min(len - 1);
    while !msg.is_char_boundary(n) {
        n -= 1;
    }
    // SAFETY: `n + 1 <= len` bytes of the caller's buffer.
    unsafe {
        std::ptr::copy_nonoverlapping(msg.as_ptr(), err.cast::<u8>(), n);
        *err.add(n) = 0;
    }
}

/// The code of `r`, with the message of a failure written into `err`.
///
/// # Safety
/// As [`write_err`].
pub(crate) unsafe fn report(r: Result<(), Fail>, err: *mut c_char, len: usize) -> c_int {
    match r {
        Ok(()) => 0,
        Err(f) => {
            // SAFETY: forwarded.
            unsafe { write_err(err, len, &f.message()) };
            f.code()
        }
    }
}
