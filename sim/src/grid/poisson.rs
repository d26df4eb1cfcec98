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
//! black then red on the way up, which keeps the preconditioner symmetric as CG needs.
//!
//! Every sweep and reduction is deterministic: sweeps run in place on one thread, the operator
//! and the dot products run in parallel on large levels but each value or fixed chunk is summed
//! in a fixed order, so serial and parallel runs agree to the last bit.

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
    /// `1 / diag`, or 0 for a cell with no open face (which the sweeps then set to 0).
    inv_diag: Vec<Real>,
}

/// One row's face coefficients and diagonal.
struct InteriorRow<'a> {
    cx: &'a [Real],
    cy_south: &'a [Real],
    cy_north: &'a [Real],
    diag: &'a [Real],
    inv_diag: &'a [Real],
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
        let mut l = Level {
            nx,
            ny,
            periodic_x: px,
            periodic_y: py,
            cx,
            cy,
            diag: Vec::new(),
            inv_diag: Vec::new(),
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
        l.inv_diag = l
            .diag
            .iter()
            .map(|d| if *d > 0.0 { 1.0 / d } else { 0.0 })
            .collect();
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
            inv_diag: &self.inv_diag[k0..k0 + nx],
        }
    }

    /// `sum_faces c (x_k - x_neighbour)` at cell `k`, and the neighbours' weighted sum.
    #[inline]
    fn off_diagonal(&self, x: &[Real], i: usize, j: usize) -> Real {
        let (nx, ny) = (self.nx, self.ny);
        if i > 0 && i + 1 < nx && j > 0 && j + 1 < ny {
            let k0 = j * nx;
            return self.interior_row(j).off_diagonal(
                i,
                &x[k0 - nx..k0],
                &x[k0..k0 + nx],
                &x[k0 + nx..k0 + 2 * nx],
            );
        }
        let mut s = 0.0;
        let w = if i > 0 {
            Some(i - 1)
        } else if self.periodic_x {
            Some(nx - 1)
        } else {
            None
        };
        let e = if i + 1 < nx {
            Some(i + 1)
        } else if self.periodic_x {
            Some(0)
        } else {
            None
        };
        let s_ = if j > 0 {
            Some(j - 1)
        } else if self.periodic_y {
            Some(ny - 1)
        } else {
            None
        };
        let n = if j + 1 < ny {
            Some(j + 1)
        } else if self.periodic_y {
            Some(0)
        } else {
            None
        };
        if let Some(w) = w {
            s += self.cxf(i, j) * x[j * nx + w];
        }
        if let Some(e) = e {
            s += self.cxf(i + 1, j) * x[j * nx + e];
        }
        if let Some(sj) = s_ {
            s += self.cyf(i, j) * x[sj * nx + i];
        }
        if let Some(nj) = n {
            s += self.cyf(i, j + 1) * x[nj * nx + i];
        }
        s
    }

    /// `y = A x`. Interior cells take the branch-free sum; the edge cells the general one (the
    /// same expression in the same order, so the result is identical either way).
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

    /// Gauss-Seidel update of cell `(i, j)` from its neighbours. A cell with no open face
    /// (inverse diagonal 0) is set to 0, the value the solve gives it.
    #[inline(always)]
    fn relax(&self, x: &mut [Real], b: &[Real], i: usize, j: usize, off: Real) {
        let k = j * self.nx + i;
        x[k] = (b[k] + off) * self.inv_diag[k];
    }

    /// One Gauss-Seidel sweep over the cells of colour `colour` (`(i + j) % 2`), in place, on
    /// one thread: measured faster on 2 cores than a parallel sweep, which needs a copy of the
    /// field to read from (5.1 s against 5.6 s for the tilted pinch at 5 mm), and deterministic.
    /// Cells are visited row by row in increasing `i` (the order matters where a periodic wrap
    /// joins two cells of one colour).
    fn sweep(&self, x: &mut [Real], b: &[Real], colour: usize) {
        let (nx, ny) = (self.nx, self.ny);
        for j in 0..ny {
            let first = (colour + j) % 2;
            if j == 0 || j + 1 == ny || nx < 3 {
                for i in (first..nx).step_by(2) {
                    let off = self.off_diagonal(x, i, j);
                    self.relax(x, b, i, j, off);
                }
                continue;
            }
            if first == 0 {
                let off = self.off_diagonal(x, 0, j);
                self.relax(x, b, 0, j, off);
            }
            let k0 = j * nx;
            let r = self.interior_row(j);
            let br = &b[k0..k0 + nx];
            let (below, rest) = x.split_at_mut(k0);
            let (xr, above) = rest.split_at_mut(nx);
            let (xs, xn) = (&below[k0 - nx..], &above[..nx]);
            for i in (2 - first..nx - 1).step_by(2) {
                xr[i] = (br[i] + r.off_diagonal(i, xs, xr, xn)) * r.inv_diag[i];
            }
            if (nx - 1) % 2 == first {
                let off = self.off_diagonal(x, nx - 1, j);
                self.relax(x, b, nx - 1, j, off);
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

/// The work vectors a V-cycle needs on one level, allocated once with the hierarchy: this
/// level's residual and the coarse problem it hands down (right-hand side and correction).
#[derive(Debug, Clone)]
struct Scratch {
    residual: Vec<Real>,
    coarse_rhs: Vec<Real>,
    coarse_correction: Vec<Real>,
}

/// The hierarchy for one set of face coefficients.
#[derive(Debug, Clone)]
pub struct Poisson {
    levels: Vec<Level>,
    /// One per level above the coarsest.
    scratch: Vec<Scratch>,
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
        let scratch = levels
            .windows(2)
            .map(|pair| Scratch {
                residual: vec![0.0; pair[0].nx * pair[0].ny],
                coarse_rhs: vec![0.0; pair[1].nx * pair[1].ny],
                coarse_correction: vec![0.0; pair[1].nx * pair[1].ny],
            })
            .collect();
        Poisson { levels, scratch }
    }

    /// Whether cell `k` takes part (some face of it is open to the fluid).
    pub fn active(&self, k: usize) -> bool {
        self.levels[0].diag[k] > 0.0
    }

    /// `y = A x` on the finest level.
    pub fn apply(&self, x: &[Real], y: &mut [Real]) {
        self.levels[0].apply(x, y);
    }

    /// One V-cycle on `levels[0]` (the `levels` and `scratch` from some level down), improving
    /// `x` for `A x = b`.
    fn v_cycle(levels: &[Level], scratch: &mut [Scratch], b: &[Real], x: &mut [Real]) {
        let l = &levels[0];
        let Some((work, deeper)) = scratch.split_first_mut() else {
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
        let r = &mut work.residual;
        l.apply(x, r);
        r.iter_mut().zip(b).for_each(|(r, b)| *r = b - *r);
        let c = &levels[1];
        let (rc, ec) = (&mut work.coarse_rhs, &mut work.coarse_correction);
        rc.fill(0.0);
        for (j, row) in r.chunks_exact(l.nx).enumerate() {
            let coarse = &mut rc[(j / 2) * c.nx..(j / 2 + 1) * c.nx];
            for (i, v) in row.iter().enumerate() {
                coarse[i / 2] += v;
            }
        }
        ec.fill(0.0);
        Poisson::v_cycle(&levels[1..], deeper, rc, ec);
        for (j, row) in x.chunks_exact_mut(l.nx).enumerate() {
            let coarse = &ec[(j / 2) * c.nx..(j / 2 + 1) * c.nx];
            for (i, v) in row.iter_mut().enumerate() {
                *v += coarse[i / 2];
            }
        }
        for _ in 0..SWEEPS {
            l.sweep(x, b, 1);
            l.sweep(x, b, 0);
        }
    }

    /// Solves `A x = b` from the start `x` to `|r| <= tol |b|` or `max_iterations`. `b` is made
    /// compatible with the null space first (its mean over the active cells removed), and `x`
    /// comes back with zero mean over them (the pressure's gauge).
    pub fn solve(
        &mut self,
        b: &mut [Real],
        x: &mut [Real],
        tol: Real,
        max_iterations: usize,
    ) -> SolveReport {
        let n = b.len();
        let active: Vec<bool> = (0..n).map(|k| self.active(k)).collect();
        let count = active.iter().filter(|a| **a).count().max(1);
        let remove_mean = |v: &mut [Real]| {
            let mean = v
                .iter()
                .zip(&active)
                .filter(|(_, a)| **a)
                .map(|(x, _)| *x)
                .sum::<Real>()
                / count as Real;
            v.iter_mut().zip(&active).for_each(|(x, a)| {
                *x = if *a { *x - mean } else { 0.0 };
            });
        };
        remove_mean(b);
        x.iter_mut()
            .zip(&active)
            .for_each(|(x, a)| *x = if *a { *x } else { 0.0 });
        let b_norm = dot(b, b).sqrt();
        if b_norm == 0.0 {
            x.iter_mut().for_each(|x| *x = 0.0);
            return SolveReport {
                iterations: 0,
                relative_residual: 0.0,
                converged: true,
            };
        }
        let mut r = vec![0.0; n];
        self.apply(x, &mut r);
        r.iter_mut().zip(b.iter()).for_each(|(r, b)| *r = b - *r);
        let mut z = vec![0.0; n];
        Poisson::v_cycle(&self.levels, &mut self.scratch, &r, &mut z);
        let mut p = z.clone();
        let mut rz = dot(&r, &z);
        let mut ap = vec![0.0; n];
        let mut report = SolveReport::default();
        for it in 1..=max_iterations {
            let res = dot(&r, &r).sqrt() / b_norm;
            report.relative_residual = res;
            if res <= tol {
                report.converged = true;
                break;
            }
            report.iterations = it;
            self.apply(&p, &mut ap);
            let pap = dot(&p, &ap);
            if pap <= 0.0 || !pap.is_finite() {
                break;
            }
            let alpha = rz / pap;
            x.iter_mut().zip(&p).for_each(|(x, p)| *x += alpha * p);
            r.iter_mut().zip(&ap).for_each(|(r, a)| *r -= alpha * a);
            z.fill(0.0);
            Poisson::v_cycle(&self.levels, &mut self.scratch, &r, &mut z);
            let rz_new = dot(&r, &z);
            let beta = rz_new / rz;
            rz = rz_new;
            p.iter_mut().zip(&z).for_each(|(p, z)| *p = z + beta * *p);
        }
        if !report.converged {
            report.relative_residual = dot(&r, &r).sqrt() / b_norm;
            report.converged = report.relative_residual <= tol;
        }
        remove_mean(x);
        report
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

    /// The interior loops of `apply` and `sweep` index rows; the general stencil indexes the
    /// field. Both must give the same bits, on walls and wraps, with closed cells among them.
    #[test]
    fn interior_loops_match_the_general_stencil_bit_for_bit() {
        for (nx, ny, periodic) in [
            (37, 23, (false, false)),
            (36, 25, (true, false)),
            (35, 24, (true, true)),
        ] {
            // Uneven coefficients, and a closed block of cells (all faces 0) inside.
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
            let level = Level::new(nx, ny, periodic.0, periodic.1, cx, cy);
            let x: Vec<Real> = (0..nx * ny)
                .map(|k| ((k * 7919) % 113) as Real / 7.0 - 8.0)
                .collect();
            let b: Vec<Real> = (0..nx * ny)
                .map(|k| ((k * 104_729) % 61) as Real / 3.0 - 10.0)
                .collect();

            let mut y = vec![0.0; nx * ny];
            level.apply(&x, &mut y);
            let general: Vec<Real> = (0..nx * ny)
                .map(|k| level.diag[k] * x[k] - level.off_diagonal(&x, k % nx, k / nx))
                .collect();
            assert_eq!(y, general, "apply, {nx} x {ny}, periodic {periodic:?}");

            let mut fast = x.clone();
            let mut slow = x.clone();
            for colour in [0, 1, 1, 0] {
                level.sweep(&mut fast, &b, colour);
                for j in 0..ny {
                    for i in ((colour + j) % 2..nx).step_by(2) {
                        let off = level.off_diagonal(&slow, i, j);
                        level.relax(&mut slow, &b, i, j, off);
                    }
                }
            }
            assert_eq!(fast, slow, "sweep, {nx} x {ny}, periodic {periodic:?}");
            assert!(fast.iter().all(|v| v.is_finite()));
            assert_ne!(fast, x, "the sweep changed nothing");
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
