//! The pressure Poisson equation `div(mu grad phi) = div u*` on the cell centres, with the
//! immersed-boundary fluid fraction `mu` as the face coefficients (BDIM's projection), solved by
//! conjugate gradients preconditioned with one geometric multigrid V-cycle.
//!
//! Written by hand: no well-kept Rust crate offers a cell-centred multigrid for variable
//! coefficients on a staggered grid (the sparse-matrix crates stop at CG/ILU on an assembled
//! matrix, which is an order of magnitude slower here). The V-cycle coarsens cells 2 x 2 by
//! aggregation (an odd count keeps one fine cell in the last coarse cell), each coarse face
//! coefficient the mean of the fine faces it covers, so the coarse operator is the
//! rediscretised one; it smooths with red-black Gauss-Seidel, red then black on the way down and
//! black then red on the way up, which keeps the preconditioner symmetric as CG needs. The
//! V-cycle keeps each level's cells split by colour ([`colours`]), so a sweep runs along
//! contiguous memory, and computes in single precision; the conjugate gradients keep the
//! row-major order of the flow and double precision, in their flexible (Polak-Ribiere) form,
//! which tolerates the preconditioner's rounding.
//!
//! Every sweep and reduction is deterministic: sweeps run in place on one thread, the operator
//! and the dot products run in parallel on large levels but each value or fixed chunk is summed
//! in a fixed order, so serial and parallel runs agree to the last bit.

// Not used by the 2D grid yet (issue 34 item 2): its tests and `preshape bench poisson` call it.
pub mod any_dim;
mod cg;
mod colours;
pub mod timing;

use colours::{Colours, Four, Low, Split};
use crate::units::Real;
use rayon::prelude::*;

/// Fixed length of the chunks a dot product sums in parallel.
const DOT_CHUNK: usize = 4096;
/// Levels with fewer cells than this apply the operator and sum on one thread (on 2 cores the
/// threads only pay from about this size: 2.0 s against 2.3 s at 5 mm, equal at 2.5 mm).
const PARALLEL_CELLS: usize = 1 << 17;
/// Smoothing sweeps before and after each coarse correction (1 measured fastest: 5.1 s against
/// 5.9 s with 2 and 6.8 s with 3 on the tilted pinch at 5 mm).
const SWEEPS: usize = 1;
/// A level this small is solved by sweeps alone.
const COARSEST_CELLS: usize = 64;
/// Sweeps on the coarsest level.
const COARSEST_SWEEPS: usize = 10;

/// One level of the hierarchy: `nx x ny` cells, face coefficients `c = mu * face / distance`.
#[derive(Debug, Clone)]
struct Level {
    nx: usize,
    ny: usize,
    periodic_x: bool,
    periodic_y: bool,
    /// x faces, `(nx + 1) x ny`: face `i` joins cells `i - 1` and `i` (face `nx` is face 0 when
    /// periodic, else a wall with coefficient 0).
    cx: Vec<Real>,
    /// y faces, `nx x (ny + 1)`.
    cy: Vec<Real>,
    diag: Vec<Real>,
    /// Where the cells lie in the V-cycle's colour arrays, and the stencil stored that way.
    colours: Colours,
    stencil: [ColourStencil; 2],
}

/// One colour's cells' face coefficients, diagonal and inverse diagonal, in colour-array order
/// (0 on the padding). The inverse diagonal is 0 for a cell with no open face, which the sweeps
/// then set to 0, the value the solve gives it.
#[derive(Debug, Clone)]
struct ColourStencil {
    west: Vec<Low>,
    east: Vec<Low>,
    south: Vec<Low>,
    north: Vec<Low>,
    diag: Vec<Low>,
    inv_diag: Vec<Low>,
}

impl ColourStencil {
    fn zeros(len: usize) -> ColourStencil {
        ColourStencil {
            west: vec![0.0; len],
            east: vec![0.0; len],
            south: vec![0.0; len],
            north: vec![0.0; len],
            diag: vec![0.0; len],
            inv_diag: vec![0.0; len],
        }
    }

    /// The four face coefficients from index `k` on.
    #[inline(always)]
    fn faces(&self, k: usize) -> Four<'_> {
        Four {
            west: &self.west[k..],
            east: &self.east[k..],
            south: &self.south[k..],
            north: &self.north[k..],
        }
    }
}

/// One row's face coefficients and diagonal, row-major.
struct InteriorRow<'a> {
    cx: &'a [Real],
    cy_south: &'a [Real],
    cy_north: &'a [Real],
    diag: &'a [Real],
}

