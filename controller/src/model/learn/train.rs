//! `preshape train`: Adam on mini-batches of standardised rows, a seeded split into training,
//! validation and test samples, early stopping on the validation loss (the best epoch's weights
//! are kept), and the learning rate halved when the validation loss stalls.
//!
//! Repeatable: weights come from the seed, each epoch's batch order from `(seed, epoch)`, and
//! after every epoch the run's state (weights, Adam's moments, curve, best weights) is saved
//! under `resume/`, so that a run killed at any point and started again with the same command
//! ends with the weights an uninterrupted run gives.

use super::checkpoint::{
    load_weights, save_weights, Checkpoint, DatasetRef, Meta, Split, TestMetrics,
    CHECKPOINT_VERSION, META_FILE,
};
use super::config::{EpochRecord, TrainConfig};
use super::mlp::{Mlp, MlpConfig};
use super::normalise::Standardiser;
use super::schema::{Encoding, FeatureSchema, Target};
use crate::dataset::{read_dataset, Manifest, Sample};
use crate::model::error::ModelError;
use burn::module::Module;
use burn::optim::decay::WeightDecayConfig;
use burn::optim::{AdamConfig, GradientsParams, ModuleOptimizer};
use burn::tensor::{Device, Tensor, TensorData};
use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use sim::scene::spec::HandSpec;
use sim::units::Real;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

pub struct TrainOptions {
    pub data: PathBuf,
    pub out: PathBuf,
    pub config: TrainConfig,
    /// The command line, recorded in the checkpoint.
    pub command: String,
    /// Stop after this many epochs of this call (tests use it to interrupt a run).
    pub stop_after_epochs: Option<usize>,
    /// Set from another thread to stop after the epoch in flight (a cancelled job); the
    /// same call resumes.
    pub cancel: Option<Arc<AtomicBool>>,
}

/// How a call to [`train`] ended.
#[derive(Debug)]
pub enum TrainOutcome {
    Finished(Box<Meta>),
    /// Stopped by `stop_after_epochs`; the same call again resumes.
    Interrupted {
        epochs_done: usize,
    },
}

/// Per-epoch progress: the epoch just finished and the epoch limit.
pub type EpochProgress<'a> = &'a dyn Fn(&EpochRecord, usize);

/// The rows of one map's dataset: standardisable network columns per usable sample.
pub struct Rows {
    pub index: Vec<usize>,
    pub x: Vec<Vec<f32>>,
    pub y: Vec<Vec<f32>>,
    /// Physical inputs (for the training ranges) and outputs (for the test errors).
    pub inputs: Vec<Vec<Real>>,
    pub outputs: Vec<Vec<Real>>,
}

impl Rows {
    pub fn of(schema: &FeatureSchema, samples: &[Sample]) -> Rows {
        let mut rows = Rows {
            index: Vec::new(),
            x: Vec::new(),
            y: Vec::new(),
            inputs: Vec::new(),
            outputs: Vec::new(),
        };
        for s in samples.iter().filter(|s| s.usable) {
            let Some((inputs, outputs)) = schema.row_of(s) else {
                continue;
            };
            rows.index.push(s.index);
            rows.x.push(FeatureSchema::encode(&schema.inputs, &inputs));
            rows.y
                .push(FeatureSchema::encode(&schema.outputs, &outputs));
            rows.inputs.push(inputs);
            rows.outputs.push(outputs);
        }
        rows
    }
    fn pick(&self, positions: &[usize]) -> (Vec<Vec<f32>>, Vec<Vec<f32>>) {
        (
            positions.iter().map(|&p| self.x[p].clone()).collect(),
            positions.iter().map(|&p| self.y[p].clone()).collect(),
        )
    }
}

