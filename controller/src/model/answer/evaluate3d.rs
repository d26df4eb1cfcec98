//! `preshape evaluate` on a 3D dataset (issue 34 item 7): the surrogate's own question asked
//! for its held-out samples (their simulated mean moment vectors as the desired ones), answered
//! by search and 3D proof, and, when a finer cell is named, each answer simulated there too:
//! the miss against a truth finer than the proof. A preshape surrogate is given each sample's
//! cube and palm and answers the joints; an approach surrogate (since 0.4.12) is given the
//! cube and the preshape's distal bend and answers the palm's pose and the aperture.

use super::search::SearchConfig;
use super::volumetric::{
    answer_3d, answer_approach_3d, answer_mlp_3d, answer_mlp_approach_3d, answer_tandem_3d,
    answer_tandem_approach_3d, Answer3d, ApproachQuery3d, FinerSteps, Miss3d, Proof3d,
    Prove3dConfig, Query3d,
};
use crate::dataset::{label_3d, read_dataset, MapKind};
use crate::model::error::ModelError;
use crate::model::learn::checkpoint::Checkpoint;
use crate::model::learn::surrogate::Ensemble;
use crate::model::learn::tandem3d::Tandem3d;
use serde::{Deserialize, Serialize};
use sim::scene::spec3d::Palm3dSpec;
use sim::scene::Scene3d;
use sim::units::Real;
use std::path::Path;
use std::time::Instant;

/// The question a held-out sample asks of its map's models.
enum Question {
    Preshape(Query3d),
    Approach(ApproachQuery3d),
}

/// One held-out target and how its answer did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Eval3dRow {
    /// The sample whose moment vector is the target.
    pub index: usize,
    pub desired: [Real; 3],
    /// The answer's joints, `[proximal, distal]` per finger (degrees); `None` without one.
    pub joints_deg: Option<Vec<[Real; 2]>>,
    /// The answer's palm and aperture (m) (the approach question's answer; the preshape
    /// question's palm is the sample's).
    #[serde(default)]
    pub palm: Option<Palm3dSpec>,
    #[serde(default)]
    pub aperture: Option<Real>,
    /// The answer's proven mean moment (N m) and its miss.
    pub proven: Option<[Real; 3]>,
    pub miss: Option<Miss3d>,
    /// The same answer simulated at the finer cell, when one was named.
    pub truth: Option<[Real; 3]>,
    pub truth_miss: Option<Miss3d>,
    /// Simulations the answer took, and its wall time (search and proofs; s).
    pub proofs: usize,
    /// Each proof's source, relative miss (`None`: not a usable run) and why a run is not
    /// usable, in order.
    pub path: Vec<(String, Option<Real>, Option<String>)>,
    /// Each proof's angle between the desired and the proven moment (degrees; `None`: not a
    /// usable run), in the path's order (since 0.4.13: the search's own proofs' direction).
    #[serde(default)]
    pub path_angle_deg: Vec<Option<Real>>,
    /// Each proof's relative miss of the vector it was re-aimed at (`None`: not re-aimed, or
    /// not a usable run), in the path's order (since 0.4.18; `--finer-steps reaim`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub path_aim_miss: Vec<Option<Real>>,
    /// Why the answer's last refinement stopped.
    #[serde(default)]
    pub stop_reason: String,
    pub wall_time_s: f64,
    /// The inverse MLP's answer to the same target, when one was given (since 0.4.12).
    #[serde(default)]
    pub mlp: Option<MlpRow>,
    /// The 3D tandem's answer to the same target, when one was given (since 0.4.13).
    #[serde(default)]
    pub tandem: Option<MlpRow>,
}

/// A one-pass network's answer to a target (the inverse MLP's or the tandem's): proven by one
/// run at the proof's cell, and run at the truth's cell when one was named.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MlpRow {
    pub proven: Option<[Real; 3]>,
    pub miss: Option<Miss3d>,
    /// Why its run is not usable, when it is not.
    pub reason: Option<String>,
    pub truth: Option<[Real; 3]>,
    pub truth_miss: Option<Miss3d>,
    pub wall_time_s: f64,
}