impl InteriorRow<'_> {
    /// The neighbours' weighted sum at interior column `i`, from this row's values `row` and
    /// those of the rows below and above: west, east, south, north, in that order (the order
    /// every path sums in, so all give the same bits).
    #[inline(always)]
    fn off_diagonal(&self, i: usize, south: &[Real], row: &[Real], north: &[Real]) -> Real {
        self.cx[i] * row[i - 1]
            + self.cx[i + 1] * row[i + 1]
            + self.cy_south[i] * south[i]
            + self.cy_north[i] * north[i]
    }
}

impl Level {
    #[inline]
    fn cxf(&self, i: usize, j: usize) -> Real {
        self.cx[j * (self.nx + 1) + i]
    }
    #[inline]
    fn cyf(&self, i: usize, j: usize) -> Real {
        self.cy[j * self.nx + i]
    }

    fn new(nx: usize, ny: usize, px: bool, py: bool, cx: Vec<Real>, cy: Vec<Real>) -> Level {
        let colours = Colours::new(nx, ny);
        let mut l = Level {
            nx,
            ny,
            periodic_x: px,
            periodic_y: py,
            cx,
            cy,
            diag: Vec::new(),
            colours,
            stencil: [
                ColourStencil::zeros(colours.len()),
                ColourStencil::zeros(colours.len()),
            ],
        };
        if px {
            for j in 0..ny {
                l.cx[j * (nx + 1) + nx] = l.cx[j * (nx + 1)];
            }
        } else {
            for j in 0..ny {
                l.cx[j * (nx + 1)] = 0.0;
                l.cx[j * (nx + 1) + nx] = 0.0;
            }
        }
        if py {
            for i in 0..nx {
                l.cy[ny * nx + i] = l.cy[i];
            }
        } else {
            for i in 0..nx {
                l.cy[i] = 0.0;
                l.cy[ny * nx + i] = 0.0;
            }
        }
        l.diag = (0..nx * ny)
            .map(|k| {
                let (i, j) = (k % nx, k / nx);
                l.cxf(i, j) + l.cxf(i + 1, j) + l.cyf(i, j) + l.cyf(i, j + 1)
            })
            .collect();
        for j in 0..ny {
            for i in 0..nx {
                let (c, q) = colours.cell(i, j);
                let d = l.diag[j * nx + i];
                let (w, e, s, n) = (l.cxf(i, j), l.cxf(i + 1, j), l.cyf(i, j), l.cyf(i, j + 1));
                let st = &mut l.stencil[c];
                (st.west[q], st.east[q]) = (w as Low, e as Low);
                (st.south[q], st.north[q]) = (s as Low, n as Low);
                st.diag[q] = d as Low;
                st.inv_diag[q] = if d > 0.0 { (1.0 / d) as Low } else { 0.0 };
            }
        }
        l
    }