/// The fingers every sample of a 3D dataset shares, joints cleared; an error if they differ,
/// or if the configuration asks for what 3D models do not learn yet.
fn dataset_fingers_3d(
    cfg: &TrainConfig,
    samples: &[Sample],
) -> Result<Vec<sim::scene::spec3d::Finger3dSpec>, ModelError> {
    if cfg.target != Target::MeanMoment {
        return Err(ModelError::invalid(
            "target",
            "a 3D dataset trains the mean moment vector: --target mean_moment",
        ));
    }
    let cleared = |s: &Sample| {
        let mut f = s.scene_3d.as_ref()?.hand.as_ref()?.fingers.clone()?;
        for finger in f.iter_mut() {
            finger.joints_deg = [0.0; 2];
        }
        Some(f)
    };
    let mut hands = samples.iter().filter(|s| s.usable).filter_map(cleared);
    let first = hands
        .next()
        .ok_or_else(|| ModelError::invalid("data", "the dataset has no usable sample"))?;
    if !hands.all(|h| h == first) {
        return Err(ModelError::mismatch(
            "data",
            "the samples use more than one hand geometry; a model is trained for one hand",
        ));
    }
    Ok(first)
}

/// The hand every sample of a dataset shares, pose cleared; an error if they differ.
fn dataset_hand(samples: &[Sample]) -> Result<HandSpec, ModelError> {
    let mut hands = samples
        .iter()
        .filter(|s| s.usable)
        .filter_map(|s| s.scene.as_ref()?.hand.as_ref());
    let first = hands
        .next()
        .ok_or_else(|| ModelError::invalid("data", "the dataset has no usable sample"))?;
    let same = |h: &HandSpec| {
        h.links == first.links
            && h.thickness == first.thickness
            && h.palm.width == first.palm.width
            && h.palm.speed == first.palm.speed
            && h.joint_speeds_rad_s == first.joint_speeds_rad_s
            && h.start_ramp_s == first.start_ramp_s
    };
    if !hands.all(|h| same(h)) {
        return Err(ModelError::mismatch(
            "data",
            "the samples use more than one hand geometry; a model is trained for one hand",
        ));
    }
    let mut hand = first.clone();
    hand.palm.position = [0.0, 0.0];
    hand.palm.approach_deg = -90.0;
    hand.joints_deg = [0.0; 4];
    Ok(hand)
}

/// The batch order of one epoch: a shuffle of `0..n` seeded by `(seed, epoch)`, so that a
/// resumed run sees the batches an uninterrupted one would.
pub(crate) fn epoch_order(n: usize, seed: u64, epoch: usize) -> Vec<usize> {
    let mut order: Vec<usize> = (0..n).collect();
    order.shuffle(&mut ChaCha8Rng::seed_from_u64(
        seed.wrapping_mul(0x9E37_79B9).wrapping_add(epoch as u64),
    ));
    order
}

/// Seeded split of row positions into (train, validation, test).
fn split(n: usize, cfg: &TrainConfig) -> (Vec<usize>, Vec<usize>, Vec<usize>) {
    let mut order: Vec<usize> = (0..n).collect();
    let seed = cfg.split_seed.unwrap_or(cfg.seed);
    order.shuffle(&mut ChaCha8Rng::seed_from_u64(seed ^ 0x5EED_5EED));
    let n_test = (n as f64 * cfg.test_share).round() as usize;
    let n_val = ((n as f64 * cfg.validation_share).round() as usize).max(1);
    let test = order[..n_test].to_vec();
    let val = order[n_test..n_test + n_val].to_vec();
    let rest = &order[n_test + n_val..];
    let n_train = ((rest.len() as f64 * cfg.train_share).round() as usize)
        .max(1)
        .min(rest.len());
    let train = rest[..n_train].to_vec();
    (train, val, test)
}

fn tensor(rows: &[Vec<f32>], device: &Device) -> Tensor<2> {
    let width = rows.first().map_or(0, Vec::len);
    let flat: Vec<f32> = rows.iter().flatten().copied().collect();
    Tensor::from_data(TensorData::new(flat, [rows.len(), width]), device)
}

fn scalar(t: Tensor<1>) -> f64 {
    t.into_data().iter::<f32>().next().unwrap_or(f32::NAN) as f64
}

/// Mean squared error of `model` on standardised rows, without gradients.
fn mse(model: &Mlp, x: &[Vec<f32>], y: &[Vec<f32>], device: &Device) -> f64 {
    if x.is_empty() {
        return f64::NAN;
    }
    let d = model.forward(tensor(x, device)) - tensor(y, device);
    scalar((d.clone() * d).mean())
}

