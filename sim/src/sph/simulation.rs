//! One run of a scene: building the particles, stepping them, measuring the object, ending at
//! contact or at `duration_s`, and summarising the result.
//!
//! The step is kick-drift-kick velocity Verlet (symplectic, one force evaluation per step;
//! Adami, Hu & Adams 2013) and reads top to bottom as its stages; the optional effects a scene
//! asks for ([`crate::sph::effects`]) run their hooks between them.

use crate::hand::hand_sdf;
use crate::sph::bodies::Solids;
use crate::sph::effects::{self, Effect, Gravity, World};
use crate::error::{Instability, SceneError, SimError};
use crate::sph::fluid::Fluid;
use crate::geometry::SurfacePoint;
use crate::hand::{Hand, LinkState, LINK_COUNT};
use crate::sph::kernel::Kernel;
use crate::measure::{History, Loads};
use crate::sph::neighbors::{Grid, Pairs};
use crate::sph::physics::{self, Gauge, Params, Tait};
use crate::result::{Diagnostics, EndReason, ParticleCounts, Resolution, SimResult};
use crate::scene::{Method, Motion, Scene};
use crate::summary::{summarise, RunRecord};
use crate::units::{Real, Vec2};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::time::{Duration, Instant};

/// A fluid particle whose density strays this far from rest means the run has broken down
/// (it is stopped); the trusted regime is under 3%.
const DENSITY_DEVIATION_LIMIT: Real = 0.2;
/// Fluid is kept this many spacings clear of solid outlines when the tank is filled.
const FILL_CLEARANCE: Real = 0.45;

/// Iterations of the fill's packing. The gap to close is up to a spacing and each iteration
/// moves a particle at most a tenth of one; measured on the pinches, the palms and a fast-closing
/// hand (with the shift bounded by the particle's own motion, before the bound's floor and the
/// hand's filled hinges), the run's density deviation is flat from 30 to 70 iterations
/// (2.2-2.7% on the palm at 8 m/s, 2.8-2.9% on the hand closing in 4 ms) and the mean shift
/// stops shrinking after 30-45 (beyond that the lattice far from any solid slowly starts to
/// drift). Each costs a neighbour search and a continuity pass, about half a step (0.02 s of a
/// 2 s palm run).
const PACKING_ITERATIONS: usize = 50;

/// The stages of a step, timed separately.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Stage {
    /// The fill's packing before the first step ([`physics::shifting::pack_step`]).
    Packing,
    Integrate,
    Shifting,
    Bodies,
    Neighbours,
    Continuity,
    Momentum,
    Measure,
    /// An optional effect, by its name (all its hooks together).
    Effect(&'static str),
}

impl Stage {
    fn name(self) -> &'static str {
        match self {
            Stage::Packing => "packing",
            Stage::Integrate => "integrate",
            Stage::Shifting => "shifting",
            Stage::Bodies => "bodies",
            Stage::Neighbours => "neighbours",
            Stage::Continuity => "continuity",
            Stage::Momentum => "momentum",
            Stage::Measure => "measure",
            Stage::Effect(name) => name,
        }
    }
}

/// A running simulation. The scene and particles belong to it; outputs read it between steps.
pub struct Simulation {
    scene: Scene,
    prm: Params,
    fluid: Fluid,
    solids: Solids,
    grid: Grid,
    time: Real,
    steps: u64,
    dt: Real,
    dt_floor: Real,
    history: History,
    timings: BTreeMap<Stage, Duration>,
    outline: Vec<(usize, Vec2)>,
    /// Where the object's surface pressure is sampled.
    surface: Vec<SurfacePoint>,
    gap: Option<Real>,
    /// The distance between the two fingers now (m).
    finger_gap: Option<Real>,
    /// A free object came within a spacing of a wall: the run ends (contact with the tank is
    /// not modelled).
    object_at_wall: bool,
    max_density_deviation: Real,
    max_speed: Real,
    /// Largest fluid speed at the last step (m/s).
    max_speed_now: Real,
    min_dt: Real,
    max_dt: Real,
    /// Names of the physics that runs: the core's and the optional effects'.
    effect_names: Vec<&'static str>,
    /// The optional effects this scene asked for (see [`crate::sph::effects`]).
    effects: Vec<Box<dyn Effect>>,
    /// Every fluid particle's neighbours at the current positions.
    pairs: Pairs,
    /// The largest flow speed the scene's drivers make ([`physics::driven_speed`], m/s).
    driven_speed: Real,
}

