//! The 3D refinement with the simulator in the loop: Newton steps in the three directions of
//! the free variables that move the moment, the simulator's Jacobian measured by finite
//! differences and updated by Broyden's rule, steps kept inside a trust region, first at the
//! search's cell and then, as a space mapping, at a finer one.

use super::problem::Problem;
use super::{best_at, Miss3d, Proof3d};
use sim::units::Real;

/// The unit-cube step of the finite differences that measure the refinement's Jacobian
/// (about 1.5 degrees of a joint's range).
const DIFFERENCE_STEP: Real = 0.05;

/// The refinement's state: its three directions in the unit cube (orthonormal), the
/// simulator's Jacobian in their coordinates (column k for direction k), the best point so far
/// with its moment and miss, and the trust radius.
pub(super) struct Newton {
    directions: Vec<Vec<Real>>,
    a: [[Real; 3]; 3],
    x: Vec<Real>,
    m: [Real; 3],
    miss: Real,
    radius: Real,
}

/// Why a refinement stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Stop {
    OnTarget,
    Budget,
    NoUsableRun,
    NoDirections,
    Singular,
    NoFeasibleStep,
    TrustRegion,
    CoarseAtAim,
}

impl std::fmt::Display for Stop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Stop::OnTarget => "within the tolerance",
            Stop::Budget => "its simulations were spent",
            Stop::NoUsableRun => "no usable run to start from",
            Stop::NoDirections => "the surrogate's Jacobian has fewer than three independent rows",
            Stop::Singular => "no step in the subspace improves the linear model",
            Stop::NoFeasibleStep => "no step keeps the hand clear of the cube",
            Stop::TrustRegion => "the trust radius shrank below 0.005 without progress",
            Stop::CoarseAtAim => {
                "the search's cell is at the re-aimed vector and the finer cell still misses"
            }
        })
    }
}

