//! A 3D scene on the grid (issue 34): the hand closing on a held object in a closed box of
//! water, the same flow step as the 2D grid's ([`super::flow::GridFlow`] over three axes), the
//! solids sampled anew every step, and the loads on the object two ways: of record from the
//! immersed-boundary forcing (the force and the moment vector about its centre of gravity, step
//! by step and averaged over the approach), and as the cross-check and the surface cells'
//! shares from the surface integral of pressure and traction ([`super::surface::ObjectSurface`],
//! the same code as 2D's).
//!
//! A free object (since 0.4.16) is a 6-DOF rigid body ([`super::rigid3d`]) moved by the surface
//! integral at the cells, as the 2D grid's is: each step the body drifts to the step's end at
//! its velocities, the flow steps with the body's rigid velocity on the faces it owns, the
//! surface band is found anew where the body now is, and its load kicks the velocities. The run
//! ends when it comes within a cell of a wall (`object_at_wall`). `fluid.body_force` accelerates
//! the water alone, so its pressure gradient pushes a free object as buoyancy would.
//!
//! The time step follows the 2D grid's rules in their simplest form: the CFL number
//! (`numerics.cfl`, default 0.5) of the faster of the flow and the hand's fastest point, the
//! viscous limit, a step taken again shorter when the Courant number passes 1, no point of the
//! hand changing its velocity by more than a tenth of its top speed in a step (at CFL 0.5),
//! each step at most 1.2 times the last, at least ten steps a run, the last step landing on
//! contact or on the run's end.

use super::field::{Boundaries, Layout};
use super::flow::Flow3;
use super::immersed::{FaceSolids, Immersion, Owner, SolidSample, Solids};
use super::loads::forcing_load_3d;
use super::rigid3d::{FreeBody3d, FreeBody3dReport};
use super::surface::{ObjectSurface, Quadrature};
use super::run::{
    relaxation_time, smoothing_half_width, ACCEL_STEP_SHARE, DT_GROWTH, WATER_VISCOSITY,
};
use crate::hand3d::{Hand3d, Link3d};
use crate::error::{Instability, SimError};
use crate::hand3d::PlacedHand3d;
use crate::result::EndReason;
use crate::scene::{measured3d, Object3d, Scene3d};
use crate::scene::spec3d::Motion3d;
use crate::units::{Real, Vec2, Vec3};
use std::time::Instant;

/// Solids farther than this many smoothing half-widths from a face are not evaluated exactly
/// there (their bounding spheres say they are beyond the band).
const FAR_BAND: Real = 2.0;
/// The shortest step, as a share of the planned one, that landing on contact may take.
const CONTACT_STEP_FLOOR: Real = 0.25;
/// Steps taken again shorter, at most, when the Courant number passes 1.
const MAX_STEP_RETRIES: usize = 3;
/// Instants sampled to find the hand's fastest point over the run.
const SPEED_SAMPLES: usize = 41;

/// The loads on the object over one step: the immersed-boundary forcing's (of record) and the
/// surface integral's (the cross-check).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct Loads3dSample {
    pub time_s: Real,
    pub force: [Real; 3],
    pub moment: [Real; 3],
    pub surface_force: [Real; 3],
    pub surface_moment: [Real; 3],
}

/// Which way the object tends to move: the mean moment's axis (unit, right-handed: the sense
/// of rotation) and the mean force's direction.
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct Tendency3d {
    pub rotation_axis: Option<[Real; 3]>,
    pub translation: Option<[Real; 3]>,
}

/// The 3D grid's blend (since 0.4.15): first order. Measured on the pinch over the cube at
/// CFL 0.5, averaged over four placements of the grid (`preshape study placement`): -0.1853,
/// -0.1825 and -0.1770 mN m at 6, 5 and 4 mm, against the zeroth-order blend's -0.2191,
/// -0.2133 and -0.2034, both moving toward the same limit (about -0.16 mN m), from 34% to 15%
/// away at 5 mm; the cross-check's spread over the placements 1.9-6.6% instead of 14-33%; the
/// accelerated sphere's effective radius 3.3% too large at 5 mm instead of 4.4%. docs/3d.md
/// ("The first-order blend") gives the rest. The 2D grid keeps the zeroth order until its own
/// study is run again: its datasets and models were made with it.
pub const IMMERSION_3D: Immersion = Immersion::FirstOrder;

