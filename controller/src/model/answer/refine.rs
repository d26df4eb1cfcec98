//! Refinement with the real simulator (mode `search+refine`). The desired moment is one number,
//! so the answers that produce it form a surface in the four free variables, and a few
//! simulations suffice to land on it: root finding of the simulated miss `f = m - m*` along
//! one line of the unit cube, within a time budget and a count of simulations.
//!
//! - When two simulated points miss on opposite sides, the line joins the best one to the
//!   nearest point on the other side, which brackets a root already.
//! - Otherwise the line leaves the best candidate along the forward surrogate's gradient, the
//!   first step sized by the surrogate's slope (a Newton step), the next ones by the secant of
//!   the simulated misses, until the miss changes sign.
//! - A bracket then shrinks by regula falsi with the Illinois modification (Dowell and Jarratt
//!   1971), superlinear on smooth functions and never leaving the bracket.
//! - A line that stalls (the moment jumps across the target, which contact makes possible, or
//!   the secant finds no way down) gives way to a new one from the points simulated so far,
//!   three lines at most.
//!
//! A generic optimiser (Nelder-Mead, CMA-ES) would spend its simulations on a four-dimensional
//! simplex or population, where a scalar target needs a one-dimensional search; the stopping
//! rule (the simulated miss within tolerance, or the budget spent) is the caller's, so the loop
//! is written out here.

use super::proof::{prove_ranked, Evaluated, Prove, RunLength, MOMENT_FLOOR};
use super::search::Feasible;
use crate::model::error::ModelError;
use crate::model::learn::free::Free;
use crate::model::learn::objective::{candidate_at, slope, Source};
use crate::model::learn::schema::Query;
use crate::model::learn::surrogate::Ensemble;
use serde::{Deserialize, Serialize};
use sim::scene::spec::HandSpec;
use sim::units::Real;
use std::time::Instant;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RefineConfig {
    /// Wall time (s) the refinement may spend, counted from its start; a simulation is begun
    /// only when the mean time of those so far still fits. `None` (the default): no wall-time
    /// stop, so the refinement ends after `max_simulations` or within tolerance and the same
    /// query gives the same answer however busy the machine is. A budget makes the answer
    /// depend on the machine's speed.
    pub budget_s: Option<f64>,
    pub max_simulations: usize,
    /// Stop once the simulated miss is within `max(rel_tolerance * |m*|, abs_tolerance)`.
    pub rel_tolerance: Real,
    pub abs_tolerance: Real,
}

impl Default for RefineConfig {
    fn default() -> Self {
        RefineConfig {
            budget_s: None,
            max_simulations: 8,
            rel_tolerance: 0.02,
            abs_tolerance: MOMENT_FLOOR,
        }
    }
}

impl RefineConfig {
    /// The miss that counts as on target for the desired moment `desired`.
    pub fn tolerance(&self, desired: Real) -> Real {
        (self.rel_tolerance * desired.abs()).max(self.abs_tolerance)
    }

    pub fn check(&self) -> Result<(), ModelError> {
        if self
            .budget_s
            .is_some_and(|b| !(b.is_finite() && (0.0..=600.0).contains(&b)))
        {
            return Err(ModelError::invalid(
                "refine_budget_s",
                "must be a number of seconds in 0..=600",
            ));
        }
        if !(self.rel_tolerance.is_finite()
            && self.rel_tolerance > 0.0
            && self.rel_tolerance <= 0.5)
        {
            return Err(ModelError::invalid(
                "refine_tolerance",
                "must be a relative miss in (0, 0.5]",
            ));
        }
        if self.max_simulations > 64 {
            return Err(ModelError::invalid(
                "refine_simulations",
                "at most 64 simulations per refinement",
            ));
        }
        Ok(())
    }
}

/// What the refinement did, for the answer's report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct RefineReport {
    /// Which lines were searched, in order.
    pub line: String,
    pub simulations: usize,
    /// Rounds of simulation, one after another: a round is one point, or two side by side (a
    /// point and its companion). The answer's latency is that of its rounds.
    #[serde(default)]
    pub rounds: usize,
    pub stop_reason: String,
    pub wall_time_s: f64,
}

/// One simulated point on a line.
#[derive(Debug, Clone, Copy)]
struct Point {
    t: f64,
    miss: Real,
}