    /// Row `j`'s coefficients as slices, for the interior cells (which then index rows, not the
    /// whole field).
    #[inline(always)]
    fn interior_row(&self, j: usize) -> InteriorRow<'_> {
        let (nx, k0, f0) = (self.nx, j * self.nx, j * (self.nx + 1));
        InteriorRow {
            cx: &self.cx[f0..f0 + nx + 1],
            cy_south: &self.cy[k0..k0 + nx],
            cy_north: &self.cy[k0 + nx..k0 + 2 * nx],
            diag: &self.diag[k0..k0 + nx],
        }
    }

    /// The west, east, south and north neighbours of cell `(i, j)`, across a periodic wrap;
    /// `None` at a wall.
    fn neighbours(&self, i: usize, j: usize) -> [Option<(usize, usize)>; 4] {
        let (nx, ny) = (self.nx, self.ny);
        let back = |k: usize, n: usize, periodic: bool| match k {
            0 => periodic.then_some(n - 1),
            _ => Some(k - 1),
        };
        let ahead = |k: usize, n: usize, periodic: bool| match k + 1 {
            next if next < n => Some(next),
            _ => periodic.then_some(0),
        };
        [
            back(i, nx, self.periodic_x).map(|w| (w, j)),
            ahead(i, nx, self.periodic_x).map(|e| (e, j)),
            back(j, ny, self.periodic_y).map(|s| (i, s)),
            ahead(j, ny, self.periodic_y).map(|n| (i, n)),
        ]
    }

    /// The neighbours' weighted sum at cell `(i, j)` of a row-major field by the general
    /// stencil (walls and wraps).
    fn off_diagonal(&self, x: &[Real], i: usize, j: usize) -> Real {
        let faces = [self.cxf(i, j), self.cxf(i + 1, j), self.cyf(i, j), self.cyf(i, j + 1)];
        let mut s = 0.0;
        for (c, n) in faces.iter().zip(self.neighbours(i, j)) {
            if let Some((ni, nj)) = n {
                s += c * x[nj * self.nx + ni];
            }
        }
        s
    }

    /// The same sum of a colour-split field, with the colour stencil's coefficients, in the
    /// same order (a wall's coefficient is 0 there, so leaving it out adds nothing).
    fn split_off_diagonal(&self, x: &Split, i: usize, j: usize) -> Low {
        let (c, q) = self.colours.cell(i, j);
        let st = &self.stencil[c];
        let faces = [st.west[q], st.east[q], st.south[q], st.north[q]];
        let mut s = 0.0;
        for (f, n) in faces.iter().zip(self.neighbours(i, j)) {
            if let Some((ni, nj)) = n {
                let (nc, nq) = self.colours.cell(ni, nj);
                s += f * x[nc][nq];
            }
        }
        s
    }

    /// `y = A x` on row-major fields. Interior cells take the branch-free sum; the edge cells
    /// the general one (the same expression in the same order, so the result is identical
    /// either way).
    fn apply(&self, x: &[Real], y: &mut [Real]) {
        let (nx, ny) = (self.nx, self.ny);
        rows(y, nx, |j, row| {
            let k0 = j * nx;
            if j == 0 || j + 1 == ny || nx < 3 {
                for (i, out) in row.iter_mut().enumerate() {
                    *out = self.diag[k0 + i] * x[k0 + i] - self.off_diagonal(x, i, j);
                }
                return;
            }
            let r = self.interior_row(j);
            let (xs, xr, xn) = (&x[k0 - nx..k0], &x[k0..k0 + nx], &x[k0 + nx..k0 + 2 * nx]);
            row[0] = self.diag[k0] * x[k0] - self.off_diagonal(x, 0, j);
            for i in 1..nx - 1 {
                row[i] = r.diag[i] * xr[i] - r.off_diagonal(i, xs, xr, xn);
            }
            row[nx - 1] = self.diag[k0 + nx - 1] * x[k0 + nx - 1] - self.off_diagonal(x, nx - 1, j);
        });
    }

    /// Whether row `j` wraps onto the other end of a periodic y axis (its cells all take the
    /// general stencil).
    fn wraps(&self, j: usize) -> bool {
        self.periodic_y && (j == 0 || j + 1 == self.ny)
    }

    /// The rows in the order a sweep visits them: the wrapping rows of a periodic y axis last,
    /// the first before the last (which a plain row-by-row sweep also does; with an odd count
    /// the two rows' cells of one colour are neighbours).
    fn sweep_rows(&self) -> impl Iterator<Item = usize> {
        let ny = self.ny;
        let (inner, wrapping) = if self.periodic_y {
            (1..ny.saturating_sub(1), [Some(0), (ny > 1).then_some(ny - 1)])
        } else {
            (0..ny, [None, None])
        };
        inner.chain(wrapping.into_iter().flatten())
    }

    /// The contiguous run of row `j`'s cells of colour `c` that takes the padded stencil: its
    /// first index, length and column parity (`None` for a wrapping row). A periodic x axis
    /// leaves out the row's end cells, which wrap.
    fn run(&self, c: usize, j: usize) -> Option<(usize, usize, usize)> {
        if self.wraps(j) {
            return None;
        }
        let (n, parity) = self.colours.span(c, j);
        let (start, end) = if self.periodic_x {
            let last = usize::from((self.nx - 1) % 2 == parity);
            (usize::from(parity == 0), n.saturating_sub(last))
        } else {
            (0, n)
        };
        (start < end).then(|| (self.colours.row(j) + start, end - start, parity))
    }

    /// The columns of row `j`'s cells of colour `c` that take the general stencil, in the order
    /// a sweep visits them: all of a wrapping row's, else the ends of a periodic x axis.
    fn general_cells(&self, c: usize, j: usize) -> impl Iterator<Item = usize> {
        let nx = self.nx;
        let all = self.wraps(j);
        // Only the cells returned are visited: a sweep asks for every row.
        let whole_row = ((c + j) % 2..if all { nx } else { 0 }).step_by(2);
        let ends = if self.periodic_x && !all { nx.min(2) } else { 0 };
        let end_cells = [0, nx.saturating_sub(1)]
            .into_iter()
            .take(ends)
            .filter(move |i| (i + j) % 2 == c);
        whole_row.chain(end_cells)
    }

    /// The other colour's values around a run from index `k` with column parity `parity`.
    #[inline(always)]
    fn around<'a>(&self, other: &'a [Low], k: usize, parity: usize) -> Four<'a> {
        let stride = self.colours.stride;
        Four {
            west: &other[k + parity - 1..],
            east: &other[k + parity..],
            south: &other[k - stride..],
            north: &other[k + stride..],
        }
    }

    /// One Gauss-Seidel sweep over the cells of colour `c` (`(i + j) % 2`), in place, on one
    /// thread (a parallel sweep measured slower at these sizes: the halves take tens of
    /// microseconds). The colour's contiguous runs read only the other colour; the cells across
    /// a periodic wrap follow in the order of a plain row-by-row sweep, so the values are those
    /// of one.
    fn sweep(&self, x: &mut Split, b: &Split, c: usize) {
        let st = &self.stencil[c];
        for j in self.sweep_rows() {
            if let Some((k, n, parity)) = self.run(c, j) {
                let (this, other) = colours::this_and_other(x, c);
                let around = self.around(other, k, parity);
                colours::relax(&mut this[k..k + n], &b[c][k..], &st.inv_diag[k..], st.faces(k), around);
            }
            for i in self.general_cells(c, j) {
                let q = self.colours.cell(i, j).1;
                let off = self.split_off_diagonal(x, i, j);
                x[c][q] = (b[c][q] + off) * st.inv_diag[q];
            }
        }
    }

    /// `r = b - A x` on colour-split fields.
    fn residual(&self, x: &Split, b: &Split, r: &mut Split) {
        for c in 0..2 {
            let st = &self.stencil[c];
            for j in 0..self.ny {
                if let Some((k, n, parity)) = self.run(c, j) {
                    let around = self.around(&x[1 - c], k, parity);
                    let out = &mut r[c][k..k + n];
                    colours::residual(out, &b[c][k..], &st.diag[k..], &x[c][k..], st.faces(k), around);
                }
                for i in self.general_cells(c, j) {
                    let q = self.colours.cell(i, j).1;
                    let off = self.split_off_diagonal(x, i, j);
                    r[c][q] = b[c][q] - (st.diag[q] * x[c][q] - off);
                }
            }
        }
    }

    /// The coarse right-hand side: each coarse cell the sum of the (up to) four fine residuals
    /// it covers, in row-major order; `row` holds one coarse row.
    fn restrict(&self, coarse: &Level, r: &Split, rc: &mut Split, row: &mut [Low]) {
        let (fine, cg) = (self.colours, coarse.colours);
        let n = cg.nx;
        let row = &mut row[..n];
        for jc in 0..cg.ny {
            // Fine row 2 jc holds columns 2 ic (colour 0) and 2 ic + 1 (colour 1) at position ic,
            // row 2 jc + 1 the other way round; a missing row or column is padding, 0.
            let (lo, hi) = (fine.row(2 * jc), fine.row(2 * jc + 1));
            let (a, b) = (&r[0][lo..lo + n], &r[1][lo..lo + n]);
            let (c, d) = (&r[1][hi..hi + n], &r[0][hi..hi + n]);
            for ic in 0..n {
                row[ic] = ((a[ic] + b[ic]) + c[ic]) + d[ic];
            }
            let base = cg.row(jc);
            for (ic, v) in row.iter().enumerate() {
                rc[(ic + jc) % 2][base + ic / 2] = *v;
            }
        }
    }

    /// Adds the coarse correction `ec` to every fine cell it covers; `row` holds one coarse row.
    fn prolong(&self, coarse: &Level, ec: &Split, x: &mut Split, row: &mut [Low]) {
        let (fine, cg) = (self.colours, coarse.colours);
        let row = &mut row[..cg.nx];
        for jc in 0..cg.ny {
            let base = cg.row(jc);
            for (ic, v) in row.iter_mut().enumerate() {
                *v = ec[(ic + jc) % 2][base + ic / 2];
            }
            for j in (2 * jc..2 * jc + 2).filter(|j| *j < self.ny) {
                for (c, xc) in x.iter_mut().enumerate() {
                    // Position m is column 2 m + parity, under coarse column m.
                    let (n, _) = fine.span(c, j);
                    let k = fine.row(j);
                    xc[k..k + n].iter_mut().zip(&row[..n]).for_each(|(x, e)| *x += e);
                }
            }
        }
    }

    /// The next coarser level, or `None` when this one is the coarsest.
    fn coarsen(&self) -> Option<Level> {
        if self.nx * self.ny <= COARSEST_CELLS || self.nx < 4 || self.ny < 4 {
            return None;
        }
        let (cnx, cny) = (self.nx.div_ceil(2), self.ny.div_ceil(2));
        let mut cx = vec![0.0; (cnx + 1) * cny];
        for jc in 0..cny {
            for ic in 0..=cnx {
                let i = (2 * ic).min(self.nx);
                let rows = (2 * jc..(2 * jc + 2).min(self.ny)).map(|j| self.cxf(i, j));
                cx[jc * (cnx + 1) + ic] = 0.5 * rows.sum::<Real>();
            }
        }
        let mut cy = vec![0.0; cnx * (cny + 1)];
        for jc in 0..=cny {
            let j = (2 * jc).min(self.ny);
            for ic in 0..cnx {
                let cols = (2 * ic..(2 * ic + 2).min(self.nx)).map(|i| self.cyf(i, j));
                cy[jc * cnx + ic] = 0.5 * cols.sum::<Real>();
            }
        }
        Some(Level::new(
            cnx,
            cny,
            self.periodic_x,
            self.periodic_y,
            cx,
            cy,
        ))
    }
}

