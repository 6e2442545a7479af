//! A small 2D vector in metres: x forward, y up.

use std::cell::Cell;
use std::ops::{Add, Mul, Sub};

/// A point or displacement in the sagittal plane, metres.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec2 {
    /// Forward, m.
    pub x: f64,
    /// Up, m.
    pub y: f64,
}

impl Vec2 {
    /// A vector from its components.
    pub const fn new(x: f64, y: f64) -> Vec2 {
        Vec2 { x, y }
    }

    /// The unit vector at `angle` from the downward vertical, positive = forward:
    /// `(sin a, −cos a)`.
    pub fn down_at(angle: f64) -> Vec2 {
        let (s, c) = sincos(angle);
        Vec2 { x: s, y: -c }
    }

    /// Euclidean length.
    pub fn length(self) -> f64 {
        libm::hypot(self.x, self.y)
    }
}

/// Entries of the [`sincos`] memo (a power of two).
const MEMO: usize = 64;

/// A key no angle has: a NaN with a payload no arithmetic produces (its entry's values, NaN,
/// are what `sincos` of a NaN gives anyway).
const NO_ANGLE: u64 = 0x7ff8_0bad_cafe_0001;

thread_local! {
    /// The last angles' `sincos`, direct-mapped by a hash of the angle's bits.
    static SINCOS: [Cell<(u64, f64, f64)>; MEMO] = const { [const { Cell::new((NO_ANGLE, f64::NAN, f64::NAN)) }; MEMO] };
}

/// `libm::sincos(angle)`, remembered: a walker step takes the sine and cosine of the same
/// few angles (each leg's thigh and shank) up to five times, in phases that each compute the
/// leg they need (the stance solve, the swing checks, the ground checks, the next step's
/// swing toe). A hit returns the very bits `libm::sincos` returned for those bits of the
/// angle, so results do not depend on the memo (nor on the thread, the order of walkers, or
/// what else the thread computed).
#[inline]
fn sincos(angle: f64) -> (f64, f64) {
    let key = angle.to_bits();
    let slot = (key.wrapping_mul(0x9e37_79b9_7f4a_7c15) >> (64 - MEMO.trailing_zeros())) as usize;
    SINCOS.with(|memo| {
        let cell = &memo[slot % MEMO];
        let (k, s, c) = cell.get();
        if k == key {
            return (s, c);
        }
        let (s, c) = libm::sincos(angle);
        cell.set((key, s, c));
        (s, c)
    })
}

impl Add for Vec2 {
    type Output = Vec2;
    fn add(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x + o.x, self.y + o.y)
    }
}

impl Sub for Vec2 {
    type Output = Vec2;
    fn sub(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x - o.x, self.y - o.y)
    }
}

impl Mul<f64> for Vec2 {
    type Output = Vec2;
    fn mul(self, s: f64) -> Vec2 {
        Vec2::new(self.x * s, self.y * s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn down_at_is_sin_and_minus_cos_bit_for_bit() {
        // `sincos` must give exactly `sin` and `cos` (trajectories, golden hashes and the
        // wasm-vs-native comparison rely on the same bits), over the angles a body takes and far
        // beyond them (several argument reductions).
        for i in -200_000..=200_000 {
            let a = i as f64 * 1.0e-4 * std::f64::consts::E;
            let v = Vec2::down_at(a);
            assert_eq!(v.x.to_bits(), libm::sin(a).to_bits(), "sin({a})");
            assert_eq!(v.y.to_bits(), (-libm::cos(a)).to_bits(), "cos({a})");
        }
    }

    #[test]
    fn the_memo_returns_what_libm_returns_for_every_angle_however_they_collide() {
        // Angles that share memo slots, asked again in another order, signed zeros and a NaN:
        // each answer equals libm's for those very bits.
        let mut angles: Vec<f64> = (0..400).map(|i| (i % 37) as f64 * 0.173 - 3.1).collect();
        angles.extend([0.0, -0.0, f64::MIN_POSITIVE, -1e-300, 1e300, f64::NAN]);
        for &a in angles.iter().chain(angles.iter().rev()) {
            let v = Vec2::down_at(a);
            assert_eq!((v.x.to_bits(), v.y.to_bits()), (libm::sin(a).to_bits(), (-libm::cos(a)).to_bits()), "{a}");
        }
    }
}
