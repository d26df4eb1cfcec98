//! The pressure Poisson equation `div(mu grad phi) = div u*` on the cell centres, with the
//! immersed-boundary fluid fraction `mu` as the face coefficients (BDIM's projection), solved by
//! conjugate gradients preconditioned with one geometric multigrid V-cycle, in 2D and 3D by one
//! code over the dimension ([`multigrid`]).
//!
//! Written by hand: no well-kept Rust crate offers a cell-centred multigrid for variable
//! coefficients on a staggered grid (the sparse-matrix crates stop at CG/ILU on an assembled
//! matrix, which is an order of magnitude slower here).
//!
//! - `multigrid.rs`: the levels and the V-cycle, and the face coefficients they are built from;
//! - `split.rs`: the V-cycle's colour-split, single-precision storage and its kernels;
//! - `cg.rs`: the conjugate gradients, in double precision on the flow's row-major fields;
//! - `timing.rs`: `preshape bench poisson`.
//!
//! Every sweep and reduction is deterministic (each value or fixed chunk is summed in a fixed
//! order), so serial and parallel runs agree to the last bit.

mod cg;
pub mod multigrid;
mod split;
pub mod timing;

pub use multigrid::{Cells, Poisson};
use crate::units::Real;
use rayon::prelude::*;

/// Fixed length of the chunks a dot product sums in parallel.
const DOT_CHUNK: usize = 4096;
/// Levels with fewer cells than this run every loop on one thread (on 2 cores the threads only
/// paid for the operator and the sums from about this size: 2.0 s against 2.3 s at 5 mm, equal
/// at 2.5 mm, measured on the 2D grid; for the V-cycle's sweeps and transfers they neither gain
/// nor lose within the noise on 2 cores at 64^3 and 96^3 cells, and they are kept for larger
/// machines).
const PARALLEL_CELLS: usize = 1 << 17;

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

