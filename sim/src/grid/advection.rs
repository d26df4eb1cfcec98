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
#[inline(always)]
fn koren(a: Real, b: Real) -> Real {
    let limited = b.signum()
        * (2.0 * a.abs())
            .min(((b + 2.0 * a) / 3.0).abs())
            .min(2.0 * b.abs());
    // Computed either way and then chosen, so a row of faces runs without branches.
    if a * b <= 0.0 {
        0.0
    } else {
        limited
    }
}

/// The value at the face between `c` and `d` carried by `velocity` (positive from `c` to `d`);
/// `cu` lies upstream of `c`, `dd` downstream of `d`.
#[inline(always)]
pub fn face_value(velocity: Real, cu: Real, c: Real, d: Real, dd: Real) -> Real {
    let from_c = c + 0.5 * koren(c - cu, d - c);
    let from_d = d + 0.5 * koren(d - dd, c - d);
    if velocity >= 0.0 {
        from_c
    } else {
        from_d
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

/// The values of `a` from `(i, j)` on along its row.
#[inline(always)]
fn from(a: &Array, i: isize, j: isize) -> &[Real] {
    &a.data[a.idx(i, j)..]
}

/// What the fluxes across a run of faces read, position by position: the transport velocity
/// `0.5 (ta + tb)` and the transported component at four points, upstream to downstream
/// across the face.
struct FluxRow<'a> {
    ta: &'a [Real],
    tb: &'a [Real],
    p: [&'a [Real]; 4],
}

/// `out = t face_value(t, p)` with `t = 0.5 (ta + tb)` along a run of faces.
#[inline(always)]
fn fluxes(out: &mut [Real], r: FluxRow) {
    let n = out.len();
    let (ta, tb) = (&r.ta[..n], &r.tb[..n]);
    let [p0, p1, p2, p3] = r.p.map(|p| &p[..n]);
    for m in 0..n {
        let t = 0.5 * (ta[m] + tb[m]);
        out[m] = t * face_value(t, p0[m], p1[m], p2[m], p3[m]);
    }
}

/// The two flux rows of one component from its face `(i, j)` on: across the faces between
/// `(i, j)` and `(i + 1, j)`, and between `(i, j)` and `(i, j + 1)`.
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
        x: |i: isize, j: isize| FluxRow {
            ta: from(u, i, j),
            tb: from(u, i + 1, j),
            p: [from(u, i - 1, j), from(u, i, j), from(u, i + 1, j), from(u, i + 2, j)],
        },
        y: |i: isize, j: isize| FluxRow {
            ta: from(v, i - 1, j + 1),
            tb: from(v, i, j + 1),
            p: [from(u, i, j - 1), from(u, i, j), from(u, i, j + 1), from(u, i, j + 2)],
        },
    };
    let fv = Fluxes {
        x: |i: isize, j: isize| FluxRow {
            ta: from(u, i + 1, j - 1),
            tb: from(u, i + 1, j),
            p: [from(v, i - 1, j), from(v, i, j), from(v, i + 1, j), from(v, i + 2, j)],
        },
        y: |i: isize, j: isize| FluxRow {
            ta: from(v, i, j),
            tb: from(v, i, j + 1),
            p: [from(v, i, j - 1), from(v, i, j), from(v, i, j + 1), from(v, i, j + 2)],
        },
    };
    fill(l, u, nu, uk, &fu, &mut out.u);
    fill(l, v, nu, vk, &fv, &mut out.v);
}

/// `-(east - west) / dx - (north - south) / dy + nu lap c` on the unknown faces of one
/// component `c`, blocks of rows in parallel, each row's fluxes a run of faces at a time.
fn fill<'a, X, Y>(l: &Layout, c: &Array, nu: Real, k: Unknowns, f: &Fluxes<X, Y>, out: &mut Array)
where
    X: Fn(isize, isize) -> FluxRow<'a> + Sync,
    Y: Fn(isize, isize) -> FluxRow<'a> + Sync,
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
    let n = (i1 - i0) as usize;
    let interior = &mut out.data[first_row * stride..(first_row + rows) * stride];
    interior
        .par_chunks_mut(ROWS_PER_BLOCK * stride)
        .enumerate()
        .for_each(|(block, chunk)| {
            let j_first = (k.j.0 + block * ROWS_PER_BLOCK) as isize;
            let mut south = vec![0.0; n];
            fluxes(&mut south, (f.y)(i0, j_first - 1));
            let mut north = vec![0.0; n];
            // The x fluxes of a row: faces i0 - 1 to i1 - 1, west of the first to east of the
            // last.
            let mut across = vec![0.0; n + 1];
            for (r, row) in chunk.chunks_mut(stride).enumerate() {
                let j = j_first + r as isize;
                fluxes(&mut across, (f.x)(i0 - 1, j));
                fluxes(&mut north, (f.y)(i0, j));
                let (west, east) = (&across[..n], &across[1..]);
                let centre = &from(c, i0, j)[..n];
                let (cw, ce) = (&from(c, i0 - 1, j)[..n], &from(c, i0 + 1, j)[..n]);
                let (cs, cn) = (&from(c, i0, j - 1)[..n], &from(c, i0, j + 1)[..n]);
                let row = &mut row[i0 as usize + GHOST..][..n];
                for m in 0..n {
                    let lap = (ce[m] - 2.0 * centre[m] + cw[m]) * idx2
                        + (cn[m] - 2.0 * centre[m] + cs[m]) * idy2;
                    row[m] = -(east[m] - west[m]) / dx - (north[m] - south[m]) / dy + nu * lap;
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
            origin: crate::units::Vec2::ZERO,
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