/// The refinement of a 3D answer ([`super::answer_3d`], [`super::answer_approach_3d`]) at the
/// search's cell, appending its proofs. The surrogate's
/// Jacobian chooses three directions (its rows, orthonormalised: the joints' combinations that
/// move the moment at all); three simulations a small step along each measure the simulator's
/// own 3x3 Jacobian there (the surrogate's column where no such step keeps the hand clear of
/// the cube or its run is not usable); then Newton steps in that subspace ([`newton_steps`]).
/// Returns the state it ended in (for [`refine_finer`]) and why it stopped. A search proof
/// already on target keeps the surrogate's Jacobian.
pub(super) fn refine(
    p: &Problem,
    proofs: &mut Vec<Proof3d>,
    on_target: &impl Fn(&Proof3d) -> bool,
) -> (Option<Newton>, Stop) {
    let Some(start) = best_at(proofs, p.prove.spacing) else {
        return (None, Stop::NoUsableRun);
    };
    let Some(m) = Proof3d::mean_moment(&proofs[start]) else {
        return (None, Stop::NoUsableRun);
    };
    let x = proofs[start].candidate.unit.clone();
    let miss = proofs[start]
        .miss
        .map_or(Real::INFINITY, |m| m.relative_norm);
    let surrogate = p.jacobian(&x);
    let directions = orthonormal_rows(&surrogate);
    if directions.len() < 3 {
        return (None, Stop::NoDirections);
    }
    // The surrogate's derivative along a direction: the column used where the simulator's
    // cannot be measured.
    let along = |v: &[Real]| -> [Real; 3] {
        std::array::from_fn(|j| (0..v.len()).map(|i| surrogate[i][j] * v[i]).sum())
    };
    let mut a = [[0.0; 3]; 3];
    for (k, v) in directions.iter().enumerate() {
        let column = along(v);
        (0..3).for_each(|j| a[j][k] = column[j]);
    }
    let mut newton = Newton {
        directions,
        a,
        x,
        m,
        miss,
        radius: 0.15,
    };
    if on_target(&proofs[start]) {
        return (Some(newton), Stop::OnTarget);
    }
    let budget = p.prove.refine_simulations;
    let mut used = 0;
    for k in 0..3 {
        if used >= budget {
            return (Some(newton), Stop::Budget);
        }
        let v = newton.directions[k].clone();
        // A step along the direction or against it, halved until the hand starts clear.
        let mut found = None;
        let mut h = DIFFERENCE_STEP;
        for _ in 0..3 {
            for sign in [1.0, -1.0] {
                let point: Vec<Real> = newton
                    .x
                    .iter()
                    .zip(&v)
                    .map(|(a, b)| a + sign * h * b)
                    .collect();
                if found.is_none() && inside(&point) && p.feasible(&point) {
                    found = Some((point, sign * h));
                }
            }
            if found.is_some() {
                break;
            }
            h *= 0.5;
        }
        // No step keeps the hand clear of the cube along this direction: the surrogate's
        // column stays (the Newton steps' runs then correct it by Broyden's update).
        let Some((point, signed_step)) = found else {
            continue;
        };
        used += 1;
        let proof = p.simulate(
            p.candidate_at(&point),
            format!("refine {used}"),
            p.prove.spacing,
        );
        let done = on_target(&proof);
        if let Some(mk) = Proof3d::mean_moment(&proof) {
            (0..3).for_each(|j| newton.a[j][k] = (mk[j] - m[j]) / signed_step);
        }
        proofs.push(proof);
        if done {
            break;
        }
    }
    // Newton from the best point so far.
    if let Some(b) = best_at(proofs, p.prove.spacing) {
        if let (Some(mb), Some(mi)) = (Proof3d::mean_moment(&proofs[b]), proofs[b].miss) {
            if mi.relative_norm < newton.miss {
                newton.x = proofs[b].candidate.unit.clone();
                (newton.m, newton.miss) = (mb, mi.relative_norm);
            }
        }
    }
    if proofs.last().is_some_and(on_target) {
        return (Some(newton), Stop::OnTarget);
    }
    let stop = newton_steps(
        p,
        &mut newton,
        p.desired,
        (&mut used, budget),
        p.prove.spacing,
        "refine",
        proofs,
        on_target,
    );
    (Some(newton), stop)
}

/// The refinement at the finer cell `spacing` with `FinerSteps::Newton`, the default (a
/// space mapping with the coarse cell's Jacobian
/// as the first model of the fine one's: Bandler et al. 1994, IEEE Trans. Microw. Theory
/// Tech. 42(12)): the first refinement's answer is run there; unless within the tolerance,
/// Newton steps start there from the Jacobian the first refinement measured (in the same
/// three directions), each step simulated at the finer cell and the Jacobian updated by
/// Broyden's rule. Where the cells' moments differ mostly by an offset that changes slowly
/// with the joints, the first step removes it.
pub(super) fn refine_finer(
    p: &Problem,
    mut newton: Newton,
    spacing: Real,
    proofs: &mut Vec<Proof3d>,
    on_target: &impl Fn(&Proof3d) -> bool,
) -> Stop {
    let budget = p.prove.finer_simulations;
    if budget == 0 {
        return Stop::Budget;
    }
    let first = p.simulate(p.candidate_at(&newton.x), "finer 1".into(), spacing);
    let start = (Proof3d::mean_moment(&first), first.miss);
    let done = on_target(&first);
    proofs.push(first);
    if done {
        return Stop::OnTarget;
    }
    let (Some(m), Some(miss)) = start else {
        return Stop::NoUsableRun;
    };
    (newton.m, newton.miss, newton.radius) = (m, miss.relative_norm, 0.15);
    let mut used = 1;
    newton_steps(
        p,
        &mut newton,
        p.desired,
        (&mut used, budget),
        spacing,
        "finer",
        proofs,
        on_target,
    )
}

