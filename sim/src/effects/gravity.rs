//! Gravity on the fluid, present only with a free surface (SPEC section 2). In a full tank the
//! fluid's weight is balanced by a hydrostatic pressure that exerts only buoyancy, and buoyancy
//! cancels a suspended object's weight, so the effect is left out.

use super::{Effect, World};
use crate::units::{Real, Vec2};
use rayon::prelude::*;

/// Standard gravity (m/s^2).
pub const G: Real = 9.81;

/// `dv_i/dt += g`, `g = (0, -9.81)` m/s^2. The solid boundary's mirrored pressure carries the
/// matching hydrostatic gradient through `Params::gravity` (Adami et al. 2012, eq. 27).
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
        let g = Gravity::acceleration();
        w.fluid.acc.par_iter_mut().for_each(|a| *a += g);
    }
}
