//! Running scenes for the service: on the bounded pool, stopped at the request's deadline,
//! every simulator error turned into a problem naming its field.

use super::problem::Problem;
use super::AppState;
use sim::scene::SceneSpec;
use sim::{SimError, SimResult};
use std::time::Instant;

/// Checks and runs `spec` on the pool; counts it in the metrics.
pub async fn run_scene(
    state: &AppState,
    spec: SceneSpec,
) -> Result<Result<SimResult, SimError>, Problem> {
    let timeout = state.config.request_timeout;
    let out = state
        .pool
        .run(timeout, move |deadline| {
            let stop = || {
                (Instant::now() > deadline).then(|| {
                    format!(
                        "the request's time limit of {} s passed",
                        timeout.as_secs_f64()
                    )
                })
            };
            sim::run_spec(&spec, Some(&stop))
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

/// `POST /v1/simulate`: a scene in, its result out.
pub async fn simulate(
    axum::extract::State(state): axum::extract::State<AppState>,
    super::problem::ApiJson(spec): super::problem::ApiJson<SceneSpec>,
) -> Result<axum::Json<SimResult>, Problem> {
    match run_scene(&state, spec).await? {
        Ok(r) => Ok(axum::Json(r)),
        Err(e) => Err(problem_of(e)),
    }
}
