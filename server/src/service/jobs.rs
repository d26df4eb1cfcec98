//! Long work as jobs: dataset generation and training, one at a time on a blocking thread,
//! their state and progress in the database. Cancelling stops a job after the samples or the
//! epoch in flight. A shutdown stops it the same way but leaves it queued, and every job still
//! queued or running when the service starts again (after a shutdown or a crash) is run
//! again: generation resumes from its finished samples, training from its last epoch.

use super::db::{Db, JobRow};
use super::problem::Problem;
use super::registry::{safe_name, Registry};
use controller::dataset::{self, Design, GenerateOptions, MapKind, Ranges, DATASET_METHOD};
use controller::model::{self, TrainConfig, TrainOptions, TrainOutcome};
use serde::Deserialize;
use serde_json::json;
use sim::scene::spec::Method;
use sim::scene::Preset;
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use tokio::sync::mpsc;

/// `POST /v1/jobs` body. `kind` is `generate` (with map, samples, seed, preset, name) or
/// `train` (with dataset, name and optional hidden, max_epochs, seed, activate).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JobRequest {
    pub kind: String,
    pub name: String,
    #[serde(default)]
    pub map: Option<String>,
    #[serde(default)]
    pub samples: Option<usize>,
    #[serde(default)]
    pub seed: Option<u64>,
    #[serde(default)]
    pub preset: Option<String>,
    #[serde(default)]
    pub method: Option<String>,
    #[serde(default)]
    pub dataset: Option<String>,
    #[serde(default)]
    pub hidden: Option<Vec<usize>>,
    #[serde(default)]
    pub max_epochs: Option<usize>,
    #[serde(default)]
    pub activate: Option<bool>,
}

const MAX_SAMPLES: usize = 100_000;

pub struct Jobs {
    db: Arc<Db>,
    registry: Arc<Registry>,
    datasets_dir: PathBuf,
    committed_datasets: Option<PathBuf>,
    tx: mpsc::UnboundedSender<i64>,
    rx: Mutex<Option<mpsc::UnboundedReceiver<i64>>>,
    cancels: Mutex<HashMap<i64, Arc<AtomicBool>>>,
    shutting_down: AtomicBool,
    busy: AtomicUsize,
}

impl Jobs {
    pub fn new(
        db: Arc<Db>,
        registry: Arc<Registry>,
        datasets_dir: PathBuf,
        committed_datasets: Option<PathBuf>,
    ) -> Self {
        let (tx, rx) = mpsc::unbounded_channel();
        Jobs {
            db,
            registry,
            datasets_dir,
            committed_datasets,
            tx,
            rx: Mutex::new(Some(rx)),
            cancels: Mutex::new(HashMap::new()),
            shutting_down: AtomicBool::new(false),
            busy: AtomicUsize::new(0),
        }
    }

    pub fn db(&self) -> &Db {
        &self.db
    }

    /// A dataset by name: the data directory's, else a committed one.
    pub fn dataset_dir(&self, name: &str) -> Option<PathBuf> {
        let own = self.datasets_dir.join(name);
        if own.join("manifest.json").exists() {
            return Some(own);
        }
        self.committed_datasets
            .as_ref()
            .map(|c| c.join(name))
            .filter(|d| d.join("manifest.json").exists())
    }

