//! The pressure Poisson equation `div(c grad phi) = b` on a box of cells in any dimension,
//! written once over `D` (issue 34 item 2, after WaterLily.jl's kernels over
//! `CartesianIndex{N}`): conjugate gradients preconditioned by one geometric multigrid V-cycle.
//!
//! Cells are coarsened 2 per axis by aggregation (an odd count keeps one fine cell in the last
//! coarse one), each coarse face coefficient half the sum of the `2^(D-1)` fine faces it covers
//! (the rediscretised operator). The V-cycle smooths with red-black Gauss-Seidel by the parity
//! of the cell's index sum, red then black going down and black then red coming up (a symmetric
//! preconditioner). It keeps each level's cells split by colour ([`split`](super::split)), so
//! that a sweep runs along contiguous memory, and computes in single precision; the conjugate
//! gradients (`cg.rs`) keep the flow's row-major order and double precision, in their flexible
//! (Polak-Ribiere) form, which tolerates the preconditioner's rounding.
//!
//! Every sweep and reduction is deterministic: a sweep of one colour updates rows that read only
//! the other colour, so they may run on any thread; the rows across a periodic wrap (whose
//! cells of one colour can be neighbours when the count is odd) follow on one thread, in memory
//! order; dot products sum fixed chunks in a fixed order. Serial and parallel runs agree to the
//! last bit, and in 2D the values are those of a plain row-by-row Gauss-Seidel sweep (tested).

use super::split::{self, row_parity, Around, Layout, Low, Split};
use super::{SolveReport, PARALLEL_CELLS};
use rayon::prelude::*;

/// A level this small is solved by sweeps alone.
const COARSEST_CELLS: usize = 64;
/// Sweeps on the coarsest level, each way.
const COARSEST_SWEEPS: usize = 10;

/// Cell counts along each axis, x fastest in memory.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Cells<const D: usize> {
    pub n: [usize; D],
}

impl<const D: usize> Cells<D> {
    fn len(&self) -> usize {
        self.n.iter().product()
    }

    /// Distance in memory between a cell and its neighbour along each axis.
    pub fn strides(&self) -> [usize; D] {
        let mut s = [1; D];
        for a in 1..D {
            s[a] = s[a - 1] * self.n[a - 1];
        }
        s
    }

    /// The index of cell `k` along each axis.
    pub fn index(&self, mut k: usize) -> [usize; D] {
        self.n.map(|n| {
            let i = k % n;
            k /= n;
            i
        })
    }

    /// The cell at index `i`.
    pub fn cell(&self, i: [usize; D]) -> usize {
        let s = self.strides();
        (0..D).map(|a| i[a] * s[a]).sum()
    }
}

/// One row of cells along x, as the level's loops visit it.
#[derive(Debug, Clone)]
struct RowPlan<const D: usize> {
    /// Its first cell in row-major order.
    start: usize,
    /// Its index along each axis (0 along x).
    index: [usize; D],
    /// The index of its position 0 in the colour arrays.
    base: usize,
    /// The parity of its index sum.
    parity: usize,
    /// On a periodic wrap of an axis other than x: every cell takes the general stencil, after
    /// the other rows.
    wraps: bool,
    /// Strictly inside the box along every axis other than x.
    interior: bool,
}

/// One colour's cells' face coefficients below and above along each axis, diagonal and inverse
/// diagonal, in colour-array order (0 on the padding). The inverse diagonal is 0 for a cell with
/// no open face, which the sweeps then set to 0, the value the solve gives it.
#[derive(Debug, Clone)]
struct Stencil<const D: usize> {
    down: [Vec<Low>; D],
    up: [Vec<Low>; D],
    diag: Vec<Low>,
    inv_diag: Vec<Low>,
}

impl<const D: usize> Stencil<D> {
    fn zeros(len: usize) -> Stencil<D> {
        Stencil {
            down: std::array::from_fn(|_| vec![0.0; len]),
            up: std::array::from_fn(|_| vec![0.0; len]),
            diag: vec![0.0; len],
            inv_diag: vec![0.0; len],
        }
    }

    /// The face coefficients from index `k` on.
    #[inline(always)]
    fn faces(&self, k: usize) -> Around<'_, D> {
        Around {
            down: std::array::from_fn(|a| &self.down[a][k..]),
            up: std::array::from_fn(|a| &self.up[a][k..]),
        }
    }
}

/// One level: for each cell and axis, the coefficient of the face below it along that axis (0
/// at the box's lower wall); the face above a cell is its upper neighbour's lower face (0 at
/// the upper wall; across a periodic side, the first cell's).
#[derive(Debug, Clone)]
struct Level<const D: usize> {
    cells: Cells<D>,
    /// Periodic along each axis: the lower face of a cell at index 0 joins it to the last.
    periodic: [bool; D],
    lower: [Vec<f64>; D],
    diag: Vec<f64>,
    layout: Layout<D>,
    /// Every row, in memory order.
    rows: Vec<RowPlan<D>>,
    /// For each padded row of the colour arrays, the row it holds (`None`: padding).
    padded_rows: Vec<Option<usize>>,
    stencil: [Stencil<D>; 2],
}

