//! Validation of a [`SceneSpec`] into a [`Scene`]: every number finite and in range, every
//! body representable at the chosen resolution, the hand clear of the object and inside the
//! tank for its whole prescribed motion, and the particle count under [`MAX_PARTICLES`].

use super::spec::{FluidSpec, HandSpec, Motion, NumericsSpec, ObjectSpec, SceneSpec, ShapeKind};
use crate::error::SceneError;
use crate::geometry::{self_intersects, signed_area, Shape};
use crate::hand::Hand;
use crate::units::{rotate, Real, Vec2};

/// The most particles (fluid and solid together) one run may have. At about 250 bytes each
/// this is 0.5 GB, and at the measured rate on 2 cores such a run takes hours.
pub const MAX_PARTICLES: usize = 2_000_000;

/// A validated scene, in SI units and radians.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub tank: Tank,
    pub density: Real,
    /// Particle spacing (m).
    pub spacing: Real,
    /// Kinematic viscosity (m^2/s).
    pub viscosity: Real,
    pub object: Option<Object>,
    pub hand: Option<Hand>,
    pub duration: Real,
    /// The preset that set the resolution, if any.
    pub preset: Option<super::Preset>,
    /// The numerical settings, checked (their ranges are those of [`check_numerics`]).
    pub numerics: NumericsSpec,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tank {
    pub width: Real,
    pub height: Real,
}

/// A fixed rigid object.
#[derive(Debug, Clone, PartialEq)]
pub struct Object {
    /// Outline in the object frame.
    pub shape: Shape,
    /// World position of the object frame's origin.
    pub position: Vec2,
    /// Rotation of the object frame (rad).
    pub angle: Real,
}

impl Object {
    /// World position of a body-frame point.
    pub fn to_world(&self, local: Vec2) -> Vec2 {
        self.position + rotate(local, self.angle)
    }
    /// Body-frame position of a world point.
    pub fn to_local(&self, world: Vec2) -> Vec2 {
        rotate(world - self.position, -self.angle)
    }
    /// The centre of gravity in the world: the area centroid.
    pub fn center_of_gravity(&self) -> Vec2 {
        self.to_world(self.shape.centroid())
    }
    /// Signed distance from a world point to the outline (m).
    pub fn sdf(&self, world: Vec2) -> Real {
        self.shape.sdf(self.to_local(world))
    }
}

fn err(field: &str, reason: impl Into<String>) -> SceneError {
    SceneError::new(field, reason)
}

/// Checks that `value` is finite and within `[lo, hi]`.
fn in_range(field: &str, value: Real, lo: Real, hi: Real, unit: &str) -> Result<Real, SceneError> {
    if !value.is_finite() {
        return Err(err(field, format!("must be a finite number, got {value}")));
    }
    if value < lo || value > hi {
        return Err(err(
            field,
            format!("{value} {unit} is out of range; expected {lo} to {hi} {unit}"),
        ));
    }
    Ok(value)
}

fn positive(field: &str, value: Real, hi: Real, unit: &str) -> Result<Real, SceneError> {
    in_range(field, value, 0.0, hi, unit)?;
    if value <= 0.0 {
        return Err(err(field, format!("must be positive, got {value} {unit}")));
    }
    Ok(value)
}

impl Scene {
    /// Validates a parsed scene. The first problem found is returned, naming its field.
    pub fn check(spec: &SceneSpec) -> Result<Scene, SceneError> {
        if spec.dimension != 2 {
            return Err(err(
                "dimension",
                format!(
                    "{} is not supported yet; only 2D scenes run (3D is planned)",
                    spec.dimension
                ),
            ));
        }
        let tank = Tank {
            width: positive("tank.width", spec.tank.width, 100.0, "m")?,
            height: positive("tank.height", spec.tank.height, 100.0, "m")?,
        };
        let (mut spacing, mut cfl) = (spec.fluid.spacing, spec.numerics.cfl);
        if let Some(p) = spec.preset {
            (spacing, cfl) = p.settings();
        }
        let fluid = FluidSpec {
            spacing,
            ..spec.fluid.clone()
        };
        let numerics = check_numerics(&NumericsSpec {
            cfl,
            ..spec.numerics.clone()
        })?;
        let (density, spacing, viscosity) = check_fluid(&fluid, &tank)?;
        let duration = positive("duration_s", spec.duration_s, 1000.0, "s")?;
        let object = spec
            .object
            .as_ref()
            .map(|o| check_object(o, &tank, spacing))
            .transpose()?;
        let hand = spec
            .hand
            .as_ref()
            .map(|h| check_hand(h, &tank, spacing, duration))
            .transpose()?;
        let scene = Scene {
            tank,
            density,
            spacing,
            viscosity,
            object,
            hand,
            duration,
            preset: spec.preset,
            numerics,
        };
        scene.check_clearance()?;
        let n = scene.estimated_particles();
        if n > MAX_PARTICLES {
            return Err(err(
                "fluid.spacing",
                format!(
                    "spacing {spacing} m needs about {n} particles, over the limit of \
                     {MAX_PARTICLES}; use a coarser spacing or a smaller tank"
                ),
            ));
        }
        Ok(scene)
    }