/// At most this many lines per refinement: a line that stalls (the miss stops changing, or
/// the moment jumps where it should cross the target) gives way to the next.
const MAX_LINES: usize = 3;

/// How one line search ended.
enum Ended {
    /// Within tolerance, out of budget or simulations, or a simulation failed: stop.
    Done(String),
    /// This line can do no better: try another.
    Stalled(String),
}

/// What a refinement works with, and what it has simulated so far.
struct Refinement<'a> {
    ens: &'a Ensemble,
    q: &'a Query,
    template: &'a HandSpec,
    free: Free,
    feasible: Feasible<'a>,
    run_length: RunLength<'a>,
    cfg: &'a RefineConfig,
    simulate: Prove<'a>,
    started: Instant,
    tolerance: Real,
    /// Every simulated point (unit cube) and its miss: the candidates, then the refinement's.
    known: Vec<([f64; 4], Real)>,
    mean_sim_s: f64,
    sims_before: usize,
    out: Vec<Evaluated>,
    /// Rounds run so far (see [`RefineReport::rounds`]).
    rounds: usize,
}

impl Refinement<'_> {
    fn best(&self) -> Option<usize> {
        (0..self.known.len())
            .min_by(|a, b| self.known[*a].1.abs().total_cmp(&self.known[*b].1.abs()))
    }

    /// Simulates the line's point `t` and, on the other core, its `companion` if one is given
    /// and the count of simulations allows it; returns both misses, or says why the line ends.
    /// The two are ranked by their predicted run length: once the better-ranked is proven on
    /// target, the other's run is stopped and left out (see [`prove_ranked`]).
    fn probe(
        &mut self,
        origin: &[f64; 4],
        direction: &[f64; 4],
        t: f64,
        companion: Option<f64>,
    ) -> Result<(Real, Option<Real>), Ended> {
        if self.out.len() >= self.cfg.max_simulations {
            return Err(Ended::Done(format!(
                "{} simulations done",
                self.cfg.max_simulations
            )));
        }
        if let Some(budget) = self.cfg.budget_s {
            if self.started.elapsed().as_secs_f64() + self.mean_sim_s > budget {
                return Err(Ended::Done(format!(
                    "the next simulation (~{:.1} s) would exceed the {budget:.1} s budget",
                    self.mean_sim_s
                )));
            }
        }
        let companion = companion.filter(|_| self.out.len() + 2 <= self.cfg.max_simulations);
        let candidate = |t: f64, n: usize| {
            let u: [f64; 4] =
                std::array::from_fn(|k| (origin[k] + t * direction[k]).clamp(0.0, 1.0));
            let c = candidate_at(
                self.ens,
                self.q,
                self.template,
                &self.free,
                &u,
                Source::Refine(n),
            )
            .map_err(|e| Ended::Done(e.to_string()))?;
            Ok::<_, Ended>((u, c))
        };
        let n = self.out.len();
        let (u, c) = candidate(t, n + 1)?;
        self.rounds += 1;
        // Where each of the round's candidates lies on the line, by its source.
        let mut at = vec![(c.source, t, u)];
        let mut round = vec![c];
        if let Some(tc) = companion {
            let (uc, cc) = candidate(tc, n + 2)?;
            at.push((cc.source, tc, uc));
            round.push(cc);
        }
        let (proven, _) = prove_ranked(round, Some(self.run_length), self.tolerance, self.simulate);
        let mut misses = Vec::new();
        let mut failed = None;
        // Kept in the given order (point, companion); one left out means the other is on target.
        for e in proven {
            let Some(&(_, t, u)) = at.iter().find(|(s, _, _)| *s == e.candidate.source) else {
                continue;
            };
            let done = (self.sims_before + self.out.len()) as f64;
            self.mean_sim_s = (self.mean_sim_s * done + e.simulated.wall_time_s) / (done + 1.0);
            match e.simulated.moment_z {
                Some(m) => {
                    let miss = m - self.q.desired();
                    self.known.push((u, miss));
                    misses.push(miss);
                }
                None => failed = failed.or(Some(t)),
            }
            self.out.push(e);
        }
        if let Some(t) = failed {
            return Err(Ended::Done(format!(
                "a refined candidate could not be simulated (t = {t:.3})"
            )));
        }
        if let Some(best) = misses.iter().map(|m| m.abs()).min_by(|a, b| a.total_cmp(b)) {
            if best <= self.tolerance {
                return Err(Ended::Done(format!(
                    "simulated miss {best:.4} within {:.4}",
                    self.tolerance
                )));
            }
        }
        Ok((misses[0], misses.get(1).copied()))
    }

    /// Whether the hand at `t` on the line may be proven (the caller's test).
    fn feasible_at(&self, origin: &[f64; 4], direction: &[f64; 4], t: f64) -> bool {
        let u: [f64; 4] = std::array::from_fn(|k| (origin[k] + t * direction[k]).clamp(0.0, 1.0));
        (self.feasible)(&self.free.hand_at(self.q, self.template, &u))
    }

    /// Root finding of the miss along `origin + t direction` from the simulated `points`
    /// (and a first point `next` to simulate, if given): secant steps until the miss changes
    /// sign, then regula falsi (Illinois).
    fn line(
        &mut self,
        origin: [f64; 4],
        direction: [f64; 4],
        mut points: Vec<Point>,
        mut next: Option<f64>,
    ) -> Ended {
        let mut bracket: Option<(Point, Point, i8)> = None;
        loop {
            if bracket.is_none() {
                bracket = bracket_of(&points);
            }
            let t = match (next.take(), &bracket) {
                (Some(t), _) => t,
                (None, Some((a, c, _))) => {
                    if (c.t - a.t).abs() < 2e-3 {
                        return Ended::Stalled(format!(
                            "the miss jumps from {:.4} to {:.4} within {:.4} of the cube: the moment is discontinuous there",
                            a.miss,
                            c.miss,
                            (c.t - a.t).abs()
                        ));
                    }
                    (a.t * c.miss - c.t * a.miss) / (c.miss - a.miss)
                }
                (None, None) => {
                    // Secant through the two best points, the step from the best at most 0.3
                    // of the cube.
                    let mut by_miss = points.clone();
                    by_miss.sort_by(|a, b| a.miss.abs().total_cmp(&b.miss.abs()));
                    let (r, p) = (by_miss[0], by_miss[1]);
                    let step = (-r.miss * (r.t - p.t) / (r.miss - p.miss)).clamp(-0.3, 0.3);
                    let t = r.t + step;
                    if !step.is_finite()
                        || step.abs() < 1e-3
                        || points.iter().any(|p| (p.t - t).abs() < 1e-3)
                    {
                        return Ended::Stalled(format!(
                            "the secant returns to simulated points (best miss {:.4} here)",
                            r.miss
                        ));
                    }
                    t
                }
            };
            // A hand that cannot be proven like the samples (the scene check refuses it, or it
            // touches before `min_contact_time_s`): halve the step from the nearest simulated
            // point, three times at most.
            let nearest = points
                .iter()
                .map(|p| p.t)
                .min_by(|a, b| (a - t).abs().total_cmp(&(b - t).abs()))
                .unwrap_or(0.0);
            let mut t = t;
            let mut provable = self.feasible_at(&origin, &direction, t);
            for _ in 0..3 {
                if provable {
                    break;
                }
                t = nearest + 0.5 * (t - nearest);
                provable = self.feasible_at(&origin, &direction, t);
            }
            if !provable {
                return Ended::Stalled(format!(
                    "the line reaches hands that cannot run like the samples (t = {t:.3})"
                ));
            }
            let companion = companion_of(nearest, t, bracket.as_ref())
                .filter(|tc| self.feasible_at(&origin, &direction, *tc));
            let (miss, companion_miss) = match self.probe(&origin, &direction, t, companion) {
                Ok(m) => m,
                Err(ended) => return ended,
            };
            let p = Point { t, miss };
            points.push(p);
            if let Some((a, c, side)) = bracket.as_mut() {
                if p.miss.signum() == c.miss.signum() {
                    *c = p;
                    if *side == -1 {
                        a.miss *= 0.5;
                    }
                    *side = -1;
                } else {
                    *a = p;
                    if *side == 1 {
                        c.miss *= 0.5;
                    }
                    *side = 1;
                }
            }
            if let (Some(tc), Some(miss)) = (companion, companion_miss) {
                let pc = Point { t: tc, miss };
                points.push(pc);
                // The companion tightens a bracket it falls in: it replaces the end on its side,
                // whose halved miss (Illinois) it makes moot.
                if let Some((a, c, side)) = bracket.as_mut() {
                    if strictly_between(a, c, tc) {
                        if pc.miss.signum() == a.miss.signum() {
                            *a = pc;
                        } else {
                            *c = pc;
                        }
                        *side = 0;
                    }
                }
            }
        }
    }
}