    /// Checks a request into the parameters stored with the job.
    pub fn validate(&self, r: &JobRequest) -> Result<serde_json::Value, Problem> {
        let name = safe_name("name", &r.name)?;
        match r.kind.as_str() {
            "generate" => {
                let map = r
                    .map
                    .as_deref()
                    .ok_or_else(|| Problem::unprocessable("map", "required for a generate job"))?;
                MapKind::parse(map).ok_or_else(|| {
                    Problem::unprocessable(
                        "map",
                        format!("unknown map '{map}'; expected preshape or approach"),
                    )
                })?;
                let samples = r.samples.ok_or_else(|| {
                    Problem::unprocessable("samples", "required for a generate job")
                })?;
                if samples == 0 || samples > MAX_SAMPLES {
                    return Err(Problem::unprocessable(
                        "samples",
                        format!("must lie in 1..={MAX_SAMPLES}"),
                    ));
                }
                let preset = r.preset.as_deref().unwrap_or("fast");
                Preset::parse(preset).ok_or_else(|| {
                    Problem::unprocessable(
                        "preset",
                        format!("unknown preset '{preset}'; expected fast, standard or accurate"),
                    )
                })?;
                let method = r.method.as_deref().unwrap_or(DATASET_METHOD.name());
                Method::parse(method).ok_or_else(|| {
                    Problem::unprocessable(
                        "method",
                        format!("unknown method '{method}'; expected grid or sph"),
                    )
                })?;
                for (f, set) in [
                    ("dataset", r.dataset.is_some()),
                    ("hidden", r.hidden.is_some()),
                    ("max_epochs", r.max_epochs.is_some()),
                    ("activate", r.activate.is_some()),
                ] {
                    if set {
                        return Err(Problem::unprocessable(f, "not a field of a generate job"));
                    }
                }
                if self.datasets_dir.join(name).exists() {
                    return Err(Problem::conflict(format!(
                        "a dataset named '{name}' exists already"
                    ))
                    .field("name"));
                }
                Ok(
                    json!({ "kind": "generate", "name": name, "map": map, "samples": samples, "seed": r.seed.unwrap_or(0), "method": method, "preset": preset }),
                )
            }
            "train" => {
                let ds = r
                    .dataset
                    .as_deref()
                    .ok_or_else(|| Problem::unprocessable("dataset", "required for a train job"))?;
                safe_name("dataset", ds)?;
                if self.dataset_dir(ds).is_none() {
                    return Err(Problem::unprocessable(
                        "dataset",
                        format!("no dataset named '{ds}'"),
                    ));
                }
                if let Some(h) = &r.hidden {
                    if h.is_empty() || h.len() > 8 || h.iter().any(|w| *w == 0 || *w > 1024) {
                        return Err(Problem::unprocessable(
                            "hidden",
                            "1 to 8 layers, each 1 to 1024 wide",
                        ));
                    }
                }
                if let Some(e) = r.max_epochs {
                    if e == 0 || e > 10_000 {
                        return Err(Problem::unprocessable(
                            "max_epochs",
                            "must lie in 1..=10000",
                        ));
                    }
                }
                for (f, set) in [
                    ("map", r.map.is_some()),
                    ("samples", r.samples.is_some()),
                    ("preset", r.preset.is_some()),
                    ("method", r.method.is_some()),
                ] {
                    if set {
                        return Err(Problem::unprocessable(f, "not a field of a train job"));
                    }
                }
                if self.registry.dir().join(name).exists() {
                    return Err(Problem::conflict(format!(
                        "a model named '{name}' exists already"
                    ))
                    .field("name"));
                }
                let d = TrainConfig::default();
                Ok(json!({ "kind": "train", "name": name, "dataset": ds,
                           "hidden": r.hidden.clone().unwrap_or(d.hidden),
                           "max_epochs": r.max_epochs.unwrap_or(d.max_epochs),
                           "seed": r.seed.unwrap_or(d.seed),
                           "activate": r.activate.unwrap_or(false) }))
            }
            other => Err(Problem::unprocessable(
                "kind",
                format!("unknown job kind '{other}'; expected generate or train"),
            )),
        }
    }

    pub fn submit(&self, params: serde_json::Value) -> Result<i64, Problem> {
        let kind = params["kind"].as_str().unwrap_or("").to_string();
        let id = self
            .db
            .insert_job(&kind, &params)
            .map_err(|e| Problem::internal(e.to_string()))?;
        self.tx
            .send(id)
            .map_err(|_| Problem::unavailable("the job runner has stopped"))?;
        Ok(id)
    }

    /// Requeues what a previous run of the service left unfinished.
    pub fn resume_unfinished(&self) -> Result<usize, String> {
        let jobs = self.db.unfinished_jobs().map_err(|e| e.to_string())?;
        for j in &jobs {
            self.db
                .set_state(j.id, "queued", Some("resumed after a restart"))
                .map_err(|e| e.to_string())?;
            let _ = self.tx.send(j.id);
        }
        Ok(jobs.len())
    }

    pub fn cancel(&self, id: i64) -> Result<JobRow, Problem> {
        let job = self
            .db
            .job(id)
            .map_err(|e| Problem::internal(e.to_string()))?
            .ok_or_else(|| Problem::not_found(format!("no job {id}")))?;
        match job.state.as_str() {
            "queued" => {
                self.db
                    .set_state(id, "cancelled", Some("cancelled before it started"))
                    .map_err(|e| Problem::internal(e.to_string()))?;
            }
            "running" => {
                if let Some(flag) = self
                    .cancels
                    .lock()
                    .unwrap_or_else(|p| p.into_inner())
                    .get(&id)
                {
                    flag.store(true, Ordering::Relaxed);
                }
                self.db
                    .set_state(id, "cancelling", Some("stops after the work in flight"))
                    .map_err(|e| Problem::internal(e.to_string()))?;
            }
            _ => {
                return Err(Problem::conflict(format!(
                    "job {id} is {} already",
                    job.state
                )))
            }
        }
        self.db
            .job(id)
            .map_err(|e| Problem::internal(e.to_string()))?
            .ok_or_else(|| Problem::not_found(format!("no job {id}")))
    }

    /// Jobs running now.
    pub fn busy(&self) -> usize {
        self.busy.load(Ordering::Relaxed)
    }

    /// Stops the job in flight so that it resumes at the next start.
    pub fn begin_shutdown(&self) {
        self.shutting_down.store(true, Ordering::Relaxed);
        for flag in self
            .cancels
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .values()
        {
            flag.store(true, Ordering::Relaxed);
        }
    }

