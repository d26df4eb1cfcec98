//! `preshape evaluate`: the thesis's test (tables 5.1 and 5.3) made a report. For held-out
//! targets the model answers, the answer is simulated by the real simulator exactly as the
//! samples were, and the desired moment is compared with the moment it actually produces.
//! Parameter error is reported as a diagnostic only: the inverse is many-to-one, so a right
//! moment from other joint angles is a right answer.

use super::proof::{simulate_like_samples, MOMENT_FLOOR};
use super::recommend::{answer_of, recommend, Mode, Models, Recommendation, Settings};
use super::refine::RefineConfig;
use crate::dataset::{read_dataset, Sample};
use crate::model::error::ModelError;
use crate::model::learn::checkpoint::Checkpoint;
use crate::model::learn::schema::{Encoding, Query};
use crate::model::learn::surrogate::Ensemble;
use crate::model::learn::tandem::Tandem;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};
use sim::scene::Preset;
use sim::units::Real;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

pub struct EvalOptions {
    pub model: PathBuf,
    pub data: PathBuf,
    pub out: Option<PathBuf>,
    /// Evaluate only the first N held-out targets.
    pub limit: Option<usize>,
    /// Evaluate only the held-out targets with these sample indices (after `limit`), e.g. to
    /// time one target at a time or look into one answer.
    pub only: Vec<usize>,
    /// Re-simulate at this preset instead of the dataset's.
    pub preset: Option<Preset>,
    /// The modes to compare on the same targets (default: the plain MLP alone).
    pub modes: Vec<Mode>,
    /// The forward surrogate ensemble that every mode but `mlp` needs.
    pub surrogate: Option<PathBuf>,
    /// The tandem inverse that `tandem` needs (and `search` seeds from when given).
    pub tandem: Option<PathBuf>,
    /// Candidates simulated per query in `search` mode.
    pub k: usize,
    /// Budget and limits of `search+refine`.
    pub refine: RefineConfig,
    /// A finer resolution to measure the chosen answers against, besides their proof.
    pub truth: Option<Truth>,
    /// A finer resolution to correct `search+refine`'s answers by and prove them at (see
    /// `correct`).
    pub correct: Option<super::proof::Resolution>,
}

/// The resolution of the finer truth an evaluation measures the answers against: each chosen
/// answer is simulated once more there, and its moment there is compared with the desired one.
/// A proof measures an answer at the resolution it was found at; the truth says how far that
/// resolution's own error carries the answer from what a converged simulation would give.
pub type Truth = super::proof::Resolution;

/// The answers against the finer truth.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TruthSummary {
    pub spacing: Real,
    pub cfl: Real,
    /// Answers simulated at the truth's resolution.
    pub simulated: usize,
    /// `|truth - desired| / |desired|` over the targets above the moment floor.
    pub median_rel_error: Real,
    pub p95_rel_error: Real,
    pub within_5pct: Real,
    pub within_10pct: Real,
    pub direction_agreement: Real,
    /// How far the proofs are from the truth, `|proof - truth| / |truth|` (median, p95): the
    /// proof's resolution error on these answers.
    pub median_proof_error: Real,
    pub p95_proof_error: Real,
    /// Mean wall time of a truth run (s).
    pub sim_wall_time_s: f64,
}

