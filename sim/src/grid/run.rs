//! One run of a scene with the grid method: the tank as a closed box of no-slip walls (or a
//! periodic channel), the object and the hand immersed, stepped to contact or `duration_s`.

use super::field::{Boundaries, Layout};
use super::flow::Flow;
use super::immersed::{FaceSolids, Owner, SolidSample, Solids};
use super::surface::{ObjectSurface, Quadrature};
use super::rigid::FreeBody;
use crate::hand::hand_sdf_link;
use crate::error::{Instability, SimError};
use crate::hand::{link_frames, Hand, LinkState, LINK_COUNT};
use crate::measure::{History, Loads};
use crate::result::{Diagnostics, EndReason, ParticleCounts, Resolution, SimResult};
use crate::scene::{Method, Motion, Object, Scene};
use crate::solver::{PointKind, Snapshot, Solver};
use crate::summary::{summarise, RunRecord};
use crate::units::{perp, Frame, Real, Vec2};
use std::collections::BTreeMap;
use std::time::{Duration, Instant};

/// Kinematic viscosity of water (m^2/s), used when the scene gives none: the grid method has
/// no artificial viscosity to stand in for it.
pub const WATER_VISCOSITY: Real = 1.0e-6;
/// Half-width of the immersed boundary's smoothing, in cells, as Weymouth & Yue (2011) and
/// WaterLily.jl have it: a band two cells wide. Its two samples across the outline fall where
/// the scene's position within a cell puts them, so a fixed object's moment depends on that
/// position (measured, 0.3.5: moving a whole scene by 1/4, 1/2 and 3/4 of a cell along the
/// diagonal moved the study scenes' mean moments at 5 mm by up to +-16%, +-9% at 3.5 mm, +-10% at
/// 2.5 mm and +-4% at 1.8 mm; a whole cell's shift, which moves only the tank's walls, by
/// 0.01-0.13%). The two-way study measures it (`convergence`). Tried and not kept: 1.5 cells cut
/// that to +-0.7-3.8% at 5 mm and 2 cells to +-0.5-2.5%, but the wider band makes bodies
/// effectively larger under acceleration (the accelerated circle's added mass 12.4% high at
/// 5 mm with 1.5, against 9.0% with 1; the turning plate 5.9% low against 2.0%), moves the
/// moments at 1.8 mm by 0.5-3.4% (1.5) and 3-8% (2), and at 1 cm cells lets the two bodies'
/// bands overlap across the 2 cm contact gap (the `fast` preset's moments 15-49% low with 1.5,
/// 11-39% with 1, against the 1.8 mm values); retracting the surface by 0.4 of the half-width
/// (Breugem 2012's remedy for the effective size) put the circle within 1% but the plate 23% low
/// and Schafer-Turek's drag 7% low. A linear (hat) kernel of the same width gave +-10.7%.
pub const SMOOTHING_CELLS: Real = 1.0;

/// The grid is moved (by at most half a cell, its walls with it) so that the object's centre is
/// the centre of a cell. The grid is point-symmetric about every cell centre, so a rectangle
/// or a circle (any outline symmetric about its centre) is then sampled the same on opposite
/// sides and cannot be seen displaced: before 0.4.3 where the scene fell within a cell moved
/// the band's samples of an axis-aligned face together, and the object acted as if moved by up
/// to +-0.4 of a cell (measured on the unequal-speed pinch at 5 mm: moving the object alone by
/// 1/4, 1/2 and 3/4 of a cell in x gave -0.0160, -0.0065 and +0.0132 N m/m besides the move's
/// own linear change, against a moment of -0.069, while moving the hand alone gave at most
/// 0.0025). A scene moved within a cell is now the same run but for the walls' distance
/// (0.01-0.13% of the moment per cell). Centring on a cell rather than on a grid line: at 5 mm
/// on the study's four scenes the cell-centred runs are 5.1, 5.5, 1.2 and 1.5% from the
/// converged estimates, the node-centred ones 8.2, 7.2, 6.4 and 1.0% (3.5 mm: 2.4, 4.2, 0.5,
/// 1.4 against 1.4, 2.7, 3.0, 2.9%). A symmetric scene in the middle of the tank stays exactly
/// symmetric when the tank is an odd number of cells wide; with an even number the walls are
/// half a cell off its axis (measured 4.6e-5 of the gross cell moments at 1 cm).
pub fn object_centred_layout(scene: &Scene) -> Layout {
    let layout = Layout::of_box(scene.tank.width, scene.tank.height, scene.spacing);
    match &scene.object {
        Some(o) => layout.centred_on(o.position),
        None => layout,
    }
}

