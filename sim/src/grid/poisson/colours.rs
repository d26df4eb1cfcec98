//! The V-cycle's storage: a level's cells split by colour, `(i + j) % 2`, into two arrays, so a
//! red-black sweep of one colour reads only the other array and runs along contiguous memory,
//! which the compiler vectorises. Each cell's value is the same expression, in the same order,
//! as in a plain row-by-row sweep, so the bits are those of one.
//!
//! Cell `(i, j)` lies in array `(i + j) % 2`, row `j`, position `i / 2`. Each array has a row of
//! padding below and above the level and one value of padding before and after each row, all
//! kept 0 with coefficients 0, so a wall needs no test. A periodic wrap joins cells across the
//! padding: those cells take the general stencil, after the contiguous part of their row.
//!
//! The V-cycle computes in single precision ([`Low`]): it is only the preconditioner, whose
//! output the conjugate gradients (in double precision) use as a search direction, so its
//! rounding changes how fast the solve converges, not what it converges to. Half the bytes per
//! value halve the memory traffic of the sweeps, which is what bounds them.

use crate::units::Real;

/// The V-cycle's arithmetic.
pub(super) type Low = f32;

/// Where a level's cells lie in its two colour arrays.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Colours {
    pub nx: usize,
    pub ny: usize,
    /// Values per padded row: the most cells of one colour in a row, plus one pad each side.
    pub stride: usize,
}

/// One colour array per colour.
pub(super) type Split = [Vec<Low>; 2];

impl Colours {
    pub fn new(nx: usize, ny: usize) -> Colours {
        Colours {
            nx,
            ny,
            stride: nx.div_ceil(2) + 2,
        }
    }

    /// Length of each colour array.
    pub fn len(&self) -> usize {
        (self.ny + 2) * self.stride
    }

    pub fn zeros(&self) -> Split {
        [vec![0.0; self.len()], vec![0.0; self.len()]]
    }

    /// Index of row `j`'s position 0 in its colour arrays (`j` may be `ny`, the top padding).
    #[inline(always)]
    pub fn row(&self, j: usize) -> usize {
        (j + 1) * self.stride + 1
    }

    /// The colour of cell `(i, j)` and its index in that colour's array.
    #[inline(always)]
    pub fn cell(&self, i: usize, j: usize) -> (usize, usize) {
        ((i + j) % 2, self.row(j) + i / 2)
    }

    /// How many cells of colour `c` row `j` has, and the parity of their columns: position `m`
    /// is column `2 m + parity`.
    #[inline(always)]
    pub fn span(&self, c: usize, j: usize) -> (usize, usize) {
        let parity = (c + j) % 2;
        ((self.nx + 1 - parity) / 2, parity)
    }

    /// The row-major field `natural` into colour arrays, rounded to [`Low`] (padding untouched).
    pub fn split(&self, natural: &[Real], out: &mut Split) {
        for (j, row) in natural.chunks_exact(self.nx).enumerate() {
            // Even columns are of the row's colour j % 2, odd ones of the other.
            let (k, n) = (self.row(j), self.nx.div_ceil(2));
            let [red, black] = out;
            let (even, odd) = if j % 2 == 0 { (red, black) } else { (black, red) };
            let (even, odd) = (&mut even[k..k + n], &mut odd[k..k + n]);
            let pairs = row.chunks_exact(2);
            if let [last] = pairs.remainder() {
                even[n - 1] = *last as Low;
            }
            for ((e, o), pair) in even.iter_mut().zip(odd.iter_mut()).zip(pairs) {
                (*e, *o) = (pair[0] as Low, pair[1] as Low);
            }
        }
    }

    /// Colour arrays back into a row-major field.
    pub fn join(&self, split: &Split, natural: &mut [Real]) {
        for (j, row) in natural.chunks_exact_mut(self.nx).enumerate() {
            let (k, n) = (self.row(j), self.nx.div_ceil(2));
            let [red, black] = split;
            let (even, odd) = if j % 2 == 0 { (red, black) } else { (black, red) };
            let (even, odd) = (&even[k..k + n], &odd[k..k + n]);
            let mut pairs = row.chunks_exact_mut(2);
            for ((e, o), pair) in even.iter().zip(odd).zip(&mut pairs) {
                (pair[0], pair[1]) = (Real::from(*e), Real::from(*o));
            }
            if let [last] = pairs.into_remainder() {
                *last = Real::from(even[n - 1]);
            }
        }
    }
}

/// The array of colour `c` to write and the other colour's to read.
#[inline(always)]
pub(super) fn this_and_other(x: &mut Split, c: usize) -> (&mut Vec<Low>, &Vec<Low>) {
    let [red, black] = x;
    if c == 0 {
        (red, black)
    } else {
        (black, red)
    }
}

/// The four neighbours' values of a run of cells, or the four face coefficients joining them.
#[derive(Clone, Copy)]
pub(super) struct Four<'a> {
    pub west: &'a [Low],
    pub east: &'a [Low],
    pub south: &'a [Low],
    pub north: &'a [Low],
}

impl<'a> Four<'a> {
    /// The same four cut to `n` values (one bound check each, none in the loops).
    #[inline(always)]
    fn cut(self, n: usize) -> Four<'a> {
        Four {
            west: &self.west[..n],
            east: &self.east[..n],
            south: &self.south[..n],
            north: &self.north[..n],
        }
    }
}

/// `sum_faces c x_neighbour` at position `m`: west, east, south, north, in that order (the
/// order of every path, so all give the same bits).
#[inline(always)]
fn off_diagonal(c: &Four, x: &Four, m: usize) -> Low {
    c.west[m] * x.west[m] + c.east[m] * x.east[m] + c.south[m] * x.south[m] + c.north[m] * x.north[m]
}

/// Gauss-Seidel values of a run of cells of one colour: `out = (b + off) / diag`.
#[inline(always)]
pub(super) fn relax(out: &mut [Low], b: &[Low], inv_diag: &[Low], c: Four, x: Four) {
    let n = out.len();
    let (b, inv_diag, c, x) = (&b[..n], &inv_diag[..n], c.cut(n), x.cut(n));
    for m in 0..n {
        out[m] = (b[m] + off_diagonal(&c, &x, m)) * inv_diag[m];
    }
}

/// Residuals of a run of cells: `out = b - (diag x - off)`.
#[inline(always)]
pub(super) fn residual(out: &mut [Low], b: &[Low], diag: &[Low], centre: &[Low], c: Four, x: Four) {
    let n = out.len();
    let (b, diag, centre, c, x) = (&b[..n], &diag[..n], &centre[..n], c.cut(n), x.cut(n));
    for m in 0..n {
        out[m] = b[m] - (diag[m] * centre[m] - off_diagonal(&c, &x, m));
    }
}

