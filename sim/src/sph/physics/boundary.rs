//! The solid boundary as a fluid particle sees it: the pressure of a solid particle `w` in its
//! interaction with fluid particle `i` is `i`'s own, corrected for the body force and for the
//! solid's acceleration (the Neumann condition `dp/dn = rho (g - a_w) . n` of Adami, Hu & Adams
//! 2012, eq. 27, applied pair by pair instead of averaged over the wall's neighbourhood):
//!
//! `p_w = p_i + rho_i (g rho_i / rho0 - a_w) . (x_w - x_i)`,  `rho_w = rho_i`.
//!
//! The extra `rho_i / rho0` on gravity continues `p / rho^2` linearly, which is what the
//! symmetric pressure term with equal masses holds in balance at rest (see
//! `effects::free_surface`), so a wall under water is in the same equilibrium as the water
//! beside it; without gravity the formula is Adami's.
//!
//! With `Params::mirror_walls` (every free-surface scene) the solid particle is the fluid
//! particle's mirror image throughout: mass `rho0 V_w` like a fluid particle (water compressed
//! by its own weight has volumes `m / rho < V`, and walls of volume `V` would outweigh it and
//! push it off in proportion to the depth), velocity `2 v_w - v_i` in the continuity equation
//! (the rate at which the gap to the image closes), and `p_w >= 0` (a wall above the water
//! carries no suction). The mirrored velocity makes the wall's work on the fluid equal the
//! compression energy it stores; with the wall velocity alone the wall terms do twice the work
//! they store, and an odd-even density mode along walls grows from rounding when `c0` is high
//! (measured: a still tank at c0 = 28 m/s without density diffusion blows up within 0.1 s,
//! and with it drifts into a 5 cm/s circulation within 0.3 s; with the mirror it stays still).
//!
//! Taking the pressure from the interacting particle alone makes the boundary one-sided: a
//! finger only a few particles thick carries the high pressure on its closing side and the low
//! pressure behind it, instead of the blend of both that a neighbourhood average would give it,
//! which let the pressure leak through thin fingers.

use super::Params;
use crate::units::{Real, Vec2};

/// `(p_w, rho_w)` of a solid particle with acceleration `a_w` at `x_w - x_i = xwi`, as seen by
/// fluid particle `i` of pressure `p_i` and density `rho_i`.
#[inline]
pub fn mirrored_state(prm: &Params, p_i: Real, rho_i: Real, a_w: Vec2, xwi: Vec2) -> (Real, Real) {
    let p_w = p_i + rho_i * (prm.gravity * (rho_i / prm.eos.rho0) - a_w).dot(xwi);
    if prm.mirror_walls {
        (p_w.max(0.0), rho_i)
    } else {
        (p_w, rho_i)
    }
}