impl<const D: usize> Level<D> {
    fn new(cells: Cells<D>, periodic: [bool; D], lower: [Vec<f64>; D]) -> Level<D> {
        let layout = Layout::new(cells.n);
        let n = cells.n;
        let rows: Vec<RowPlan<D>> = layout
            .rows()
            .enumerate()
            .map(|(q, r)| RowPlan {
                start: q * n[0],
                index: r,
                base: layout.row(r),
                parity: row_parity(r),
                wraps: (1..D).any(|a| periodic[a] && (r[a] == 0 || r[a] + 1 == n[a])),
                interior: (1..D).all(|a| r[a] > 0 && r[a] + 1 < n[a]),
            })
            .collect();
        let mut padded_rows = vec![None; layout.len() / layout.row_len()];
        for (q, plan) in rows.iter().enumerate() {
            padded_rows[plan.base / layout.row_len()] = Some(q);
        }
        let mut level = Level {
            cells,
            periodic,
            lower,
            diag: Vec::new(),
            layout,
            rows,
            padded_rows,
            stencil: [Stencil::zeros(layout.len()), Stencil::zeros(layout.len())],
        };
        let (nx, s) = (n[0], cells.strides());
        let mut diag = vec![0.0; cells.len()];
        for plan in &level.rows {
            // The offset to each cell's upper neighbour along the axes other than x.
            let above: [Option<usize>; D] = std::array::from_fn(|a| {
                let j = level.neighbour(plan.index, a, true).filter(|_| a > 0)?;
                Some(plan.start + j[a] * s[a] - plan.index[a] * s[a])
            });
            for i0 in 0..nx {
                let (k, c, q) = (plan.start + i0, (i0 + plan.parity) % 2, plan.base + i0 / 2);
                let mut sum = 0.0;
                for a in 0..D {
                    let below = level.lower[a][k];
                    let upper = match a {
                        0 if i0 + 1 < nx => level.lower[0][k + 1],
                        0 if periodic[0] => level.lower[0][plan.start],
                        0 => 0.0,
                        _ => above[a].map_or(0.0, |m| level.lower[a][m + i0]),
                    };
                    sum = if a == 0 { below + upper } else { sum + below + upper };
                    let st = &mut level.stencil[c];
                    (st.down[a][q], st.up[a][q]) = (below as Low, upper as Low);
                }
                diag[k] = sum;
                let st = &mut level.stencil[c];
                st.diag[q] = sum as Low;
                st.inv_diag[q] = if sum > 0.0 { (1.0 / sum) as Low } else { 0.0 };
            }
        }
        level.diag = diag;
        level
    }

    /// The neighbour of cell `i` along axis `a`, below or above, across a periodic side;
    /// `None` at a wall.
    #[inline]
    fn neighbour(&self, i: [usize; D], a: usize, above: bool) -> Option<[usize; D]> {
        let (n, mut j) = (self.cells.n[a], i);
        j[a] = match (above, i[a]) {
            (false, 0) if self.periodic[a] => n - 1,
            (false, 0) => return None,
            (false, k) => k - 1,
            (true, k) if k + 1 < n => k + 1,
            (true, _) if self.periodic[a] => 0,
            (true, _) => return None,
        };
        Some(j)
    }

    /// The coefficient of the face above cell `i` along `a` (0 at a wall).
    #[cfg(test)]
    fn upper_face(&self, i: [usize; D], a: usize) -> f64 {
        self.neighbour(i, a, true)
            .map_or(0.0, |j| self.lower[a][self.cells.cell(j)])
    }

    /// `sum over neighbours of c x_neighbour` at cell `i` of a row-major field by the general
    /// stencil (walls and wraps), axis by axis, below before above.
    fn off_diagonal(&self, x: &[f64], i: [usize; D]) -> f64 {
        let k = self.cells.cell(i);
        let mut sum = 0.0;
        for a in 0..D {
            if let Some(j) = self.neighbour(i, a, false) {
                sum += self.lower[a][k] * x[self.cells.cell(j)];
            }
            if let Some(j) = self.neighbour(i, a, true) {
                let m = self.cells.cell(j);
                sum += self.lower[a][m] * x[m];
            }
        }
        sum
    }

    /// The same sum of a colour-split field read through `value(colour, index)`, with the
    /// colour stencil's coefficients, in the same order (a wall's coefficient is 0 there, so
    /// leaving it out adds nothing).
    fn split_off_diagonal(&self, value: impl Fn(usize, usize) -> Low, i: [usize; D]) -> Low {
        let (c, q) = self.layout.cell(i);
        let st = &self.stencil[c];
        let mut sum = 0.0;
        for a in 0..D {
            for (above, face) in [(false, st.down[a][q]), (true, st.up[a][q])] {
                if let Some(j) = self.neighbour(i, a, above) {
                    let (nc, nq) = self.layout.cell(j);
                    sum += face * value(nc, nq);
                }
            }
        }
        sum
    }