/// The immersed boundary's smoothing half-width `eps` (m) on `layout`.
pub fn smoothing_half_width<const D: usize>(layout: &Layout<D>) -> Real {
    SMOOTHING_CELLS * layout.h.iter().fold(layout.h[0], |m, h| m.max(*h))
}
/// The shortest step, as a share of the CFL step, that approaching contact may ask for.
const CONTACT_STEP_FLOOR: Real = 0.25;
/// How many times one step may be taken again, shorter, when its Courant number passed 1.
const MAX_STEP_RETRIES: usize = 4;
/// A solid is skipped at points more than this many smoothing half-widths outside its bounding
/// disc: beyond one half-width a face is all fluid; the second keeps rounding in the disc's
/// distance from ever deciding it.
const FAR_BAND: Real = 2.0;
/// The step may grow by at most this factor from one step to the next.
pub(super) const DT_GROWTH: Real = 1.2;
/// Speeds over this many times the hand's fastest point (plus 10 m/s) mean the run broke down.
const SPEED_LIMIT_FACTOR: Real = 50.0;

/// The solids of a scene at one instant: the object (moving as `free` says, if free) and the
/// hand at `links`. A point farther than `band` outside a solid's bounding disc skips that
/// solid's distance: there it is all fluid (`mu0 = 1`, no surface delta, not inside), whatever
/// the exact distance, so the faces far from both solids (most of the tank) cost a few
/// operations instead of the hand's nine parts and the object's outline.
struct SceneSolids<'a> {
    object: Option<(&'a Object, Frame, Disc)>,
    free: Option<&'a FreeBody>,
    hand: Option<HandPose<'a>>,
    band: Real,
}

/// A disc holding a solid: its signed distance at `x` is at least `|x - centre| - radius`.
#[derive(Debug, Clone, Copy)]
struct Disc {
    centre: Vec2,
    radius: Real,
}

impl Disc {
    /// The smallest disc about the mean of the parts' centres holding every part's disc.
    fn holding(parts: &[Disc]) -> Disc {
        let centre = parts.iter().map(|p| p.centre).sum::<Vec2>() / parts.len().max(1) as Real;
        let radius = parts
            .iter()
            .map(|p| (p.centre - centre).length() + p.radius)
            .fold(0.0, Real::max);
        Disc { centre, radius }
    }

    /// Whether `x` lies more than `band` outside the disc (so more than `band` from the solid).
    #[inline]
    fn clear_of(&self, x: Vec2, band: Real) -> bool {
        (x - self.centre).length() - self.radius > band
    }
}

/// The hand at one instant: its links' motion and their frames.
struct HandPose<'a> {
    hand: &'a Hand,
    links: [LinkState; LINK_COUNT],
    frames: [Frame; LINK_COUNT],
    disc: Disc,
}

impl<'a> HandPose<'a> {
    fn at(hand: &'a Hand, t: Real) -> HandPose<'a> {
        let links = hand.links_at(t);
        // Each bar within the disc through its corners; each fillet within the disc of radius
        // `thickness` about its joint.
        let mut parts: Vec<Disc> = hand
            .bars()
            .iter()
            .map(|(link, c, h)| Disc {
                centre: links[*link].position(*c),
                radius: h.length(),
            })
            .collect();
        parts.extend(Hand::fillets().iter().map(|(link, _)| Disc {
            centre: links[*link].origin,
            radius: hand.thickness,
        }));
        HandPose {
            hand,
            links,
            frames: link_frames(&links),
            disc: Disc::holding(&parts),
        }
    }
}

impl<'a> SceneSolids<'a> {
    /// The scene's solids at time `t`, skipping each beyond `band` of its bounding disc.
    fn at(scene: &'a Scene, free: Option<&'a FreeBody>, t: Real, band: Real) -> SceneSolids<'a> {
        SceneSolids {
            object: scene.object.as_ref().map(|o| {
                let disc = Disc {
                    centre: o.position,
                    radius: o.shape.bounding_radius(),
                };
                (o, o.frame(), disc)
            }),
            free,
            hand: scene.hand.as_ref().map(|h| HandPose::at(h, t)),
            band,
        }
    }
}

