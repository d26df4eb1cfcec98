//! The V-cycle's storage over the dimension: a level's cells split by colour, the parity of
//! their index sum, into two arrays, so that a red-black sweep of one colour reads only the
//! other array and runs along contiguous memory, which the compiler vectorises.
//!
//! Cell `i` lies in array `(i_0 + ... + i_{D-1}) % 2`, in the row of its indices along axes
//! `1..D`, at position `i_0 / 2`. Each array has one value of padding before and after each row
//! and one row of padding below and above the level along every other axis, all kept 0 with
//! coefficients 0, so that a wall needs no test. A periodic wrap joins cells across the padding:
//! those cells take the general stencil (`multigrid.rs`).
//!
//! The V-cycle computes in single precision ([`Low`]): it is only the preconditioner, whose
//! output the conjugate gradients (in double precision) use as a search direction, so its
//! rounding changes how fast the solve converges, not what it converges to. Half the bytes per
//! value halve the memory traffic of the sweeps, which is what bounds them.

use super::PARALLEL_CELLS;
use crate::units::Real;
use rayon::prelude::*;

/// The V-cycle's arithmetic.
pub(super) type Low = f32;

/// One colour array per colour.
pub(super) type Split = [Vec<Low>; 2];

/// Where a level's cells lie in its two colour arrays.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Layout<const D: usize> {
    pub n: [usize; D],
    /// Distance in a colour array between neighbouring values along each axis (along x, one
    /// position holds every other cell).
    pub stride: [usize; D],
    len: usize,
}

impl<const D: usize> Layout<D> {
    pub fn new(n: [usize; D]) -> Layout<D> {
        let mut stride = [1; D];
        let mut len = n[0].div_ceil(2) + 2;
        for a in 1..D {
            stride[a] = len;
            len *= n[a] + 2;
        }
        Layout { n, stride, len }
    }

    /// Length of each colour array.
    pub fn len(&self) -> usize {
        self.len
    }

    pub fn zeros(&self) -> Split {
        [vec![0.0; self.len], vec![0.0; self.len]]
    }

    /// Values per padded row.
    pub fn row_len(&self) -> usize {
        if D > 1 {
            self.stride[1]
        } else {
            self.len
        }
    }

    /// Index of position 0 of the row whose indices along axes `1..D` are `r[1..]` (`r[0]` is
    /// not read; an index may be `n`, the padding above).
    #[inline(always)]
    pub fn row(&self, r: [usize; D]) -> usize {
        1 + (1..D).map(|a| (r[a] + 1) * self.stride[a]).sum::<usize>()
    }

    /// The colour of cell `i` and its index in that colour's array.
    #[inline(always)]
    pub fn cell(&self, i: [usize; D]) -> (usize, usize) {
        (i.iter().sum::<usize>() % 2, self.row(i) + i[0] / 2)
    }

    /// How many cells of colour `c` a row of parity `row_parity` (its index sum along axes
    /// `1..D`, mod 2) holds, and the parity of their columns: position `m` is column
    /// `2 m + parity`.
    #[inline(always)]
    pub fn span(&self, c: usize, row_parity: usize) -> (usize, usize) {
        let parity = (c + row_parity) % 2;
        ((self.n[0] + 1 - parity) / 2, parity)
    }

    /// Whether the level is large enough for its loops to run on every thread.
    pub fn parallel(&self) -> bool {
        self.n.iter().product::<usize>() >= PARALLEL_CELLS
    }

    /// Rows in one plane of cells across the last axis.
    pub fn rows_per_plane(&self) -> usize {
        self.n[1..D - 1].iter().product()
    }

    /// The indices of row `q` (in memory order) along each axis (index 0, along x, is 0).
    #[inline]
    pub fn row_index(&self, mut q: usize) -> [usize; D] {
        let mut r = [0; D];
        for a in 1..D {
            r[a] = q % self.n[a];
            q /= self.n[a];
        }
        r
    }