    /// `y = A x` on row-major fields, rows in parallel on a large level. Interior cells take the
    /// branch-free sum, the others the general one (the same expression in the same order, so
    /// the result is identical either way).
    fn apply(&self, x: &[f64], y: &mut [f64]) {
        let nx = self.cells.n[0];
        let s = self.cells.strides();
        let visit = |(plan, out): (&RowPlan<D>, &mut [f64])| {
            let k0 = plan.start;
            let general = |i0: usize| {
                let mut i = plan.index;
                i[0] = i0;
                self.diag[k0 + i0] * x[k0 + i0] - self.off_diagonal(x, i)
            };
            if !plan.interior || nx < 3 {
                out.iter_mut().enumerate().for_each(|(i0, o)| *o = general(i0));
                return;
            }
            fn row(v: &[f64], k: usize, nx: usize) -> &[f64] {
                &v[k..k + nx]
            }
            let (xr, cx, diag) = (row(x, k0, nx), row(&self.lower[0], k0, nx), row(&self.diag, k0, nx));
            let x_down: [&[f64]; D] = std::array::from_fn(|a| row(x, k0 - s[a] * usize::from(a > 0), nx));
            let x_up: [&[f64]; D] = std::array::from_fn(|a| row(x, k0 + s[a] * usize::from(a > 0), nx));
            let c_down: [&[f64]; D] = std::array::from_fn(|a| row(&self.lower[a], k0, nx));
            let c_up: [&[f64]; D] = std::array::from_fn(|a| row(&self.lower[a], k0 + s[a] * usize::from(a > 0), nx));
            out[0] = general(0);
            for i in 1..nx - 1 {
                let mut sum = cx[i] * xr[i - 1] + cx[i + 1] * xr[i + 1];
                for a in 1..D {
                    sum += c_down[a][i] * x_down[a][i];
                    sum += c_up[a][i] * x_up[a][i];
                }
                out[i] = diag[i] * xr[i] - sum;
            }
            out[nx - 1] = general(nx - 1);
        };
        if y.len() < PARALLEL_CELLS {
            self.rows.iter().zip(y.chunks_mut(nx)).for_each(visit);
        } else {
            self.rows.par_iter().zip(y.par_chunks_mut(nx)).for_each(visit);
        }
    }

    /// `f(row, values, offset)` for each padded row of colour array `values` that holds a row of
    /// the level (`offset`: where the row's values start in the array), in parallel on a large
    /// level.
    fn for_each_row(&self, values: &mut [Low], f: impl Fn(&RowPlan<D>, &mut [Low], usize) + Sync) {
        let len = self.layout.row_len();
        let visit = |(p, chunk): (usize, &mut [Low])| {
            if let Some(q) = self.padded_rows[p] {
                f(&self.rows[q], chunk, p * len);
            }
        };
        if self.cells.len() < PARALLEL_CELLS {
            values.chunks_mut(len).enumerate().for_each(visit);
        } else {
            values.par_chunks_mut(len).enumerate().for_each(visit);
        }
    }

    /// The contiguous run of a row's cells of colour `c` that takes the padded stencil: its
    /// first index, length and column parity (`None` for a wrapping row). A periodic x axis
    /// leaves out the row's end cells, which wrap.
    fn run(&self, c: usize, plan: &RowPlan<D>) -> Option<(usize, usize, usize)> {
        if plan.wraps {
            return None;
        }
        let (n, parity) = self.layout.span(c, plan.parity);
        let (start, end) = if self.periodic[0] {
            let last = usize::from((self.cells.n[0] - 1) % 2 == parity);
            (usize::from(parity == 0), n.saturating_sub(last))
        } else {
            (0, n)
        };
        (start < end).then(|| (plan.base + start, end - start, parity))
    }

    /// The columns of a row's cells of colour `c` that take the general stencil, in the order a
    /// sweep visits them: all of a wrapping row's, else the ends of a periodic x axis.
    fn general_columns(&self, c: usize, plan: &RowPlan<D>) -> impl Iterator<Item = usize> {
        let nx = self.cells.n[0];
        let all = plan.wraps;
        let parity = plan.parity;
        let whole_row = ((c + parity) % 2..if all { nx } else { 0 }).step_by(2);
        let ends = if self.periodic[0] && !all { nx.min(2) } else { 0 };
        let end_cells = [0, nx.saturating_sub(1)]
            .into_iter()
            .take(ends)
            .filter(move |i| (i + parity) % 2 == c);
        whole_row.chain(end_cells)
    }