impl Solids for SceneSolids<'_> {
    fn sample(&self, x: [Real; 2]) -> SolidSample {
        let x = Vec2::from_array(x);
        let mut best = SolidSample {
            distance: Real::INFINITY,
            velocity: [0.0; 2],
            owner: Owner::Fluid,
        };
        if let Some((o, frame, disc)) = &self.object {
            if !disc.clear_of(x, self.band) {
                best = SolidSample {
                    distance: o.distance_in(frame, x),
                    velocity: self.free.map_or(Vec2::ZERO, |b| b.velocity_at(o, x)).to_array(),
                    owner: Owner::Object,
                };
            }
        }
        if let Some(pose) = &self.hand {
            if pose.disc.clear_of(x, self.band) {
                return best;
            }
            let (d, link) = hand_sdf_link(pose.hand, &pose.frames, x);
            if d < best.distance {
                let l = &pose.links[link];
                best = SolidSample {
                    distance: d,
                    velocity: (l.velocity + perp(x - l.origin) * l.omega).to_array(),
                    owner: Owner::Hand,
                };
            }
        }
        best
    }
}

/// The band's relaxation time in units of the time the scene's velocity scale takes to cross a
/// cell, `tau = RELAXATION_CFL h / U` ([`velocity_scale`]): the step a run at CFL 0.5 takes
/// while the hand is the fastest thing in the tank, so that there the penalisation pulls the
/// band per step as zeroth-order BDIM did. Fixed in physical time, it shrinks with the cell, so
/// the band's slip converges with it. Measured with a 0.1 m/s speed scale on the turning
/// plate at 5 mm: 0.25, 0.5, 1, 2 and 4 give its added inertia 13%, 10%, 6%, 3% and -1% off
/// Lamb's (by this rule, its tip's 0.01 m/s, 2% under); on the asymmetric pinch at CFL 0.25
/// (before the loads were held over their step) 0.5, 1 and 2 give -0.215, -0.192 and -0.173
/// N m/m at 5 mm against -0.234, -0.218 and -0.205 at 2.5 mm, and -0.250 at 1.8 mm with 0.5:
/// the pinch, the product's case, decides for the stiffest band that still converges.
const RELAXATION_CFL: Real = 0.5;

/// The band's relaxation time (s) at cell size `h` for a flow whose speed scale is `speed`.
pub fn relaxation_time(h: Real, speed: Real) -> Real {
    RELAXATION_CFL * h / speed
}

/// The speed (m/s) that sets the band's relaxation time: the hand's fastest point
/// (`hand_speed`); for a free object under gravity with no hand moving, the buoyant speed
/// `sqrt(g L |rho_s - rho_f| / max(rho_s, rho_f))` over its size `L`; never below 1 mm/s.
fn velocity_scale(scene: &Scene, hand_speed: Real) -> Real {
    let buoyant = match (&scene.object, scene.body_force) {
        (Some(o), Some(g)) => o.buoyant_speed(g.length(), scene.density),
        _ => 0.0,
    };
    hand_speed.max(buoyant).max(1e-3)
}

/// The share of the hand's fastest point speed by which its velocity may change in one step,
/// per unit of CFL number: at CFL 0.5 the hand's speed changes by at most 10% of its top speed
/// a step, so the default 50 ms start ramp takes about 12 steps whatever the cell size (the
/// advective CFL alone gave it 3 at 5 mm). Measured on the asymmetric pinch at 5 mm: with
/// 0.2 the mean moment is within 0.2% from CFL 0.5 to 0.125 (27 steps at CFL 0.5), with 0.4
/// within 1.2% (21 steps), without the limit 3.5% (19 steps).
pub(super) const ACCEL_STEP_SHARE: Real = 0.2;

/// `dt` shortened, if need be, so that no point of the hand changes its velocity over the step
/// from `t` by more than `cfl * ACCEL_STEP_SHARE * top_speed`.
fn accel_limited(hand: &Hand, t: Real, dt: Real, cfl: Real, top_speed: Real) -> Real {
    let allowed = cfl * ACCEL_STEP_SHARE * top_speed;
    let a = hand.max_point_acceleration(t, t + dt, 5);
    if a * dt <= allowed {
        dt
    } else {
        // The acceleration over the shorter step is at most that over the longer one.
        (allowed / a).max(1e-3 * dt)
    }
}