/// The state of a run in progress, saved after every epoch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct ResumeState {
    config: TrainConfig,
    samples_sha256: String,
    epochs_done: usize,
    learning_rate: f64,
    best_validation: f64,
    best_epoch: usize,
    epochs_since_best: usize,
    since_lr_change: usize,
    curve: Vec<EpochRecord>,
    wall_time_s: f64,
}

const RESUME_DIR: &str = "resume";

/// The resume file `name` (model, best, optimizer) saved after `epoch` epochs. Each epoch's
/// files get their own names, and `state.json`, renamed into place after them, names the epoch
/// whose files are complete: a kill while they are written leaves the last epoch's set whole
/// (with one name per file, a kill between the weights and `state.json` resumed new weights with
/// the old state, and the resumed curve parted from the uninterrupted one).
fn resume_file(dir: &Path, name: &str, epoch: usize) -> PathBuf {
    dir.join(format!("{name}-{epoch}.bpk"))
}

/// The resume file to load: [`resume_file`], or the single name an earlier version saved each
/// file under when a run it interrupted left only that.
fn saved_resume_file(dir: &Path, name: &str, epoch: usize) -> PathBuf {
    let numbered = resume_file(dir, name, epoch);
    let unnumbered = dir.join(format!("{name}.bpk"));
    if !numbered.exists() && unnumbered.exists() {
        unnumbered
    } else {
        numbered
    }
}

/// The files of one epoch's resume set.
const RESUME_FILES: [&str; 3] = ["model", "best", "optimizer"];

