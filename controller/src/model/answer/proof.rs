//! Proving an answer: simulating its scene the way the training samples were simulated and
//! labelled, the one rule that `/v1/preshape`, `/v1/approach` and `preshape evaluate` share.

use crate::dataset::label;
use crate::model::learn::objective::Candidate;
use crate::model::learn::schema::Target;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use sim::scene::SceneSpec;
use sim::units::Real;
use sim::SimError;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// Moments below this (N m per metre) count as zero: relative error and direction are not
/// defined for them. It is 0.4% of the datasets' moment spread (0.27) and the refinement's
/// absolute tolerance.
pub const MOMENT_FLOOR: Real = 1e-3;

/// A resolution finer than a proof's preset: an answer's scene run there instead (the preset
/// dropped, its cell or spacing and CFL number set).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Resolution {
    /// Cell size or particle spacing (m).
    pub spacing: Real,
    pub cfl: Real,
}

impl Resolution {
    /// `spec` at this resolution.
    pub fn apply(self, mut spec: SceneSpec) -> SceneSpec {
        spec.preset = None;
        spec.fluid.spacing = self.spacing;
        spec.numerics.cfl = Some(self.cfl);
        spec
    }
}

/// What a simulation of a candidate gave.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Simulated {
    /// The model's target quantity, simulated; `None` when the scene could not be simulated.
    pub moment_z: Option<Real>,
    /// The result's end-window moment and end reason, for reference.
    pub end_window_moment_z: Option<Real>,
    pub end_reason: Option<String>,
    pub contact_time_s: Option<Real>,
    pub note: Option<String>,
    pub wall_time_s: f64,
    /// The run was stopped by its caller (a deadline), not finished.
    pub stopped: bool,
    /// The run's `diagnostics.stable`; `None` when there was no run. An unstable run is no
    /// proof: its candidate gets no error and is never chosen.
    #[serde(default)]
    pub stable: Option<bool>,
}

