//! The momentum equation (thesis eq. 6.2, 6.10) in its symmetric, momentum-conserving form
//! with Monaghan's (1992) artificial viscosity:
//!
//! `dv_i/dt = - sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij`
//! (gravity and laminar viscosity are added by their effects, `crate::effects`),
//! `Pi_ij = -alpha c0 h (v_ij . x_ij) / (rho_ij (r^2 + eta^2))` when `v_ij . x_ij < 0`, else 0.
//!
//! Solid particles enter with mass `rho_w V_w` and the pressure of [`mirrored_state`]. The force the
//! fluid exerts on a solid particle is the exact opposite of what that particle exerts on the
//! fluid (the same pair term, evaluated the same way), so momentum is exchanged, never made.

use super::boundary::mirrored_state;
use super::{Params, CHUNK};
use crate::bodies::Solids;
use crate::fluid::Fluid;
use crate::neighbors::Grid;
use crate::units::{Real, Vec2};
use rayon::prelude::*;

/// The scalar pair coefficient `p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij` for particles `i`, `j`
/// with `x_ij = x_i - x_j`.
#[inline]
fn pair_term(
    prm: &Params,
    (pi, rhoi, vi): (Real, Real, Vec2),
    (pj, rhoj, vj): (Real, Real, Vec2),
    xij: Vec2,
    r: Real,
) -> Real {
    let mut c = pi / (rhoi * rhoi) + pj / (rhoj * rhoj);
    let vx = (vi - vj).dot(xij);
    if vx < 0.0 {
        let h = prm.kernel.h();
        let mu = h * vx / (r * r + prm.eta2());
        c += -prm.alpha * prm.eos.c0 * mu / (0.5 * (rhoi + rhoj));
    }
    c
}

/// Writes `fluid.acc`.
pub fn fluid_accelerations(fluid: &mut Fluid, solids: &Solids, grid: &Grid, prm: &Params) {
    let k = prm.kernel;
    let support = k.support();
    let m = fluid.mass;
    let (pos, vel, rho, p) = (&fluid.pos, &fluid.vel, &fluid.rho, &fluid.pressure);
    fluid
        .acc
        .par_iter_mut()
        .enumerate()
        .with_min_len(CHUNK)
        .for_each(|(i, out)| {
            let me = (p[i], rho[i], vel[i]);
            let mut a = Vec2::ZERO;
            grid.for_each_fluid(pos[i], pos, support, |j, xij, r| {
                if j == i {
                    return;
                }
                let c = pair_term(prm, me, (p[j], rho[j], vel[j]), xij, r);
                a -= k.grad(xij, r) * (m * c);
            });
            grid.for_each_solid(pos[i], &solids.pos, support, |w, xiw, r| {
                a -= solid_pair(prm, me, solids, w, xiw, r, 0.0);
            });
            *out = a;
        });
}

/// Acceleration of a fluid particle (state `me`) due to solid particle `w`, `x_iw = x_i - x_w`,
/// with `offset` subtracted from both pressures (0 for the dynamics).
#[inline]
fn solid_pair(
    prm: &Params,
    me: (Real, Real, Vec2),
    solids: &Solids,
    w: usize,
    xiw: Vec2,
    r: Real,
    offset: Real,
) -> Vec2 {
    if r <= 0.0 {
        return Vec2::ZERO;
    }
    let (p_w, rho_w) = mirrored_state(prm, me.0, me.1, solids.acc[w], -xiw);
    let m_w = if prm.mirror_walls {
        prm.eos.rho0
    } else {
        rho_w
    } * solids.volume[w];
    let c = pair_term(
        prm,
        (me.0 - offset, me.1, me.2),
        (p_w - offset, rho_w, solids.vel[w]),
        xiw,
        r,
    );
    prm.kernel.grad(xiw, r) * (m_w * c)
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
/// each, the reaction to [`fluid_accelerations`]'s solid terms.
pub fn solid_forces(
    solids: &mut Solids,
    which: std::ops::Range<usize>,
    fluid: &Fluid,
    grid: &Grid,
    prm: &Params,
    gauge: Gauge,
) {
    let support = prm.kernel.support();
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
                let me = (fluid.pressure[i], fluid.rho[i], fluid.vel[i]);
                // The same expression the fluid side evaluates, with x_iw = -x_wi.
                f += solid_pair(prm, me, s, w, -xwi, r, offset) * m;
            });
            *out = f;
        });
    solids.force = force;
}
