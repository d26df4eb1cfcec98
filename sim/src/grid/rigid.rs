//! A free object on the grid: a rigid body moved and turned by the fluid's load (thesis eqs.
//! 4.9-4.11), coupled to the flow step by step.
//!
//! Partitioned coupling is unstable for bodies near or below the fluid's density when the
//! fluid's reaction to the body's acceleration (its added mass) arrives a step late: the body
//! then over-reacts to its own wake each step. The cure used here is the added-mass
//! correction: the body is advanced with an estimate `m_a` of its added mass moved to the
//! left-hand side and the same estimate of the lagged reaction added back on the right,
//! `(m + m_a) a_{n+1} = F_n + m_a a_n`, which is exact for steady accelerations and stable for
//! any density ratio once `m_a` is not smaller than about half the true added mass. We take
//! `m_a = rho_f A` (the displaced fluid: the exact added mass of a translating circle, 84% of a
//! square's) and `J_a = rho_f J` for rotation (an overestimate, which only damps).

use crate::result::{BodyVelocity, Pose};
use crate::scene::Object;
use crate::units::{perp, Real, Vec2};

/// The free object's state.
#[derive(Debug, Clone)]
pub struct FreeBody {
    pub mass: Real,
    pub inertia: Real,
    added_mass: Real,
    added_inertia: Real,
    /// Velocity of the centre of gravity and angular velocity.
    pub velocity: Vec2,
    pub omega: Real,
    acceleration: Vec2,
    alpha: Real,
    /// The pose over time: `(t, frame origin, angle)`.
    pub track: Vec<(Real, Vec2, Real)>,
}

impl FreeBody {
    pub fn new(object: &Object, fluid_density: Real) -> FreeBody {
        let (area, polar) = (object.shape.area(), object.shape.polar_moment());
        FreeBody {
            mass: object.density * area,
            inertia: object.density * polar,
            added_mass: fluid_density * area,
            added_inertia: fluid_density * polar,
            velocity: Vec2::ZERO,
            omega: 0.0,
            acceleration: Vec2::ZERO,
            alpha: 0.0,
            track: vec![(0.0, object.position, object.angle)],
        }
    }

    /// The body's velocity at world point `x` (m/s).
    pub fn velocity_at(&self, object: &Object, x: Vec2) -> Vec2 {
        self.velocity + perp(x - object.center_of_gravity()) * self.omega
    }

    /// Moves the object's pose over `dt` at the current velocities (the pose the flow step
    /// will see).
    pub fn drift(&self, object: &mut Object, dt: Real) {
        let cog = object.center_of_gravity() + self.velocity * dt;
        object.angle += self.omega * dt;
        // Keep the centre of gravity where it drifted: the frame origin follows the turn.
        object.position = cog - crate::units::rotate(object.shape.centroid(), object.angle);
    }

    /// Updates the velocities from the fluid's load over the last step (force N/m, moment
    /// about the centre of gravity N m/m), with the added-mass correction.
    pub fn kick(&mut self, force: Vec2, moment: Real, dt: Real) {
        let a = (force + self.acceleration * self.added_mass) / (self.mass + self.added_mass);
        let alpha =
            (moment + self.alpha * self.added_inertia) / (self.inertia + self.added_inertia);
        self.velocity += a * dt;
        self.omega += alpha * dt;
        self.acceleration = a;
        self.alpha = alpha;
    }

    /// The rigid motion of the last step, `(acceleration of the centre of gravity, angular
    /// acceleration, angular velocity)`: inside the body the grid's water moves with it, and
    /// the loads add back the forcing that takes.
    pub fn rigid_motion(&self) -> (Vec2, Real, Real) {
        (self.acceleration, self.alpha, self.omega)
    }

    pub fn record(&mut self, t: Real, object: &Object) {
        self.track.push((t, object.position, object.angle));
    }

    pub fn pose(&self, object: &Object) -> Pose {
        Pose {
            center: object.position.to_array(),
            center_of_gravity: object.center_of_gravity().to_array(),
            angle_deg: object.angle.to_degrees(),
        }
    }

    pub fn body_velocity(&self) -> BodyVelocity {
        BodyVelocity {
            linear: self.velocity.to_array(),
            angular_rad_s: self.omega,
        }
    }
}
