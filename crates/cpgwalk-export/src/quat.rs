//! The little rotation algebra the animation writers need: unit quaternions, their product,
//! and the Euler angles of BVH's `Zrotation Xrotation Yrotation` channel order.
//!
//! Right-handed axes, column vectors: `q.rotate(v)` turns `v` by `q`; `a * b` turns by `b`
//! first, then by `a`. Trigonometry goes through `libm`, so native and wasm builds write the
//! same bytes.

use std::ops::Mul;

/// A rotation as a unit quaternion `w + xi + yj + zk`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quat {
    /// Vector part, x.
    pub x: f64,
    /// Vector part, y.
    pub y: f64,
    /// Vector part, z.
    pub z: f64,
    /// Scalar part.
    pub w: f64,
}

impl Quat {
    /// No rotation.
    pub const IDENTITY: Quat = Quat { x: 0.0, y: 0.0, z: 0.0, w: 1.0 };

    /// A turn by `angle` radians about the unit `axis` (right-hand rule).
    pub fn about(axis: [f64; 3], angle: f64) -> Quat {
        let (s, c) = (libm::sin(angle / 2.0), libm::cos(angle / 2.0));
        Quat { x: axis[0] * s, y: axis[1] * s, z: axis[2] * s, w: c }
    }

    /// A turn about +X.
    pub fn x(angle: f64) -> Quat {
        Quat::about([1.0, 0.0, 0.0], angle)
    }

    /// A turn about +Y.
    pub fn y(angle: f64) -> Quat {
        Quat::about([0.0, 1.0, 0.0], angle)
    }

    /// A turn about +Z.
    pub fn z(angle: f64) -> Quat {
        Quat::about([0.0, 0.0, 1.0], angle)
    }

    /// The inverse rotation (the conjugate of a unit quaternion).
    pub fn inverse(self) -> Quat {
        Quat { x: -self.x, y: -self.y, z: -self.z, w: self.w }
    }

    /// Four-dimensional dot product (the cosine of half the angle between two rotations).
    pub fn dot(self, o: Quat) -> f64 {
        self.x * o.x + self.y * o.y + self.z * o.z + self.w * o.w
    }

    /// The same rotation with unit length and the sign nearest `prev` (so that consecutive
    /// keyframes interpolate the short way).
    pub fn normalized_near(self, prev: Quat) -> Quat {
        let n = self.dot(self).sqrt();
        let s = if self.dot(prev) < 0.0 { -1.0 / n } else { 1.0 / n };
        Quat { x: self.x * s, y: self.y * s, z: self.z * s, w: self.w * s }
    }

    /// `v` turned by this rotation.
    pub fn rotate(self, v: [f64; 3]) -> [f64; 3] {
        let m = self.matrix();
        [0, 1, 2].map(|r| m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2])
    }

    /// The rotation matrix, row-major (`m[row][col]`).
    pub fn matrix(self) -> [[f64; 3]; 3] {
        let Quat { x, y, z, w } = self;
        [
            [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w)],
            [2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w)],
            [2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y)],
        ]
    }

    /// Euler angles `(z, x, y)` in radians with `self = Rz(z)·Rx(x)·Ry(y)`: the meaning of
    /// BVH's channel order `Zrotation Xrotation Yrotation` (Y applied first). The middle
    /// angle lies in [−90°, 90°].
    pub fn to_euler_zxy(self) -> (f64, f64, f64) {
        // Rz·Rx·Ry = [[cz·cy − sz·sx·sy, −sz·cx, …], [sz·cy + cz·sx·sy, cz·cx, …],
        //             [−cx·sy, sx, cx·cy]].
        let m = self.matrix();
        let x = libm::asin(m[2][1].clamp(-1.0, 1.0));
        if m[2][1].abs() < 1.0 - 1e-12 {
            (libm::atan2(-m[0][1], m[1][1]), x, libm::atan2(-m[2][0], m[2][2]))
        } else {
            // Gimbal lock: only z ± y is determined; put it all into z.
            (libm::atan2(m[1][0], m[0][0]), x, 0.0)
        }
    }
}

impl Mul for Quat {
    type Output = Quat;
    /// The Hamilton product: `a * b` turns by `b`, then by `a`.
    fn mul(self, b: Quat) -> Quat {
        let a = self;
        Quat {
            w: a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            x: a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            y: a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            z: a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        a.iter().zip(b).all(|(p, q)| (p - q).abs() < 1e-12)
    }

    #[test]
    fn turns_follow_the_right_hand_rule() {
        assert!(close(Quat::z(FRAC_PI_2).rotate([1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]));
        assert!(close(Quat::x(FRAC_PI_2).rotate([0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]));
        assert!(close(Quat::y(FRAC_PI_2).rotate([0.0, 0.0, 1.0]), [1.0, 0.0, 0.0]));
        // b first, then a.
        let q = Quat::x(FRAC_PI_2) * Quat::z(FRAC_PI_2);
        assert!(close(q.rotate([1.0, 0.0, 0.0]), [0.0, 0.0, 1.0]));
    }

    #[test]
    fn euler_zxy_round_trips() {
        for &(z, x, y) in &[(0.3, -0.4, 1.2), (-1.2, 0.0, 0.7), (2.5, 1.2, -2.9), (0.0, 0.0, 0.0)] {
            let q = Quat::z(z) * Quat::x(x) * Quat::y(y);
            let (z2, x2, y2) = q.to_euler_zxy();
            let back = Quat::z(z2) * Quat::x(x2) * Quat::y(y2);
            assert!(q.dot(back).abs() > 1.0 - 1e-12, "{z} {x} {y} -> {z2} {x2} {y2}");
            assert!((z - z2).abs() < 1e-9 && (x - x2).abs() < 1e-9 && (y - y2).abs() < 1e-9);
        }
        // Gimbal lock still reproduces the rotation.
        let q = Quat::z(0.4) * Quat::x(FRAC_PI_2) * Quat::y(0.1);
        let (z2, x2, y2) = q.to_euler_zxy();
        assert!(q.dot(Quat::z(z2) * Quat::x(x2) * Quat::y(y2)).abs() > 1.0 - 1e-9);
    }

    #[test]
    fn sign_follows_the_previous_key() {
        let q = Quat::x(0.5);
        let neg = Quat { x: -q.x, y: -q.y, z: -q.z, w: -q.w };
        assert!(neg.normalized_near(q).dot(q) > 0.999);
        assert!((q * q.inverse()).dot(Quat::IDENTITY) > 1.0 - 1e-15);
    }
}
