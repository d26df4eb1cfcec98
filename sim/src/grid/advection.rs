//! The explicit part of the momentum equation on the MAC grid: `R(u) = -div(u u) + nu lap u`.
//!
//! Convection is in conservative (flux) form. Each flux is the central transport velocity times
//! the transported component at the flux point, reconstructed upwind with the Koren limiter
//! (Koren 1993): the third-order upwind-biased (kappa = 1/3) interpolation where the field is
//! smooth, limited to first-order upwind at extrema, so the scheme is TVD and stays free of
//! wiggles at the scenes' cell Reynolds numbers (`U dx / nu` ~ 10^3 with water on a 1 cm grid),
//! where central differencing would ring and first-order upwind would smear the wake. The
//! viscous term is the 5-point Laplacian; walls enter through the ghost values.

use super::field::{Array, Layout, Velocity, GHOST};
use crate::units::Real;
use rayon::prelude::*;

/// The limited correction `psi(r) (d - c)` of a face value reconstructed upwind of the face:
/// `a = c - cu` is the upwind difference, `b = d - c` the downwind one, `r = a / b`, and
/// `psi(r) = max(0, min(2r, (1 + 2r) / 3, 2))` (Koren).
#[inline]
fn koren(a: Real, b: Real) -> Real {
    if a * b <= 0.0 {
        return 0.0;
    }
    let s = b.signum();
    s * (2.0 * a.abs())
        .min(((b + 2.0 * a) / 3.0).abs())
        .min(2.0 * b.abs())
}

/// The value at the face between `c` and `d` carried by `velocity` (positive from `c` to `d`);
/// `cu` lies upstream of `c`, `dd` downstream of `d`.
#[inline]
pub fn face_value(velocity: Real, cu: Real, c: Real, d: Real, dd: Real) -> Real {
    if velocity >= 0.0 {
        c + 0.5 * koren(c - cu, d - c)
    } else {
        d + 0.5 * koren(d - dd, c - d)
    }
}

/// Which faces of a component are unknowns (the others are boundary values).
#[derive(Debug, Clone, Copy)]
pub struct Unknowns {
    pub i: (usize, usize),
    pub j: (usize, usize),
}

/// `R(u)` for both components into `out`, on the unknown faces (ghosts of `vel` filled).
pub fn rhs(l: &Layout, vel: &Velocity, nu: Real, uk: Unknowns, vk: Unknowns, out: &mut Velocity) {
    let (dx, dy) = (l.dx, l.dy);
    let (u, v) = (&vel.u, &vel.v);
    let (idx2, idy2) = (1.0 / (dx * dx), 1.0 / (dy * dy));
    let ru = |i: isize, j: isize| -> Real {
        let c = u.at(i, j);
        let east = {
            let t = 0.5 * (c + u.at(i + 1, j));
            t * face_value(t, u.at(i - 1, j), c, u.at(i + 1, j), u.at(i + 2, j))
        };
        let west = {
            let t = 0.5 * (u.at(i - 1, j) + c);
            t * face_value(t, u.at(i - 2, j), u.at(i - 1, j), c, u.at(i + 1, j))
        };
        let north = {
            let t = 0.5 * (v.at(i - 1, j + 1) + v.at(i, j + 1));
            t * face_value(t, u.at(i, j - 1), c, u.at(i, j + 1), u.at(i, j + 2))
        };
        let south = {
            let t = 0.5 * (v.at(i - 1, j) + v.at(i, j));
            t * face_value(t, u.at(i, j - 2), u.at(i, j - 1), c, u.at(i, j + 1))
        };
        let lap = (u.at(i + 1, j) - 2.0 * c + u.at(i - 1, j)) * idx2
            + (u.at(i, j + 1) - 2.0 * c + u.at(i, j - 1)) * idy2;
        -(east - west) / dx - (north - south) / dy + nu * lap
    };
    let rv = |i: isize, j: isize| -> Real {
        let c = v.at(i, j);
        let east = {
            let t = 0.5 * (u.at(i + 1, j - 1) + u.at(i + 1, j));
            t * face_value(t, v.at(i - 1, j), c, v.at(i + 1, j), v.at(i + 2, j))
        };
        let west = {
            let t = 0.5 * (u.at(i, j - 1) + u.at(i, j));
            t * face_value(t, v.at(i - 2, j), v.at(i - 1, j), c, v.at(i + 1, j))
        };
        let north = {
            let t = 0.5 * (c + v.at(i, j + 1));
            t * face_value(t, v.at(i, j - 1), c, v.at(i, j + 1), v.at(i, j + 2))
        };
        let south = {
            let t = 0.5 * (v.at(i, j - 1) + c);
            t * face_value(t, v.at(i, j - 2), v.at(i, j - 1), c, v.at(i, j + 1))
        };
        let lap = (v.at(i + 1, j) - 2.0 * c + v.at(i - 1, j)) * idx2
            + (v.at(i, j + 1) - 2.0 * c + v.at(i, j - 1)) * idy2;
        -(east - west) / dx - (north - south) / dy + nu * lap
    };
    fill_rows(&mut out.u, uk, ru);
    fill_rows(&mut out.v, vk, rv);
}

/// Writes `f(i, j)` on the unknown faces of `a`, rows in parallel.
fn fill_rows(a: &mut Array, k: Unknowns, f: impl Fn(isize, isize) -> Real + Sync) {
    let stride = a.stride();
    a.data
        .par_chunks_mut(stride)
        .enumerate()
        .filter(|(r, _)| *r >= GHOST + k.j.0 && *r < GHOST + k.j.1)
        .for_each(|(r, row)| {
            let j = (r - GHOST) as isize;
            for i in k.i.0..k.i.1 {
                row[i + GHOST] = f(i as isize, j);
            }
        });
}