/// The coarse cell's runs the refinement at a finer cell may make between two of its runs.
const REAIM_SIMULATIONS: usize = 4;

/// The refinement at the finer cell `spacing` with `FinerSteps::Reaim`, an output space
/// mapping (Bandler et al. 2004, IEEE Trans. Microw. Theory Tech. 52(1), "Space mapping: the
/// state of the art"; the 2D correction's form, `correct.rs`): the first refinement's answer
/// is run there; unless within the tolerance, the offset between the two cells' moments at
/// that hand is taken as the coarse cell's error, and the coarse cell's Newton steps go on
/// (the same directions and Jacobian) aimed at the desired vector less that offset, up to
/// [`REAIM_SIMULATIONS`] runs or within half the tolerance of the new aim; the hand they end
/// at is run at the finer cell again, and so on until the finer cell's runs are spent, or
/// until the coarse cell is already within half the tolerance of the new aim
/// ([`Stop::CoarseAtAim`]: the finer cell would run the same hand again). Each re-aimed run
/// records its aim ([`Proof3d::aim`]). The Newton steps stay at the cheap cell, where the
/// moment's dependence on the joints is what the Jacobian measured; the finer cell only
/// measures the offset, which this assumes changes slowly from one hand to the next. Between
/// 1 cm and 5 mm it mostly does; between 1 cm and 4 mm it did not on two answers measured
/// (docs/3d.md, "The re-aimed refinement on all ten").
///
/// The default ([`refine_finer`]) takes the Newton steps at the finer cell itself. On ten
/// held-out preshape targets at 5 mm eight of its answers stopped with their four runs spent,
/// a median 6.1% from the desired vector, the runs moving by 5-20% between neighbouring hands
/// (docs/3d.md, "What the preshape answers' misses are made of"); this one is measured beside
/// it there.
pub(super) fn reaim_finer(
    p: &Problem,
    mut newton: Newton,
    spacing: Real,
    proofs: &mut Vec<Proof3d>,
    on_target: &impl Fn(&Proof3d) -> bool,
) -> Stop {
    let budget = p.prove.finer_simulations;
    let mut coarse_used = 0;
    let mut stop = Stop::Budget;
    for used in 1..=budget {
        let fine = p.simulate(p.candidate_at(&newton.x), format!("finer {used}"), spacing);
        let done = on_target(&fine);
        let moment = Proof3d::mean_moment(&fine);
        proofs.push(fine);
        if done {
            return Stop::OnTarget;
        }
        let Some(fine_moment) = moment else {
            return Stop::NoUsableRun;
        };
        if used == budget {
            break;
        }
        // The coarse cell aimed at the desired vector less the cells' offset at this hand.
        let aim: [Real; 3] = std::array::from_fn(|k| p.desired[k] - (fine_moment[k] - newton.m[k]));
        let Some(miss) = Miss3d::of(newton.m, aim) else {
            return Stop::NoUsableRun;
        };
        (newton.miss, newton.radius) = (miss.relative_norm, 0.15);
        let start = newton.x.clone();
        let tolerance = 0.5 * p.prove.tolerance;
        let near_aim = |proof: &Proof3d| {
            Proof3d::mean_moment(proof)
                .and_then(|m| Miss3d::of(m, aim))
                .is_some_and(|m| m.relative_norm <= tolerance)
        };
        if newton.miss <= tolerance {
            return Stop::CoarseAtAim;
        }
        let coarse_budget = coarse_used + REAIM_SIMULATIONS;
        let first_reaimed = proofs.len();
        stop = newton_steps(
            p,
            &mut newton,
            aim,
            (&mut coarse_used, coarse_budget),
            p.prove.spacing,
            "reaim",
            proofs,
            &near_aim,
        );
        for proof in &mut proofs[first_reaimed..] {
            proof.aim = Some(aim);
        }
        // No coarse hand nearer the new aim: the finer cell would run the same hand again.
        if newton.x == start {
            return stop;
        }
        stop = Stop::Budget;
    }
    stop
}

