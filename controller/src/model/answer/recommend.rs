//! Recommendations proven by simulation, in one of four modes:
//!
//! - `mlp`: the plain inverse MLP's answer.
//! - `tandem`: the answer of an inverse net trained through the frozen forward surrogate.
//! - `search`: the MLP's answer (and the tandem's, when one is loaded) and the best
//!   candidates of a neural-adjoint search through the surrogate, `k` in all, simulated with
//!   the real simulator; the one whose simulated moment is closest to the desired one wins.
//! - `search+refine`: `search`, then root finding of the simulated moment from the best
//!   candidates within a time budget (see `refine`); with `Settings::correct`, then corrected
//!   by a finer resolution than the preset (see `correct`).
//!
//! The search modes prove only hands that can run like the training samples: the scene check
//! passes and, by the hand's kinematics, no finger comes within the contact gap before
//! `min_contact_time_s` (an earlier contact is a run unlike every sample, its moment the start's
//! transient). The MLP's answer is proven only if it is such a hand, the search's best such
//! hands fill the `k` places, and the refinement steps only onto such hands.
//!
//! The search modes choose the candidate with the lowest simulated error; among those on
//! target (within the refinement's tolerance), one whose run is like the training samples (the
//! fingers touch the object, not before `min_contact_time_s`) comes first, and the reason says
//! when the chosen run is not.
//!
//! Every moment reported as simulated comes from the simulator; surrogate values are labelled
//! `predicted`.

use super::correct::{correct, Correction, CorrectionReport};
use super::proof::{choose, prove_ranked, Evaluated, Resolution, RunLength, Simulate, Stop};
use super::refine::{refine, RefineConfig, RefineReport};
use super::search::{search, SearchConfig};
use crate::model::error::ModelError;
use crate::model::learn::checkpoint::Checkpoint;
use crate::model::learn::free::forward_row;
use crate::model::learn::objective::{Candidate, Source};
use crate::model::learn::schema::{Answer, Query};
use crate::model::learn::surrogate::Ensemble;
use crate::model::learn::tandem::Tandem;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use sim::scene::spec::HandSpec;
use sim::scene::Preset;
use sim::units::Real;
use std::time::Instant;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
pub enum Mode {
    #[serde(rename = "mlp")]
    Mlp,
    #[serde(rename = "tandem")]
    Tandem,
    #[serde(rename = "search")]
    Search,
    #[serde(rename = "search+refine")]
    SearchRefine,
}

impl Mode {
    pub const ALL: [Mode; 4] = [Mode::Mlp, Mode::Tandem, Mode::Search, Mode::SearchRefine];
    pub fn parse(s: &str) -> Option<Mode> {
        Mode::ALL.into_iter().find(|m| m.name() == s)
    }
    pub fn name(self) -> &'static str {
        match self {
            Mode::Mlp => "mlp",
            Mode::Tandem => "tandem",
            Mode::Search => "search",
            Mode::SearchRefine => "search+refine",
        }
    }
    /// Whether the mode needs the forward surrogate (and, for `tandem`, a tandem net).
    pub fn needs_surrogate(self) -> bool {
        self != Mode::Mlp
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Recommendation {
    pub mode: Mode,
    /// Index of the chosen candidate.
    pub chosen: usize,
    pub reason: String,
    pub candidates: Vec<Evaluated>,
    pub simulator_calls: usize,
    pub search_time_s: f64,
    pub simulation_time_s: f64,
    /// What the simulator-in-the-loop refinement did (`search+refine` only).
    pub refine: Option<RefineReport>,
    /// What the correction by a finer resolution did (`search+refine` with
    /// `Settings::correct`); its answer is then the recommendation's.
    #[serde(default)]
    pub correction: Option<CorrectionReport>,
}

impl Recommendation {
    /// The answer and its proof: the chosen candidate, or the correction's run at the finer
    /// resolution when there was a correction.
    pub fn best(&self) -> &Evaluated {
        match &self.correction {
            Some(c) => c.answer(),
            None => &self.candidates[self.chosen],
        }
    }
}

/// The networks a recommendation may use: the inverse MLP always, the surrogate for every mode
/// but `mlp`, the tandem for `tandem` (and as a further seed of `search`).
#[derive(Clone, Copy)]
pub struct Models<'a> {
    pub inverse: &'a Checkpoint,
    pub surrogate: Option<&'a Ensemble>,
    pub tandem: Option<&'a Tandem>,
}

