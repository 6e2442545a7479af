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

/// 8-byte words holding `len` bytes (at least 1 word).
fn words(len: usize) -> usize {
    len.div_ceil(8).max(1)
}

/// Allocates `len` bytes (at least 1), 8-byte aligned, for the caller to write a string into or
/// to pass as a `double` buffer or an error buffer to the C ABI's functions.
#[no_mangle]
pub extern "C" fn cw_alloc(len: usize) -> *mut u8 {
    let mut v = Vec::<u64>::with_capacity(words(len));
    let p = v.as_mut_ptr();
    std::mem::forget(v);
    p.cast()
}

/// Frees what [`cw_alloc`] returned for the same `len`.
///
/// # Safety
/// `ptr` must come from `cw_alloc(len)` and not have been freed.
#[no_mangle]
pub unsafe extern "C" fn cw_free(ptr: *mut u8, len: usize) {
    // SAFETY: the caller guarantees ptr came from cw_alloc(len), whose capacity was words(len).
    drop(unsafe { Vec::from_raw_parts(ptr.cast::<u64>(), 0, words(len)) });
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