/// A running grid simulation.
pub struct GridSimulation {
    scene: Scene,
    flow: Flow,
    eps: Real,
    time: Real,
    steps: u64,
    dt: Real,
    dt_max: Real,
    body_speed: Real,
    history: History,
    outline: Vec<(usize, Vec2)>,
    surface: Option<ObjectSurface>,
    gap: Option<Real>,
    /// The distance between the two fingers now (m).
    finger_gap: Option<Real>,
    /// A free object came within a cell of a wall: the run ends (contact with the tank is not
    /// modelled).
    object_at_wall: bool,
    hand_force: Vec2,
    max_speed: Real,
    max_cfl: Real,
    max_volume_error: Real,
    max_poisson_iterations: usize,
    unconverged_solves: u64,
    /// Steps taken again, shorter, because their Courant number passed 1.
    rejected_steps: u64,
    min_dt: Real,
    max_dt: Real,
    timings: BTreeMap<&'static str, Duration>,
    /// The object's rigid-body state when it is free.
    free: Option<FreeBody>,
}

impl GridSimulation {
    /// Lays the grid over the tank and places the solids at t = 0.
    pub fn new(scene: Scene) -> Result<GridSimulation, SimError> {
        let layout = object_centred_layout(&scene);
        let bc = Boundaries {
            periodic: [scene.tank.periodic_x, false],
            ..Boundaries::closed()
        };
        let nu = if scene.viscosity > 0.0 {
            scene.viscosity
        } else {
            WATER_VISCOSITY
        };
        let mut flow = Flow::new(layout, bc, nu, scene.density);
        flow.body_force = scene.body_force.unwrap_or(Vec2::ZERO).to_array();
        let eps = smoothing_half_width(&layout);
        let body_speed = scene
            .hand
            .as_ref()
            .map_or(0.0, |h| h.max_point_speed(scene.duration));
        let h = layout.dx().min(layout.dy());
        flow.relaxation_time = Some(relaxation_time(h, velocity_scale(&scene, body_speed)));
        let cfl = scene.numerics.cfl();
        // The step follows the CFL number, the viscous limit and the hand's accelerations
        // (`accel_limited`): never the moment window, which is a measurement (a cap at a tenth
        // of the window made the moment depend on `moment_window_s`). The band's penalisation
        // has a fixed relaxation time, so the answer converges as the step shrinks at a fixed
        // cell (see `super::flow`). With gravity on, a fluid or body starting from rest moves a
        // cell in sqrt(2 h / g); and any run takes at least ten steps.
        let g = scene.body_force.map_or(0.0, |g| g.length());
        let dt_max = (cfl * 0.25 * h * h / nu)
            .min(if g > 0.0 {
                cfl * (h / g).sqrt()
            } else {
                Real::INFINITY
            })
            .min(scene.duration / 10.0);
        let dt = dt_max.min(cfl * h / body_speed.max(1e-9));
        let dt = match &scene.hand {
            Some(hd) => accel_limited(hd, 0.0, dt, cfl, body_speed),
            None => dt,
        };
        let outline = scene
            .hand
            .as_ref()
            .map(|hd| hd.outline(scene.spacing))
            .unwrap_or_default();
        let surface = scene
            .object
            .as_ref()
            .map(|o| ObjectSurface::new(&layout, o, eps, Quadrature::AtCells));
        let mut sim = GridSimulation {
            scene,
            flow,
            eps,
            time: 0.0,
            steps: 0,
            dt,
            dt_max,
            body_speed,
            // The loads are the step's: its pressure impulse over dt.
            history: History {
                sampling: crate::measure::Sampling::StepAverages,
                ..History::default()
            },
            outline,
            surface,
            gap: None,
            finger_gap: None,
            object_at_wall: false,
            hand_force: Vec2::ZERO,
            max_speed: 0.0,
            max_cfl: 0.0,
            max_volume_error: 0.0,
            max_poisson_iterations: 0,
            unconverged_solves: 0,
            rejected_steps: 0,
            min_dt: Real::INFINITY,
            max_dt: 0.0,
            timings: BTreeMap::new(),
            free: None,
        };
        sim.free = sim
            .scene
            .object
            .as_ref()
            .filter(|o| o.motion == Motion::Free)
            .map(|o| FreeBody::new(o, sim.scene.density));
        sim.flow.solids = sim.solids_at(0.0);
        sim.update_gap();
        // The water starts at rest: no load at t = 0.
        let cells = sim
            .scene
            .object
            .as_ref()
            .map_or(0, |o| o.shape.cell_count());
        sim.history.push(0.0, Loads::empty(cells).close(), 0.0);
        if sim.scene.object.is_some() && sim.free.is_none() {
            sim.history.pressure_moment.push(0.0);
        }
        Ok(sim)
    }

