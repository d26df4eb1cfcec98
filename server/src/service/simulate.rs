//! Running scenes for the service: on the bounded pool, stopped at the request's deadline,
//! every simulator error turned into a problem naming its field.

use super::problem::Problem;
use super::AppState;
use base64::prelude::{Engine, BASE64_STANDARD};
use serde::Deserialize;
use sim::scene::SceneSpec;
use sim::{SimError, SimResult};
use std::time::Instant;

/// The stop condition of a run under a request's deadline: a reason once `deadline` has passed.
pub fn deadline_stop(deadline: Instant, limit_s: f64) -> impl Fn() -> Option<String> + Sync {
    move || {
        (Instant::now() > deadline)
            .then(|| format!("the request's time limit of {limit_s} s passed"))
    }
}

/// Checks and runs `spec` on the pool, stopped at the request's deadline, and with `picture`
/// draws its end state to a PNG; counts it in the metrics.
async fn run_scene_on_pool(
    state: &AppState,
    spec: SceneSpec,
    picture: Option<Picture>,
) -> Result<Result<(SimResult, Option<Vec<u8>>), SimError>, Problem> {
    let timeout = state.config.request_timeout;
    let out = state
        .pool
        .run(timeout, move |deadline| {
            let stop = deadline_stop(deadline, timeout.as_secs_f64());
            let mut run = sim::start(sim::Scene::check(&spec)?)?;
            let result = run.run_or_stop(&stop)?;
            let png = picture.map(|p| {
                let field = match p {
                    Picture::Speed => sim::output::Field::Speed,
                    Picture::Pressure => sim::output::Field::Pressure,
                };
                picture_bytes(run.as_ref(), field)
            });
            Ok((result, png))
        })
        .await?;
    state.metrics.simulations.inc();
    Ok(out)
}

/// A simulator error as the answer to a request that asked for that scene.
pub fn problem_of(e: SimError) -> Problem {
    match e {
        SimError::Scene(e) => Problem::unprocessable(e.field, e.reason),
        SimError::Unstable(i) => {
            Problem::unprocessable("scene", format!("the simulation became unstable: {i}"))
        }
        SimError::Stopped { time_s, reason } => {
            Problem::timeout(format!("stopped at simulated t = {time_s:.3} s: {reason}"))
        }
    }
}

/// `POST /v1/simulate` options: `?picture=speed` (or `pressure`) adds `picture_png`, the state at
/// the end as a base64 PNG (for the web page).
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SimulateOptions {
    #[serde(default)]
    pub picture: Option<Picture>,
}

#[derive(Debug, Clone, Copy, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Picture {
    Speed,
    Pressure,
}

/// A scene body: a 2D scene, or a 3D one (`"dimension": 3`, since 0.4.6), which is checked
/// and then refused naming `dimension` until the service runs 3D scenes (issue 34 item 7; the
/// command line's `simulate` runs them since 0.4.7): its own errors name their fields, as a 2D
/// scene's do.
pub fn scene_of(body: serde_json::Value) -> Result<SceneSpec, Problem> {
    if body.get("dimension").and_then(serde_json::Value::as_u64) == Some(3) {
        let spec: sim::scene::Scene3dSpec = super::problem::parse_value(body)?;
        let scene = sim::scene::Scene3d::check(&spec)
            .map_err(|e| Problem::unprocessable(e.field, e.reason))?;
        return Err(Problem::unprocessable(
            "dimension",
            scene.summary().not_yet_simulated(),
        ));
    }
    super::problem::parse_value(body)
}

/// `POST /v1/simulate`: a scene in, its result out.
pub async fn simulate(
    axum::extract::State(state): axum::extract::State<AppState>,
    query: Result<axum::extract::Query<SimulateOptions>, axum::extract::rejection::QueryRejection>,
    super::problem::ApiJson(body): super::problem::ApiJson<serde_json::Value>,
) -> Result<axum::Json<super::views::Simulated>, Problem> {
    let spec = scene_of(body)?;
    let options = query
        .map_err(|e| Problem::bad_request("picture", e.body_text()))?
        .0;
    let (result, png) = match run_scene_on_pool(&state, spec, options.picture).await? {
        Ok(out) => out,
        Err(e) => return Err(problem_of(e)),
    };
    Ok(axum::Json(super::views::Simulated {
        result,
        picture_png: png.map(|png| BASE64_STANDARD.encode(png)),
    }))
}

/// The end state drawn to a PNG in memory (through a private temporary file, which plotters'
/// bitmap encoder needs); empty when it cannot be drawn.
fn picture_bytes(run: &dyn sim::Solver, field: sim::output::Field) -> Vec<u8> {
    static SERIAL: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = SERIAL.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let path =
        std::env::temp_dir().join(format!("preshape-picture-{}-{n}.png", std::process::id()));
    let bytes = sim::output::draw_state(&path, run, field)
        .and_then(|_| std::fs::read(&path))
        .unwrap_or_default();
    let _ = std::fs::remove_file(&path);
    bytes
}
