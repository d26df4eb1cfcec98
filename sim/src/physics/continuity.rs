//! The continuity equation (thesis eq. 6.1) with delta-SPH density diffusion:
//!
//! `drho_i/dt = rho_i sum_j V_j (v_i - v_j) . grad_i W_ij
//!            + delta h c0 sum_j psi_ji . grad_i W_ij V_j`,
//! `psi_ji = 2 (rho_j - rho_i) (x_j - x_i) / (r^2 + eta^2)` over fluid neighbours only
//! (Molteni & Colagrossi 2009), which damps the high-frequency density noise of plain WCSPH.
//! Solid neighbours enter the first sum with their prescribed velocity and their volume
//! (Adami et al. 2012). Under gravity the diffusion acts on the density minus its hydrostatic
//! part, `rho_j - rho_i - rho0 g . x_ji / c0^2` (Antuono et al. 2012), so that it does not
//! slowly flatten the hydrostatic density profile; without gravity the correction is zero.

use super::{Params, CHUNK};
use crate::bodies::Solids;
use crate::fluid::Fluid;
use crate::neighbors::Grid;
use crate::units::Vec2;
use rayon::prelude::*;

/// Writes `fluid.drho` from the current positions and velocities, and `fluid.shift_dir`, the
/// concentration gradient the particle shifting needs (see [`super::shifting`]), which runs
/// over the same neighbours, and `fluid.kernel_sum`, which tells the surface layer apart.
pub fn density_rate(fluid: &mut Fluid, solids: &Solids, grid: &Grid, prm: &Params) {
    let k = prm.kernel;
    let support = k.support();
    let eta2 = prm.eta2();
    let diffusion = prm.delta * k.h() * prm.eos.c0;
    let w_dx = k.w(prm.spacing);
    // d rho / d (g . x) of water at rest, rho0 / c0^2; the term vanishes without gravity.
    let hydrostatic = prm.eos.rho0 / (prm.eos.c0 * prm.eos.c0);
    let g = prm.gravity;
    let w0 = k.w(0.0);
    // With mirrored walls the image, of volume rho0 V_w / rho_i, approaches at 2 (v_i - v_w);
    // see `boundary`.
    let mirror = prm.mirror_walls;
    let (pos, vel, rho, m) = (&fluid.pos, &fluid.vel, &fluid.rho, fluid.mass);
    fluid
        .drho
        .par_iter_mut()
        .zip(fluid.shift_dir.par_iter_mut())
        .zip(fluid.kernel_sum.par_iter_mut())
        .enumerate()
        .with_min_len(CHUNK)
        .for_each(|(i, ((out, grad_c), sum))| {
            let (xi, vi, rhoi) = (pos[i], vel[i], rho[i]);
            let mut div = 0.0;
            let mut diff = 0.0;
            let mut gc = Vec2::ZERO;
            let mut ws = w0 * m / rhoi;
            let wall_rate = if mirror {
                2.0 * prm.eos.rho0 / rhoi
            } else {
                1.0
            };
            grid.for_each_fluid(xi, pos, support, |j, xij, r| {
                if j == i {
                    return;
                }
                let dw = k.dw_dr(r);
                let grad = xij * (dw / r);
                let vj = m / rho[j];
                let wij = k.w(r);
                div += vj * (vi - vel[j]).dot(grad);
                // x_ji . grad_i W = -dW/dr r; the hydrostatic difference rho0 g . x_ji / c0^2.
                let drho = rho[j] - rhoi + hydrostatic * g.dot(xij);
                diff += 2.0 * drho * (-dw * r) / (r * r + eta2) * vj;
                gc += grad * (vj * super::shifting::weight(wij, w_dx));
                ws += vj * wij;
            });
            grid.for_each_solid(xi, &solids.pos, support, |w, xiw, r| {
                if r <= 0.0 {
                    return;
                }
                let grad = k.grad(xiw, r);
                let wiw = k.w(r);
                div += wall_rate * solids.volume[w] * (vi - solids.vel[w]).dot(grad);
                gc += grad * (solids.volume[w] * super::shifting::weight(wiw, w_dx));
                ws += solids.volume[w] * wiw;
            });
            *out = rhoi * div + diffusion * diff;
            *grad_c = gc;
            *sum = ws;
        });
}
