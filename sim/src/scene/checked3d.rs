//! Validation of a [`Scene3dSpec`] into a [`Scene3d`] (issue 34): every number finite and in
//! range, the object and the hand inside the tank and thick enough for the grid, the fingers
//! clear of each other and of the object at the start, and the hand inside the tank for its
//! whole prescribed motion up to contact. The first problem found is returned, naming its field
//! as the 2D check does.

use super::checked::{in_range as within, positive};
use super::spec3d::{Hand3dSpec, Motion3d, Object3dSpec, Scene3dSpec, Shape3dKind};
use crate::error::SceneError;
use crate::hand3d::{builtin_fingers, Finger3d, Hand3d};
use crate::shape3d::{Pose3d, Shape3d};
use crate::units::{rotation_rpy, Real, Vec3};

/// Most cells one 3D run may have (since 0.4.12; it was the 2D grid's 4 M before). A 3D run
/// peaks at 345-384 bytes per cell (`preshape bench flow`, docs/benchmarks.md), so 8 M cells
/// is about 3 GB: the 0.6 m tank at 3.5 mm (5.0 M cells), the cell a truth finer than the
/// 3D study's finest, 4 mm, needs.
pub const MAX_CELLS_3D: usize = 8_000_000;

/// A validated 3D scene, in SI units and radians.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene3d {
    /// The tank's extent `[width, height, depth]` (m), from the origin.
    pub tank: Vec3,
    pub density: Real,
    /// The grid's cell size (m).
    pub spacing: Real,
    pub viscosity: Real,
    /// The uniform acceleration on the water (m/s^2), if any.
    pub body_force: Option<Vec3>,
    pub object: Option<Object3d>,
    pub hand: Option<Hand3d>,
    pub duration: Real,
    pub contact_gap: Real,
    /// The time step's CFL number.
    pub cfl: Real,
    /// Where the grid falls on the scene: the grid centres a cell on the object's centre moved
    /// by these shares of a cell along x, y and z, so that the same scene can be run on grids
    /// shifted under it: the scene's `numerics.grid_shift` (zero when absent); the placement
    /// study (`preshape study placement`) sets it too.
    pub grid_shift: [Real; 3],
}

/// The checked object.
#[derive(Debug, Clone, PartialEq)]
pub struct Object3d {
    pub shape: Shape3d,
    pub pose: Pose3d,
    pub motion: Motion3d,
    /// A free object's density (kg/m^3).
    pub density: Real,
    pub cells_per_edge: usize,
}

impl Object3d {
    /// Signed distance from the tank point `p`.
    pub fn sdf(&self, p: Vec3) -> Real {
        self.shape.sdf(self.pose.to_local(p))
    }
}

/// Instants over the run at which the hand's motion is checked.
const MOTION_SAMPLES: usize = 101;
/// The most fingers a hand may have.
pub const MAX_FINGERS: usize = 8;

fn err(field: impl Into<String>, reason: impl Into<String>) -> SceneError {
    SceneError::new(field, reason)
}

fn finite(field: &str, v: Real) -> Result<Real, SceneError> {
    within(field, v, Real::NEG_INFINITY, Real::INFINITY, "")
}

fn vec3(field: &str, v: [Real; 3]) -> Result<Vec3, SceneError> {
    for (k, x) in v.iter().enumerate() {
        finite(&format!("{field}[{k}]"), *x)?;
    }
    Ok(Vec3::from_array(v))
}

fn angles(field: &str, deg: [Real; 3]) -> Result<[Real; 3], SceneError> {
    let mut out = [0.0; 3];
    for (k, d) in deg.iter().enumerate() {
        out[k] = within(&format!("{field}[{k}]"), *d, -360.0, 360.0, "degrees")?.to_radians();
    }
    Ok(out)
}