    /// The other colour's values around a run from index `k` with column parity `parity`.
    #[inline(always)]
    fn around<'a>(&self, other: &'a [Low], k: usize, parity: usize) -> Around<'a, D> {
        let s = self.layout.stride;
        Around {
            down: std::array::from_fn(|a| if a == 0 { &other[k + parity - 1..] } else { &other[k - s[a]..] }),
            up: std::array::from_fn(|a| if a == 0 { &other[k + parity..] } else { &other[k + s[a]..] }),
        }
    }

    /// The cell of a row at column `i0`, and its index in the colour arrays.
    #[inline(always)]
    fn at(plan: &RowPlan<D>, i0: usize) -> ([usize; D], usize) {
        let mut i = plan.index;
        i[0] = i0;
        (i, plan.base + i0 / 2)
    }

    /// One Gauss-Seidel sweep over the cells of colour `c`, in place. The rows that do not
    /// wrap read only the other colour and run in parallel on a large level; a periodic x
    /// axis's end cells follow their row's run; the wrapping rows come last, on one thread in
    /// memory order, so that the values are those of a plain row-by-row sweep.
    fn sweep(&self, x: &mut Split, b: &Split, c: usize) {
        let st = &self.stencil[c];
        let (this, other) = split::this_and_other(x, c);
        self.for_each_row(this, |plan, row, offset| {
            if plan.wraps {
                return;
            }
            if let Some((k, n, parity)) = self.run(c, plan) {
                let around = self.around(other, k, parity);
                let out = &mut row[k - offset..k - offset + n];
                split::relax(out, &b[c][k..], &st.inv_diag[k..], st.faces(k), around);
            }
            for i0 in self.general_columns(c, plan) {
                let (i, q) = Self::at(plan, i0);
                // A non-wrapping row's cells of this colour meet only along x, within the row.
                let off = self.split_off_diagonal(|nc, nq| if nc == c { row[nq - offset] } else { other[nq] }, i);
                row[q - offset] = (b[c][q] + off) * st.inv_diag[q];
            }
        });
        for plan in self.rows.iter().filter(|p| p.wraps) {
            for i0 in self.general_columns(c, plan) {
                let (i, q) = Self::at(plan, i0);
                let off = self.split_off_diagonal(|nc, nq| x[nc][nq], i);
                x[c][q] = (b[c][q] + off) * st.inv_diag[q];
            }
        }
    }

    /// `r = b - A x` on colour-split fields.
    fn residual(&self, x: &Split, b: &Split, r: &mut Split) {
        for (c, rc) in r.iter_mut().enumerate() {
            let st = &self.stencil[c];
            self.for_each_row(rc, |plan, row, offset| {
                if let Some((k, n, parity)) = self.run(c, plan) {
                    let around = self.around(&x[1 - c], k, parity);
                    let out = &mut row[k - offset..k - offset + n];
                    split::residual(out, &b[c][k..], &st.diag[k..], &x[c][k..], st.faces(k), around);
                }
                for i0 in self.general_columns(c, plan) {
                    let (i, q) = Self::at(plan, i0);
                    let off = self.split_off_diagonal(|nc, nq| x[nc][nq], i);
                    row[q - offset] = b[c][q] - (st.diag[q] * x[c][q] - off);
                }
            });
        }
    }

    /// The fine rows a coarse row covers, in memory order (axis 1 fastest): each row's
    /// indices, which may reach `n` (the padding) when a count is odd.
    fn covered_rows(coarse: &RowPlan<D>) -> impl Iterator<Item = [usize; D]> + '_ {
        (0..1usize << (D - 1)).map(move |o| {
            let mut r = coarse.index;
            for a in 1..D {
                r[a] = 2 * coarse.index[a] + ((o >> (a - 1)) & 1);
            }
            r
        })
    }

    /// The coarse right-hand side: each coarse cell the sum of the (up to) `2^D` fine
    /// residuals it covers, in row-major order; coarse planes in parallel on a large level.
    fn restrict(&self, coarse: &Level<D>, r: &Split, rc: &mut Split) {
        let (fine, n) = (self.layout, coarse.cells.n[0]);
        let rows = coarse.layout.rows_per_plane();
        let buffer = || vec![0.0; n];
        coarse.layout.for_each_plane(rc, 1, buffer, |row, p, rc, offset| {
            for plan in &coarse.rows[p * rows..(p + 1) * rows] {
                // A fine row holds columns 2 ic and 2 ic + 1 at position ic, the even ones in
                // the array of its parity; a missing row or column is padding, 0.
                for (o, f) in Self::covered_rows(plan).enumerate() {
                    let (k, parity) = (fine.row(f), row_parity(f));
                    let (even, odd) = (&r[parity][k..k + n], &r[1 - parity][k..k + n]);
                    let pairs = row.iter_mut().zip(even.iter().zip(odd));
                    if o == 0 {
                        pairs.for_each(|(v, (e, d))| *v = e + d);
                    } else {
                        pairs.for_each(|(v, (e, d))| *v = (*v + e) + d);
                    }
                }
                for (ic, v) in row.iter().enumerate() {
                    rc[(ic + plan.parity) % 2][plan.base - offset + ic / 2] = *v;
                }
            }
        });
    }

    /// Adds the coarse correction `ec` to every fine cell it covers; each coarse plane's two
    /// fine planes in parallel on a large level.
    fn prolong(&self, coarse: &Level<D>, ec: &Split, x: &mut Split) {
        let fine = self.layout;
        let (n, rows) = (coarse.cells.n[0], coarse.layout.rows_per_plane());
        fine.for_each_plane(x, 2, || vec![0.0; n], |row, p, mut x, offset| {
            for plan in &coarse.rows[p * rows..(p + 1) * rows] {
                for (ic, v) in row.iter_mut().enumerate() {
                    *v = ec[(ic + plan.parity) % 2][plan.base + ic / 2];
                }
                for f in Self::covered_rows(plan).filter(|f| (1..D).all(|a| f[a] < self.cells.n[a])) {
                    let (k, p) = (fine.row(f) - offset, row_parity(f));
                    for (c, xc) in x.iter_mut().enumerate() {
                        // Position m is column 2 m + parity, under coarse column m.
                        let (n, _) = fine.span(c, p);
                        xc[k..k + n].iter_mut().zip(&row[..n]).for_each(|(x, e)| *x += e);
                    }
                }
            }
        });
    }

    /// The next coarser level, or `None` when this one is the coarsest.
    fn coarsen(&self) -> Option<Level<D>> {
        if self.cells.len() <= COARSEST_CELLS || self.cells.n.iter().any(|n| *n < 4) {
            return None;
        }
        let coarse = Cells {
            n: self.cells.n.map(|n| n.div_ceil(2)),
        };
        let mut lower: [Vec<f64>; D] = std::array::from_fn(|_| vec![0.0; coarse.len()]);
        for plan in &self.rows {
            let base = coarse.cell(plan.index.map(|i| i / 2));
            for i0 in 0..self.cells.n[0] {
                let (k, kc) = (plan.start + i0, base + i0 / 2);
                for a in 0..D {
                    // The fine faces at even positions along `a` are the coarse cell's lower face.
                    let even = if a == 0 { i0 } else { plan.index[a] };
                    if even.is_multiple_of(2) {
                        lower[a][kc] += 0.5 * self.lower[a][k];
                    }
                }
            }
        }
        Some(Level::new(coarse, self.periodic, lower))
    }
}

