//! The conjugate gradients both pressure solvers run (the 2D grid's and the one over the
//! dimension): preconditioned by one multigrid V-cycle, in their flexible (Polak-Ribiere) form,
//! on the pressure's null space.

use super::{dot, SolveReport, DOT_CHUNK, PARALLEL_CELLS};
use crate::units::Real;
use rayon::prelude::*;

/// `f(a_k, b_k)` for every element, in parallel on a large level (each element on its own, so
/// the values do not depend on the threads).
fn each(a: &mut [Real], b: &[Real], f: impl Fn(&mut Real, Real) + Sync) {
    let run = |(a, b): (&mut [Real], &[Real])| a.iter_mut().zip(b).for_each(|(a, b)| f(a, *b));
    if a.len() < PARALLEL_CELLS {
        run((a, b));
    } else {
        a.par_chunks_mut(DOT_CHUNK).zip(b.par_chunks(DOT_CHUNK)).for_each(run);
    }
}

/// What the conjugate gradients need of a solver: its operator, its preconditioner and which
/// cells take part (some face open to the fluid).
pub(super) trait Preconditioned {
    fn active(&self, k: usize) -> bool;
    /// `y = A x`.
    fn apply(&self, x: &[Real], y: &mut [Real]);
    /// `z = M r`.
    fn precondition(&mut self, r: &[Real], z: &mut [Real]);
}

/// Solves `A x = b` from the start `x` to `|r| <= tol |b|` or `max_iterations`. `b` is made
/// compatible with the null space first (its mean over the active cells removed), and `x`
/// comes back with zero mean over them (the pressure's gauge).
pub(super) fn solve(
    op: &mut impl Preconditioned,
    b: &mut [Real],
    x: &mut [Real],
    tol: Real,
    max_iterations: usize,
) -> SolveReport {
    let n = b.len();
    let active: Vec<bool> = (0..n).map(|k| op.active(k)).collect();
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
    op.apply(x, &mut r);
    r.iter_mut().zip(b.iter()).for_each(|(r, b)| *r = b - *r);
    let mut z = vec![0.0; n];
    op.precondition(&r, &mut z);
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
        op.apply(&p, &mut ap);
        let pap = dot(&p, &ap);
        if pap <= 0.0 || !pap.is_finite() {
            break;
        }
        let alpha = rz / pap;
        each(x, &p, |x, p| *x += alpha * p);
        each(&mut r, &ap, |r, a| *r -= alpha * a);
        op.precondition(&r, &mut z);
        // Polak-Ribiere's beta, z_new . (r_new - r_old) / rz_old with r_new - r_old =
        // -alpha A p: the flexible form, which stays robust when the preconditioner is not
        // exactly one symmetric linear operator (single-precision rounding makes it not).
        let rz_new = dot(&r, &z);
        let beta = -alpha * dot(&z, &ap) / rz;
        rz = rz_new;
        each(&mut p, &z, |p, z| *p = z + beta * *p);
    }
    if !report.converged {
        report.relative_residual = dot(&r, &r).sqrt() / b_norm;
        report.converged = report.relative_residual <= tol;
    }
    remove_mean(x);
    report
}
