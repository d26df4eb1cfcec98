//! Solids immersed in the grid by the boundary data immersion method (BDIM, Weymouth & Yue
//! 2011, zeroth order): every velocity face carries the fluid fraction `mu0(d)` of a smoothed
//! Heaviside of the signed distance `d` to the nearest solid, and each step blends the fluid's
//! update with the solid's rigid velocity, `u = mu0 u_fluid + (1 - mu0) V`, before a projection
//! whose Poisson coefficients are `mu0` (see [`super::poisson`]). The first-order variant
//! (Maertens & Weymouth 2015, doi:10.1016/j.cma.2014.09.007) adds the kernel's first moment
//! times the fluid's normal derivative, `u = V + mu0 (u_fluid - V) + mu1 d(u_fluid - V)/dn`:
//! the band then carries the fluid's profile across the smoothed surface instead of flattening
//! it, which is what makes a zeroth-order body act larger than it is.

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

/// The kernel's first moment `mu1(d) = e (1/4 (1 - s^2) - (s sin(pi s) + (1 + cos(pi s)) / pi)
/// / (2 pi))`, `s = d/e`, inside the band (Maertens & Weymouth 2015; WaterLily.jl's `kern₁`):
/// the kernel's first moment over the fluid's side of the point, zero outside the band,
/// `e (1/4 - 1/pi^2)` on the surface.
#[inline]
pub fn first_moment(d: Real, eps: Real) -> Real {
    use std::f64::consts::PI;
    if d.abs() >= eps {
        return 0.0;
    }
    let s = d / eps;
    eps * (0.25 * (1.0 - s * s) - (s * (PI * s).sin() + (1.0 + (PI * s).cos()) / PI) / (2.0 * PI))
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
    /// The blend these samples are for: the band below is listed only for the first order.
    pub immersion: Immersion,
    /// The faces inside the band (`|d| < e`), each with the kernel's first moment along the
    /// surface's normal: what the first-order blend needs ([`Immersion::FirstOrder`]); empty
    /// for the zeroth order.
    pub band: Vec<BandFace<D>>,
}

/// How the solids' velocity is blended into the fluid's.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Immersion {
    /// `u = V + mu0 (u_fluid - V)` (Weymouth & Yue 2011).
    #[default]
    ZerothOrder,
    /// With the first moment's term `mu1 n . grad (u_fluid - V)` (Maertens & Weymouth 2015).
    FirstOrder,
}

/// A face inside the band of the smoothed surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandFace<const D: usize> {
    /// The velocity component whose face it is.
    pub component: usize,
    /// The face's index among that component's faces.
    pub at: [isize; D],
    /// `mu1(d) n`: the kernel's first moment (m) times the unit normal of the distance field
    /// (pointing into the fluid).
    pub moment: [Real; D],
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
            immersion: Immersion::ZerothOrder,
            band: Vec::new(),
        }
    }

    /// Samples `solids` on every face with smoothing half-width `eps`, for the zeroth-order blend.
    pub fn sample(l: &Layout<D>, solids: &dyn Solids<D>, eps: Real) -> FaceSolids<D> {
        FaceSolids::sample_for(l, solids, eps, Immersion::ZerothOrder)
    }

    /// Samples `solids` on every face with smoothing half-width `eps`, for the blend
    /// `immersion`: the first order also lists the band's faces with their first moments.
    pub fn sample_for(l: &Layout<D>, solids: &dyn Solids<D>, eps: Real, immersion: Immersion) -> FaceSolids<D> {
        let mut out = FaceSolids::none(l);
        out.immersion = immersion;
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
            if immersion == Immersion::FirstOrder {
                out.band.extend(band_faces(l, c, &samples, eps));
            }
        }
        out
    }
}