impl Scene3d {
    /// Validates a parsed 3D scene. The first problem found is returned, naming its field.
    pub fn check(spec: &Scene3dSpec) -> Result<Scene3d, SceneError> {
        if spec.dimension != 3 {
            return Err(err(
                "dimension",
                format!("a 3D scene has dimension 3, got {}", spec.dimension),
            ));
        }
        let t = &spec.tank;
        let tank = Vec3::new(
            positive("tank.width", t.width, 10.0, "m")?,
            positive("tank.height", t.height, 10.0, "m")?,
            positive("tank.depth", t.depth, 10.0, "m")?,
        );
        let f = &spec.fluid;
        let density = positive("fluid.density", f.density, 1e5, "kg/m^3")?;
        let spacing = positive("fluid.spacing", f.spacing, tank.min_element() / 8.0, "m")?;
        let viscosity = within("fluid.viscosity", f.viscosity, 0.0, 1.0, "m^2/s")?;
        let body_force = f
            .body_force
            .map(|g| -> Result<Vec3, SceneError> {
                let mut out = Vec3::ZERO;
                for (k, v) in g.iter().enumerate() {
                    out[k] = within(
                        &format!("fluid.body_force[{k}]"),
                        *v,
                        -100.0,
                        100.0,
                        "m/s^2",
                    )?;
                }
                Ok(out)
            })
            .transpose()?;
        let cells = (tank / spacing).round();
        let count = cells.x * cells.y * cells.z;
        if count > MAX_CELLS_3D as Real {
            return Err(err(
                "fluid.spacing",
                format!(
                    "{spacing} m gives {count:.0} cells over the tank, more than the {MAX_CELLS_3D} one 3D run may have"
                ),
            ));
        }
        let duration = positive("duration_s", spec.duration_s, 60.0, "s")?;
        let contact_gap = positive("contact_gap_m", spec.contact_gap_m, 0.2, "m")?;
        let cfl = positive("numerics.cfl", spec.numerics.cfl.unwrap_or(0.5), 0.5, "")?;
        let mut grid_shift = [0.0; 3];
        if let Some(shift) = spec.numerics.grid_shift {
            for (k, v) in shift.iter().enumerate() {
                grid_shift[k] =
                    within(&format!("numerics.grid_shift[{k}]"), *v, 0.0, 1.0, "cells")?;
            }
        }
        let object = spec
            .object
            .as_ref()
            .map(|o| check_object(o, tank, spacing, density))
            .transpose()?;
        let hand = spec
            .hand
            .as_ref()
            .map(|h| check_hand(h, tank, spacing))
            .transpose()?;
        let scene = Scene3d {
            tank,
            density,
            spacing,
            viscosity,
            body_force,
            object,
            hand,
            duration,
            contact_gap,
            cfl,
            grid_shift,
        };
        scene.check_motion()?;
        Ok(scene)
    }

    /// The gap between the hand's surface at time `t` and the object (m); `None` without both.
    pub fn gap_at(&self, t: Real) -> Option<Real> {
        self.gap_of(&self.hand_surface(), t)
    }

    /// Points on the hand's bars, as [`Hand3d::surface`], half a cell apart; empty without a
    /// hand.
    pub(crate) fn hand_surface(&self) -> Vec<(usize, Vec3)> {
        self.hand
            .as_ref()
            .map_or_else(Vec::new, |h| h.surface(0.5 * self.spacing))
    }

    /// [`Scene3d::gap_at`] measured from the points `surface` of [`Scene3d::hand_surface`].
    pub(crate) fn gap_of(&self, surface: &[(usize, Vec3)], t: Real) -> Option<Real> {
        self.gap_to(self.object.as_ref(), surface, t)
    }

    /// [`Scene3d::gap_of`] to `object` where it is now (a free object moves).
    pub(crate) fn gap_to(
        &self,
        object: Option<&Object3d>,
        surface: &[(usize, Vec3)],
        t: Real,
    ) -> Option<Real> {
        let (hand, object) = (self.hand.as_ref()?, object?);
        let state = hand.state_at(t);
        Some(
            hand.surface_in(&state, surface)
                .into_iter()
                .map(|p| object.sdf(p))
                .fold(Real::INFINITY, Real::min),
        )
    }