/// Trains (or resumes training) a model for the dataset in `opts.data` into `opts.out`.
pub fn train(opts: &TrainOptions, progress: EpochProgress) -> Result<TrainOutcome, ModelError> {
    let cfg = &opts.config;
    cfg.check()?;
    if opts.out.join(META_FILE).exists() {
        return Err(ModelError::invalid(
            "out",
            format!(
                "{} already holds a trained checkpoint; choose another --out",
                opts.out.display()
            ),
        ));
    }
    let (manifest, samples) = read_dataset(&opts.data)?;
    let fingers_3d = match manifest.ranges_3d {
        Some(_) => Some(dataset_fingers_3d(cfg, &samples)?),
        None if cfg.target == Target::MeanMoment => {
            return Err(ModelError::invalid(
                "target",
                "mean_moment is the 3D datasets' moment vector; a 2D dataset trains mean_moment_z, moment_z or angular_impulse_z",
            ))
        }
        None => None,
    };
    let schema = match &fingers_3d {
        Some(fingers) => {
            let names: Vec<String> = fingers.iter().map(|f| f.name.clone()).collect();
            FeatureSchema::for_role_3d(cfg.role, manifest.map, &names)
        }
        None => FeatureSchema::for_role(cfg.role, manifest.map, cfg.target),
    };
    let rows = Rows::of(&schema, &samples);
    if rows.x.len() < 20 {
        return Err(ModelError::invalid(
            "data",
            format!(
                "{} usable samples; training needs at least 20",
                rows.x.len()
            ),
        ));
    }
    let hand = match fingers_3d {
        Some(_) => HandSpec::default(),
        None => dataset_hand(&samples)?,
    };
    let (train_pos, val_pos, test_pos) = split(rows.x.len(), cfg);
    let (train_x, train_y) = rows.pick(&train_pos);
    let input_norm = Standardiser::fit(&train_x);
    let output_norm = Standardiser::fit(&train_y);
    let norm = |rows: Vec<Vec<f32>>, s: &Standardiser| -> Vec<Vec<f32>> {
        rows.iter().map(|r| s.apply(r)).collect()
    };
    let train_x = norm(train_x, &input_norm);
    let train_y = norm(train_y, &output_norm);
    let (val_x, val_y) = rows.pick(&val_pos);
    let (val_x, val_y) = (norm(val_x, &input_norm), norm(val_y, &output_norm));

    let mlp = MlpConfig {
        inputs: schema.input_width(),
        outputs: schema.output_width(),
        hidden: cfg.hidden.clone(),
        activation: cfg.activation,
    };
    let device = Device::flex().autodiff();
    let plain = Device::flex();
    let resume_dir = opts.out.join(RESUME_DIR);
    std::fs::create_dir_all(&resume_dir).map_err(|e| ModelError::io(&resume_dir, e))?;
    let state_path = resume_dir.join("state.json");
    let fresh_optimizer = || -> ModuleOptimizer {
        AdamConfig::new()
            .with_weight_decay(Some(WeightDecayConfig::new(cfg.weight_decay as f32)))
            .init()
    };
    let (mut model, mut optim, mut best, mut state) = if state_path.exists() {
        let text =
            std::fs::read_to_string(&state_path).map_err(|e| ModelError::io(&state_path, e))?;
        let state: ResumeState = serde_json::from_str(&text)
            .map_err(|e| ModelError::corrupt(&state_path, e.to_string()))?;
        if state.config != *cfg || state.samples_sha256 != manifest.samples_sha256 {
            return Err(ModelError::mismatch(
                "out",
                format!(
                    "{} holds an interrupted run with another configuration or dataset; choose another --out",
                    opts.out.display()
                ),
            ));
        }
        let at = |name| saved_resume_file(&resume_dir, name, state.epochs_done);
        let model = load_weights(&mlp, &at("model"), None, &device)?;
        let best = load_weights(&mlp, &at("best"), None, &plain)?;
        let opt_path = at("optimizer");
        let optim = fresh_optimizer()
            .load(&opt_path)
            .map_err(|e| ModelError::corrupt(&opt_path, e.to_string()))?;
        (model, optim, best, state)
    } else {
        let model = mlp.init(cfg.seed, &device);
        let best = model.valid();
        let state = ResumeState {
            config: cfg.clone(),
            samples_sha256: manifest.samples_sha256.clone(),
            epochs_done: 0,
            learning_rate: cfg.learning_rate,
            best_validation: f64::INFINITY,
            best_epoch: 0,
            epochs_since_best: 0,
            since_lr_change: 0,
            curve: Vec::new(),
            wall_time_s: 0.0,
        };
        (model, fresh_optimizer(), best, state)
    };

    let started = Instant::now();
    let wall_before = state.wall_time_s;
    let mut epochs_this_call = 0;
    let mut stop_reason = String::from("max_epochs reached");
    while state.epochs_done < cfg.max_epochs {
        if state.epochs_since_best >= cfg.patience {
            stop_reason = format!(
                "early stop: no better validation loss for {} epochs",
                cfg.patience
            );
            break;
        }
        let cancelled = opts
            .cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::Relaxed));
        if cancelled || opts.stop_after_epochs == Some(epochs_this_call) {
            return Ok(TrainOutcome::Interrupted {
                epochs_done: state.epochs_done,
            });
        }
        let epoch = state.epochs_done + 1;
        let order = epoch_order(train_x.len(), cfg.seed, epoch);
        let mut loss_sum = 0.0;
        for batch in order.chunks(cfg.batch_size) {
            let bx: Vec<Vec<f32>> = batch.iter().map(|&k| train_x[k].clone()).collect();
            let by: Vec<Vec<f32>> = batch.iter().map(|&k| train_y[k].clone()).collect();
            let d = model.forward(tensor(&bx, &device)) - tensor(&by, &device);
            let loss = (d.clone() * d).mean();
            let grads = GradientsParams::from_grads(loss.backward(), &model);
            loss_sum += scalar(loss.detach()) * batch.len() as f64;
            model = optim.step(state.learning_rate, model, grads);
        }
        let train_loss = loss_sum / train_x.len() as f64;
        let current = model.valid();
        let validation_loss = mse(&current, &val_x, &val_y, &plain);
        if !(train_loss.is_finite() && validation_loss.is_finite()) {
            return Err(ModelError::invalid(
                "learning_rate",
                format!("the loss became non-finite at epoch {epoch}; lower the learning rate"),
            ));
        }
        state.epochs_done = epoch;
        if validation_loss < state.best_validation {
            state.best_validation = validation_loss;
            state.best_epoch = epoch;
            state.epochs_since_best = 0;
            state.since_lr_change = 0;
            best = current;
        } else {
            state.epochs_since_best += 1;
            state.since_lr_change += 1;
            if state.since_lr_change >= cfg.lr_patience {
                state.learning_rate *= 0.5;
                state.since_lr_change = 0;
            }
        }
        let record = EpochRecord {
            epoch,
            train_loss,
            validation_loss,
            learning_rate: state.learning_rate,
            wall_time_s: wall_before + started.elapsed().as_secs_f64(),
        };
        state.wall_time_s = record.wall_time_s;
        state.curve.push(record.clone());
        let at = |name| resume_file(&resume_dir, name, epoch);
        save_weights(&model.valid(), &at("model"))?;
        save_weights(&best, &at("best"))?;
        let opt_path = at("optimizer");
        optim
            .save(&opt_path)
            .map_err(|e| ModelError::corrupt(&opt_path, e.to_string()))?;
        let json = serde_json::to_vec_pretty(&state)
            .map_err(|e| ModelError::invalid("state", e.to_string()))?;
        let tmp = state_path.with_extension("tmp");
        std::fs::write(&tmp, json).map_err(|e| ModelError::io(&tmp, e))?;
        std::fs::rename(&tmp, &state_path).map_err(|e| ModelError::io(&state_path, e))?;
        // The previous epoch's set is no longer named by the state (absent after a resume from
        // an earlier version's files, which the end of the run removes with the directory).
        for name in RESUME_FILES {
            let _ = std::fs::remove_file(resume_file(&resume_dir, name, epoch - 1));
        }
        progress(&record, cfg.max_epochs);
        epochs_this_call += 1;
    }
    if state.epochs_since_best >= cfg.patience {
        stop_reason = format!(
            "early stop: no better validation loss for {} epochs",
            cfg.patience
        );
    }

    let (test_x, test_y) = rows.pick(&test_pos);
    let test_truth: Vec<Vec<Real>> = test_pos.iter().map(|&p| rows.outputs[p].clone()).collect();
    let test_metrics = test_metrics(
        &best,
        &schema,
        (&input_norm, &output_norm),
        &test_x,
        &test_y,
        &test_truth,
    );
    let mut input_ranges: BTreeMap<String, [Real; 2]> = BTreeMap::new();
    for &p in &train_pos {
        for (c, v) in schema.inputs.iter().zip(&rows.inputs[p]) {
            let e = input_ranges
                .entry(c.name.clone())
                .or_insert([Real::INFINITY, Real::NEG_INFINITY]);
            e[0] = e[0].min(*v);
            e[1] = e[1].max(*v);
        }
    }
    let (duration_s, min_contact_time_s) = match &manifest.ranges_3d {
        Some(r) => (r.duration_s, r.min_contact_time_s),
        None => {
            let r = manifest.design().ranges;
            (r.duration_s, r.min_contact_time_s)
        }
    };
    let indices = |pos: &[usize]| pos.iter().map(|&p| rows.index[p]).collect::<Vec<_>>();
    let mut meta = Meta {
        checkpoint_version: CHECKPOINT_VERSION,
        name: opts
            .out
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "model".into()),
        created_by: format!("preshape {}", env!("CARGO_PKG_VERSION")),
        command: opts.command.clone(),
        schema,
        model: mlp,
        train: cfg.clone(),
        seed: cfg.seed,
        input_norm,
        output_norm,
        input_ranges,
        hand,
        fingers_3d,
        duration_s,
        min_contact_time_s,
        dataset: dataset_ref(&opts.data, &manifest, rows.x.len()),
        split: Split {
            train: indices(&train_pos),
            validation: indices(&val_pos),
            test: indices(&test_pos),
        },
        curve: state.curve.clone(),
        best_epoch: state.best_epoch,
        stop_reason,
        test_metrics,
        training_wall_time_s: state.wall_time_s,
        weights_sha256: String::new(),
    };
    Checkpoint::save(&opts.out, &best, &mut meta)?;
    super::curve::write_curve(&opts.out, &meta.curve, meta.best_epoch)?;
    std::fs::remove_dir_all(&resume_dir).map_err(|e| ModelError::io(&resume_dir, e))?;
    Ok(TrainOutcome::Finished(Box::new(meta)))
}

