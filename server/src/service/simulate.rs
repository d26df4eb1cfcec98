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

/// A 2D scene body, for the endpoints that take 2D scenes only (`/v1/outline`): a 3D one
/// (`"dimension": 3`, since 0.4.6) is checked and then refused naming `dimension`, its own
/// errors naming their fields as a 2D scene's do.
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

/// Checks a 3D scene body, the field at fault named.
fn scene_3d_of(body: serde_json::Value) -> Result<sim::scene::Scene3d, Problem> {
    let spec: sim::scene::Scene3dSpec = super::problem::parse_value(body)?;
    sim::scene::Scene3d::check(&spec).map_err(|e| Problem::unprocessable(e.field, e.reason))
}

/// Runs a checked 3D scene on the pool, stopped at the request's deadline (between two steps),
/// and with `picture` (speed only) draws the speed on two slices through the object.
async fn run_3d_on_pool(
    state: &AppState,
    scene: sim::scene::Scene3d,
    picture: Option<Picture>,
) -> Result<Result<(sim::Grid3dResult, Option<Vec<u8>>), SimError>, Problem> {
    let timeout = state.config.request_timeout;
    let out = state
        .pool
        .run(timeout, move |deadline| {
            let stop = deadline_stop(deadline, timeout.as_secs_f64());
            let (result, flow) = sim::simulate_3d_until(&scene, &stop)?;
            let png = picture.map(|_| {
                let centre = scene
                    .object
                    .as_ref()
                    .map_or(scene.tank * 0.5, |o| o.pose.origin)
                    .to_array();
                png_of(|path| {
                    sim::output::pictures3d::draw_speed_slices(path, &flow, centre)
                        .map_err(|e| std::io::Error::other(e.to_string()))
                })
            });
            Ok((result, png))
        })
        .await?;
    state.metrics.simulations.inc();
    Ok(out)
}

/// `POST /v1/simulate`: a scene in, its result out; a 3D scene (since 0.4.9) runs on the grid
/// and answers with the 3D result (contract section 3a).
pub async fn simulate(
    axum::extract::State(state): axum::extract::State<AppState>,
    query: Result<axum::extract::Query<SimulateOptions>, axum::extract::rejection::QueryRejection>,
    super::problem::ApiJson(body): super::problem::ApiJson<serde_json::Value>,
) -> Result<axum::Json<super::views::SimulateAnswer>, Problem> {
    let three_d = body.get("dimension").and_then(serde_json::Value::as_u64) == Some(3);
    let options = query
        .map_err(|e| Problem::bad_request("picture", e.body_text()))?
        .0;
    let encode = |png: Option<Vec<u8>>| png.map(|png| BASE64_STANDARD.encode(png));
    if three_d {
        let scene = scene_3d_of(body)?;
        if let Some(Picture::Pressure) = options.picture {
            return Err(Problem::unprocessable(
                "picture",
                "a 3D run draws the speed only (`?picture=speed`); `flow_end.vtk` from `preshape \
                 simulate --out` holds its pressure",
            ));
        }
        let (result, png) = match run_3d_on_pool(&state, scene, options.picture).await? {
            Ok(out) => out,
            Err(e) => return Err(problem_of(e)),
        };
        return Ok(axum::Json(super::views::SimulateAnswer::Volumetric(
            super::views::Simulated3d {
                result,
                picture_png: encode(png),
            },
        )));
    }
    let spec: SceneSpec = super::problem::parse_value(body)?;
    let (result, png) = match run_scene_on_pool(&state, spec, options.picture).await? {
        Ok(out) => out,
        Err(e) => return Err(problem_of(e)),
    };
    Ok(axum::Json(super::views::SimulateAnswer::Planar(
        super::views::Simulated {
            result,
            picture_png: encode(png),
        },
    )))
}

/// The end state drawn to a PNG in memory (through a private temporary file, which plotters'
/// bitmap encoder needs); empty when it cannot be drawn.
fn picture_bytes(run: &dyn sim::Solver, field: sim::output::Field) -> Vec<u8> {
    png_of(|path| sim::output::draw_state(path, run, field))
}

/// What `draw` writes to a private temporary file, read back; empty when it cannot be drawn.
fn png_of(draw: impl FnOnce(&std::path::Path) -> std::io::Result<()>) -> Vec<u8> {
    static SERIAL: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = SERIAL.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let path =
        std::env::temp_dir().join(format!("preshape-picture-{}-{n}.png", std::process::id()));
    let bytes = draw(&path)
        .and_then(|_| std::fs::read(&path))
        .unwrap_or_default();
    let _ = std::fs::remove_file(&path);
    bytes
}