    /// The first instant (s) at which the hand's prescribed motion brings it within the contact
    /// gap of the object, to a thousandth of the run (the instants of the motion check, then
    /// bisection); `None` without both or when it does not within `duration_s`.
    pub fn predicted_contact_time(&self) -> Option<Real> {
        self.contact_time_of(&self.hand_surface())
    }

    /// [`Scene3d::predicted_contact_time`] measured from the points `surface`.
    fn contact_time_of(&self, surface: &[(usize, Vec3)]) -> Option<Real> {
        let touches = |t: Real| {
            self.gap_of(surface, t)
                .is_some_and(|g| g <= self.contact_gap)
        };
        let step = self.duration / (MOTION_SAMPLES - 1) as Real;
        let k = (0..MOTION_SAMPLES).find(|k| touches(step * *k as Real))?;
        if k == 0 {
            return Some(0.0);
        }
        let (mut lo, mut hi) = (step * (k - 1) as Real, step * k as Real);
        while hi - lo > 1e-3 * self.duration {
            let mid = 0.5 * (lo + hi);
            if touches(mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        Some(hi)
    }

    /// What a checked 3D scene is, each quantity computed once.
    pub fn summary(&self) -> Scene3dSummary {
        let surface = self.hand_surface();
        Scene3dSummary {
            spacing: self.spacing,
            cells: (self.tank / self.spacing).round().to_array(),
            fingers: self.hand.as_ref().map_or_else(Vec::new, |h| {
                h.fingers.iter().map(|f| f.name.clone()).collect()
            }),
            gap_start_m: self.gap_of(&surface, 0.0),
            predicted_contact_s: self.contact_time_of(&surface),
        }
    }
}

/// What a checked 3D scene is ([`Scene3d::summary`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Scene3dSummary {
    pub spacing: Real,
    /// Cells along x, y and z.
    pub cells: [Real; 3],
    /// The hand's fingers by name; empty without a hand.
    pub fingers: Vec<String>,
    pub gap_start_m: Option<Real>,
    pub predicted_contact_s: Option<Real>,
}

impl Scene3dSummary {
    /// What the scene is, in a sentence.
    pub fn describe(&self) -> String {
        let [nx, ny, nz] = self.cells;
        let hand = if self.fingers.is_empty() {
            "no hand".to_string()
        } else {
            format!(
                "a hand of {} fingers ({})",
                self.fingers.len(),
                self.fingers.join(", ")
            )
        };
        let contact = match (self.gap_start_m, self.predicted_contact_s) {
            (Some(g), Some(t)) => {
                format!(", {g:.4} m from the object at the start and in contact at about {t:.3} s")
            }
            (Some(g), None) => format!(
                ", {g:.4} m from the object at the start and not in contact within duration_s"
            ),
            _ => String::new(),
        };
        format!(
            "the 3D scene checks ({nx} x {ny} x {nz} cells of {} m, {hand}{contact})",
            self.spacing
        )
    }