/// How a query is answered.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    pub mode: Mode,
    /// Candidates simulated at most in `search` (the MLP's answer among them).
    pub k: usize,
    pub preset: Preset,
    pub search: SearchConfig,
    pub refine: RefineConfig,
    /// In `search+refine`, correct the answer by this finer resolution (two runs there at
    /// most; see `correct`), and prove it there.
    pub correct: Option<Resolution>,
}

impl Settings {
    pub fn new(mode: Mode, k: usize, preset: Preset) -> Settings {
        Settings {
            mode,
            k,
            preset,
            search: SearchConfig::default(),
            refine: RefineConfig::default(),
            correct: None,
        }
    }
}

/// How many of the search's best provable candidates compete on the length of their runs.
const SHORTLIST: usize = 8;

/// A shortlisted candidate is proven before the search's best when its run is at most this
/// share of the best's.
const SHORTER_RUN: Real = 0.7;

/// The search's best candidates `best` (by objective) in the order to prove them. Of those the
/// surrogate predicts on target (miss within `max(tolerance, its ensemble's std)`), the ones
/// whose runs are at most [`SHORTER_RUN`] of the best such candidate's come first, shortest
/// first; the others follow in the search's order. The inverse is many-to-one: the search's
/// best ends differ in their predicted miss by less than the surrogate's own error (its
/// held-out RMSE is ten times the miss that separates them), but their runs by up to a factor
/// of 7 (0.14 to 1 s of simulated time on approach queries), and a proof's wall time follows
/// its run. Only a clear saving outranks the objective: on the preshape map, where runs differ
/// less, taking the shortest run whatever the saving cost rounds (2.05 -> 2.27 a query).
fn shortest_first(
    best: Vec<Candidate>,
    desired: Real,
    tolerance: Real,
    run_length: RunLength,
) -> Vec<Candidate> {
    let predicted_on_target =
        |c: &Candidate| (c.predicted - desired).abs() <= tolerance.max(c.predicted_std);
    let lengths: Vec<Real> = best
        .par_iter()
        .map(|c| {
            if predicted_on_target(c) {
                run_length(c)
            } else {
                Real::INFINITY
            }
        })
        .collect();
    let Some(reference) = lengths.iter().copied().find(|l| l.is_finite()) else {
        return best;
    };
    let (mut shorter, rest): (Vec<(Real, Candidate)>, Vec<(Real, Candidate)>) = lengths
        .into_iter()
        .zip(best)
        .partition(|(l, _)| *l <= SHORTER_RUN * reference);
    // A stable sort: equal runs keep the search's order.
    shorter.sort_by(|a, b| a.0.total_cmp(&b.0));
    shorter.into_iter().chain(rest).map(|(_, c)| c).collect()
}

pub(super) fn answer_of(c: &Candidate) -> Answer {
    Answer {
        outputs: c.outputs.clone(),
        hand: c.hand.clone(),
    }
}

/// Proves `c` for `q` at `preset`, or at `finer` when given.
fn prove(
    inverse: &Checkpoint,
    q: &Query,
    preset: Preset,
    finer: Option<Resolution>,
    simulate: Simulate,
    stop: Option<Stop>,
    c: Candidate,
) -> Evaluated {
    let spec = inverse.scene_for(q, &answer_of(&c), preset);
    let spec = match finer {
        Some(r) => r.apply(spec),
        None => spec,
    };
    let simulated = simulate(spec, stop);
    let abs_error = simulated.stable_moment().map(|m| (m - q.desired()).abs());
    Evaluated {
        candidate: c,
        simulated,
        abs_error,
    }
}

