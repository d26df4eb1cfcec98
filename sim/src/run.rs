//! Starting and running a scene with the method it names: the one path from a scene to a
//! result that the command line, the datasets, the controller and the service all take.

use crate::error::SimError;
use crate::grid::GridSimulation;
use crate::result::SimResult;
use crate::scene::{Method, Scene, SceneSpec};
use crate::solver::Solver;
use crate::sph::Simulation;

/// Builds the run of a checked scene with the method it names.
pub fn start(scene: Scene) -> Result<Box<dyn Solver>, SimError> {
    Ok(match scene.numerics.method {
        Method::Sph => Box::new(Simulation::new(scene)?),
        // A checked scene names the method that runs, never `auto`.
        Method::Grid | Method::Auto => Box::new(GridSimulation::new(scene)?),
    })
}

/// Checks `spec`, builds its run and steps it to its end. With `stop`, asks it before every
/// step and ends with [`SimError::Stopped`] when it gives a reason (a deadline passed, a job
/// was cancelled).
pub fn run_spec(
    spec: &SceneSpec,
    stop: Option<&dyn Fn() -> Option<String>>,
) -> Result<SimResult, SimError> {
    let mut run = start(Scene::check(spec)?)?;
    match stop {
        Some(stop) => run.run_or_stop(stop),
        None => run.run(|_| {}),
    }
}
