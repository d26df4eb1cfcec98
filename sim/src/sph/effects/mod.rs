//! The optional physics of a step (contract section 4: "only the effects a scene calls for are
//! computed"). Each effect is its own type behind [`Effect`]; [`for_scene`] builds only those a
//! scene asks for, so a fully immersed scene with a fixed object runs none of them and pays
//! nothing. The step calls every hook of every active effect at its place and times each effect
//! under its own name.
//!
//! | effect | when | what |
//! |---|---|---|
//! | [`Gravity`] `gravity` | free surface | body force `g` on the fluid (and on a free object) |
//! | [`FreeSurface`] `free_surface` | free surface | hydrostatic start, no shifting at the surface |
//! | [`BodyForce`] `body_force` | `fluid.body_force` | a uniform acceleration on the fluid (channel flows) |
//! | [`LaminarViscosity`] `laminar_viscosity` | `fluid.viscosity > 0` | Morris et al. (1997) viscous term |
//! | [`RigidBody`] `rigid_body` | `object.motion = "free"` | eqs. 4.9-4.11 for the object |
//! | [`SurfaceSprings`] `object_springs` | `object.compliance` | damped spring network on the surface |
//! | [`FlexibleFingers`] `finger_springs` | `hand.compliance` | torsion springs at the distal joints |

mod body_force;
mod free_surface;
mod gravity;
mod laminar;
mod rigid_body;
mod springs;

pub use body_force::BodyForce;
pub use free_surface::{lattice_gradient_factor, FreeSurface};
pub use gravity::{Gravity, G};
pub use laminar::LaminarViscosity;
pub use rigid_body::RigidBody;
pub use springs::{FlexibleFingers, SurfaceSprings};

use crate::sph::bodies::Solids;
use crate::sph::fluid::Fluid;
use crate::hand::{Hand, LinkState, LINK_COUNT};
use crate::sph::neighbors::Grid;
use crate::sph::physics::Params;
use crate::result::SimResult;
use crate::scene::{Motion, Object, Scene};
use crate::units::Real;

/// The names of every optional effect, as results list them.
pub const NAMES: [&str; 7] = [
    "gravity",
    "free_surface",
    "body_force",
    "laminar_viscosity",
    "rigid_body",
    "object_springs",
    "finger_springs",
];

/// The tightest time-step limit of `effects` (s), infinite when none has one.
pub fn time_step_limit(effects: &[Box<dyn Effect>], prm: &Params) -> Real {
    effects
        .iter()
        .map(|e| e.time_step_limit(prm))
        .fold(Real::INFINITY, Real::min)
}

/// What an effect may read and change during a step.
pub struct World<'a> {
    pub fluid: &'a mut Fluid,
    pub solids: &'a mut Solids,
    pub grid: &'a Grid,
    pub prm: &'a Params,
    /// The object as it is now (a free object's pose changes).
    pub object: Option<&'a mut Object>,
    pub hand: Option<&'a Hand>,
    /// Time at the end of the step being taken (s).
    pub time: Real,
}

/// One optional piece of physics. Every hook does nothing unless the effect needs it.
pub trait Effect: Send {
    /// The name listed in the result's `effects` and `timings`.
    fn name(&self) -> &'static str;

    /// Sets up the initial state, before the first force evaluation.
    fn start(&mut self, _w: &mut World) {}

    /// Moves solid particles for the step of `dt` that just drifted the fluid, from the loads
    /// of the last force evaluation (bodies stage).
    fn move_solids(&mut self, _w: &mut World, _dt: Real) {}

    /// Changes the hand's link states from its prescribed kinematics (flexible fingers).
    fn adjust_links(&self, _links: &mut [LinkState; LINK_COUNT]) {}

    /// Runs after the continuity equation, before the shifting of the next step.
    fn after_density(&mut self, _w: &mut World) {}

    /// Adds accelerations to the fluid (and their reactions to the solids' forces) after the
    /// pressure and artificial-viscosity forces.
    fn accelerate_fluid(&mut self, _w: &mut World) {}

    /// Takes the loads of the new force evaluation (the second half-kick of a body).
    fn take_loads(&mut self, _w: &mut World, _dt: Real) {}

    /// The extra time-step limit this effect needs (s).
    fn time_step_limit(&self, _prm: &Params) -> Real {
        Real::INFINITY
    }

    /// Adds what this effect measured to the result.
    fn report(&self, _r: &mut SimResult) {}
}

/// The effects a checked scene calls for, in the order their hooks run.
pub fn for_scene(scene: &Scene) -> Vec<Box<dyn Effect>> {
    let mut out: Vec<Box<dyn Effect>> = Vec::new();
    if scene.water.has_free_surface() {
        out.push(Box::new(Gravity));
        out.push(Box::new(FreeSurface::new(scene.water)));
    }
    if let Some(a) = scene.body_force {
        out.push(Box::new(BodyForce::new(a)));
    }
    if scene.viscosity > 0.0 {
        out.push(Box::new(LaminarViscosity::new(scene.viscosity)));
    }
    if let Some(o) = &scene.object {
        if o.motion == Motion::Free {
            out.push(Box::new(RigidBody::new(o)));
        }
        if let Some(c) = o.compliance {
            out.push(Box::new(SurfaceSprings::new(c)));
        }
    }
    if let (Some(h), Some(c)) = (&scene.hand, scene.hand_compliance) {
        out.push(Box::new(FlexibleFingers::new(h, c, scene.density)));
    }
    out
}
