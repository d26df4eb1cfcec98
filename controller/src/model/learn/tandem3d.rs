//! The 3D tandem inverse (issue 34 item 6, the fourth mode): as the 2D tandem
//! ([`super::tandem`], Liu, Tan, Khoram and Yu 2018), a network from the desired mean moment
//! *vector* and what the question gives to what it asks, trained through the frozen 3D
//! surrogate: its loss is the surrogate's squared relative miss of the desired vector plus the
//! members' variance (the 3D search's objective, [`super::objective3d`]), not the distance to
//! the dataset's answers. Where many hands give one moment vector (ten joints from three
//! numbers) the plain inverse MLP averages them into a hand that gives another; the tandem
//! learns to pick one. Its outputs pass through a sigmoid into the surrogate's unit cube of the
//! free variables, so its answers stay in the training ranges.
//!
//! A 3D tandem is a directory with `model.bpk` and `tandem3d.json` (schema, normalisation, the
//! free variables and their ranges, the surrogate and the split, curve, held-out surrogate
//! miss, weights sha256), checked whole on load.

use super::checkpoint::{
    load_weights, read_json, save_weights, write_json, Checkpoint, Split, WEIGHTS_FILE,
};
use super::config::EpochRecord;
use super::mlp::{Mlp, MlpConfig};
use super::normalise::Standardiser;
use super::objective3d::{Free3d, Objective3d};
use super::schema::{FeatureSchema, Role, Target, MOMENT_COLUMNS_3D};
use super::surrogate::Ensemble;
use super::tandem::{
    first_value, fit_through_surrogate, member_weights, quantile, split_rows, TandemConfig,
};
use crate::dataset::{read_dataset, MapKind};
use crate::model::error::ModelError;
use burn::tensor::{activation, Device, Tensor, TensorData};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use sim::units::Real;
use std::collections::BTreeMap;
use std::path::Path;

pub const TANDEM_3D_FILE: &str = "tandem3d.json";
pub const TANDEM_3D_VERSION: u32 = 1;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Tandem3dMeta {
    pub version: u32,
    pub name: String,
    pub command: String,
    pub map: MapKind,
    /// The network's columns: the inverse MLP's of the same map (inputs the desired moment
    /// vector and the given columns; outputs the free variables, in the surrogate's order).
    pub schema: FeatureSchema,
    pub input_norm: Standardiser,
    pub model: MlpConfig,
    pub config: TandemConfig,
    /// The free variables' training ranges in the surrogate (the unit cube's corners), in the
    /// schema's output order.
    pub free_lo: Vec<Real>,
    pub free_hi: Vec<Real>,
    /// The surrogate it was trained through (its directory name and members' weight sums).
    pub surrogate: String,
    pub surrogate_weights_sha256: Vec<String>,
    /// The inverse MLP whose split it shares, and the split.
    pub inverse: String,
    pub dataset_samples_sha256: String,
    pub split: Split,
    pub curve: Vec<EpochRecord>,
    pub best_epoch: usize,
    /// Median and 95th percentile of the surrogate's relative miss `|m - m*| / |m*|` on the
    /// held-out questions (surrogate values: `preshape evaluate --tandem` simulates).
    pub test_median_surrogate_miss: Real,
    pub test_p95_surrogate_miss: Real,
    pub training_wall_time_s: f64,
    pub weights_sha256: String,
}

#[derive(Debug)]
pub struct Tandem3d {
    pub meta: Tandem3dMeta,
    pub model: Mlp,
}

/// One question of the dataset as the tandem trains on it.
#[derive(Debug, Clone)]
struct Row {
    /// The network's physical inputs (desired vector, given columns).
    inputs: Vec<Real>,
    /// The surrogate's physical input row (its free columns are the network's to set).
    surrogate_row: Vec<Real>,
    desired: [Real; 3],
}

/// The free variables of the surrogate's rows that the inverse schema asks for.
fn free_of(ens: &Ensemble, schema: &FeatureSchema) -> Result<Free3d, ModelError> {
    let forward = ens.schema();
    let ranges = &ens.members[0].meta.input_ranges;
    let mut free = Free3d {
        names: Vec::new(),
        lo: Vec::new(),
        hi: Vec::new(),
        columns: Vec::new(),
    };
    for c in &schema.outputs {
        let k = forward
            .inputs
            .iter()
            .position(|f| f.name == c.name)
            .ok_or_else(|| {
                ModelError::mismatch("surrogate", format!("it has no input column {}", c.name))
            })?;
        let [lo, hi] = ranges.get(&c.name).copied().ok_or_else(|| {
            ModelError::mismatch("surrogate", format!("no training range for {}", c.name))
        })?;
        free.names.push(c.name.clone());
        free.lo.push(lo);
        free.hi.push(hi.max(lo + 1e-9));
        free.columns.push(vec![k]);
    }
    Ok(free)
}

