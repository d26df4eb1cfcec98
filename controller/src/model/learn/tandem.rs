//! The tandem inverse (Liu, Tan, Khoram and Yu 2018): an inverse network trained through the
//! frozen forward surrogate. Its loss is not the distance to the dataset's joint angles but
//! the surrogate's miss of the desired moment (plus the ensemble's disagreement), so where many
//! answers give one moment it learns to pick one of them instead of averaging them into an
//! answer that gives another moment. Its outputs pass through a sigmoid into the unit cube of
//! the search's free variables, so an answer never leaves the training ranges.
//!
//! A tandem is a directory with `model.bpk` and `tandem.json` (schema, normalisation, ranges,
//! the surrogate and the split it was trained on, curve, held-out surrogate miss, weights
//! sha256), checked whole on load like a checkpoint.

use super::checkpoint::{
    load_weights, read_json, save_weights, write_json, Checkpoint, Split, WEIGHTS_FILE,
};
use super::config::EpochRecord;
use super::free::Free;
use super::mlp::{Activation, Mlp, MlpConfig};
use super::normalise::Standardiser;
use super::objective::{candidate_at, Candidate, Objective, Source};
use super::schema::{FeatureSchema, Query, Role, Target};
use super::surrogate::Ensemble;
use super::train::epoch_order;
use crate::dataset::{read_dataset, MapKind};
use crate::model::error::ModelError;
use burn::module::Module;
use burn::optim::{AdamConfig, GradientsParams, ModuleOptimizer};
use burn::tensor::{activation, Device, Tensor, TensorData};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use sim::scene::spec::HandSpec;
use sim::units::Real;
use std::path::Path;
use std::time::Instant;

pub const TANDEM_FILE: &str = "tandem.json";
pub const TANDEM_VERSION: u32 = 1;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TandemConfig {
    pub hidden: Vec<usize>,
    pub activation: Activation,
    pub learning_rate: f64,
    pub batch_size: usize,
    pub max_epochs: usize,
    pub patience: usize,
    /// Weight of the ensemble's variance in the loss (moment-scale units, as in the search).
    pub disagreement_weight: f64,
    /// Extra copies of each training query with a desired moment drawn from the training
    /// targets: the tandem needs no answer to learn from, so it can see more targets per scene.
    pub resampled_copies: usize,
    pub seed: u64,
}

impl Default for TandemConfig {
    fn default() -> Self {
        TandemConfig {
            hidden: vec![64, 64, 64],
            activation: Activation::Tanh,
            learning_rate: 1e-3,
            batch_size: 64,
            max_epochs: 300,
            patience: 40,
            disagreement_weight: 1.0,
            resampled_copies: 1,
            seed: 2026,
        }
    }
}

impl TandemConfig {
    /// Refuses to train into a directory that already holds `what` (its file `file`), or with
    /// a configuration that cannot train.
    pub(crate) fn check_training(
        &self,
        out: &Path,
        file: &str,
        what: &str,
    ) -> Result<(), ModelError> {
        if out.join(file).exists() {
            return Err(ModelError::invalid(
                "out",
                format!(
                    "{} already holds {what}; choose another --out",
                    out.display()
                ),
            ));
        }
        if self.batch_size == 0 || self.max_epochs == 0 || self.hidden.is_empty() {
            return Err(ModelError::invalid(
                "tandem",
                "batch size, epochs and hidden layers must be at least 1",
            ));
        }
        Ok(())
    }
}

/// The dataset's rows (by sample index) of the inverse model's training, validation and test
/// splits, which a tandem shares; at least 20 training rows and one validation row.
pub(crate) fn split_rows<T: Clone>(
    by_index: &std::collections::BTreeMap<usize, T>,
    split: &Split,
) -> Result<(Vec<T>, Vec<T>, Vec<T>), ModelError> {
    let pick = |ids: &[usize]| -> Vec<T> {
        ids.iter()
            .filter_map(|i| by_index.get(i).cloned())
            .collect()
    };
    let (train, val, test) = (
        pick(&split.train),
        pick(&split.validation),
        pick(&split.test),
    );
    if train.len() < 20 || val.is_empty() {
        return Err(ModelError::invalid(
            "data",
            "the tandem needs at least 20 training and 1 validation query",
        ));
    }
    Ok((train, val, test))
}

