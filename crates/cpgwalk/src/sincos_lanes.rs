//! The sine and cosine of several angles at once, bit for bit what `libm::sincos` gives for
//! each: the leg angles of the batch's walkers (`batch.rs`, four walkers' thighs and shanks
//! in AVX2 lanes through `simd.rs`), a start of lane-parallel walker kinematics.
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
#[inline(always)]
pub fn sincos(x: L) -> (L, L) {
    let (mut sin, mut cos, ok) = lanes(x);
    for i in 0..N {
        if !ok[i] {
            (sin[i], cos[i]) = libm::sincos(x[i]);
        }
    }
    (sin, cos)
}

/// One number per lane, with element-wise IEEE arithmetic (what the compiler turns into SIMD
/// instructions, as `batch_rk4`'s lanes).
#[derive(Clone, Copy)]
#[repr(C, align(32))]
struct V(L);

impl V {
    #[inline(always)]
    fn map2(self, o: V, f: impl Fn(f64, f64) -> f64) -> V {
        let mut r = [0.0; N];
        for i in 0..N {
            r[i] = f(self.0[i], o.0[i]);
        }
        V(r)
    }

    #[inline(always)]
    fn splat(x: f64) -> V {
        V([x; N])
    }

    /// Per lane: `a` where `m`, else `b`.
    #[inline(always)]
    fn select(m: [bool; N], a: V, b: V) -> V {
        let mut r = [0.0; N];
        for i in 0..N {
            r[i] = if m[i] { a.0[i] } else { b.0[i] };
        }
        V(r)
    }

    /// Per lane: whether `lo ≤ |x| < hi` (false for a NaN).
    #[inline(always)]
    fn abs_in(self, lo: f64, hi: f64) -> [bool; N] {
        let mut r = [false; N];
        for i in 0..N {
            let a = self.0[i].abs();
            r[i] = a >= lo && a < hi;
        }
        r
    }
}

impl std::ops::Add for V {
    type Output = V;
    #[inline(always)]
    fn add(self, o: V) -> V {
        self.map2(o, |a, b| a + b)
    }
}

impl std::ops::Sub for V {
    type Output = V;
    #[inline(always)]
    fn sub(self, o: V) -> V {
        self.map2(o, |a, b| a - b)
    }
}

impl std::ops::Mul for V {
    type Output = V;
    #[inline(always)]
    fn mul(self, o: V) -> V {
        self.map2(o, |a, b| a * b)
    }
}

impl std::ops::Neg for V {
    type Output = V;
    #[inline(always)]
    fn neg(self) -> V {
        self.map2(self, |a, _| -a)
    }
}

/// The least |x| whose high word is `hw`.
const fn from_high(hw: u32) -> f64 {
    f64::from_bits((hw as u64) << 32)
}

/// Every lane as libm computes |x| ≤ 3π/4, each operation over all lanes (so the compiler
/// keeps them in SIMD registers), the branches as selections: the sines, the cosines, and
/// which lanes those are libm's for (the others are left to `libm::sincos`). libm's tests of
/// the high word are comparisons of |x| with the least |x| of a high word.
#[inline(always)]
fn lanes(x: L) -> (L, L, [bool; N]) {
    let x = V(x);
    let small = x.abs_in(from_high(TINY), from_high(PIO4 + 1));
    let near = x.abs_in(from_high(PIO4 + 1), from_high(PIO34 + 1));
    let at_pio2 = x.abs_in(from_high(0x3ff0_0000 | NEAR_PIO2), from_high((0x3ff0_0000 | NEAR_PIO2) + 1));
    let ok = std::array::from_fn(|i| small[i] || (near[i] && !at_pio2[i]));
    let neg = x.0.map(f64::is_sign_negative);
    // rem_pio2 for n = ±1: z = x ∓ PIO2_1, y0 = z ∓ PIO2_1T, y1 = (z − y0) ∓ PIO2_1T.
    let p1 = V::select(neg, V::splat(-PIO2_1), V::splat(PIO2_1));
    let p1t = V::select(neg, V::splat(-PIO2_1T), V::splat(PIO2_1T));
    let z = x - p1;
    let y0n = z - p1t;
    let y1n = (z - y0n) - p1t;
    let y0 = V::select(small, x, y0n);
    let y1 = V::select(small, V::splat(0.0), y1n);
    // k_sin (iy = 0 without reduction, 1 with it) and k_cos.
    let k = V::splat;
    let zz = y0 * y0;
    let w = zz * zz;
    let r = k(S2) + zz * (k(S3) + zz * k(S4)) + zz * w * (k(S5) + zz * k(S6));
    let v = zz * y0;
    let s0 = y0 + v * (k(S1) + zz * r);
    let s1 = y0 - ((zz * (k(0.5) * y1 - v * r) - y1) - v * k(S1));
    let s = V::select(small, s0, s1);
    let rc = zz * (k(C1) + zz * (k(C2) + zz * k(C3))) + w * w * (k(C4) + zz * (k(C5) + zz * k(C6)));
    let hz = k(0.5) * zz;
    let wc = k(1.0) - hz;
    let c = wc + (((k(1.0) - wc) - hz) + (zz * rc - y0 * y1));
    // The quadrant: n = 1 gives (c, −s), n = −1 (n & 3 = 3) gives (−c, s).
    let sin = V::select(small, s, V::select(neg, -c, c));
    let cos = V::select(small, c, V::select(neg, s, -s));
    (sin.0, cos.0, ok)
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
