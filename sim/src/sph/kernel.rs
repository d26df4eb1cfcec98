//! SPH smoothing kernels in 2D, all with compact support of radius `2h`.
//!
//! Wendland C2 is the default: it has no pairing instability (Dehnen & Aly 2012), so particles
//! stay ordered under compression. The cubic spline (Monaghan 1992) and the thesis's Gaussian
//! (eq. 6.7) are kept as options for comparison.

use crate::units::{Real, Vec2};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which kernel function a run uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum KernelKind {
    /// Wendland C2, `W = 7/(4 pi h^2) (1 - q/2)^4 (1 + 2q)` (Wendland 1995; Dehnen & Aly 2012).
    #[default]
    WendlandC2,
    /// The M4 cubic spline, `sigma = 10/(7 pi h^2)` (Monaghan & Lattanzio 1985).
    CubicSpline,
    /// The thesis's Gaussian `e^{-q^2}` cut at `q = 2` (eq. 6.7). Here it is shifted by its value
    /// at the cut so that it reaches zero continuously, and renormalised to integrate to one.
    Gaussian,
}

impl KernelKind {
    /// The name scenes and results spell it with (`wendland_c2`, `cubic_spline`, `gaussian`).
    pub fn name(self) -> &'static str {
        match self {
            KernelKind::WendlandC2 => "wendland_c2",
            KernelKind::CubicSpline => "cubic_spline",
            KernelKind::Gaussian => "gaussian",
        }
    }
}

/// A kernel of a given kind and smoothing length `h`.
#[derive(Debug, Clone, Copy)]
pub struct Kernel {
    kind: KernelKind,
    h: Real,
    sigma: Real,
}

impl Kernel {
    /// The kernel of `kind` with smoothing length `h` (m); support radius `2h`.
    pub fn new(kind: KernelKind, h: Real) -> Self {
        let sigma = match kind {
            KernelKind::WendlandC2 => 7.0 / (4.0 * PI * h * h),
            KernelKind::CubicSpline => 10.0 / (7.0 * PI * h * h),
            KernelKind::Gaussian => 1.0 / (PI * h * h * (1.0 - 5.0 * (-4.0f64).exp())),
        };
        Self { kind, h, sigma }
    }

    pub fn kind(&self) -> KernelKind {
        self.kind
    }

    /// Smoothing length `h` (m).
    pub fn h(&self) -> Real {
        self.h
    }

    /// Support radius `2h` (m): particles farther apart do not interact.
    pub fn support(&self) -> Real {
        2.0 * self.h
    }

    /// `W(r)` in 1/m^2.
    #[inline]
    pub fn w(&self, r: Real) -> Real {
        let q = r / self.h;
        if q >= 2.0 {
            return 0.0;
        }
        self.sigma
            * match self.kind {
                KernelKind::WendlandC2 => {
                    let a = 1.0 - 0.5 * q;
                    a * a * a * a * (1.0 + 2.0 * q)
                }
                KernelKind::CubicSpline => {
                    if q < 1.0 {
                        1.0 - 1.5 * q * q + 0.75 * q * q * q
                    } else {
                        let a = 2.0 - q;
                        0.25 * a * a * a
                    }
                }
                KernelKind::Gaussian => (-q * q).exp() - (-4.0f64).exp(),
            }
    }

    /// `dW/dr` in 1/m^3 (negative inside the support).
    #[inline]
    pub fn dw_dr(&self, r: Real) -> Real {
        let q = r / self.h;
        if q >= 2.0 {
            return 0.0;
        }
        let dq = match self.kind {
            KernelKind::WendlandC2 => {
                let a = 1.0 - 0.5 * q;
                -5.0 * q * a * a * a
            }
            KernelKind::CubicSpline => {
                if q < 1.0 {
                    -3.0 * q + 2.25 * q * q
                } else {
                    let a = 2.0 - q;
                    -0.75 * a * a
                }
            }
            KernelKind::Gaussian => -2.0 * q * (-q * q).exp(),
        };
        self.sigma * dq / self.h
    }