impl Simulation {
    /// Builds the particles of a checked scene and evaluates the forces at t = 0.
    pub fn new(scene: Scene) -> Result<Simulation, SimError> {
        let dx = scene.spacing;
        let nx = (scene.tank.width / dx).round() as usize;
        let ny = (scene.tank.height / dx).round() as usize;
        let lattice = Vec2::new(
            scene.tank.width / nx as Real,
            scene.tank.height / ny as Real,
        );
        let kernel = Kernel::new(scene.numerics.kernel, scene.smoothing_length());
        let support = kernel.support();
        let layers = (support / lattice.min_element()).ceil() as usize;
        let rho0 = scene.density;
        let solids = Solids::build(
            &scene.tank,
            lattice,
            layers,
            scene.object.as_ref(),
            scene.hand.as_ref(),
            dx,
            support + dx,
        );
        let links0 = scene.hand.as_ref().map(|h| h.links_at(0.0));
        let fluid = Fluid::fill(nx, ny, lattice, rho0, |p| {
            let clear_of_object = scene
                .object
                .as_ref()
                .is_none_or(|o| o.sdf(p) >= FILL_CLEARANCE * dx);
            let clear_of_hand = match (&scene.hand, &links0) {
                (Some(h), Some(l)) => hand_sdf(h, l, p) >= FILL_CLEARANCE * dx,
                _ => true,
            };
            clear_of_object && clear_of_hand && scene.water.contains(p)
        });
        let total = fluid.len() + solids.len();
        if total > crate::scene::MAX_PARTICLES {
            return Err(SceneError::new(
                "fluid.spacing",
                format!(
                    "{total} particles exceed the limit of {}",
                    crate::scene::MAX_PARTICLES
                ),
            )
            .into());
        }
        let body_speed = scene
            .hand
            .as_ref()
            .map_or(0.0, |h| h.max_point_speed(scene.duration));
        let free_surface = scene.water.has_free_surface();
        let eos = Tait::for_scene(&scene, rho0, body_speed);
        let driven_speed = physics::driven_speed(&scene, body_speed);
        let c0 = eos.c0;
        let mut prm = Params {
            kernel,
            eos,
            fluid_mass: fluid.mass,
            alpha: scene.numerics.artificial_viscosity,
            delta: scene.numerics.density_diffusion,
            gravity: if free_surface {
                Gravity::acceleration()
            } else {
                Vec2::ZERO
            },
            spacing: dx,
            mirror_walls: free_surface,
            balanced_gravity: Vec2::ZERO,
        };
        if free_surface {
            prm.balanced_gravity = prm.gravity * effects::lattice_gradient_factor(&prm);
        }
        let pad = (layers as Real + 2.0) * lattice.max_element() + support;
        let grid = if scene.tank.periodic_x {
            Grid::periodic_x(scene.tank.width, -pad, scene.tank.height + pad, support)
        } else {
            Grid::new(
                Vec2::splat(-pad),
                Vec2::new(scene.tank.width + pad, scene.tank.height + pad),
                support,
            )
        };
        let effects = effects::for_scene(&scene);
        let dt0 = physics::stable_time_step(scene.numerics.cfl(), kernel.h(), c0, body_speed, 0.0)
            .min(effects::time_step_limit(&effects, &prm));
        let mut effect_names = vec!["pressure", "artificial_viscosity", "wall_boundary"];
        if prm.delta > 0.0 {
            effect_names.push("density_diffusion");
        }
        if scene.numerics.particle_shifting {
            effect_names.push("particle_shifting");
        }
        if scene.hand.is_some() {
            effect_names.push("hand_kinematics");
        }
        effect_names.extend(effects.iter().map(|e| e.name()));
        let outline = scene
            .hand
            .as_ref()
            .map(|h| h.outline(dx))
            .unwrap_or_default();
        let surface = scene
            .object
            .as_ref()
            .map(|o| o.shape.surface_points(0.5 * dx))
            .unwrap_or_default();
        let mut sim = Simulation {
            scene,
            prm,
            fluid,
            solids,
            grid,
            time: 0.0,
            steps: 0,
            dt: dt0,
            dt_floor: 1e-4 * dt0,
            history: History::default(),
            timings: BTreeMap::new(),
            outline,
            surface,
            gap: None,
            finger_gap: None,
            object_at_wall: false,
            max_density_deviation: 0.0,
            max_speed: 0.0,
            max_speed_now: 0.0,
            min_dt: Real::INFINITY,
            max_dt: 0.0,
            effect_names,
            effects,
            pairs: Pairs::default(),
            driven_speed,
        };
        if sim.scene.numerics.particle_shifting {
            sim.timed(Stage::Packing, |s| s.pack_fill())?;
        }
        sim.with_effects(|e, w| e.start(w));
        sim.rebuild_neighbours()?;
        sim.update_pressure();
        sim.compute_forces();
        sim.with_effects(|e, w| e.take_loads(w, 0.0));
        sim.measure()?;
        Ok(sim)
    }

