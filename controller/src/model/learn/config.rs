//! What a training run is asked for, and what each of its epochs records: the parts of a
//! training that its checkpoint keeps.

use super::mlp::Activation;
use super::schema::{Role, Target};
use crate::model::error::ModelError;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainConfig {
    pub hidden: Vec<usize>,
    pub activation: Activation,
    pub learning_rate: f64,
    pub batch_size: usize,
    pub max_epochs: usize,
    /// Stop after this many epochs without a better validation loss.
    pub patience: usize,
    /// Halve the learning rate after this many epochs without improvement.
    pub lr_patience: usize,
    pub weight_decay: f64,
    pub validation_share: f64,
    pub test_share: f64,
    pub seed: u64,
    pub target: Target,
    /// An inverse map, or a forward surrogate of the simulator.
    #[serde(default)]
    pub role: Role,
    /// Seed of the train/validation/test split when it differs from `seed`: the members of a
    /// surrogate ensemble share the inverse model's split, so that its test targets stay
    /// unseen by every network that answers them.
    #[serde(default)]
    pub split_seed: Option<u64>,
    /// Share of the training rows used, the first of them in the split's order; validation and
    /// test rows stay the same, so runs at several shares form a learning curve.
    #[serde(default = "all_rows")]
    pub train_share: f64,
}

fn all_rows() -> f64 {
    1.0
}

impl Default for TrainConfig {
    fn default() -> Self {
        TrainConfig {
            // Chosen by validation loss over a small sweep (docs/controller.md).
            hidden: vec![64, 64, 64],
            activation: Activation::Tanh,
            learning_rate: 1e-3,
            batch_size: 64,
            max_epochs: 600,
            patience: 80,
            lr_patience: 25,
            weight_decay: 1e-5,
            validation_share: 0.15,
            test_share: 0.15,
            seed: 2026,
            target: Target::MeanMomentZ,
            role: Role::Inverse,
            split_seed: None,
            train_share: 1.0,
        }
    }
}

impl TrainConfig {
    pub fn check(&self) -> Result<(), ModelError> {
        let bad = |f: &str, r: &str| Err(ModelError::invalid(f, r));
        if self.hidden.is_empty() || self.hidden.contains(&0) {
            return bad(
                "hidden",
                "needs at least one hidden layer, each wider than 0",
            );
        }
        if !(self.learning_rate > 0.0 && self.learning_rate < 1.0) {
            return bad("learning_rate", "must lie in (0, 1)");
        }
        if self.batch_size == 0 {
            return bad("batch_size", "must be at least 1");
        }
        if self.max_epochs == 0 {
            return bad("max_epochs", "must be at least 1");
        }
        if !(0.0..1.0).contains(&self.weight_decay) {
            return bad("weight_decay", "must lie in [0, 1)");
        }
        let shares_ok = self.validation_share > 0.0
            && self.test_share >= 0.0
            && self.validation_share + self.test_share < 0.9;
        if !shares_ok {
            return bad(
                "validation_share",
                "validation must be > 0 and validation + test below 0.9",
            );
        }
        if !(self.train_share > 0.0 && self.train_share <= 1.0) {
            return bad("train_share", "must lie in (0, 1]");
        }
        Ok(())
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpochRecord {
    pub epoch: usize,
    pub train_loss: f64,
    pub validation_loss: f64,
    pub learning_rate: f64,
    pub wall_time_s: f64,
}
