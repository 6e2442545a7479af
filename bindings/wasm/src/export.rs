//! BVH and binary glTF of a walker scenario, for the viewer's "Download BVH" / "Download glTF"
//! buttons: the scenario (the viewer's saved session) is run again from its start and written
//! by `cpgwalk-export`, exactly as `cpgwalk run SCENARIO --bvh FILE --glb FILE --fps N
//! [--in-place]` does, so the downloaded file equals the command line's byte for byte (tested
//! under Node by `viewer/test/determinism/export_vs_native.test.ts`).

use crate::registry::with;
use crate::strings::text;
use cpgwalk::walker::{step, WalkerModel, WalkerState};
use cpgwalk::walker_run;
use cpgwalk::Compiled;
use cpgwalk_export::clip::Clip;
use cpgwalk_export::skeleton::{Skeleton, SkeletonOptions};

/// The two animation formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// BVH motion capture (text).
    Bvh,
    /// Binary glTF 2.0.
    Glb,
}

/// Trajectory rows at the simulation steps around every frame time `i·frame_time` (the step at
/// or before it and the one after), as `cpgwalk run` picks them for its `--bvh`/`--glb`
/// (`crates/cpgwalk-cli/src/anim.rs`, `rows_around_frames`: the same selection, so that
/// [`Clip`] interpolates between the same two rows). An error if the walk becomes non-finite.
fn rows_around_frames(m: &WalkerModel, frame_time: f64) -> Result<(Vec<String>, Vec<f64>), String> {
    let (dt, n) = (m.net.dt, m.net.n_steps);
    let mut wanted: Vec<u64> = Vec::new();
    let mut i = 0u64;
    loop {
        let k = (i as f64 * frame_time / dt + 1e-9).floor() as u64;
        if k > n {
            break;
        }
        wanted.extend([k, (k + 1).min(n)]);
        i += 1;
    }
    wanted.sort_unstable();
    wanted.dedup();
    let columns = walker_run::columns();
    let mut data = Vec::with_capacity(wanted.len() * columns.len());
    let mut s = WalkerState::new(m);
    let mut next = wanted.iter().peekable();
    for k in 0..=n {
        if k > 0 {
            step(m, &mut s);
            if s.net.fault.is_some() || s.body_fault {
                return Err(format!(
                    "the walk became non-finite at t = {} s: there is no animation to export",
                    s.t(m)
                ));
            }
        }
        if next.peek() == Some(&&k) {
            walker_run::push_row(m, &s, &mut data);
            next.next();
        }
    }
    Ok((columns, data))
}

/// The animation file of walker scenario `toml` at `fps` (24, 30, 60 or 120), in metres;
/// `in_place` removes the root's forward travel.
pub fn animation(toml: &str, format: Format, fps: u32, in_place: bool) -> Result<Vec<u8>, String> {
    let (_, compiled) = cpgwalk::compile_scenario_toml(toml).map_err(|e| e.to_string())?;
    let Compiled::Walker(m) = compiled else {
        return Err("BVH and glTF export need a walker scenario (a [walker] table); this is a network of oscillators".into());
    };
    if !cpgwalk_export::clip::FPS_CHOICES.contains(&fps) {
        return Err(format!("fps = {fps}: must be 24, 30, 60 or 120"));
    }
    let (columns, data) = rows_around_frames(&m, 1.0 / fps as f64)?;
    let clip = Clip::at_fps(&columns, &data, fps).map_err(|e| e.to_string())?;
    let sk = Skeleton::new(
        &m.body,
        SkeletonOptions {
            scale: 1.0,
            in_place,
        },
    );
    Ok(match format {
        Format::Bvh => cpgwalk_export::bvh::bvh(&sk, &clip).into_bytes(),
        Format::Glb => {
            let name = if m.net.name.is_empty() {
                "cpgwalk walk"
            } else {
                &m.net.name
            };
            cpgwalk_export::gltf::glb(&sk, &clip, name)
        }
    })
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