/// Medians and shares over the rows with an answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Miss3dSummary {
    pub answered: usize,
    pub median_relative_norm: Option<Real>,
    pub p90_relative_norm: Option<Real>,
    pub median_angle_deg: Option<Real>,
    /// Share of the targets (all of them, unanswered counting as outside) within 10 degrees.
    pub within_10_deg: Real,
    /// Share within a relative norm of 5%.
    pub within_5_percent: Real,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation3d {
    pub surrogate: String,
    pub data: String,
    pub targets: usize,
    /// The cell of the search and the first refinement (the dataset's).
    #[serde(default)]
    pub search_spacing: Real,
    /// The cell of the runs that answer (the search's, or `--correct-spacing`).
    pub proof_spacing: Real,
    /// How the refinement went on at the proof's cell (since 0.4.17; `newton` before).
    #[serde(default)]
    pub finer_steps: FinerSteps,
    pub truth_spacing: Option<Real>,
    pub proof: Miss3dSummary,
    pub truth: Option<Miss3dSummary>,
    pub median_wall_time_s: Option<f64>,
    /// The inverse MLP's answers to the same targets (`--inverse`, since 0.4.12).
    #[serde(default)]
    pub mlp: Option<String>,
    #[serde(default)]
    pub mlp_proof: Option<Miss3dSummary>,
    #[serde(default)]
    pub mlp_truth: Option<Miss3dSummary>,
    /// The 3D tandem's answers to the same targets (`--tandem`, since 0.4.13).
    #[serde(default)]
    pub tandem: Option<String>,
    #[serde(default)]
    pub tandem_proof: Option<Miss3dSummary>,
    #[serde(default)]
    pub tandem_truth: Option<Miss3dSummary>,
    pub rows: Vec<Eval3dRow>,
}

fn quantile(mut v: Vec<Real>, q: Real) -> Option<Real> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(Real::total_cmp);
    let at = q * (v.len() - 1) as Real;
    let (lo, hi) = (at.floor() as usize, at.ceil() as usize);
    Some(v[lo] + (v[hi] - v[lo]) * (at - lo as Real))
}

/// The summary of one one-pass network's answers over the rows: their proofs' misses, or with
/// `truth` their truth runs'.
fn summary_of(
    rows: &[Eval3dRow],
    network: impl Fn(&Eval3dRow) -> Option<&MlpRow>,
    truth: bool,
) -> Miss3dSummary {
    summary(
        &rows
            .iter()
            .map(|r| network(r).and_then(|m| if truth { m.truth_miss } else { m.miss }))
            .collect::<Vec<_>>(),
    )
}

fn summary(misses: &[Option<Miss3d>]) -> Miss3dSummary {
    let got: Vec<Miss3d> = misses.iter().flatten().copied().collect();
    let n = misses.len().max(1) as Real;
    Miss3dSummary {
        answered: got.len(),
        median_relative_norm: quantile(got.iter().map(|m| m.relative_norm).collect(), 0.5),
        p90_relative_norm: quantile(got.iter().map(|m| m.relative_norm).collect(), 0.9),
        median_angle_deg: quantile(got.iter().map(|m| m.angle_deg).collect(), 0.5),
        within_10_deg: got.iter().filter(|m| m.angle_deg <= 10.0).count() as Real / n,
        within_5_percent: got.iter().filter(|m| m.relative_norm <= 0.05).count() as Real / n,
    }
}

