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
//!
//! The sums run in [`super::interaction`]'s one pass beside the momentum equation's; this
//! module holds what one pair adds.

use super::interaction::Pair;
use super::{shifting, Params};
use crate::units::{Real, Vec2};

/// The continuity equation's constants for one run.
#[derive(Debug, Clone, Copy)]
pub(super) struct Continuity {
    /// `delta h c0`.
    diffusion: Real,
    /// `rho0 / c0^2`: `d rho / d (g . x)` of water at rest.
    hydrostatic: Real,
    gravity: Vec2,
    /// `W(dx)`, the shifting weight's reference.
    w_dx: Real,
    rho0: Real,
    mirror_walls: bool,
}

/// One fluid particle's sums over its neighbours.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct DensitySums {
    /// `sum_j V_j (v_i - v_j) . grad_i W_ij`.
    divergence: Real,
    /// `sum_j psi_ji . grad_i W_ij V_j`.
    diffusion: Real,
    /// The concentration gradient the shifting needs ([`shifting`]).
    pub concentration: Vec2,
    /// `sum_j V_j W_ij`, self and solids included.
    pub kernel_sum: Real,
}

impl Continuity {
    pub fn new(prm: &Params) -> Continuity {
        let k = prm.kernel;
        Continuity {
            diffusion: prm.delta * k.h() * prm.eos.c0,
            hydrostatic: prm.eos.rho0 / (prm.eos.c0 * prm.eos.c0),
            gravity: prm.gravity,
            w_dx: k.w(prm.spacing),
            rho0: prm.eos.rho0,
            mirror_walls: prm.mirror_walls,
        }
    }

    /// Fluid neighbour `j` of volume `V_j`, velocity difference `v_i - v_j`.
    #[inline]
    pub fn fluid_pair(
        &self,
        s: &mut DensitySums,
        pair: &Pair,
        (rho_i, rho_j): (Real, Real),
        volume_j: Real,
        v_ij: Vec2,
    ) {
        let Pair {
            xij,
            r,
            dw,
            grad,
            w,
            inv_r2,
        } = *pair;
        s.divergence += volume_j * v_ij.dot(grad);
        // x_ji . grad_i W = -dW/dr r; the hydrostatic difference rho0 g . x_ji / c0^2.
        let drho = rho_j - rho_i + self.hydrostatic * self.gravity.dot(xij);
        s.diffusion += 2.0 * drho * (-dw * r) * inv_r2 * volume_j;
        s.concentration += grad * (volume_j * shifting::weight(w, self.w_dx));
        s.kernel_sum += volume_j * w;
    }

    /// Solid neighbour of volume `V_w`, velocity difference `v_i - v_w`. With mirrored walls
    /// the image, of volume `rho0 V_w / rho_i`, approaches at `2 (v_i - v_w)`; see `boundary`.
    #[inline]
    pub fn solid_pair(
        &self,
        s: &mut DensitySums,
        pair: &Pair,
        rho_i: Real,
        volume_w: Real,
        v_iw: Vec2,
    ) {
        let rate = if self.mirror_walls {
            2.0 * self.rho0 / rho_i
        } else {
            1.0
        };
        s.divergence += rate * volume_w * v_iw.dot(pair.grad);
        s.concentration += pair.grad * (volume_w * shifting::weight(pair.w, self.w_dx));
        s.kernel_sum += volume_w * pair.w;
    }

    /// The sums before any neighbour: the particle's own kernel value `V_i W(0)`.
    #[inline]
    pub fn start(&self, self_weight: Real) -> DensitySums {
        DensitySums {
            kernel_sum: self_weight,
            ..DensitySums::default()
        }
    }

    /// `drho_i / dt` from the sums.
    #[inline]
    pub fn rate(&self, s: &DensitySums, rho_i: Real) -> Real {
        rho_i * s.divergence + self.diffusion * s.diffusion
    }
}