/// The colour-split vectors a V-cycle needs on one level, allocated once with the hierarchy:
/// the level's right-hand side, its correction, and (above the coarsest) its residual.
#[derive(Debug, Clone)]
struct Work {
    rhs: Split,
    x: Split,
    residual: Split,
}

/// The hierarchy for one set of face coefficients, with each level's work vectors.
#[derive(Debug, Clone)]
pub struct Poisson<const D: usize> {
    levels: Vec<Level<D>>,
    work: Vec<Work>,
}

impl<const D: usize> Poisson<D> {
    /// The hierarchy from the finest level's lower-face coefficients per axis (already scaled
    /// by face area over distance; 0 on the box's lower walls, which are not read), in a closed
    /// box.
    pub fn new(cells: Cells<D>, lower: [Vec<f64>; D]) -> Poisson<D> {
        Self::with_periodic(cells, [false; D], lower)
    }

    /// The same, periodic along the axes `periodic` names: there the lower face of the first
    /// cell is the face it shares with the last.
    pub fn with_periodic(cells: Cells<D>, periodic: [bool; D], mut lower: [Vec<f64>; D]) -> Poisson<D> {
        assert!(D >= 2, "a pressure solve in one dimension needs no multigrid");
        for (a, c) in lower.iter_mut().enumerate() {
            assert_eq!(c.len(), cells.len(), "axis {a}: one lower face per cell");
            if periodic[a] {
                continue;
            }
            // The cells at index 0 along `a`: the first `stride` of every block of `n_a` of them.
            let stride = cells.strides()[a];
            for block in c.chunks_mut(stride * cells.n[a]) {
                block[..stride].fill(0.0);
            }
        }
        let mut levels = vec![Level::new(cells, periodic, lower)];
        while let Some(c) = levels.last().and_then(Level::coarsen) {
            levels.push(c);
        }
        let work = levels
            .iter()
            .enumerate()
            .map(|(k, l)| {
                let coarse = levels.get(k + 1);
                Work {
                    rhs: l.layout.zeros(),
                    x: l.layout.zeros(),
                    residual: coarse.map_or([Vec::new(), Vec::new()], |_| l.layout.zeros()),
                }
            })
            .collect();
        Poisson { levels, work }
    }

    /// The hierarchy from the flow's face coefficients: `faces[a]` holds those of the faces
    /// normal to axis `a`, `n + e_a` of them with axis 0 fastest (the walls' and, across a
    /// periodic side, the last one are not read), already scaled by face area over distance.
    pub fn from_faces(n: [usize; D], periodic: [bool; D], faces: [Vec<f64>; D]) -> Poisson<D> {
        let cells = Cells { n };
        let rows = Layout::new(n);
        let lower = std::array::from_fn(|a| {
            let mut ext = n;
            ext[a] += 1;
            let faces_of = Cells { n: ext };
            // A row of cells' lower faces are a row of the face array.
            let mut lower = Vec::with_capacity(cells.len());
            for r in rows.rows() {
                let f = faces_of.cell(r);
                lower.extend_from_slice(&faces[a][f..f + n[0]]);
            }
            lower
        });
        Self::with_periodic(cells, periodic, lower)
    }

    /// Levels of the hierarchy, finest first.
    #[cfg(test)]
    pub fn depth(&self) -> usize {
        self.levels.len()
    }

    /// `y = A x` on the finest level (`A = -div(c grad)`, positive semi-definite).
    #[cfg(test)]
    pub fn apply(&self, x: &[f64], y: &mut [f64]) {
        self.levels[0].apply(x, y);
    }

    /// One V-cycle on `levels[0]` (the `levels` and `work` from some level down), improving
    /// `work[0].x` for `A x = work[0].rhs`.
    fn v_cycle(levels: &[Level<D>], work: &mut [Work]) {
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
        l.sweep(x, b, 0);
        l.sweep(x, b, 1);
        l.residual(x, b, &mut w.residual);
        let coarse = &mut deeper[0];
        l.restrict(c, &w.residual, &mut coarse.rhs);
        coarse.x.iter_mut().for_each(|v| v.fill(0.0));
        Self::v_cycle(&levels[1..], deeper);
        l.prolong(c, &deeper[0].x, x);
        l.sweep(x, b, 1);
        l.sweep(x, b, 0);
    }

