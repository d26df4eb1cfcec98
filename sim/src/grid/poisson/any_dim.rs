//! The pressure Poisson equation `div(c grad phi) = b` on a box of cells in any dimension,
//! written once over `D` (issue 34 item 2, after WaterLily.jl's kernels over
//! `CartesianIndex{N}`): conjugate gradients preconditioned by one geometric multigrid V-cycle,
//! as the 2D solver of this module's parent does. The same choices: cells coarsened 2 per axis
//! by aggregation (an odd count keeps one fine cell in the last coarse one), each coarse face
//! coefficient half the sum of the `2^(D-1)` fine faces it covers (the rediscretised operator),
//! red-black Gauss-Seidel by the parity of the cell's index sum, red then black going down and
//! black then red coming up (a symmetric preconditioner), the flexible (Polak-Ribiere) CG.
//!
//! Not yet used by the 2D grid (`preshape bench poisson` times the two side by side). That solver keeps its colour-split single-precision V-cycle,
//! tuned over many sessions (`docs/benchmarks.md`), until this one is as fast in 2D. This one
//! computes in double precision, in a fixed order, so its results do not depend on the machine;
//! its conjugate gradients are the 2D solver's (`cg.rs`, their dot products on every thread
//! above 131,072 cells). It is tested against the 2D solver on the same coefficients, and in 3D.

use super::SolveReport;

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

/// One level: for each cell and axis, the coefficient of the face below it along that axis (0
/// at the box's lower wall); the face above a cell is its upper neighbour's lower face (0 at
/// the upper wall).
#[derive(Debug, Clone)]
struct Level<const D: usize> {
    cells: Cells<D>,
    /// Periodic along each axis: the lower face of a cell at index 0 joins it to the last.
    periodic: [bool; D],
    lower: [Vec<f64>; D],
    diag: Vec<f64>,
}

/// One row of cells along x: its first cell, the offsets in memory to its neighbours below and
/// above along each axis where it has them (across a periodic side, the far end; index 0, x,
/// unused: a row's own ends), and the parity of its index sum.
struct Row<const D: usize> {
    start: usize,
    /// The row's index along each axis (0 along x).
    index: [usize; D],
    below: [Option<isize>; D],
    above: [Option<isize>; D],
    parity: usize,
}

impl<const D: usize> Level<D> {
    fn new(cells: Cells<D>, periodic: [bool; D], lower: [Vec<f64>; D]) -> Level<D> {
        let mut level = Level {
            cells,
            periodic,
            lower,
            diag: vec![0.0; cells.len()],
        };
        let mut diag = vec![0.0; cells.len()];
        let nx = cells.n[0];
        level.for_each_row(|row| {
            for i in 0..nx {
                let k = row.start + i;
                let mut d = level.lower[0][k];
                if let Some(up) = level.east(row, i) {
                    d += level.lower[0][up];
                }
                for a in 1..D {
                    d += level.lower[a][k];
                    if let Some(up) = row.above[a] {
                        d += level.lower[a][(k as isize + up) as usize];
                    }
                }
                diag[k] = d;
            }
        });
        level.diag = diag;
        level
    }

    /// Calls `f` for every row along x, in memory order.
    fn for_each_row(&self, mut f: impl FnMut(&Row<D>)) {
        let n = self.cells.n;
        let rows: usize = n[1..].iter().product();
        let mut r = [0usize; D];
        for q in 0..rows {
            let mut rest = q;
            for a in 1..D {
                r[a] = rest % n[a];
                rest /= n[a];
            }
            let s = self.cells.strides().map(|s| s as isize);
            let wrap = |a: usize| (n[a] as isize - 1) * s[a];
            let row = Row {
                start: q * n[0],
                index: r,
                below: std::array::from_fn(|a| match a {
                    0 => None,
                    _ if r[a] > 0 => Some(-s[a]),
                    _ if self.periodic[a] && n[a] > 1 => Some(wrap(a)),
                    _ => None,
                }),
                above: std::array::from_fn(|a| match a {
                    0 => None,
                    _ if r[a] + 1 < n[a] => Some(s[a]),
                    _ if self.periodic[a] && n[a] > 1 => Some(-wrap(a)),
                    _ => None,
                }),
                parity: r[1..].iter().sum::<usize>() % 2,
            };
            f(&row);
        }
    }

    /// The cell west of column `i` of `row` (across a periodic side, the row's last).
    #[inline(always)]
    fn west(&self, row: &Row<D>, i: usize) -> Option<usize> {
        let nx = self.cells.n[0];
        if i > 0 {
            Some(row.start + i - 1)
        } else if self.periodic[0] && nx > 1 {
            Some(row.start + nx - 1)
        } else {
            None
        }
    }