/// One held-out target, as in the thesis's tables 5.1 and 5.3.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EvalRow {
    pub index: usize,
    pub desired: Real,
    /// The re-simulated moment; `None` when the answer could not be simulated.
    pub actual: Option<Real>,
    pub abs_error: Option<Real>,
    pub rel_error: Option<Real>,
    pub direction_agrees: Option<bool>,
    pub contact_time_s: Option<Real>,
    /// Why the answer's simulation is not a clean approach to contact, when it is not.
    pub note: Option<String>,
    pub extrapolation: bool,
    /// The dataset's parameters for this target and the model's.
    pub params_dataset: BTreeMap<String, Real>,
    pub params_model: BTreeMap<String, Real>,
    /// Simulator wall time of the chosen answer.
    pub sim_wall_time_s: f64,
    /// Where the chosen answer came from (`mlp`, `search`, ...), simulations run for this
    /// query, and its whole time (search and simulations).
    pub source: String,
    pub simulator_calls: usize,
    pub time_s: f64,
    /// The part of `time_s` before the first simulation: the inverse nets and the surrogate
    /// search.
    #[serde(default)]
    pub search_time_s: f64,
    /// Rounds of simulation one after another (the latency's unit): the candidates' proofs,
    /// side by side, then the refinement's rounds.
    #[serde(default)]
    pub rounds: usize,
    /// The simulated moment of every candidate tried, in order (search modes).
    #[serde(default)]
    pub tried: Vec<Option<Real>>,
    /// The simulator wall time of each candidate tried, in the same order.
    #[serde(default)]
    pub tried_wall_s: Vec<f64>,
    /// What the refinement did (`search+refine`).
    #[serde(default)]
    pub refine: Option<super::refine::RefineReport>,
    /// What the correction by a finer resolution did (`--correct-spacing`); `actual` is then
    /// its answer's run at that resolution.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub correction: Option<super::correct::CorrectionReport>,
    /// The chosen answer simulated at the evaluation's finer truth (`--truth-spacing`), when
    /// asked for and simulated.
    #[serde(default)]
    pub truth_actual: Option<Real>,
    #[serde(default)]
    pub truth_rel_error: Option<Real>,
    #[serde(default)]
    pub truth_direction_agrees: Option<bool>,
    #[serde(default)]
    pub truth_wall_time_s: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EvalSummary {
    pub mode: Mode,
    pub model: String,
    pub dataset: String,
    pub target: String,
    pub preset: Preset,
    /// Held-out targets evaluated, and those whose answer could not be simulated at all.
    pub queries: usize,
    pub failed: usize,
    /// Answers simulated without reaching contact, or reaching it before the samples' minimum.
    pub not_clean: usize,
    pub median_abs_error: Real,
    pub p95_abs_error: Real,
    /// Relative errors, shares and direction are over the targets with `|desired|` of at
    /// least `moment_floor`: below it the sign and the ratio are numerical noise. (A circle
    /// takes no pressure moment; under the surface integral, until 0.3.2, its samples' moments
    /// were ~1e-16 N m/m, but the grid's forcing since 0.3.3 gives most circles 1e-3 to 1e-2
    /// from the band's tangential pull, so they count as targets above the floor.)
    pub moment_floor: Real,
    /// Targets below the floor, and the median absolute error of their answers.
    pub zero_targets: usize,
    pub zero_targets_median_abs_error: Real,
    pub median_rel_error: Real,
    pub p95_rel_error: Real,
    /// Shares of the targets above the floor (failures count as misses).
    pub within_5pct: Real,
    pub within_10pct: Real,
    pub direction_agreement: Real,
    /// Standard deviation of the desired moments: the scale the absolute errors compare with.
    pub desired_std: Real,
    /// Mean time of one single-query inference (microseconds).
    pub query_time_us: f64,
    /// Mean simulator wall time per answer (s), and the whole evaluation's wall time.
    pub sim_wall_time_s: f64,
    pub wall_time_s: f64,
    /// Mean simulations and mean time (search and simulations) per query.
    pub simulator_calls_per_query: f64,
    pub time_per_query_s: f64,
    /// Median time per query (s), and the mean rounds of simulation one after another.
    #[serde(default)]
    pub median_time_s: f64,
    #[serde(default)]
    pub rounds_per_query: f64,
    /// Root mean square parameter error per output (diagnostic).
    pub parameter_rmse: BTreeMap<String, Real>,
    /// The machine's speed while the mode ran: the wall time (s) of one fixed simulation, the
    /// contract's example scene with the dataset's method at the evaluation's preset, run
    /// before the mode's queries and after them. Times from different runs compare only
    /// through it: a shared machine's speed moves (here by up to 60% within a day).
    #[serde(default)]
    pub reference_sim_s: [f64; 2],
    /// The answers against a finer truth than their proof, when asked for.
    #[serde(default)]
    pub truth: Option<TruthSummary>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    pub summary: EvalSummary,
    pub rows: Vec<EvalRow>,
}