    /// The answer to a request the service cannot run in 3D yet: what the scene is, and where
    /// it runs (issue 34).
    pub fn not_yet_simulated(&self) -> String {
        format!(
            "{}, but the service does not simulate 3D scenes yet: `preshape simulate --scene` \
             runs them on the grid (issue 34)",
            self.describe()
        )
    }
}

impl Scene3d {
    /// The fingers clear of each other and of the object at the start, and the hand inside the
    /// tank (a cell from its walls) at every checked instant up to contact.
    fn check_motion(&self) -> Result<(), SceneError> {
        let Some(hand) = &self.hand else {
            return Ok(());
        };
        let surface = self.hand_surface();
        let bars = hand.bars();
        let start = hand.state_at(0.0);
        let placed = hand.surface_in(&start, &surface);
        // Fingers: no point of one inside another's bars.
        for (k, f) in hand.fingers.iter().enumerate() {
            for (other, g) in hand.fingers.iter().enumerate().skip(k + 1) {
                let overlaps = surface.iter().zip(&placed).any(|((b, _), p)| {
                    bars[*b].0 == Some(other) && finger_sdf(hand, &start, k, *p) < -1e-12
                });
                if overlaps {
                    return Err(err(
                        format!("hand.fingers[{other}]"),
                        format!("{} overlaps {} at the start", g.name, f.name),
                    ));
                }
            }
        }
        if let Some(gap) = self.gap_of(&surface, 0.0) {
            if gap <= self.contact_gap {
                return Err(err(
                    "hand",
                    format!(
                        "the fingers start {gap:.4} m from the object, within contact_gap_m ({} m)",
                        self.contact_gap
                    ),
                ));
            }
        }
        let margin = self.spacing;
        for s in 0..MOTION_SAMPLES {
            let t = self.duration * s as Real / (MOTION_SAMPLES - 1) as Real;
            let state = hand.state_at(t);
            let points = hand.surface_in(&state, &surface);
            if let Some(p) = points
                .iter()
                .find(|p| (p.cmplt(Vec3::splat(margin)) | p.cmpgt(self.tank - margin)).any())
            {
                return Err(err(
                    "hand",
                    format!(
                        "leaves the tank (or comes within a cell of its walls) at t = {t:.3} s, at ({:.3}, {:.3}, {:.3}) m",
                        p.x, p.y, p.z
                    ),
                ));
            }
            if let Some(o) = &self.object {
                if points.iter().any(|p| o.sdf(*p) <= self.contact_gap) {
                    break;
                }
            }
        }
        Ok(())
    }
}

/// Signed distance from `p` to finger `k`'s two bars at `state`.
fn finger_sdf(hand: &Hand3d, state: &crate::hand3d::Hand3dState, k: usize, p: Vec3) -> Real {
    hand.each_bar()
        .filter(|(f, ..)| *f == Some(k))
        .map(|(_, link, c, h)| {
            crate::shape3d::box_sdf(state.fingers[k][link].pose.to_local(p), c, h)
        })
        .fold(Real::INFINITY, Real::min)
}

fn check_object(
    o: &Object3dSpec,
    tank: Vec3,
    spacing: Real,
    water: Real,
) -> Result<Object3d, SceneError> {
    let limit = tank.max_element();
    let only = |field: &str, present: bool, who: &str| {
        if present {
            Err(err(
                format!("object.{field}"),
                format!("only {who} has one"),
            ))
        } else {
            Ok(())
        }
    };
    let shape = match o.shape {
        Shape3dKind::Box => {
            only("radius", o.radius.is_some(), "a sphere or a cylinder")?;
            only("length", o.length.is_some(), "a cylinder")?;
            let size = o.size.unwrap_or([0.2; 3]);
            let mut half = Vec3::ZERO;
            for k in 0..3 {
                half[k] = 0.5 * positive(&format!("object.size[{k}]"), size[k], limit, "m")?;
            }
            Shape3d::Box { half }
        }
        Shape3dKind::Sphere => {
            only("size", o.size.is_some(), "a box")?;
            only("length", o.length.is_some(), "a cylinder")?;
            let r = o
                .radius
                .ok_or_else(|| err("object.radius", "a sphere needs its radius"))?;
            Shape3d::Sphere {
                radius: positive("object.radius", r, limit, "m")?,
            }
        }
        Shape3dKind::Cylinder => {
            only("size", o.size.is_some(), "a box")?;
            let r = o
                .radius
                .ok_or_else(|| err("object.radius", "a cylinder needs its radius"))?;
            let l = o
                .length
                .ok_or_else(|| err("object.length", "a cylinder needs its length"))?;
            Shape3d::Cylinder {
                radius: positive("object.radius", r, limit, "m")?,
                half_length: 0.5 * positive("object.length", l, limit, "m")?,
            }
        }
    };
    if shape.thinnest() < 2.0 * spacing {
        return Err(err(
            "object",
            format!(
                "{} m thick at its thinnest, under two of the grid's {spacing} m cells",
                shape.thinnest()
            ),
        ));
    }
    let pose = Pose3d {
        origin: vec3("object.center", o.center)?,
        rotation: rotation_rpy(angles("object.orientation_deg", o.orientation_deg)?),
    };
    if let Some(c) = shape
        .bounding_corners()
        .into_iter()
        .map(|c| pose.to_world(c))
        .find(|p| (p.cmplt(Vec3::splat(spacing)) | p.cmpgt(tank - spacing)).any())
    {
        return Err(err(
            "object.center",
            format!(
                "the object reaches outside the tank (or within a cell of its walls), at ({:.3}, {:.3}, {:.3}) m",
                c.x, c.y, c.z
            ),
        ));
    }
    let density = match (o.motion, o.density) {
        (Motion3d::Fixed, Some(_)) => {
            return Err(err("object.density", "only a free object has a density"))
        }
        (Motion3d::Fixed, None) => water,
        (Motion3d::Free, d) => positive("object.density", d.unwrap_or(water), 1e5, "kg/m^3")?,
    };
    if !(1..=16).contains(&o.cells_per_edge) {
        return Err(err(
            "object.cells_per_edge",
            format!("must lie in 1..=16, got {}", o.cells_per_edge),
        ));
    }
    Ok(Object3d {
        shape,
        pose,
        motion: o.motion,
        density,
        cells_per_edge: o.cells_per_edge,
    })
}

fn check_hand(h: &Hand3dSpec, tank: Vec3, spacing: Real) -> Result<Hand3d, SceneError> {
    let fingers = match (&h.builtin, &h.fingers) {
        (Some(_), Some(_)) => {
            return Err(err(
                "hand.fingers",
                "give either fingers or a builtin hand, not both",
            ))
        }
        (None, None) => {
            return Err(err(
                "hand.fingers",
                "a hand needs fingers, or a builtin hand (five_finger, pinch)",
            ))
        }
        (Some(b), None) => builtin_fingers(*b),
        (None, Some(f)) => f.clone(),
    };
    if fingers.is_empty() || fingers.len() > MAX_FINGERS {
        return Err(err(
            "hand.fingers",
            format!(
                "must hold 1 to {MAX_FINGERS} fingers, got {}",
                fingers.len()
            ),
        ));
    }
    let p = &h.palm;
    let wrist = vec3("hand.palm.position", p.position)?;
    if (wrist.cmple(Vec3::ZERO) | wrist.cmpge(tank)).any() {
        return Err(err(
            "hand.palm.position",
            format!(
                "({}, {}, {}) m is outside the tank",
                wrist.x, wrist.y, wrist.z
            ),
        ));
    }
    let rotation = rotation_rpy(angles("hand.palm.orientation_deg", p.orientation_deg)?);
    let palm_size = [
        positive("hand.palm.size[0]", p.size[0], 1.0, "m")?,
        positive("hand.palm.size[1]", p.size[1], 1.0, "m")?,
    ];
    let palm_speed = within("hand.palm.speed", p.speed, -5.0, 5.0, "m/s")?;
    let start_ramp = within("hand.start_ramp_s", h.start_ramp_s, 0.0, 1.0, "s")?;
    let mut checked: Vec<Finger3d> = Vec::new();
    for (k, f) in fingers.iter().enumerate() {
        let at = |field: &str| format!("hand.fingers[{k}].{field}");
        if f.name.trim().is_empty() {
            return Err(err(at("name"), "must not be empty"));
        }
        if checked.iter().any(|c| c.name == f.name) {
            return Err(err(at("name"), format!("{} names two fingers", f.name)));
        }
        let base = vec3(&at("base"), f.base)?;
        let [sy, sz] = palm_size;
        if base.x.abs() > 0.05 || base.y.abs() > 0.5 * sy + 1e-12 || base.z.abs() > 0.5 * sz + 1e-12
        {
            return Err(err(
                at("base"),
                format!(
                    "({}, {}, {}) m is off the palm ({sy} x {sz} m across and along the row, within 0.05 m of the wrist plane)",
                    base.x, base.y, base.z
                ),
            ));
        }
        let thickness = positive(&at("thickness"), f.thickness, 0.2, "m")?;
        if thickness < 2.0 * spacing {
            return Err(err(
                at("thickness"),
                format!("{thickness} m is under two of the grid's {spacing} m cells"),
            ));
        }
        let finger = Finger3d {
            name: f.name.clone(),
            base,
            plane: within(&at("plane_deg"), f.plane_deg, -180.0, 180.0, "degrees")?.to_radians(),
            links: [
                positive(&at("links[0]"), f.links[0], 1.0, "m")?,
                positive(&at("links[1]"), f.links[1], 1.0, "m")?,
            ],
            thickness,
            joints: [
                within(
                    &at("joints_deg[0]"),
                    f.joints_deg[0],
                    -180.0,
                    180.0,
                    "degrees",
                )?
                .to_radians(),
                within(
                    &at("joints_deg[1]"),
                    f.joints_deg[1],
                    -180.0,
                    180.0,
                    "degrees",
                )?
                .to_radians(),
            ],
            joint_speeds: [
                within(
                    &at("joint_speeds_rad_s[0]"),
                    f.joint_speeds_rad_s[0],
                    -20.0,
                    20.0,
                    "rad/s",
                )?,
                within(
                    &at("joint_speeds_rad_s[1]"),
                    f.joint_speeds_rad_s[1],
                    -20.0,
                    20.0,
                    "rad/s",
                )?,
            ],
        };
        if finger.outer_side() == 0.0 {
            return Err(err(
                at("base"),
                "lies on the middle line of the finger's plane, so the finger has no side to close from; move it across the palm",
            ));
        }
        checked.push(finger);
    }
    Ok(Hand3d {
        wrist,
        rotation,
        palm_size,
        palm_speed,
        fingers: checked,
        start_ramp,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::parse_spec3d;

    fn example(name: &str) -> Scene3dSpec {
        let path = format!("{}/../examples/scenes/{name}", env!("CARGO_MANIFEST_DIR"));
        parse_spec3d(&std::fs::read_to_string(path).expect("example")).expect("parses")
    }

    /// The 3D cell limit: 3.5 mm in the default 0.6 m tank (5.0 M cells, over the 2D limit)
    /// checks; 2.5 mm (13.8 M) is refused naming the spacing.
    #[test]
    fn a_3d_run_may_have_eight_million_cells() {
        let mut spec = example("cube_five_finger_3d.json");
        spec.fluid.spacing = 0.0035;
        let scene = Scene3d::check(&spec).expect("3.5 mm checks");
        let n: Real = scene.summary().cells.iter().product();
        assert!(
            n > crate::scene::MAX_CELLS as Real && n <= MAX_CELLS_3D as Real,
            "{n}"
        );
        spec.fluid.spacing = 0.0025;
        let e = Scene3d::check(&spec).expect_err("13.8 M cells");
        assert_eq!(e.field, "fluid.spacing", "{e}");
    }

    /// Both built-in hands over the cube: they check, start clear of it, close onto it (the
    /// gap shrinking to the contact gap within the run), and the thumb's tip mirrors the index
    /// finger's about the cube's middle plane, as their joints mirror.
    #[test]
    fn the_3d_examples_check_and_close_onto_the_cube() {
        for (name, fingers) in [("cube_five_finger_3d.json", 5), ("cube_pinch_3d.json", 3)] {
            let scene = Scene3d::check(&example(name)).expect("checks");
            let hand = scene.hand.as_ref().expect("hand");
            assert_eq!(hand.fingers.len(), fingers);
            let gaps: Vec<Real> = (0..=10)
                .map(|k| scene.gap_at(0.1 * k as Real).expect("gap"))
                .collect();
            assert!(gaps[0] > scene.contact_gap, "{name}: {gaps:?}");
            assert!(gaps.windows(2).all(|w| w[1] < w[0]), "{name}: {gaps:?}");
            assert!(gaps[10] <= scene.contact_gap, "{name}: {gaps:?}");
            let tips = hand.tips_at(0.2);
            let (index, thumb) = (tips[0], tips[fingers - 1]);
            let middle = scene.object.as_ref().expect("object").pose.origin.x;
            assert!(
                ((index.x - middle) + (thumb.x - middle)).abs() < 1e-12,
                "{index} {thumb}"
            );
            assert!((index.y - thumb.y).abs() < 1e-12);
            // Contact is where the gap crosses the contact gap.
            let t = scene.predicted_contact_time().expect("contact");
            let before = scene.gap_at(t - 2e-3 * scene.duration).expect("gap");
            assert!(
                scene.gap_at(t).expect("gap") <= scene.contact_gap && before > scene.contact_gap
            );
            let summary = scene.summary();
            assert_eq!(summary.predicted_contact_s, Some(t));
            assert_eq!(summary.fingers.len(), fingers);
            assert!(summary
                .not_yet_simulated()
                .contains("the service does not simulate 3D scenes yet"));
        }
    }

    /// A scene's grid shift reaches the checked scene; absent, the grid is unshifted.
    #[test]
    fn a_3d_scene_may_shift_its_grid() {
        let mut spec = example("cube_pinch_3d.json");
        assert_eq!(Scene3d::check(&spec).expect("checks").grid_shift, [0.0; 3]);
        spec.numerics.grid_shift = Some([0.25, 0.5, 1.0]);
        assert_eq!(
            Scene3d::check(&spec).expect("checks").grid_shift,
            [0.25, 0.5, 1.0]
        );
    }

    /// Bad 3D scenes are refused naming the field at fault.
    #[test]
    fn bad_3d_scenes_name_their_field() {
        let base = example("cube_pinch_3d.json");
        type Change = Box<dyn Fn(&mut Scene3dSpec)>;
        let cases: Vec<(&str, Change)> = vec![
            ("dimension", Box::new(|s| s.dimension = 2)),
            ("tank.depth", Box::new(|s| s.tank.depth = -1.0)),
            ("fluid.spacing", Box::new(|s| s.fluid.spacing = 0.0)),
            ("fluid.spacing", Box::new(|s| s.fluid.spacing = 0.001)),
            (
                "fluid.body_force[1]",
                Box::new(|s| s.fluid.body_force = Some([0.0, 500.0, 0.0])),
            ),
            (
                "fluid.body_force[2]",
                Box::new(|s| s.fluid.body_force = Some([0.0, 0.0, f64::NAN])),
            ),
            (
                "numerics.grid_shift[2]",
                Box::new(|s| s.numerics.grid_shift = Some([0.25, 0.5, 1.5])),
            ),
            (
                "numerics.grid_shift[0]",
                Box::new(|s| s.numerics.grid_shift = Some([-0.1, 0.0, 0.0])),
            ),
            ("duration_s", Box::new(|s| s.duration_s = f64::NAN)),
            (
                "object.radius",
                Box::new(|s| s.object.as_mut().expect("object").radius = Some(0.1)),
            ),
            (
                "object.radius",
                Box::new(|s| {
                    let o = s.object.as_mut().expect("object");
                    o.shape = super::super::spec3d::Shape3dKind::Sphere;
                    o.size = None;
                }),
            ),
            (
                "object.size[2]",
                Box::new(|s| s.object.as_mut().expect("object").size = Some([0.2, 0.2, 0.0])),
            ),
            (
                "object.center",
                Box::new(|s| s.object.as_mut().expect("object").center = [0.05, 0.25, 0.3]),
            ),
            (
                "object.orientation_deg[1]",
                Box::new(|s| s.object.as_mut().expect("object").orientation_deg[1] = f64::INFINITY),
            ),
            (
                "object.density",
                Box::new(|s| s.object.as_mut().expect("object").density = Some(900.0)),
            ),
            (
                "object.cells_per_edge",
                Box::new(|s| s.object.as_mut().expect("object").cells_per_edge = 0),
            ),
            (
                "hand.palm.position",
                Box::new(|s| s.hand.as_mut().expect("hand").palm.position = [0.3, 0.7, 0.3]),
            ),
            (
                "hand.fingers",
                Box::new(|s| {
                    let h = s.hand.as_mut().expect("hand");
                    h.fingers = Some(builtin_fingers(super::super::spec3d::BuiltinHand::Pinch));
                }),
            ),
            (
                "hand.fingers",
                Box::new(|s| {
                    let h = s.hand.as_mut().expect("hand");
                    h.builtin = None;
                }),
            ),
            (
                "hand.fingers[1].name",
                Box::new(|s| explicit(s, |f| f[1].name = f[0].name.clone())),
            ),
            (
                "hand.fingers[2].base",
                Box::new(|s| explicit(s, |f| f[2].base = [0.0, 0.0, 0.0])),
            ),
            (
                "hand.fingers[2].base",
                Box::new(|s| explicit(s, |f| f[2].base = [0.0, -0.2, 0.0])),
            ),
            (
                "hand.fingers[0].thickness",
                Box::new(|s| explicit(s, |f| f[0].thickness = 0.015)),
            ),
            (
                "hand.fingers[0].links[1]",
                Box::new(|s| explicit(s, |f| f[0].links[1] = 0.0)),
            ),
            (
                "hand.fingers[1].joints_deg[0]",
                Box::new(|s| explicit(s, |f| f[1].joints_deg[0] = 200.0)),
            ),
            (
                "hand.fingers[1].joint_speeds_rad_s[1]",
                Box::new(|s| explicit(s, |f| f[1].joint_speeds_rad_s[1] = f64::NAN)),
            ),
            // The middle finger moved onto the index finger.
            (
                "hand.fingers[1]",
                Box::new(|s| explicit(s, |f| f[1].base = [0.0, 0.03, 0.01])),
            ),
            // Fingers that start on the cube, and a palm whose fingers leave the tank.
            (
                "hand",
                Box::new(|s| s.hand.as_mut().expect("hand").palm.position = [0.38, 0.45, 0.3]),
            ),
            (
                "hand",
                Box::new(|s| s.hand.as_mut().expect("hand").palm.position = [0.3, 0.53, 0.55]),
            ),
            (
                "hand.start_ramp_s",
                Box::new(|s| s.hand.as_mut().expect("hand").start_ramp_s = -0.1),
            ),
        ];
        for (field, mutate) in cases {
            let mut spec = base.clone();
            mutate(&mut spec);
            let e = Scene3d::check(&spec).expect_err(field);
            assert_eq!(e.field, field, "{e}");
            assert!(!e.reason.is_empty());
        }
    }

    /// The pinch's fingers written out, changed by `f`.
    fn explicit(s: &mut Scene3dSpec, f: impl Fn(&mut Vec<crate::scene::spec3d::Finger3dSpec>)) {
        let h = s.hand.as_mut().expect("hand");
        let mut fingers = builtin_fingers(h.builtin.take().expect("builtin"));
        f(&mut fingers);
        h.fingers = Some(fingers);
    }

    #[test]
    fn a_scene_names_its_dimension() {
        assert_eq!(crate::scene::dimension_of("{}"), Some(2));
        assert_eq!(crate::scene::dimension_of(r#"{"dimension": 3}"#), Some(3));
        assert_eq!(crate::scene::dimension_of(r#"{"dimension": "x"}"#), None);
        assert_eq!(crate::scene::dimension_of("[1]"), None);
        let e = parse_spec3d(r#"{"dimension": 3, "tank": {"width": 1, "length": 2}}"#)
            .expect_err("unknown field");
        assert_eq!(e.field, "tank.length");
    }
}