    /// The indices of every row, in memory order.
    pub fn rows(&self) -> impl Iterator<Item = [usize; D]> + '_ {
        (0..self.n[1..].iter().product()).map(|q| self.row_index(q))
    }

    /// `f(buffer, chunk, [red, black], offset)` for the colour arrays cut into chunks of
    /// `planes` planes of cells across the last axis, the padding plane below left out
    /// (`offset`: where the chunk starts in the arrays; the last chunk may hold the padding
    /// plane above), in parallel on a large level; `buffer` is made by `init` once per thread.
    pub fn for_each_plane<T>(
        &self,
        x: &mut Split,
        planes: usize,
        init: impl Fn() -> T + Sync + Send,
        f: impl Fn(&mut T, usize, [&mut [Low]; 2], usize) + Sync + Send,
    ) {
        let plane = self.stride[D - 1];
        let (chunk, count) = (plane * planes, self.n[D - 1].div_ceil(planes));
        let [red, black] = x;
        let (red, black) = (&mut red[plane..], &mut black[plane..]);
        let visit = |t: &mut T, (p, (r, b)): (usize, (&mut [Low], &mut [Low]))| {
            if p < count {
                f(t, p, [r, b], plane + p * chunk);
            }
        };
        if self.parallel() {
            let chunks = red.par_chunks_mut(chunk).zip(black.par_chunks_mut(chunk));
            chunks.enumerate().for_each_init(init, visit);
        } else {
            let mut t = init();
            red.chunks_mut(chunk).zip(black.chunks_mut(chunk)).enumerate().for_each(|item| visit(&mut t, item));
        }
    }

    /// The row-major field `natural` into colour arrays, rounded to [`Low`] (padding untouched).
    pub fn split(&self, natural: &[Real], out: &mut Split) {
        let (nx, half, rows) = (self.n[0], self.n[0].div_ceil(2), self.rows_per_plane());
        self.for_each_plane(out, 1, || (), |_, p, [red, black], offset| {
            for q in p * rows..(p + 1) * rows {
                let (r, row) = (self.row_index(q), &natural[q * nx..(q + 1) * nx]);
                let k = self.row(r) - offset;
                // Even columns are of the row's parity, odd ones of the other.
                let (even, odd) = if row_parity(r) == 0 { (&mut *red, &mut *black) } else { (&mut *black, &mut *red) };
                let (even, odd) = (&mut even[k..k + half], &mut odd[k..k + half]);
                let pairs = row.chunks_exact(2);
                if let [last] = pairs.remainder() {
                    even[half - 1] = *last as Low;
                }
                for ((e, o), pair) in even.iter_mut().zip(odd.iter_mut()).zip(pairs) {
                    (*e, *o) = (pair[0] as Low, pair[1] as Low);
                }
            }
        });
    }

    /// Colour arrays back into a row-major field.
    pub fn join(&self, split: &Split, natural: &mut [Real]) {
        let (nx, half, rows) = (self.n[0], self.n[0].div_ceil(2), self.rows_per_plane());
        let visit = |(p, plane): (usize, &mut [Real])| {
            for (row, q) in plane.chunks_exact_mut(nx).zip(p * rows..) {
                let r = self.row_index(q);
                let k = self.row(r);
                let [red, black] = split;
                let (even, odd) = if row_parity(r) == 0 { (red, black) } else { (black, red) };
                let (even, odd) = (&even[k..k + half], &odd[k..k + half]);
                let mut pairs = row.chunks_exact_mut(2);
                for ((e, o), pair) in even.iter().zip(odd).zip(&mut pairs) {
                    (pair[0], pair[1]) = (Real::from(*e), Real::from(*o));
                }
                if let [last] = pairs.into_remainder() {
                    *last = Real::from(even[half - 1]);
                }
            }
        };
        let plane = nx * rows;
        if self.parallel() {
            natural.par_chunks_mut(plane).enumerate().for_each(visit);
        } else {
            natural.chunks_mut(plane).enumerate().for_each(visit);
        }
    }
}

/// The parity of a row's index sum along axes `1..D`.
#[inline(always)]
pub(super) fn row_parity<const D: usize>(r: [usize; D]) -> usize {
    r[1..].iter().sum::<usize>() % 2
}

/// The arrays of colour `c` to write and of the other colour to read.
#[inline(always)]
pub(super) fn this_and_other(x: &mut Split, c: usize) -> (&mut Vec<Low>, &Vec<Low>) {
    let [red, black] = x;
    if c == 0 {
        (red, black)
    } else {
        (black, red)
    }
}

/// A run of cells' neighbours below and above along each axis: their values, or the face
/// coefficients joining them.
#[derive(Clone, Copy)]
pub(super) struct Around<'a, const D: usize> {
    pub down: [&'a [Low]; D],
    pub up: [&'a [Low]; D],
}

impl<'a, const D: usize> Around<'a, D> {
    /// The same cut to `n` values (one bound check each, none in the loops).
    #[inline(always)]
    fn cut(self, n: usize) -> Around<'a, D> {
        Around {
            down: self.down.map(|s| &s[..n]),
            up: self.up.map(|s| &s[..n]),
        }
    }
}

/// `sum_faces c x_neighbour` at position `m`, axis by axis, below before above (in 2D west,
/// east, south, north): the order of every path, so all give the same bits.
#[inline(always)]
fn off_diagonal<const D: usize>(c: &Around<D>, x: &Around<D>, m: usize) -> Low {
    let mut s = c.down[0][m] * x.down[0][m] + c.up[0][m] * x.up[0][m];
    for a in 1..D {
        s += c.down[a][m] * x.down[a][m];
        s += c.up[a][m] * x.up[a][m];
    }
    s
}

/// Gauss-Seidel values of a run of cells of one colour: `out = (b + off) / diag`.
#[inline(always)]
pub(super) fn relax<const D: usize>(out: &mut [Low], b: &[Low], inv_diag: &[Low], c: Around<D>, x: Around<D>) {
    let n = out.len();
    let (b, inv_diag, c, x) = (&b[..n], &inv_diag[..n], c.cut(n), x.cut(n));
    for m in 0..n {
        out[m] = (b[m] + off_diagonal(&c, &x, m)) * inv_diag[m];
    }
}

/// Residuals of a run of cells: `out = b - (diag x - off)`.
#[inline(always)]
pub(super) fn residual<const D: usize>(
    out: &mut [Low],
    b: &[Low],
    diag: &[Low],
    centre: &[Low],
    c: Around<D>,
    x: Around<D>,
) {
    let n = out.len();
    let (b, diag, centre, c, x) = (&b[..n], &diag[..n], &centre[..n], c.cut(n), x.cut(n));
    for m in 0..n {
        out[m] = b[m] - (diag[m] * centre[m] - off_diagonal(&c, &x, m));
    }
}
