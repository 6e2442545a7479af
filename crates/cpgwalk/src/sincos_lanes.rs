//! The sine and cosine of several angles at once, bit for bit what `libm::sincos` gives for
//! each: the walker's leg angles (`body::Leg::pair`), and the start of lane-parallel walker
//! kinematics.
//!
//! libm's `sincos` (FreeBSD's) is, for |x| up to about 3π/4: no reduction below π/4, else one
//! subtraction of π/2 in two parts (`rem_pio2`'s first case), then the polynomial kernels
//! `k_sin` and `k_cos`, then a swap of the quadrant. Those are plain IEEE operations in a
//! fixed order (Rust contracts nothing into fused multiply-adds), so the same operations on
//! every lane, with the branches as selections, give the same bits; the compiler can keep the
//! lanes in SIMD registers. Any other lane (tiny, huge, non-finite, or one of the values near
//! a multiple of π/2 that libm reduces with more care) is computed by `libm::sincos` itself
//! afterwards. Tested against libm over dense sweeps and random angles (`tests` below).

// libm's kernel constants (k_sin.rs, k_cos.rs, rem_pio2.rs of libm 0.2), the same bits.
const S1: f64 = -1.66666666666666324348e-01;
const S2: f64 = 8.33333333332248946124e-03;
const S3: f64 = -1.98412698298579493134e-04;
const S4: f64 = 2.75573137070700676789e-06;
const S5: f64 = -2.50507602534068634195e-08;
const S6: f64 = 1.58969099521155010221e-10;
const C1: f64 = 4.16666666666666019037e-02;
const C2: f64 = -1.38888888888741095749e-03;
const C3: f64 = 2.48015872894767294178e-05;
const C4: f64 = -2.75573143513906633035e-07;
const C5: f64 = 2.08757232129817482790e-09;
const C6: f64 = -1.13596475577881948265e-11;
const PIO2_1: f64 = 1.57079632673412561417e+00;
const PIO2_1T: f64 = 6.07710050650619224932e-11;

/// High words (|x|'s upper 32 bits) bounding libm's cases: below `TINY` it returns `(x, 1)`,
/// up to `PIO4` no reduction, up to `PIO34` one subtraction of π/2; `NEAR_PIO2` in the low 20
/// bits marks |x| ≈ π/2, which libm reduces with its medium case.
const TINY: u32 = 0x3e46_a09e;
const PIO4: u32 = 0x3fe9_21fb;
const PIO34: u32 = 0x4002_d97c;
const NEAR_PIO2: u32 = 0x9_21fb;

/// Lanes: the walker's four leg angles.
pub const N: usize = 4;
/// One number per lane.
type L = [f64; N];

/// `libm::sincos` of each of `x`: (sines, cosines).
#[inline]
pub fn sincos(x: L) -> (L, L) {
    let (mut sin, mut cos, ok) = lanes(x);
    for i in 0..N {
        if !ok[i] {
            (sin[i], cos[i]) = libm::sincos(x[i]);
        }
    }
    (sin, cos)
}

/// Per lane: `f` of the lane's values.
#[inline(always)]
fn map<const K: usize>(v: [L; K], f: impl Fn([f64; K]) -> f64) -> L {
    std::array::from_fn(|i| f(v.map(|l| l[i])))
}

/// Per lane: `a` where `m`, else `b`.
#[inline(always)]
fn select(m: [bool; N], a: L, b: L) -> L {
    std::array::from_fn(|i| if m[i] { a[i] } else { b[i] })
}

