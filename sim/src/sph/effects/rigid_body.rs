//! A free object (contract section 2, `object.motion: "free"`; thesis section 4.3.4, eqs. 4.9-4.11): a rigid
//! body of mass `M = rho_s A` and moment of inertia `I = rho_s J` about its area centroid
//! (`J` the polar second moment of area), moved by the fluid's force and moment,
//!
//! `M dV/dt = F + M g`,  `I d(omega)/dt = M_z`,
//!
//! with `F` and `M_z` the sums of the pair reactions on its particles (the exact opposite of
//! what they exert on the fluid, so momentum is exchanged, never made) and `g` only when
//! gravity is an effect, the same well-balanced `kappa g` the fluid feels (its buoyancy comes
//! from the discrete pressure forces, which carry the same factor).
//! It is integrated with the fluid's kick-drift-kick, and its particles carry the rigid
//! velocity `V + omega z x r` and acceleration `A + alpha z x r - omega^2 r`, which the solid
//! boundary uses.

use super::{Effect, World};
use crate::result::{BodyVelocity, Pose, SimResult};
use crate::scene::Object;
use crate::units::{cross, perp, rotate, Real, Vec2};

pub struct RigidBody {
    mass: Real,
    inertia: Real,
    /// Centroid in the object frame.
    centroid: Vec2,
    /// Centre of gravity in the world (m), its velocity and acceleration.
    center: Vec2,
    velocity: Vec2,
    acceleration: Vec2,
    angle: Real,
    omega: Real,
    alpha: Real,
    history: Vec<(Real, Vec2, Real)>,
}

impl RigidBody {
    pub fn new(o: &Object) -> Self {
        Self {
            mass: o.density * o.shape.area(),
            inertia: o.density * o.shape.polar_moment(),
            centroid: o.shape.centroid(),
            center: o.center_of_gravity(),
            velocity: Vec2::ZERO,
            acceleration: Vec2::ZERO,
            angle: o.angle,
            omega: 0.0,
            alpha: 0.0,
            history: Vec::new(),
        }
    }

    /// Places the object and its particles at the body's current state.
    fn place(&self, w: &mut World) {
        let Some(o) = w.object.as_deref_mut() else {
            return;
        };
        o.angle = self.angle;
        o.position = self.center - rotate(self.centroid, self.angle);
        let s = &mut *w.solids;
        for k in s.object.clone() {
            let x = o.to_world(s.local[k]);
            let r = x - self.center;
            s.pos[k] = x;
            s.vel[k] = self.velocity + perp(r) * self.omega;
            s.acc[k] = self.acceleration + perp(r) * self.alpha - r * (self.omega * self.omega);
        }
    }
}

impl Effect for RigidBody {
    fn name(&self) -> &'static str {
        "rigid_body"
    }

    fn start(&mut self, w: &mut World) {
        self.history.push((w.time, self.center, self.angle));
    }

    fn move_solids(&mut self, w: &mut World, dt: Real) {
        self.velocity += self.acceleration * (0.5 * dt);
        self.omega += self.alpha * (0.5 * dt);
        self.center += self.velocity * dt;
        self.angle += self.omega * dt;
        self.place(w);
    }

    fn take_loads(&mut self, w: &mut World, dt: Real) {
        let s = &*w.solids;
        let (mut force, mut moment) = (Vec2::ZERO, 0.0);
        for k in s.object.clone() {
            force += s.force[k];
            moment += cross(s.pos[k] - self.center, s.force[k]);
        }
        self.acceleration = force / self.mass + w.prm.balanced_gravity;
        self.alpha = moment / self.inertia;
        self.velocity += self.acceleration * (0.5 * dt);
        self.omega += self.alpha * (0.5 * dt);
        if dt > 0.0 {
            self.history.push((w.time, self.center, self.angle));
        }
        // The particles' velocities at the end of the step, for the next boundary evaluation.
        self.place(w);
    }

    fn report(&self, r: &mut SimResult) {
        let origin = self.center - rotate(self.centroid, self.angle);
        r.pose = Some(Pose {
            center: origin.to_array(),
            center_of_gravity: self.center.to_array(),
            angle_deg: self.angle.to_degrees(),
        });
        r.velocity = Some(BodyVelocity {
            linear: self.velocity.to_array(),
            angular_rad_s: self.omega,
        });
        let stride = self.history.len().div_ceil(4000).max(1);
        let kept: Vec<&(Real, Vec2, Real)> = self
            .history
            .iter()
            .enumerate()
            .filter(|(k, _)| k % stride == 0 || k + 1 == self.history.len())
            .map(|(_, h)| h)
            .collect();
        r.series.pose_t = kept.iter().map(|h| h.0).collect();
        r.series.center_x = kept
            .iter()
            .map(|h| (h.1 - rotate(self.centroid, h.2)).x)
            .collect();
        r.series.center_y = kept
            .iter()
            .map(|h| (h.1 - rotate(self.centroid, h.2)).y)
            .collect();
        r.series.angle_deg = kept.iter().map(|h| h.2.to_degrees()).collect();
    }
}
