//! The incompressible grid method (`numerics.method: "grid"`): the 2D incompressible
//! Navier-Stokes equations on a uniform staggered (MAC) grid over the tank, `fluid.spacing`
//! being the cell size, with the moving solids immersed.
//!
//! Why this design:
//! - **No sound speed.** At 0.1 m/s in water the flow is incompressible to one part in 10^8; a
//!   projection method enforces `div u = 0` each step, so the time step follows the flow
//!   (advective CFL and the viscous limit) instead of an artificial sound speed, and the
//!   pressure on the object carries no acoustic ringing.
//! - **Immersed boundaries by BDIM** (boundary data immersion, Weymouth & Yue 2011, the design of
//!   WaterLily.jl) rather than direct forcing (Uhlmann 2005) or the IB projection method (Taira &
//!   Colonius 2007): the fingers and palm move and turn through the grid every step, and BDIM
//!   needs nothing but the solids' signed distance and velocity at the faces: no Lagrangian
//!   markers to redistribute as the hand moves, no spread/interpolate kernels to keep
//!   consistent, no extra saddle-point system. The blend enters the pressure equation as its
//!   coefficient, so the projected field satisfies both incompressibility and the solid's
//!   velocity at once, and thin bodies (fingers two cells thick) stay watertight. The blend's
//!   weight is BDIM's fluid fraction turned into an implicit penalisation with a fixed
//!   relaxation time, so that the answer converges as the step shrinks ([`flow`]).
//! - **Pressure by a hand-written geometric multigrid** ([`poisson`]) as the preconditioner of
//!   conjugate gradients: robust to the near-zero coefficients inside solids.
//! - **Convection by a TVD scheme** ([`advection`]): the Koren-limited third-order upwind
//!   reconstruction stays bounded at cell Reynolds numbers of 10^3.
//! - **Loads**: the sum of the immersed-boundary forcing on the faces the object owns ([`loads`],
//!   the totals of record for a held object), and the thesis's surface integral of pressure and
//!   viscous traction per surface cell (eqs. 4.7-4.8) through BDIM's smoothed surface delta
//!   ([`surface`], the cells' shares and the cross-check), in 2D and 3D.

pub mod advection;
pub mod field;
pub mod flow;
pub mod immersed;
pub mod loads;
pub mod poisson;
pub mod rigid;
pub mod rigid3d;
pub mod surface;
mod run;
mod run3d;
pub mod timing;

pub use run::GridSimulation;
pub use immersed::Immersion;
pub use run3d::{
    simulate_3d, simulate_3d_until, simulate_3d_with_flow, Flow3dSnapshot, Grid3dResult,
    Loads3dSample, Tendency3d, IMMERSION_3D,
};
// The parts the validation tests assemble flows from (the `internals` feature).
#[cfg(feature = "internals")]
pub use {
    field::{for_each_index, Boundaries, Layout, Velocity},
    flow::{Flow, Flow3, GridFlow, StepReport},
    immersed::{FaceSolids, NoSolids, Owner, SolidSample, Solids},
    run::{relaxation_time, smoothing_half_width, WATER_VISCOSITY},
};