/// Newton steps in the refinement's subspace at cell `spacing`, each simulated, until `used`
/// reaches the budget: the Jacobian updated by Broyden's rule from each, the step the linear
/// model's best within a trust radius ([`trust_region_step`]) that halves when a run gives less
/// than a quarter of what the model promised and doubles when it gives more than three
/// quarters at the radius, pulled back to hands that start clear of the cube; the best point
/// moves only to a run that misses less. The steps aim at `aim` (the desired vector, or the
/// re-aimed one of [`reaim_finer`]), and the misses they compare are from it. The proofs are
/// named `label N`, N counting `used`.
#[allow(clippy::too_many_arguments)]
fn newton_steps(
    p: &Problem,
    n: &mut Newton,
    aim: [Real; 3],
    (used, budget): (&mut usize, usize),
    spacing: Real,
    label: &str,
    proofs: &mut Vec<Proof3d>,
    on_target: &impl Fn(&Proof3d) -> bool,
) -> Stop {
    while *used < budget {
        let residual: [Real; 3] = std::array::from_fn(|k| aim[k] - n.m[k]);
        let Some(c) = trust_region_step(n.a, residual, n.radius) else {
            return Stop::Singular;
        };
        let target: Vec<Real> = (0..n.x.len())
            .map(|i| {
                (n.x[i] + (0..3).map(|k| c[k] * n.directions[k][i]).sum::<Real>()).clamp(0.0, 1.0)
            })
            .collect();
        let Some(next) = p.pull_back(&n.x, &target) else {
            return Stop::NoFeasibleStep;
        };
        let step: Vec<Real> = next.iter().zip(&n.x).map(|(a, b)| a - b).collect();
        // The step taken, in the subspace's coordinates (clamping and pulling back leave it
        // there only approximately).
        let taken: [Real; 3] =
            std::array::from_fn(|k| (0..step.len()).map(|i| step[i] * n.directions[k][i]).sum());
        let taken_norm2: Real = taken.iter().map(|v| v * v).sum();
        if taken_norm2 < 1e-12 {
            return Stop::NoFeasibleStep;
        }
        *used += 1;
        let proof = p.simulate(p.candidate_at(&next), format!("{label} {used}"), spacing);
        let done = on_target(&proof);
        let moment = Proof3d::mean_moment(&proof);
        match (moment, moment.and_then(|m| Miss3d::of(m, aim))) {
            (Some(m_new), Some(new_miss)) => {
                // What the model promised for this step (before Broyden's update) against what
                // the run gave: the trust region's ratio test (Nocedal & Wright 2006, Numerical
                // Optimization, algorithm 4.1).
                let norm3 = |v: [Real; 3]| v.iter().map(|x| x * x).sum::<Real>().sqrt();
                let promised = norm3(residual)
                    - norm3(std::array::from_fn(|j| {
                        residual[j] - (0..3).map(|k| n.a[j][k] * taken[k]).sum::<Real>()
                    }));
                let gained = norm3(residual) - norm3(std::array::from_fn(|j| aim[j] - m_new[j]));
                let ratio = if promised > 0.0 {
                    gained / promised
                } else {
                    -1.0
                };
                let seen: [Real; 3] = std::array::from_fn(|j| {
                    m_new[j] - n.m[j] - (0..3).map(|k| n.a[j][k] * taken[k]).sum::<Real>()
                });
                for j in 0..3 {
                    for k in 0..3 {
                        n.a[j][k] += seen[j] * taken[k] / taken_norm2;
                    }
                }
                let at_edge = taken_norm2.sqrt() >= 0.9 * n.radius;
                if ratio < 0.25 {
                    n.radius *= 0.5;
                } else if ratio > 0.75 && at_edge {
                    n.radius = (2.0 * n.radius).min(0.5);
                }
                if new_miss.relative_norm < n.miss {
                    (n.x, n.m, n.miss) = (next, m_new, new_miss.relative_norm);
                }
            }
            _ => n.radius *= 0.5,
        }
        proofs.push(proof);
        if done {
            return Stop::OnTarget;
        }
        if n.radius < 0.005 {
            return Stop::TrustRegion;
        }
    }
    Stop::Budget
}

