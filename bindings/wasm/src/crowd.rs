//! Crowd mode: a crowd of walkers (or one worker's part of it) with `c` and `k` spread across
//! them, stepped by one call through the core's SIMD batch ([`cpgwalk::crowd::Crowd`]), their
//! poses in a preallocated `f32` buffer.

use crate::registry::{insert, with};
use crate::strings::text;
use cpgwalk::batch::Simd;
use cpgwalk::layout::pose_of_row;
use cpgwalk::Sim;

/// Most walkers in a crowd.
pub const MAX_CROWD: u32 = 10_000;

/// A crowd stepped together (crowd mode) and its poses.
pub(crate) struct Crowd {
    pub(crate) walkers: cpgwalk::crowd::Crowd,
    pub(crate) row: Vec<f64>,
    pub(crate) poses: Vec<f32>,
    pub(crate) hips: Vec<f64>,
    /// Row indices of the pose values ([`cpgwalk::Layout::pose_indices`]).
    pub(crate) pose_idx: Vec<usize>,
    /// Row index of `hip_x`.
    pub(crate) hip_x: usize,
}

/// Creates a crowd of `n` walkers (1–[`MAX_CROWD`]) from walker scenario TOML: walker `i` gets
/// `c = c_lo + (c_hi − c_lo)·u` and `k = k_lo + (k_hi − k_lo)·v` for all four PGs, with `u`
/// running over `0..1` across the crowd and `v` over `0..1` repeating every ⌈√n⌉ walkers (so both
/// spreads are covered), set live at t = 0 after the common start. Returns the handle or 0 with
/// the error (also if a value is out of range or the scenario uses auto control).
///
/// # Safety
/// `(ptr, len)` must be a string written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_crowd_new(
    ptr: *const u8,
    len: usize,
    n: u32,
    c_lo: f64,
    c_hi: f64,
    k_lo: f64,
    k_hi: f64,
) -> u32 {
    // SAFETY: forwarded from the caller.
    unsafe { cw_crowd_new_part(ptr, len, n, 0, n, c_lo, c_hi, k_lo, k_hi) }
}

/// Walkers `first .. first + count` of the crowd of `n` that [`cw_crowd_new`] describes (the
/// same `c` and `k` per walker), so that a crowd can be split over several workers.
///
/// # Safety
/// `(ptr, len)` must be a string written by the caller (see the module docs).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn cw_crowd_new_part(
    ptr: *const u8,
    len: usize,
    n: u32,
    first: u32,
    count: u32,
    c_lo: f64,
    c_hi: f64,
    k_lo: f64,
    k_hi: f64,
) -> u32 {
    // SAFETY: forwarded from the caller.
    let res = unsafe { text(ptr, len) }
        .and_then(|t| crowd(t, n, first, count, (c_lo, c_hi), (k_lo, k_hi)));
    with(|r| match res {
        Ok(c) => insert(&mut r.crowds, c),
        Err(m) => {
            r.say(&m);
            0
        }
    })
}

/// The `(c, k)` of crowd walker `i` of `n` (see [`cw_crowd_new`]).
pub fn crowd_values(i: usize, n: usize, c: (f64, f64), k: (f64, f64)) -> (f64, f64) {
    let frac = |j: usize, m: usize| {
        if m > 1 {
            j as f64 / (m - 1) as f64
        } else {
            0.5
        }
    };
    let side = (n as f64).sqrt().ceil() as usize;
    (
        c.0 + (c.1 - c.0) * frac(i, n),
        k.0 + (k.1 - k.0) * frac(i % side, side.min(n)),
    )
}

fn crowd(
    text: &str,
    n: u32,
    first: u32,
    count: u32,
    c: (f64, f64),
    k: (f64, f64),
) -> Result<Crowd, String> {
    if !(1..=MAX_CROWD).contains(&n) {
        return Err(format!("crowd size = {n}: must be from 1 to {MAX_CROWD}"));
    }
    let end = first
        .checked_add(count)
        .filter(|&end| count > 0 && end <= n);
    if end.is_none() {
        return Err(format!(
            "crowd part {first} + {count}: must be a non-empty part of the {n} walkers"
        ));
    }
    let base = Sim::from_toml(text).map_err(|e| e.to_string())?;
    let (n, first, count) = (n as usize, first as usize, count as usize);
    let walkers = cpgwalk::crowd::Crowd::new(&base, count, |j, w| {
        let (ci, ki) = crowd_values(first + j, n, c, k);
        w.set("*", "c", ci)?;
        w.set("*", "k", ki)
    })
    // The message names the walker by its place in the whole crowd.
    .map_err(|e| match e {
        cpgwalk::crowd::CrowdError::Walker(j, e) => format!("crowd walker {}: {e}", first + j),
        e => e.to_string(),
    })?;
    let layout = base.layout();
    let hip_x = layout
        .index("hip_x")
        .ok_or("the walker's row has no hip_x")?;
    Ok(Crowd {
        walkers,
        row: Vec::with_capacity(layout.len()),
        poses: vec![0.0; count * layout.pose_len()],
        hips: vec![0.0; count],
        pose_idx: layout.pose_indices(),
        hip_x,
    })
}

