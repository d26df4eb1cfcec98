//! The explicit part of the momentum equation on the MAC grid: `R(u) = -div(u u) + nu lap u`.
//!
//! Convection is in conservative (flux) form. Each flux is the central transport velocity times
//! the transported component at the flux point, reconstructed upwind with the Koren limiter
//! (Koren 1993): the third-order upwind-biased (kappa = 1/3) interpolation where the field is
//! smooth, limited to first-order upwind at extrema, so the scheme is TVD and stays free of
//! wiggles at the scenes' cell Reynolds numbers (`U dx / nu` ~ 10^3 with water on a 1 cm grid),
//! where central differencing would ring and first-order upwind would smear the wake. The
//! viscous term is the 5-point Laplacian; walls enter through the ghost values.

use super::field::{for_each_index, shifted, Array, Layout, Velocity, GHOST};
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

/// Which faces of a component are unknowns (the others are boundary values): `lo[a] <= p[a] <
/// hi[a]` along each axis.
#[derive(Debug, Clone, Copy)]
pub struct Unknowns<const D: usize = 2> {
    pub lo: [usize; D],
    pub hi: [usize; D],
}

/// Rows of `R(u)` one task computes in turn: within a block each row's fluxes across axis 1
/// (south) are the row below's north fluxes, reused; each block computes its first row's anew.
/// Fluxes across the axes above 1 are computed on both sides of every row.
const ROWS_PER_BLOCK: usize = 16;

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

/// The fluxes of component `c` across axis `d`, along axis 0 from the face `p` on: between
/// `p` and `p + e_d`, carried by component `d` at the flux point (the mean of its two faces
/// there, `p + e_d - e_c` and `p + e_d`).
#[inline(always)]
fn flux_row<const D: usize>(vel: &Velocity<D>, c: usize, d: usize, p: [isize; D]) -> FluxRow<'_> {
    let (uc, ud) = (&vel.c[c], &vel.c[d]);
    let up = shifted(p, d, 1);
    FluxRow {
        ta: ud.from(shifted(up, c, -1)),
        tb: ud.from(up),
        p: [uc.from(shifted(p, d, -1)), uc.from(p), uc.from(up), uc.from(shifted(p, d, 2))],
    }
}

/// `R(u)` for every component into `out`, on the unknown faces `k[c]` of each (ghosts of `vel`
/// filled).
///
/// Each flux is computed once and used by the two faces it separates (the east flux of one
/// face is the west flux of the next; along axis 1 within a block of rows), with the same
/// expression either side, so the result is what a face-by-face evaluation gives, to the last
/// bit.
pub fn rhs<const D: usize>(
    l: &Layout<D>,
    vel: &Velocity<D>,
    nu: Real,
    k: [Unknowns<D>; D],
    out: &mut Velocity<D>,
) {
    for (c, out) in out.c.iter_mut().enumerate() {
        fill(l, vel, c, nu, k[c], out);
    }
}

/// One block of rows along axis 1: its part of the output and the index of its first row.
struct Block<'a, const D: usize> {
    rows: &'a mut [Real],
    first: [isize; D],
}

/// The blocks of rows of `out` over the unknowns `k`, in memory order, each a disjoint slice.
fn blocks<'a, const D: usize>(out: &'a mut Array<D>, k: Unknowns<D>) -> Vec<Block<'a, D>> {
    let s = out.strides();
    let g = GHOST as isize;
    let mut lo = k.lo.map(|x| x as isize);
    let mut hi = k.hi.map(|x| x as isize);
    // One entry per row block: the first row's index (axis 0 at the row's start).
    lo[0] = 0;
    hi[0] = 1;
    let mut starts = Vec::new();
    let (j0, j1) = (k.lo[1] as isize, k.hi[1] as isize);
    lo[1] = 0;
    hi[1] = 1;
    for_each_index(lo, hi, |p| {
        let mut j = j0;
        while j < j1 {
            let rows = (j1 - j).min(ROWS_PER_BLOCK as isize);
            let mut first = p;
            first[1] = j;
            starts.push((first, rows as usize));
            j += rows;
        }
    });
    let mut rest = &mut out.data[..];
    let mut taken = 0;
    let mut out_blocks = Vec::with_capacity(starts.len());
    for (first, rows) in starts {
        let mut row_start = first;
        row_start[0] = -g;
        let begin = (0..D).map(|a| (row_start[a] + g) * s[a] as isize).sum::<isize>() as usize;
        let (_, tail) = std::mem::take(&mut rest).split_at_mut(begin - taken);
        let (block, tail) = tail.split_at_mut(rows * s[1]);
        out_blocks.push(Block { rows: block, first });
        rest = tail;
        taken = begin + rows * s[1];
    }
    out_blocks
}