/// The point simulated beside the next one `t` on the other core (a single grid run keeps one
/// core busy; two side by side take ~1.1x the time of one): half a step beyond `t`, away from
/// `nearest`, the simulated point the step left from. A step from one side of a root tends to
/// stop short of it (regula falsi approaches a convex miss from one side; a Newton step from
/// the surrogate's slope is off by the surrogate's error in it), so the companion often lands
/// across the root and the next step has a tight bracket. Inside a bracket it stays inside.
fn companion_of(nearest: f64, t: f64, bracket: Option<&(Point, Point, i8)>) -> Option<f64> {
    let tc = t + 0.5 * (t - nearest);
    let inside = bracket.is_none_or(|(a, c, _)| strictly_between(a, c, tc));
    (inside && (tc - t).abs() >= 1e-3).then_some(tc)
}

/// Whether `t` lies strictly inside the bracket's ends `a` and `c` (in either order).
fn strictly_between(a: &Point, c: &Point, t: f64) -> bool {
    a.t.min(c.t) < t && t < a.t.max(c.t)
}

/// Refines from the simulated candidates `done`; `simulate` proves a new candidate. Returns
/// the new candidates, all simulated, and the report.
pub(crate) fn refine(
    ens: &Ensemble,
    q: &Query,
    template: &HandSpec,
    feasible: Feasible,
    run_length: RunLength,
    done: &[Evaluated],
    cfg: &RefineConfig,
    simulate: Prove,
) -> Result<(Vec<Evaluated>, RefineReport), ModelError> {
    let free = Free::of(ens, q)?;
    let desired = q.desired();
    let sims: Vec<f64> = done
        .iter()
        .filter(|e| e.simulated.moment_z.is_some())
        .map(|e| e.simulated.wall_time_s)
        .collect();
    let mut r = Refinement {
        ens,
        q,
        template,
        free,
        feasible,
        run_length,
        cfg,
        simulate,
        started: Instant::now(),
        tolerance: cfg.tolerance(desired),
        known: done
            .iter()
            .filter_map(|e| {
                Some((
                    free.unit_of(q, &e.candidate.hand),
                    e.simulated.moment_z? - desired,
                ))
            })
            .collect(),
        mean_sim_s: sims.iter().sum::<f64>() / sims.len().max(1) as f64,
        sims_before: sims.len(),
        out: Vec::new(),
        rounds: 0,
    };
    let mut lines: Vec<String> = Vec::new();
    let mut used_pairs: Vec<([f64; 4], [f64; 4])> = Vec::new();
    let mut used_origins: Vec<[f64; 4]> = Vec::new();
    let same = |a: &[f64; 4], b: &[f64; 4]| distance(a, b) < 1e-6;
    let mut stop = String::new();
    for _ in 0..MAX_LINES {
        let Some(b) = r.best() else {
            stop = "no candidate could be simulated".into();
            break;
        };
        let (u_b, miss_b) = r.known[b];
        if miss_b.abs() <= r.tolerance {
            stop = format!("the best candidate is already within {:.4}", r.tolerance);
            break;
        }
        // The nearest point on the other side of the target not yet paired with this one.
        let partner = r
            .known
            .iter()
            .filter(|(u, m)| {
                m.signum() != miss_b.signum()
                    && !same(u, &u_b)
                    && !used_pairs.iter().any(|(x, y)| same(x, &u_b) && same(y, u))
            })
            .min_by(|a, c| distance(&a.0, &u_b).total_cmp(&distance(&c.0, &u_b)))
            .copied();
        let ended = if let Some((u_j, miss_j)) = partner {
            used_pairs.push((u_b, u_j));
            lines.push(format!(
                "between simulated points missing by {miss_b:.4} and {miss_j:.4}"
            ));
            let d = std::array::from_fn(|k| u_j[k] - u_b[k]);
            let points = vec![
                Point {
                    t: 0.0,
                    miss: miss_b,
                },
                Point {
                    t: 1.0,
                    miss: miss_j,
                },
            ];
            r.line(u_b, d, points, None)
        } else {
            // Along the surrogate's gradient from the best point not yet an origin.
            let mut order: Vec<usize> = (0..r.known.len()).collect();
            order.sort_by(|a, c| r.known[*a].1.abs().total_cmp(&r.known[*c].1.abs()));
            let Some(o) = order
                .into_iter()
                .find(|i| !used_origins.iter().any(|u| same(u, &r.known[*i].0)))
            else {
                stop = "every simulated point has been a line's origin".into();
                break;
            };
            let (u_o, miss_o) = r.known[o];
            used_origins.push(u_o);
            let (_, g) = slope(ens, q, &free, &u_o)?;
            let norm = distance(&g, &[0.0; 4]);
            if !(norm.is_finite() && norm > 1e-9) {
                stop = "the surrogate is flat at the best candidate".into();
                break;
            }
            // The unit direction in which the surrogate's moment moves towards the target;
            // the first step is the Newton step of its slope, at most 0.3 of the cube.
            let sign = -miss_o.signum();
            let d = std::array::from_fn(|k| sign * g[k] / norm);
            let first = (miss_o.abs() / norm).min(0.3);
            lines.push(format!(
                "along the surrogate's gradient from a point missing by {miss_o:.4} (first step {first:.3})"
            ));
            let points = vec![Point {
                t: 0.0,
                miss: miss_o,
            }];
            r.line(u_o, d, points, Some(first))
        };
        match ended {
            Ended::Done(reason) => {
                stop = reason;
                break;
            }
            Ended::Stalled(reason) => stop = reason,
        }
    }
    let report = RefineReport {
        line: lines.join("; then "),
        simulations: r.out.len(),
        rounds: r.rounds,
        stop_reason: stop,
        wall_time_s: r.started.elapsed().as_secs_f64(),
    };
    Ok((r.out, report))
}

