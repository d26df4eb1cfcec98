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

/// Rows of `R(u)` one task computes in turn: within a block each row's south fluxes are the
/// row below's north fluxes, reused; each block computes its first row's south fluxes anew.
const ROWS_PER_BLOCK: usize = 16;

/// The two flux functions of one component at its faces `(i, j)`: the flux across the face
/// between `(i, j)` and `(i + 1, j)`, and across the face between `(i, j)` and `(i, j + 1)`.
struct Fluxes<X, Y> {
    x: X,
    y: Y,
}

/// `R(u)` for both components into `out`, on the unknown faces (ghosts of `vel` filled).
///
/// Each flux is computed once and used by the two faces it separates (the east flux of one
/// face is the west flux of the next), with the same expression either side, so the result is
/// what a face-by-face evaluation gives, to the last bit.
pub fn rhs(l: &Layout, vel: &Velocity, nu: Real, uk: Unknowns, vk: Unknowns, out: &mut Velocity) {
    let (u, v) = (&vel.u, &vel.v);
    let fu = Fluxes {
        x: |i: isize, j: isize| {
            let t = 0.5 * (u.at(i, j) + u.at(i + 1, j));
            t * face_value(t, u.at(i - 1, j), u.at(i, j), u.at(i + 1, j), u.at(i + 2, j))
        },
        y: |i: isize, j: isize| {
            let t = 0.5 * (v.at(i - 1, j + 1) + v.at(i, j + 1));
            t * face_value(t, u.at(i, j - 1), u.at(i, j), u.at(i, j + 1), u.at(i, j + 2))
        },
    };
    let fv = Fluxes {
        x: |i: isize, j: isize| {
            let t = 0.5 * (u.at(i + 1, j - 1) + u.at(i + 1, j));
            t * face_value(t, v.at(i - 1, j), v.at(i, j), v.at(i + 1, j), v.at(i + 2, j))
        },
        y: |i: isize, j: isize| {
            let t = 0.5 * (v.at(i, j) + v.at(i, j + 1));
            t * face_value(t, v.at(i, j - 1), v.at(i, j), v.at(i, j + 1), v.at(i, j + 2))
        },
    };
    fill(l, u, nu, uk, &fu, &mut out.u);
    fill(l, v, nu, vk, &fv, &mut out.v);
}

/// `-(east - west) / dx - (north - south) / dy + nu lap c` on the unknown faces of one
/// component `c`, blocks of rows in parallel.
fn fill<X, Y>(l: &Layout, c: &Array, nu: Real, k: Unknowns, f: &Fluxes<X, Y>, out: &mut Array)
where
    X: Fn(isize, isize) -> Real + Sync,
    Y: Fn(isize, isize) -> Real + Sync,
{
    let (dx, dy) = (l.dx, l.dy);
    let (idx2, idy2) = (1.0 / (dx * dx), 1.0 / (dy * dy));
    let stride = out.stride();
    let (i0, i1) = (k.i.0 as isize, k.i.1 as isize);
    let first_row = GHOST + k.j.0;
    let rows = k.j.1.saturating_sub(k.j.0);
    if rows == 0 || i1 <= i0 {
        return;
    }
    let interior = &mut out.data[first_row * stride..(first_row + rows) * stride];
    interior
        .par_chunks_mut(ROWS_PER_BLOCK * stride)
        .enumerate()
        .for_each(|(block, chunk)| {
            let j_first = (k.j.0 + block * ROWS_PER_BLOCK) as isize;
            let mut south: Vec<Real> = (i0..i1).map(|i| (f.y)(i, j_first - 1)).collect();
            let mut north = vec![0.0; south.len()];
            for (r, row) in chunk.chunks_mut(stride).enumerate() {
                let j = j_first + r as isize;
                let mut west = (f.x)(i0 - 1, j);
                for (n, i) in (i0..i1).enumerate() {
                    let east = (f.x)(i, j);
                    north[n] = (f.y)(i, j);
                    let centre = c.at(i, j);
                    let lap = (c.at(i + 1, j) - 2.0 * centre + c.at(i - 1, j)) * idx2
                        + (c.at(i, j + 1) - 2.0 * centre + c.at(i, j - 1)) * idy2;
                    row[i as usize + GHOST] =
                        -(east - west) / dx - (north[n] - south[n]) / dy + nu * lap;
                    west = east;
                }
                std::mem::swap(&mut south, &mut north);
            }
        });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::field::Boundaries;

    /// In a periodic box `R(u)` is a sum of flux differences (and of Laplacians), so over all
    /// faces of a component it telescopes to zero: momentum is conserved. It holds only if every
    /// face's flux is the one its two neighbours share, across the blocks of rows too (29 rows:
    /// two blocks).
    #[test]
    fn convection_conserves_momentum_in_a_periodic_box() {
        let l = Layout {
            nx: 37,
            ny: 29,
            dx: 0.01,
            dy: 0.012,
        };
        let bc = Boundaries {
            periodic_x: true,
            periodic_y: true,
            lid_speed: 0.0,
            inflow: None,
        };
        let mut vel = Velocity::zeros(&l);
        for j in 0..l.ny as isize {
            for i in 0..l.nx as isize {
                let (x, y) = (i as Real * 0.37, j as Real * 0.61);
                vel.u.set(i, j, 0.3 * (x.sin() + (1.7 * y).cos()) + 0.05);
                vel.v.set(i, j, 0.2 * (2.3 * x).cos() * y.sin() - 0.04);
            }
        }
        vel.apply_boundaries(&l, &bc);
        let all = Unknowns {
            i: (0, l.nx),
            j: (0, l.ny),
        };
        let mut out = Velocity::zeros(&l);
        rhs(&l, &vel, 1e-3, all, all, &mut out);
        for (name, a) in [("u", &out.u), ("v", &out.v)] {
            let values: Vec<Real> = (0..l.ny as isize)
                .flat_map(|j| (0..l.nx as isize).map(move |i| (i, j)))
                .map(|(i, j)| a.at(i, j))
                .collect();
            let gross: Real = values.iter().map(|r| r.abs()).sum();
            let net: Real = values.iter().sum();
            assert!(gross > 1.0, "{name}: no convection to speak of ({gross})");
            assert!(net.abs() <= 1e-12 * gross, "{name}: net {net} of gross {gross}");
        }
    }
}
