//! Recommendations proven by simulation, in one of several modes: the plain MLP's answer
//! (`mlp`), or candidate search (`search`): the MLP's answer and the best `k - 1` candidates of
//! a neural-adjoint search through the forward surrogate are all simulated with the real
//! simulator, and the one whose simulated moment is closest to the desired one is chosen. Every
//! moment reported as simulated comes from the simulator; surrogate values are labelled
//! `predicted`.

use super::checkpoint::Checkpoint;
use super::error::ModelError;
use super::schema::Query;
use super::search::{search, Candidate, SearchConfig};
use super::surrogate::Ensemble;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use sim::scene::{Preset, SceneSpec};
use sim::units::Real;
use std::time::Instant;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    Mlp,
    Search,
}

impl Mode {
    pub fn parse(s: &str) -> Option<Mode> {
        match s {
            "mlp" => Some(Mode::Mlp),
            "search" => Some(Mode::Search),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Mode::Mlp => "mlp",
            Mode::Search => "search",
        }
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
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluated {
    pub candidate: Candidate,
    pub simulated: Simulated,
    pub abs_error: Option<Real>,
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
}

impl Recommendation {
    pub fn best(&self) -> &Evaluated {
        &self.candidates[self.chosen]
    }
}

/// Simulates a scene the way the samples were simulated and returns the target quantity.
pub type Simulate<'a> = &'a (dyn Fn(SceneSpec) -> Simulated + Sync);

/// Answers `q` in `mode` and proves the candidates by `simulate`; `k` candidates at most are
/// simulated in search mode (the MLP's answer among them).
pub fn recommend(
    inverse: &Checkpoint,
    surrogate: Option<&Ensemble>,
    q: &Query,
    mode: Mode,
    k: usize,
    preset: Preset,
    search_config: &SearchConfig,
    simulate: Simulate,
) -> Result<Recommendation, ModelError> {
    let t0 = Instant::now();
    let mlp = inverse.predict(q)?;
    let first = Candidate {
        source: "mlp".into(),
        hand: mlp.answer.hand.clone(),
        outputs: mlp.answer.outputs.clone(),
        predicted: Real::NAN,
        predicted_std: Real::NAN,
        objective: Real::NAN,
    };
    let mut candidates = vec![first];
    if mode == Mode::Search {
        let ens = surrogate.ok_or_else(|| {
            ModelError::invalid("mode", "search needs a forward surrogate; none is loaded")
        })?;
        let found = search(
            ens,
            q,
            &inverse.meta.hand,
            &[("mlp".into(), mlp.answer.clone())],
            search_config,
        )?;
        // The surrogate's view of the MLP's answer, for the report.
        if let Some(p) = ens
            .predict(&[super::search::forward_row(q, &candidates[0].hand)])
            .first()
        {
            candidates[0].predicted = p.0;
            candidates[0].predicted_std = p.1;
        }
        // Only candidates the simulator accepts (no hand overlapping the object at the start):
        // the surrogate knows nothing of geometry, the scene check does, at no cost.
        let valid = found.into_iter().filter(|c| {
            let answer = super::schema::Answer {
                outputs: c.outputs.clone(),
                hand: c.hand.clone(),
            };
            sim::Scene::check(&inverse.scene_for(q, &answer, preset)).is_ok()
        });
        candidates.extend(valid.take(k.saturating_sub(1)));
    }
    let search_time_s = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let desired = q.desired();
    let evaluated: Vec<Evaluated> = candidates
        .into_par_iter()
        .map(|c| {
            let answer = super::schema::Answer {
                outputs: c.outputs.clone(),
                hand: c.hand.clone(),
            };
            let simulated = simulate(inverse.scene_for(q, &answer, preset));
            let abs_error = simulated.moment_z.map(|m| (m - desired).abs());
            Evaluated {
                candidate: c,
                simulated,
                abs_error,
            }
        })
        .collect();
    let chosen = evaluated
        .iter()
        .enumerate()
        .filter_map(|(i, e)| Some((i, e.abs_error?)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(0, |(i, _)| i);
    let reason = match mode {
        Mode::Mlp => "the plain MLP's answer".to_string(),
        Mode::Search => format!(
            "the lowest simulated error of {} candidates (the MLP's answer and {} from the surrogate search)",
            evaluated.len(),
            evaluated.len() - 1
        ),
    };
    Ok(Recommendation {
        mode,
        chosen,
        reason,
        simulator_calls: evaluated.len(),
        candidates: evaluated,
        search_time_s,
        simulation_time_s: t1.elapsed().as_secs_f64(),
    })
}

/// The simulator as the datasets use it: the target quantity of a clean run, or why not.
pub fn simulate_like_samples(
    target: super::schema::Target,
    min_contact_time_s: Real,
) -> impl Fn(SceneSpec) -> Simulated + Sync {
    move |spec| {
        let t0 = Instant::now();
        let s = crate::dataset::simulate_spec(0, spec, min_contact_time_s);
        Simulated {
            moment_z: s.result.as_ref().map(|r| target.of(r)),
            end_window_moment_z: s.result.as_ref().map(|r| r.moment_z),
            end_reason: s
                .result
                .as_ref()
                .map(|r| format!("{:?}", r.end_reason).to_lowercase()),
            contact_time_s: s.result.as_ref().and_then(|r| r.contact_time_s),
            note: s.reason,
            wall_time_s: t0.elapsed().as_secs_f64(),
            stopped: false,
        }
    }
}
