//! preshape's fluid simulator: a robot hand closing on an object suspended in water in 2D,
//! measuring the moment the pushed water gives the object before any finger touches it (B.
//! Özyer, *Momentum Transfer Continuum between Preshape and Grasping Based on Fluidics*, Ph.D.
//! thesis, chapters 4 and 6). Two methods behind one interface ([`Solver`], started by
//! [`start`] or run by [`run_spec`]): weakly compressible SPH and an incompressible grid solver
//! with the solids immersed.
//!
//! Where things are:
//! - [`scene`]: the scene file as users write it and its checked form;
//! - `hand`, `geometry`, `contact`: the hand's kinematics and outline, the shapes, the contact
//!   test, shared by both methods;
//! - `sph`: the SPH method (particles, physics, neighbour search, optional effects, its loads);
//! - `grid`: the grid method (staggered flow, immersed boundary, multigrid, its loads);
//! - [`measure`], [`result`], `summary`: the loads, their history and the result both methods
//!   return; [`output`]: pictures and ParaView files;
//! - [`study`], [`convergence`]: what accuracy costs, and the grid's two-way convergence study.
//!
//! Flow: [`scene::parse_spec`] reads a JSON scene, [`Scene::check`] checks it, [`start`] builds
//! the run of the method it names and [`Solver`] steps it to contact or `duration_s` and returns
//! a [`SimResult`] ([`run_spec`] does all of it); [`output`] writes pictures and ParaView files.

pub mod contact;
pub mod convergence;
pub mod error;
pub mod hand;
pub mod hand3d;
pub mod measure;
pub mod output;
pub mod placement_study;
pub mod result;
pub mod run;
pub mod scene;
pub mod shape3d;
pub mod solver;
pub mod study;
pub mod tank_study;
pub mod units;

/// The methods' insides: public only with the `internals` feature, for the cross-crate physics
/// tests that set up flows and probe the grid directly; users go through [`run`], [`Solver`]
/// and the scene and result types.
macro_rules! internal_modules {
    ($($name:ident),* $(,)?) => {
        $(
            #[cfg(feature = "internals")]
            pub mod $name;
            #[cfg(not(feature = "internals"))]
            pub(crate) mod $name;
        )*
    };
}
internal_modules!(geometry, grid, sph, summary);

pub use error::{Instability, SceneError, SimError};
pub use grid::poisson::timing::{pressure_solves, SolveTiming};
pub use grid::timing::{flow_steps, FlowTiming};
pub use grid::{
    simulate_3d, simulate_3d_until, simulate_3d_with_flow, Flow3dSnapshot, Grid3dResult,
    GridSimulation, Immersion, Loads3dSample, Tendency3d, IMMERSION_3D,
};
pub use result::SimResult;
pub use run::{run_spec, start};
pub use scene::Scene;
pub use solver::{Snapshot, Solver};
pub use sph::effects;
pub use sph::kernel::KernelKind;
pub use sph::Simulation;

/// Parses, checks and runs a scene with the method it names: the one call most users need.
pub fn simulate_json(json: &str) -> Result<SimResult, SimError> {
    run_spec(&scene::parse_spec(json)?, None)
}
