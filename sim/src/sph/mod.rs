//! The weakly compressible SPH method (`numerics.method: "sph"`, and what `auto` chooses for a
//! free surface, a compliant object or flexible fingers): the water as particles whose pressure
//! follows Tait's equation of state, the solids as particles too.
//!
//! Why this design:
//! - **Solids as "solidified fluid"** (Adami, Hu & Adams 2012): fingers, object and tank walls
//!   are particles whose pressure is extrapolated from the fluid ([`bodies`], [`physics`]), and
//!   the force on the object is the exact reaction of the fluid-solid pair forces, summed per
//!   surface cell. Momentum is exchanged between fluid and bodies, never created, and the
//!   moment on the object is the sum of `r x F` over its cells (thesis eqs. 4.7-4.8).
//! - **One neighbour search per step** ([`neighbors`]): cell lists whose pairs every force
//!   and the loads reuse.
//! - **Only the effects a scene calls for** ([`effects`]): gravity, the free surface, viscosity,
//!   a free object, springs, each its own type with its hooks and its timing.
//! - **Loads** ([`loads`]): the gauge pressure sampled along the outline and integrated (the
//!   record), the pair reactions as the cross-check.
//!
//! The step and the run: [`simulation`].

pub mod bodies;
pub mod effects;
pub mod fluid;
pub mod kernel;
mod loads;
pub mod neighbors;
pub mod physics;
pub mod simulation;

pub use simulation::Simulation;
