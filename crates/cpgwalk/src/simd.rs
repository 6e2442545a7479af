//! Which build of the lane kernels ([`crate::batch_rk4`]: walkers in lanes; [`crate::pg_lanes`]:
//! one network's PGs in lanes) runs: the only module with unsafe code, each kernel one call
//! behind a safe wrapper.
//!
//! The kernel is written once, over fixed-size lane arrays. On x86-64 it is also compiled
//! with AVX2 enabled (no FMA: the results must equal the scalar walker's bit for bit), and
//! that build is called when the CPU reports AVX2 at run time; otherwise the baseline build
//! (SSE2 on x86-64, SIMD128 in a wasm build with `+simd128`) runs the same operations.

use crate::batch_rk4::{self, Lanes};
use crate::oscillator::Coeffs;
use crate::batch_rk4::LANES;
use crate::pg_lanes::{self, PgLanes, Pgs4};

/// Whether the environment has `CPGWALK_SIMD=off` (read once per process): the single
/// walker's network is then stepped by the scalar RK4 instead of [`rk4_pgs`] (the same bits
/// either way; the switch is there to test the scalar path), and [`crate::batch::Batch::new`]
/// steps every walker alone.
pub(crate) fn forced_off() -> bool {
    static OFF: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *OFF.get_or_init(|| std::env::var("CPGWALK_SIMD").is_ok_and(|v| v.eq_ignore_ascii_case("off")))
}

/// Whether the AVX2 build can run on this CPU.
pub(crate) fn avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// One RK4 step of every lane; `avx2` (from [`avx2`]) picks the AVX2 build.
#[inline]
pub(crate) fn rk4(l: &mut Lanes, avx2: bool) {
    #[cfg(target_arch = "x86_64")]
    if avx2 && self::avx2() {
        // SAFETY: the CPU supports AVX2 (checked just above; the check is a cached load).
        #[allow(unsafe_code)]
        unsafe {
            rk4_avx2(l)
        };
        return;
    }
    let _ = avx2;
    batch_rk4::rk4(l);
}

/// [`batch_rk4::rk4`] compiled with AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn rk4_avx2(l: &mut Lanes) {
    batch_rk4::rk4(l);
}

/// One RK4 step of a network's PGs in lanes ([`pg_lanes::rk4`]); `avx2` (from [`avx2`]) picks
/// the AVX2 build.
#[inline]
pub(crate) fn rk4_pgs(p: &PgLanes, dt: f64, y: &mut Pgs4, coeffs: &[Coeffs; LANES], dist: &[f64; LANES], avx2: bool) {
    #[cfg(target_arch = "x86_64")]
    if avx2 && self::avx2() {
        // SAFETY: the CPU supports AVX2 (checked just above; the check is a cached load).
        #[allow(unsafe_code)]
        unsafe {
            rk4_pgs_avx2(p, dt, y, coeffs, dist)
        };
        return;
    }
    let _ = avx2;
    pg_lanes::rk4(p, dt, y, coeffs, dist);
}

/// [`pg_lanes::rk4`] compiled with AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn rk4_pgs_avx2(p: &PgLanes, dt: f64, y: &mut Pgs4, coeffs: &[Coeffs; LANES], dist: &[f64; LANES]) {
    pg_lanes::rk4(p, dt, y, coeffs, dist);
}
