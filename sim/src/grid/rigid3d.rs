//! A free object in 3D: a rigid body moved and turned by the fluid's load, coupled to the flow
//! step by step with the 2D grid's added-mass correction ([`super::rigid`]) written over the
//! inertia tensor.
//!
//! Newton's and Euler's equations about the centre of gravity, in the tank's frame:
//! `m a = F` and `I alpha + omega x (I omega) = M`, with `I = R I_body R^T` turning with the
//! body (Goldstein, Classical Mechanics, 3rd ed., section 5.5). The fluid's reaction to the
//! body's acceleration arrives a step late in a partitioned coupling; for bodies near or below
//! the water's density that alone is unstable, so, as in 2D, an estimate of the added mass is
//! moved to the left-hand side and its lagged reaction added back on the right:
//! `(m + m_a) a_{n+1} = F_n + m_a a_n` and
//! `(I + I_a) alpha_{n+1} = M_n - omega x (I omega) + I_a alpha_n`, exact for steady
//! accelerations. `m_a = rho_f V` (twice a sphere's added mass, above a cube's) and
//! `I_a = rho_f I / rho_s` (the displaced water's inertia, an overestimate, which only damps).

use crate::scene::Object3d;
use crate::shape3d::Pose3d;
use crate::units::{Mat3, Real, Vec3};
use glam::DQuat;

/// A free object's pose at one instant: its centre and its turn since the start.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct Pose3dSample {
    pub time_s: Real,
    /// The centre of gravity (m).
    pub center: [Real; 3],
    /// The rotation from the starting orientation, in the tank's frame: its axis (right-handed)
    /// times its angle (degrees).
    pub rotation_vector_deg: [Real; 3],
}

/// What a free object did over a 3D run (since 0.4.16).
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct FreeBody3dReport {
    /// The object's density (kg/m^3) and mass (kg).
    pub density: Real,
    pub mass_kg: Real,
    /// The centre of gravity at the end (m) and how far it moved from the start (m).
    pub center: [Real; 3],
    pub displacement: [Real; 3],
    /// The orientation at the end, as the scene's `object.orientation_deg` (`[roll, pitch,
    /// yaw]`, degrees, about the fixed x, y and z axes in that order).
    pub orientation_deg: [Real; 3],
    /// The rotation from the start (axis times angle, degrees, tank's frame).
    pub rotation_vector_deg: [Real; 3],
    /// The velocity of the centre of gravity (m/s) and the angular velocity (rad/s, tank's
    /// frame) at the end.
    pub velocity: [Real; 3],
    pub angular_velocity_rad_s: [Real; 3],
    /// The pose after every step.
    pub track: Vec<Pose3dSample>,
}

/// The free object's state.
#[derive(Debug, Clone)]
pub struct FreeBody3d {
    density: Real,
    mass: Real,
    added_mass: Real,
    /// Principal moments of inertia along the body's own axes (kg m^2).
    inertia_body: Vec3,
    /// Their added share's (`rho_f / rho_s` of them).
    added_inertia_body: Vec3,
    start: Pose3d,
    orientation: DQuat,
    /// The centre of gravity's velocity (m/s) and the angular velocity (rad/s), tank's frame.
    pub velocity: Vec3,
    pub omega: Vec3,
    acceleration: Vec3,
    alpha: Vec3,
    track: Vec<Pose3dSample>,
}

impl FreeBody3d {
    /// At rest at the object's pose, in water of `fluid_density`.
    pub fn new(object: &Object3d, fluid_density: Real) -> FreeBody3d {
        let (volume, unit) = (object.shape.volume(), object.shape.unit_inertia());
        FreeBody3d {
            density: object.density,
            mass: object.density * volume,
            added_mass: fluid_density * volume,
            inertia_body: unit * object.density,
            added_inertia_body: unit * fluid_density,
            start: object.pose,
            orientation: DQuat::from_mat3(&object.pose.rotation).normalize(),
            velocity: Vec3::ZERO,
            omega: Vec3::ZERO,
            acceleration: Vec3::ZERO,
            alpha: Vec3::ZERO,
            track: vec![Pose3dSample {
                time_s: 0.0,
                center: object.pose.origin.to_array(),
                rotation_vector_deg: [0.0; 3],
            }],
        }
    }

    /// The body's velocity at the tank point `x` (m/s), the object at `pose`.
    pub fn velocity_at(&self, pose: &Pose3d, x: Vec3) -> Vec3 {
        self.velocity + self.omega.cross(x - pose.origin)
    }

    /// The rigid acceleration of the tank point `x` over the last step (m/s^2):
    /// `a + alpha x r + omega x (omega x r)`. Inside the body the grid's water moves with it,
    /// and the forcing's load adds back what that takes.
    pub fn acceleration_at(&self, pose: &Pose3d, x: Vec3) -> Vec3 {
        let r = x - pose.origin;
        self.acceleration + self.alpha.cross(r) + self.omega.cross(self.omega.cross(r))
    }

