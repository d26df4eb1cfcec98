//! The momentum equation (thesis eq. 6.2, 6.10) in its symmetric, momentum-conserving form
//! with Monaghan's (1992) artificial viscosity:
//!
//! `dv_i/dt = - sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij`
//! (gravity and laminar viscosity are added by their effects, `crate::sph::effects`),
//! `Pi_ij = -alpha c0 h (v_ij . x_ij) / (rho_ij (r^2 + eta^2))` when `v_ij . x_ij < 0`, else 0.
//!
//! Solid particles enter with mass `rho_w V_w` and the pressure of [`mirrored_state`]. The force the
//! fluid exerts on a solid particle is the exact opposite of what that particle exerts on the
//! fluid (the same pair term, evaluated the same way), so momentum is exchanged, never made.

use super::boundary::mirrored_state;
use super::interaction::Pair;
use super::{Params, CHUNK};
use crate::sph::bodies::Solids;
use crate::sph::fluid::Fluid;
use crate::sph::neighbors::Grid;
use crate::units::{Real, Vec2};
use rayon::prelude::*;

/// The scalar pair coefficient `p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij` for particles `i`, `j`
/// of `pair`, each given as `(p / rho^2, rho, v)`. The viscosity's switch is taken without a
/// branch (`min(v_ij . x_ij, 0)`): approaching and receding pairs are mixed at random, and a
/// branch on them was mispredicted about half the time.
#[inline]
pub(super) fn pair_term(
    prm: &Params,
    (pti, rhoi, vi): (Real, Real, Vec2),
    (ptj, rhoj, vj): (Real, Real, Vec2),
    pair: &Pair,
) -> Real {
    let vx = (vi - vj).dot(pair.xij).min(0.0);
    let mu = prm.kernel.h() * vx * pair.inv_r2;
    pti + ptj - prm.alpha * prm.eos.c0 * mu / (0.5 * (rhoi + rhoj))
}

/// Acceleration of a fluid particle (state `me`, `(p, rho, v)`) due to solid particle `w` of
/// `pair` (`x_iw = x_i - x_w`), with `offset` subtracted from both pressures (0 for the
/// dynamics).
#[inline]
pub(super) fn solid_pair(
    prm: &Params,
    me: (Real, Real, Vec2),
    solids: &Solids,
    w: usize,
    pair: &Pair,
    offset: Real,
) -> Vec2 {
    let (p_w, rho_w) = mirrored_state(prm, me.0, me.1, solids.acc[w], -pair.xij);
    let m_w = if prm.mirror_walls {
        prm.eos.rho0
    } else {
        rho_w
    } * solids.volume[w];
    let c = pair_term(
        prm,
        ((me.0 - offset) / (me.1 * me.1), me.1, me.2),
        ((p_w - offset) / (rho_w * rho_w), rho_w, solids.vel[w]),
        &pair,
    );
    pair.grad * (m_w * c)
}

/// How solid forces are reported.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Gauge {
    /// The exact reaction of what the fluid feels, background pressure included.
    Absolute,
    /// The physical load: the background pressure, which has no net effect on a closed body,
    /// removed.
    Relative,
}

/// Writes `solids.force` for the particles in `which`: the force (N/m) the fluid exerts on
/// each, the reaction to the solid terms of [`super::interaction::interact`].
pub fn solid_forces(
    solids: &mut Solids,
    which: std::ops::Range<usize>,
    fluid: &Fluid,
    grid: &Grid,
    prm: &Params,
    gauge: Gauge,
) {
    let support = prm.kernel.support();
    let eta2 = prm.eta2();
    let m = fluid.mass;
    let offset = match gauge {
        Gauge::Absolute => 0.0,
        Gauge::Relative => prm.eos.background,
    };
    let mut force = std::mem::take(&mut solids.force);
    let s: &Solids = solids;
    force[which.clone()]
        .par_iter_mut()
        .enumerate()
        .with_min_len(CHUNK)
        .for_each(|(k, out)| {
            let w = which.start + k;
            let mut f = Vec2::ZERO;
            grid.for_each_fluid(s.pos[w], &fluid.pos, support, |i, xwi, r| {
                if r <= 0.0 {
                    return;
                }
                let me = (fluid.pressure[i], fluid.rho[i], fluid.vel[i]);
                // The same expression the fluid side evaluates, with x_iw = -x_wi.
                let pair = Pair::new(&prm.kernel, eta2, -xwi, r);
                f += solid_pair(prm, me, s, w, &pair, offset) * m;
            });
            *out = f;
        });
    solids.force = force;
}