/// Every lane as libm computes |x| ≤ 3π/4, each operation over all lanes (so the compiler
/// keeps them in SIMD registers), the branches as selections: the sines, the cosines, and
/// which lanes those are libm's for (the others are left to `libm::sincos`).
#[inline(always)]
fn lanes(x: L) -> (L, L, [bool; N]) {
    let ix: [u32; N] = x.map(|x| (x.to_bits() >> 32) as u32 & 0x7fff_ffff);
    let small = ix.map(|ix| (TINY..=PIO4).contains(&ix));
    let ok = std::array::from_fn(|i| small[i] || (ix[i] > PIO4 && ix[i] <= PIO34 && (ix[i] & 0xf_ffff) != NEAR_PIO2));
    let neg = x.map(f64::is_sign_negative);
    // rem_pio2 for n = ±1: z = x ∓ PIO2_1, y0 = z ∓ PIO2_1T, y1 = (z − y0) ∓ PIO2_1T.
    let p1 = select(neg, [-PIO2_1; N], [PIO2_1; N]);
    let p1t = select(neg, [-PIO2_1T; N], [PIO2_1T; N]);
    let z = map([x, p1], |[x, p]| x - p);
    let y0n = map([z, p1t], |[z, p]| z - p);
    let y1n = map([z, y0n, p1t], |[z, y0, p]| (z - y0) - p);
    let y0 = select(small, x, y0n);
    let y1 = select(small, [0.0; N], y1n);
    // k_sin (iy = 0 without reduction, 1 with it) and k_cos.
    let zz = map([y0], |[y]| y * y);
    let w = map([zz], |[z]| z * z);
    let r = map([zz, w], |[z, w]| S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6));
    let v = map([zz, y0], |[z, y]| z * y);
    let s0 = map([y0, v, zz, r], |[y, v, z, r]| y + v * (S1 + z * r));
    let s1 = map([y0, v, zz, r, y1], |[y, v, z, r, t]| y - ((z * (0.5 * t - v * r) - t) - v * S1));
    let s = select(small, s0, s1);
    let c = map([zz, w, y0, y1], |[z, w, y, t]| {
        let rc = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
        let hz = 0.5 * z;
        let wc = 1.0 - hz;
        wc + (((1.0 - wc) - hz) + (z * rc - y * t))
    });
    // The quadrant: n = 1 gives (c, −s), n = −1 (n & 3 = 3) gives (−c, s).
    let (ns, nc) = (s.map(|v| -v), c.map(|v| -v));
    let sin = select(small, s, select(neg, nc, c));
    let cos = select(small, c, select(neg, s, ns));
    (sin, cos, ok)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(x: [f64; 4]) {
        let (s, c) = sincos(x);
        for i in 0..4 {
            let (ls, lc) = libm::sincos(x[i]);
            assert_eq!((s[i].to_bits(), c[i].to_bits()), (ls.to_bits(), lc.to_bits()), "sincos({:e}) = ({}, {}), libm ({}, {})", x[i], s[i], c[i], ls, lc);
        }
    }

    #[test]
    fn equals_libm_over_a_dense_sweep_of_the_bodys_angles_and_beyond() {
        // ±4 rad (every case of libm's reduction up to 5π/4, and past it) in steps of about
        // 2.7e-6 rad, four lanes at different angles.
        let n: i64 = 3_000_000;
        for i in 0..n / 4 {
            let a = |k: i64| (4 * i + k - n / 2) as f64 * 2.718e-6;
            check([a(0), a(1), a(2), a(3)]);
        }
    }

    #[test]
    fn equals_libm_at_the_edges_of_its_cases() {
        let edges = [0.0, -0.0, 1e-300, -5e-324, 1e-9, 1.0e-8, 1.4901161193847656e-8, std::f64::consts::FRAC_PI_4, std::f64::consts::FRAC_PI_2, 3.0 * std::f64::consts::FRAC_PI_4, std::f64::consts::PI, 1e6, f64::INFINITY, f64::NAN];
        for &e in &edges {
            for d in -40i64..=40 {
                let up = f64::from_bits(e.to_bits().wrapping_add_signed(d));
                check([up, -up, e, -e]);
            }
        }
        // Every high word at the boundaries of the cases, with a few low words.
        for hw in [TINY - 1, TINY, TINY + 1, PIO4 - 1, PIO4, PIO4 + 1, PIO34 - 1, PIO34, PIO34 + 1, 0x3ff9_21fb, 0x3ff9_21fa, 0x3ff9_21fc] {
            for lw in [0u64, 1, 0x5444_2d18, 0x5444_2d19, 0xffff_ffff] {
                let x = f64::from_bits((hw as u64) << 32 | lw);
                check([x, -x, x, -x]);
            }
        }
    }

    proptest::proptest! {
        #[test]
        fn equals_libm_for_random_angles(a in -10.0..10.0f64, b in -3.0..3.0f64, c in -1e-7..1e-7f64, d in -1e4..1e4f64) {
            check([a, b, c, d]);
        }
    }
}