/// `f(j, row)` for every row of `data` (`nx` wide), in parallel on large levels.
fn rows(data: &mut [Real], nx: usize, f: impl Fn(usize, &mut [Real]) + Sync) {
    if data.len() < PARALLEL_CELLS {
        data.chunks_mut(nx).enumerate().for_each(|(j, r)| f(j, r));
    } else {
        data.par_chunks_mut(nx)
            .enumerate()
            .for_each(|(j, r)| f(j, r));
    }
}

/// The colour-split vectors a V-cycle needs on one level, allocated once with the hierarchy:
/// the level's right-hand side, its correction, and (above the coarsest) its residual and one
/// coarse row for the transfers.
#[derive(Debug, Clone)]
struct Work {
    rhs: Split,
    x: Split,
    residual: Split,
    coarse_row: Vec<Low>,
}

/// The hierarchy for one set of face coefficients.
#[derive(Debug, Clone)]
pub struct Poisson {
    levels: Vec<Level>,
    /// One per level.
    work: Vec<Work>,
}

/// How a solve went.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SolveReport {
    pub iterations: usize,
    /// Final `|b - A x| / |b|` (2-norms); 0 for a zero right-hand side.
    pub relative_residual: Real,
    pub converged: bool,
}

/// Independent partial sums of one chunk's dot product: a single running sum waits on the
/// latency of each addition (2-4x slower at 200 x 200 cells, measured); lanes let the
/// additions overlap.
const DOT_LANES: usize = 8;

