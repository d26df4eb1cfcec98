//! The neuro-controller (thesis section 5.1): one burn MLP per inverse map, trained with Adam on
//! a dataset, saved as a checkpoint directory, answering queries and evaluated by re-simulating
//! its answers; forward surrogates, a tandem inverse, candidate search and simulator-in-the-loop
//! refinement on top.
//!
//! Two layers, importing one way: [`learn`] (what a map's networks are and how they are
//! trained and stored) and [`answer`] (how a query is answered with them and proven).

mod answer;
mod error;
mod learn;

pub use answer::correct::CorrectionReport;
pub use answer::evaluate::{
    evaluate, Comparison, EvalOptions, EvalRow, EvalSummary, Evaluation, Truth, TruthSummary,
};
pub use answer::evaluate3d::{evaluate_3d, Eval3dRow, Evaluation3d, Miss3dSummary};
pub use answer::predict::Prediction;
pub use answer::proof::{
    prove_scene, simulate_like_samples, Evaluated, Resolution, Simulate, Simulated, Stop,
    MOMENT_FLOOR,
};
pub use answer::recommend::{recommend, Mode, Models, Recommendation, Settings};
pub use answer::refine::{RefineConfig, RefineReport};
pub use answer::search::{search, Feasible, SearchConfig};
pub use answer::volumetric::{
    answer_3d, answer_3d_until, answer_approach_3d, answer_approach_3d_until, answer_mlp_3d,
    answer_mlp_approach_3d, answer_tandem_3d, answer_tandem_approach_3d, extrapolated_3d,
    extrapolated_approach_3d, search_3d, Answer3d, ApproachQuery3d, Candidate3d, FinerSteps,
    Miss3d, Proof3d, Prove3dConfig, Query3d, MOMENT_FLOOR_3D,
};
pub use error::ModelError;
pub use learn::checkpoint::{
    Checkpoint, DatasetRef, Meta, Split, TestMetrics, META_FILE, WEIGHTS_FILE,
};
pub use learn::config::{EpochRecord, TrainConfig};
pub use learn::free::forward_row;
pub use learn::mlp::{Activation, Mlp, MlpConfig};
pub use learn::normalise::Standardiser;
pub use learn::objective::{Candidate, Source};
pub use learn::schema::{Answer, Column, Encoding, FeatureSchema, Query, Role, Target};
pub use learn::surrogate::{train_ensemble, Ensemble, EnsembleMeta, ENSEMBLE_FILE};
pub use learn::tandem::{train_tandem, Tandem, TandemConfig, TandemMeta, TANDEM_FILE};
pub use learn::tandem3d::{train_tandem_3d, Tandem3d, Tandem3dMeta, TANDEM_3D_FILE};
pub use learn::train::{train, EpochProgress, TrainOptions, TrainOutcome};