    /// `z = M r`, one V-cycle from zero: the preconditioner, on row-major fields.
    fn precondition(&mut self, r: &[f64], z: &mut [f64]) {
        let (fine, w) = (self.levels[0].layout, &mut self.work[0]);
        fine.split(r, &mut w.rhs);
        w.x.iter_mut().for_each(|v| v.fill(0.0));
        Self::v_cycle(&self.levels, &mut self.work);
        fine.join(&self.work[0].x, z);
    }

    /// Solves `A x = b` from the start `x` to `|r| <= tol |b|` or `max_iterations`, by the
    /// conjugate gradients of [`super::cg::solve`].
    pub fn solve(
        &mut self,
        b: &mut [f64],
        x: &mut [f64],
        tol: f64,
        max_iterations: usize,
    ) -> SolveReport {
        super::cg::solve(self, b, x, tol, max_iterations)
    }
}

impl<const D: usize> super::cg::Preconditioned for Poisson<D> {
    fn active(&self, k: usize) -> bool {
        self.levels[0].diag[k] > 0.0
    }

    fn apply(&self, x: &[f64], y: &mut [f64]) {
        self.levels[0].apply(x, y);
    }

    fn precondition(&mut self, r: &[f64], z: &mut [f64]) {
        Poisson::precondition(self, r, z);
    }
}