/// The dot product of one chunk, summed in [`DOT_LANES`] lanes and then a fixed tree.
fn chunk_dot(x: &[Real], y: &[Real]) -> Real {
    let mut lanes = [0.0; DOT_LANES];
    let (xs, ys) = (x.chunks_exact(DOT_LANES), y.chunks_exact(DOT_LANES));
    let tail: Real = xs
        .remainder()
        .iter()
        .zip(ys.remainder())
        .map(|(p, q)| p * q)
        .sum();
    for (a, b) in xs.zip(ys) {
        for l in 0..DOT_LANES {
            lanes[l] += a[l] * b[l];
        }
    }
    let [a, b, c, d, e, f, g, h] = lanes;
    ((a + b) + (c + d)) + ((e + f) + (g + h)) + tail
}

/// Dot product summed in fixed chunks in a fixed order.
pub fn dot(a: &[Real], b: &[Real]) -> Real {
    if a.len() < PARALLEL_CELLS {
        return a
            .chunks(DOT_CHUNK)
            .zip(b.chunks(DOT_CHUNK))
            .map(|(x, y)| chunk_dot(x, y))
            .fold(0.0, |s, c| s + c);
    }
    let parts: Vec<Real> = a
        .par_chunks(DOT_CHUNK)
        .zip(b.par_chunks(DOT_CHUNK))
        .map(|(x, y)| chunk_dot(x, y))
        .collect();
    parts.iter().sum()
}

impl Poisson {
    /// Builds the hierarchy from the finest face coefficients (`cx`: `(nx+1) x ny`, `cy`:
    /// `nx x (ny+1)`, row-major), already scaled by face length over distance.
    pub fn new(
        nx: usize,
        ny: usize,
        periodic: (bool, bool),
        cx: Vec<Real>,
        cy: Vec<Real>,
    ) -> Poisson {
        let mut levels = vec![Level::new(nx, ny, periodic.0, periodic.1, cx, cy)];
        while let Some(c) = levels.last().and_then(Level::coarsen) {
            levels.push(c);
        }
        let work = levels
            .iter()
            .enumerate()
            .map(|(k, l)| {
                let coarse = levels.get(k + 1);
                Work {
                    rhs: l.colours.zeros(),
                    x: l.colours.zeros(),
                    residual: coarse.map_or([Vec::new(), Vec::new()], |_| l.colours.zeros()),
                    coarse_row: vec![0.0; coarse.map_or(0, |c| c.nx)],
                }
            })
            .collect();
        Poisson { levels, work }
    }

    /// Whether cell `k` takes part (some face of it is open to the fluid).
    pub fn active(&self, k: usize) -> bool {
        self.levels[0].diag[k] > 0.0
    }

    /// `y = A x` on the finest level.
    pub fn apply(&self, x: &[Real], y: &mut [Real]) {
        self.levels[0].apply(x, y);
    }