/// `-sum_d (flux(p + e_d / 2) - flux(p - e_d / 2)) / h_d + nu lap c` on the unknown faces of
/// component `c`, blocks of rows in parallel, each row's fluxes a run of faces at a time.
fn fill<const D: usize>(
    l: &Layout<D>,
    vel: &Velocity<D>,
    c: usize,
    nu: Real,
    k: Unknowns<D>,
    out: &mut Array<D>,
) {
    assert!(D >= 2, "rows along x, blocks along y");
    if (0..D).any(|a| k.hi[a] <= k.lo[a]) {
        return;
    }
    let h = l.h;
    let ih2 = h.map(|h| 1.0 / (h * h));
    let stride = out.strides()[1];
    let n = k.hi[0] - k.lo[0];
    let i0 = k.lo[0] as isize;
    let comp = &vel.c[c];
    blocks(out, k).into_par_iter().for_each(|block| {
        let mut p = block.first;
        p[0] = i0;
        // Per axis above 0: the fluxes below and above the row.
        let mut below: [Vec<Real>; D] = std::array::from_fn(|_| vec![0.0; n]);
        let mut above: [Vec<Real>; D] = std::array::from_fn(|_| vec![0.0; n]);
        fluxes(&mut below[1], flux_row(vel, c, 1, shifted(p, 1, -1)));
        // The x fluxes of a row: faces i0 - 1 to i1 - 1, west of the first to east of the last.
        let mut across = vec![0.0; n + 1];
        for (r, row) in block.rows.chunks_mut(stride).enumerate() {
            let mut p = block.first;
            p[0] = i0;
            p[1] += r as isize;
            fluxes(&mut across, flux_row(vel, c, 0, shifted(p, 0, -1)));
            for d in 1..D {
                fluxes(&mut above[d], flux_row(vel, c, d, p));
                if d > 1 {
                    fluxes(&mut below[d], flux_row(vel, c, d, shifted(p, d, -1)));
                }
            }
            let (west, east) = (&across[..n], &across[1..n + 1]);
            let centre = &comp.from(p)[..n];
            let lower: [&[Real]; D] = std::array::from_fn(|d| &comp.from(shifted(p, d, -1))[..n]);
            let upper: [&[Real]; D] = std::array::from_fn(|d| &comp.from(shifted(p, d, 1))[..n]);
            let (fa, fb): ([&[Real]; D], [&[Real]; D]) = (
                std::array::from_fn(|d| &above[d][..n]),
                std::array::from_fn(|d| &below[d][..n]),
            );
            let row = &mut row[i0 as usize + GHOST..][..n];
            for m in 0..n {
                let mut convection = -(east[m] - west[m]) / h[0];
                let mut lap = (upper[0][m] - 2.0 * centre[m] + lower[0][m]) * ih2[0];
                for d in 1..D {
                    convection = convection - (fa[d][m] - fb[d][m]) / h[d];
                    lap = lap + (upper[d][m] - 2.0 * centre[m] + lower[d][m]) * ih2[d];
                }
                row[m] = convection + nu * lap;
            }
            std::mem::swap(&mut below[1], &mut above[1]);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::field::Boundaries;

    /// `R(u)` of a smooth, non-trivial periodic field on `n` cells of sizes `h`; returns each
    /// component's net and gross sums over its faces.
    fn periodic_sums<const D: usize>(n: [usize; D], h: [Real; D]) -> [(Real, Real); D] {
        let l = Layout {
            n,
            h,
            origin: [0.0; D],
        };
        let bc = Boundaries {
            periodic: [true; D],
            ..Boundaries::closed()
        };
        let mut vel = Velocity::zeros(&l);
        let cells = n.map(|n| n as isize);
        for (c, a) in vel.c.iter_mut().enumerate() {
            for_each_index([0; D], cells, |p| {
                let x: [Real; D] = std::array::from_fn(|d| p[d] as Real * (0.37 + 0.24 * d as Real));
                let value = (0..D)
                    .map(|d| (0.3 - 0.1 * c as Real) * ((1.0 + d as Real + c as Real) * x[d]).sin())
                    .sum::<Real>()
                    + 0.05 * (c as Real - 0.5);
                a.put(p, value);
            });
        }
        vel.apply_boundaries(&l, &bc);
        let all = Unknowns { lo: [0; D], hi: n };
        let mut out = Velocity::zeros(&l);
        rhs(&l, &vel, 1e-3, [all; D], &mut out);
        std::array::from_fn(|c| {
            let mut sums = (0.0, 0.0);
            for_each_index([0; D], cells, |p| {
                let r = out.c[c].get(p);
                sums = (sums.0 + r, sums.1 + r.abs());
            });
            sums
        })
    }

    /// In a periodic box `R(u)` is a sum of flux differences (and of Laplacians), so over all
    /// faces of a component it telescopes to zero: momentum is conserved. It holds only if every
    /// face's flux is the one its two neighbours share, across the blocks of rows too (29 and 21
    /// rows: two blocks), in 2D and in 3D (where the fluxes across z are computed on both sides
    /// of a row).
    #[test]
    fn convection_conserves_momentum_in_a_periodic_box() {
        let two = periodic_sums([37, 29], [0.01, 0.012]);
        let three = periodic_sums([13, 21, 9], [0.01, 0.012, 0.009]);
        for (name, (net, gross)) in two.into_iter().chain(three).enumerate() {
            assert!(gross > 1.0, "{name}: no convection to speak of ({gross})");
            assert!(net.abs() <= 1e-12 * gross, "{name}: net {net} of gross {gross}");
        }
    }
}
