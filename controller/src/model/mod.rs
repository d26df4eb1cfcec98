//! The neuro-controller (thesis section 5.1, SPEC section 6): one burn MLP per inverse map,
//! trained with Adam on a dataset, saved as a checkpoint directory, answering queries and
//! evaluated by re-simulating its answers; forward surrogates, a tandem inverse, candidate
//! search and simulator-in-the-loop refinement on top (issue 8).

mod checkpoint;
mod curve;
mod error;
mod evaluate;
mod mlp;
mod normalise;
mod predict;
mod recommend;
mod refine;
mod schema;
mod search;
mod surrogate;
mod tandem;
mod train;

pub use checkpoint::{Checkpoint, DatasetRef, Meta, Split, TestMetrics, META_FILE, WEIGHTS_FILE};
pub use error::ModelError;
pub use evaluate::{
    evaluate, Comparison, EvalOptions, EvalRow, EvalSummary, Evaluation, MOMENT_FLOOR,
};
pub use mlp::{Activation, Mlp, MlpConfig};
pub use normalise::Standardiser;
pub use predict::Prediction;
pub use recommend::{
    recommend, simulate_like_samples, Evaluated, Mode, Models, Recommendation, Settings, Simulate,
    Simulated,
};
pub use refine::{RefineConfig, RefineReport};
pub use schema::{Answer, Column, Encoding, FeatureSchema, Query, Role, Target};
pub use search::{forward_row, search, Candidate, Feasible, SearchConfig};
pub use surrogate::{train_ensemble, Ensemble, EnsembleMeta, ENSEMBLE_FILE};
pub use tandem::{train_tandem, Tandem, TandemConfig, TandemMeta, TANDEM_FILE};
pub use train::{train, EpochProgress, EpochRecord, TrainConfig, TrainOptions, TrainOutcome};