    fn solids_at(&self, t: Real) -> FaceSolids {
        let solids = SceneSolids::at(&self.scene, self.free.as_ref(), t, FAR_BAND * self.eps);
        FaceSolids::sample(&self.flow.layout, &solids, self.eps)
    }

    fn update_gap(&mut self) {
        if let Some(h) = &self.scene.hand {
            let links = h.links_at(self.time);
            self.gap = crate::contact::gap(&self.scene, &self.outline, &links);
            self.finger_gap = Some(h.finger_gap(&self.outline, &links));
        }
    }

    fn timed<T>(&mut self, stage: &'static str, f: impl FnOnce(&mut Self) -> T) -> T {
        let t0 = Instant::now();
        let out = f(self);
        *self.timings.entry(stage).or_default() += t0.elapsed();
        out
    }

    fn instability(&self, position: Vec2, what: String) -> Instability {
        Instability {
            step: self.steps,
            time_s: self.time,
            position,
            what,
        }
    }

    /// Moves the solids to the step's end and advances the flow by `dt`.
    fn advance(&mut self, dt: Real) -> super::flow::StepReport {
        let t_new = self.time + dt;
        if let (Some(b), Some(o)) = (&self.free, self.scene.object.as_mut()) {
            b.drift(o, dt);
        }
        let solids = self.timed("immersed_boundary", |s| s.solids_at(t_new));
        self.flow.solids = solids;
        let before = self.flow.timings;
        let report = self.flow.step(dt);
        let after = self.flow.timings;
        *self.timings.entry("poisson").or_default() += after.poisson - before.poisson;
        *self.timings.entry("convection").or_default() += after.convection - before.convection;
        *self.timings.entry("blend").or_default() += after.blend - before.blend;
        report
    }

    /// The flow (validation and tests read it).
    pub fn flow(&self) -> &Flow {
        &self.flow
    }

    /// Checks the new state after a step of `dt` and picks the next time step, which may grow
    /// by at most [`DT_GROWTH`] from `growth_base`.
    fn check_and_pick_dt(&mut self, dt: Real, growth_base: Real) -> Result<(), Instability> {
        let l = self.flow.layout;
        let mut vmax: Real = 0.0;
        let mut worst = Vec2::ZERO;
        for j in 0..l.ny() {
            for i in 0..l.nx() {
                let v = self.flow.vel.at_centre(i, j);
                if !v.is_finite() {
                    return Err(
                        self.instability(l.cell_centre(i, j), "a non-finite velocity".to_string())
                    );
                }
                if v.length() > vmax {
                    vmax = v.length();
                    worst = l.cell_centre(i, j);
                }
            }
        }
        if let Some((k, _)) = self
            .flow
            .pressure
            .iter()
            .enumerate()
            .find(|(_, p)| !p.is_finite())
        {
            return Err(self.instability(
                l.cell_centre(k % l.nx(), k / l.nx()),
                "a non-finite pressure".to_string(),
            ));
        }
        let limit = SPEED_LIMIT_FACTOR * self.body_speed + 10.0;
        if vmax > limit {
            return Err(self.instability(
                worst,
                format!(
                    "the flow reached {vmax:.2} m/s, over {limit:.1} m/s: the run broke down; \
                     refine fluid.spacing or lower numerics.cfl"
                ),
            ));
        }
        let h = l.dx().min(l.dy());
        self.max_speed = self.max_speed.max(vmax);
        self.max_cfl = self.max_cfl.max(vmax.max(self.body_speed) * dt / h);
        let speed = vmax.max(self.body_speed).max(1e-9);
        let cfl = self.scene.numerics.cfl();
        let dt = (cfl * h / speed)
            .min(self.dt_max)
            .min(DT_GROWTH * growth_base);
        self.dt = match &self.scene.hand {
            Some(hd) => accel_limited(hd, self.time, dt, cfl, self.body_speed),
            None => dt,
        };
        Ok(())
    }
}