/// Whether a unit-cube point lies inside the training ranges.
fn inside(u: &[Real]) -> bool {
    u.iter().all(|v| (0.0..=1.0).contains(v))
}

/// The three rows of a Jacobian (one column per free variable in `jacobian`'s layout),
/// orthonormalised by Gram-Schmidt; fewer when they are not independent.
fn orthonormal_rows(jacobian: &[[Real; 3]]) -> Vec<Vec<Real>> {
    let mut out: Vec<Vec<Real>> = Vec::new();
    for k in 0..3 {
        let mut v: Vec<Real> = jacobian.iter().map(|row| row[k]).collect();
        for w in &out {
            let d: Real = v.iter().zip(w).map(|(a, b)| a * b).sum();
            v.iter_mut().zip(w).for_each(|(a, b)| *a -= d * b);
        }
        let norm = v.iter().map(|a| a * a).sum::<Real>().sqrt();
        if norm > 1e-12 {
            out.push(v.into_iter().map(|a| a / norm).collect());
        }
    }
    out
}

/// The step `c` within `|c| <= radius` that minimises the linear model's residual
/// `|r - a c|`: the Newton step when it lies inside, else the Levenberg-Marquardt step
/// `(a^T a + lambda I)^-1 a^T r` whose length is the radius (Moré 1978, Lecture Notes in
/// Mathematics 630), lambda found by bisection. Unlike the Newton step cut to the radius, it
/// turns away from the directions the Jacobian barely moves, where a short model residual asks
/// for a long step. `None` when `a^T r` vanishes (no direction improves the model).
fn trust_region_step(a: [[Real; 3]; 3], r: [Real; 3], radius: Real) -> Option<[Real; 3]> {
    let norm = |v: [Real; 3]| v.iter().map(|x| x * x).sum::<Real>().sqrt();
    if let Some(c) = solve3(a, r) {
        if norm(c) <= radius {
            return Some(c);
        }
    }
    let ata: [[Real; 3]; 3] =
        std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[k][i] * a[k][j]).sum()));
    let atr: [Real; 3] = std::array::from_fn(|i| (0..3).map(|k| a[k][i] * r[k]).sum());
    if norm(atr) == 0.0 || !(radius > 0.0) {
        return None;
    }
    let step = |lambda: Real| {
        let mut m = ata;
        (0..3).for_each(|i| m[i][i] += lambda);
        solve3(m, atr)
    };
    // |c(lambda)| falls with lambda; at |a^T r| / radius it is at most the radius.
    let (mut lo, mut hi) = (0.0, norm(atr) / radius);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        match step(mid) {
            Some(c) if norm(c) > radius => lo = mid,
            _ => hi = mid,
        }
    }
    step(hi)
}