impl Simulated {
    /// Whether the run is one the datasets would learn from: contact with the object, not
    /// sooner than `min_contact_time_s`, stable (no note). Early contact, no contact or fingers
    /// that meet each other give a moment too, but not the approach the models were trained on.
    pub fn like_samples(&self) -> bool {
        self.note.is_none() && self.moment_z.is_some()
    }
    /// The moment of a stable run: an unstable run proves nothing.
    pub fn stable_moment(&self) -> Option<Real> {
        self.moment_z.filter(|_| self.stable == Some(true))
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluated {
    pub candidate: Candidate,
    pub simulated: Simulated,
    pub abs_error: Option<Real>,
}

/// The candidate to answer with: among those on target (simulated error within `tolerance`),
/// the lowest error of the runs like the samples, else the lowest error of the others; off
/// target, the lowest error whatever the run. A run with early contact that hits the target
/// loses to a clean one that hits it too, but not to a clean one that misses. Candidates
/// without an error (not simulated, unstable) are never chosen; with none at all, the first.
pub fn choose(evaluated: &[Evaluated], tolerance: Real) -> usize {
    evaluated
        .iter()
        .enumerate()
        .filter_map(|(i, e)| {
            let err = e.abs_error?;
            let on_target = err <= tolerance;
            Some((
                i,
                (!on_target, on_target && !e.simulated.like_samples(), err),
            ))
        })
        .min_by(|(_, a), (_, b)| a.0.cmp(&b.0).then(a.1.cmp(&b.1)).then(a.2.total_cmp(&b.2)))
        .map_or(0, |(i, _)| i)
}

/// Simulates a scene the way the samples were simulated and returns the target quantity; a
/// given [`Stop`] may end the run early (the caller no longer needs it).
pub type Simulate<'a> = &'a (dyn Fn(SceneSpec, Option<Stop>) -> Simulated + Sync);

/// A stop condition asked before every time step; a reason ends the run (a deadline passed).
pub type Stop<'a> = &'a (dyn Fn() -> Option<String> + Sync);

/// Proves one candidate; a given [`Stop`] may end its run early.
pub type Prove<'a> = &'a (dyn Fn(Candidate, Option<Stop>) -> Evaluated + Sync);

impl Evaluated {
    /// On target (error within `tolerance`) by a run like the training samples: the proof the
    /// refinement stops at.
    pub fn clean_on_target(&self, tolerance: Real) -> bool {
        self.simulated.like_samples() && self.abs_error.is_some_and(|x| x <= tolerance)
    }
}

/// A candidate's predicted run length (s of simulated time, the kinematic end of its run):
/// a grid run's wall time grows with it (correlation 0.88 over 40 approach proofs).
pub type RunLength<'a> = &'a (dyn Fn(&Candidate) -> Real + Sync);

/// Proves `candidates` side by side. With `early`, they are ranked by its predicted run length,
/// shortest first (ties in the given order), and the best-ranked candidate proven clean on
/// target ends the round: lower-ranked runs still going are stopped, and every lower-ranked
/// candidate is left out, finished or not. A candidate is stopped only by a better-ranked one,
/// so the candidates kept, and their proofs, are the same however the runs were timed; ranking
/// the shortest first makes the run that can end the round the one likely to end first.
/// Returns the proofs kept, in the given order, and how many were left out.
pub fn prove_ranked(
    candidates: Vec<Candidate>,
    early: Option<RunLength>,
    tolerance: Real,
    prove: Prove,
) -> (Vec<Evaluated>, usize) {
    let Some(run_length) = early else {
        let all = candidates.into_par_iter().map(|c| prove(c, None)).collect();
        return (all, 0);
    };
    let lengths: Vec<Real> = candidates.iter().map(run_length).collect();
    let mut order: Vec<usize> = (0..candidates.len()).collect();
    order.sort_by(|a, b| lengths[*a].total_cmp(&lengths[*b]));
    let mut rank_of = vec![0; order.len()];
    for (rank, i) in order.into_iter().enumerate() {
        rank_of[i] = rank;
    }
    let first_on_target = AtomicUsize::new(usize::MAX);
    let proven: Vec<(usize, Evaluated)> = candidates
        .into_par_iter()
        .zip(rank_of)
        .map(|(c, rank)| {
            let stop = || {
                (first_on_target.load(Ordering::Relaxed) < rank)
                    .then(|| "a better-ranked candidate was proven on target".to_string())
            };
            let e = prove(c, Some(&stop));
            if e.clean_on_target(tolerance) {
                first_on_target.fetch_min(rank, Ordering::Relaxed);
            }
            (rank, e)
        })
        .collect();
    let last_kept = first_on_target.into_inner();
    let (kept, left_out): (Vec<_>, Vec<_>) =
        proven.into_iter().partition(|(rank, _)| *rank <= last_kept);
    (kept.into_iter().map(|(_, e)| e).collect(), left_out.len())
}

/// Simulates `spec` and labels it as the datasets do (usable when the fingers touch the object,
/// not before `min_contact_time_s`), reporting the model's `target` quantity; with `stop`, the
/// run ends early when it gives a reason.
pub fn prove_scene(
    spec: SceneSpec,
    target: Target,
    min_contact_time_s: Real,
    stop: Option<Stop>,
) -> Simulated {
    let t0 = Instant::now();
    let outcome = match stop {
        Some(stop) => sim::run_spec(&spec, Some(stop)),
        None => sim::run_spec(&spec, None),
    };
    let stopped = matches!(outcome, Err(SimError::Stopped { .. }));
    let s = label(0, spec, outcome, min_contact_time_s);
    let r = s.result.as_ref();
    Simulated {
        moment_z: r.map(|r| target.of(r)),
        end_window_moment_z: r.map(|r| r.moment_z),
        end_reason: r.map(|r| r.end_reason.name().to_string()),
        contact_time_s: r.and_then(|r| r.contact_time_s),
        note: s.reason,
        wall_time_s: t0.elapsed().as_secs_f64(),
        stopped,
        stable: r.map(|r| r.diagnostics.stable),
    }
}

/// The simulator as the datasets use it: [`prove_scene`], run to its end unless the caller
/// stops it.
pub fn simulate_like_samples(
    target: Target,
    min_contact_time_s: Real,
) -> impl Fn(SceneSpec, Option<Stop>) -> Simulated + Sync {
    move |spec, stop| prove_scene(spec, target, min_contact_time_s, stop)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::learn::objective::Source;

    fn proven(abs_error: Option<Real>, note: Option<&str>) -> Evaluated {
        Evaluated {
            candidate: Candidate {
                source: Source::Search,
                hand: Default::default(),
                outputs: Default::default(),
                predicted: Real::NAN,
                predicted_std: Real::NAN,
                objective: Real::NAN,
            },
            simulated: Simulated {
                moment_z: abs_error.map(|_| 0.1),
                end_window_moment_z: None,
                end_reason: None,
                contact_time_s: None,
                note: note.map(String::from),
                wall_time_s: 0.0,
                stopped: false,
                stable: Some(true),
            },
            abs_error,
        }
    }

    #[test]
    fn a_clean_run_on_target_beats_an_early_one_but_a_miss_does_not() {
        let early = Some("early contact at 0.087 s, before min_contact_time_s = 0.1 s");
        let tol = 0.002;
        // Both on target: the clean one, though its error is larger.
        let c = [proven(Some(0.0), early), proven(Some(0.0015), None)];
        assert_eq!(choose(&c, tol), 1);
        // The clean one misses: the early run on target wins.
        let c = [proven(Some(0.1665), None), proven(Some(0.0), early)];
        assert_eq!(choose(&c, tol), 1);
        // Both off target: the lower error, whatever the run.
        let c = [proven(Some(0.05), None), proven(Some(0.01), early)];
        assert_eq!(choose(&c, tol), 1);
        // All clean: the lowest error; candidates without an error are never chosen.
        let c = [
            proven(None, None),
            proven(Some(0.003), None),
            proven(Some(0.001), None),
        ];
        assert_eq!(choose(&c, tol), 2);
        assert_eq!(choose(&[proven(None, None), proven(None, early)], tol), 0);
    }
    /// Candidate `i` (in its `objective`) proven after `plan[i].0` ms, on target or missing by
    /// 0.1 as `plan[i].1` says; a stop ends the wait, and the run then has no moment.
    fn timed_proof(
        plan: &[(u64, bool)],
    ) -> impl Fn(Candidate, Option<Stop>) -> Evaluated + Sync + '_ {
        move |c, stop| {
            let (delay_ms, hits) = plan[c.objective as usize];
            let mut e = proven(Some(if hits { 0.0 } else { 0.1 }), None);
            e.candidate = c;
            let started = Instant::now();
            while started.elapsed().as_millis() < u128::from(delay_ms) {
                if let Some(reason) = stop.and_then(|f| f()) {
                    e.simulated.stopped = true;
                    e.simulated.moment_z = None;
                    e.simulated.note = Some(reason);
                    e.abs_error = None;
                    return e;
                }
                std::thread::sleep(std::time::Duration::from_millis(1));
            }
            e
        }
    }

    fn numbered(n: usize) -> Vec<Candidate> {
        (0..n)
            .map(|i| {
                let mut c = proven(None, None).candidate;
                c.objective = i as Real;
                c
            })
            .collect()
    }

    fn numbers(kept: &[Evaluated]) -> Vec<usize> {
        kept.iter()
            .map(|e| e.candidate.objective as usize)
            .collect()
    }

    #[test]
    fn the_best_ranked_proof_on_target_ends_the_round_whichever_run_ends_first() {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(3)
            .build()
            .expect("a pool");
        pool.install(|| {
            let tol = 0.002;
            // Predicted run lengths rank the candidates 1, 0, 2.
            let lengths = [0.3, 0.2, 0.5];
            let length = |c: &Candidate| lengths[c.objective as usize];
            let early = Some(&length as RunLength);
            let run = |plan: &[(u64, bool)]| {
                let (kept, left_out) = prove_ranked(numbered(3), early, tol, &timed_proof(plan));
                assert!(kept.iter().all(|e| !e.simulated.stopped));
                (numbers(&kept), left_out)
            };
            // The best-ranked (1) on target and quick: the slower runs are stopped, left out.
            assert_eq!(run(&[(2000, true), (0, true), (2000, false)]), (vec![1], 2));
            // Candidate 0 on target ends first, 1 on target later: 1 is kept alone, the same
            // answer as when it ended first; 0's finished run is left out too.
            assert_eq!(run(&[(0, true), (150, true), (2000, false)]), (vec![1], 2));
            // The best-ranked misses: the next on target ends the round, both are kept.
            assert_eq!(
                run(&[(0, true), (100, false), (2000, true)]),
                (vec![0, 1], 1)
            );
            // None on target: every candidate is kept.
            assert_eq!(
                run(&[(0, false), (30, false), (10, false)]),
                (vec![0, 1, 2], 0)
            );
            // Without an early end every candidate is proven to its end.
            let plan = [(0, true), (30, true), (10, true)];
            let (kept, left_out) = prove_ranked(numbered(3), None, tol, &timed_proof(&plan));
            assert_eq!((numbers(&kept), left_out), (vec![0, 1, 2], 0));
            assert!(kept.iter().all(|e| !e.simulated.stopped));
        });
    }
}