    /// One V-cycle on `levels[0]` (the `levels` and `work` from some level down), improving
    /// `work[0].x` for `A x = work[0].rhs`.
    fn v_cycle(levels: &[Level], work: &mut [Work]) {
        let l = &levels[0];
        let Some((w, deeper)) = work.split_first_mut() else {
            return;
        };
        let (b, x) = (&w.rhs, &mut w.x);
        let Some(c) = levels.get(1) else {
            for _ in 0..COARSEST_SWEEPS {
                l.sweep(x, b, 0);
                l.sweep(x, b, 1);
            }
            for _ in 0..COARSEST_SWEEPS {
                l.sweep(x, b, 1);
                l.sweep(x, b, 0);
            }
            return;
        };
        for _ in 0..SWEEPS {
            l.sweep(x, b, 0);
            l.sweep(x, b, 1);
        }
        l.residual(x, b, &mut w.residual);
        let coarse = &mut deeper[0];
        l.restrict(c, &w.residual, &mut coarse.rhs, &mut w.coarse_row);
        coarse.x.iter_mut().for_each(|v| v.fill(0.0));
        Poisson::v_cycle(&levels[1..], deeper);
        l.prolong(c, &deeper[0].x, x, &mut w.coarse_row);
        for _ in 0..SWEEPS {
            l.sweep(x, b, 1);
            l.sweep(x, b, 0);
        }
    }

    /// `z = M r`, one V-cycle from zero: the preconditioner, on row-major fields.
    fn precondition(&mut self, r: &[Real], z: &mut [Real]) {
        let (fine, w) = (self.levels[0].colours, &mut self.work[0]);
        fine.split(r, &mut w.rhs);
        w.x.iter_mut().for_each(|v| v.fill(0.0));
        Poisson::v_cycle(&self.levels, &mut self.work);
        fine.join(&self.work[0].x, z);
    }

    /// Solves `A x = b` from the start `x` to `|r| <= tol |b|` or `max_iterations` (see
    /// [`cg::solve`]).
    pub fn solve(
        &mut self,
        b: &mut [Real],
        x: &mut [Real],
        tol: Real,
        max_iterations: usize,
    ) -> SolveReport {
        cg::solve(self, b, x, tol, max_iterations)
    }
}

impl cg::Preconditioned for Poisson {
    fn active(&self, k: usize) -> bool {
        Poisson::active(self, k)
    }

    fn apply(&self, x: &[Real], y: &mut [Real]) {
        Poisson::apply(self, x, y);
    }

    fn precondition(&mut self, r: &[Real], z: &mut [Real]) {
        Poisson::precondition(self, r, z);
    }
}

/// The pressure solve as the flow needs it, over the dimension: an operator `-div(c grad)` built
/// from each axis's face coefficients, then solved to a tolerance from a warm start.
pub trait PressureSolver<const D: usize>: Sized {
    /// The operator on `n` cells from `faces[a]`, the coefficients of the faces normal to axis
    /// `a` (`n + e_a` of them, axis 0 fastest), already scaled by face area over distance.
    fn build(n: [usize; D], periodic: [bool; D], faces: [Vec<Real>; D]) -> Self;

    /// Solves `A x = b` from the start `x` to `|r| <= tol |b|` or `max_iterations`.
    fn solve_to(&mut self, b: &mut [Real], x: &mut [Real], tol: Real, max_iterations: usize) -> SolveReport;
}

/// The 2D grid's own solver (single-precision, colour-split V-cycle).
impl PressureSolver<2> for Poisson {
    fn build(n: [usize; 2], periodic: [bool; 2], [cx, cy]: [Vec<Real>; 2]) -> Self {
        Poisson::new(n[0], n[1], (periodic[0], periodic[1]), cx, cy)
    }

    fn solve_to(&mut self, b: &mut [Real], x: &mut [Real], tol: Real, max_iterations: usize) -> SolveReport {
        self.solve(b, x, tol, max_iterations)
    }
}

/// The solver written over the dimension, from each cell's lower faces.
impl<const D: usize> PressureSolver<D> for any_dim::Poisson<D> {
    fn build(n: [usize; D], periodic: [bool; D], faces: [Vec<Real>; D]) -> Self {
        let cells = any_dim::Cells { n };
        let count: usize = n.iter().product();
        let lower = std::array::from_fn(|a| {
            let mut ext = n;
            ext[a] += 1;
            (0..count)
                .map(|k| {
                    let p = cells.index(k);
                    let (mut f, mut stride) = (0, 1);
                    for b in 0..D {
                        f += p[b] * stride;
                        stride *= ext[b];
                    }
                    faces[a][f]
                })
                .collect()
        });
        any_dim::Poisson::with_periodic(cells, periodic, lower)
    }

