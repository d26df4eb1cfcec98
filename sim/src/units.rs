//! The one scalar type and the vector types used everywhere, SI units throughout.

/// Every physical quantity is a `Real` in SI units (m, s, kg, Pa).
pub type Real = f64;

/// A 2D vector in metres (positions), m/s (velocities) or m/s^2 (accelerations).
pub type Vec2 = glam::DVec2;

/// A 3D vector, as [`Vec2`] (3D scenes, issue 34).
pub type Vec3 = glam::DVec3;

/// A 3D rotation matrix.
pub type Mat3 = glam::DMat3;

/// The rotation of `[roll, pitch, yaw]` (radians) about the fixed x, y and z axes in that
/// order, `Rz(yaw) Ry(pitch) Rx(roll)` (ROS's RPY convention).
pub fn rotation_rpy([roll, pitch, yaw]: [Real; 3]) -> Mat3 {
    Mat3::from_rotation_z(yaw) * Mat3::from_rotation_y(pitch) * Mat3::from_rotation_x(roll)
}

/// A body's buoyant speed scale (m/s), `sqrt(g D |rho_s - rho_f| / max(rho_s, rho_f))` under
/// the acceleration `g` over its size `D`: what a free object's motion under a body force is
/// measured against, in 2D and 3D.
pub fn buoyant_speed(g: Real, size: Real, body_density: Real, fluid_density: Real) -> Real {
    let contrast = (body_density - fluid_density).abs() / body_density.max(fluid_density);
    (g * size * contrast).sqrt()
}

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
    rotate_by(v, angle.sin_cos())
}

/// Rotates `v` by the angle whose `(sin, cos)` is given.
#[inline]
fn rotate_by(v: Vec2, (s, c): (Real, Real)) -> Vec2 {
    Vec2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

/// A rigid frame at `origin` turned by `angle`, the sine and cosine of both rotations computed
/// once: `to_world(p)` is `origin + rotate(p, angle)` and `to_local(p)` is
/// `rotate(p - origin, -angle)` to the last bit, without a `sin_cos` per point (the grid samples
/// a body at every face, the scene check walks the hand's outline over its whole motion).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    origin: Vec2,
    forward: (Real, Real),
    inverse: (Real, Real),
}

impl Frame {
    pub fn new(origin: Vec2, angle: Real) -> Frame {
        Frame {
            origin,
            forward: angle.sin_cos(),
            inverse: (-angle).sin_cos(),
        }
    }

    pub fn origin(&self) -> Vec2 {
        self.origin
    }

    /// World position of the frame's point `local`.
    #[inline]
    pub fn to_world(&self, local: Vec2) -> Vec2 {
        self.origin + rotate_by(local, self.forward)
    }

    /// World point `p` in the frame.
    #[inline]
    pub fn to_local(&self, p: Vec2) -> Vec2 {
        rotate_by(p - self.origin, self.inverse)
    }
}