fn distance(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// The two nearest points (in t) with misses of opposite signs, if any.
fn bracket_of(points: &[Point]) -> Option<(Point, Point, i8)> {
    let mut sorted = points.to_vec();
    sorted.sort_by(|a, b| a.t.total_cmp(&b.t));
    sorted
        .windows(2)
        .filter(|w| w[0].miss.signum() != w[1].miss.signum())
        .min_by(|a, b| (a[1].t - a[0].t).total_cmp(&(b[1].t - b[0].t)))
        .map(|w| (w[0], w[1], 0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bracket_is_the_nearest_sign_change() {
        let p = |t, miss| Point { t, miss };
        let b = bracket_of(&[p(0.0, 1.0), p(1.0, -1.0), p(0.4, 0.5), p(0.6, -0.2)]).expect("one");
        assert_eq!((b.0.t, b.1.t), (0.4, 0.6));
        assert!(bracket_of(&[p(0.0, 1.0), p(0.3, 0.5)]).is_none());
    }

    #[test]
    fn the_companion_goes_half_a_step_on_and_stays_in_its_bracket() {
        let p = |t, miss| Point { t, miss };
        // A Newton step of 0.2 from the origin: the companion at 0.3.
        let tc = companion_of(0.0, 0.2, None).expect("a companion");
        assert!((tc - 0.3).abs() < 1e-12);
        // A step back towards 0 from 0.5 goes on past 0.3.
        assert!((companion_of(0.5, 0.3, None).expect("one") - 0.2).abs() < 1e-12);
        // Inside the bracket [0, 1], from 0.2 to 0.6: the companion at 0.8; from 0.2 to 0.9 it
        // would leave the bracket, so there is none.
        let b = (p(0.0, 1.0), p(1.0, -1.0), 0);
        assert!((companion_of(0.2, 0.6, Some(&b)).expect("one") - 0.8).abs() < 1e-12);
        assert!(companion_of(0.2, 0.9, Some(&b)).is_none());
        // No companion on top of the point itself.
        assert!(companion_of(0.3, 0.3, None).is_none());
    }
}