    /// The cell east of column `i` of `row` (across a periodic side, the row's first).
    #[inline(always)]
    fn east(&self, row: &Row<D>, i: usize) -> Option<usize> {
        let nx = self.cells.n[0];
        if i + 1 < nx {
            Some(row.start + i + 1)
        } else if self.periodic[0] && nx > 1 {
            Some(row.start)
        } else {
            None
        }
    }

    /// `sum over neighbours of c x_neighbour` at cell `k`, column `i` of `row`.
    #[inline(always)]
    fn neighbours(&self, x: &[f64], row: &Row<D>, i: usize) -> f64 {
        let k = row.start + i;
        let mut sum = 0.0;
        if let Some(w) = self.west(row, i) {
            sum += self.lower[0][k] * x[w];
        }
        if let Some(e) = self.east(row, i) {
            sum += self.lower[0][e] * x[e];
        }
        for a in 1..D {
            if let Some(down) = row.below[a] {
                sum += self.lower[a][k] * x[(k as isize + down) as usize];
            }
            if let Some(up) = row.above[a] {
                let m = (k as isize + up) as usize;
                sum += self.lower[a][m] * x[m];
            }
        }
        sum
    }

    fn apply(&self, x: &[f64], y: &mut [f64]) {
        let nx = self.cells.n[0];
        self.for_each_row(|row| {
            for i in 0..nx {
                let k = row.start + i;
                y[k] = self.diag[k] * x[k] - self.neighbours(x, row, i);
            }
        });
    }

    /// One Gauss-Seidel sweep over the cells of colour `c` (each reads only the other colour).
    fn sweep(&self, x: &mut [f64], b: &[f64], c: usize) {
        let nx = self.cells.n[0];
        self.for_each_row(|row| {
            for i in ((c + row.parity) % 2..nx).step_by(2) {
                let k = row.start + i;
                if self.diag[k] > 0.0 {
                    x[k] = (b[k] + self.neighbours(x, row, i)) / self.diag[k];
                }
            }
        });
    }

    /// The coarse cells (`ceil(n / 2)` per axis) and, for a fine cell, its coarse cell.
    fn coarse_cells(&self) -> Cells<D> {
        Cells {
            n: self.cells.n.map(|n| n.div_ceil(2)),
        }
    }

    /// `rc[coarse cell] = sum of r over the fine cells it covers`.
    fn restrict(&self, coarse: &Cells<D>, r: &[f64], rc: &mut [f64]) {
        rc.fill(0.0);
        let nx = self.cells.n[0];
        self.for_each_row(|row| {
            let base = coarse.cell(row.index.map(|i| i / 2));
            for i in 0..nx {
                rc[base + i / 2] += r[row.start + i];
            }
        });
    }

    /// `x[fine cell] += ec[its coarse cell]`.
    fn prolong(&self, coarse: &Cells<D>, ec: &[f64], x: &mut [f64]) {
        let nx = self.cells.n[0];
        self.for_each_row(|row| {
            let base = coarse.cell(row.index.map(|i| i / 2));
            for i in 0..nx {
                x[row.start + i] += ec[base + i / 2];
            }
        });
    }

    /// The next coarser level, or `None` when this one is the coarsest.
    fn coarsen(&self) -> Option<Level<D>> {
        if self.cells.len() <= COARSEST_CELLS || self.cells.n.iter().any(|n| *n < 4) {
            return None;
        }
        let coarse = self.coarse_cells();
        let mut lower: [Vec<f64>; D] = std::array::from_fn(|_| vec![0.0; coarse.len()]);
        for k in 0..self.cells.len() {
            let i = self.cells.index(k);
            let kc = coarse.cell(i.map(|i| i / 2));
            for a in 0..D {
                // The fine faces at even positions along `a` are the coarse cell's lower face.
                if i[a].is_multiple_of(2) {
                    lower[a][kc] += 0.5 * self.lower[a][k];
                }
            }
        }
        Some(Level::new(coarse, self.periodic, lower))
    }
}

/// The hierarchy for one set of face coefficients, with each level's work vectors.
#[derive(Debug, Clone)]
pub struct Poisson<const D: usize> {
    levels: Vec<Level<D>>,
    work: Vec<Work>,
}