    /// The fastest speed of any point of the body (m/s), its reach from the centre `reach`.
    pub fn fastest_speed(&self, reach: Real) -> Real {
        self.velocity.length() + self.omega.length() * reach
    }

    /// Moves the object's pose over `dt` at the current velocities (the pose the flow step
    /// will see): the centre along the velocity, the orientation turned by `omega dt` about
    /// the tank's axes.
    pub fn drift(&mut self, object: &mut Object3d, dt: Real) {
        object.pose.origin += self.velocity * dt;
        self.orientation = (DQuat::from_scaled_axis(self.omega * dt) * self.orientation).normalize();
        object.pose.rotation = Mat3::from_quat(self.orientation);
    }

    /// The inertia tensor of `principal` in the tank's frame, `R diag(principal) R^T`.
    fn in_tank(&self, principal: Vec3) -> Mat3 {
        let r = Mat3::from_quat(self.orientation);
        r * Mat3::from_diagonal(principal) * r.transpose()
    }

    /// Updates the velocities from the fluid's load over the last step (force N, moment about
    /// the centre of gravity N m, tank's frame), with the added-mass correction.
    pub fn kick(&mut self, force: Vec3, moment: Vec3, dt: Real) {
        let a = (force + self.acceleration * self.added_mass) / (self.mass + self.added_mass);
        let (inertia, added) = (
            self.in_tank(self.inertia_body),
            self.in_tank(self.added_inertia_body),
        );
        let gyroscopic = self.omega.cross(inertia * self.omega);
        let alpha = (inertia + added).inverse() * (moment - gyroscopic + added * self.alpha);
        self.velocity += a * dt;
        self.omega += alpha * dt;
        self.acceleration = a;
        self.alpha = alpha;
    }

    /// The rotation from the start, as its axis times its angle (degrees).
    fn rotation_vector_deg(&self) -> [Real; 3] {
        let start = DQuat::from_mat3(&self.start.rotation).normalize();
        let turn = self.orientation * start.inverse();
        // The shorter way round: q and -q are the same turn.
        let turn = if turn.w < 0.0 { -turn } else { turn };
        // The angle from the sine and cosine of its half together, exact for the smallest turns
        // (an arccosine of `w` loses every turn below about 1e-8 rad).
        let axis = Vec3::new(turn.x, turn.y, turn.z);
        let sine = axis.length();
        if sine == 0.0 {
            return [0.0; 3];
        }
        let angle = 2.0 * sine.atan2(turn.w);
        (axis * (angle.to_degrees() / sine)).to_array()
    }

    /// Records the pose at `time_s`, the object at `pose`.
    pub fn record(&mut self, time_s: Real, pose: &Pose3d) {
        self.track.push(Pose3dSample {
            time_s,
            center: pose.origin.to_array(),
            rotation_vector_deg: self.rotation_vector_deg(),
        });
    }

    /// The run's account of the body, the object at `pose` at the end.
    pub fn report(&self, pose: &Pose3d) -> FreeBody3dReport {
        FreeBody3dReport {
            density: self.density,
            mass_kg: self.mass,
            center: pose.origin.to_array(),
            displacement: (pose.origin - self.start.origin).to_array(),
            orientation_deg: rpy_deg(&pose.rotation),
            rotation_vector_deg: self.rotation_vector_deg(),
            velocity: self.velocity.to_array(),
            angular_velocity_rad_s: self.omega.to_array(),
            track: self.track.clone(),
        }
    }
}

