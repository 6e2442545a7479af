//! Strings across the boundary: the caller's buffers ([`cw_alloc`], [`cw_free`]) for strings in,
//! and the shared output buffer ([`cw_out_ptr`], [`cw_out_len`]) for strings and files out.

use crate::registry::with;

/// Reads a UTF-8 string the caller wrote into linear memory.
///
/// # Safety
/// `ptr..ptr+len` must be a readable allocation (from [`cw_alloc`]); `len = 0` is always fine.
pub(crate) unsafe fn text<'a>(ptr: *const u8, len: usize) -> Result<&'a str, String> {
    if len == 0 {
        return Ok("");
    }
    // SAFETY: the caller guarantees ptr..ptr+len is readable.
    let bytes = unsafe { std::slice::from_raw_parts(ptr, len) };
    std::str::from_utf8(bytes).map_err(|e| format!("text is not UTF-8: {e}"))
}

/// Allocates `len` bytes (at least 1) for the caller to write a string into.
#[no_mangle]
pub extern "C" fn cw_alloc(len: usize) -> *mut u8 {
    let mut v = Vec::<u8>::with_capacity(len.max(1));
    let p = v.as_mut_ptr();
    std::mem::forget(v);
    p
}

/// Frees what [`cw_alloc`] returned for the same `len`.
///
/// # Safety
/// `ptr` must come from `cw_alloc(len)` and not have been freed.
#[no_mangle]
pub unsafe extern "C" fn cw_free(ptr: *mut u8, len: usize) {
    // SAFETY: the caller guarantees ptr came from cw_alloc(len), whose capacity was len.max(1).
    drop(unsafe { Vec::from_raw_parts(ptr, 0, len.max(1)) });
}

/// Where the last string output is.
#[no_mangle]
pub extern "C" fn cw_out_ptr() -> *const u8 {
    with(|r| r.out.as_ptr())
}

/// Length in bytes of the last string output.
#[no_mangle]
pub extern "C" fn cw_out_len() -> usize {
    with(|r| r.out.len())
}