/// What a 3D grid run produced.
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct Grid3dResult {
    pub dimension: u32,
    pub method: &'static str,
    /// How the solids were blended into the flow (since 0.4.15; earlier runs: zeroth order).
    pub immersion: Immersion,
    pub end_reason: EndReason,
    pub sim_time_s: Real,
    pub steps: usize,
    /// Cells along x, y and z, and their size (m).
    pub cells: [usize; 3],
    pub spacing: Real,
    pub cfl: Real,
    /// The shares of a cell by which the grid was shifted under the scene along x, y and z
    /// (since 0.4.17; zero unless the scene's `numerics.grid_shift` or a placement study set it).
    pub grid_shift: [Real; 3],
    /// The fluid's force (N) and moment about the object's centre of gravity (N m) over the
    /// last step, from the immersed-boundary forcing.
    pub force: [Real; 3],
    pub moment: [Real; 3],
    /// Their time averages over the run.
    pub mean_force: [Real; 3],
    pub mean_moment: [Real; 3],
    /// The cross-check (since 0.4.9): the mean force and moment from the surface integral of
    /// pressure and viscous traction, which the forcing does not use.
    pub surface_mean_force: [Real; 3],
    pub surface_mean_moment: [Real; 3],
    /// Each surface cell's mean force (N) and moment about the centre of gravity (N m) over
    /// the run, from the surface integral (since 0.4.9; the order of
    /// [`crate::shape3d::Shape3d::surface_cell`]); they sum to the `surface_` means. Empty
    /// without an object.
    pub cell_forces: Vec<[Real; 3]>,
    pub cell_moments: Vec<[Real; 3]>,
    pub tendency: Tendency3d,
    /// The loads step by step.
    pub history: Vec<Loads3dSample>,
    /// Largest `|div u| dt` after any step.
    pub max_volume_error: Real,
    pub max_poisson_iterations: usize,
    pub unconverged_solves: usize,
    pub rejected_steps: usize,
    pub wall_time_s: Real,
    /// How far this resolution is from converged, as the committed 3D study measured it
    /// (since 0.4.8; null before): `None` at a cell or CFL number the study did not run.
    pub preset_error: Option<crate::result::PresetError>,
    /// What `preset_error` covers, or why it is null.
    pub error_note: String,
    /// What a free object did (since 0.4.16; `None` for a held one).
    pub free_body: Option<FreeBody3dReport>,
}

impl Grid3dResult {
    /// `scene` with a free object where this run left it (the scene itself for a held one):
    /// what the bodies at the run's end are drawn from.
    pub fn scene_at_end(&self, scene: &Scene3d) -> Scene3d {
        let mut at_end = scene.clone();
        if let (Some(o), Some(b)) = (at_end.object.as_mut(), &self.free_body) {
            o.pose.origin = Vec3::from_array(b.center);
            o.pose.rotation = crate::units::rotation_rpy(b.orientation_deg.map(Real::to_radians));
        }
        at_end
    }
}

/// The object and the hand at one instant, as the faces see them.
struct Scene3dSolids<'a> {
    object: Option<&'a Object3d>,
    /// The object's rigid motion when it is free.
    free: Option<&'a FreeBody3d>,
    hand: Option<PlacedHand3d<'a>>,
    band: Real,
}

impl Solids<3> for Scene3dSolids<'_> {
    fn sample(&self, x: [Real; 3]) -> SolidSample<3> {
        let p = Vec3::from_array(x);
        let mut best = SolidSample {
            distance: Real::INFINITY,
            velocity: [0.0; 3],
            owner: Owner::Fluid,
        };
        if let Some(o) = self.object {
            best = SolidSample {
                distance: o.sdf(p),
                velocity: self
                    .free
                    .map_or(Vec3::ZERO, |b| b.velocity_at(&o.pose, p))
                    .to_array(),
                owner: Owner::Object,
            };
        }
        if let Some(h) = &self.hand {
            let (d, v) = h.sample(p, self.band);
            if d < best.distance {
                best = SolidSample {
                    distance: d,
                    velocity: v.to_array(),
                    owner: Owner::Hand,
                };
            }
        }
        best
    }
}

