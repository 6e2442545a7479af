//! BVH and binary glTF of a walker scenario, for the viewer's "Download BVH" / "Download glTF"
//! buttons: the scenario (the viewer's saved session) is run again from its start and written
//! by `cpgwalk-export`, exactly as `cpgwalk run SCENARIO --bvh FILE --glb FILE --fps N
//! [--in-place]` does, so the downloaded file equals the command line's byte for byte (tested
//! under Node by `viewer/test/determinism/export_vs_native.test.ts`).

use crate::registry::with;
use crate::strings::text;
use cpgwalk::Compiled;
pub use cpgwalk_export::anim::Format;
use cpgwalk_export::skeleton::SkeletonOptions;

/// The animation file of walker scenario `toml` at `fps` (24, 30, 60 or 120), in metres;
/// `in_place` removes the root's forward travel. The export crate's own pipeline, the one
/// `cpgwalk run --bvh/--glb` uses: the same bytes.
pub fn animation(toml: &str, format: Format, fps: u32, in_place: bool) -> Result<Vec<u8>, String> {
    let (_, compiled) = cpgwalk::compile_scenario_toml(toml).map_err(|e| e.to_string())?;
    let Compiled::Walker(m) = compiled else {
        return Err("BVH and glTF export need a walker scenario (a [walker] table); this is a network of oscillators".into());
    };
    cpgwalk_export::anim::animation(&m, format, fps, SkeletonOptions { scale: 1.0, in_place }).map_err(|e| e.to_string())
}

/// # Safety
/// `(ptr, len)` must be a string written by the caller (see the crate docs).
unsafe fn export(ptr: *const u8, len: usize, format: Format, fps: u32, in_place: u32) -> u32 {
    // SAFETY: forwarded from the caller.
    let res = unsafe { text(ptr, len) }.and_then(|t| animation(t, format, fps, in_place != 0));
    with(|r| {
        r.out.clear();
        match res {
            Ok(bytes) => {
                r.out = bytes;
                0
            }
            Err(m) => {
                r.say(&m);
                1
            }
        }
    })
}

/// The walk of walker scenario TOML `(ptr, len)` as BVH text, as `cpgwalk run S --bvh FILE
/// --fps FPS [--in-place]` writes it (`in_place` ≠ 0). 0 with the file in the output buffer
/// ([`crate::cw_out_ptr`], [`crate::cw_out_len`]), or 1 with the error there.
///
/// # Safety
/// `(ptr, len)` must be a string written by the caller (see the crate docs).
#[no_mangle]
pub unsafe extern "C" fn cw_export_bvh(ptr: *const u8, len: usize, fps: u32, in_place: u32) -> u32 {
    // SAFETY: forwarded from the caller.
    unsafe { export(ptr, len, Format::Bvh, fps, in_place) }
}

/// The walk of walker scenario TOML `(ptr, len)` as binary glTF 2.0 (glb), as `cpgwalk run S
/// --glb FILE --fps FPS [--in-place]` writes it. 0 with the bytes in the output buffer, or 1
/// with the error there.
///
/// # Safety
/// `(ptr, len)` must be a string written by the caller (see the crate docs).
#[no_mangle]
pub unsafe extern "C" fn cw_export_glb(ptr: *const u8, len: usize, fps: u32, in_place: u32) -> u32 {
    // SAFETY: forwarded from the caller.
    unsafe { export(ptr, len, Format::Glb, fps, in_place) }
}