/// The faces of component `c` inside the band, from that component's `samples` (row-major over
/// its faces): the normal is the distance's gradient by central differences between
/// neighbouring faces (one-sided at the box's edges or where a neighbour sees no solid).
fn band_faces<const D: usize>(
    l: &Layout<D>,
    c: usize,
    samples: &[SolidSample<D>],
    eps: Real,
) -> Vec<BandFace<D>> {
    let ext = l.faces(c);
    let mut stride = [1usize; D];
    for a in 1..D {
        stride[a] = stride[a - 1] * ext[a - 1];
    }
    (0..samples.len())
        .into_par_iter()
        .filter(|&k| samples[k].distance.abs() < eps)
        .map(|k| {
            let p = unflatten(k, ext);
            let d = samples[k].distance;
            let mut grad = [0.0; D];
            for a in 0..D {
                let up = (p[a] + 1 < ext[a])
                    .then(|| samples[k + stride[a]].distance)
                    .filter(|x| x.is_finite());
                let down = (p[a] > 0)
                    .then(|| samples[k - stride[a]].distance)
                    .filter(|x| x.is_finite());
                grad[a] = match (down, up) {
                    (Some(lo), Some(hi)) => (hi - lo) / (2.0 * l.h[a]),
                    (None, Some(hi)) => (hi - d) / l.h[a],
                    (Some(lo), None) => (d - lo) / l.h[a],
                    (None, None) => 0.0,
                };
            }
            let norm = grad.iter().map(|g| g * g).sum::<Real>().sqrt();
            let m = if norm > 0.0 { first_moment(d, eps) / norm } else { 0.0 };
            BandFace {
                component: c,
                at: p.map(|x| x as isize),
                moment: grad.map(|g| m * g),
            }
        })
        .collect()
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

    /// `mu1(d)` is the kernel's first moment over the fluid's side of the point,
    /// `-int_{-e}^{d} t K(t) dt` with `K = d mu0 / d d`: zero outside the band, largest on the
    /// surface, the same either side of it.
    #[test]
    fn the_first_moment_is_the_kernels() {
        let eps = 0.01;
        for d in [-0.9 * eps, -0.3 * eps, 0.0, 0.45 * eps, 0.8 * eps] {
            let n = 20000;
            let step = (d + eps) / n as Real;
            let integral: Real = (0..n)
                .map(|k| {
                    let t = -eps + (k as Real + 0.5) * step;
                    -t * surface_delta(t, eps) * step
                })
                .sum();
            assert!((first_moment(d, eps) - integral).abs() < 1e-9 * eps, "{d}: {integral}");
        }
        assert_eq!(first_moment(-2.0 * eps, eps), 0.0);
        assert_eq!(first_moment(eps, eps), 0.0);
        let pi = std::f64::consts::PI;
        assert!((first_moment(0.0, eps) - eps * (0.25 - 1.0 / (pi * pi))).abs() < 1e-15);
        assert!((first_moment(0.4 * eps, eps) - first_moment(-0.4 * eps, eps)).abs() < 1e-15);
    }

    /// A tilted plane: every face in its band, and only those, carries `mu1(d)` along the
    /// plane's normal, on every component's faces.
    struct Plane {
        normal: [Real; 3],
        offset: Real,
    }

    impl Solids<3> for Plane {
        fn sample(&self, x: [Real; 3]) -> SolidSample<3> {
            let d = (0..3).map(|a| self.normal[a] * x[a]).sum::<Real>() - self.offset;
            SolidSample {
                distance: d,
                velocity: [0.0; 3],
                owner: Owner::Object,
            }
        }
    }

    #[test]
    fn the_band_carries_the_first_moment_along_the_normal() {
        let l = Layout::<3>::over([0.1; 3], 0.01);
        let raw = [0.3, -0.5, 0.8];
        let len = (raw.iter().map(|x: &Real| x * x).sum::<Real>()).sqrt();
        let plane = Plane {
            normal: raw.map(|x| x / len),
            offset: 0.0123,
        };
        let eps = 0.01;
        let s = FaceSolids::sample_for(&l, &plane, eps, Immersion::FirstOrder);
        assert!(FaceSolids::sample(&l, &plane, eps).band.is_empty());
        let inside: usize = (0..3)
            .map(|c| {
                (0..l.faces(c).iter().product())
                    .filter(|&k| plane.sample(l.face(c, unflatten(k, l.faces(c)))).distance.abs() < eps)
                    .count()
            })
            .sum();
        assert_eq!(s.band.len(), inside);
        assert!(inside > 100, "{inside}");
        for b in &s.band {
            let x = l.face(b.component, b.at.map(|p| p as usize));
            let mu1 = first_moment(plane.sample(x).distance, eps);
            for a in 0..3 {
                assert!((b.moment[a] - mu1 * plane.normal[a]).abs() < 1e-12, "{b:?}");
            }
        }
    }
}
