//! The weakly compressible SPH equations, one file per job: the equation of state, the
//! continuity equation with density diffusion, the solid boundary, the momentum equation and
//! the time-step limits. Each function is a parallel gather over particles (no scatter), so
//! results do not depend on the number of threads.

mod boundary;
mod continuity;
mod eos;
mod momentum;
pub mod shifting;
mod timestep;

pub use continuity::density_rate;
pub use eos::Tait;
pub use momentum::{fluid_accelerations, solid_forces, Gauge};
pub use timestep::stable_time_step;

use crate::kernel::Kernel;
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
    /// Body acceleration on the fluid (m/s^2); zero unless gravity is an active effect.
    pub gravity: Vec2,
    /// Initial particle spacing (m).
    pub spacing: Real,
    /// Lowest pressure a solid particle's mirrored state may take (Pa): 0 with a free
    /// surface, where walls above the water would otherwise extrapolate the hydrostatic
    /// pressure into suction and pull the water up along them; `-inf` (no floor) otherwise.
    pub wall_pressure_floor: Real,
    /// Whether a solid particle's mirrored mass is `rho0 V_w` (under gravity) instead of
    /// `rho_i V_w`. The fluid's particles all have mass `rho0 V`, so water compressed by its own
    /// weight has volumes `m / rho < V`; walls of volume `V` would then outweigh the missing
    /// fluid in the pair sums and push the water off them in proportion to the depth.
    pub wall_mass_at_rest: bool,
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
