//! The bodies the service answers with outside the recommendations (`recommend.rs`): jobs,
//! models, health and readiness, and a simulation's result. Each is a type, so that
//! `/openapi.json` is derived from what the handlers really send (see `openapi.rs`).

use super::db::JobRow;
use super::job_types::{JobRequest, JobState};
use schemars::JsonSchema;
use serde::Serialize;

/// A job: its request as accepted (defaults filled in), where it is and what it made.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct JobView {
    pub id: i64,
    /// `generate` or `train`.
    pub kind: String,
    pub state: JobState,
    /// The request as accepted, every default filled in.
    #[schemars(with = "JobRequest")]
    pub params: serde_json::Value,
    pub progress: Progress,
    /// Why a job failed or was cancelled, when it did.
    pub message: Option<String>,
    /// What a finished job made: a generation's `{dataset, samples, counts}`, a training's
    /// `{model, map, activated, test_metrics, epochs}`; null until then.
    pub result: Option<serde_json::Value>,
    /// When the job was accepted and last changed (RFC 3339, UTC).
    pub created: String,
    pub updated: String,
}

/// Samples simulated (generation) or epochs run (training), of how many.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct Progress {
    pub done: u64,
    pub total: u64,
}

impl From<&JobRow> for JobView {
    fn from(j: &JobRow) -> JobView {
        JobView {
            id: j.id,
            kind: j.kind.clone(),
            state: j.state,
            params: j.params.clone(),
            progress: Progress {
                done: j.done,
                total: j.total,
            },
            message: j.message.clone(),
            result: j.result.clone(),
            created: j.created.clone(),
            updated: j.updated.clone(),
        }
    }
}

/// `GET /v1/jobs`: every job, oldest first.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct JobList {
    pub jobs: Vec<JobView>,
}

/// A checkpoint in the registry.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct ModelView {
    pub name: String,
    /// `preshape` or `approach`: the inverse map it answers.
    pub map: String,
    /// Whether it is its map's active model.
    pub active: bool,
    /// The first 12 hex digits of its weights' SHA-256; null when it cannot be loaded.
    pub version: Option<String>,
    /// The quantity its targets are (`mean_moment_z`).
    pub target: Option<String>,
    /// The dataset it was trained on.
    pub dataset: Option<String>,
    /// Its errors on the held-out split of that dataset.
    pub test_metrics: Option<controller::model::TestMetrics>,
    /// The summary of its committed `evaluation.json`, when it has one.
    pub evaluation: Option<serde_json::Value>,
    /// Whether its checkpoint files load.
    pub loadable: bool,
}

/// `GET /v1/models`.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct ModelList {
    pub models: Vec<ModelView>,
}

/// `POST /v1/models/{name}/activate`: the model now active for its map.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct Activated {
    pub name: String,
    pub version: String,
    pub map: String,
    pub active: bool,
}

/// `GET /healthz`.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct Health {
    /// Always `ok`.
    pub status: String,
}

/// `GET /readyz`: ready once a model of either map is loaded.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct Readiness {
    pub ready: bool,
    /// The maps with an active model.
    pub models_loaded: Vec<String>,
}

/// `POST /v1/simulate`'s body: a 2D scene (contract section 2) or, since 0.4.9, a 3D one
/// (section 2a, `"dimension": 3`). The OpenAPI document's schema only (since 0.4.11; it named
/// the 2D scene alone before): the handler tells them apart by `dimension`.
#[derive(JsonSchema)]
#[schemars(untagged)]
#[allow(dead_code)]
pub enum SimulateBody {
    Planar(sim::scene::SceneSpec),
    Volumetric(sim::scene::Scene3dSpec),
}

/// `POST /v1/simulate`'s answer: a 2D scene's result (contract section 3) or, since 0.4.9, a 3D
/// scene's (section 3a, `"dimension": 3`).
#[derive(Debug, Clone, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum SimulateAnswer {
    Planar(Simulated),
    Volumetric(Simulated3d),
}

/// `POST /v1/simulate` on a 3D scene: its result (contract section 3a), with the speed on two
/// slices through the object when `?picture=speed` asked for it.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct Simulated3d {
    #[serde(flatten)]
    pub result: sim::Grid3dResult,
    /// The speed at the end on the planes through the object normal to z and to x, a base64
    /// PNG.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub picture_png: Option<String>,
}

/// `POST /v1/simulate`: the result (contract section 3), with the picture when one was asked.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct Simulated {
    #[serde(flatten)]
    pub result: sim::result::SimResult,
    /// The state at the end, coloured by the `picture` field asked for, as a base64 PNG.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub picture_png: Option<String>,
}
