//! `preshape serve`: the HTTP service (contract section 8). Robot software asks for a preshape or
//! an approach and gets the model's answer together with its re-simulation.
//!
//! The key design decisions: every simulation runs on a bounded pool off the async threads
//! (503 with `Retry-After` when it is full); everything that must survive a restart (jobs,
//! the model registry, the active models) is in one SQLite file in the data directory; the
//! active model of a map is an `Arc` swapped on activation, so requests in flight finish on the
//! model they started with.

mod db;
mod job_types;
mod jobs;
mod metrics;
mod openapi;
mod page;
mod pool;
mod problem;
mod recommend;
mod recommend3d;
mod registry;
mod simulate;
mod views;

pub use jobs::Jobs;
pub use metrics::Metrics;
pub use openapi::spec as openapi_document;
pub use pool::SimPool;
pub use problem::Problem;
pub use recommend::{ApproachAnswer, PreshapeAnswer, Validation};
pub use registry::Registry;

use axum::extract::{DefaultBodyLimit, Path as UrlPath, Request, State};
use axum::http::{header, HeaderValue, StatusCode};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use db::Db;
use job_types::JobRequest;
use metrics::{EndpointLabels, RequestLabels};
use problem::ApiJson;
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

#[derive(Debug, Clone)]
pub struct Config {
    pub addr: SocketAddr,
    pub data_dir: PathBuf,
    /// Bearer token for the endpoints that start jobs or change the active model.
    pub token: Option<String>,
    /// Simulations at once, and how many more may wait.
    pub workers: usize,
    pub queue: usize,
    pub request_timeout: Duration,
    /// Time limit of one 3D question (since 0.4.11): its search, refinement and proofs.
    pub request_timeout_3d: Duration,
    pub max_body_bytes: usize,
    /// Committed default checkpoints, copied into the data directory at the first start.
    pub default_models: Option<PathBuf>,
    /// Committed datasets, usable by name in train jobs.
    pub committed_datasets: Option<PathBuf>,
}

impl Config {
    /// The defaults: loopback, two workers and eight waiting, two minutes a request, 1 MiB
    /// bodies, the repository's `models/` and `datasets/`.
    pub fn new(data_dir: PathBuf) -> Self {
        let repo = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        Config {
            addr: SocketAddr::from(([127, 0, 0, 1], 8080)),
            data_dir,
            token: None,
            workers: 2,
            queue: 8,
            request_timeout: Duration::from_secs(120),
            request_timeout_3d: Duration::from_secs(900),
            max_body_bytes: 1 << 20,
            default_models: Some(repo.join("models")),
            committed_datasets: Some(repo.join("datasets")),
        }
    }
}

#[derive(Clone)]
pub struct AppState {
    pub config: Arc<Config>,
    pub registry: Arc<Registry>,
    pub pool: Arc<SimPool>,
    pub jobs: Arc<Jobs>,
    pub metrics: Arc<Metrics>,
    pub started: Instant,
}

/// Why the service cannot start.
#[derive(Debug, thiserror::Error)]
pub enum StartError {
    #[error("--addr: refusing to bind {0} without a bearer token; set PRESHAPE_TOKEN or --token, or bind 127.0.0.1")]
    OpenWithoutToken(SocketAddr),
    #[error("--data-dir: {0}")]
    DataDir(String),
}

impl AppState {
    /// Opens the data directory: database, registry (with the defaults), jobs left unfinished.
    pub fn open(config: Config) -> Result<AppState, StartError> {
        if !config.addr.ip().is_loopback() && config.token.as_deref().is_none_or(str::is_empty) {
            return Err(StartError::OpenWithoutToken(config.addr));
        }
        let dd = &config.data_dir;
        let err = |e: &dyn std::fmt::Display| StartError::DataDir(format!("{}: {e}", dd.display()));
        std::fs::create_dir_all(dd.join("datasets")).map_err(|e| err(&e))?;
        let db = Arc::new(Db::open(&dd.join("preshape.sqlite")).map_err(|e| err(&e))?);
        let registry = Arc::new(Registry::new(db.clone(), dd.join("models")));
        registry
            .bootstrap(config.default_models.as_deref())
            .map_err(|e| err(&e))?;
        let jobs = Arc::new(Jobs::new(
            db,
            registry.clone(),
            dd.join("datasets"),
            config.committed_datasets.clone(),
        ));
        jobs.resume_unfinished().map_err(|e| err(&e))?;
        Ok(AppState {
            pool: Arc::new(SimPool::new(config.workers, config.queue)),
            config: Arc::new(config),
            registry,
            jobs,
            metrics: Arc::new(Metrics::default()),
            started: Instant::now(),
        })
    }