/// Evaluates the 3D surrogate in `surrogate` on its held-out samples of `data` (the first
/// `limit`, then only those in `only` when it is not empty), searching at the dataset's cell,
/// proving there or, with `proof_spacing`, at that finer one (the refinement going on there as
/// `finer_steps` says), and, with `truth_spacing`,
/// checking at a cell finer than the proof's; with `inverse`, a 3D inverse MLP of the same map,
/// and with `tandem`, a 3D tandem trained through the surrogate, answer the same targets too,
/// each answer run once at the proof's cell (and at the truth's).
/// `on_row` sees each row as it is done (a long evaluation's rows are kept as they come).
#[allow(clippy::too_many_arguments)]
pub fn evaluate_3d(
    surrogate: &Path,
    (inverse, tandem): (Option<&Path>, Option<&Path>),
    data: &Path,
    limit: Option<usize>,
    only: &[usize],
    (proof_spacing, finer_steps): (Option<Real>, FinerSteps),
    truth_spacing: Option<Real>,
    search: &SearchConfig,
    on_row: &dyn Fn(&Eval3dRow),
) -> Result<Evaluation3d, ModelError> {
    let ens = Ensemble::load(surrogate)?;
    let inverse_path = inverse;
    let inverse = inverse.map(Checkpoint::load).transpose()?;
    let tandem_path = tandem;
    let tandem = tandem.map(Tandem3d::load).transpose()?;
    let meta = &ens.members[0].meta;
    let fingers = meta.fingers_3d.clone().ok_or_else(|| {
        ModelError::invalid("model", "not a 3D surrogate (it names no 3D fingers)")
    })?;
    let (manifest, samples) = read_dataset(data)?;
    if manifest.ranges_3d.is_none() {
        return Err(ModelError::invalid("data", "not a 3D dataset"));
    }
    let held_out: Vec<usize> = if manifest.samples_sha256 == meta.dataset.samples_sha256 {
        meta.split.test.clone()
    } else {
        samples
            .iter()
            .filter(|s| s.usable)
            .map(|s| s.index)
            .collect()
    };
    let mut prove = Prove3dConfig::at(manifest.spacing, meta.duration_s, meta.min_contact_time_s);
    if let Some(h) = proof_spacing {
        prove = prove.proven_at(h);
    }
    prove.finer_steps = finer_steps;
    if let Some(h) = truth_spacing {
        if !(h.is_finite() && h > 0.0 && h < prove.proof_spacing()) {
            return Err(ModelError::invalid(
                "truth_spacing",
                &format!(
                    "must be finer than the proof's cell {} m, got {h}",
                    prove.proof_spacing()
                ),
            ));
        }
    }
    let mut rows = Vec::new();
    let chosen = held_out
        .into_iter()
        .take(limit.unwrap_or(usize::MAX))
        .filter(|k| only.is_empty() || only.contains(k));
    for index in chosen {
        let Some(s) = samples.iter().find(|s| s.index == index) else {
            continue;
        };
        let (Some(scene), Some(result)) = (&s.scene_3d, &s.result_3d) else {
            continue;
        };
        let (Some(object), Some(hand)) = (&scene.object, &scene.hand) else {
            continue;
        };
        let desired = result.mean_moment;
        let t0 = Instant::now();
        let question = match meta.schema.map {
            MapKind::Preshape => Question::Preshape(Query3d {
                desired,
                object: object.clone(),
                palm: hand.palm.clone(),
            }),
            MapKind::Approach => {
                // The sample's family: every finger's distal bend, the first's magnitude.
                let bend = hand
                    .fingers
                    .as_ref()
                    .and_then(|f| f.first())
                    .map_or(0.0, |f| f.joints_deg[1].abs());
                Question::Approach(ApproachQuery3d {
                    desired,
                    object: object.clone(),
                    distal_bend_deg: bend,
                })
            }
        };
        let a: Answer3d = match &question {
            Question::Preshape(q) => answer_3d(&ens, &fingers, q, search, &prove)?,
            Question::Approach(q) => answer_approach_3d(&ens, &fingers, q, search, &prove)?,
        };
        let wall_time_s = t0.elapsed().as_secs_f64();
        let answer = a.answer();
        let proven = answer.and_then(Proof3d::mean_moment);
        let truth_of = |p: &Proof3d| {
            let (Some(h), Some(mut spec)) = (truth_spacing, p.sample.scene_3d.clone()) else {
                return (None, None);
            };
            spec.fluid.spacing = h;
            let outcome = Scene3d::check(&spec)
                .map_err(sim::SimError::Scene)
                .and_then(|scene| sim::simulate_3d(&scene));
            let fine = label_3d(index, spec, outcome, prove.min_contact_time_s);
            let m = fine
                .result_3d
                .as_ref()
                .filter(|_| fine.usable)
                .map(|r| r.mean_moment);
            (m, m.and_then(|m| Miss3d::of(m, desired)))
        };
        let (truth, truth_miss) = answer.map_or((None, None), truth_of);
        let one_pass = |a: Answer3d, t: Instant| {
            let p = &a.proofs[0];
            let (truth, truth_miss) = a.answer().map_or((None, None), truth_of);
            MlpRow {
                proven: p.mean_moment(),
                miss: p.miss,
                reason: p.sample.reason.clone(),
                truth,
                truth_miss,
                wall_time_s: t.elapsed().as_secs_f64(),
            }
        };
        let mlp = match &inverse {
            None => None,
            Some(ck) => {
                let t = Instant::now();
                let a = match &question {
                    Question::Preshape(q) => answer_mlp_3d(&ens, ck, &fingers, q, &prove)?,
                    Question::Approach(q) => answer_mlp_approach_3d(&ens, ck, &fingers, q, &prove)?,
                };
                Some(one_pass(a, t))
            }
        };
        let tandem = match &tandem {
            None => None,
            Some(net) => {
                let t = Instant::now();
                let a = match &question {
                    Question::Preshape(q) => answer_tandem_3d(&ens, net, &fingers, q, &prove)?,
                    Question::Approach(q) => {
                        answer_tandem_approach_3d(&ens, net, &fingers, q, &prove)?
                    }
                };
                Some(one_pass(a, t))
            }
        };
        rows.push(Eval3dRow {
            index,
            desired,
            joints_deg: answer.map(|p| p.candidate.joints_deg.clone()),
            palm: answer
                .and_then(|p| Some(p.sample.scene_3d.as_ref()?.hand.as_ref()?.palm.clone())),
            aperture: answer.and_then(|p| p.sample.features.get("aperture").copied()),
            proven,
            miss: answer.and_then(|p| p.miss),
            truth,
            truth_miss,
            proofs: a.proofs.len(),
            path: a
                .proofs
                .iter()
                .map(|p| {
                    (
                        p.source.clone(),
                        p.miss.map(|m| m.relative_norm),
                        p.sample.reason.clone(),
                    )
                })
                .collect(),
            path_angle_deg: a
                .proofs
                .iter()
                .map(|p| p.miss.map(|m| m.angle_deg))
                .collect(),
            path_aim_miss: if a.proofs.iter().any(|p| p.aim.is_some()) {
                a.proofs
                    .iter()
                    .map(|p| p.aim_miss().map(|m| m.relative_norm))
                    .collect()
            } else {
                Vec::new()
            },
            stop_reason: a.stop_reason.clone(),
            wall_time_s,
            mlp,
            tandem,
        });
        if let Some(row) = rows.last() {
            on_row(row);
        }
    }
    let proof = summary(&rows.iter().map(|r| r.miss).collect::<Vec<_>>());
    let truth =
        truth_spacing.map(|_| summary(&rows.iter().map(|r| r.truth_miss).collect::<Vec<_>>()));
    Ok(Evaluation3d {
        surrogate: surrogate.display().to_string(),
        data: data.display().to_string(),
        targets: rows.len(),
        search_spacing: manifest.spacing,
        proof_spacing: prove.proof_spacing(),
        finer_steps,
        truth_spacing,
        proof,
        truth,
        median_wall_time_s: quantile(rows.iter().map(|r| r.wall_time_s).collect(), 0.5),
        mlp: inverse_path.map(|p| p.display().to_string()),
        mlp_proof: inverse
            .as_ref()
            .map(|_| summary_of(&rows, |r| r.mlp.as_ref(), false)),
        mlp_truth: inverse
            .as_ref()
            .filter(|_| truth_spacing.is_some())
            .map(|_| summary_of(&rows, |r| r.mlp.as_ref(), true)),
        tandem: tandem_path.map(|p| p.display().to_string()),
        tandem_proof: tandem
            .as_ref()
            .map(|_| summary_of(&rows, |r| r.tandem.as_ref(), false)),
        tandem_truth: tandem
            .as_ref()
            .filter(|_| truth_spacing.is_some())
            .map(|_| summary_of(&rows, |r| r.tandem.as_ref(), true)),
        rows,
    })
}
