//! Solids immersed in the grid by the boundary data immersion method (BDIM, Weymouth & Yue
//! 2011, zeroth order): every velocity face carries the fluid fraction `mu0(d)` of a smoothed
//! Heaviside of the signed distance `d` to the nearest solid, and each step blends the fluid's
//! update with the solid's rigid velocity, `u = mu0 u_fluid + (1 - mu0) V`, before a projection
//! whose Poisson coefficients are `mu0` (see [`super::poisson`]).

use super::field::{for_each_row, unflatten, Layout, Velocity};
use crate::units::Real;
use rayon::prelude::*;

/// What a point sees of the solids: the signed distance to the nearest one (negative inside),
/// that solid's velocity at the point, and which solid it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolidSample<const D: usize = 2> {
    pub distance: Real,
    pub velocity: [Real; D],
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
pub trait Solids<const D: usize = 2>: Sync {
    /// The nearest solid at world point `x`; `Owner::Fluid` with an infinite distance when
    /// there is none.
    fn sample(&self, x: [Real; D]) -> SolidSample<D>;
}

/// No solids: a plain box (validation flows).
#[cfg(feature = "internals")]
pub struct NoSolids;

#[cfg(feature = "internals")]
impl<const D: usize> Solids<D> for NoSolids {
    fn sample(&self, _: [Real; D]) -> SolidSample<D> {
        SolidSample {
            distance: Real::INFINITY,
            velocity: [0.0; D],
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

/// Fluid fraction, solid velocity and owner on every face of every component.
#[derive(Debug, Clone)]
pub struct FaceSolids<const D: usize = 2> {
    /// Fluid fraction on each component's faces.
    pub mu: Velocity<D>,
    /// Velocity of the nearest solid, same faces.
    pub velocity: Velocity<D>,
    /// Owner of each face of each component, row-major (axis 0 fastest) over its interior.
    pub owner: [Vec<Owner>; D],
}

impl<const D: usize> FaceSolids<D> {
    /// All fluid.
    pub fn none(l: &Layout<D>) -> FaceSolids<D> {
        let mut mu = Velocity::zeros(l);
        mu.c.iter_mut().for_each(|a| a.fill(1.0));
        FaceSolids {
            mu,
            velocity: Velocity::zeros(l),
            owner: std::array::from_fn(|c| vec![Owner::Fluid; l.faces(c).iter().product()]),
        }
    }

    /// Samples `solids` on every face with smoothing half-width `eps`.
    pub fn sample(l: &Layout<D>, solids: &dyn Solids<D>, eps: Real) -> FaceSolids<D> {
        let mut out = FaceSolids::none(l);
        for c in 0..D {
            let ext = l.faces(c);
            let samples: Vec<SolidSample<D>> = (0..ext.iter().product())
                .into_par_iter()
                .map(|k| solids.sample(l.face(c, unflatten(k, ext))))
                .collect();
            let mut k = 0;
            for_each_row([0; D], ext.map(|n| n as isize), |p, len| {
                let here = &samples[k..k + len];
                for (m, s) in out.mu.c[c].row_mut(p, len).iter_mut().zip(here) {
                    *m = fluid_fraction(s.distance, eps);
                }
                for (v, s) in out.velocity.c[c].row_mut(p, len).iter_mut().zip(here) {
                    *v = s.velocity[c];
                }
                for (o, s) in out.owner[c][k..k + len].iter_mut().zip(here) {
                    *o = s.owner;
                }
                k += len;
            });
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