impl Solver for GridSimulation {
    fn step(&mut self) -> Result<(), Instability> {
        let planned = self.dt;
        let mut dt = planned;
        // Land on contact: no step carries the fingers (at most the hand's fastest point speed)
        // past the contact gap, unless it is already the shortest a landing step may be, a
        // quarter of the planned step.
        if let Some(g) = self.gap {
            let room = g - self.scene.numerics.contact_gap_m;
            dt = dt.min((room / self.body_speed.max(1e-9)).max(CONTACT_STEP_FLOOR * dt));
        }
        // End on the run's duration, with no sliver of a step left over (a step a quarter or
        // less of the planned one ends the run instead, up to 1.25 times longer).
        let left = self.scene.duration - self.time;
        let mut dt = if left <= (1.0 + CONTACT_STEP_FLOOR) * dt {
            left
        } else {
            dt
        }
        .max(1e-12);
        let h = self.flow.layout.dx().min(self.flow.layout.dy());
        // The step is picked from the last step's speeds; when the flow speeds up within a step
        // (a jet squeezed out as fingers meet) so much that the Courant number passes 1, the
        // step is taken again, shorter, from the saved state.
        let saved = (
            self.flow.clone(),
            self.free.clone(),
            self.scene.object.clone(),
        );
        let mut report;
        let mut retries = 0;
        loop {
            report = self.advance(dt);
            let vmax = self.flow.vel.max_centre_speed(&self.flow.layout);
            let courant = vmax.max(self.body_speed) * dt / h;
            if courant.is_nan() || courant <= 1.0 || retries == MAX_STEP_RETRIES {
                break;
            }
            retries += 1;
            self.rejected_steps += 1;
            let timings = self.flow.timings;
            (self.flow, self.free, self.scene.object) = saved.clone();
            self.flow.timings = timings;
            dt = self.scene.numerics.cfl() * h / vmax;
        }
        let t_new = self.time + dt;
        self.time = t_new;
        self.steps += 1;
        self.min_dt = self.min_dt.min(dt);
        self.max_dt = self.max_dt.max(dt);
        self.max_volume_error = self.max_volume_error.max(report.volume_error);
        for r in &report.poisson {
            self.max_poisson_iterations = self.max_poisson_iterations.max(r.iterations);
            if !r.converged {
                self.unconverged_solves += 1;
            }
        }
        // A step cut short to land on contact (or on the end of the run) does not cap the next
        // one: the next grows from the step the CFL number planned. Growing from the short step
        // shrank the landing steps geometrically (each about half the last when the gap closes
        // at half the hand's fastest speed): dozens of steps towards 1e-12 s, with the blend's
        // impulsive pressure, which goes as 1 / dt, giving moments of 1e6 N m/m (in 4 of 15
        // dataset scenes, a quarter to a half of their steps). A step the flow forced shorter
        // (a retry) still caps it.
        self.check_and_pick_dt(dt, if retries > 0 { dt } else { planned })?;
        if let (Some(_), Some(o)) = (&self.free, &self.scene.object) {
            let dx = self.scene.spacing;
            let at_wall = crate::contact::point_at_wall(
                &self.scene.tank,
                dx,
                o.shape
                    .surface_points(0.5 * dx)
                    .into_iter()
                    .map(|pt| o.to_world(pt.local)),
            );
            self.object_at_wall |= at_wall.is_some();
        }
        self.timed("measure", |s| {
            if s.free.is_some() {
                if let Some(o) = &s.scene.object {
                    s.surface = Some(ObjectSurface::new(&s.flow.layout, o, s.eps, Quadrature::AtCells));
                }
            }
            let rigid = s.free.as_ref().map(|b| b.rigid_motion());
            let (loads, cross_check) = match (&s.scene.object, &s.surface) {
                (Some(o), Some(surf)) => {
                    let surface = surf.surface_loads(&s.flow);
                    let (force, moment) = super::loads::object_forcing_load(&s.flow, o, dt, rigid);
                    if s.free.is_some() {
                        // A free object is moved by, and reports, the surface integral.
                        (surface, moment)
                    } else {
                        let pressure = super::loads::pressure_volume_moment(&s.flow, o);
                        s.history.pressure_moment.push(pressure);
                        // A fixed object's totals of record are the forcing's, its cells'
                        // shares the surface integral's (loads.rs says why).
                        let cross_check = surface.moment;
                        (
                            Loads {
                                force,
                                moment,
                                ..surface
                            },
                            cross_check,
                        )
                    }
                }
                _ => (Loads::default(), 0.0),
            };
            if let (Some(b), Some(o)) = (s.free.as_mut(), s.scene.object.as_ref()) {
                b.kick(loads.force, loads.moment, dt);
                b.record(s.time, o);
            }
            if s.scene.hand.is_some() {
                s.hand_force =
                    super::loads::forcing_load(&s.flow, Owner::Hand, Vec2::ZERO, dt, |_| {
                        Vec2::ZERO
                    })
                    .0;
            }
            s.history.push(s.time, loads, cross_check);
            s.update_gap();
        });
        Ok(())
    }

