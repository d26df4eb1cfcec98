//! Candidate search by neural adjoint (Ren, Padilla and Malof 2020): from many starting points
//! of the training ranges (and from the plain MLP's answer), descend the forward surrogate's
//! error to the desired moment by gradients through burn's autodiff, with penalties for
//! leaving the training ranges and for the ensemble's disagreement; then rank and deduplicate.
//!
//! The free variables are those the map answers: the four joint angles (preshape map), or palm
//! x, palm y, approach angle and the base angle `a` that sets the aperture (approach map: the
//! base joints are `a + s` and `-(a - s)` with the query's asymmetry `s`, the distal joints are
//! the query's). Each is searched as `u` in [0, 1] over its training range.

use crate::model::error::ModelError;
use crate::model::learn::free::{outputs_of, Free};
use crate::model::learn::objective::{
    descend_in_unit_cube, objective_for, Candidate, Objective, Source, DISAGREEMENT_WEIGHT,
    RANGE_WEIGHT,
};
use crate::model::learn::schema::{Answer, Query};
use crate::model::learn::surrogate::Ensemble;
use burn::tensor::Device;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use sim::scene::spec::HandSpec;
use sim::units::Real;

/// Batches the starts descend in, side by side (the service's machines have two cores; the
/// candidate search took 0.45 s in one batch, most of it the surrogates' tanh, before the tanh
/// went through `sigmoid`; the whole search, scene checks included, now takes 0.26-0.37 s).
const SEARCH_BATCHES: usize = 2;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SearchConfig {
    /// Random starting points (the seeds given by the caller come on top).
    pub starts: usize,
    pub steps: usize,
    /// Adam step in the unit cube of the free variables.
    pub learning_rate: f64,
    /// Weight of the squared distance outside the training ranges (unit-cube units); the
    /// descent also clamps every variable to its range, so this only shapes the gradient.
    pub range_weight: f64,
    /// Weight of the ensemble's variance (in units of the moment scale squared).
    pub disagreement_weight: f64,
    pub seed: u64,
}

impl Default for SearchConfig {
    fn default() -> Self {
        SearchConfig {
            starts: 96,
            steps: 60,
            learning_rate: 0.03,
            range_weight: RANGE_WEIGHT,
            disagreement_weight: DISAGREEMENT_WEIGHT,
            seed: 7,
        }
    }
}

/// Whether a candidate hand can be simulated (no overlap with the object at the start, inside
/// the tank): the surrogate knows nothing of geometry; the caller's scene check does.
pub type Feasible<'a> = &'a (dyn Fn(&HandSpec) -> bool + Sync);

/// Pulls an infeasible end point back along the straight line towards its feasible start,
/// by bisection, to the last feasible point found (`None` when the start is infeasible too).
fn pull_back(
    free: &Free,
    q: &Query,
    template: &HandSpec,
    feasible: Feasible,
    start: &[f64; 4],
    end: &[f64; 4],
) -> Option<[f64; 4]> {
    let at = |t: f64| -> [f64; 4] { std::array::from_fn(|k| start[k] + t * (end[k] - start[k])) };
    if feasible(&free.hand_at(q, template, end)) {
        return Some(*end);
    }
    if !feasible(&free.hand_at(q, template, start)) {
        return None;
    }
    let (mut ok, mut bad) = (0.0, 1.0);
    for _ in 0..12 {
        let mid = 0.5 * (ok + bad);
        if feasible(&free.hand_at(q, template, &at(mid))) {
            ok = mid;
        } else {
            bad = mid;
        }
    }
    Some(at(ok))
}