/// The weights' sha256 of every member of `ens`, in order: what a tandem records of the
/// surrogate it was trained through.
pub(crate) fn member_weights(ens: &Ensemble) -> Vec<String> {
    ens.members
        .iter()
        .map(|m| m.meta.weights_sha256.clone())
        .collect()
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TandemMeta {
    pub version: u32,
    pub name: String,
    pub command: String,
    pub map: MapKind,
    pub target: Target,
    /// The inverse model's input columns and their standardisation over the training split.
    pub schema: FeatureSchema,
    pub input_norm: Standardiser,
    pub model: MlpConfig,
    pub config: TandemConfig,
    /// The free variables' training ranges (the unit cube's corners).
    pub free_lo: [f64; 4],
    pub free_hi: [f64; 4],
    /// The surrogate it was trained through (its directory name and members' weight sums).
    pub surrogate: String,
    pub surrogate_weights_sha256: Vec<String>,
    /// The inverse model whose split it shares, and the split.
    pub inverse: String,
    pub dataset_samples_sha256: String,
    pub split: Split,
    pub curve: Vec<EpochRecord>,
    pub best_epoch: usize,
    /// Median and 95th percentile of the surrogate's miss `|m - m*|` on the held-out queries
    /// (surrogate values, not simulated: `preshape evaluate` re-simulates).
    pub test_median_surrogate_miss: Real,
    pub test_p95_surrogate_miss: Real,
    pub training_wall_time_s: f64,
    pub weights_sha256: String,
}

#[derive(Debug)]
pub struct Tandem {
    pub meta: TandemMeta,
    pub model: Mlp,
}

fn free_of(meta: &TandemMeta) -> Free {
    Free {
        lo: meta.free_lo,
        hi: meta.free_hi,
    }
}

/// Encoded, standardised network inputs of queries.
fn inputs(
    schema: &FeatureSchema,
    norm: &Standardiser,
    queries: &[Query],
    device: &Device,
) -> Result<Tensor<2>, ModelError> {
    let mut flat = Vec::new();
    for q in queries {
        let v = schema.input_values(q)?;
        flat.extend(norm.apply(&FeatureSchema::encode(&schema.inputs, &v)));
    }
    let w = schema.input_width();
    Ok(Tensor::from_data(
        TensorData::new(flat, [queries.len(), w]),
        device,
    ))
}

/// The unit-cube answer of the network for standardised inputs.
fn unit(model: &Mlp, x: Tensor<2>) -> Tensor<2> {
    activation::sigmoid(model.forward(x))
}

/// The `q` quantile of the finite values of `v` (NaN when there are none).
pub(crate) fn quantile(mut v: Vec<Real>, q: Real) -> Real {
    v.retain(|x| x.is_finite());
    if v.is_empty() {
        return Real::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    v[((v.len() - 1) as Real * q).round() as usize]
}

/// The first value of a tensor (a mean loss), NaN when it has none.
pub(crate) fn first_value(t: Tensor<1>) -> f64 {
    t.into_data().iter::<f32>().next().unwrap_or(f32::NAN) as f64
}

/// The mean loss of a batch of training rows (by position) for the network being fitted.
pub(crate) type BatchLoss<'a> = dyn Fn(&Mlp, &[usize]) -> Result<Tensor<1>, ModelError> + 'a;

/// A network fitted through a frozen surrogate: the best weights by validation loss.
pub(crate) struct Fitted {
    pub best: Mlp,
    pub best_epoch: usize,
    pub curve: Vec<EpochRecord>,
    pub started: Instant,
}

/// Adam on mini-batches of `train_rows` rows, each batch's loss from `batch_loss` (autodiff
/// device), the weights of the lowest `validation_loss` kept; stopped after `cfg.patience`
/// epochs without a better one, the learning rate halved every half of that. Shared by the 2D
/// and the 3D tandem, which differ only in how a batch is scored.
pub(crate) fn fit_through_surrogate(
    mut model: Mlp,
    cfg: &TandemConfig,
    train_rows: usize,
    batch_loss: &BatchLoss,
    validation_loss: &dyn Fn(&Mlp) -> f64,
    progress: &dyn Fn(&EpochRecord, usize),
) -> Result<Fitted, ModelError> {
    let mut optim: ModuleOptimizer = AdamConfig::new().init();
    let mut best = model.valid();
    let (mut best_loss, mut best_epoch, mut since) = (f64::INFINITY, 0, 0);
    let mut lr = cfg.learning_rate;
    let mut curve = Vec::new();
    let started = Instant::now();
    for epoch in 1..=cfg.max_epochs {
        if since >= cfg.patience {
            break;
        }
        let order = epoch_order(train_rows, cfg.seed, epoch);
        let mut loss_sum = 0.0;
        for batch in order.chunks(cfg.batch_size) {
            let loss = batch_loss(&model, batch)?;
            let value = first_value(loss.clone());
            let grads = GradientsParams::from_grads(loss.backward(), &model);
            loss_sum += value * batch.len() as f64;
            model = optim.step(lr, model, grads);
        }
        let train_loss = loss_sum / train_rows as f64;
        let current = model.valid();
        let validation_loss = validation_loss(&current);
        if !(train_loss.is_finite() && validation_loss.is_finite()) {
            return Err(ModelError::invalid(
                "learning_rate",
                format!("the tandem's loss became non-finite at epoch {epoch}"),
            ));
        }
        if validation_loss < best_loss {
            (best_loss, best_epoch, since) = (validation_loss, epoch, 0);
            best = current;
        } else {
            since += 1;
            if since % (cfg.patience / 2).max(1) == 0 {
                lr *= 0.5;
            }
        }
        let record = EpochRecord {
            epoch,
            train_loss,
            validation_loss,
            learning_rate: lr,
            wall_time_s: started.elapsed().as_secs_f64(),
        };
        progress(&record, cfg.max_epochs);
        curve.push(record);
    }
    Ok(Fitted {
        best,
        best_epoch,
        curve,
        started,
    })
}

/// Trains a tandem inverse through the frozen `surrogate` on the training split of `inverse`
/// (so that its held-out targets stay unseen), writing it to `out`.
pub fn train_tandem(
    data: &Path,
    inverse: &Checkpoint,
    surrogate: &Ensemble,
    surrogate_name: &str,
    out: &Path,
    cfg: &TandemConfig,
    command: &str,
    progress: &dyn Fn(&EpochRecord, usize),
) -> Result<Tandem, ModelError> {
    cfg.check_training(out, TANDEM_FILE, "a tandem")?;
    let (manifest, samples) = read_dataset(data)?;
    let map = manifest.map;
    if map != surrogate.meta.map || map != inverse.meta.schema.map {
        return Err(ModelError::mismatch(
            "data",
            "the dataset, the inverse model and the surrogate must be of one map",
        ));
    }
    if manifest.samples_sha256 != inverse.meta.dataset.samples_sha256 {
        return Err(ModelError::mismatch(
            "data",
            "the tandem trains on the inverse model's own dataset, to share its split",
        ));
    }
    let target = inverse.meta.schema.target;
    let schema = FeatureSchema::for_role(Role::Inverse, map, target);
    let by_index: std::collections::BTreeMap<usize, Query> = samples
        .iter()
        .filter(|s| s.usable)
        .filter_map(|s| Some((s.index, schema.query_of(s)?)))
        .collect();
    let split = inverse.meta.split.clone();
    let (base_train, val, test) = split_rows(&by_index, &split)?;
    let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed ^ 0x7A4D_E300);
    let desired_pool: Vec<Real> = base_train.iter().map(Query::desired).collect();
    let mut train = base_train.clone();
    for _ in 0..cfg.resampled_copies {
        for q in &base_train {
            let mut q = q.clone();
            let d = desired_pool[rng.random_range(0..desired_pool.len())];
            match &mut q {
                Query::Preshape { desired, .. } | Query::Approach { desired, .. } => *desired = d,
            }
            train.push(q);
        }
    }
    let encoded: Vec<Vec<f32>> = base_train
        .iter()
        .map(|q| {
            schema
                .input_values(q)
                .map(|v| FeatureSchema::encode(&schema.inputs, &v))
        })
        .collect::<Result<_, _>>()?;
    let input_norm = Standardiser::fit(&encoded);
    let free = Free::of(surrogate, &base_train[0])?;
    let mlp = MlpConfig {
        inputs: schema.input_width(),
        outputs: 4,
        hidden: cfg.hidden.clone(),
        activation: cfg.activation,
    };
    let device = Device::flex().autodiff();
    let plain = Device::flex();
    let val_x = inputs(&schema, &input_norm, &val, &plain)?;
    let val_objective =
        Objective::new(surrogate, &val, &free, cfg.disagreement_weight, 0.0, &plain)?;
    let fitted = fit_through_surrogate(
        mlp.init(cfg.seed, &device),
        cfg,
        train.len(),
        &|model, batch| {
            let qs: Vec<Query> = batch.iter().map(|&k| train[k].clone()).collect();
            let x = inputs(&schema, &input_norm, &qs, &device)?;
            let objective =
                Objective::new(surrogate, &qs, &free, cfg.disagreement_weight, 0.0, &device)?;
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
    let (best, best_epoch, curve) = (fitted.best, fitted.best_epoch, fitted.curve);
    let started = fitted.started;
    // Held-out surrogate miss of the best weights.
    let (median, p95) = if test.is_empty() {
        (Real::NAN, Real::NAN)
    } else {
        let x = inputs(&schema, &input_norm, &test, &plain)?;
        let obj = Objective::new(surrogate, &test, &free, 0.0, 0.0, &plain)?;
        let mean: Vec<f32> = obj
            .score(unit(&best, x))
            .mean
            .into_data()
            .iter::<f32>()
            .collect();
        let miss: Vec<Real> = test
            .iter()
            .zip(&mean)
            .map(|(q, m)| (*m as Real - q.desired()).abs())
            .collect();
        (quantile(miss.clone(), 0.5), quantile(miss, 0.95))
    };
    std::fs::create_dir_all(out).map_err(|e| ModelError::io(out, e))?;
    let weights_sha256 = save_weights(&best, &out.join(WEIGHTS_FILE))?;
    let meta = TandemMeta {
        version: TANDEM_VERSION,
        name: out
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "tandem".into()),
        command: command.to_string(),
        map,
        target,
        schema,
        input_norm,
        model: mlp,
        config: cfg.clone(),
        free_lo: free.lo,
        free_hi: free.hi,
        surrogate: surrogate_name.to_string(),
        surrogate_weights_sha256: member_weights(surrogate),
        inverse: inverse.meta.name.clone(),
        dataset_samples_sha256: manifest.samples_sha256.clone(),
        split,
        curve,
        best_epoch,
        test_median_surrogate_miss: median,
        test_p95_surrogate_miss: p95,
        training_wall_time_s: started.elapsed().as_secs_f64(),
        weights_sha256,
    };
    write_json(&out.join(TANDEM_FILE), &meta)?;
    Tandem::load(out)
}

impl Tandem {
    /// Loads a tandem, checking the weights' sha256 and shape against its meta.
    pub fn load(dir: &Path) -> Result<Tandem, ModelError> {
        let path = dir.join(TANDEM_FILE);
        let meta: TandemMeta = read_json(&path)?;
        if meta.version != TANDEM_VERSION {
            return Err(ModelError::mismatch(
                "tandem",
                format!("version {} is not {TANDEM_VERSION}", meta.version),
            ));
        }
        let expected = FeatureSchema::for_role(Role::Inverse, meta.map, meta.target);
        if meta.schema != expected || meta.input_norm.width() != expected.input_width() {
            return Err(ModelError::mismatch(
                "tandem",
                format!(
                    "{} has another input schema than this build's",
                    path.display()
                ),
            ));
        }
        let model = load_weights(
            &meta.model,
            &dir.join(WEIGHTS_FILE),
            Some(&meta.weights_sha256),
            &Device::flex(),
        )?;
        Ok(Tandem { meta, model })
    }

    /// Whether `ens` is the surrogate this tandem was trained through.
    pub fn trained_through(&self, ens: &Ensemble) -> bool {
        member_weights(ens) == self.meta.surrogate_weights_sha256
    }

    /// The tandem's answer to `q` for the hand `template`, scored by the surrogate `ens`.
    pub fn answer(
        &self,
        ens: &Ensemble,
        q: &Query,
        template: &HandSpec,
    ) -> Result<Candidate, ModelError> {
        if q.map() != self.meta.map {
            return Err(ModelError::invalid(
                "map",
                format!(
                    "the tandem answers the {} map, the query is for the {} map",
                    self.meta.map.name(),
                    q.map().name()
                ),
            ));
        }
        let device = Device::flex();
        let x = inputs(
            &self.meta.schema,
            &self.meta.input_norm,
            std::slice::from_ref(q),
            &device,
        )?;
        let u: Vec<f32> = unit(&self.model, x).into_data().iter::<f32>().collect();
        let u: [f64; 4] = std::array::from_fn(|k| u[k] as f64);
        candidate_at(ens, q, template, &free_of(&self.meta), &u, Source::Tandem)
    }
}