/// `[roll, pitch, yaw]` (degrees) of a rotation, the inverse of [`crate::units::rotation_rpy`]
/// (`Rz(yaw) Ry(pitch) Rx(roll)`), the pitch within +-90 degrees.
pub fn rpy_deg(r: &Mat3) -> [Real; 3] {
    // Column-major: r.x_axis is the first column, so r.x_axis.z is the element (2, 0).
    let pitch = (-r.x_axis.z).clamp(-1.0, 1.0).asin();
    let (roll, yaw) = if r.x_axis.z.abs() < 1.0 - 1e-12 {
        (r.y_axis.z.atan2(r.z_axis.z), r.x_axis.y.atan2(r.x_axis.x))
    } else {
        // Gimbal lock: only roll - yaw (or roll + yaw) is defined; put it all in the roll.
        ((-r.z_axis.y).atan2(r.y_axis.y), 0.0)
    };
    [roll, pitch, yaw].map(Real::to_degrees)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::spec3d::Motion3d;
    use crate::shape3d::Shape3d;
    use crate::units::rotation_rpy;

    fn body(shape: Shape3d, density: Real, rpy: [Real; 3]) -> (FreeBody3d, Object3d) {
        let object = Object3d {
            shape,
            pose: Pose3d {
                origin: Vec3::new(0.3, 0.3, 0.3),
                rotation: rotation_rpy(rpy),
            },
            motion: Motion3d::Free,
            density,
            cells_per_edge: 4,
        };
        (FreeBody3d::new(&object, 1000.0), object)
    }

    /// The orientation's angles come back from the matrix they make, away from and at the
    /// gimbal lock (where the matrix, not the angles, must come back).
    #[test]
    fn roll_pitch_and_yaw_come_back_from_their_rotation() {
        for rpy in [[10.0, -20.0, 30.0], [-170.0, 80.0, 5.0], [0.0, 0.0, -90.0]] {
            let back = rpy_deg(&rotation_rpy(rpy.map(Real::to_radians)));
            assert!(
                (0..3).all(|k| (back[k] - rpy[k]).abs() < 1e-9),
                "{rpy:?} -> {back:?}"
            );
        }
        let locked = rotation_rpy([0.3, std::f64::consts::FRAC_PI_2, 0.5]);
        let again = rotation_rpy(rpy_deg(&locked).map(Real::to_radians));
        assert!((locked - again).abs_diff_eq(Mat3::ZERO, 1e-9), "{locked} {again}");
    }

    /// A steady load gives the steady accelerations `F / m` and `I^-1 M`: the added-mass
    /// correction's lag dies away geometrically (factor `m_a / (m + m_a)` a step).
    #[test]
    fn a_steady_load_gives_newtons_and_eulers_accelerations() {
        let shape = Shape3d::Box {
            half: Vec3::new(0.1, 0.05, 0.08),
        };
        let (mut b, mut o) = body(shape, 300.0, [0.0; 3]);
        let (f, m, dt) = (Vec3::new(0.2, -0.1, 0.05), Vec3::new(0.0, 0.0, 1e-4), 1e-3);
        for _ in 0..200 {
            b.drift(&mut o, dt);
            b.kick(f, m, dt);
        }
        let want = f / b.mass;
        assert!((b.acceleration - want).length() < 1e-9 * want.length(), "{} {want}", b.acceleration);
        // About its own z axis (a principal one, still aligned: the turn is about z).
        let alpha_want = 1e-4 / b.inertia_body.z;
        assert!((b.alpha.z - alpha_want).abs() < 1e-6 * alpha_want, "{} {alpha_want}", b.alpha);
        assert!(b.alpha.x.abs() + b.alpha.y.abs() < 1e-12 * alpha_want);
    }

    /// With no load a tumbling brick keeps its angular momentum `I omega` (tank's frame) and
    /// its kinetic energy, to the integrator's first order in the step: the gyroscopic term's
    /// sign and the tensor's turning are what keep them. The step is halved and the drift must
    /// halve with it.
    #[test]
    fn a_tumbling_brick_keeps_its_angular_momentum() {
        let drift = |dt: Real| {
            let shape = Shape3d::Box {
                half: Vec3::new(0.1, 0.04, 0.02),
            };
            // A dense brick: the added inertia's damping is a small share.
            let (mut b, mut o) = body(shape, 1e5, [0.2, 0.1, -0.3]);
            b.omega = Vec3::new(0.3, 2.0, 0.4);
            let momentum = |b: &FreeBody3d| b.in_tank(b.inertia_body) * b.omega;
            let energy = |b: &FreeBody3d| 0.5 * b.omega.dot(b.in_tank(b.inertia_body) * b.omega);
            let (l0, e0) = (momentum(&b), energy(&b));
            let steps = (1.0 / dt).round() as usize;
            for _ in 0..steps {
                b.drift(&mut o, dt);
                b.kick(Vec3::ZERO, Vec3::ZERO, dt);
            }
            assert!(o.pose.rotation.determinant() > 1.0 - 1e-12);
            (
                (momentum(&b) - l0).length() / l0.length(),
                (energy(&b) - e0).abs() / e0,
            )
        };
        let (l1, e1) = drift(2e-3);
        let (l2, e2) = drift(1e-3);
        println!("angular momentum drift {l1:.2e} -> {l2:.2e}, energy {e1:.2e} -> {e2:.2e}");
        assert!(l1 < 5e-3 && e1 < 5e-3, "{l1} {e1}");
        assert!(l2 < 0.6 * l1 && e2 < 0.6 * e1, "{l1} {l2} {e1} {e2}");
    }

    /// The rotation vector reports the turn since the start, whatever the starting
    /// orientation; a body turning about z at 1 rad/s for 0.5 s has turned 28.6 degrees.
    #[test]
    fn the_rotation_vector_is_the_turn_since_the_start() {
        let shape = Shape3d::Sphere { radius: 0.05 };
        let (mut b, mut o) = body(shape, 1e5, [0.5, -0.4, 1.0]);
        b.omega = Vec3::Z;
        for _ in 0..500 {
            b.drift(&mut o, 1e-3);
        }
        b.record(0.5, &o.pose);
        let r = b.report(&o.pose);
        let want = 0.5_f64.to_degrees();
        assert!(
            r.rotation_vector_deg[0].abs() < 1e-9
                && r.rotation_vector_deg[1].abs() < 1e-9
                && (r.rotation_vector_deg[2] - want).abs() < 1e-9,
            "{:?}",
            r.rotation_vector_deg
        );
        assert_eq!(r.track.len(), 2);
    }
}