    fn solve_to(&mut self, b: &mut [Real], x: &mut [Real], tol: Real, max_iterations: usize) -> SolveReport {
        self.solve(b, x, tol, max_iterations)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn uniform(nx: usize, ny: usize, periodic: (bool, bool)) -> Poisson {
        Poisson::new(
            nx,
            ny,
            periodic,
            vec![1.0; (nx + 1) * ny],
            vec![1.0; nx * (ny + 1)],
        )
    }

    #[test]
    fn solves_a_neumann_problem_to_tolerance_in_few_iterations() {
        for (nx, ny) in [(64, 64), (75, 41)] {
            let mut p = uniform(nx, ny, (false, false));
            // A right-hand side with zero mean: a smooth mode plus a point source and sink.
            let mut b: Vec<Real> = (0..nx * ny)
                .map(|k| {
                    let (i, j) = ((k % nx) as Real, (k / nx) as Real);
                    (3.0 * i / nx as Real).sin() * (2.0 * j / ny as Real).cos()
                })
                .collect();
            b[5 * nx + 7] += 10.0;
            b[30 * nx + 40] -= 10.0;
            let mut x = vec![0.0; nx * ny];
            let rep = p.solve(&mut b, &mut x, 1e-10, 100);
            assert!(rep.converged, "{rep:?}");
            assert!(rep.iterations < 30, "{rep:?}");
            let mut ax = vec![0.0; nx * ny];
            p.apply(&x, &mut ax);
            let err = ax
                .iter()
                .zip(&b)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, Real::max);
            assert!(err < 1e-8, "max residual {err}");
        }
    }

    /// Uneven face coefficients with a closed block of cells (all faces 0) inside.
    fn uneven(nx: usize, ny: usize, periodic: (bool, bool)) -> Poisson {
        let closed = |i: usize, j: usize| (10..14).contains(&i) && (8..12).contains(&j);
        let coefficient = |k: usize| 0.1 + ((k * 2_654_435_761) % 1000) as Real / 997.0;
        let cx = (0..(nx + 1) * ny)
            .map(|f| {
                let (i, j) = (f % (nx + 1), f / (nx + 1));
                if closed(i, j) || (i > 0 && closed(i - 1, j)) {
                    0.0
                } else {
                    coefficient(f)
                }
            })
            .collect();
        let cy = (0..nx * (ny + 1))
            .map(|f| {
                let (i, j) = (f % nx, f / nx);
                if closed(i, j) || (j > 0 && closed(i, j - 1)) {
                    0.0
                } else {
                    coefficient(f + 17)
                }
            })
            .collect();
        Poisson::new(nx, ny, periodic, cx, cy)
    }

    /// Walls, wraps of even and odd counts (an odd wrap joins cells of one colour), levels too
    /// small for the contiguous runs.
    const SHAPES: [(usize, usize, (bool, bool)); 7] = [
        (37, 23, (false, false)),
        (36, 25, (true, false)),
        (35, 24, (true, true)),
        (33, 27, (true, true)),
        (24, 36, (false, true)),
        (2, 5, (true, false)),
        (1, 3, (true, true)),
    ];

    fn pattern(n: usize, a: usize, m: usize) -> Vec<Real> {
        (0..n).map(|k| ((k * a) % m) as Real / 7.0 - 4.0).collect()
    }

    /// The general stencil's neighbour sum at `(i, j)` of a row-major field in [`Low`], the
    /// face coefficients rounded from the level's own.
    fn reference_off_diagonal(l: &Level, x: &[Low], i: usize, j: usize) -> Low {
        let faces = [l.cxf(i, j), l.cxf(i + 1, j), l.cyf(i, j), l.cyf(i, j + 1)];
        let mut s: Low = 0.0;
        for (c, n) in faces.iter().zip(l.neighbours(i, j)) {
            if let Some((ni, nj)) = n {
                s += *c as Low * x[nj * l.nx + ni];
            }
        }
        s
    }

    /// The plain row-major Gauss-Seidel sweep, cell after cell in row order, by the general
    /// stencil: what the colour-split sweep must reproduce.
    fn reference_sweep(l: &Level, x: &mut [Low], b: &[Low], colour: usize) {
        for j in 0..l.ny {
            for i in ((colour + j) % 2..l.nx).step_by(2) {
                let k = j * l.nx + i;
                let inv = if l.diag[k] > 0.0 { (1.0 / l.diag[k]) as Low } else { 0.0 };
                x[k] = (b[k] + reference_off_diagonal(l, x, i, j)) * inv;
            }
        }
    }

    /// `b - A x` row-major in [`Low`].
    fn reference_residual(l: &Level, x: &[Low], b: &[Low]) -> Vec<Low> {
        (0..l.nx * l.ny)
            .map(|k| {
                let (i, j) = (k % l.nx, k / l.nx);
                b[k] - (l.diag[k] as Low * x[k] - reference_off_diagonal(l, x, i, j))
            })
            .collect()
    }