/// Several modes on the same held-out targets.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Comparison {
    pub modes: Vec<Evaluation>,
}

/// The held-out samples: the model's own test split when `data` is its training dataset,
/// otherwise every usable sample of `data`.
fn held_out(ck: &Checkpoint, data: &Path) -> Result<Vec<Sample>, ModelError> {
    let (manifest, samples) = read_dataset(data)?;
    if manifest.map != ck.meta.schema.map {
        return Err(ModelError::mismatch(
            "data",
            format!(
                "{} is a {} dataset; the model answers the {} map",
                data.display(),
                manifest.map.name(),
                ck.meta.schema.map.name()
            ),
        ));
    }
    if manifest.samples_sha256 == ck.meta.dataset.samples_sha256 {
        let test: std::collections::BTreeSet<usize> = ck.meta.split.test.iter().copied().collect();
        Ok(samples
            .into_iter()
            .filter(|s| test.contains(&s.index))
            .collect())
    } else {
        Ok(samples.into_iter().filter(|s| s.usable).collect())
    }
}

fn quantile(sorted: &[Real], q: Real) -> Real {
    if sorted.is_empty() {
        return Real::NAN;
    }
    let pos = q * (sorted.len() - 1) as Real;
    let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo as Real)
}

/// Evaluates a checkpoint against held-out targets in each of `opts.modes` (the plain MLP when
/// none is given), all on the same targets; `progress(done, total)` after each answer. The
/// first mode's evaluation goes to `evaluation.json`, all of them to `comparison.json` and
/// `comparison.png` when there are several.
pub fn evaluate(
    opts: &EvalOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Comparison, ModelError> {
    let ck = Checkpoint::load(&opts.model)?;
    let surrogate = opts.surrogate.as_deref().map(Ensemble::load).transpose()?;
    let modes = if opts.modes.is_empty() {
        vec![Mode::Mlp]
    } else {
        opts.modes.clone()
    };
    let tandem = opts.tandem.as_deref().map(Tandem::load).transpose()?;
    if modes.iter().any(|m| m.needs_surrogate()) && surrogate.is_none() {
        return Err(ModelError::invalid(
            "surrogate",
            "every mode but mlp needs --surrogate DIR",
        ));
    }
    if modes.contains(&Mode::Tandem) && tandem.is_none() {
        return Err(ModelError::invalid(
            "tandem",
            "tandem mode needs --tandem DIR",
        ));
    }
    let mut samples = held_out(&ck, &opts.data)?;
    if let Some(n) = opts.limit {
        samples.truncate(n);
    }
    if !opts.only.is_empty() {
        samples.retain(|s| opts.only.contains(&s.index));
        if let Some(i) = opts
            .only
            .iter()
            .find(|i| !samples.iter().any(|s| s.index == **i))
        {
            return Err(ModelError::invalid(
                "only",
                format!("sample {i} is not among the held-out targets evaluated (the rows' index, within --limit)"),
            ));
        }
    }
    let schema = &ck.meta.schema;
    let queries: Vec<(Sample, Query)> = samples
        .into_iter()
        .filter_map(|s| {
            let q = schema.query_of(&s)?;
            Some((s, q))
        })
        .collect();
    if queries.is_empty() {
        return Err(ModelError::invalid(
            "data",
            "no held-out target to evaluate",
        ));
    }
    // Single-query latency of the plain MLP, as the service sees it.
    let t0 = Instant::now();
    for (_, q) in &queries {
        std::hint::black_box(ck.predict(q)).ok();
    }
    let query_time_us = t0.elapsed().as_secs_f64() * 1e6 / queries.len() as f64;
    let preset = opts.preset.unwrap_or(ck.meta.dataset.preset);
    let simulate = simulate_like_samples(schema.target, ck.meta.min_contact_time_s);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let total = queries.len() * modes.len();
    let models = Models {
        inverse: &ck,
        surrogate: surrogate.as_ref(),
        tandem: tandem.as_ref(),
    };
    let mut evaluations = Vec::new();
    let reference = || reference_sim_s(ck.meta.dataset.method, preset);
    // One reference run between two modes serves as the first's "after" and the next's "before".
    let mut before = reference()?;
    for mode in &modes {
        let started = Instant::now();
        // One query at a time, so that each query's time is the latency a user sees (every
        // simulation runs on all cores by itself).
        let rows: Vec<EvalRow> = queries
            .iter()
            .map(|(sample, q)| {
                let settings = Settings {
                    refine: opts.refine.clone(),
                    correct: opts.correct,
                    ..Settings::new(*mode, opts.k.max(1), preset)
                };
                let r = recommend(models, q, &settings, &simulate);
                let truth = match (&r, opts.truth) {
                    (Ok(r), Some(t)) => {
                        let spec = ck.scene_for(q, &answer_of(&r.best().candidate), preset);
                        Some(simulate(t.apply(spec), None))
                    }
                    _ => None,
                };
                let mut row = eval_row(&ck, sample, q, r);
                if let Some(t) = truth {
                    add_truth(&mut row, &t);
                }
                progress(
                    done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1,
                    total,
                );
                row
            })
            .collect();
        let mut summary = summarise(&ck, opts, *mode, preset, &rows, query_time_us, started);
        summary.truth = opts.truth.map(|t| summarise_truth(t, &rows));
        let after = reference()?;
        summary.reference_sim_s = [before, after];
        before = after;
        evaluations.push(Evaluation { summary, rows });
    }
    let comparison = Comparison { modes: evaluations };
    if let Some(out) = &opts.out {
        std::fs::create_dir_all(out).map_err(|e| ModelError::io(out, e))?;
        write_json(&out.join("evaluation.json"), &comparison.modes[0])?;
        let png = out.join("desired_vs_actual.png");
        draw(&png, &comparison.modes[0])
            .map_err(|e| ModelError::invalid("desired_vs_actual.png", e.to_string()))?;
        if comparison.modes.len() > 1 {
            write_json(&out.join("comparison.json"), &comparison)?;
            let png = out.join("comparison.png");
            draw_comparison(&png, &comparison)
                .map_err(|e| ModelError::invalid("comparison.png", e.to_string()))?;
        }
    }
    Ok(comparison)
}

/// Wall time (s) of the example scene simulated with `method` at `preset`: the evaluation's
/// measure of the machine's speed.
fn reference_sim_s(method: sim::scene::Method, preset: Preset) -> Result<f64, ModelError> {
    let mut spec = sim::scene::parse_spec(sim::scene::EXAMPLE_SCENE_JSON)
        .map_err(|e| ModelError::invalid("reference scene", e.to_string()))?;
    spec.preset = Some(preset);
    spec.numerics.method = method;
    let t0 = Instant::now();
    sim::run_spec(&spec, None)
        .map_err(|e| ModelError::invalid("reference scene", e.to_string()))?;
    Ok(t0.elapsed().as_secs_f64())
}

fn write_json<T: Serialize>(path: &Path, v: &T) -> Result<(), ModelError> {
    let json = serde_json::to_vec_pretty(v)
        .map_err(|e| ModelError::invalid("evaluation", e.to_string()))?;
    std::fs::write(path, json).map_err(|e| ModelError::io(path, e))
}

fn eval_row(
    ck: &Checkpoint,
    sample: &Sample,
    q: &Query,
    recommendation: Result<Recommendation, ModelError>,
) -> EvalRow {
    let schema = &ck.meta.schema;
    let desired = q.desired();
    let params_dataset: BTreeMap<String, Real> = schema
        .outputs
        .iter()
        .filter_map(|c| Some((c.name.clone(), *sample.features.get(&c.name)?)))
        .collect();
    let mut row = EvalRow {
        index: sample.index,
        desired,
        actual: None,
        abs_error: None,
        rel_error: None,
        direction_agrees: None,
        contact_time_s: None,
        note: None,
        extrapolation: false,
        params_dataset,
        params_model: BTreeMap::new(),
        sim_wall_time_s: 0.0,
        source: String::new(),
        simulator_calls: 0,
        time_s: 0.0,
        search_time_s: 0.0,
        rounds: 0,
        tried: Vec::new(),
        tried_wall_s: Vec::new(),
        refine: None,
        correction: None,
        truth_actual: None,
        truth_rel_error: None,
        truth_direction_agrees: None,
        truth_wall_time_s: None,
    };
    let r = match recommendation {
        Ok(r) => r,
        Err(e) => {
            row.note = Some(format!("no answer: {e}"));
            return row;
        }
    };
    row.extrapolation = ck.predict(q).map(|p| p.extrapolation()).unwrap_or(false);
    row.simulator_calls = r.simulator_calls;
    row.time_s = r.search_time_s + r.simulation_time_s;
    row.search_time_s = r.search_time_s;
    row.rounds = usize::from(r.simulator_calls > 0)
        + r.refine.as_ref().map_or(0, |f| f.rounds)
        + r.correction.as_ref().map_or(0, |c| {
            1 + usize::from(c.second.is_some()) + c.refine.as_ref().map_or(0, |f| f.rounds)
        });
    row.tried = r.candidates.iter().map(|c| c.simulated.moment_z).collect();
    row.tried_wall_s = r
        .candidates
        .iter()
        .map(|c| c.simulated.wall_time_s)
        .collect();
    row.refine = r.refine.clone();
    row.correction = r.correction.clone();
    let best = r.best();
    row.source = best.candidate.source.to_string();
    row.params_model = best.candidate.outputs.clone();
    row.sim_wall_time_s = best.simulated.wall_time_s;
    row.note = best.simulated.note.clone();
    row.contact_time_s = best.simulated.contact_time_s;
    if let Some(actual) = best.simulated.moment_z {
        row.actual = Some(actual);
        row.abs_error = Some((actual - desired).abs());
        if desired.abs() >= MOMENT_FLOOR {
            row.rel_error = Some((actual - desired).abs() / desired.abs());
            row.direction_agrees = Some(actual.signum() == desired.signum());
        }
    }
    row
}

/// Records the chosen answer's run at the finer truth in its row.
fn add_truth(row: &mut EvalRow, truth: &super::proof::Simulated) {
    row.truth_wall_time_s = Some(truth.wall_time_s);
    let Some(m) = truth.stable_moment() else {
        return;
    };
    row.truth_actual = Some(m);
    if row.desired.abs() >= MOMENT_FLOOR {
        row.truth_rel_error = Some((m - row.desired).abs() / row.desired.abs());
        row.truth_direction_agrees = Some(m.signum() == row.desired.signum());
    }
}

fn summarise_truth(t: Truth, rows: &[EvalRow]) -> TruthSummary {
    let sorted = |f: &dyn Fn(&EvalRow) -> Option<Real>| {
        let mut v: Vec<Real> = rows.iter().filter_map(f).collect();
        v.sort_by(|a, b| a.total_cmp(b));
        v
    };
    let rel = sorted(&|r| r.truth_rel_error);
    let proof = sorted(&|r| {
        let (p, t) = (r.actual?, r.truth_actual?);
        (t.abs() >= MOMENT_FLOOR).then(|| (p - t).abs() / t.abs())
    });
    // Targets above the floor; an answer with no truth run counts as a miss.
    let n_rel = rows
        .iter()
        .filter(|r| r.desired.abs() >= MOMENT_FLOOR)
        .count()
        .max(1) as Real;
    let share = |x: Real| rel.iter().filter(|e| **e <= x).count() as Real / n_rel;
    let walls: Vec<f64> = rows.iter().filter_map(|r| r.truth_wall_time_s).collect();
    TruthSummary {
        spacing: t.spacing,
        cfl: t.cfl,
        simulated: rows.iter().filter(|r| r.truth_actual.is_some()).count(),
        median_rel_error: quantile(&rel, 0.5),
        p95_rel_error: quantile(&rel, 0.95),
        within_5pct: share(0.05),
        within_10pct: share(0.10),
        direction_agreement: rows
            .iter()
            .filter(|r| r.truth_direction_agrees == Some(true))
            .count() as Real
            / n_rel,
        median_proof_error: quantile(&proof, 0.5),
        p95_proof_error: quantile(&proof, 0.95),
        sim_wall_time_s: walls.iter().sum::<f64>() / walls.len().max(1) as f64,
    }
}

fn summarise(
    ck: &Checkpoint,
    opts: &EvalOptions,
    mode: Mode,
    preset: Preset,
    rows: &[EvalRow],
    query_time_us: f64,
    started: Instant,
) -> EvalSummary {
    let sorted = |f: &dyn Fn(&EvalRow) -> Option<Real>| {
        let mut v: Vec<Real> = rows.iter().filter_map(f).collect();
        v.sort_by(|a, b| a.total_cmp(b));
        v
    };
    let abs = sorted(&|r| r.abs_error);
    let rel = sorted(&|r| r.rel_error);
    let n = rows.len() as Real;
    let zero = |r: &EvalRow| r.desired.abs() < MOMENT_FLOOR;
    let n_rel = rows.iter().filter(|r| !zero(r)).count().max(1) as Real;
    let zero_abs = sorted(&|r| if zero(r) { r.abs_error } else { None });
    let share = |t: Real| rel.iter().filter(|e| **e <= t).count() as Real / n_rel;
    let simulated = rows.iter().filter(|r| r.actual.is_some()).count();
    let agree = rows
        .iter()
        .filter(|r| r.direction_agrees == Some(true))
        .count();
    let mean_desired = rows.iter().map(|r| r.desired).sum::<Real>() / n;
    let desired_std = (rows
        .iter()
        .map(|r| (r.desired - mean_desired).powi(2))
        .sum::<Real>()
        / n)
        .sqrt();
    let mut parameter_rmse = BTreeMap::new();
    for c in &ck.meta.schema.outputs {
        let errs: Vec<Real> = rows
            .iter()
            .filter_map(|r| {
                let mut e = r.params_model.get(&c.name)? - r.params_dataset.get(&c.name)?;
                if c.encoding == Encoding::Angle {
                    e = (e + 180.0).rem_euclid(360.0) - 180.0;
                }
                Some(e * e)
            })
            .collect();
        if !errs.is_empty() {
            parameter_rmse.insert(
                c.name.clone(),
                (errs.iter().sum::<Real>() / errs.len() as Real).sqrt(),
            );
        }
    }
    EvalSummary {
        mode,
        model: ck.meta.name.clone(),
        dataset: opts.data.display().to_string(),
        target: ck.meta.schema.target.name().into(),
        preset,
        queries: rows.len(),
        failed: rows.len() - simulated,
        not_clean: rows
            .iter()
            .filter(|r| r.actual.is_some() && r.note.is_some())
            .count(),
        median_abs_error: quantile(&abs, 0.5),
        p95_abs_error: quantile(&abs, 0.95),
        moment_floor: MOMENT_FLOOR,
        zero_targets: rows.iter().filter(|r| zero(r)).count(),
        zero_targets_median_abs_error: quantile(&zero_abs, 0.5),
        median_rel_error: quantile(&rel, 0.5),
        p95_rel_error: quantile(&rel, 0.95),
        within_5pct: share(0.05),
        within_10pct: share(0.10),
        direction_agreement: agree as Real / n_rel,
        desired_std,
        query_time_us,
        sim_wall_time_s: rows.iter().map(|r| r.sim_wall_time_s).sum::<f64>() / n,
        wall_time_s: started.elapsed().as_secs_f64(),
        simulator_calls_per_query: rows.iter().map(|r| r.simulator_calls as f64).sum::<f64>() / n,
        time_per_query_s: rows.iter().map(|r| r.time_s).sum::<f64>() / n,
        median_time_s: quantile(&sorted(&|r| Some(r.time_s)), 0.5),
        rounds_per_query: rows.iter().map(|r| r.rounds as f64).sum::<f64>() / n,
        reference_sim_s: [0.0; 2],
        truth: None,
        parameter_rmse,
    }
}

fn draw(path: &Path, e: &Evaluation) -> Result<(), Box<dyn std::error::Error>> {
    sim::output::register_font();
    let pts: Vec<(Real, Real)> = e
        .rows
        .iter()
        .filter_map(|r| Some((r.desired, r.actual?)))
        .collect();
    let (lo, hi) = pts.iter().fold((Real::MAX, Real::MIN), |a, p| {
        (a.0.min(p.0.min(p.1)), a.1.max(p.0.max(p.1)))
    });
    let root = BitMapBackend::new(path, (800, 800)).into_drawing_area();
    root.fill(&WHITE)?;
    if pts.is_empty() || hi <= lo {
        root.present()?;
        return Ok(());
    }
    let pad = 0.05 * (hi - lo);
    let s = &e.summary;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "{} ({}): {} desired vs re-simulated (median rel. error {:.0}%)",
                s.model,
                s.mode.name(),
                s.target,
                100.0 * s.median_rel_error
            ),
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(lo - pad..hi + pad, lo - pad..hi + pad)?;
    chart
        .configure_mesh()
        .x_desc("desired (N m / m)")
        .y_desc("actual, re-simulated (N m / m)")
        .draw()?;
    chart.draw_series(LineSeries::new(
        [(lo - pad, lo - pad), (hi + pad, hi + pad)],
        BLACK.mix(0.5),
    ))?;
    chart.draw_series(
        pts.iter()
            .map(|p| Circle::new(*p, 3, BLUE.mix(0.6).filled())),
    )?;
    root.present()?;
    Ok(())
}

