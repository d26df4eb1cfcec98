//! Timing the pressure solvers on one system, for `preshape bench poisson` (issue 34 items 2
//! and 5): the 2D grid's colour-split solver and the solver written over the dimension, on the
//! same 2D coefficients, and the latter in 3D. A box of cells holding a ball whose faces carry
//! 1e-3 of the water's coefficient (the solids' floor), a right-hand side of mixed modes, each
//! solve from zero to 1e-6. Nothing is asserted; what is measured is returned.

use super::any_dim;
use std::time::Instant;

/// One solver's timing on one system.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SolveTiming {
    pub solver: &'static str,
    pub cells: Vec<usize>,
    pub iterations: usize,
    pub relative_residual: f64,
    /// Mean wall time of one solve (s) over `repeats`.
    pub seconds: f64,
    /// Nanoseconds per cell per CG iteration.
    pub ns_per_cell_iteration: f64,
}

/// The ball of a quarter of the smallest side, its faces at 1e-3 of the water's.
fn ball<const D: usize>(cells: any_dim::Cells<D>) -> [Vec<f64>; D] {
    let radius = 0.25 * *cells.n.iter().min().unwrap_or(&0) as f64;
    any_dim::ball(cells, radius, 1e-3)
}

fn rhs(len: usize) -> Vec<f64> {
    (0..len).map(|k| ((k * 7919) % 101) as f64 / 101.0 - 0.5).collect()
}

fn timed(
    solver: &'static str,
    cells: Vec<usize>,
    repeats: usize,
    mut solve: impl FnMut(&mut [f64], &mut [f64]) -> (usize, f64),
) -> SolveTiming {
    let len: usize = cells.iter().product();
    let (mut iterations, mut residual) = (0, 0.0);
    let t0 = Instant::now();
    for _ in 0..repeats {
        let (mut b, mut x) = (rhs(len), vec![0.0; len]);
        (iterations, residual) = solve(&mut b, &mut x);
    }
    let seconds = t0.elapsed().as_secs_f64() / repeats.max(1) as f64;
    SolveTiming {
        solver,
        cells,
        iterations,
        relative_residual: residual,
        seconds,
        ns_per_cell_iteration: seconds * 1e9 / (len * iterations.max(1)) as f64,
    }
}

/// Both solvers on an `n x n` box, and the one over the dimension on an `m x m x m` box.
pub fn pressure_solves(n: usize, m: usize, repeats: usize) -> Vec<SolveTiming> {
    let cells = any_dim::Cells { n: [n, n] };
    let lower = ball(cells);
    let (cx, cy) = any_dim::grid_faces(cells, &lower);
    let mut grid2d = super::Poisson::new(n, n, (false, false), cx, cy);
    let mut any2d = any_dim::Poisson::new(cells, lower);
    let cubes = any_dim::Cells { n: [m, m, m] };
    let mut any3d = any_dim::Poisson::new(cubes, ball(cubes));
    vec![
        timed("2D grid (colour-split, f32 V-cycle)", vec![n, n], repeats, |b, x| {
            let r = grid2d.solve(b, x, 1e-6, 500);
            (r.iterations, r.relative_residual)
        }),
        timed("any dimension, in 2D", vec![n, n], repeats, |b, x| {
            let r = any2d.solve(b, x, 1e-6, 500);
            (r.iterations, r.relative_residual)
        }),
        timed("any dimension, in 3D", vec![m, m, m], repeats, |b, x| {
            let r = any3d.solve(b, x, 1e-6, 500);
            (r.iterations, r.relative_residual)
        }),
    ]
}
