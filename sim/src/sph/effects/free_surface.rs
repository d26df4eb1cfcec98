//! Free-surface handling (thesis chapter 6, dipping): water that fills only part of the tank.
//!
//! - The start is hydrostatic, in the form the discrete equations hold in balance: the
//!   symmetric pressure term with equal particle masses is the gradient of `p / rho^2`, so each
//!   particle at depth `d` starts at the density where `p(rho) / rho^2 = g d / rho0` (the
//!   pressure `rho0 g d` to within `3 g d / c0^2`, under 1.5% at the automatic sound speed).
//!   With the well-balanced gravity of [`super::Gravity`] and the walls' matching mirror this is
//!   an equilibrium of the discrete equations: the water does not fall and ring at the start.
//! - Particle shifting is switched off in the surface layer, where the particle concentration
//!   drops (kernel sum `sum_j V_j W_ij` under [`SURFACE_KERNEL_SUM`]): shifting down the
//!   concentration gradient would push surface particles out into the air (Lind et al. 2012
//!   restrict it to the tangent plane there; dropping it is the simple, conservative choice).
//! - The delta-SPH diffusion acts on the density minus its hydrostatic part (Antuono et al.
//!   2012), which `continuity` does whenever `Params::gravity` is non-zero.
//!
//! The free surface itself needs no condition: with no particles beyond it the pressure there
//! is zero, which is the atmosphere's gauge pressure.

use super::{Effect, World};
use crate::scene::Water;
use crate::units::{Real, Vec2};

/// Kernel sum below which a particle is in the surface layer (1 inside the water, about 0.5 on
/// a flat surface).
pub const SURFACE_KERNEL_SUM: Real = 0.9;

pub struct FreeSurface {
    water: Water,
}

impl FreeSurface {
    pub fn new(water: Water) -> Self {
        Self { water }
    }
}

/// The density `rho` with `(p(rho) - p_b) / rho^2 = q` (Newton's method from `rho0`).
fn balanced_density(eos: &crate::sph::physics::Tait, q: Real) -> Real {
    let mut rho = eos.rho0;
    for _ in 0..20 {
        let p = eos.pressure(rho) - eos.background;
        let f = p / (rho * rho) - q;
        // dp/drho = c0^2 (rho / rho0)^(gamma - 1)
        let dp = eos.c0 * eos.c0 * (rho / eos.rho0).powf(eos.gamma - 1.0);
        let df = dp / (rho * rho) - 2.0 * p / (rho * rho * rho);
        let step = f / df;
        rho -= step;
        if step.abs() < 1e-12 * eos.rho0 {
            break;
        }
    }
    rho
}

/// `kappa = sum_j V (y_j - y_i)^2 / r (-dW/dr)`: what the SPH gradient of the field `p = y`
/// gives on a square lattice of the initial spacing instead of 1 (0.974 for the Wendland C2
/// kernel at `h = 1.3 dx`). It is the method's zeroth-order (lattice) error, independent of
/// the resolution at a fixed `h / dx`.
pub fn lattice_gradient_factor(prm: &crate::sph::physics::Params) -> Real {
    let (k, dx) = (prm.kernel, prm.spacing);
    let n = (k.support() / dx).ceil() as i64;
    let mut sum = 0.0;
    for i in -n..=n {
        for j in -n..=n {
            let r = dx * ((i * i + j * j) as Real).sqrt();
            if r > 0.0 {
                let dy = dx * j as Real;
                sum += dx * dx * dy * dy / r * (-k.dw_dr(r));
            }
        }
    }
    sum
}

impl Effect for FreeSurface {
    fn name(&self) -> &'static str {
        "free_surface"
    }

    fn start(&mut self, w: &mut World) {
        let g = w.prm.gravity.length();
        let eos = w.prm.eos;
        let f = &mut *w.fluid;
        for (rho, x) in f.rho.iter_mut().zip(&f.pos) {
            *rho = balanced_density(&eos, g * self.water.depth(*x) / eos.rho0);
        }
        for (p, r) in f.pressure.iter_mut().zip(&f.rho) {
            *p = eos.pressure(*r);
        }
    }

    fn after_density(&mut self, w: &mut World) {
        let f = &mut *w.fluid;
        for (dir, sum) in f.shift_dir.iter_mut().zip(&f.kernel_sum) {
            if *sum < SURFACE_KERNEL_SUM {
                *dir = Vec2::ZERO;
            }
        }
    }
}