    /// The V-cycle written on row-major fields with the reference sweep.
    fn reference_v_cycle(levels: &[Level], b: &[Low], x: &mut [Low]) {
        let l = &levels[0];
        let Some(c) = levels.get(1) else {
            for colours in [[0, 1], [1, 0]] {
                for _ in 0..COARSEST_SWEEPS {
                    colours.iter().for_each(|k| reference_sweep(l, x, b, *k));
                }
            }
            return;
        };
        reference_sweep(l, x, b, 0);
        reference_sweep(l, x, b, 1);
        let r = reference_residual(l, x, b);
        let mut rc = vec![0.0; c.nx * c.ny];
        for (k, v) in r.iter().enumerate() {
            rc[(k / l.nx / 2) * c.nx + (k % l.nx) / 2] += v;
        }
        let mut ec = vec![0.0; c.nx * c.ny];
        reference_v_cycle(&levels[1..], &rc, &mut ec);
        for (k, v) in x.iter_mut().enumerate() {
            *v += ec[(k / l.nx / 2) * c.nx + (k % l.nx) / 2];
        }
        reference_sweep(l, x, b, 1);
        reference_sweep(l, x, b, 0);
    }

    fn widened(x: &[Low]) -> Vec<Real> {
        x.iter().map(|v| Real::from(*v)).collect()
    }

    /// The colour-split sweep, residual and V-cycle against the row-major ones, bit for bit, on
    /// walls and wraps with closed cells among them.
    #[test]
    fn colour_split_cycle_matches_the_row_major_one_bit_for_bit() {
        for (nx, ny, periodic) in SHAPES {
            let mut p = uneven(nx, ny, periodic);
            let (n, l) = (nx * ny, &p.levels[0]);
            let (x, b) = (pattern(n, 7919, 113), pattern(n, 104_729, 61));
            let low = |v: &[Real]| -> Vec<Low> { v.iter().map(|v| *v as Low).collect() };
            let (x_low, b_low) = (low(&x), low(&b));
            let g = l.colours;
            let (mut xs, mut bs) = (g.zeros(), g.zeros());
            g.split(&x, &mut xs);
            g.split(&b, &mut bs);

            let r = reference_residual(l, &x_low, &b_low);
            let (mut rs, mut joined) = (g.zeros(), vec![0.0; n]);
            l.residual(&xs, &bs, &mut rs);
            g.join(&rs, &mut joined);
            assert_eq!(joined, widened(&r), "residual, {nx} x {ny}, periodic {periodic:?}");

            let mut reference = x_low.clone();
            for colour in [0, 1, 1, 0] {
                reference_sweep(l, &mut reference, &b_low, colour);
                l.sweep(&mut xs, &bs, colour);
            }
            g.join(&xs, &mut joined);
            assert_eq!(joined, widened(&reference), "sweep, {nx} x {ny}, periodic {periodic:?}");
            assert_ne!(reference, x_low, "the sweep changed nothing");
            assert!(xs.iter().flatten().all(|v| v.is_finite()));

            let mut z = vec![0.0; n];
            let mut reference = vec![0.0; n];
            reference_v_cycle(&p.levels, &b_low, &mut reference);
            p.precondition(&b, &mut z);
            assert!(p.levels.len() > 1 || nx * ny <= COARSEST_CELLS);
            assert_eq!(z, widened(&reference), "V-cycle, {nx} x {ny}, periodic {periodic:?}");
            // The padding stays 0 (walls need it so).
            let w = &p.work[0];
            for (c, array) in w.x.iter().chain(&w.rhs).enumerate() {
                for (k, v) in array.iter().enumerate() {
                    let (row, position) = ((k / g.stride) as isize - 1, (k % g.stride) as isize - 1);
                    let cell = (0..ny as isize).contains(&row)
                        && (0..g.span(c % 2, row.max(0) as usize).0 as isize).contains(&position);
                    assert!(cell || *v == 0.0, "padding {k} of colour {c} is {v}");
                }
            }
        }
    }

    #[test]
    fn periodic_and_serial_parallel_identical() {
        // Over PARALLEL_CELLS, so the finest level takes the parallel paths; odd in y, so the
        // periodic wrap joins cells of one colour.
        let (nx, ny) = (400, 331);
        let mut p = uniform(nx, ny, (true, true));
        let mk = || -> Vec<Real> {
            (0..nx * ny)
                .map(|k| ((k * 7919) % 97) as Real - 48.0)
                .collect()
        };
        let mut x1 = vec![0.0; nx * ny];
        let r1 = p.solve(&mut mk(), &mut x1, 1e-10, 200);
        assert!(r1.converged, "{r1:?}");
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .expect("pool");
        let mut p2 = p.clone();
        let x2 = pool.install(|| {
            let mut x = vec![0.0; nx * ny];
            p2.solve(&mut mk(), &mut x, 1e-10, 200);
            x
        });
        assert_eq!(x1, x2);
    }
}
