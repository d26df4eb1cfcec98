//! Correcting a `search+refine` answer by a finer resolution than its proof's preset: a
//! two-fidelity refinement with an additive correction (the simplest form of space mapping,
//! Bandler et al. 1994, IEEE Trans. Microw. Theory Tech. 42(12); the additive discrepancy of
//! Kennedy & O'Hagan 2000, Biometrika 87(1)).
//!
//! A proof at a preset misses the converged moment by the preset's own error (grid `standard`,
//! 5 mm: on the datasets' rectangles a median 6-7% from the same hand at 2.5 mm, on circles
//! 24-34%), and refining at the preset cannot see it. But the difference between a finer run
//! and the preset's run changes slowly with the hand: on 40 held-out `preshape` samples, a 2
//! degree change of the base joints (a median 21% change of the moment) left the 5 mm moment
//! plus the difference measured before the change a median 1.5% (rectangles) and 2.1% (circles)
//! from the 2.5 mm run, against 6.1% and 31% uncorrected (docs/recommendations/fine-correction).
//! So one finer run of the answer tells the cheap runs where to aim:
//!
//! 1. the answer `x0` (preset moment `c0`) is run at the finer resolution: `f0`; within the
//!    refinement's tolerance of `desired` there, it is the answer;
//! 2. otherwise the refinement runs again at the preset from every candidate proven so far,
//!    aimed at `desired - (f0 - c0)`;
//! 3. its answer `x1` is run at the finer resolution: `f1`, and the answer is whichever of `x0`
//!    and `x1` the usual rule chooses there (the lowest error, a clean run first among those on
//!    target).
//!
//! Two finer runs an answer at most; the answer's moment is a finer run's, never a preset's.

use super::proof::{choose, Evaluated, Prove, Resolution, RunLength};
use super::refine::{refine, RefineConfig, RefineReport};
use super::search::Feasible;
use crate::model::error::ModelError;
use crate::model::learn::objective::Candidate;
use crate::model::learn::schema::Query;
use crate::model::learn::surrogate::Ensemble;
use serde::{Deserialize, Serialize};
use sim::scene::spec::HandSpec;
use sim::units::Real;
use std::time::Instant;

/// What the correction by a finer resolution did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CorrectionReport {
    /// The finer resolution.
    pub resolution: Resolution,
    /// The preset's answer run at the finer resolution (`f0`).
    pub first: Evaluated,
    /// `f0 - c0`, the finer run less the preset's at the preset's answer: how far the second
    /// refinement's aim moved from the desired moment; `None` when no second refinement ran.
    pub offset: Option<Real>,
    /// What the second refinement did, aimed at `desired - offset`.
    pub refine: Option<RefineReport>,
    /// The second refinement's runs at the preset, their errors against its aim.
    pub retargeted: Vec<Evaluated>,
    /// The second refinement's answer run at the finer resolution (`f1`), when it differs from
    /// the first's.
    pub second: Option<Evaluated>,
    /// Whether the answer is `second` (else `first`).
    pub second_chosen: bool,
    pub stop_reason: String,
    pub wall_time_s: f64,
}

impl CorrectionReport {
    /// The answer: a run at the finer resolution.
    pub fn answer(&self) -> &Evaluated {
        match (&self.second, self.second_chosen) {
            (Some(s), true) => s,
            _ => &self.first,
        }
    }
    /// Simulations the correction ran: its finer runs and the second refinement's.
    pub fn simulations(&self) -> usize {
        1 + usize::from(self.second.is_some()) + self.retargeted.len()
    }
}

/// What the correction needs from the recommendation that calls it.
pub(crate) struct Correction<'a> {
    pub ens: &'a Ensemble,
    pub template: &'a HandSpec,
    pub feasible: Feasible<'a>,
    pub run_length: RunLength<'a>,
    pub refine: &'a RefineConfig,
    pub resolution: Resolution,
    /// Proves a candidate at the preset for a query (its error against that query's moment).
    pub at_preset: &'a (dyn Fn(&Query, Candidate, Option<super::proof::Stop>) -> Evaluated + Sync),
    /// Proves a candidate at the finer resolution, its error against the desired moment.
    pub at_finer: &'a (dyn Fn(Candidate) -> Evaluated + Sync),
}

/// `e` with its error measured against `desired` instead.
fn against(e: &Evaluated, desired: Real) -> Evaluated {
    Evaluated {
        abs_error: e.simulated.stable_moment().map(|m| (m - desired).abs()),
        ..e.clone()
    }
}

/// Corrects the answer `done[chosen]` of a `search+refine` query `q` by
/// `c.resolution` (see the module's doc).
pub(crate) fn correct(
    c: &Correction,
    q: &Query,
    done: &[Evaluated],
    chosen: usize,
) -> Result<CorrectionReport, ModelError> {
    let t0 = Instant::now();
    let desired = q.desired();
    let tolerance = c.refine.tolerance(desired);
    let answer = &done[chosen];
    let first = (c.at_finer)(answer.candidate.clone());
    let report = |first: Evaluated, reason: &str| CorrectionReport {
        resolution: c.resolution,
        first,
        offset: None,
        refine: None,
        retargeted: Vec::new(),
        second: None,
        second_chosen: false,
        stop_reason: reason.to_string(),
        wall_time_s: t0.elapsed().as_secs_f64(),
    };
    if first.clean_on_target(tolerance) {
        return Ok(report(
            first,
            "the answer is within the tolerance at the finer resolution",
        ));
    }
    let preset_moment = answer.simulated.stable_moment();
    let fine_moment = first.simulated.stable_moment();
    let (Some(coarse), Some(fine)) = (preset_moment, fine_moment) else {
        return Ok(report(
            first,
            "no moment at the preset or at the finer resolution to correct by",
        ));
    };
    let offset = fine - coarse;
    let aim = desired - offset;
    let retarget = q.with_desired(aim);
    let rescored: Vec<Evaluated> = done.iter().map(|e| against(e, aim)).collect();
    let prove = |cand: Candidate, stop: Option<super::proof::Stop>| -> Evaluated {
        (c.at_preset)(&retarget, cand, stop)
    };
    let prove: Prove = &prove;
    let (retargeted, refine_report) = refine(
        c.ens,
        &retarget,
        c.template,
        c.feasible,
        c.run_length,
        &rescored,
        c.refine,
        prove,
    )?;
    let all: Vec<Evaluated> = rescored.iter().chain(&retargeted).cloned().collect();
    let best = &all[choose(&all, c.refine.tolerance(aim))];
    let mut out = CorrectionReport {
        offset: Some(offset),
        refine: Some(refine_report),
        retargeted,
        ..report(first, "")
    };
    if best.candidate.hand == answer.candidate.hand {
        out.stop_reason =
            "the refinement aimed at the corrected moment kept the same answer".into();
    } else {
        let second = (c.at_finer)(best.candidate.clone());
        let pair = [out.first.clone(), second];
        out.second_chosen = choose(&pair, tolerance) == 1;
        let [_, second] = pair;
        out.second = Some(second);
        out.stop_reason = if out.second_chosen {
            "the answer of the refinement aimed at the corrected moment, run at the finer resolution"
        } else {
            "the preset's answer, closer at the finer resolution than the corrected refinement's"
        }
        .into();
    }
    out.wall_time_s = t0.elapsed().as_secs_f64();
    Ok(out)
}