    /// Packs the lattice fill against the solids before the first step
    /// ([`physics::shifting::pack_step`], [`PACKING_ITERATIONS`] times).
    fn pack_fill(&mut self) -> Result<(), Instability> {
        let (h, dx) = (self.prm.kernel.h(), self.scene.spacing);
        let support = self.prm.kernel.support();
        let water = self.scene.water;
        for _ in 0..PACKING_ITERATIONS {
            self.rebuild_neighbours()?;
            physics::density_rate(&mut self.fluid, &self.solids, &self.pairs, &self.prm);
            physics::shifting::pack_step(&mut self.fluid, h, dx, |x| {
                water.surface_distance(x) < support
            });
        }
        Ok(())
    }

    /// Advances one time step.
    pub fn step(&mut self) -> Result<(), Instability> {
        let dt = self.dt.min(self.scene.duration - self.time).max(1e-12);
        self.timed(Stage::Integrate, |s| s.kick_and_drift(dt));
        self.timed(Stage::Shifting, |s| {
            s.shift_particles(dt);
            s.wrap_periodic();
        });
        self.time += dt;
        self.steps += 1;
        self.with_effects(|e, w| e.move_solids(w, dt));
        self.timed(Stage::Bodies, |s| s.move_bodies());
        self.timed(Stage::Neighbours, |s| s.rebuild_neighbours())?;
        self.timed(Stage::Continuity, |s| s.integrate_density(dt));
        self.with_effects(|e, w| e.after_density(w));
        self.compute_forces();
        self.with_effects(|e, w| e.take_loads(w, dt));
        self.timed(Stage::Integrate, |s| s.kick(dt));
        self.min_dt = self.min_dt.min(dt);
        self.max_dt = self.max_dt.max(dt);
        self.timed(Stage::Measure, |s| s.measure())
    }

    /// When the run will end: the first time the hand's exact kinematics bring it within the
    /// contact gap of the (fixed) object, or `duration_s`.
    pub fn predicted_end_time(&self) -> Real {
        crate::contact::predicted_end_time(&self.scene, &self.outline)
    }

    /// Why the run is over, or `None` while it goes on.
    pub fn end_reason(&self) -> Option<EndReason> {
        crate::contact::end_reason(
            &self.scene,
            self.time,
            self.object_at_wall,
            self.gap,
            self.finger_gap,
        )
    }