/// A level's work vectors, allocated once: its correction, right-hand side and residual.
#[derive(Debug, Clone)]
struct Work {
    z: Vec<f64>,
    r: Vec<f64>,
    residual: Vec<f64>,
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
        for (a, c) in lower.iter_mut().enumerate() {
            assert_eq!(c.len(), cells.len(), "axis {a}: one lower face per cell");
            if periodic[a] {
                continue;
            }
            let stride = cells.strides()[a];
            for (k, v) in c.iter_mut().enumerate() {
                if (k / stride).is_multiple_of(cells.n[a]) {
                    *v = 0.0;
                }
            }
        }
        let mut levels = vec![Level::new(cells, periodic, lower)];
        while let Some(c) = levels.last().and_then(Level::coarsen) {
            levels.push(c);
        }
        let work = levels
            .iter()
            .map(|l| Work {
                z: vec![0.0; l.cells.len()],
                r: vec![0.0; l.cells.len()],
                residual: vec![0.0; l.cells.len()],
            })
            .collect();
        Poisson { levels, work }
    }

    /// Levels of the hierarchy, finest first.
    #[cfg(test)]
    pub fn depth(&self) -> usize {
        self.levels.len()
    }

    /// `y = A x` on the finest level (`A = -div(c grad)`, positive semi-definite).
    pub fn apply(&self, x: &[f64], y: &mut [f64]) {
        self.levels[0].apply(x, y);
    }

    /// One V-cycle from zero for `A z = r` on `levels[0]`, with `work[0].r` the right-hand side
    /// and `work[0].z` the result.
    fn v_cycle(levels: &[Level<D>], work: &mut [Work]) {
        let l = &levels[0];
        let Some((w, deeper)) = work.split_first_mut() else {
            return;
        };
        let (z, r) = (&mut w.z, &w.r);
        z.fill(0.0);
        let Some(c) = levels.get(1) else {
            for _ in 0..COARSEST_SWEEPS {
                l.sweep(z, r, 0);
                l.sweep(z, r, 1);
            }
            for _ in 0..COARSEST_SWEEPS {
                l.sweep(z, r, 1);
                l.sweep(z, r, 0);
            }
            return;
        };
        l.sweep(z, r, 0);
        l.sweep(z, r, 1);
        l.apply(z, &mut w.residual);
        w.residual.iter_mut().zip(r).for_each(|(res, r)| *res = r - *res);
        l.restrict(&c.cells, &w.residual, &mut deeper[0].r);
        Self::v_cycle(&levels[1..], deeper);
        l.prolong(&c.cells, &deeper[0].z, z);
        l.sweep(z, r, 1);
        l.sweep(z, r, 0);
    }

    /// Solves `A x = b` from the start `x` to `|r| <= tol |b|` or `max_iterations`, by the
    /// 2D solver's conjugate gradients ([`super::cg::solve`]).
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
        self.work[0].r.copy_from_slice(r);
        Self::v_cycle(&self.levels, &mut self.work);
        z.copy_from_slice(&self.work[0].z);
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

/// 2D lower-face coefficients as the 2D grid's solver takes them: x faces `(nx + 1) x ny`, y
/// faces `nx x (ny + 1)`, the walls 0.
pub(crate) fn grid_faces(cells: Cells<2>, lower: &[Vec<f64>; 2]) -> (Vec<f64>, Vec<f64>) {
    let [nx, ny] = cells.n;
    let mut cx = vec![0.0; (nx + 1) * ny];
    let mut cy = vec![0.0; nx * (ny + 1)];
    for j in 0..ny {
        for i in 0..nx {
            let k = cells.cell([i, j]);
            if i > 0 {
                cx[j * (nx + 1) + i] = lower[0][k];
            }
            if j > 0 {
                cy[j * nx + i] = lower[1][k];
            }
        }
    }
    (cx, cy)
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

    /// On the same 2D coefficients, this solver and the 2D grid's give the same field to the
    /// solves' tolerance.
    #[test]
    fn agrees_with_the_2d_solver_on_its_coefficients() {
        let (nx, ny) = (48, 40);
        let cells = Cells { n: [nx, ny] };
        let lower = ball(cells, 9.0, 1e-3);
        let (cx, cy) = grid_faces(cells, &lower);
        let mut old = super::super::Poisson::new(nx, ny, (false, false), cx, cy);
        let mut new = Poisson::new(cells, lower);
        let rhs: Vec<f64> = (0..nx * ny)
            .map(|k| ((k * 7919) % 101) as f64 / 101.0 - 0.5)
            .collect();
        let (mut b1, mut b2) = (rhs.clone(), rhs);
        let (mut x1, mut x2) = (vec![0.0; nx * ny], vec![0.0; nx * ny]);
        let r1 = old.solve(&mut b1, &mut x1, 1e-10, 500);
        let r2 = new.solve(&mut b2, &mut x2, 1e-10, 500);
        assert!(r1.converged && r2.converged, "{r1:?} {r2:?}");
        let scale = x1.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let worst = x1.iter().zip(&x2).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(worst <= 1e-7 * scale, "worst {worst} of {scale}");
        println!("iterations: 2D solver {}, any-dimension {}", r1.iterations, r2.iterations);
    }
}