    /// `(W(r), dW/dr, (dW/dr) / r)` for `0 < r`, as [`Kernel::w`] and [`Kernel::dw_dr`] give
    /// them (to rounding): the neighbour passes need all three for every pair. For the
    /// Wendland kernel `(dW/dr) / r = -5 sigma (1 - q/2)^3 / h^2` needs no division by `r`.
    #[inline]
    pub fn pair_values(&self, r: Real) -> (Real, Real, Real) {
        match self.kind {
            KernelKind::WendlandC2 => {
                let inv_h = 1.0 / self.h;
                let q = r * inv_h;
                if q >= 2.0 {
                    return (0.0, 0.0, 0.0);
                }
                let a = 1.0 - 0.5 * q;
                let a3 = a * a * a;
                let dw_over_r = -5.0 * self.sigma * inv_h * inv_h * a3;
                (self.sigma * (a3 * a * (1.0 + 2.0 * q)), dw_over_r * r, dw_over_r)
            }
            _ => {
                let dw = self.dw_dr(r);
                (self.w(r), dw, dw / r)
            }
        }
    }

    /// `grad_i W(x_i - x_j)` for `xij = x_i - x_j` at distance `r = |xij| > 0`.
    #[inline]
    pub fn grad(&self, xij: Vec2, r: Real) -> Vec2 {
        if r <= 0.0 {
            return Vec2::ZERO;
        }
        xij * (self.dw_dr(r) / r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const KINDS: [KernelKind; 3] = [
        KernelKind::WendlandC2,
        KernelKind::CubicSpline,
        KernelKind::Gaussian,
    ];

    /// Results spell a kernel as scenes do.
    #[test]
    fn names_are_the_scene_names() {
        for kind in KINDS {
            let json = serde_json::to_value(kind).expect("serialises");
            assert_eq!(json, kind.name());
        }
    }

    /// The integral of W over the plane is one (eq. 6.4), by radial quadrature.
    #[test]
    fn kernels_integrate_to_one() {
        for kind in KINDS {
            let k = Kernel::new(kind, 0.013);
            let n = 20_000;
            let dr = k.support() / n as Real;
            let integral: Real = (0..n)
                .map(|i| {
                    let r = (i as Real + 0.5) * dr;
                    2.0 * PI * r * k.w(r) * dr
                })
                .sum();
            assert!((integral - 1.0).abs() < 1e-6, "{kind:?}: {integral}");
        }
    }

    /// The lattice sum of m/rho W at the spacing we use is close to one (partition of unity).
    #[test]
    fn lattice_sum_is_near_one() {
        for kind in KINDS {
            let dx = 0.01;
            let k = Kernel::new(kind, 1.3 * dx);
            let mut s = 0.0;
            for i in -5..=5 {
                for j in -5..=5 {
                    let r = Vec2::new(i as Real * dx, j as Real * dx).length();
                    s += dx * dx * k.w(r);
                }
            }
            assert!((s - 1.0).abs() < 0.03, "{kind:?}: {s}");
        }
    }

    /// dW/dr matches a central finite difference of W everywhere inside the support.
    #[test]
    fn gradient_matches_finite_difference() {
        for kind in KINDS {
            let k = Kernel::new(kind, 0.02);
            let eps = 1e-8;
            for i in 1..100 {
                let r = k.support() * i as Real / 100.0;
                let fd = (k.w(r + eps) - k.w(r - eps)) / (2.0 * eps);
                let an = k.dw_dr(r);
                let scale = k.w(0.0) / k.h();
                assert!(
                    (fd - an).abs() < 1e-5 * scale,
                    "{kind:?} r={r}: fd {fd} vs {an}"
                );
            }
        }
    }

    /// The kernel vanishes at and beyond the support and is continuous there: just inside the
    /// cut it is within a first-order term of zero (the Gaussian reaches zero with a slope, the
    /// polynomial kernels smoothly).
    #[test]
    fn compact_support_is_continuous() {
        for kind in KINDS {
            let k = Kernel::new(kind, 0.01);
            let eps = 1e-6;
            assert_eq!(k.w(k.support()), 0.0);
            assert!(k.w(k.support() * (1.0 - eps)) < 10.0 * eps * k.w(0.0));
            assert_eq!(k.dw_dr(k.support() * 1.01), 0.0);
        }
    }

    /// The gradient is antisymmetric: grad_i W_ij = -grad_j W_ji, bit for bit.
    #[test]
    fn gradient_is_antisymmetric() {
        let k = Kernel::new(KernelKind::WendlandC2, 0.013);
        let a = Vec2::new(0.1234, 0.5678);
        let b = Vec2::new(0.1301, 0.5612);
        let r = (a - b).length();
        assert_eq!(k.grad(a - b, r), -k.grad(b - a, r));
    }
}