/// Searches candidate answers for `q`; `seeds` (e.g. the plain MLP's answer) start the descent
/// too and keep their source name. With `feasible`, random starts are drawn among feasible
/// hands and an end point that is not feasible is pulled back towards its start (then
/// re-scored), so that every candidate returned can be simulated. Returns candidates best
/// first, near-duplicates removed.
pub fn search(
    ens: &Ensemble,
    q: &Query,
    template: &HandSpec,
    seeds: &[(Source, Answer)],
    feasible: Option<Feasible>,
    cfg: &SearchConfig,
) -> Result<Vec<Candidate>, ModelError> {
    let free = Free::of(ens, q)?;
    // Starting points in the unit cube: seeds first, then seeded random points.
    let mut sources: Vec<Source> = Vec::new();
    let mut u0: Vec<[f64; 4]> = Vec::new();
    for (name, a) in seeds {
        sources.push(name.searched());
        u0.push(free.unit_of(q, &a.hand));
    }
    // Each start draws from its own stream of the seeded generator, so the starts are drawn
    // side by side (the scene checks are most of the time) and are the same on any machine.
    let drawn: Vec<[f64; 4]> = (0..cfg.starts)
        .into_par_iter()
        .map(|s| {
            let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
            rng.set_stream(s as u64);
            // Up to 20 draws for a feasible start; the last draw is kept either way.
            let mut u: [f64; 4] = std::array::from_fn(|_| rng.random::<f64>());
            if let Some(ok) = feasible {
                for _ in 0..20 {
                    if ok(&free.hand_at(q, template, &u)) {
                        break;
                    }
                    u = std::array::from_fn(|_| rng.random::<f64>());
                }
            }
            u
        })
        .collect();
    sources.extend(std::iter::repeat_n(Source::Search, drawn.len()));
    u0.extend(drawn);
    let n = u0.len();
    // Each start descends on its own (the objective is a sum over rows), so the starts are cut
    // into batches that descend side by side. Their number is fixed, not the machine's core
    // count: a batch's matrix products round by its size, and an answer must not depend on the
    // machine.
    let batch = n.div_ceil(SEARCH_BATCHES).max(1);
    let u: Vec<f32> = u0
        .par_chunks(batch)
        .map(|starts| descend(ens, q, &free, starts, cfg))
        .collect::<Result<Vec<_>, _>>()?
        .concat();
    let mut ends: Vec<Option<[f64; 4]>> = (0..n)
        .map(|i| Some(std::array::from_fn(|k| u[i * 4 + k] as f64)))
        .collect();
    if let Some(ok) = feasible {
        ends = ends
            .par_iter()
            .zip(&u0)
            .map(|(end, start)| pull_back(&free, q, template, ok, start, &(*end)?))
            .collect();
    }
    let live: Vec<usize> = (0..n).filter(|i| ends[*i].is_some()).collect();
    if live.is_empty() {
        return Ok(Vec::new());
    }
    let points: Vec<[f64; 4]> = live.iter().filter_map(|i| ends[*i]).collect();
    let scored = objective_for(
        ens,
        q,
        &free,
        cfg.disagreement_weight,
        cfg.range_weight,
        &points,
    )?;
    let mut order: Vec<usize> = (0..points.len())
        .filter(|i| scored.0[*i].is_finite())
        .collect();
    order.sort_by(|a, b| scored.0[*a].total_cmp(&scored.0[*b]));
    let mut kept: Vec<usize> = Vec::new();
    for i in order {
        let close = kept
            .iter()
            .any(|j| (0..4).all(|k| (points[i][k] - points[*j][k]).abs() < 0.03));
        if !close {
            kept.push(i);
        }
    }
    Ok(kept
        .into_iter()
        .map(|i| {
            let hand = free.hand_at(q, template, &points[i]);
            Candidate {
                source: sources[live[i]],
                outputs: outputs_of(q, &hand),
                hand,
                predicted: scored.1[i] as Real,
                predicted_std: (scored.2[i].max(0.0) as Real).sqrt(),
                objective: scored.0[i] as Real,
            }
        })
        .collect())
}

/// Adam on the unit-cube points `starts` down the objective, clamped to the training ranges;
/// returns the end points, row-major.
fn descend(
    ens: &Ensemble,
    q: &Query,
    free: &Free,
    starts: &[[f64; 4]],
    cfg: &SearchConfig,
) -> Result<Vec<f32>, ModelError> {
    let n = starts.len();
    let device = Device::flex().autodiff();
    let queries = vec![q.clone(); n];
    let objective = Objective::new(
        ens,
        &queries,
        free,
        cfg.disagreement_weight,
        cfg.range_weight,
        &device,
    )?;
    let u: Vec<f32> = starts
        .iter()
        .flat_map(|r| r.iter().map(|v| *v as f32))
        .collect();
    let u = descend_in_unit_cube(u, [n, 4], cfg.steps, cfg.learning_rate, &device, |ut| {
        let ut = ut.require_grad();
        let grads = objective.score(ut.clone()).objective.sum().backward();
        Some(ut.grad(&grads)?.into_data().iter::<f32>().collect())
    });
    Ok(u)
}