    /// Steps until contact or `duration_s`, calling `observe` after every step; a run whose
    /// numbers stop being physical ends there ([`SimResult::ended_unstable`]).
    pub fn run(&mut self, mut observe: impl FnMut(&Simulation)) -> Result<SimResult, SimError> {
        let start = Instant::now();
        while self.end_reason().is_none() {
            if let Err(i) = self.step() {
                return self.result(start.elapsed()).ended_unstable(i);
            }
            observe(self);
        }
        Ok(self.result(start.elapsed()))
    }

    // ----- the stages -----

    /// Runs one hook of every active effect, each timed under its own name.
    fn with_effects(&mut self, mut hook: impl FnMut(&mut dyn Effect, &mut World)) {
        let mut effects = std::mem::take(&mut self.effects);
        for e in effects.iter_mut() {
            let t0 = Instant::now();
            let mut world = World {
                fluid: &mut self.fluid,
                solids: &mut self.solids,
                grid: &self.grid,
                prm: &self.prm,
                object: self.scene.object.as_mut(),
                hand: self.scene.hand.as_ref(),
                time: self.time,
            };
            hook(e.as_mut(), &mut world);
            *self.timings.entry(Stage::Effect(e.name())).or_default() += t0.elapsed();
        }
        self.effects = effects;
    }

    /// The hand's link states now: its prescribed kinematics, as the effects change them.
    fn current_links(&self) -> Option<[LinkState; LINK_COUNT]> {
        self.scene.hand.as_ref().map(|h| {
            let mut links = h.links_at(self.time);
            for e in &self.effects {
                e.adjust_links(&mut links);
            }
            links
        })
    }

    fn timed<T>(&mut self, stage: Stage, f: impl FnOnce(&mut Self) -> T) -> T {
        let t0 = Instant::now();
        let r = f(self);
        *self.timings.entry(stage).or_default() += t0.elapsed();
        r
    }

    /// `v += dt/2 a; x += dt v`.
    fn kick_and_drift(&mut self, dt: Real) {
        let f = &mut self.fluid;
        for ((x, v), a) in f.pos.iter_mut().zip(f.vel.iter_mut()).zip(&f.acc) {
            *v += *a * (0.5 * dt);
            *x += *v * dt;
        }
    }

    /// Particle shifting with the concentration gradient of the last evaluation.
    fn shift_particles(&mut self, dt: Real) {
        if self.scene.numerics.particle_shifting {
            let u = self.max_speed_now;
            physics::shifting::shift(
                &mut self.fluid,
                self.prm.kernel.h(),
                self.scene.spacing,
                u,
                self.driven_speed,
                dt,
            );
        }
    }

    /// In a periodic tank, brings every fluid particle back into `[0, W)`.
    fn wrap_periodic(&mut self) {
        if let Some(w) = self.grid.period() {
            for x in self.fluid.pos.iter_mut() {
                x.x = x.x.rem_euclid(w);
            }
        }
    }

    /// `v += dt/2 a`.
    fn kick(&mut self, dt: Real) {
        let f = &mut self.fluid;
        for (v, a) in f.vel.iter_mut().zip(&f.acc) {
            *v += *a * (0.5 * dt);
        }
    }

    /// Places the hand's particles by its exact kinematics at the current time (as flexible
    /// fingers deflect them).
    fn move_bodies(&mut self) {
        if let Some(links) = self.current_links() {
            self.solids.move_hand(&links);
        }
    }

    /// Bins the particles by cell (reordering the fluid) and finds every fluid particle's
    /// neighbours for the step's passes.
    fn rebuild_neighbours(&mut self) -> Result<(), Instability> {
        self.grid
            .rebuild(&mut self.fluid, &self.solids)
            .map_err(|e| self.instability(e.position, "a particle left the tank"))?;
        let support = self.prm.kernel.support();
        self.pairs
            .find(&self.grid, &self.fluid.pos, &self.solids.pos, support);
        Ok(())
    }

