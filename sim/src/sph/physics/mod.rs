//! The weakly compressible SPH equations, one file per job: the equation of state, the
//! continuity equation with density diffusion, the solid boundary, the momentum equation, the
//! one pass over the neighbours that evaluates them together, and the time-step limits. Each function is a parallel gather over particles (no scatter), so
//! results do not depend on the number of threads.

mod boundary;
mod continuity;
mod eos;
mod interaction;
mod momentum;
pub mod shifting;
mod timestep;

pub use eos::{driven_speed, Tait};
pub use interaction::{accelerations, density_rate};
pub use momentum::{solid_forces, Gauge};
pub use timestep::stable_time_step;

use crate::sph::kernel::Kernel;
use crate::units::{Real, Vec2};

/// Constants of one run's equations.
#[derive(Debug, Clone, Copy)]
pub struct Params {
    pub kernel: Kernel,
    pub eos: Tait,
    /// Mass of a fluid particle (kg per metre).
    pub fluid_mass: Real,
    /// Monaghan artificial viscosity alpha.
    pub alpha: Real,
    /// delta-SPH coefficient.
    pub delta: Real,
    /// Gravity (m/s^2) in the hydrostatic pressure: the solid boundary's mirrored pressure,
    /// the hydrostatic start and the surface-pressure sampling; zero unless gravity is an
    /// active effect.
    pub gravity: Vec2,
    /// The body force the gravity effect applies, `kappa g` (well-balanced: see
    /// `effects::gravity`); zero without gravity.
    pub balanced_gravity: Vec2,
    /// Initial particle spacing (m).
    pub spacing: Real,
    /// The solid boundary in its well-balanced mirror form (with a free surface, under gravity;
    /// see `boundary`): a solid particle is the mirror image of the fluid particle that looks
    /// at it in mass, pressure and velocity, so that still water under gravity is an exact
    /// discrete equilibrium and the wall terms conserve energy. `false` keeps the form the
    /// immersed scenes, their datasets and accuracy studies were made with.
    pub mirror_walls: bool,
}

impl Params {
    /// Regularisation `eta^2 = 0.01 h^2` of `1 / r^2` terms (thesis eq. 6.11).
    #[inline]
    pub fn eta2(&self) -> Real {
        0.01 * self.kernel.h() * self.kernel.h()
    }
}

/// Parallel chunk length: large enough to amortise scheduling, small enough to balance.
pub const CHUNK: usize = 256;
