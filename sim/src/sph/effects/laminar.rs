//! Laminar viscosity when the fluid has one (contract section 4), separate from the artificial
//! viscosity that stability needs. Morris, Fox & Zhu (1997), eq. 8, with `mu = rho nu`:
//!
//! `dv_i/dt += sum_j m_j nu (rho_i + rho_j) / (rho_i rho_j) (x_ij . grad_i W_ij) / (r^2 + eta^2) v_ij`.
//!
//! Solid particles enter with the mass `rho_i V_w` of the mirrored state and the mirrored
//! velocity `2 v_w - v_i` (no slip at the surface: the flow continued antisymmetrically into
//! the solid, Adami, Hu & Adams 2012 eq. 23, taken pair by pair like the pressure), so a pair
//! with a solid carries `2 (v_i - v_w)`. The object and the hand receive the exact reaction,
//! so the viscous drag is part of their loads. Explicit viscous diffusion needs `dt <= 0.125 h^2 / nu` (Morris et al.
//! 1997, eq. 11), which [`LaminarViscosity::time_step_limit`] adds to the CFL limits.

use super::{Effect, World};
use crate::sph::physics::{Params, CHUNK};
use crate::units::{Real, Vec2};
use rayon::prelude::*;

pub struct LaminarViscosity {
    /// Kinematic viscosity (m^2/s).
    nu: Real,
}

impl LaminarViscosity {
    pub fn new(nu: Real) -> Self {
        Self { nu }
    }
}

/// The pair factor `nu (rho_i + rho_j) / (rho_i rho_j) (x_ij . grad W) / (r^2 + eta^2)`
/// (per unit mass of `j`, 1/s per kg/m).
#[inline]
fn pair(prm: &Params, nu: Real, rho_i: Real, rho_j: Real, r: Real) -> Real {
    let x_dot_grad = r * prm.kernel.dw_dr(r);
    nu * (rho_i + rho_j) / (rho_i * rho_j) * x_dot_grad / (r * r + prm.eta2())
}

impl Effect for LaminarViscosity {
    fn name(&self) -> &'static str {
        "laminar_viscosity"
    }

    fn accelerate_fluid(&mut self, w: &mut World) {
        let (prm, nu) = (w.prm, self.nu);
        let support = prm.kernel.support();
        let solids = &*w.solids;
        let grid = w.grid;
        let f = &mut *w.fluid;
        let (pos, vel, rho, m) = (&f.pos, &f.vel, &f.rho, f.mass);
        f.acc
            .par_iter_mut()
            .enumerate()
            .with_min_len(CHUNK)
            .for_each(|(i, a)| {
                let mut dv = Vec2::ZERO;
                grid.for_each_fluid(pos[i], pos, support, |j, _, r| {
                    if j != i {
                        dv += (vel[i] - vel[j]) * (m * pair(prm, nu, rho[i], rho[j], r));
                    }
                });
                grid.for_each_solid(pos[i], &solids.pos, support, |s, _, r| {
                    if r > 0.0 {
                        let m_s = rho[i] * solids.volume[s];
                        let mirrored = 2.0 * (vel[i] - solids.vel[s]);
                        dv += mirrored * (m_s * pair(prm, nu, rho[i], rho[i], r));
                    }
                });
                *a += dv;
            });
        // The reaction on the measured bodies: minus what each of their particles gave the fluid.
        let measured = solids.object.start..solids.hand.end;
        let reactions: Vec<Vec2> = measured
            .clone()
            .into_par_iter()
            .map(|s| {
                let mut force = Vec2::ZERO;
                grid.for_each_fluid(solids.pos[s], pos, support, |i, _, r| {
                    if r > 0.0 {
                        let m_s = rho[i] * solids.volume[s];
                        let mirrored = 2.0 * (vel[i] - solids.vel[s]);
                        force -= mirrored * (m * m_s * pair(prm, nu, rho[i], rho[i], r));
                    }
                });
                force
            })
            .collect();
        for (s, f) in measured.zip(reactions) {
            w.solids.force[s] += f;
        }
    }

    fn time_step_limit(&self, prm: &Params) -> Real {
        0.125 * prm.kernel.h() * prm.kernel.h() / self.nu
    }
}