/// The largest `|of(link, local point)|` of the palm (at its origin) and of every fingertip over
/// `[t0, t1]`, at `samples` instants: a speed or an acceleration.
fn fastest(hand: &Hand3d, t0: Real, t1: Real, samples: usize, of: fn(&Link3d, Vec3) -> Vec3) -> Real {
    let mut fastest: Real = 0.0;
    for k in 0..samples {
        let t = t0 + (t1 - t0) * k as Real / (samples - 1).max(1) as Real;
        let state = hand.state_at(t);
        fastest = fastest.max(of(&state.palm, Vec3::ZERO).length());
        for (f, [_, distal]) in hand.fingers.iter().zip(&state.fingers) {
            fastest = fastest.max(of(distal, Vec3::new(f.links[1], 0.0, 0.0)).length());
        }
    }
    fastest
}

/// The fastest speed of any fingertip or of the palm over the run (m/s), at least 1 mm/s.
fn fastest_point_speed(scene: &Scene3d) -> Real {
    scene.hand.as_ref().map_or(0.0, |hand| {
        fastest(hand, 0.0, scene.duration, SPEED_SAMPLES, Link3d::velocity_at)
    })
    .max(1e-3)
}

/// A free object's buoyant speed under the body force on the water (m/s,
/// [`crate::units::buoyant_speed`] over its bounding diameter), as the 2D grid's; zero without
/// both.
fn buoyant_speed(scene: &Scene3d) -> Real {
    match (&scene.object, scene.body_force) {
        (Some(o), Some(g)) if o.motion == Motion3d::Free => {
            let size = 2.0 * o.shape.half_extents().length();
            crate::units::buoyant_speed(g.length(), size, o.density, scene.density)
        }
        _ => 0.0,
    }
}

fn to_array(v: Vec3) -> [Real; 3] {
    v.to_array()
}

fn unit(v: Vec3) -> Option<[Real; 3]> {
    (v.length() > 0.0 && v.is_finite()).then(|| v.normalize().to_array())
}

/// The flow at the end of a 3D run, cell by cell (x fastest), for ParaView
/// ([`crate::output::flow3d`]).
#[derive(Debug, Clone)]
pub struct Flow3dSnapshot {
    pub cells: [usize; 3],
    /// The first cell's corner and the cells' size (m).
    pub origin: [Real; 3],
    pub spacing: [Real; 3],
    pub time_s: Real,
    /// The velocity at each cell's centre (m/s, the mean of its faces').
    pub velocity: Vec<[Real; 3]>,
    /// The pressure (Pa, less its mean).
    pub pressure: Vec<Real>,
    /// The signed distance to the nearest solid, object or hand (m, negative inside).
    pub solid_distance: Vec<Real>,
}

/// Simulates `scene` on the grid to contact or to its duration.
pub fn simulate_3d(scene: &Scene3d) -> Result<Grid3dResult, SimError> {
    simulate_3d_with_flow(scene).map(|(r, _)| r)
}

/// The same, with the flow at the end.
pub fn simulate_3d_with_flow(scene: &Scene3d) -> Result<(Grid3dResult, Flow3dSnapshot), SimError> {
    simulate_3d_until(scene, &|| None)
}