/// Solves the 3x3 system `a x = b` by Gaussian elimination with partial pivoting.
fn solve3(mut a: [[Real; 3]; 3], mut b: [Real; 3]) -> Option<[Real; 3]> {
    for c in 0..3 {
        let p = (c..3).max_by(|i, j| a[*i][c].abs().total_cmp(&a[*j][c].abs()))?;
        if a[p][c].abs() < 1e-300 {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..3 {
            let f = a[r][c] / a[c][c];
            for k in c..3 {
                a[r][k] -= f * a[c][k];
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = [0.0; 3];
    for r in (0..3).rev() {
        let tail: Real = (r + 1..3).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - tail) / a[r][r];
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The refinement's 3x3 solve, with a pivot that must be swapped in; a singular system
    /// has no solution.
    #[test]
    fn the_3x3_solve_pivots() {
        let x = solve3(
            [[0.0, 2.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 3.0]],
            [5.0, 1.0, 10.0],
        )
        .expect("regular");
        assert!(
            (x[0] - 1.0).abs() < 1e-12 && (x[1] - 1.0).abs() < 1e-12 && (x[2] - 3.0).abs() < 1e-12
        );
        assert!(solve3(
            [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 1.0]],
            [1.0; 3]
        )
        .is_none());
    }

    /// The trust-region step: the Newton step when it fits; otherwise a step of the radius's
    /// length whose model residual is no larger than the cut Newton step's, and on a Jacobian
    /// with one weak direction, much smaller; a singular Jacobian still gives a step.
    #[test]
    fn the_trust_region_step_minimises_the_model_within_the_radius() {
        let norm = |v: [Real; 3]| v.iter().map(|x| x * x).sum::<Real>().sqrt();
        let residual = |a: [[Real; 3]; 3], r: [Real; 3], c: [Real; 3]| {
            norm(std::array::from_fn(|j| {
                r[j] - (0..3).map(|k| a[j][k] * c[k]).sum::<Real>()
            }))
        };
        let a = [[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1e-3]];
        let small = [0.02, 0.01, 0.0];
        let c = trust_region_step(a, small, 1.0).expect("step");
        assert!((c[0] - 0.01).abs() < 1e-12 && (c[1] - 0.01).abs() < 1e-12 && c[2].abs() < 1e-12);
        // A residual mostly along the weak direction: Newton asks for a step of 10.
        let r = [0.2, 0.1, 0.01];
        let radius = 0.5;
        let c = trust_region_step(a, r, radius).expect("step");
        assert!((norm(c) - radius).abs() < 1e-9, "{c:?}");
        let newton = solve3(a, r).expect("regular");
        let cut = newton.map(|v| v * radius / norm(newton));
        let (tr, cut_r) = (residual(a, r, c), residual(a, r, cut));
        assert!(tr < 0.5 * cut_r, "trust region {tr} vs cut Newton {cut_r}");
        let singular = [[1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]];
        let c = trust_region_step(singular, [1.0, 1.0, 0.0], 0.1).expect("step");
        assert!((c[0] - 0.1).abs() < 1e-6 && c[1].abs() < 1e-12, "{c:?}");
        assert!(trust_region_step(singular, [0.0, 1.0, 0.0], 0.1).is_none());
    }

    /// The refinement's directions are orthonormal and span the Jacobian's rows; dependent
    /// rows give fewer.
    #[test]
    fn the_refinement_directions_span_the_jacobian_rows() {
        let j: Vec<[Real; 3]> = vec![
            [1.0, 0.0, 2.0],
            [0.0, 3.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.5, 0.0, -1.0],
        ];
        let d = orthonormal_rows(&j);
        assert_eq!(d.len(), 3);
        for a in 0..3 {
            for b in 0..3 {
                let dot: Real = d[a].iter().zip(&d[b]).map(|(x, y)| x * y).sum();
                assert!((dot - if a == b { 1.0 } else { 0.0 }).abs() < 1e-12);
            }
            // Each row of J (a column here) lies in the span.
            let row: Vec<Real> = j.iter().map(|r| r[a]).collect();
            let projected: Vec<Real> = (0..4)
                .map(|i| {
                    (0..3)
                        .map(|k| d[k][i] * d[k].iter().zip(&row).map(|(x, y)| x * y).sum::<Real>())
                        .sum()
                })
                .collect();
            assert!(row
                .iter()
                .zip(&projected)
                .all(|(x, y)| (x - y).abs() < 1e-12));
        }
        let dependent: Vec<[Real; 3]> = vec![[1.0, 2.0, 0.0], [0.0, 0.0, 1.0]];
        assert_eq!(orthonormal_rows(&dependent).len(), 2);
    }
}