fn dataset_ref(dir: &Path, m: &Manifest, usable: usize) -> DatasetRef {
    DatasetRef {
        path: dir.display().to_string(),
        samples_sha256: m.samples_sha256.clone(),
        generator_version: m.generator_version.clone(),
        method: m.method,
        preset: m.preset,
        usable,
    }
}

/// Loss (on encoded rows `x`, `y`) and per-output RMSE against the physical `truth` (angles
/// wrapped) of `model` on the test rows.
fn test_metrics(
    model: &Mlp,
    schema: &FeatureSchema,
    (input_norm, output_norm): (&Standardiser, &Standardiser),
    x: &[Vec<f32>],
    y: &[Vec<f32>],
    truth: &[Vec<Real>],
) -> TestMetrics {
    let device = Device::flex();
    let xs: Vec<Vec<f32>> = x.iter().map(|r| input_norm.apply(r)).collect();
    let ys: Vec<Vec<f32>> = y.iter().map(|r| output_norm.apply(r)).collect();
    let loss = mse(model, &xs, &ys, &device);
    let mut rmse = BTreeMap::new();
    let mut r2 = BTreeMap::new();
    if !xs.is_empty() {
        let pred = model.forward(tensor(&xs, &device)).into_data();
        let pred: Vec<f32> = pred.iter::<f32>().collect();
        let w = schema.output_width();
        let mut sums = vec![0.0; schema.outputs.len()];
        for (k, t) in truth.iter().enumerate() {
            let p = output_norm.invert(&pred[k * w..(k + 1) * w]);
            let p = FeatureSchema::decode(&schema.outputs, &p);
            for (j, c) in schema.outputs.iter().enumerate() {
                let mut e = p[j] - t[j];
                if c.encoding == Encoding::Angle {
                    e = (e + 180.0).rem_euclid(360.0) - 180.0;
                }
                sums[j] += e * e / y.len() as f64;
            }
        }
        for (j, (c, s)) in schema.outputs.iter().zip(sums).enumerate() {
            rmse.insert(c.name.clone(), s.sqrt());
            let spread = spread_of(truth.iter().map(|t| t[j]), c.encoding == Encoding::Angle);
            if spread > 0.0 {
                r2.insert(c.name.clone(), 1.0 - s / spread);
            }
        }
    }
    TestMetrics { loss, rmse, r2 }
}

