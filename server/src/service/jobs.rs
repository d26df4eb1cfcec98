//! Long work as jobs: dataset generation and training, one at a time on a blocking thread,
//! their state and progress in the database. Cancelling stops a job after the samples or the
//! epoch in flight. A shutdown stops it the same way but leaves it queued, and every job still
//! queued or running when the service starts again (after a shutdown or a crash) is run
//! again: generation resumes from its finished samples, training from its last epoch.

use super::db::{Db, JobRow};
use super::job_types::{JobRequest, JobState};
use super::problem::Problem;
use super::registry::{safe_name, Registry};
use controller::dataset::{self, Design, GenerateOptions, Ranges};
use controller::model::{self, TrainConfig, TrainOptions, TrainOutcome};
use serde_json::json;
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use tokio::sync::mpsc;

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

    /// Checks an accepted request against what exists: names, sizes, the dataset to train on.
    pub fn validate(&self, r: &JobRequest) -> Result<(), Problem> {
        safe_name("name", r.name())?;
        match r {
            JobRequest::Generate(g) => {
                if g.samples == 0 || g.samples > MAX_SAMPLES {
                    return Err(Problem::unprocessable(
                        "samples",
                        format!("must lie in 1..={MAX_SAMPLES}"),
                    ));
                }
                if g.method == sim::scene::Method::Auto {
                    return Err(Problem::unprocessable(
                        "method",
                        "a dataset names the method that made it: \"grid\" or \"sph\"",
                    ));
                }
                if self.datasets_dir.join(&g.name).exists() {
                    return Err(Problem::conflict(format!(
                        "a dataset named '{}' exists already",
                        g.name
                    ))
                    .field("name"));
                }
            }
            JobRequest::Train(t) => {
                safe_name("dataset", &t.dataset)?;
                if self.dataset_dir(&t.dataset).is_none() {
                    return Err(Problem::unprocessable(
                        "dataset",
                        format!("no dataset named '{}'", t.dataset),
                    ));
                }
                let h = &t.hidden;
                if h.is_empty() || h.len() > 8 || h.iter().any(|w| *w == 0 || *w > 1024) {
                    return Err(Problem::unprocessable(
                        "hidden",
                        "1 to 8 layers, each 1 to 1024 wide",
                    ));
                }
                if t.max_epochs == 0 || t.max_epochs > 10_000 {
                    return Err(Problem::unprocessable(
                        "max_epochs",
                        "must lie in 1..=10000",
                    ));
                }
                if self.registry.dir().join(&t.name).exists() {
                    return Err(Problem::conflict(format!(
                        "a model named '{}' exists already",
                        t.name
                    ))
                    .field("name"));
                }
            }
        }
        Ok(())
    }

    /// Queues a validated request; it is stored as accepted, defaults filled in.
    pub fn submit(&self, request: &JobRequest) -> Result<i64, Problem> {
        let params = serde_json::to_value(request).map_err(|e| Problem::internal(e.to_string()))?;
        let id = self
            .db
            .insert_job(request.kind(), &params)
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
                .set_state(j.id, JobState::Queued, Some("resumed after a restart"))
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
        match job.state {
            JobState::Queued => {
                self.db
                    .set_state(id, JobState::Cancelled, Some("cancelled before it started"))
                    .map_err(|e| Problem::internal(e.to_string()))?;
            }
            JobState::Running => {
                if let Some(flag) = self
                    .cancels
                    .lock()
                    .unwrap_or_else(|p| p.into_inner())
                    .get(&id)
                {
                    flag.store(true, Ordering::Relaxed);
                }
                self.db
                    .set_state(
                        id,
                        JobState::Cancelling,
                        Some("stops after the work in flight"),
                    )
                    .map_err(|e| Problem::internal(e.to_string()))?;
            }
            _ => {
                return Err(Problem::conflict(format!(
                    "job {id} is {} already",
                    job.state.name()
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
            if job.state != JobState::Queued {
                continue;
            }
            let flag = Arc::new(AtomicBool::new(false));
            self.cancels
                .lock()
                .unwrap_or_else(|p| p.into_inner())
                .insert(id, flag.clone());
            self.busy.fetch_add(1, Ordering::Relaxed);
            let _ = self.db.set_state(id, JobState::Running, None);
            let me = self.clone();
            let outcome = tokio::task::spawn_blocking(move || me.execute(&job, flag)).await;
            self.busy.fetch_sub(1, Ordering::Relaxed);
            self.cancels
                .lock()
                .unwrap_or_else(|p| p.into_inner())
                .remove(&id);
            let shutting = self.shutting_down.load(Ordering::Relaxed);
            let _ = match outcome {
                Ok(Ok(Some(result))) => {
                    self.db.finish(id, JobState::Succeeded, None, Some(&result))
                }
                Ok(Ok(None)) if shutting => self.db.set_state(
                    id,
                    JobState::Queued,
                    Some("interrupted by a shutdown; resumes at the next start"),
                ),
                Ok(Ok(None)) => self.db.finish(
                    id,
                    JobState::Cancelled,
                    Some("cancelled; its finished work is kept"),
                    None,
                ),
                Ok(Err(e)) => self.db.finish(id, JobState::Failed, Some(&e), None),
                Err(e) => self.db.finish(
                    id,
                    JobState::Failed,
                    Some(&format!("the job panicked: {e}")),
                    None,
                ),
            };
        }
    }

    /// Runs one job; `Ok(None)` when it was stopped before finishing.
    fn execute(
        &self,
        job: &JobRow,
        cancel: Arc<AtomicBool>,
    ) -> Result<Option<serde_json::Value>, String> {
        let request: JobRequest = serde_json::from_value(job.params.clone())
            .map_err(|e| format!("the stored job cannot be read: {e}"))?;
        let db = self.db.clone();
        let id = job.id;
        match request {
            JobRequest::Generate(g) => {
                let out = self.datasets_dir.join(&g.name);
                let opts = GenerateOptions {
                    design: Design {
                        map: g.map,
                        samples: g.samples,
                        seed: g.seed,
                        method: g.method,
                        preset: g.preset,
                        ranges: Ranges::default(),
                        ranges_3d: None,
                    },
                    shard: None,
                    out,
                    stop_after: None,
                    command: format!("service job {id}"),
                    cancel: Some(cancel),
                };
                let m = dataset::generate(&opts, &move |done, total| {
                    let _ = db.set_progress(id, done as u64, total as u64);
                })
                .map_err(|e| e.to_string())?;
                Ok(m.complete.then(
                    || json!({ "dataset": g.name, "samples": m.sample_count, "counts": m.counts }),
                ))
            }
            JobRequest::Train(t) => {
                let data = self
                    .dataset_dir(&t.dataset)
                    .ok_or_else(|| format!("no dataset named '{}'", t.dataset))?;
                let out = self.registry.dir().join(&t.name);
                let config = TrainConfig {
                    hidden: t.hidden,
                    max_epochs: t.max_epochs,
                    seed: t.seed,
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
                        self.registry
                            .register(&t.name, &out)
                            .map_err(|e| e.detail)?;
                        let activated = t.activate && self.registry.activate(&t.name).is_ok();
                        Ok(Some(
                            json!({ "model": t.name, "map": meta.schema.map.name(), "activated": activated,
                                        "test_metrics": meta.test_metrics, "epochs": meta.curve.len() }),
                        ))
                    }
                }
            }
        }
    }
}
