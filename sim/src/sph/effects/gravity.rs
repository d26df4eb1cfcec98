//! Gravity on the fluid, present only with a free surface (contract section 2). In a full tank the
//! fluid's weight is balanced by a hydrostatic pressure that exerts only buoyancy, and buoyancy
//! cancels a suspended object's weight, so the effect is left out.

use super::{Effect, World};
use crate::units::{Real, Vec2};
use rayon::prelude::*;

/// Standard gravity (m/s^2).
pub const G: Real = 9.81;

/// `dv_i/dt += kappa g`, `g = (0, -9.81)` m/s^2, with `kappa` the lattice factor of the SPH
/// pressure gradient (`effects::lattice_gradient_factor`, 0.974 at the default kernel and
/// smoothing): the discrete pressure gradient of the true hydrostatic field `rho g d` is
/// `kappa rho g`, so gravity is applied through the same factor and still water at the true
/// hydrostatic pressure is an exact equilibrium of the discrete equations (well-balanced, as in
/// shallow-water schemes). Without it the water settles to a pressure `1/kappa` too high and
/// the mismatch with the walls' mirrored gradient drives a spurious circulation along them. The
/// cost: a free fall 2.6% slow at the default settings. The solid boundary's mirrored pressure
/// carries the true gradient through `Params::gravity` (Adami et al. 2012, eq. 27).
pub struct Gravity;

impl Gravity {
    /// The acceleration it adds.
    pub fn acceleration() -> Vec2 {
        Vec2::new(0.0, -G)
    }
}

impl Effect for Gravity {
    fn name(&self) -> &'static str {
        "gravity"
    }

    fn accelerate_fluid(&mut self, w: &mut World) {
        let g = w.prm.balanced_gravity;
        w.fluid.acc.par_iter_mut().for_each(|a| *a += g);
    }
}