/// The mean squared deviation of `values` about their mean (about their circular mean, with
/// wrapped deviations, for angles in degrees).
fn spread_of(values: impl Iterator<Item = Real> + Clone, angle: bool) -> Real {
    let n = values.clone().count().max(1) as Real;
    if angle {
        let (s, c) = values.clone().fold((0.0, 0.0), |(s, c), v: Real| {
            (s + v.to_radians().sin(), c + v.to_radians().cos())
        });
        let mean = s.atan2(c).to_degrees();
        values
            .map(|v| ((v - mean + 180.0).rem_euclid(360.0) - 180.0).powi(2))
            .sum::<Real>()
            / n
    } else {
        let mean = values.clone().sum::<Real>() / n;
        values.map(|v| (v - mean).powi(2)).sum::<Real>() / n
    }
}

#[cfg(test)]
mod tests {
    use super::spread_of;

    /// The spread R^2 is measured against: plain variance, and for angles the wrapped
    /// deviations about the circular mean (179 and -179 degrees are 2 degrees apart).
    #[test]
    fn spread_is_the_variance_and_wraps_angles() {
        let plain = [1.0, 2.0, 3.0, 4.0];
        assert!((spread_of(plain.iter().copied(), false) - 1.25).abs() < 1e-12);
        let angles = [179.0, -179.0];
        assert!((spread_of(angles.iter().copied(), true) - 1.0).abs() < 1e-9);
        assert!(spread_of([5.0, 5.0].iter().copied(), false).abs() < 1e-12);
    }
}