    /// `rho^{n+1} = rho^n + dt (drho/dt)`, the rate at the new positions and the half-step
    /// velocities, and its pressure.
    fn integrate_density(&mut self, dt: Real) {
        physics::density_rate(&mut self.fluid, &self.solids, &self.pairs, &self.prm);
        let f = &mut self.fluid;
        for (r, d) in f.rho.iter_mut().zip(&f.drho) {
            *r += dt * d;
        }
        self.update_pressure();
    }

    fn update_pressure(&mut self) {
        let eos = self.prm.eos;
        let f = &mut self.fluid;
        f.pressure
            .par_iter_mut()
            .zip(&f.rho)
            .with_min_len(physics::CHUNK)
            .for_each(|(p, r)| *p = eos.pressure(*r));
    }

    /// The pressure and artificial-viscosity forces (momentum stage), then the effects' forces.
    fn compute_forces(&mut self) {
        self.timed(Stage::Momentum, |s| {
            physics::accelerations(&mut s.fluid, &s.solids, &s.pairs, &s.prm);
            let measured = s.solids.object.start..s.solids.hand.end;
            physics::solid_forces(
                &mut s.solids,
                measured,
                &s.fluid,
                &s.grid,
                &s.prm,
                Gauge::Relative,
            );
        });
        self.with_effects(|e, w| e.accelerate_fluid(w));
    }

    /// Records the loads, checks that the state is still physical and picks the next step.
    fn measure(&mut self) -> Result<(), Instability> {
        let rho0 = self.prm.eos.rho0;
        let (mut vmax, mut amax, mut dev) = (0.0 as Real, 0.0 as Real, 0.0 as Real);
        let mut worst = 0;
        for i in 0..self.fluid.len() {
            let (v, a, r) = (self.fluid.vel[i], self.fluid.acc[i], self.fluid.rho[i]);
            if !(v.is_finite() && a.is_finite() && r.is_finite()) {
                return Err(self.instability(self.fluid.pos[i], "a non-finite velocity or density"));
            }
            let d = (r - rho0).abs() / rho0;
            if d > dev {
                dev = d;
                worst = i;
            }
            vmax = vmax.max(v.length());
            amax = amax.max(a.length());
        }
        if dev > DENSITY_DEVIATION_LIMIT {
            // The result of the steps before says how far off this one was.
            self.max_density_deviation = self.max_density_deviation.max(dev);
            return Err(self.instability(
                self.fluid.pos[worst],
                &format!(
                    "density {:.1}% from rest (limit {:.0}%): the flow outran the sound speed \
                     {:.2} m/s; raise numerics.sound_speed_factor or lower the speeds",
                    100.0 * dev,
                    100.0 * DENSITY_DEVIATION_LIMIT,
                    self.prm.eos.c0
                ),
            ));
        }
        self.max_density_deviation = self.max_density_deviation.max(dev);
        self.max_speed = self.max_speed.max(vmax);
        self.max_speed_now = vmax;
        let body_speed = self.solids.vel[self.solids.hand.clone()]
            .iter()
            .fold(0.0 as Real, |m, v| m.max(v.length()));
        self.dt = physics::stable_time_step(
            self.scene.numerics.cfl(),
            self.prm.kernel.h(),
            self.prm.eos.c0,
            vmax.max(body_speed),
            amax,
        )
        .min(effects::time_step_limit(&self.effects, &self.prm));
        if self.dt < self.dt_floor {
            return Err(self.instability(
                self.fluid.pos[worst],
                &format!(
                    "the time step collapsed to {:.3e} s (accelerations up to {amax:.3e} m/s^2)",
                    self.dt
                ),
            ));
        }
        if let Some(obj) = &self.scene.object {
            let loads =
                Loads::of_surface_pressure(obj, &self.surface, &self.fluid, &self.grid, &self.prm);
            let reaction = Loads::of_reactions(
                &self.solids,
                obj.shape.cell_count(),
                obj.center_of_gravity(),
            );
            self.history.push(self.time, loads, reaction.moment);
            if obj.motion == Motion::Free {
                let at_wall = crate::contact::point_at_wall(
                    &self.scene.tank,
                    self.scene.spacing,
                    self.surface.iter().map(|pt| obj.to_world(pt.local)),
                );
                self.object_at_wall |= at_wall.is_some();
            }
            if let Some(links) = self.current_links() {
                let frame = obj.frame();
                self.gap = Some(Hand::outline_distance(&self.outline, &links, |p| {
                    obj.distance_in(&frame, p)
                }));
            }
        } else {
            self.history.push(self.time, Loads::default(), 0.0);
        }
        if let (Some(hand), Some(links)) = (&self.scene.hand, self.current_links()) {
            self.finger_gap = Some(hand.finger_gap(&self.outline, &links));
        }
        Ok(())
    }

