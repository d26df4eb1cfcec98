//! The forward surrogate: an ensemble of MLPs that predict the simulated moment (and force)
//! from the object, palm pose and joint angles, each member trained on its own seeded split.
//! Their mean is the prediction and their disagreement an uncertainty estimate (Lakshminarayanan
//! et al. 2017, deep ensembles). An ensemble is a directory with `ensemble.json` and one
//! checkpoint per member in `member-K/`.

use super::checkpoint::{read_json, write_json, Checkpoint};
use super::config::TrainConfig;
use super::schema::{FeatureSchema, Role, Target};
use super::train::{train, EpochProgress, TrainOptions, TrainOutcome};
use crate::dataset::{Manifest, MapKind};
use crate::model::error::ModelError;
use burn::tensor::Device;
use serde::{Deserialize, Serialize};
use sim::units::Real;
use std::path::{Path, PathBuf};

pub const ENSEMBLE_FILE: &str = "ensemble.json";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EnsembleMeta {
    pub map: MapKind,
    pub target: Target,
    pub members: Vec<String>,
    pub command: String,
}

#[derive(Debug)]
pub struct Ensemble {
    pub meta: EnsembleMeta,
    pub members: Vec<Checkpoint>,
}

/// Trains `members` forward surrogates (seeds `config.seed + k`) into `out/member-K`, all on
/// the split of `config.seed` (the inverse model's, by default, so its held-out targets stay
/// unseen); a member already finished on the same samples with the same configuration is kept,
/// so an interrupted run resumes. A finished member made from other samples or another
/// configuration is refused, naming it, rather than silently joined to the new ensemble.
pub fn train_ensemble(
    data: &Path,
    out: &Path,
    members: usize,
    config: &TrainConfig,
    command: &str,
    progress: EpochProgress,
) -> Result<Ensemble, ModelError> {
    if members == 0 || members > 32 {
        return Err(ModelError::invalid("members", "must lie in 1..=32"));
    }
    let samples_sha256 = Manifest::read(data)?.samples_sha256;
    std::fs::create_dir_all(out).map_err(|e| ModelError::io(out, e))?;
    let mut names = Vec::new();
    let mut map_target = None;
    for k in 0..members {
        let name = format!("member-{k}");
        let dir = out.join(&name);
        let member_config = TrainConfig {
            role: Role::Forward,
            seed: config.seed.wrapping_add(k as u64),
            split_seed: Some(config.split_seed.unwrap_or(config.seed)),
            ..config.clone()
        };
        let finished = dir.join(super::checkpoint::META_FILE).exists();
        if !finished {
            let opts = TrainOptions {
                data: data.to_path_buf(),
                out: dir.clone(),
                config: member_config.clone(),
                command: command.to_string(),
                stop_after_epochs: None,
                cancel: None,
            };
            if let TrainOutcome::Interrupted { .. } = train(&opts, progress)? {
                return Err(ModelError::invalid("members", "training was interrupted"));
            }
        }
        let ck = Checkpoint::load(&dir)?;
        if finished {
            check_kept_member(&dir, &ck, &samples_sha256, &member_config)?;
        }
        map_target = Some((ck.meta.schema.map, ck.meta.schema.target));
        names.push(name);
    }
    let (map, target) = map_target.ok_or_else(|| ModelError::invalid("members", "none"))?;
    let meta = EnsembleMeta {
        map,
        target,
        members: names,
        command: command.to_string(),
    };
    write_json(&out.join(ENSEMBLE_FILE), &meta)?;
    Ensemble::load(out)
}

/// A member found finished in the output directory may join the ensemble only if it is the one
/// this run would train: the same samples and the same configuration.
fn check_kept_member(
    dir: &Path,
    ck: &Checkpoint,
    samples_sha256: &str,
    config: &TrainConfig,
) -> Result<(), ModelError> {
    let reason = if ck.meta.dataset.samples_sha256 != samples_sha256 {
        format!(
            "{} was trained on other samples (sha256 {}, not {samples_sha256}); choose another --out",
            dir.display(),
            ck.meta.dataset.samples_sha256
        )
    } else if ck.meta.train != *config {
        format!(
            "{} was trained with another configuration; choose another --out",
            dir.display()
        )
    } else {
        return Ok(());
    };
    Err(ModelError::invalid("out", reason))
}

impl Ensemble {
    /// Loads every member, checking each whole, and that all are forward surrogates of one map
    /// and target.
    pub fn load(dir: &Path) -> Result<Ensemble, ModelError> {
        let path = dir.join(ENSEMBLE_FILE);
        let meta: EnsembleMeta = read_json(&path)?;
        let mut members = Vec::new();
        for name in &meta.members {
            let member_dir: PathBuf = dir.join(name);
            let ck = Checkpoint::load(&member_dir)?;
            let s = &ck.meta.schema;
            if s.role != Role::Forward || s.map != meta.map || s.target != meta.target {
                return Err(ModelError::mismatch(
                    "ensemble",
                    format!(
                        "{} is not a forward surrogate of the {} map",
                        member_dir.display(),
                        meta.map.name()
                    ),
                ));
            }
            members.push(ck);
        }
        if members.is_empty() {
            return Err(ModelError::corrupt(&path, "the ensemble has no member"));
        }
        Ok(Ensemble { meta, members })
    }

    pub fn schema(&self) -> &FeatureSchema {
        &self.members[0].meta.schema
    }

    /// The standard deviation of the target over the training data (the moment scale).
    pub fn moment_scale(&self) -> Real {
        self.members[0].meta.output_norm.std[0] as Real
    }

    /// Predicted moment per physical input row: the members' mean and standard deviation of
    /// the first output (the moment of a 2D surrogate; use [`Ensemble::predict_outputs`] for a
    /// 3D one's vector).
    pub fn predict(&self, rows: &[Vec<Real>]) -> Vec<(Real, Real)> {
        self.predict_outputs(rows)
            .into_iter()
            .map(|outputs| outputs[0])
            .collect()
    }

    /// Every physical output per input row, each as the members' mean and standard deviation.
    pub fn predict_outputs(&self, rows: &[Vec<Real>]) -> Vec<Vec<(Real, Real)>> {
        if rows.is_empty() {
            return Vec::new();
        }
        let device = Device::flex();
        // Per member, per row, per output.
        let per_member: Vec<Vec<Vec<Real>>> = self
            .members
            .iter()
            .map(|m| m.forward_physical(rows, &device))
            .collect();
        let k = per_member.len() as Real;
        let outputs = per_member[0][0].len();
        (0..rows.len())
            .map(|i| {
                (0..outputs)
                    .map(|j| {
                        let mean = per_member.iter().map(|m| m[i][j]).sum::<Real>() / k;
                        let var = per_member
                            .iter()
                            .map(|m| (m[i][j] - mean).powi(2))
                            .sum::<Real>()
                            / k;
                        (mean, var.sqrt())
                    })
                    .collect()
            })
            .collect()
    }
}