/// Median relative error against mean time per query, one point per mode.
fn draw_comparison(path: &Path, c: &Comparison) -> Result<(), Box<dyn std::error::Error>> {
    sim::output::register_font();
    let pts: Vec<(f64, f64, &str)> = c
        .modes
        .iter()
        .map(|e| {
            (
                e.summary.time_per_query_s.max(1e-3),
                100.0 * e.summary.median_rel_error,
                e.summary.mode.name(),
            )
        })
        .collect();
    let root = BitMapBackend::new(path, (800, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let x1 = pts.iter().map(|p| p.0).fold(0.0, f64::max) * 1.3;
    let y1 = pts.iter().map(|p| p.1).fold(0.0, f64::max) * 1.2;
    if pts.is_empty() || !(x1 > 0.0 && y1 > 0.0) {
        root.present()?;
        return Ok(());
    }
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "median relative moment error vs time per query",
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..x1, 0.0..y1)?;
    chart
        .configure_mesh()
        .x_desc("time per query, search and re-simulation (s)")
        .y_desc("median relative error (%)")
        .draw()?;
    for (x, y, name) in &pts {
        chart.draw_series(std::iter::once(Circle::new((*x, *y), 6, RED.filled())))?;
        chart.draw_series(std::iter::once(Text::new(
            name.to_string(),
            (*x, *y + 0.03 * y1),
            ("sans-serif", 16),
        )))?;
    }
    root.present()?;
    Ok(())
}