    fn instability(&self, position: Vec2, what: &str) -> Instability {
        Instability {
            step: self.steps,
            time_s: self.time,
            position,
            what: what.to_string(),
        }
    }

    // ----- the summary -----

    fn result(&self, wall: Duration) -> SimResult {
        let c0 = self.prm.eos.c0;
        let hand_force = self.solids.force[self.solids.hand.clone()]
            .iter()
            .fold(Vec2::ZERO, |a, b| a + *b);
        let mut result = summarise(RunRecord {
            scene: &self.scene,
            history: &self.history,
            end_reason: self.end_reason().unwrap_or(EndReason::MaxTime),
            steps: self.steps,
            time: self.time,
            wall_time_s: wall.as_secs_f64(),
            particles: ParticleCounts {
                fluid: self.fluid.len(),
                wall: self.solids.walls.len(),
                object: self.solids.object.len(),
                fingers: self.solids.hand.len(),
            },
            effects: self.effect_names.iter().map(|s| s.to_string()).collect(),
            diagnostics: Diagnostics {
                max_density_deviation: self.max_density_deviation,
                min_dt: self.min_dt,
                max_dt: self.max_dt,
                max_speed: self.max_speed,
                sound_speed: c0,
                max_mach: self.max_speed / c0,
                stable: self.max_density_deviation <= 0.03 && self.max_speed / c0 <= 0.2,
                final_gap: self.gap,
                reaction_moment_z: 0.0,
                pressure_mean_moment_z: None,
                moment_window_std: 0.0,
                instability: None,
            },
            resolution: Resolution {
                method: Method::Sph.result_name().into(),
                method_reason: self.scene.method_reason.clone(),
                preset: self.scene.preset.map(|p| p.name().to_string()),
                spacing: self.scene.spacing,
                smoothing_length: self.prm.kernel.h(),
                kernel: self.prm.kernel.kind().name().into(),
                cfl: self.scene.numerics.cfl(),
                moment_window_s: 0.0,
                preset_error: self
                    .scene
                    .preset
                    .map(|p| p.error_for(Method::Sph, self.scene.water.has_free_surface())),
            },
            timings: self
                .timings
                .iter()
                .map(|(k, v)| (k.name().to_string(), v.as_secs_f64()))
                .collect(),
            hand_force,
        });
        for e in &self.effects {
            e.report(&mut result);
        }
        result
    }

    // ----- read access for outputs and tests -----

    pub fn scene(&self) -> &Scene {
        &self.scene
    }
    pub fn fluid(&self) -> &Fluid {
        &self.fluid
    }
    pub fn solids(&self) -> &Solids {
        &self.solids
    }
    pub fn params(&self) -> &Params {
        &self.prm
    }
    pub fn time(&self) -> Real {
        self.time
    }
    pub fn steps(&self) -> u64 {
        self.steps
    }
    pub fn history(&self) -> &History {
        &self.history
    }

    /// The loads on the object now (surface pressure, thesis eq. 4.8), or `None` without one.
    pub fn current_loads(&self) -> Option<Loads> {
        self.scene.object.as_ref().map(|o| {
            Loads::of_surface_pressure(o, &self.surface, &self.fluid, &self.grid, &self.prm)
        })
    }