/// Lower-face coefficients of a box of cells holding a ball: 1 in the water, `inside` on the
/// faces within `radius` (in cells) of the box's middle (a body's faces carry 1e-3 of the
/// water's). For the tests and `preshape bench poisson`.
pub(crate) fn ball<const D: usize>(cells: Cells<D>, radius: f64, inside: f64) -> [Vec<f64>; D] {
    std::array::from_fn(|a| {
        (0..cells.len())
            .map(|k| {
                let i = cells.index(k);
                // The face below cell `i` along `a`, at i[a] - 1/2.
                let r2: f64 = (0..D)
                    .map(|b| {
                        let x = i[b] as f64 + if b == a { 0.0 } else { 0.5 };
                        (x - 0.5 * cells.n[b] as f64).powi(2)
                    })
                    .sum();
                if r2.sqrt() < radius {
                    inside
                } else {
                    1.0
                }
            })
            .collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `b = A x_true` for a smooth `x_true`; the solve recovers `x_true` (less its mean).
    fn recovers<const D: usize>(n: [usize; D], radius: f64, inside: f64) -> SolveReport {
        let cells = Cells { n };
        let mut p = Poisson::new(cells, ball(cells, radius, inside));
        let truth: Vec<f64> = (0..cells.len())
            .map(|k| {
                let i = cells.index(k);
                (0..D)
                    .map(|a| (std::f64::consts::PI * (i[a] as f64 + 0.5) / n[a] as f64 * (a + 1) as f64).cos())
                    .sum()
            })
            .collect();
        let mut b = vec![0.0; cells.len()];
        p.apply(&truth, &mut b);
        let mut x = vec![0.0; cells.len()];
        let report = p.solve(&mut b, &mut x, 1e-10, 200);
        assert!(report.converged, "{n:?}: {report:?}");
        let mean = truth.iter().sum::<f64>() / truth.len() as f64;
        let worst = x
            .iter()
            .zip(&truth)
            .map(|(x, t)| (x - (t - mean)).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-6, "{n:?}: worst {worst}");
        report
    }

    /// In 2D and in 3D, with and without a body a thousand times less permeable than the
    /// water (the solids' coefficients), the solve recovers a known field, and the iterations
    /// stay few as the grid is refined (the multigrid's point).
    #[test]
    fn solves_in_two_and_three_dimensions_in_iterations_that_do_not_grow() {
        let levels = Poisson::new(Cells { n: [128, 128] }, ball(Cells { n: [128, 128] }, 0.0, 1.0));
        assert_eq!(levels.depth(), 5, "128, 64, 32, 16 and 8 cells a side");
        let plain2 = [recovers([32, 32], 0.0, 1.0), recovers([128, 128], 0.0, 1.0)];
        let body2 = [recovers([32, 32], 8.0, 1e-3), recovers([128, 128], 32.0, 1e-3)];
        let plain3 = [recovers([16, 16, 16], 0.0, 1.0), recovers([32, 32, 32], 0.0, 1.0)];
        let body3 = [recovers([16, 16, 16], 4.0, 1e-3), recovers([32, 32, 32], 8.0, 1e-3)];
        // Odd counts and unequal sides coarsen too.
        recovers([37, 23], 5.0, 1e-3);
        recovers([19, 12, 27], 4.0, 1e-3);
        for (what, pair) in [("2D", plain2), ("2D body", body2), ("3D", plain3), ("3D body", body3)] {
            println!("{what}: {} and {} iterations", pair[0].iterations, pair[1].iterations);
            assert!(pair[1].iterations <= pair[0].iterations + 6, "{what}: {pair:?}");
            assert!(pair[1].iterations <= 40, "{what}: {pair:?}");
        }
    }

    /// Uneven lower-face coefficients with a closed block of cells (every face 0) inside.
    fn uneven<const D: usize>(n: [usize; D]) -> [Vec<f64>; D] {
        let cells = Cells { n };
        let closed = |i: [usize; D]| (0..D).all(|a| (n[a] / 3..n[a] / 3 + 3).contains(&i[a]));
        std::array::from_fn(|a| {
            (0..cells.len())
                .map(|k| {
                    let i = cells.index(k);
                    let mut below = i;
                    below[a] = i[a].wrapping_sub(1);
                    if closed(i) || (i[a] > 0 && closed(below)) {
                        0.0
                    } else {
                        0.1 + ((k * 2_654_435_761 + 17 * a) % 1000) as f64 / 997.0
                    }
                })
                .collect()
        })
    }

    fn pattern(n: usize, a: usize, m: usize) -> Vec<f64> {
        (0..n).map(|k| ((k * a) % m) as f64 / 7.0 - 4.0).collect()
    }

    /// The general stencil's neighbour sum at cell `i` of a row-major field in [`Low`], the
    /// face coefficients rounded from the level's own.
    fn reference_off_diagonal<const D: usize>(l: &Level<D>, x: &[Low], i: [usize; D]) -> Low {
        let k = l.cells.cell(i);
        let mut s: Low = 0.0;
        for a in 0..D {
            for above in [false, true] {
                if let Some(j) = l.neighbour(i, a, above) {
                    let face = if above { l.upper_face(i, a) } else { l.lower[a][k] };
                    s += face as Low * x[l.cells.cell(j)];
                }
            }
        }
        s
    }

    /// The plain row-major Gauss-Seidel sweep over one colour, cell after cell in memory order,
    /// by the general stencil: what the colour-split sweep must reproduce.
    fn reference_sweep<const D: usize>(l: &Level<D>, x: &mut [Low], b: &[Low], colour: usize) {
        for k in 0..l.cells.len() {
            let i = l.cells.index(k);
            if i.iter().sum::<usize>() % 2 == colour {
                let inv = if l.diag[k] > 0.0 { (1.0 / l.diag[k]) as Low } else { 0.0 };
                x[k] = (b[k] + reference_off_diagonal(l, x, i)) * inv;
            }
        }
    }

    /// `b - A x` row-major in [`Low`].
    fn reference_residual<const D: usize>(l: &Level<D>, x: &[Low], b: &[Low]) -> Vec<Low> {
        (0..l.cells.len())
            .map(|k| b[k] - (l.diag[k] as Low * x[k] - reference_off_diagonal(l, x, l.cells.index(k))))
            .collect()
    }

    /// The V-cycle written on row-major fields with the reference sweep.
    fn reference_v_cycle<const D: usize>(levels: &[Level<D>], b: &[Low], x: &mut [Low]) {
        let l = &levels[0];
        let Some(c) = levels.get(1) else {
            for colours in [[0, 1], [1, 0]] {
                for _ in 0..COARSEST_SWEEPS {
                    colours.iter().for_each(|k| reference_sweep(l, x, b, *k));
                }
            }
            return;
        };
        let coarse_of = |k: usize| c.cells.cell(l.cells.index(k).map(|i| i / 2));
        reference_sweep(l, x, b, 0);
        reference_sweep(l, x, b, 1);
        let r = reference_residual(l, x, b);
        let mut rc = vec![0.0; c.cells.len()];
        for (k, v) in r.iter().enumerate() {
            rc[coarse_of(k)] += v;
        }
        let mut ec = vec![0.0; c.cells.len()];
        reference_v_cycle(&levels[1..], &rc, &mut ec);
        for (k, v) in x.iter_mut().enumerate() {
            *v += ec[coarse_of(k)];
        }
        reference_sweep(l, x, b, 1);
        reference_sweep(l, x, b, 0);
    }

    fn widened(x: &[Low]) -> Vec<f64> {
        x.iter().map(|v| f64::from(*v)).collect()
    }

    /// The colour-split sweep, residual and V-cycle against the row-major ones, bit for bit.
    fn matches_the_row_major_cycle<const D: usize>(n: [usize; D], periodic: [bool; D]) {
        let cells = Cells { n };
        let mut p = Poisson::with_periodic(cells, periodic, uneven(n));
        let (len, l) = (cells.len(), &p.levels[0]);
        let what = format!("{n:?}, periodic {periodic:?}");
        let (x, b) = (pattern(len, 7919, 113), pattern(len, 104_729, 61));
        let low = |v: &[f64]| -> Vec<Low> { v.iter().map(|v| *v as Low).collect() };
        let (x_low, b_low) = (low(&x), low(&b));
        let g = l.layout;
        let (mut xs, mut bs) = (g.zeros(), g.zeros());
        g.split(&x, &mut xs);
        g.split(&b, &mut bs);

        let r = reference_residual(l, &x_low, &b_low);
        let (mut rs, mut joined) = (g.zeros(), vec![0.0; len]);
        l.residual(&xs, &bs, &mut rs);
        g.join(&rs, &mut joined);
        assert_eq!(joined, widened(&r), "residual, {what}");

        let mut reference = x_low.clone();
        for colour in [0, 1, 1, 0] {
            reference_sweep(l, &mut reference, &b_low, colour);
            l.sweep(&mut xs, &bs, colour);
        }
        g.join(&xs, &mut joined);
        assert_eq!(joined, widened(&reference), "sweep, {what}");
        assert_ne!(reference, x_low, "the sweep changed nothing, {what}");
        assert!(xs.iter().flatten().all(|v| v.is_finite()));

        let mut z = vec![0.0; len];
        let mut reference = vec![0.0; len];
        reference_v_cycle(&p.levels, &b_low, &mut reference);
        p.precondition(&b, &mut z);
        assert!(p.levels.len() > 1 || len <= COARSEST_CELLS, "{what}");
        assert_eq!(z, widened(&reference), "V-cycle, {what}");
        // The padding stays 0 (walls need it so).
        let mut holds_a_cell = [vec![false; g.len()], vec![false; g.len()]];
        for k in 0..len {
            let (c, q) = g.cell(cells.index(k));
            holds_a_cell[c][q] = true;
        }
        for w in &p.work {
            for (c, array) in w.x.iter().enumerate().chain(w.rhs.iter().enumerate()) {
                if w.x[0].len() != g.len() {
                    continue;
                }
                for (q, v) in array.iter().enumerate() {
                    assert!(holds_a_cell[c][q] || *v == 0.0, "padding {q} of colour {c} is {v}, {what}");
                }
            }
        }
    }

    /// Walls, wraps of even and odd counts (an odd wrap joins cells of one colour), closed
    /// cells, levels too small for the contiguous runs, and (the last of each) levels large
    /// enough for the parallel paths.
    #[test]
    fn colour_split_cycle_matches_the_row_major_one_bit_for_bit() {
        for (n, periodic) in [
            ([37, 23], [false, false]),
            ([36, 25], [true, false]),
            ([35, 24], [true, true]),
            ([33, 27], [true, true]),
            ([24, 36], [false, true]),
            ([2, 5], [true, false]),
            ([1, 3], [true, true]),
            ([401, 331], [true, true]),
        ] {
            matches_the_row_major_cycle(n, periodic);
        }
        for (n, periodic) in [
            ([13, 10, 9], [false; 3]),
            ([12, 11, 10], [true, true, false]),
            ([9, 8, 11], [true; 3]),
            ([10, 12, 8], [false, true, true]),
            ([11, 9, 12], [false, false, true]),
            ([2, 5, 3], [true, false, true]),
            ([1, 3, 2], [true; 3]),
            ([64, 64, 33], [false, true, true]),
        ] {
            matches_the_row_major_cycle(n, periodic);
        }
    }

    /// A Neumann problem (a smooth mode, a point source and a sink) solved to its tolerance in
    /// few iterations, the residual checked by the operator.
    #[test]
    fn solves_a_neumann_problem_to_tolerance_in_few_iterations() {
        for n in [[64, 64], [75, 41]] {
            let cells = Cells { n };
            let mut p = Poisson::new(cells, ball(cells, 0.0, 1.0));
            let [nx, ny] = n;
            let mut b: Vec<f64> = (0..nx * ny)
                .map(|k| {
                    let (i, j) = ((k % nx) as f64, (k / nx) as f64);
                    (3.0 * i / nx as f64).sin() * (2.0 * j / ny as f64).cos()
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
            let err = ax.iter().zip(&b).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            assert!(err < 1e-8, "max residual {err}");
        }
    }

    /// One thread and every thread give the same solution to the bit, in 2D and 3D, on boxes
    /// large enough for the parallel paths, periodic with an odd count (cells of one colour
    /// meet across the wrap).
    #[test]
    fn periodic_and_serial_parallel_identical() {
        fn both<const D: usize>(n: [usize; D], periodic: [bool; D]) {
            let cells = Cells { n };
            let mut p = Poisson::with_periodic(cells, periodic, uneven(n));
            let mk = || -> Vec<f64> { (0..cells.len()).map(|k| ((k * 7919) % 97) as f64 - 48.0).collect() };
            let mut x1 = vec![0.0; cells.len()];
            let r1 = p.clone().solve(&mut mk(), &mut x1, 1e-10, 200);
            assert!(r1.converged, "{r1:?}");
            let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("pool");
            let x2 = pool.install(|| {
                let mut x = vec![0.0; cells.len()];
                p.solve(&mut mk(), &mut x, 1e-10, 200);
                x
            });
            assert_eq!(x1, x2, "{n:?}");
        }
        both([400, 331], [true, true]);
        both([66, 64, 35], [true, true, true]);
    }

    /// The flow's face arrays give the same operator as the lower faces they hold.
    #[test]
    fn the_flows_face_arrays_give_the_lower_faces() {
        let cells = Cells { n: [5, 4, 3] };
        let lower = uneven(cells.n);
        let faces: [Vec<f64>; 3] = std::array::from_fn(|a| {
            let mut ext = cells.n;
            ext[a] += 1;
            let ext_cells = Cells { n: ext };
            (0..ext_cells.len())
                .map(|f| {
                    let i = ext_cells.index(f);
                    if i[a] < cells.n[a] {
                        lower[a][cells.cell(i)]
                    } else {
                        f64::NAN
                    }
                })
                .collect()
        });
        let from_faces = Poisson::from_faces(cells.n, [false; 3], faces);
        let direct = Poisson::new(cells, lower);
        assert_eq!(from_faces.levels[0].diag, direct.levels[0].diag);
        assert_eq!(from_faces.levels[0].lower, direct.levels[0].lower);
    }
}