    /// The runner: takes queued job ids one at a time until the service shuts down.
    pub async fn run(self: Arc<Self>) {
        let Some(mut rx) = self.rx.lock().unwrap_or_else(|p| p.into_inner()).take() else {
            return;
        };
        while let Some(id) = rx.recv().await {
            if self.shutting_down.load(Ordering::Relaxed) {
                break;
            }
            let Ok(Some(job)) = self.db.job(id) else {
                continue;
            };
            if job.state != "queued" {
                continue;
            }
            let flag = Arc::new(AtomicBool::new(false));
            self.cancels
                .lock()
                .unwrap_or_else(|p| p.into_inner())
                .insert(id, flag.clone());
            self.busy.fetch_add(1, Ordering::Relaxed);
            let _ = self.db.set_state(id, "running", None);
            let me = self.clone();
            let outcome = tokio::task::spawn_blocking(move || me.execute(&job, flag)).await;
            self.busy.fetch_sub(1, Ordering::Relaxed);
            self.cancels
                .lock()
                .unwrap_or_else(|p| p.into_inner())
                .remove(&id);
            let shutting = self.shutting_down.load(Ordering::Relaxed);
            let _ = match outcome {
                Ok(Ok(Some(result))) => self.db.finish(id, "succeeded", None, Some(&result)),
                Ok(Ok(None)) if shutting => self.db.set_state(
                    id,
                    "queued",
                    Some("interrupted by a shutdown; resumes at the next start"),
                ),
                Ok(Ok(None)) => self.db.finish(
                    id,
                    "cancelled",
                    Some("cancelled; its finished work is kept"),
                    None,
                ),
                Ok(Err(e)) => self.db.finish(id, "failed", Some(&e), None),
                Err(e) => {
                    self.db
                        .finish(id, "failed", Some(&format!("the job panicked: {e}")), None)
                }
            };
        }
    }

    /// Runs one job; `Ok(None)` when it was stopped before finishing.
    fn execute(
        &self,
        job: &JobRow,
        cancel: Arc<AtomicBool>,
    ) -> Result<Option<serde_json::Value>, String> {
        let p = &job.params;
        let name = p["name"].as_str().unwrap_or_default();
        let db = self.db.clone();
        let id = job.id;
        match job.kind.as_str() {
            "generate" => {
                let map = MapKind::parse(p["map"].as_str().unwrap_or_default()).ok_or("bad map")?;
                let preset =
                    Preset::parse(p["preset"].as_str().unwrap_or_default()).ok_or("bad preset")?;
                let method = match p["method"].as_str() {
                    Some(m) => Method::parse(m).ok_or("bad method")?,
                    None => DATASET_METHOD,
                };
                let out = self.datasets_dir.join(name);
                let opts = GenerateOptions {
                    design: Design {
                        map,
                        samples: p["samples"].as_u64().unwrap_or(1) as usize,
                        seed: p["seed"].as_u64().unwrap_or(0),
                        method,
                        preset,
                        ranges: Ranges::default(),
                    },
                    shard: None,
                    out: out.clone(),
                    stop_after: None,
                    command: format!("service job {id}"),
                    cancel: Some(cancel),
                };
                let m = dataset::generate(&opts, &move |done, total| {
                    let _ = db.set_progress(id, done as u64, total as u64);
                })
                .map_err(|e| e.to_string())?;
                Ok(m.complete.then(
                    || json!({ "dataset": name, "samples": m.sample_count, "counts": m.counts }),
                ))
            }
            "train" => {
                let ds = p["dataset"].as_str().unwrap_or_default();
                let data = self
                    .dataset_dir(ds)
                    .ok_or_else(|| format!("no dataset named '{ds}'"))?;
                let out = self.registry.dir().join(name);
                let config = TrainConfig {
                    hidden: serde_json::from_value(p["hidden"].clone())
                        .unwrap_or(TrainConfig::default().hidden),
                    max_epochs: p["max_epochs"].as_u64().unwrap_or(600) as usize,
                    seed: p["seed"].as_u64().unwrap_or(2026),
                    ..TrainConfig::default()
                };
                let opts = TrainOptions {
                    data,
                    out: out.clone(),
                    config,
                    command: format!("service job {id}"),
                    stop_after_epochs: None,
                    cancel: Some(cancel),
                };
                let outcome = model::train(&opts, &move |r, total| {
                    let _ = db.set_progress(id, r.epoch as u64, total as u64);
                })
                .map_err(|e| e.to_string())?;
                match outcome {
                    TrainOutcome::Interrupted { .. } => Ok(None),
                    TrainOutcome::Finished(meta) => {
                        self.registry.register(name, &out).map_err(|e| e.detail)?;
                        let activated = p["activate"].as_bool() == Some(true)
                            && self.registry.activate(name).is_ok();
                        Ok(Some(
                            json!({ "model": name, "map": meta.schema.map.name(), "activated": activated,
                                        "test_metrics": meta.test_metrics, "epochs": meta.curve.len() }),
                        ))
                    }
                }
            }
            other => Err(format!("unknown job kind '{other}'")),
        }
    }
}

/// Where a job's files live, for the job's answer.
pub fn job_json(j: &JobRow) -> serde_json::Value {
    json!({
        "id": j.id, "kind": j.kind, "state": j.state, "params": j.params,
        "progress": { "done": j.done, "total": j.total },
        "message": j.message, "result": j.result, "created": j.created, "updated": j.updated,
    })
}
