//! A checkpoint directory: `model.bpk` (burn's burnpack record of the weights) and `meta.json`
//! (everything needed to use and audit them), plus the training curve as `curve.csv` and
//! `curve.png`. The meta file holds the weights' sha256 and is written last, so a checkpoint
//! whose weights were changed, truncated or never finished is detected before anything of it
//! is loaded.

use super::config::{EpochRecord, TrainConfig};
use super::mlp::{Mlp, MlpConfig};
use super::normalise::Standardiser;
use super::schema::FeatureSchema;
use crate::dataset::sha256_hex;
use crate::model::error::ModelError;
use burn::module::Module;
use burn::tensor::{Device, Tensor, TensorData};
use serde::{Deserialize, Serialize};
use sim::scene::spec::HandSpec;
use sim::scene::spec::Method;
use sim::scene::Preset;
use sim::units::Real;
use std::collections::BTreeMap;
use std::path::Path;

/// Bump when the layout of a checkpoint changes.
pub const CHECKPOINT_VERSION: u32 = 1;
pub const WEIGHTS_FILE: &str = "model.bpk";
pub const META_FILE: &str = "meta.json";

/// The dataset a model was trained on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DatasetRef {
    pub path: String,
    /// The manifest's `samples_sha256`: the identity of the samples.
    pub samples_sha256: String,
    pub generator_version: String,
    /// The fluid method of the samples (checkpoints made before the grid existed were SPH).
    #[serde(default)]
    pub method: Method,
    pub preset: Preset,
    pub usable: usize,
}

/// Which usable samples went where (dataset indices).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Split {
    pub train: Vec<usize>,
    pub validation: Vec<usize>,
    pub test: Vec<usize>,
}

/// Errors on the held-out test split, in physical units per output.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct TestMetrics {
    /// Mean squared error in standardised units (the training loss).
    pub loss: f64,
    /// Root mean square error per output (degrees or metres; angles wrapped).
    pub rmse: BTreeMap<String, f64>,
    /// Coefficient of determination per output, `1 - SSE / SST` about the test targets' own
    /// mean (angles: wrapped errors about the circular mean): the share of the held-out
    /// variance the network explains. Absent in checkpoints made before it was recorded.
    #[serde(default)]
    pub r2: BTreeMap<String, f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Meta {
    pub checkpoint_version: u32,
    /// Directory name, unless set otherwise.
    pub name: String,
    pub created_by: String,
    /// The command that trained it.
    pub command: String,
    pub schema: FeatureSchema,
    pub model: MlpConfig,
    pub train: TrainConfig,
    pub seed: u64,
    pub input_norm: Standardiser,
    pub output_norm: Standardiser,
    /// `[min, max]` of every physical input over the training split: a query outside is
    /// an extrapolation.
    pub input_ranges: BTreeMap<String, [Real; 2]>,
    /// The hand the model was trained for: geometry, joint speeds and ramp; its pose is the
    /// answer's to set. A 3D model's is the 2D default, unused: its hand is `fingers_3d`.
    pub hand: HandSpec,
    /// A 3D model's fingers (since 0.4.10): geometry and joint speeds; the joints are the
    /// answer's to set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fingers_3d: Option<Vec<sim::scene::spec3d::Finger3dSpec>>,
    /// Simulated time limit and early-contact threshold of the samples, reused to
    /// re-simulate answers the way the samples were simulated.
    pub duration_s: Real,
    pub min_contact_time_s: Real,
    pub dataset: DatasetRef,
    pub split: Split,
    pub curve: Vec<EpochRecord>,
    pub best_epoch: usize,
    pub stop_reason: String,
    pub test_metrics: TestMetrics,
    pub training_wall_time_s: f64,
    /// sha256 of `model.bpk`.
    pub weights_sha256: String,
}

/// A loaded checkpoint: its meta and its network on the plain (inference) flex device.
#[derive(Debug)]
pub struct Checkpoint {
    pub meta: Meta,
    pub model: Mlp,
}

fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), ModelError> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, bytes).map_err(|e| ModelError::io(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| ModelError::io(path, e))
}

/// Saves the weights of `model` to `path` (via a temporary file) and returns their sha256.
pub fn save_weights(model: &Mlp, path: &Path) -> Result<String, ModelError> {
    let tmp = path.with_extension("bpk.tmp");
    model
        .clone()
        .save_file(&tmp)
        .map_err(|e| ModelError::corrupt(&tmp, format!("cannot write the weights: {e}")))?;
    std::fs::rename(&tmp, path).map_err(|e| ModelError::io(path, e))?;
    let bytes = std::fs::read(path).map_err(|e| ModelError::io(path, e))?;
    Ok(sha256_hex(&bytes))
}