/// The same, asking `stop` before every step: a reason ends the run with
/// [`SimError::Stopped`] at the time reached (the service's request deadline).
pub fn simulate_3d_until(
    scene: &Scene3d,
    stop: &(dyn Fn() -> Option<String> + Sync),
) -> Result<(Grid3dResult, Flow3dSnapshot), SimError> {
    let started = Instant::now();
    // The object where it is now (a free one moves) and its rigid-body state.
    let mut object = scene.object.clone();
    let mut free = object
        .as_ref()
        .filter(|o| o.motion == Motion3d::Free)
        .map(|o| FreeBody3d::new(o, scene.density));
    let cfl = scene.cfl;
    let size = scene.tank.to_array();
    let mut layout = Layout::<3>::over(size, scene.spacing);
    if let Some(o) = &scene.object {
        let h = layout.h;
        let centre = o.pose.origin.to_array();
        layout = layout.centred_on_point(std::array::from_fn(|a| {
            centre[a] + scene.grid_shift[a] * h[a]
        }));
    }
    let nu = if scene.viscosity > 0.0 {
        scene.viscosity
    } else {
        WATER_VISCOSITY
    };
    let mut flow = Flow3::new(layout, Boundaries::closed(), nu, scene.density);
    let g = scene.body_force.unwrap_or(Vec3::ZERO);
    flow.body_force = g.to_array();
    let h = layout.h.iter().fold(layout.h[0], |m, h| m.min(*h));
    let body_speed = fastest_point_speed(scene).max(buoyant_speed(scene));
    flow.relaxation_time = Some(relaxation_time(h, body_speed));
    let eps = smoothing_half_width(&layout);
    let dt_max = (cfl * h * h / (6.0 * nu)).min(scene.duration / 10.0);
    let mut growth_base = Real::INFINITY;
    let solids_at = |t: Real, object: Option<&Object3d>, free: Option<&FreeBody3d>| {
        let solids = Scene3dSolids {
            object,
            free,
            hand: scene.hand.as_ref().map(|hd| hd.placed(hd.state_at(t))),
            band: FAR_BAND * eps,
        };
        FaceSolids::sample_for(&layout, &solids, eps, IMMERSION_3D)
    };
    // A held object's surface band is found once, a free one's every step where it has moved,
    // at the cells: the exact-surface quadrature's patches jump as the body moves (docs/3d.md
    // "A free object").
    let quadrature = if free.is_some() {
        Quadrature::AtCells
    } else {
        Quadrature::AtSurface
    };
    let surface_of = |o: &Object3d| ObjectSurface::<3>::new(&layout, o, eps, quadrature);
    let mut surface = object.as_ref().map(surface_of);
    let cells = surface.as_ref().map_or(0, ObjectSurface::cells);
    let (mut cell_force_integral, mut cell_moment_integral) =
        (vec![Vec3::ZERO; cells], vec![Vec3::ZERO; cells]);
    // The hand's surface points, built once: each step places them to measure the gap.
    let hand_points = scene.hand_surface();
    let mut time = 0.0;
    let mut history = Vec::new();
    let (mut max_volume_error, mut max_iterations, mut unconverged, mut rejected) =
        (0.0 as Real, 0, 0, 0);
    let mut flow_speed: Real = 0.0;
    let end_reason = loop {
        let gap = scene.gap_to(object.as_ref(), &hand_points, time);
        if gap.is_some_and(|g| g <= scene.contact_gap) {
            break EndReason::Contact;
        }
        if time >= scene.duration * (1.0 - 1e-12) {
            break EndReason::MaxTime;
        }
        if free.is_some() && object.as_ref().is_some_and(|o| at_wall(o, size, h)) {
            break EndReason::ObjectAtWall;
        }
        if let Some(reason) = stop() {
            return Err(SimError::Stopped {
                time_s: time,
                reason,
            });
        }
        let mut planned = (cfl * h / flow_speed.max(body_speed))
            .min(dt_max)
            .min(DT_GROWTH * growth_base);
        if let Some(hand) = &scene.hand {
            let allowed = cfl * ACCEL_STEP_SHARE * body_speed;
            let a = fastest(hand, time, time + planned, 5, Link3d::acceleration_at);
            if a * planned > allowed {
                planned = (allowed / a).max(1e-3 * planned);
            }
        }
        growth_base = planned;
        let mut dt = planned;
        if let Some(g) = gap {
            let room = g - scene.contact_gap;
            dt = dt.min((room / body_speed).max(CONTACT_STEP_FLOOR * planned));
        }
        let left = scene.duration - time;
        if left <= (1.0 + CONTACT_STEP_FLOOR) * dt {
            dt = left;
        }
        let dt = dt.max(1e-12);
        let saved = flow.saved_state();
        let (pose_before, free_before) = (object.clone(), free.clone());
        let mut dt_taken = dt;
        let mut report;
        let mut retries = 0;
        loop {
            // A free object drifts to the step's end at its velocities, as the hand is placed
            // there by its motion.
            if let (Some(b), Some(o)) = (free.as_mut(), object.as_mut()) {
                b.drift(o, dt_taken);
            }
            flow.solids = solids_at(time + dt_taken, object.as_ref(), free.as_ref());
            report = flow.step(dt_taken);
            let vmax = flow.vel.max_centre_speed(&layout);
            let object_speed = match (&free, &object) {
                (Some(b), Some(o)) => b.fastest_speed(o.shape.half_extents().length()),
                _ => 0.0,
            };
            let courant = vmax.max(body_speed).max(object_speed) * dt_taken / h;
            if !vmax.is_finite() {
                return Err(SimError::Unstable(Instability {
                    step: history.len() as u64,
                    time_s: time,
                    position: Vec2::ZERO,
                    what: "the 3D flow's velocity is not finite".into(),
                }));
            }
            if courant <= 1.0 || retries == MAX_STEP_RETRIES {
                flow_speed = vmax;
                break;
            }
            retries += 1;
            rejected += 1;
            flow.restore(saved.clone());
            (object, free) = (pose_before.clone(), free_before.clone());
            dt_taken = cfl * h / vmax.max(object_speed);
        }
        time += dt_taken;
        max_volume_error = max_volume_error.max(report.volume_error);
        for r in &report.poisson {
            max_iterations = max_iterations.max(r.iterations);
            unconverged += usize::from(!r.converged);
        }
        let (force, moment) = match &object {
            // Inside the object the grid's water moves with it (held, or free) against the body
            // force on the water: the forcing that takes is added back.
            Some(o) => forcing_load_3d(&flow, Owner::Object, o.pose.origin, dt_taken, |x| {
                free.as_ref().map_or(Vec3::ZERO, |b| b.acceleration_at(&o.pose, x)) - g
            }),
            None => (Vec3::ZERO, Vec3::ZERO),
        };
        if free.is_some() {
            surface = object.as_ref().map(surface_of);
        }
        let on_surface = surface.as_ref().map(|s| s.surface_loads(&flow)).unwrap_or_default();
        // A free object is moved by the surface integral, as the 2D grid's is: the forcing
        // reads an accelerating body's added mass high (loads.rs; docs/3d.md "A free object").
        if let (Some(b), Some(o)) = (free.as_mut(), object.as_ref()) {
            b.kick(on_surface.force, on_surface.moment, dt_taken);
            b.record(time, &o.pose);
        }
        for (sum, f) in cell_force_integral.iter_mut().zip(&on_surface.cell_forces) {
            *sum += *f * dt_taken;
        }
        for (sum, m) in cell_moment_integral.iter_mut().zip(&on_surface.cell_moments) {
            *sum += *m * dt_taken;
        }
        history.push(Loads3dSample {
            time_s: time,
            force: to_array(force),
            moment: to_array(moment),
            surface_force: to_array(on_surface.force),
            surface_moment: to_array(on_surface.moment),
        });
    };
    // Time averages: each step's loads held over that step.
    let mean_of = |of: fn(&Loads3dSample) -> [Real; 3]| {
        let (mut sum, mut before) = (Vec3::ZERO, 0.0);
        for s in &history {
            sum += Vec3::from_array(of(s)) * (s.time_s - before);
            before = s.time_s;
        }
        if time > 0.0 {
            sum / time
        } else {
            sum
        }
    };
    let (mean_force, mean_moment) = (mean_of(|s| s.force), mean_of(|s| s.moment));
    let (surface_mean_force, surface_mean_moment) =
        (mean_of(|s| s.surface_force), mean_of(|s| s.surface_moment));
    let per_time = |v: Vec<Vec3>| -> Vec<[Real; 3]> {
        v.into_iter()
            .map(|x| to_array(if time > 0.0 { x / time } else { x }))
            .collect()
    };
    let last = history.last().copied();
    let snapshot = snapshot(scene, object.as_ref(), &flow, time);
    let result = Grid3dResult {
        dimension: 3,
        method: "grid",
        immersion: IMMERSION_3D,
        end_reason,
        sim_time_s: time,
        steps: history.len(),
        cells: layout.n,
        spacing: h,
        cfl,
        grid_shift: scene.grid_shift,
        force: last.map_or([0.0; 3], |s| s.force),
        moment: last.map_or([0.0; 3], |s| s.moment),
        mean_force: to_array(mean_force),
        mean_moment: to_array(mean_moment),
        surface_mean_force: to_array(surface_mean_force),
        surface_mean_moment: to_array(surface_mean_moment),
        cell_forces: per_time(cell_force_integral),
        cell_moments: per_time(cell_moment_integral),
        tendency: Tendency3d {
            rotation_axis: unit(mean_moment),
            translation: unit(mean_force),
        },
        history,
        max_volume_error,
        max_poisson_iterations: max_iterations,
        unconverged_solves: unconverged,
        rejected_steps: rejected,
        wall_time_s: started.elapsed().as_secs_f64(),
        // The cell the scene asked for (the study's ladder), which the tank's whole number of
        // cells may adjust by a fraction of a cell's share (`spacing` reports the one run).
        preset_error: measured3d::grid_3d_measured_error(scene.spacing, cfl),
        error_note: error_note(scene.spacing, cfl),
        free_body: match (&free, &object) {
            (Some(b), Some(o)) => Some(b.report(&o.pose)),
            _ => None,
        },
    };
    Ok((result, snapshot))
}

