//! A small 2D vector in metres: x forward, y up.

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
        let (s, c) = libm::sincos(angle);
        Vec2 { x: s, y: -c }
    }

    /// Euclidean length.
    pub fn length(self) -> f64 {
        libm::hypot(self.x, self.y)
    }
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
}
