//! Timing the pressure solve on one system in 2D and 3D, for `preshape bench poisson` (issue 34
//! items 2 and 5). A box of cells holding a ball whose faces carry
//! 1e-3 of the water's coefficient (the solids' floor), a right-hand side of mixed modes, each
//! solve from zero to 1e-6. Nothing is asserted; what is measured is returned.

use super::multigrid::ball as ball_of;
use super::{Cells, Poisson};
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
fn ball<const D: usize>(cells: Cells<D>) -> [Vec<f64>; D] {
    let radius = 0.25 * *cells.n.iter().min().unwrap_or(&0) as f64;
    ball_of(cells, radius, 1e-3)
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

/// The solver on an `n x n` box and on an `m x m x m` box.
pub fn pressure_solves(n: usize, m: usize, repeats: usize) -> Vec<SolveTiming> {
    let squares = Cells { n: [n, n] };
    let mut two = Poisson::new(squares, ball(squares));
    let cubes = Cells { n: [m, m, m] };
    let mut three = Poisson::new(cubes, ball(cubes));
    vec![
        timed("2D", vec![n, n], repeats, |b, x| {
            let r = two.solve(b, x, 1e-6, 500);
            (r.iterations, r.relative_residual)
        }),
        timed("3D", vec![m, m, m], repeats, |b, x| {
            let r = three.solve(b, x, 1e-6, 500);
            (r.iterations, r.relative_residual)
        }),
    ]
}