    /// Starts the job runner on the current tokio runtime.
    pub fn start_jobs(&self) -> tokio::task::JoinHandle<()> {
        tokio::spawn(self.jobs.clone().run())
    }

    /// Stops the job in flight (it resumes at the next start) and waits for it, at most
    /// `wait`.
    pub async fn shutdown(&self, wait: Duration) {
        self.jobs.begin_shutdown();
        let t0 = Instant::now();
        while self.jobs.busy() > 0 && t0.elapsed() < wait {
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    }
}

/// The router with every endpoint, its limits and its middleware.
pub fn router(state: AppState) -> Router {
    let guarded = Router::new()
        .route("/v1/jobs", post(create_job))
        .route("/v1/jobs/{id}/cancel", post(cancel_job))
        .route("/v1/models/{name}/activate", post(activate_model))
        .route_layer(middleware::from_fn_with_state(state.clone(), require_token));
    Router::new()
        .route("/v1/preshape", post(recommend::preshape))
        .route("/v1/approach", post(recommend::approach))
        .route("/v1/simulate", post(simulate::simulate))
        .route("/v1/outline", post(page::outline))
        .route("/v1/example", get(page::example))
        .route("/", get(page::index))
        .route("/page/app.js", get(page::app_js))
        .route("/page/app.css", get(page::app_css))
        .route("/v1/jobs", get(list_jobs))
        .route("/v1/jobs/{id}", get(get_job))
        .route("/v1/models", get(list_models))
        .route("/healthz", get(healthz))
        .route("/readyz", get(readyz))
        .route("/metrics", get(metrics_text))
        .route("/openapi.json", get(openapi::document))
        .merge(guarded)
        .fallback(|| async { Problem::not_found("no such endpoint; see /openapi.json") })
        .layer(middleware::from_fn_with_state(state.clone(), observe))
        .layer(DefaultBodyLimit::max(state.config.max_body_bytes))
        .with_state(state)
}

/// Counts and times every request by its route.
async fn observe(State(state): State<AppState>, req: Request, next: Next) -> Response {
    let endpoint = req
        .extensions()
        .get::<axum::extract::MatchedPath>()
        .map(|p| p.as_str().to_string())
        .unwrap_or_else(|| "unmatched".into());
    let t0 = Instant::now();
    let r = next.run(req).await;
    state
        .metrics
        .requests
        .get_or_create(&RequestLabels {
            endpoint: endpoint.clone(),
            status: r.status().as_u16(),
        })
        .inc();
    state
        .metrics
        .latency
        .get_or_create(&EndpointLabels { endpoint })
        .observe(t0.elapsed().as_secs_f64());
    r
}

/// Bearer token on the endpoints that start jobs or change the active model, when one is set.
async fn require_token(State(state): State<AppState>, req: Request, next: Next) -> Response {
    if let Some(token) = state.config.token.as_deref().filter(|t| !t.is_empty()) {
        let given = req
            .headers()
            .get(header::AUTHORIZATION)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.strip_prefix("Bearer "));
        if given != Some(token) {
            return Problem::unauthorized().into_response();
        }
    }
    next.run(req).await
}

async fn healthz() -> Json<views::Health> {
    Json(views::Health {
        status: "ok".into(),
    })
}

async fn readyz(State(state): State<AppState>) -> Response {
    use controller::dataset::MapKind;
    let loaded: Vec<String> = [MapKind::Preshape, MapKind::Approach]
        .into_iter()
        .filter(|m| state.registry.active(*m).is_some())
        .map(|m| m.name().to_string())
        .collect();
    let ready = !loaded.is_empty();
    let status = if ready {
        StatusCode::OK
    } else {
        StatusCode::SERVICE_UNAVAILABLE
    };
    (
        status,
        Json(views::Readiness {
            ready,
            models_loaded: loaded,
        }),
    )
        .into_response()
}

