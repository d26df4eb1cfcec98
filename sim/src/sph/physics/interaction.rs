//! The particle interactions: the continuity equation's pass (density rate with its diffusion,
//! [`super::continuity`]; the shifting's concentration gradient; the kernel sum) and the
//! momentum equation's pass (pressure and artificial viscosity, [`super::momentum`]), each
//! over the fluid and the solid neighbours (the boundary of [`super::boundary`]) that
//! [`Pairs`] found once for the step.
//!
//! Every pair's kernel value and gradient come from one [`Pair`], with no division by `r`;
//! each particle's volume `m / rho_j` and pressure term `p_j / rho_j^2` are taken once per
//! pass instead of once per pair. The two passes stay two: the momentum equation needs the
//! pressure of the density the continuity equation has just advanced with the half-step
//! velocities (the staggered, symplectic pairing of density and velocity). Evaluating both in
//! one pass, as DualSPHysics's Verlet interaction does, needs either its three-level leapfrog or
//! a pressure one step behind; measured (0.3.6 development): one pass with the pressure of the
//! density predicted from the last rate, `rho^n + dt (drho/dt)^n`, was 1.3-1.5x faster on the
//! dam break but that run went unstable at 0.31 s (density 20% off at the lid, where the
//! two-pass run finishes its 0.5 s), and a trapezoidal correction at 0.08 s.

use super::continuity::Continuity;
use super::momentum::{pair_term, solid_pair};
use super::Params;
use crate::sph::bodies::Solids;
use crate::sph::fluid::Fluid;
use crate::sph::kernel::Kernel;
use crate::sph::neighbors::Pairs;
use crate::units::{Real, Vec2};
use rayon::prelude::*;

/// One pair as the pass finds it, shared by every equation: `x_ij = x_i - x_j`, `r = |x_ij| >
/// 0`, `dW/dr`, `grad_i W_ij`, `W_ij` and the regularised `1 / (r^2 + eta^2)`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Pair {
    pub xij: Vec2,
    pub r: Real,
    pub dw: Real,
    pub grad: Vec2,
    pub w: Real,
    pub inv_r2: Real,
}

impl Pair {
    #[inline]
    pub fn new(k: &Kernel, eta2: Real, xij: Vec2, r: Real) -> Pair {
        let (w, dw, dw_over_r) = k.pair_values(r);
        Pair {
            xij,
            r,
            dw,
            grad: xij * dw_over_r,
            w,
            inv_r2: 1.0 / (r * r + eta2),
        }
    }
}

/// Writes `fluid.drho`, `fluid.shift_dir` and `fluid.kernel_sum` from the current positions
/// (whose neighbours `pairs` holds), velocities and densities: the continuity equation's pass.
pub fn density_rate(fluid: &mut Fluid, solids: &Solids, pairs: &Pairs, prm: &Params) {
    let k = prm.kernel;
    let continuity = Continuity::new(prm);
    let eta2 = prm.eta2();
    let w0 = k.w(0.0);
    let m = fluid.mass;
    let (vel, rho) = (&fluid.vel, &fluid.rho);
    let volume: Vec<Real> = rho.par_iter().map(|r| m / r).collect();
    let out = pairs.map(|i, near| {
        let (vi, rhoi) = (vel[i], rho[i]);
        let mut s = continuity.start(w0 * volume[i]);
        for &(j, xij) in near.fluid {
            let (j, r) = (j as usize, xij.length_squared().sqrt());
            if r <= 0.0 {
                continue;
            }
            let pair = Pair::new(&k, eta2, xij, r);
            continuity.fluid_pair(&mut s, &pair, (rhoi, rho[j]), volume[j], vi - vel[j]);
        }
        for &(w, xiw) in near.solid {
            let (w, r) = (w as usize, xiw.length_squared().sqrt());
            if r <= 0.0 {
                continue;
            }
            let pair = Pair::new(&k, eta2, xiw, r);
            continuity.solid_pair(&mut s, &pair, rhoi, solids.volume[w], vi - solids.vel[w]);
        }
        (continuity.rate(&s, rhoi), s.concentration, s.kernel_sum)
    });
    for (i, (rate, concentration, sum)) in out.into_iter().enumerate() {
        fluid.drho[i] = rate;
        fluid.shift_dir[i] = concentration;
        fluid.kernel_sum[i] = sum;
    }
}

/// Writes `fluid.acc` (pressure and artificial viscosity only: the effects add theirs after)
/// from the current positions (whose neighbours `pairs` holds), velocities, densities and
/// pressures: the momentum equation's pass.
pub fn accelerations(fluid: &mut Fluid, solids: &Solids, pairs: &Pairs, prm: &Params) {
    let k = prm.kernel;
    let eta2 = prm.eta2();
    let m = fluid.mass;
    let (vel, rho, p) = (&fluid.vel, &fluid.rho, &fluid.pressure);
    let pressure_term: Vec<Real> = p.par_iter().zip(rho).map(|(p, r)| p / (r * r)).collect();
    fluid.acc = pairs.map(|i, near| {
        let (vi, rhoi) = (vel[i], rho[i]);
        let me = (pressure_term[i], rhoi, vi);
        let mut a = Vec2::ZERO;
        for &(j, xij) in near.fluid {
            let (j, r) = (j as usize, xij.length_squared().sqrt());
            if r <= 0.0 {
                continue;
            }
            let pair = Pair::new(&k, eta2, xij, r);
            let c = pair_term(prm, me, (pressure_term[j], rho[j], vel[j]), &pair);
            a -= pair.grad * (m * c);
        }
        let state = (p[i], rhoi, vi);
        for &(w, xiw) in near.solid {
            let r = xiw.length_squared().sqrt();
            if r <= 0.0 {
                continue;
            }
            let pair = Pair::new(&k, eta2, xiw, r);
            a -= solid_pair(prm, state, solids, w as usize, &pair, 0.0);
        }
        a
    });
}