/// Standardised network inputs of physical rows.
fn network_inputs(norm: &Standardiser, rows: &[&[Real]], device: &Device) -> Tensor<2> {
    let w = norm.width();
    let flat: Vec<f32> = rows
        .iter()
        .flat_map(|r| norm.apply(&r.iter().map(|v| *v as f32).collect::<Vec<_>>()))
        .collect();
    Tensor::from_data(TensorData::new(flat, [rows.len(), w]), device)
}

/// The unit-cube answer of the network for standardised inputs.
fn unit(model: &Mlp, x: Tensor<2>) -> Tensor<2> {
    activation::sigmoid(model.forward(x))
}

/// The objective of `rows` (their own surrogate rows and desired vectors).
fn objective_of(
    ens: &Ensemble,
    rows: &[&Row],
    free: &Free3d,
    disagreement_weight: Real,
    device: &Device,
) -> Result<Objective3d, ModelError> {
    let fixed: Vec<Vec<Real>> = rows.iter().map(|r| r.surrogate_row.clone()).collect();
    let desired: Vec<[Real; 3]> = rows.iter().map(|r| r.desired).collect();
    Objective3d::batch(
        ens,
        &fixed,
        free,
        &desired,
        (disagreement_weight, 0.0),
        device,
    )
}

/// Trains a 3D tandem through the frozen 3D `surrogate` on the training split of `inverse`
/// (a 3D inverse MLP of the same map and dataset, so its held-out targets stay unseen),
/// writing it to `out`.
#[allow(clippy::too_many_arguments)]
pub fn train_tandem_3d(
    data: &Path,
    inverse: &Checkpoint,
    surrogate: &Ensemble,
    surrogate_name: &str,
    out: &Path,
    cfg: &TandemConfig,
    command: &str,
    progress: &dyn Fn(&EpochRecord, usize),
) -> Result<Tandem3d, ModelError> {
    cfg.check_training(out, TANDEM_3D_FILE, "a 3D tandem")?;
    let schema = inverse.meta.schema.clone();
    let forward = surrogate.schema().clone();
    if schema.role != Role::Inverse
        || schema.target != Target::MeanMoment
        || forward.target != Target::MeanMoment
    {
        return Err(ModelError::mismatch(
            "inverse",
            "a 3D tandem needs a 3D inverse MLP and a 3D surrogate (target mean_moment)",
        ));
    }
    let (manifest, samples) = read_dataset(data)?;
    if manifest.map != forward.map || manifest.map != schema.map {
        return Err(ModelError::mismatch(
            "data",
            "the dataset, the inverse MLP and the surrogate must be of one map",
        ));
    }
    if manifest.samples_sha256 != inverse.meta.dataset.samples_sha256 {
        return Err(ModelError::mismatch(
            "data",
            "the tandem trains on the inverse MLP's own dataset, to share its split",
        ));
    }
    let free = free_of(surrogate, &schema)?;
    let by_index: BTreeMap<usize, Row> = samples
        .iter()
        .filter(|s| s.usable)
        .filter_map(|s| {
            let (inputs, _) = schema.row_of(s)?;
            let (surrogate_row, desired) = forward.row_of(s)?;
            Some((
                s.index,
                Row {
                    inputs,
                    surrogate_row,
                    desired: [desired[0], desired[1], desired[2]],
                },
            ))
        })
        .collect();
    let split = inverse.meta.split.clone();
    let (base_train, val, test) = split_rows(&by_index, &split)?;
    // Extra copies of each training question asking another training sample's moment vector:
    // the tandem needs no answer to learn from.
    let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed ^ 0x7A4D_E3D0);
    let mut train = base_train.clone();
    // The network's columns of the desired moment vector, from the schema.
    let moment_columns: Vec<usize> = MOMENT_COLUMNS_3D
        .iter()
        .filter_map(|m| schema.inputs.iter().position(|c| c.name == *m))
        .collect();
    for _ in 0..cfg.resampled_copies {
        for r in &base_train {
            let other = &base_train[rng.random_range(0..base_train.len())];
            let mut r = r.clone();
            r.desired = other.desired;
            for (k, col) in moment_columns.iter().enumerate() {
                r.inputs[*col] = other.desired[k];
            }
            train.push(r);
        }
    }
    let input_norm = Standardiser::fit(
        &base_train
            .iter()
            .map(|r| r.inputs.iter().map(|v| *v as f32).collect())
            .collect::<Vec<Vec<f32>>>(),
    );
    let mlp = MlpConfig {
        inputs: schema.input_width(),
        outputs: free.len(),
        hidden: cfg.hidden.clone(),
        activation: cfg.activation,
    };
    let device = Device::flex().autodiff();
    let plain = Device::flex();
    let val_rows: Vec<&Row> = val.iter().collect();
    let val_x = network_inputs(
        &input_norm,
        &val.iter().map(|r| r.inputs.as_slice()).collect::<Vec<_>>(),
        &plain,
    );
    let val_objective = objective_of(surrogate, &val_rows, &free, cfg.disagreement_weight, &plain)?;
    let fitted = fit_through_surrogate(
        mlp.init(cfg.seed, &device),
        cfg,
        train.len(),
        &|model, batch| {
            let rows: Vec<&Row> = batch.iter().map(|&k| &train[k]).collect();
            let x = network_inputs(
                &input_norm,
                &rows.iter().map(|r| r.inputs.as_slice()).collect::<Vec<_>>(),
                &device,
            );
            let objective =
                objective_of(surrogate, &rows, &free, cfg.disagreement_weight, &device)?;
            Ok(objective.score(unit(model, x)).objective.mean())
        },
        &|model| {
            first_value(
                val_objective
                    .score(unit(model, val_x.clone()))
                    .objective
                    .mean(),
            )
        },
        progress,
    )?;
    // Held-out surrogate relative miss of the best weights.
    let (median, p95) = if test.is_empty() {
        (Real::NAN, Real::NAN)
    } else {
        let rows: Vec<&Row> = test.iter().collect();
        let x = network_inputs(
            &input_norm,
            &test.iter().map(|r| r.inputs.as_slice()).collect::<Vec<_>>(),
            &plain,
        );
        let mean: Vec<f32> = objective_of(surrogate, &rows, &free, 0.0, &plain)?
            .score(unit(&fitted.best, x))
            .mean
            .into_data()
            .iter::<f32>()
            .collect();
        let miss: Vec<Real> = test
            .iter()
            .enumerate()
            .map(|(i, r)| {
                let d2: Real = (0..3)
                    .map(|k| (mean[3 * i + k] as Real - r.desired[k]).powi(2))
                    .sum();
                let n2: Real = r.desired.iter().map(|x| x * x).sum();
                (d2 / n2).sqrt()
            })
            .collect();
        (quantile(miss.clone(), 0.5), quantile(miss, 0.95))
    };
    std::fs::create_dir_all(out).map_err(|e| ModelError::io(out, e))?;
    let weights_sha256 = save_weights(&fitted.best, &out.join(WEIGHTS_FILE))?;
    let meta = Tandem3dMeta {
        version: TANDEM_3D_VERSION,
        name: out
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "tandem3d".into()),
        command: command.to_string(),
        map: manifest.map,
        schema,
        input_norm,
        model: mlp,
        config: cfg.clone(),
        free_lo: free.lo.clone(),
        free_hi: free.hi.clone(),
        surrogate: surrogate_name.to_string(),
        surrogate_weights_sha256: member_weights(surrogate),
        inverse: inverse.meta.name.clone(),
        dataset_samples_sha256: manifest.samples_sha256.clone(),
        split,
        curve: fitted.curve,
        best_epoch: fitted.best_epoch,
        test_median_surrogate_miss: median,
        test_p95_surrogate_miss: p95,
        training_wall_time_s: fitted.started.elapsed().as_secs_f64(),
        weights_sha256,
    };
    write_json(&out.join(TANDEM_3D_FILE), &meta)?;
    Tandem3d::load(out)
}