/// Answers `q` as `settings` say and proves the candidates by `simulate`.
pub fn recommend(
    models: Models,
    q: &Query,
    settings: &Settings,
    simulate: Simulate,
) -> Result<Recommendation, ModelError> {
    let t0 = Instant::now();
    let inverse = models.inverse;
    let mode = settings.mode;
    settings.refine.check()?;
    let mlp = inverse.predict(q)?;
    let mut candidates = vec![Candidate {
        source: Source::Mlp,
        hand: mlp.answer.hand.clone(),
        outputs: mlp.answer.outputs.clone(),
        predicted: Real::NAN,
        predicted_std: Real::NAN,
        objective: Real::NAN,
    }];
    // The scene a hand would be proven in, if the scene check passes.
    let checked = |h: &HandSpec| -> Option<sim::Scene> {
        let a = Answer {
            outputs: Default::default(),
            hand: h.clone(),
        };
        sim::Scene::check(&inverse.scene_for(q, &a, settings.preset)).ok()
    };
    let feasible = |h: &HandSpec| -> bool { checked(h).is_some() };
    let provable = |h: &HandSpec| -> bool {
        checked(h).is_some_and(|scene| {
            scene.hand.as_ref().is_none_or(|hand| {
                let outline = hand.outline(scene.spacing);
                let early = inverse.meta.min_contact_time_s;
                sim::contact::first_touch(&scene, &outline, early).is_none()
            })
        })
    };
    // The kinematic end of a candidate's run: it orders the search modes' shortlist
    // (`shortest_first`) and ranks the proofs of `search+refine`'s rounds (`prove_ranked`).
    let run_length = |c: &Candidate| -> Real {
        checked(&c.hand).map_or(Real::INFINITY, |scene| {
            let outline = scene
                .hand
                .as_ref()
                .map(|h| h.outline(scene.spacing))
                .unwrap_or_default();
            sim::contact::predicted_end_time(&scene, &outline)
        })
    };
    let early: Option<RunLength> = (mode == Mode::SearchRefine).then_some(&run_length);
    let mut reason = String::from("the plain MLP's answer");
    if mode.needs_surrogate() {
        let ens = models.surrogate.ok_or_else(|| {
            ModelError::invalid(
                "mode",
                format!("{} needs a forward surrogate; none is loaded", mode.name()),
            )
        })?;
        // The surrogate's view of the MLP's answer, for the report.
        if let Some(p) = ens.predict(&[forward_row(q, &candidates[0].hand)]).first() {
            candidates[0].predicted = p.0;
            candidates[0].predicted_std = p.1;
        }
        let tandem = match (mode, models.tandem) {
            (Mode::Tandem, None) => {
                return Err(ModelError::invalid(
                    "mode",
                    "tandem needs a tandem inverse; none is loaded for this map",
                ))
            }
            (_, Some(t)) if t.trained_through(ens) => Some(t.answer(ens, q, &inverse.meta.hand)?),
            (Mode::Tandem, Some(_)) => {
                return Err(ModelError::mismatch(
                    "tandem",
                    "the loaded tandem was trained through another surrogate than the loaded one",
                ))
            }
            _ => None,
        };
        if mode == Mode::Tandem {
            let t = tandem.ok_or_else(|| ModelError::invalid("mode", "no tandem answer"))?;
            if feasible(&t.hand) {
                candidates = vec![t];
                reason = "the tandem inverse's answer".into();
            } else {
                reason = "the tandem's answer overlaps the object or leaves the tank; the plain MLP's answer instead".into();
            }
        } else {
            let mut seeds = vec![(Source::Mlp, mlp.answer.clone())];
            if let Some(t) = &tandem {
                seeds.push((Source::Tandem, answer_of(t)));
            }
            let found = search(
                ens,
                q,
                &inverse.meta.hand,
                &seeds,
                Some(&feasible),
                &settings.search,
            )?;
            let k = settings.k.max(1);
            let fallback = candidates.clone();
            candidates.retain(|c| provable(&c.hand));
            let room = k.saturating_sub(candidates.len());
            // The best provable ones, checked a shortlist at a time side by side.
            let wanted = SHORTLIST.max(room);
            let mut best: Vec<Candidate> = Vec::new();
            for chunk in found.chunks(wanted) {
                let passed: Vec<bool> = chunk.par_iter().map(|c| provable(&c.hand)).collect();
                best.extend(
                    chunk
                        .iter()
                        .zip(passed)
                        .filter(|(_, ok)| *ok)
                        .map(|(c, _)| c.clone()),
                );
                if best.len() >= wanted {
                    break;
                }
            }
            best.truncate(wanted);
            let tolerance = settings.refine.tolerance(q.desired());
            candidates.extend(
                shortest_first(best, q.desired(), tolerance, &run_length)
                    .into_iter()
                    .take(room),
            );
            candidates.truncate(k);
            if candidates.is_empty() {
                // No hand to prove like the samples: the MLP's answer, whose proof says why.
                candidates = fallback;
            }
        }
    }
    let search_time_s = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let tolerance = settings.refine.tolerance(q.desired());
    // In `search+refine` the best-ranked clean proof on target ends the round (the answer is
    // within the tolerance the refinement would stop at): lower-ranked runs are stopped and
    // left out. `search` proves all `k`.
    let proof = |c: Candidate, stop: Option<Stop>| {
        prove(inverse, q, settings.preset, None, simulate, stop, c)
    };
    let (mut evaluated, abandoned) = prove_ranked(candidates, early, tolerance, &proof);
    let searched = evaluated.len();
    let mut refine_report = None;
    if mode == Mode::SearchRefine {
        let ens = models
            .surrogate
            .ok_or_else(|| ModelError::invalid("mode", "no surrogate"))?;
        let (more, report) = refine(
            ens,
            q,
            &inverse.meta.hand,
            &provable,
            &run_length,
            &evaluated,
            &settings.refine,
            &proof,
        )?;
        evaluated.extend(more);
        refine_report = Some(report);
    }
    let chosen = choose(&evaluated, tolerance);
    let mut correction = None;
    if let (Mode::SearchRefine, Some(resolution)) = (mode, settings.correct) {
        let ens = models
            .surrogate
            .ok_or_else(|| ModelError::invalid("mode", "no surrogate"))?;
        let at_preset = |query: &Query, c: Candidate, stop: Option<Stop>| {
            prove(inverse, query, settings.preset, None, simulate, stop, c)
        };
        let at_finer = |c: Candidate| {
            prove(
                inverse,
                q,
                settings.preset,
                Some(resolution),
                simulate,
                None,
                c,
            )
        };
        let how = Correction {
            ens,
            template: &inverse.meta.hand,
            feasible: &provable,
            run_length: &run_length,
            refine: &settings.refine,
            resolution,
            at_preset: &at_preset,
            at_finer: &at_finer,
        };
        correction = Some(correct(&how, q, &evaluated, chosen)?);
    }
    match mode {
        Mode::Mlp | Mode::Tandem => {}
        Mode::Search | Mode::SearchRefine => {
            reason = format!(
                "the lowest simulated error of {} candidates ({searched} from the MLP, tandem and surrogate search{})",
                evaluated.len(),
                match &refine_report {
                    Some(r) => format!(
                        ", {} from refinement with the simulator, which stopped because {}",
                        r.simulations, r.stop_reason
                    ),
                    None => String::new(),
                }
            );
            if let Some(c) = &correction {
                reason.push_str(&format!(
                    "; corrected at {} m and CFL {}: {} ({} simulations)",
                    c.resolution.spacing,
                    c.resolution.cfl,
                    c.stop_reason,
                    c.simulations()
                ));
            }
            if abandoned > 0 {
                reason.push_str(&format!(
                    "; {abandoned} lower-ranked candidate(s) of the first round left out once a better-ranked one (shorter run) was proven on target"
                ));
            }
            if let Some(note) = evaluated
                .get(chosen)
                .and_then(|e| e.simulated.note.as_ref())
            {
                reason.push_str(&format!(
                    "; its run is not like the training samples: {note}"
                ));
            }
        }
    }
    Ok(Recommendation {
        mode,
        chosen,
        reason,
        simulator_calls: evaluated.len() + correction.as_ref().map_or(0, |c| c.simulations()),
        candidates: evaluated,
        search_time_s,
        simulation_time_s: t1.elapsed().as_secs_f64(),
        refine: refine_report,
        correction,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_candidate_predicted_on_target_with_a_much_shorter_run_is_proven_first() {
        // (predicted, std, run length); the objective is the index, the search's order.
        let found = [
            (0.1300, 0.010, 0.1),
            (0.1010, 0.001, 1.0),
            (0.0990, 0.001, 0.3),
            (0.1040, 0.005, 0.2),
            (0.1000, 0.001, 0.8),
            (0.1000, 0.001, 0.3),
        ];
        let best: Vec<Candidate> = found
            .iter()
            .enumerate()
            .map(|(i, (predicted, std, _))| Candidate {
                source: Source::Search,
                hand: HandSpec::default(),
                outputs: Default::default(),
                predicted: *predicted,
                predicted_std: *std,
                objective: i as Real,
            })
            .collect();
        let length = |c: &Candidate| found[c.objective as usize].2;
        let order = |best: Vec<Candidate>| -> Vec<usize> {
            shortest_first(best, 0.1, 0.002, &length)
                .iter()
                .map(|c| c.objective as usize)
                .collect()
        };
        // 0 misses by 0.03, beyond its std, so its short run does not count; 3 misses by 0.004,
        // within its std of 0.005. Against the first on target (1, a run of 1.0), 3, 2 and 5
        // save more than 30% (2 and 5 in the search's order); 4 (0.8) does not.
        assert_eq!(order(best.clone()), vec![3, 2, 5, 0, 1, 4]);
        // Without a clear saving the search's order stands.
        assert_eq!(order(vec![best[1].clone(), best[4].clone()]), vec![1, 4]);
        assert_eq!(order(best[..2].to_vec()), vec![0, 1]);
    }
}