    /// The momentum exchange of the current state through the pressure and artificial
    /// viscosity (the optional effects' forces left out): `(sum of m a over the fluid, sum of
    /// the fluid's forces on every solid particle, walls included)` (N/m), both evaluated afresh
    /// (the stored accelerations belong to the half-step velocities). By Newton's third law
    /// they cancel. Computed on demand: a run needs only the object's and the hand's loads.
    pub fn momentum_exchange(&self) -> (Vec2, Vec2) {
        let mut f = self.fluid.clone();
        physics::accelerations(&mut f, &self.solids, &self.pairs, &self.prm);
        let fluid = f.acc.iter().fold(Vec2::ZERO, |s, a| s + *a) * f.mass;
        let mut s = self.solids.clone();
        let all = 0..s.len();
        physics::solid_forces(
            &mut s,
            all,
            &self.fluid,
            &self.grid,
            &self.prm,
            Gauge::Absolute,
        );
        (fluid, s.force.iter().fold(Vec2::ZERO, |a, b| a + *b))
    }

    /// Gives a fluid particle a velocity (tests and validation cases start from a flow).
    #[cfg(feature = "internals")]
    pub fn set_fluid_velocity(&mut self, f: impl Fn(Vec2) -> Vec2) {
        for (v, x) in self.fluid.vel.iter_mut().zip(&self.fluid.pos) {
            *v = f(*x);
        }
        self.compute_forces();
    }

    /// Evaluates the continuity equation's rate (into `fluid().drho`) and the forces at the
    /// current state, as a step does after its drift (tests compare them with the formulas).
    #[cfg(feature = "internals")]
    pub fn evaluate_rates(&mut self) {
        physics::density_rate(&mut self.fluid, &self.solids, &self.pairs, &self.prm);
        self.compute_forces();
    }

    /// Sets every fluid particle's density (tests start from a pressure field).
    #[cfg(feature = "internals")]
    pub fn set_fluid_density(&mut self, f: impl Fn(Vec2) -> Real) {
        for (r, x) in self.fluid.rho.iter_mut().zip(&self.fluid.pos) {
            *r = f(*x);
        }
        self.update_pressure();
        self.compute_forces();
    }
}

impl crate::solver::Solver for Simulation {
    fn step(&mut self) -> Result<(), Instability> {
        Simulation::step(self)
    }
    fn time(&self) -> Real {
        self.time
    }
    fn end_reason(&self) -> Option<EndReason> {
        Simulation::end_reason(self)
    }
    fn scene(&self) -> &Scene {
        &self.scene
    }
    fn predicted_end_time(&self) -> Real {
        Simulation::predicted_end_time(self)
    }
    fn result(&self, wall: Duration) -> SimResult {
        Simulation::result(self, wall)
    }
    fn snapshot(&self) -> crate::solver::Snapshot {
        use crate::solver::PointKind;
        let (f, s) = (&self.fluid, &self.solids);
        let background = self.prm.eos.background;
        let kind = (0..s.len()).map(|i| {
            if s.walls.contains(&i) {
                PointKind::Wall
            } else if s.object.contains(&i) {
                PointKind::Object
            } else {
                PointKind::Hand
            }
        });
        crate::solver::Snapshot {
            time: self.time,
            spacing: self.scene.spacing,
            cells: false,
            position: f.pos.iter().chain(&s.pos).copied().collect(),
            velocity: f.vel.iter().chain(&s.vel).copied().collect(),
            pressure: f
                .pressure
                .iter()
                .map(|p| p - background)
                .chain(std::iter::repeat_n(0.0, s.len()))
                .collect(),
            kind: std::iter::repeat_n(PointKind::Fluid, f.len())
                .chain(kind)
                .collect(),
        }
    }
    fn write_vtk(&self, w: &mut dyn std::io::Write) -> std::io::Result<()> {
        crate::output::write_vtk(w, self)
    }
    fn size(&self) -> usize {
        self.fluid.len() + self.solids.len()
    }
}
