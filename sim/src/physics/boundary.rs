//! The solid boundary as a fluid particle sees it: the pressure of a solid particle `w` in its
//! interaction with fluid particle `i` is `i`'s own, corrected for the body force and for the
//! solid's acceleration (the Neumann condition `dp/dn = rho (g - a_w) . n` of Adami, Hu & Adams
//! 2012, eq. 27, applied pair by pair instead of averaged over the wall's neighbourhood):
//!
//! `p_w = max(p_i + rho_i (g - a_w) . (x_w - x_i), p_floor)`,  `rho_w = rho_i`,
//!
//! with `p_floor = 0` under a free surface (a wall above the water carries no suction) and no
//! floor otherwise.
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
    let p_w = p_i + rho_i * (prm.gravity - a_w).dot(xwi);
    (p_w.max(prm.wall_pressure_floor), rho_i)
}