/// Whether the object comes within `margin` of a wall of the tank `[0, size]` (its reach along
/// each axis from [`crate::shape3d::Shape3d::reach_along`], exact for a turned body).
fn at_wall(o: &Object3d, size: [Real; 3], margin: Real) -> bool {
    (0..3).any(|a| {
        let mut axis = Vec3::ZERO;
        axis[a] = 1.0;
        let reach = o.shape.reach_along(o.pose.rotation.transpose() * axis);
        let c = o.pose.origin[a];
        c - reach < margin || c + reach > size[a] - margin
    })
}

/// The flow's cell-centred fields at `time`, with the solids where they are then.
fn snapshot(scene: &Scene3d, object: Option<&Object3d>, flow: &Flow3, time: Real) -> Flow3dSnapshot {
    let l = flow.layout;
    let hand = scene.hand.as_ref().map(|hd| hd.placed(hd.state_at(time)));
    let cells: usize = l.n.iter().product();
    let (mut velocity, mut solid_distance) = (Vec::with_capacity(cells), Vec::with_capacity(cells));
    for k in 0..l.n[2] {
        for j in 0..l.n[1] {
            for i in 0..l.n[0] {
                velocity.push(flow.vel.centre([i, j, k]));
                let x = Vec3::from_array(l.centre([i, j, k]));
                let object = object.map_or(Real::INFINITY, |o| o.sdf(x));
                let fingers = hand.as_ref().map_or(Real::INFINITY, |h| h.sample(x, Real::INFINITY).0);
                solid_distance.push(object.min(fingers));
            }
        }
    }
    Flow3dSnapshot {
        cells: l.n,
        origin: l.origin,
        spacing: l.h,
        time_s: time,
        velocity,
        pressure: flow.pressure.clone(),
        solid_distance,
    }
}

