//! The one scalar type and the 2D vector type used everywhere, SI units throughout.

/// Every physical quantity is a `Real` in SI units (m, s, kg, Pa).
pub type Real = f64;

/// A 2D vector in metres (positions), m/s (velocities) or m/s^2 (accelerations).
pub type Vec2 = glam::DVec2;

/// The z component of the 2D cross product `a x b` (a moment arm times a force gives N*m/m).
#[inline]
pub fn cross(a: Vec2, b: Vec2) -> Real {
    a.x * b.y - a.y * b.x
}

/// `z x r` for a rotation about z: the velocity of a point at `r` on a body turning at 1 rad/s.
#[inline]
pub fn perp(r: Vec2) -> Vec2 {
    Vec2::new(-r.y, r.x)
}

/// The unit vector at `angle` radians counter-clockwise from +x.
#[inline]
pub fn unit(angle: Real) -> Vec2 {
    Vec2::new(angle.cos(), angle.sin())
}

/// Rotates `v` by `angle` radians counter-clockwise.
#[inline]
pub fn rotate(v: Vec2, angle: Real) -> Vec2 {
    let (s, c) = angle.sin_cos();
    Vec2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}