    fn time(&self) -> Real {
        self.time
    }

    fn end_reason(&self) -> Option<EndReason> {
        crate::contact::end_reason(
            &self.scene,
            self.time,
            self.object_at_wall,
            self.gap,
            self.finger_gap,
        )
    }

    fn scene(&self) -> &Scene {
        &self.scene
    }

    fn predicted_end_time(&self) -> Real {
        crate::contact::predicted_end_time(&self.scene, &self.outline)
    }

    fn result(&self, wall: Duration) -> SimResult {
        let counts = self.cell_kinds();
        let count = |k: PointKind| counts.iter().filter(|c| **c == k).count();
        let mut effects = vec!["pressure_projection", "convection", "viscosity"];
        if self.scene.object.is_some() || self.scene.hand.is_some() {
            effects.push("immersed_boundary");
        }
        if self.scene.hand.is_some() {
            effects.push("hand_kinematics");
        }
        if self.scene.body_force.is_some() {
            effects.push("body_force");
        }
        let mut result = summarise(RunRecord {
            scene: &self.scene,
            history: &self.history,
            end_reason: self.end_reason().unwrap_or(EndReason::MaxTime),
            steps: self.steps,
            time: self.time,
            wall_time_s: wall.as_secs_f64(),
            particles: ParticleCounts {
                fluid: count(PointKind::Fluid),
                wall: 0,
                object: count(PointKind::Object),
                fingers: count(PointKind::Hand),
            },
            effects: effects.into_iter().map(String::from).collect(),
            diagnostics: Diagnostics {
                max_density_deviation: self.max_volume_error,
                min_dt: self.min_dt,
                max_dt: self.max_dt,
                max_speed: self.max_speed,
                sound_speed: 0.0,
                max_mach: 0.0,
                stable: self.unconverged_solves == 0 && self.max_cfl <= 1.0,
                final_gap: self.gap,
                reaction_moment_z: 0.0,
                pressure_mean_moment_z: None,
                moment_window_std: 0.0,
                instability: None,
            },
            resolution: Resolution {
                method: Method::Grid.result_name().into(),
                method_reason: self.scene.method_reason.clone(),
                preset: self.scene.preset.map(|p| p.name().to_string()),
                spacing: self.scene.spacing,
                smoothing_length: self.eps,
                kernel: "bdim".into(),
                cfl: self.scene.numerics.cfl(),
                moment_window_s: 0.0,
                // The study's error at the cell and CFL that ran: a preset's are among them, and
                // since 0.4.5 a run without a preset at any of them reports it too.
                preset_error: crate::scene::grid_measured_error(
                    self.scene.spacing,
                    self.scene.numerics.cfl(),
                ),
            },
            timings: self
                .timings
                .iter()
                .map(|(k, v)| (k.to_string(), v.as_secs_f64()))
                .collect(),
            hand_force: self.hand_force,
        });
        if let (Some(b), Some(o)) = (&self.free, &self.scene.object) {
            result.effects.push("rigid_body".into());
            result.pose = Some(b.pose(o));
            result.velocity = Some(b.body_velocity());
            let stride = b.track.len().div_ceil(4000).max(1);
            for (k, (t, c, a)) in b.track.iter().enumerate() {
                if k % stride == 0 || k + 1 == b.track.len() {
                    result.series.pose_t.push(*t);
                    result.series.center_x.push(c.x);
                    result.series.center_y.push(c.y);
                    result.series.angle_deg.push(a.to_degrees());
                }
            }
        }
        result
    }

    fn snapshot(&self) -> Snapshot {
        let l = self.flow.layout;
        let kinds = self.cell_kinds();
        let mut s = Snapshot {
            time: self.time,
            spacing: l.dx().max(l.dy()),
            cells: true,
            position: Vec::with_capacity(l.cells()),
            velocity: Vec::with_capacity(l.cells()),
            pressure: Vec::with_capacity(l.cells()),
            kind: kinds.clone(),
        };
        for j in 0..l.ny() {
            for i in 0..l.nx() {
                let fluid = kinds[j * l.nx() + i] == PointKind::Fluid;
                s.position.push(l.cell_centre(i, j));
                s.velocity.push(if fluid {
                    self.flow.vel.at_centre(i, j)
                } else {
                    Vec2::ZERO
                });
                s.pressure.push(if fluid {
                    self.flow.pressure[j * l.nx() + i]
                } else {
                    0.0
                });
            }
        }
        s
    }