impl Tandem3d {
    /// Loads a 3D tandem, checking its schema, its widths and its weights' sha256.
    pub fn load(dir: &Path) -> Result<Tandem3d, ModelError> {
        let path = dir.join(TANDEM_3D_FILE);
        let meta: Tandem3dMeta = read_json(&path)?;
        if meta.version != TANDEM_3D_VERSION {
            return Err(ModelError::mismatch(
                "tandem",
                format!("version {} is not {TANDEM_3D_VERSION}", meta.version),
            ));
        }
        let s = &meta.schema;
        let fits = s.role == Role::Inverse
            && s.target == Target::MeanMoment
            && s.map == meta.map
            && meta.input_norm.width() == s.input_width()
            && meta.model.inputs == s.input_width()
            && meta.model.outputs == s.outputs.len()
            && meta.free_lo.len() == s.outputs.len()
            && meta.free_hi.len() == s.outputs.len();
        if !fits {
            return Err(ModelError::corrupt(
                &path,
                "the schema, normalisation, model and free ranges do not fit one another",
            ));
        }
        let model = load_weights(
            &meta.model,
            &dir.join(WEIGHTS_FILE),
            Some(&meta.weights_sha256),
            &Device::flex(),
        )?;
        Ok(Tandem3d { meta, model })
    }

    /// Whether `ens` is the surrogate this tandem was trained through.
    pub fn trained_through(&self, ens: &Ensemble) -> bool {
        member_weights(ens) == self.meta.surrogate_weights_sha256
    }

    /// The free variables' physical values (in the schema's output order) for one physical
    /// input row of the schema.
    pub fn answer(&self, inputs: &[Real]) -> Vec<Real> {
        let x = network_inputs(&self.meta.input_norm, &[inputs], &Device::flex());
        let u: Vec<f32> = unit(&self.model, x).into_data().iter::<f32>().collect();
        u.iter()
            .zip(self.meta.free_lo.iter().zip(&self.meta.free_hi))
            .map(|(u, (lo, hi))| lo + *u as Real * (hi - lo))
            .collect()
    }
}