/// Drops a crowd.
#[no_mangle]
pub extern "C" fn cw_crowd_free(h: u32) {
    with(|r| {
        if let Some(s) = (h as usize)
            .checked_sub(1)
            .and_then(|i| r.crowds.get_mut(i))
        {
            *s = None;
        }
    })
}

/// Steps every walker of the crowd `n` times, then writes their poses (see [`cw_crowd_poses`]).
/// Returns the number of walkers that have faulted (they stand still).
#[no_mangle]
pub extern "C" fn cw_crowd_step(h: u32, n: u32) -> u32 {
    with(|r| {
        let Some(c) = r.crowd(h) else { return 0 };
        c.walkers.step(n as u64);
        let len = c.pose_idx.len();
        for i in 0..c.walkers.len() {
            c.walkers.row(i, &mut c.row);
            pose_of_row(&c.row, &c.pose_idx, &mut c.poses[i * len..(i + 1) * len]);
            c.hips[i] = c.row[c.hip_x];
        }
        c.walkers.faulted() as u32
    })
}

/// Pointer to walker `i`'s whole row (`f64`, the walker layout of [`crate::cw_walker_layout`]),
/// as `cpgwalk_sim_row` gives a lone walker's; null if there is no such walker. Valid until
/// the next call on this crowd.
#[no_mangle]
pub extern "C" fn cw_crowd_row(h: u32, i: u32) -> *const f64 {
    with(|r| {
        let Some(c) = r.crowd(h).filter(|c| (i as usize) < c.walkers.len()) else {
            return std::ptr::null();
        };
        c.walkers.row(i as usize, &mut c.row);
        c.row.as_ptr()
    })
}

/// Steps the crowd's networks in SIMD lanes (`lanes` = 1, the default) or each walker alone
/// (0): the same results either way (for benchmarks and tests).
#[no_mangle]
pub extern "C" fn cw_crowd_set_lanes(h: u32, lanes: u32) {
    with(|r| {
        if let Some(c) = r.crowd(h) {
            c.walkers
                .set_simd(if lanes == 0 { Simd::Off } else { Simd::Lanes });
        }
    })
}

/// 1 if this build of the module has SIMD128 (`-C target-feature=+simd128`: the batch's lanes
/// then run as 128-bit vector instructions), else 0.
#[no_mangle]
pub extern "C" fn cw_simd128() -> u32 {
    cfg!(target_feature = "simd128") as u32
}

/// Pointer to the crowd's poses: [`crate::cw_pose_len`] `f32` per walker, the values named by the
/// layout's pose ([`crate::cw_pose_names`]: the body points as (x, y) in m, then `contact_l,
/// contact_r`). Preallocated at creation: it never moves.
#[no_mangle]
pub extern "C" fn cw_crowd_poses(h: u32) -> *const f32 {
    with(|r| r.crowd(h).map_or(std::ptr::null(), |c| c.poses.as_ptr()))
}

/// Pointer to the walkers' hip x (`f64`, m, full precision), updated by [`cw_crowd_step`].
#[no_mangle]
pub extern "C" fn cw_crowd_hips(h: u32) -> *const f64 {
    with(|r| r.crowd(h).map_or(std::ptr::null(), |c| c.hips.as_ptr()))
}

/// Number of walkers in the crowd.
#[no_mangle]
pub extern "C" fn cw_crowd_len(h: u32) -> u32 {
    with(|r| r.crowd(h).map_or(0, |c| c.walkers.len() as u32))
}

/// Replaces the terrain of every walker of the crowd (as [`crate::cw_sim_set_terrain`]).
///
/// # Safety
/// The string must be written by the caller (see the module docs).
#[no_mangle]
pub unsafe extern "C" fn cw_crowd_set_terrain(h: u32, tp: *const u8, tl: usize) -> u32 {
    // SAFETY: forwarded from the caller.
    let t = unsafe { text(tp, tl) };
    with(|r| {
        let res = match (t, r.crowd(h)) {
            (Ok(t), Some(c)) => c.walkers.set_terrain_toml(t).map_err(|e| e.to_string()),
            (Err(e), _) => Err(e),
            (_, None) => Err(format!("no crowd with handle {h}")),
        };
        res.map_or_else(
            |m| {
                r.say(&m);
                1
            },
            |()| 0,
        )
    })
}