/// Loads weights into a network of `config`, checking their sha256 first when given.
pub fn load_weights(
    config: &MlpConfig,
    path: &Path,
    sha256: Option<&str>,
    device: &Device,
) -> Result<Mlp, ModelError> {
    let bytes = std::fs::read(path).map_err(|e| ModelError::io(path, e))?;
    if let Some(expected) = sha256 {
        let sum = sha256_hex(&bytes);
        if sum != expected {
            return Err(ModelError::corrupt(
                path,
                format!("sha256 {sum} does not match meta.json's {expected}: the weights were changed or truncated"),
            ));
        }
    }
    config.init(0, device).try_load_file(path).map_err(|e| {
        ModelError::corrupt(
            path,
            format!("the weights do not fit the model config: {e}"),
        )
    })
}

/// Writes `v` as pretty JSON to `path` through a temporary file.
pub(crate) fn write_json<T: Serialize>(path: &Path, v: &T) -> Result<(), ModelError> {
    let json = serde_json::to_vec_pretty(v)
        .map_err(|e| ModelError::invalid("json", format!("{}: {e}", path.display())))?;
    write_atomic(path, &json)
}

/// Reads a JSON file of a model directory; unreadable JSON is a corrupt model.
pub(crate) fn read_json<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T, ModelError> {
    let text = std::fs::read_to_string(path).map_err(|e| ModelError::io(path, e))?;
    serde_json::from_str(&text).map_err(|e| {
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
        ModelError::corrupt(
            path,
            format!("unreadable {}: {e}", name.unwrap_or_default()),
        )
    })
}

impl Meta {
    pub fn write(&self, dir: &Path) -> Result<(), ModelError> {
        write_json(&dir.join(META_FILE), self)
    }

    pub fn read(dir: &Path) -> Result<Meta, ModelError> {
        let path = dir.join(META_FILE);
        let meta: Meta = read_json(&path)?;
        if meta.checkpoint_version != CHECKPOINT_VERSION {
            return Err(ModelError::mismatch(
                "checkpoint_version",
                format!(
                    "{} is version {}, this preshape reads version {CHECKPOINT_VERSION}",
                    path.display(),
                    meta.checkpoint_version
                ),
            ));
        }
        let expected = match &meta.fingers_3d {
            Some(fingers) => {
                let names: Vec<String> = fingers.iter().map(|f| f.name.clone()).collect();
                FeatureSchema::for_role_3d(meta.schema.role, meta.schema.map, &names)
            }
            None => FeatureSchema::for_role(meta.schema.role, meta.schema.map, meta.schema.target),
        };
        if meta.schema != expected {
            return Err(ModelError::mismatch(
                "schema",
                format!(
                    "{}: the feature schema (version {}) is not the one this preshape builds for the {} map (version {})",
                    path.display(),
                    meta.schema.version,
                    meta.schema.map.name(),
                    expected.version
                ),
            ));
        }
        let widths_fit = meta.model.inputs == meta.schema.input_width()
            && meta.model.outputs == meta.schema.output_width()
            && meta.input_norm.width() == meta.schema.input_width()
            && meta.output_norm.width() == meta.schema.output_width();
        if !widths_fit {
            return Err(ModelError::corrupt(
                &path,
                "the model config and normalisation do not fit the feature schema",
            ));
        }
        Ok(meta)
    }
}

impl Checkpoint {
    /// The network's physical outputs for physical input rows (in the schema's columns):
    /// encoded and standardised in, decoded out.
    pub fn forward_physical(&self, rows: &[Vec<Real>], device: &Device) -> Vec<Vec<Real>> {
        let meta = &self.meta;
        let w = meta.schema.input_width();
        let flat: Vec<f32> = rows
            .iter()
            .flat_map(|r| {
                meta.input_norm
                    .apply(&FeatureSchema::encode(&meta.schema.inputs, r))
            })
            .collect();
        let x = Tensor::<2>::from_data(TensorData::new(flat, [rows.len(), w]), device);
        let out: Vec<f32> = self.model.forward(x).into_data().iter::<f32>().collect();
        let wo = meta.schema.output_width();
        (0..rows.len())
            .map(|i| {
                let physical = meta.output_norm.invert(&out[i * wo..(i + 1) * wo]);
                FeatureSchema::decode(&meta.schema.outputs, &physical)
            })
            .collect()
    }

    /// Loads and checks a checkpoint: meta readable and of this version, schema as expected,
    /// weights matching their checksum and the model config. All or nothing.
    pub fn load(dir: &Path) -> Result<Checkpoint, ModelError> {
        let meta = Meta::read(dir)?;
        let model = load_weights(
            &meta.model,
            &dir.join(WEIGHTS_FILE),
            Some(&meta.weights_sha256),
            &Device::flex(),
        )?;
        Ok(Checkpoint { meta, model })
    }

    /// Writes the weights, then the meta with their checksum.
    pub fn save(dir: &Path, model: &Mlp, meta: &mut Meta) -> Result<(), ModelError> {
        std::fs::create_dir_all(dir).map_err(|e| ModelError::io(dir, e))?;
        meta.weights_sha256 = save_weights(model, &dir.join(WEIGHTS_FILE))?;
        meta.write(dir)
    }
}
