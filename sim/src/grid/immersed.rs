//! Solids immersed in the grid by the boundary data immersion method (BDIM, Weymouth & Yue
//! 2011, zeroth order): every velocity face carries the fluid fraction `mu0(d)` of a smoothed
//! Heaviside of the signed distance `d` to the nearest solid, and each step blends the fluid's
//! update with the solid's rigid velocity, `u = mu0 u_fluid + (1 - mu0) V`, before a projection
//! whose Poisson coefficients are `mu0` (see [`super::poisson`]).

use super::field::{Layout, Velocity};
use crate::units::{Real, Vec2};
use rayon::prelude::*;

/// What a point sees of the solids: the signed distance to the nearest one (negative inside),
/// that solid's velocity at the point, and which solid it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolidSample {
    pub distance: Real,
    pub velocity: Vec2,
    pub owner: Owner,
}

/// Whose face it is: the forcing on a face is load on its owner.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Owner {
    #[default]
    Fluid,
    Object,
    Hand,
}

/// The solids of a run at one instant.
pub trait Solids: Sync {
    /// The nearest solid at world point `x`; `Owner::Fluid` with an infinite distance when
    /// there is none.
    fn sample(&self, x: Vec2) -> SolidSample;
}

/// No solids: a plain box (validation flows).
#[cfg(feature = "internals")]
pub struct NoSolids;

#[cfg(feature = "internals")]
impl Solids for NoSolids {
    fn sample(&self, _: Vec2) -> SolidSample {
        SolidSample {
            distance: Real::INFINITY,
            velocity: Vec2::ZERO,
            owner: Owner::Fluid,
        }
    }
}

/// The fluid fraction `mu0(d) = 1/2 (1 + d/e + sin(pi d/e) / pi)` for `|d| < e`, 0 inside and 1
/// outside (Weymouth & Yue 2011, eq. 10).
#[inline]
pub fn fluid_fraction(d: Real, eps: Real) -> Real {
    if d <= -eps {
        0.0
    } else if d >= eps {
        1.0
    } else {
        let s = d / eps;
        0.5 * (1.0 + s + (std::f64::consts::PI * s).sin() / std::f64::consts::PI)
    }
}

/// `d mu0 / d d`: the smoothed delta function of the surface, integrating to 1 across it.
#[inline]
pub fn surface_delta(d: Real, eps: Real) -> Real {
    if d.abs() >= eps {
        0.0
    } else {
        0.5 * (1.0 + (std::f64::consts::PI * d / eps).cos()) / eps
    }
}

/// Fluid fraction, solid velocity and owner on every face of one component.
#[derive(Debug, Clone)]
pub struct FaceSolids {
    /// Fluid fraction on the u faces (in `mu.u`) and v faces (in `mu.v`).
    pub mu: Velocity,
    /// Velocity of the nearest solid, same faces.
    pub velocity: Velocity,
    /// Owner of each face, `u` faces then `v` faces, row-major over the interior.
    pub owner_u: Vec<Owner>,
    pub owner_v: Vec<Owner>,
}

impl FaceSolids {
    /// All fluid.
    pub fn none(l: &Layout) -> FaceSolids {
        let mut mu = Velocity::zeros(l);
        mu.u.fill(1.0);
        mu.v.fill(1.0);
        FaceSolids {
            mu,
            velocity: Velocity::zeros(l),
            owner_u: vec![Owner::Fluid; (l.nx + 1) * l.ny],
            owner_v: vec![Owner::Fluid; l.nx * (l.ny + 1)],
        }
    }

    /// Samples `solids` on every face with smoothing half-width `eps`.
    pub fn sample(l: &Layout, solids: &dyn Solids, eps: Real) -> FaceSolids {
        let mut out = FaceSolids::none(l);
        let u: Vec<SolidSample> = (0..(l.nx + 1) * l.ny)
            .into_par_iter()
            .map(|k| solids.sample(l.u_face(k % (l.nx + 1), k / (l.nx + 1))))
            .collect();
        let v: Vec<SolidSample> = (0..l.nx * (l.ny + 1))
            .into_par_iter()
            .map(|k| solids.sample(l.v_face(k % l.nx, k / l.nx)))
            .collect();
        for (k, s) in u.iter().enumerate() {
            let (i, j) = ((k % (l.nx + 1)) as isize, (k / (l.nx + 1)) as isize);
            out.mu.u.set(i, j, fluid_fraction(s.distance, eps));
            out.velocity.u.set(i, j, s.velocity.x);
            out.owner_u[k] = s.owner;
        }
        for (k, s) in v.iter().enumerate() {
            let (i, j) = ((k % l.nx) as isize, (k / l.nx) as isize);
            out.mu.v.set(i, j, fluid_fraction(s.distance, eps));
            out.velocity.v.set(i, j, s.velocity.y);
            out.owner_v[k] = s.owner;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_delta_integrates_the_fraction() {
        let eps = 0.01;
        let n = 2000;
        let h = 2.0 * eps / n as Real;
        let integral: Real = (0..n)
            .map(|k| surface_delta(-eps + (k as Real + 0.5) * h, eps) * h)
            .sum();
        assert!((integral - 1.0).abs() < 1e-6, "{integral}");
        assert_eq!(fluid_fraction(0.0, eps), 0.5);
        assert!(
            (fluid_fraction(0.5 * eps, eps) + fluid_fraction(-0.5 * eps, eps) - 1.0).abs() < 1e-15
        );
    }
}
