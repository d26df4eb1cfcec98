//! Particle shifting (Lind et al. 2012; in the form of Sun et al. 2017, delta+-SPH): every step
//! each fluid particle moves a little down the gradient of particle concentration,
//!
//! `dr_i = -4 h U dt sum_j V_j (1 + R (W_ij / W(dx))^n) grad_i W_ij`,  `R = 0.2`, `n = 4`,
//!
//! with `U` the largest flow speed, so that particles stay evenly spread where the flow shears
//! and stretches them. Without it the particles behind a moving finger clump and open voids and
//! the pressure on the object turns noisy. Solid particles count in the concentration, so no
//! particle is shifted into a wall. The shift is capped at a tenth of a spacing per step.

use crate::fluid::Fluid;
use crate::units::{Real, Vec2};

const R: Real = 0.2;
const CAP: Real = 0.1;

/// The anti-clumping weight `1 + R (W / W(dx))^4` of one neighbour.
#[inline]
pub fn weight(w: Real, w_dx: Real) -> Real {
    let q = w / w_dx;
    1.0 + R * q * q * q * q
}

/// Moves every fluid particle by its shift for a step of `dt` at largest speed `u_max`.
pub fn shift(fluid: &mut Fluid, h: Real, spacing: Real, u_max: Real, dt: Real) {
    let d = 4.0 * h * u_max * dt;
    let cap = CAP * spacing;
    for (x, g) in fluid.pos.iter_mut().zip(&fluid.shift_dir) {
        let mut dr: Vec2 = -*g * d;
        let len = dr.length();
        if len > cap {
            dr *= cap / len;
        }
        *x += dr;
    }
}
