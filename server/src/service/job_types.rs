//! What a job is: the typed body of `POST /v1/jobs` (one variant per kind of job, with the
//! defaults filled in when it is accepted) and the states a job moves through.

use super::problem::{parse_value, Problem};
use controller::dataset::{MapKind, DATASET_METHOD};
use controller::model::TrainConfig;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use sim::scene::spec::Method;
use sim::scene::Preset;

/// `POST /v1/jobs` body, told apart by its `kind`; stored with the job as accepted, defaults
/// filled in, so that a job resumed after a restart runs exactly what was asked.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum JobRequest {
    #[schemars(title = "GenerateJob")]
    Generate(GenerateJob),
    #[schemars(title = "TrainJob")]
    Train(TrainJob),
}

/// Generates a dataset of `samples` scenes of `map`'s design (`seed`), simulated with `method`
/// at `preset`, into the data directory's `datasets/NAME`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GenerateJob {
    /// The dataset's name: letters, digits, `.`, `_` and `-`, starting with a letter or digit.
    #[schemars(regex(pattern = r"^[A-Za-z0-9][A-Za-z0-9._-]{0,63}$"))]
    pub name: String,
    pub map: MapKind,
    #[schemars(range(min = 1, max = 100000))]
    pub samples: usize,
    #[serde(default)]
    pub seed: u64,
    #[serde(default = "dataset_method")]
    pub method: Method,
    #[serde(default = "dataset_preset")]
    pub preset: Preset,
}

/// Trains an inverse MLP on `dataset` and registers it as model `name` (the active model of its
/// map when `activate`); unset fields take [`TrainConfig::default`]'s values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TrainJob {
    /// The model's name, as a dataset's.
    #[schemars(regex(pattern = r"^[A-Za-z0-9][A-Za-z0-9._-]{0,63}$"))]
    pub name: String,
    /// A dataset of the data directory or a committed one, by name.
    pub dataset: String,
    #[serde(default = "train_hidden")]
    pub hidden: Vec<usize>,
    #[serde(default = "train_max_epochs")]
    pub max_epochs: usize,
    #[serde(default = "train_seed")]
    pub seed: u64,
    #[serde(default)]
    pub activate: bool,
}

fn dataset_method() -> Method {
    DATASET_METHOD
}
fn dataset_preset() -> Preset {
    Preset::Fast
}
fn train_hidden() -> Vec<usize> {
    TrainConfig::default().hidden
}
fn train_max_epochs() -> usize {
    TrainConfig::default().max_epochs
}
fn train_seed() -> u64 {
    TrainConfig::default().seed
}

impl JobRequest {
    /// Parses a request body; every error names its field (`kind` when the kind is missing or
    /// unknown, the variant's own field otherwise).
    pub fn parse(body: serde_json::Value) -> Result<JobRequest, Problem> {
        let serde_json::Value::Object(mut fields) = body else {
            return Err(Problem::unprocessable("body", "a job is a JSON object"));
        };
        let kind = match fields.remove("kind") {
            Some(serde_json::Value::String(k)) => k,
            Some(_) => return Err(Problem::unprocessable("kind", "must be a string")),
            None => return Err(Problem::unprocessable("kind", "required")),
        };
        let rest = serde_json::Value::Object(fields);
        match kind.as_str() {
            "generate" => parse_value(rest).map(JobRequest::Generate),
            "train" => parse_value(rest).map(JobRequest::Train),
            other => Err(Problem::unprocessable(
                "kind",
                format!("unknown job kind '{other}'; expected generate or train"),
            )),
        }
    }

    /// The job's name: the dataset or model it makes.
    pub fn name(&self) -> &str {
        match self {
            JobRequest::Generate(g) => &g.name,
            JobRequest::Train(t) => &t.name,
        }
    }

    /// `generate` or `train`, as the `kind` field spells it.
    pub fn kind(&self) -> &'static str {
        match self {
            JobRequest::Generate(_) => "generate",
            JobRequest::Train(_) => "train",
        }
    }
}

/// Where a job is: `queued -> running -> succeeded | failed | cancelled`, with `cancelling`
/// between `running` and `cancelled` while the work in flight finishes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum JobState {
    Queued,
    Running,
    Cancelling,
    Succeeded,
    Failed,
    Cancelled,
}

impl JobState {
    pub const ALL: [JobState; 6] = [
        JobState::Queued,
        JobState::Running,
        JobState::Cancelling,
        JobState::Succeeded,
        JobState::Failed,
        JobState::Cancelled,
    ];

    /// The name the database and the API spell it with.
    pub fn name(self) -> &'static str {
        match self {
            JobState::Queued => "queued",
            JobState::Running => "running",
            JobState::Cancelling => "cancelling",
            JobState::Succeeded => "succeeded",
            JobState::Failed => "failed",
            JobState::Cancelled => "cancelled",
        }
    }

    pub fn parse(s: &str) -> Option<JobState> {
        JobState::ALL.into_iter().find(|j| j.name() == s)
    }

    /// Whether a restart picks the job up again.
    pub fn unfinished(self) -> bool {
        matches!(self, JobState::Queued | JobState::Running)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn defaults_come_from_the_training_config() {
        let j = JobRequest::parse(json!({ "kind": "train", "name": "m", "dataset": "d" }))
            .expect("parses");
        let d = TrainConfig::default();
        assert_eq!(
            j,
            JobRequest::Train(TrainJob {
                name: "m".into(),
                dataset: "d".into(),
                hidden: d.hidden,
                max_epochs: d.max_epochs,
                seed: d.seed,
                activate: false,
            })
        );
    }

    #[test]
    fn errors_name_their_field() {
        for (body, field) in [
            (json!({ "name": "x" }), "kind"),
            (json!({ "kind": 3, "name": "x" }), "kind"),
            (json!({ "kind": "bake", "name": "x" }), "kind"),
            (
                json!({ "kind": "generate", "name": "x", "map": "pinch", "samples": 3 }),
                "map",
            ),
            (
                json!({ "kind": "generate", "name": "x", "map": "preshape", "samples": -1 }),
                "samples",
            ),
            (
                json!({ "kind": "generate", "name": "x", "map": "preshape", "samples": 3, "preset": "slow" }),
                "preset",
            ),
        ] {
            let e = JobRequest::parse(body.clone()).expect_err("refused");
            assert_eq!(e.field.as_deref(), Some(field), "{body}: {e:?}");
        }
    }

    #[test]
    fn a_stored_job_reads_back_as_it_was_accepted() {
        let j = JobRequest::parse(
            json!({ "kind": "generate", "name": "g", "map": "approach", "samples": 9 }),
        )
        .expect("parses");
        let stored = serde_json::to_value(&j).expect("serialises");
        assert_eq!(stored["kind"], "generate");
        assert_eq!(stored["preset"], "fast");
        let back: JobRequest = serde_json::from_value(stored).expect("reads back");
        assert_eq!(back, j);
        for s in JobState::ALL {
            assert_eq!(JobState::parse(s.name()), Some(s));
        }
    }
}