    fn write_vtk(&self, w: &mut dyn std::io::Write) -> std::io::Result<()> {
        let l = self.flow.layout;
        let kinds = self.cell_kinds();
        writeln!(w, "# vtk DataFile Version 3.0")?;
        writeln!(w, "preshape grid t={}", self.time)?;
        writeln!(w, "ASCII\nDATASET STRUCTURED_POINTS")?;
        writeln!(w, "DIMENSIONS {} {} 1", l.nx() + 1, l.ny() + 1)?;
        writeln!(
            w,
            "ORIGIN {} {} 0\nSPACING {} {} 1",
            l.origin[0], l.origin[1], l.dx(), l.dy()
        )?;
        writeln!(w, "CELL_DATA {}", l.cells())?;
        writeln!(w, "VECTORS velocity double")?;
        for j in 0..l.ny() {
            for i in 0..l.nx() {
                let v = self.flow.vel.at_centre(i, j);
                writeln!(w, "{} {} 0", v.x, v.y)?;
            }
        }
        writeln!(w, "SCALARS pressure double 1\nLOOKUP_TABLE default")?;
        for p in &self.flow.pressure {
            writeln!(w, "{p}")?;
        }
        writeln!(w, "SCALARS kind int 1\nLOOKUP_TABLE default")?;
        for k in kinds {
            let code = match k {
                PointKind::Fluid => 0,
                PointKind::Wall => 1,
                PointKind::Object => 2,
                PointKind::Hand => 3,
            };
            writeln!(w, "{code}")?;
        }
        Ok(())
    }

    fn size(&self) -> usize {
        self.flow.layout.cells()
    }
}

impl GridSimulation {
    /// What each cell's centre lies in now.
    fn cell_kinds(&self) -> Vec<PointKind> {
        let l = self.flow.layout;
        let solids = SceneSolids::at(
            &self.scene,
            self.free.as_ref(),
            self.time,
            FAR_BAND * self.eps,
        );
        (0..l.cells())
            .map(|k| {
                let s = solids.sample(l.centre([k % l.nx(), k / l.nx()]));
                match (s.distance < 0.0, s.owner) {
                    (true, Owner::Object) => PointKind::Object,
                    (true, Owner::Hand) => PointKind::Hand,
                    _ => PointKind::Fluid,
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::immersed::fluid_fraction;
    use crate::scene::{parse, EXAMPLE_SCENE_JSON};

    /// Skipping the solids far from a point changes nothing the flow sees: on a fine lattice
    /// over the tank, with the hand at three instants and the object turned, the fluid fraction
    /// is the same everywhere, and wherever a face is not all fluid (or a point is inside a
    /// solid) the distance, solid velocity and owner are the same to the bit.
    #[test]
    fn skipping_far_solids_leaves_every_face_the_same() {
        let mut scene = parse(EXAMPLE_SCENE_JSON).expect("example");
        if let Some(o) = scene.object.as_mut() {
            o.angle = 0.3;
        }
        let eps = 0.01;
        let mut near = 0;
        let mut skipped = 0;
        for t in [0.0, 0.1, 0.2] {
            let banded = SceneSolids::at(&scene, None, t, FAR_BAND * eps);
            let exact = SceneSolids::at(&scene, None, t, Real::INFINITY);
            for j in 0..=200 {
                for i in 0..=200 {
                    let x = Vec2::new(i as Real, j as Real) * (scene.tank.width / 200.0);
                    let (b, e) = (banded.sample(x.to_array()), exact.sample(x.to_array()));
                    assert_eq!(
                        fluid_fraction(b.distance, eps),
                        fluid_fraction(e.distance, eps),
                        "at {x} t = {t}"
                    );
                    if e.distance < eps {
                        assert_eq!(b, e, "at {x} t = {t}");
                        near += 1;
                    } else if b.owner == Owner::Fluid && e.owner != Owner::Fluid {
                        skipped += 1;
                    }
                }
            }
        }
        assert!(near > 100, "only {near} points near a solid");
        assert!(skipped > 10_000, "only {skipped} points skipped");
    }
}