/// What a 3D run's `preset_error` covers, or why it has none.
fn error_note(spacing: Real, cfl: Real) -> String {
    let cells: Vec<String> = measured3d::grid_3d_measured_cells().map(|c| format!("{} mm", 1e3 * c)).collect();
    if measured3d::grid_3d_measured_error(spacing, cfl).is_some() {
        format!(
            "measured by the 3D study ({}) on two scenes, the pinch and the five-finger hand \
             over the cube, the worse of the two: another scene's error may differ",
            measured3d::GRID_3D_STUDY
        )
    } else {
        format!(
            "not measured at this resolution: the 3D study ({}) ran cells of {} at CFL {}",
            measured3d::GRID_3D_STUDY,
            cells.join(", "),
            measured3d::GRID_3D_MEASURED_CFL
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape3d::{Pose3d, Shape3d};
    use crate::units::rotation_rpy;

    /// A cube 0.12 m from a wall clears it square on and touches it turned by 45 degrees
    /// (its edge then reaches 0.1 sqrt(2) = 0.141 m).
    #[test]
    fn a_turned_cube_reaches_the_wall_its_corners_reach() {
        let cube = |yaw_deg: Real| Object3d {
            shape: Shape3d::Box {
                half: Vec3::splat(0.1),
            },
            pose: Pose3d {
                origin: Vec3::new(0.12, 0.3, 0.3),
                rotation: rotation_rpy([0.0, 0.0, yaw_deg.to_radians()]),
            },
            motion: Motion3d::Free,
            density: 1000.0,
            cells_per_edge: 4,
        };
        let size = [0.6; 3];
        assert!(!at_wall(&cube(0.0), size, 0.01));
        assert!(at_wall(&cube(45.0), size, 0.01));
        assert!(at_wall(&cube(0.0), size, 0.03));
    }
}