    /// Smoothing length `h = smoothing_ratio * spacing` (m).
    pub fn smoothing_length(&self) -> Real {
        self.numerics.smoothing_ratio * self.spacing
    }

    /// A quick upper estimate of the particle count: the tank with its wall layers.
    pub fn estimated_particles(&self) -> usize {
        let pad = 2.0 * self.smoothing_length() + self.spacing;
        let nx = (self.tank.width + 2.0 * pad) / self.spacing;
        let ny = (self.tank.height + 2.0 * pad) / self.spacing;
        (nx * ny).ceil() as usize
    }

    /// The hand must start clear of the object by more than one spacing, and stay inside the
    /// tank for its whole prescribed motion.
    fn check_clearance(&self) -> Result<(), SceneError> {
        let Some(hand) = &self.hand else {
            return Ok(());
        };
        let outline = crate::bodies::hand_outline(hand, self.spacing);
        if let Some(obj) = &self.object {
            let links = hand.links_at(0.0);
            let gap = outline
                .iter()
                .map(|(link, p)| obj.sdf(links[*link].position(*p)))
                .fold(Real::INFINITY, Real::min);
            if gap <= 0.0 {
                return Err(err(
                    "hand",
                    "the hand overlaps the object at the start; move the palm or open the joints",
                ));
            }
            if gap <= self.spacing {
                return Err(err(
                    "hand",
                    format!(
                        "a finger starts {gap:.4} m from the object, within one particle spacing \
                         ({} m): that is contact at the start",
                        self.spacing
                    ),
                ));
            }
        }
        let steps = 100;
        for i in 0..=steps {
            let t = self.duration * i as Real / steps as Real;
            let links = hand.links_at(t);
            for (link, p) in &outline {
                let w = links[*link].position(*p);
                let margin = 0.5 * self.spacing;
                if w.x < margin
                    || w.y < margin
                    || w.x > self.tank.width - margin
                    || w.y > self.tank.height - margin
                {
                    return Err(err(
                        "hand",
                        format!(
                            "the hand reaches ({:.3}, {:.3}) m at t = {t:.3} s, outside the tank; \
                             move the palm, slow it, or shorten duration_s",
                            w.x, w.y
                        ),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// Checks every numerical setting's range; the settings themselves are kept as given.
fn check_numerics(n: &NumericsSpec) -> Result<NumericsSpec, SceneError> {
    if let Some(c) = n.sound_speed {
        positive("numerics.sound_speed", c, 1.0e4, "m/s")?;
    }
    if let Some(p) = n.background_pressure {
        in_range("numerics.background_pressure", p, 0.0, 1.0e7, "Pa")?;
    }
    in_range("numerics.smoothing_ratio", n.smoothing_ratio, 1.0, 2.0, "")?;
    positive("numerics.cfl", n.cfl, 0.5, "")?;
    in_range(
        "numerics.sound_speed_factor",
        n.sound_speed_factor,
        10.0,
        1000.0,
        "",
    )?;
    in_range("numerics.eos_exponent", n.eos_exponent, 1.0, 7.0, "")?;
    in_range(
        "numerics.artificial_viscosity",
        n.artificial_viscosity,
        0.0,
        1.0,
        "",
    )?;
    in_range(
        "numerics.density_diffusion",
        n.density_diffusion,
        0.0,
        1.0,
        "",
    )?;
    in_range(
        "numerics.moment_window_s",
        n.moment_window_s,
        0.0,
        10.0,
        "s",
    )?;
    Ok(n.clone())
}

fn check_fluid(f: &FluidSpec, tank: &Tank) -> Result<(Real, Real, Real), SceneError> {
    let density = in_range("fluid.density", f.density, 1.0, 1.0e5, "kg/m^3")?;
    let spacing = positive("fluid.spacing", f.spacing, 1.0, "m")?;
    let min_side = tank.width.min(tank.height);
    if spacing > min_side / 10.0 {
        return Err(err(
            "fluid.spacing",
            format!("{spacing} m leaves fewer than 10 particles across the tank ({min_side} m)"),
        ));
    }
    let viscosity = in_range("fluid.viscosity", f.viscosity, 0.0, 1.0, "m^2/s")?;
    if viscosity > 0.0 {
        return Err(err(
            "fluid.viscosity",
            "laminar viscosity is not available yet; use 0 (artificial viscosity only)",
        ));
    }
    if let Some(h) = f.fill_height {
        in_range("fluid.fill_height", h, 0.0, tank.height, "m")?;
        return Err(err(
            "fluid.fill_height",
            "free surfaces (dipping) are not available yet; use null for a full tank",
        ));
    }
    if let Some(r) = f.region {
        for v in r {
            in_range("fluid.region", v, 0.0, tank.width.max(tank.height), "m")?;
        }
        return Err(err(
            "fluid.region",
            "partly filled tanks are not available yet; use null for a full tank",
        ));
    }
    Ok((density, spacing, viscosity))
}

fn reject_field<T>(field: &str, value: &Option<T>, shape: &str) -> Result<(), SceneError> {
    if value.is_some() {
        return Err(err(field, format!("does not apply to a {shape}")));
    }
    Ok(())
}

fn cells(field: &str, value: Option<u32>, default: u32) -> Result<usize, SceneError> {
    let n = value.unwrap_or(default);
    if n == 0 || n > 1000 {
        return Err(err(
            field,
            format!("{n} is out of range; expected 1 to 1000 cells"),
        ));
    }
    Ok(n as usize)
}

fn check_object(o: &ObjectSpec, tank: &Tank, spacing: Real) -> Result<Object, SceneError> {
    let shape = match o.shape {
        ShapeKind::Rectangle => {
            reject_field("object.radius", &o.radius, "rectangle")?;
            reject_field("object.vertices", &o.vertices, "rectangle")?;
            reject_field("object.cells", &o.cells, "rectangle (use cells_per_face)")?;
            reject_field("object.cells_per_edge", &o.cells_per_edge, "rectangle")?;
            let w = positive("object.width", o.width.unwrap_or(0.2), 100.0, "m")?;
            let h = positive("object.height", o.height.unwrap_or(0.2), 100.0, "m")?;
            Shape::rectangle(w, h, cells("object.cells_per_face", o.cells_per_face, 4)?)
        }
        ShapeKind::Circle => {
            reject_field("object.width", &o.width, "circle")?;
            reject_field("object.height", &o.height, "circle")?;
            reject_field("object.vertices", &o.vertices, "circle")?;
            reject_field(
                "object.cells_per_face",
                &o.cells_per_face,
                "circle (use cells)",
            )?;
            reject_field("object.cells_per_edge", &o.cells_per_edge, "circle")?;
            Shape::Circle {
                radius: positive("object.radius", o.radius.unwrap_or(0.1), 100.0, "m")?,
                cells: cells("object.cells", o.cells, 16)?,
            }
        }
        ShapeKind::Polygon => {
            reject_field("object.width", &o.width, "polygon")?;
            reject_field("object.height", &o.height, "polygon")?;
            reject_field("object.radius", &o.radius, "polygon")?;
            reject_field("object.cells", &o.cells, "polygon (use cells_per_edge)")?;
            reject_field(
                "object.cells_per_face",
                &o.cells_per_face,
                "polygon (use cells_per_edge)",
            )?;
            let Some(raw) = &o.vertices else {
                return Err(err("object.vertices", "a polygon needs its vertices"));
            };
            if raw.len() < 3 || raw.len() > 256 {
                return Err(err(
                    "object.vertices",
                    format!("{} vertices; expected 3 to 256", raw.len()),
                ));
            }
            let mut vertices = Vec::with_capacity(raw.len());
            for (i, v) in raw.iter().enumerate() {
                for (k, c) in v.iter().enumerate() {
                    in_range(
                        &format!("object.vertices[{i}][{k}]"),
                        *c,
                        -100.0,
                        100.0,
                        "m",
                    )?;
                }
                vertices.push(Vec2::new(v[0], v[1]));
            }
            if signed_area(&vertices) <= 0.0 {
                return Err(err(
                    "object.vertices",
                    "must be counter-clockwise (positive signed area)",
                ));
            }
            if self_intersects(&vertices) {
                return Err(err(
                    "object.vertices",
                    "edges cross each other; the polygon must be simple",
                ));
            }
            Shape::Polygon {
                vertices,
                cells_per_edge: cells("object.cells_per_edge", o.cells_per_edge, 4)?,
                rectangle: None,
            }
        }
    };
    let thinnest = shape.thinnest_dimension();
    if thinnest < 2.0 * spacing {
        return Err(err(
            "object",
            format!(
                "the object is {thinnest:.4} m across at its thinnest, less than two particle \
                 spacings ({:.4} m): the resolution cannot represent it; refine fluid.spacing",
                2.0 * spacing
            ),
        ));
    }
    if o.motion == Motion::Free {
        return Err(err(
            "object.motion",
            "\"free\" objects are not available yet; use \"fixed\"",
        ));
    }
    if let Some(d) = o.density {
        in_range("object.density", d, 1.0, 1.0e5, "kg/m^3")?;
    }
    if o.compliance.is_some() {
        return Err(err(
            "object.compliance",
            "compliant objects are not available yet; use null",
        ));
    }
    let position = Vec2::new(
        in_range("object.center[0]", o.center[0], 0.0, tank.width, "m")?,
        in_range("object.center[1]", o.center[1], 0.0, tank.height, "m")?,
    );
    let angle = in_range("object.angle_deg", o.angle_deg, -360.0, 360.0, "deg")?.to_radians();
    let object = Object {
        shape,
        position,
        angle,
    };
    // The whole outline must be inside the tank with a spacing to spare.
    let probe = object.shape.sample(spacing, spacing);
    for s in probe {
        let w = object.to_world(s.local);
        if w.x < spacing
            || w.y < spacing
            || w.x > tank.width - spacing
            || w.y > tank.height - spacing
        {
            return Err(err(
                "object.center",
                format!(
                    "the object reaches ({:.3}, {:.3}) m, outside the tank or touching its walls",
                    w.x, w.y
                ),
            ));
        }
    }
    Ok(object)
}

fn check_hand(
    h: &HandSpec,
    tank: &Tank,
    spacing: Real,
    _duration: Real,
) -> Result<Hand, SceneError> {
    let size = tank.width.max(tank.height);
    let wrist = Vec2::new(
        in_range(
            "hand.palm.position[0]",
            h.palm.position[0],
            0.0,
            tank.width,
            "m",
        )?,
        in_range(
            "hand.palm.position[1]",
            h.palm.position[1],
            0.0,
            tank.height,
            "m",
        )?,
    );
    let approach = in_range(
        "hand.palm.approach_deg",
        h.palm.approach_deg,
        -360.0,
        360.0,
        "deg",
    )?;
    let palm_width = in_range("hand.palm.width", h.palm.width, 0.0, size, "m")?;
    let palm_speed = in_range("hand.palm.speed", h.palm.speed, -10.0, 10.0, "m/s")?;
    let links = [
        positive("hand.links[0]", h.links[0], size, "m")?,
        positive("hand.links[1]", h.links[1], size, "m")?,
    ];
    let thickness = positive("hand.thickness", h.thickness, size, "m")?;
    if thickness < spacing {
        return Err(err(
            "hand.thickness",
            format!(
                "fingers {thickness} m thick are thinner than one particle spacing ({spacing} m): \
                 the resolution cannot represent them; refine fluid.spacing to at most {thickness}"
            ),
        ));
    }
    for (k, l) in links.iter().enumerate() {
        if *l < 2.0 * spacing {
            return Err(err(
                &format!("hand.links[{k}]"),
                format!("a {l} m link is shorter than two particle spacings ({spacing} m)"),
            ));
        }
    }
    let mut joints = [0.0; 4];
    let mut speeds = [0.0; 4];
    for k in 0..4 {
        joints[k] = in_range(
            &format!("hand.joints_deg[{k}]"),
            h.joints_deg[k],
            -180.0,
            180.0,
            "deg",
        )?
        .to_radians();
        speeds[k] = in_range(
            &format!("hand.joint_speeds_rad_s[{k}]"),
            h.joint_speeds_rad_s[k],
            -50.0,
            50.0,
            "rad/s",
        )?;
    }
    let start_ramp = in_range("hand.start_ramp_s", h.start_ramp_s, 0.0, 10.0, "s")?;
    if h.compliance.is_some() {
        return Err(err(
            "hand.compliance",
            "flexible fingers are not available yet; use null",
        ));
    }
    Ok(Hand {
        wrist,
        approach: approach.to_radians(),
        palm_width,
        palm_speed,
        links,
        thickness,
        joints,
        joint_speeds: speeds,
        start_ramp,
    })
}