async fn metrics_text(State(state): State<AppState>) -> Response {
    state
        .metrics
        .queue_depth
        .set(state.pool.queue_depth() as i64);
    state.metrics.running.set(state.pool.running() as i64);
    let mut r = state.metrics.render().into_response();
    r.headers_mut().insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static("text/plain; version=0.0.4; charset=utf-8"),
    );
    r
}

async fn list_models(State(state): State<AppState>) -> Result<Json<views::ModelList>, Problem> {
    state.registry.list().map(Json)
}

async fn activate_model(
    State(state): State<AppState>,
    UrlPath(name): UrlPath<String>,
) -> Result<Json<views::Activated>, Problem> {
    let reg = state.registry.clone();
    let m = tokio::task::spawn_blocking(move || reg.activate(&name))
        .await
        .map_err(|e| Problem::internal(e.to_string()))??;
    Ok(Json(views::Activated {
        name: m.name.clone(),
        version: m.version.clone(),
        map: m.checkpoint.meta.schema.map.name().to_string(),
        active: true,
    }))
}

fn job_id(raw: &str) -> Result<i64, Problem> {
    raw.parse::<i64>()
        .map_err(|_| Problem::bad_request("id", format!("'{raw}' is not a job id")))
}

async fn create_job(
    State(state): State<AppState>,
    ApiJson(body): ApiJson<serde_json::Value>,
) -> Result<Response, Problem> {
    let req = JobRequest::parse(body)?;
    state.jobs.validate(&req)?;
    let id = state.jobs.submit(&req)?;
    let job = get_job_row(&state, id)?;
    let mut r = (StatusCode::ACCEPTED, Json(views::JobView::from(&job))).into_response();
    if let Ok(v) = HeaderValue::from_str(&format!("/v1/jobs/{id}")) {
        r.headers_mut().insert(header::LOCATION, v);
    }
    Ok(r)
}

fn get_job_row(state: &AppState, id: i64) -> Result<db::JobRow, Problem> {
    state
        .jobs_db()
        .job(id)
        .map_err(|e| Problem::internal(e.to_string()))?
        .ok_or_else(|| Problem::not_found(format!("no job {id}")))
}

impl AppState {
    fn jobs_db(&self) -> &Db {
        self.jobs.db()
    }
}

async fn get_job(
    State(state): State<AppState>,
    UrlPath(id): UrlPath<String>,
) -> Result<Json<views::JobView>, Problem> {
    Ok(Json(views::JobView::from(&get_job_row(
        &state,
        job_id(&id)?,
    )?)))
}

async fn list_jobs(State(state): State<AppState>) -> Result<Json<views::JobList>, Problem> {
    let jobs = state
        .jobs_db()
        .jobs()
        .map_err(|e| Problem::internal(e.to_string()))?;
    Ok(Json(views::JobList {
        jobs: jobs.iter().map(views::JobView::from).collect(),
    }))
}

async fn cancel_job(
    State(state): State<AppState>,
    UrlPath(id): UrlPath<String>,
) -> Result<Json<views::JobView>, Problem> {
    let job = state.jobs.cancel(job_id(&id)?)?;
    Ok(Json(views::JobView::from(&job)))
}

/// Serves until SIGINT or SIGTERM, then stops taking connections, lets requests in flight
/// finish, and stops the job in flight so that it resumes at the next start.
pub async fn serve(config: Config) -> anyhow::Result<()> {
    let addr = config.addr;
    let state = AppState::open(config)?;
    let runner = state.start_jobs();
    let listener = tokio::net::TcpListener::bind(addr).await?;
    tracing::info!("preshape serving on http://{}", listener.local_addr()?);
    eprintln!("preshape serving on http://{}", listener.local_addr()?);
    axum::serve(listener, router(state.clone()))
        .with_graceful_shutdown(shutdown_signal())
        .await?;
    state.shutdown(Duration::from_secs(60)).await;
    runner.abort();
    Ok(())
}

async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let term = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => {},
        _ = term => {},
    }
}
