//! Validation of a [`SceneSpec`] into a [`Scene`]: every number finite and in range, every
//! body representable at the chosen resolution, the hand clear of the object and inside the
//! tank for its whole prescribed motion, and the particle count under [`MAX_PARTICLES`].

use super::spec::{
    ComplianceSpec, FluidSpec, HandSpec, Method, Motion, NumericsSpec, ObjectSpec, SceneSpec,
    ShapeKind,
};
use crate::error::SceneError;
use crate::geometry::{self_intersects, signed_area, Shape};
use crate::hand::{link_frames, Hand};
use crate::units::{rotate, Frame, Real, Vec2};

/// The most particles (fluid and solid together) one run may have. At about 250 bytes each
/// this is 0.5 GB, and at the measured rate on 2 cores such a run takes hours.
pub const MAX_PARTICLES: usize = 2_000_000;
/// The most grid cells one run of the grid method may have (about 0.4 GB of fields).
pub const MAX_CELLS: usize = 4_000_000;

/// A validated scene, in SI units and radians.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub tank: Tank,
    pub density: Real,
    /// Particle spacing (m).
    pub spacing: Real,
    /// Kinematic viscosity (m^2/s); above zero the laminar-viscosity effect runs.
    pub viscosity: Real,
    /// A uniform body acceleration on the water (m/s^2), or `None`.
    pub body_force: Option<Vec2>,
    /// Where the water is at the start.
    pub water: Water,
    pub object: Option<Object>,
    pub hand: Option<Hand>,
    /// Flexible distal links (`hand.compliance`), or `None` for rigid fingers.
    pub hand_compliance: Option<Compliance>,
    pub duration: Real,
    /// The preset that set the resolution, if any.
    pub preset: Option<super::Preset>,
    /// The numerical settings, checked (their ranges are those the scene check enforces);
    /// `numerics.method` is the method that runs, `sph` or `grid`, never `auto`.
    pub numerics: NumericsSpec,
    /// Why that method runs ([`SceneSpec::resolved_method`]), as `resolution.method_reason`
    /// reports it.
    pub method_reason: String,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tank {
    pub width: Real,
    pub height: Real,
    /// Periodic in x (no side walls).
    pub periodic_x: bool,
}

/// Where the water is at the start. Anything but `Full` has a free surface, and gravity acts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Water {
    /// The tank is full: everything is immersed, no free surface, no gravity (buoyancy of a
    /// suspended object cancels its weight).
    Full,
    /// Water up to this height (m) over the whole tank (`fluid.fill_height`).
    UpTo(Real),
    /// Water only in the box `lo..hi` (`fluid.region`), e.g. a dam-break column.
    Region { lo: Vec2, hi: Vec2 },
}

impl Water {
    /// Whether the water has a free surface (and so gravity acts).
    pub fn has_free_surface(&self) -> bool {
        !matches!(self, Water::Full)
    }

    /// Whether the point starts in water.
    pub fn contains(&self, p: Vec2) -> bool {
        match *self {
            Water::Full => true,
            Water::UpTo(h) => p.y < h,
            Water::Region { lo, hi } => p.x > lo.x && p.y > lo.y && p.x < hi.x && p.y < hi.y,
        }
    }

    /// Distance from a point in the water to the nearest part of its starting free surface
    /// (m): infinite for a full tank; a region's sides count, even where a wall stands.
    pub fn surface_distance(&self, p: Vec2) -> Real {
        match *self {
            Water::Full => Real::INFINITY,
            Water::UpTo(h) => h - p.y,
            Water::Region { lo, hi } => {
                (hi.y - p.y).min(p.y - lo.y).min(p.x - lo.x).min(hi.x - p.x)
            }
        }
    }

    /// Height of the water surface above the point at the start (m), for the hydrostatic
    /// initial pressure; 0 for a full tank.
    pub fn depth(&self, p: Vec2) -> Real {
        match *self {
            Water::Full => 0.0,
            Water::UpTo(h) => (h - p.y).max(0.0),
            Water::Region { hi, .. } => (hi.y - p.y).max(0.0),
        }
    }

    /// Height of the highest water above the tank's floor at the start (m): the largest
    /// fall, which sets the fastest flow gravity can make. 0 for a full tank.
    pub fn top(&self) -> Real {
        match *self {
            Water::Full => 0.0,
            Water::UpTo(h) => h,
            Water::Region { hi, .. } => hi.y,
        }
    }
}

/// A damped spring network (contract section 2, `compliance`): stiffness in N/m and damping in N s/m, both
/// per metre of depth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compliance {
    pub stiffness: Real,
    pub damping: Real,
}

/// The object: its outline, its pose at the start and how it may move.
#[derive(Debug, Clone, PartialEq)]
pub struct Object {
    /// Outline in the object frame.
    pub shape: Shape,
    /// World position of the object frame's origin.
    pub position: Vec2,
    /// Rotation of the object frame (rad).
    pub angle: Real,
    /// Held in place, or moved by the fluid (rigid-body effect).
    pub motion: Motion,
    /// Density (kg/m^3): its mass per metre is `density * area`.
    pub density: Real,
    /// A deformable surface (spring effect), or `None` for a rigid one.
    pub compliance: Option<Compliance>,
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
    /// The speed a free object reaches rising or sinking under an acceleration `g` (m/s^2)
    /// in water of density `fluid_density`, `sqrt(g D |rho_s - rho| / max(rho_s, rho))` over
    /// its size `D`: the speed scale of the flow it drives. 0 for a fixed object.
    pub fn buoyant_speed(&self, g: Real, fluid_density: Real) -> Real {
        if self.motion != Motion::Free {
            return 0.0;
        }
        let size = 2.0 * self.shape.bounding_radius();
        crate::units::buoyant_speed(g, size, self.density, fluid_density)
    }
    /// The centre of gravity in the world: the area centroid.
    pub fn center_of_gravity(&self) -> Vec2 {
        self.to_world(self.shape.centroid())
    }
    /// Signed distance from a world point to the outline (m).
    pub fn sdf(&self, world: Vec2) -> Real {
        self.shape.sdf(self.to_local(world))
    }
    /// The object frame now, for many distances at one pose (`distance_in`).
    pub fn frame(&self) -> Frame {
        Frame::new(self.position, self.angle)
    }
    /// `sdf(world)` with the pose's `frame()` computed once: the same value to the bit.
    pub fn distance_in(&self, frame: &Frame, world: Vec2) -> Real {
        self.shape.sdf(frame.to_local(world))
    }
}

fn err(field: &str, reason: impl Into<String>) -> SceneError {
    SceneError::new(field, reason)
}

/// Checks that `value` is finite and within `[lo, hi]`.
pub(super) fn in_range(
    field: &str,
    value: Real,
    lo: Real,
    hi: Real,
    unit: &str,
) -> Result<Real, SceneError> {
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

pub(super) fn positive(field: &str, value: Real, hi: Real, unit: &str) -> Result<Real, SceneError> {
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
                match spec.dimension {
                    3 => "a 3D scene is checked by Scene3d::check (scene::parse_spec3d) and simulated on the grid by sim::simulate_3d".to_string(),
                    d => format!("{d} is not a dimension preshape knows: 2 or 3"),
                },
            ));
        }
        let tank = Tank {
            width: positive("tank.width", spec.tank.width, 100.0, "m")?,
            height: positive("tank.height", spec.tank.height, 100.0, "m")?,
            periodic_x: spec.tank.periodic_x,
        };
        let resolved = spec.with_resolution_written_out();
        let (spacing, cfl) = (resolved.fluid.spacing, resolved.numerics.cfl);
        let fluid = FluidSpec {
            spacing,
            ..spec.fluid.clone()
        };
        // `resolved` names the method that runs (`auto` decided); so does the checked scene.
        let (_, method_reason) = spec.resolved_method();
        let numerics = check_numerics(&NumericsSpec {
            cfl,
            ..resolved.numerics.clone()
        })?;
        let (density, spacing, viscosity, water) = check_fluid(&fluid, &tank)?;
        if numerics.method == Method::Grid {
            check_grid_can_carry(&resolved, &water, spacing)?;
        }
        if water.has_free_surface() && numerics.background_pressure.is_some_and(|p| p != 0.0) {
            return Err(err(
                "numerics.background_pressure",
                "must be 0 or null with a free surface (the surface is at zero gauge pressure)",
            ));
        }
        let duration = positive("duration_s", spec.duration_s, 1000.0, "s")?;
        let body_force = spec
            .fluid
            .body_force
            .map(|a| -> Result<Vec2, SceneError> {
                Ok(Vec2::new(
                    in_range("fluid.body_force[0]", a[0], -100.0, 100.0, "m/s^2")?,
                    in_range("fluid.body_force[1]", a[1], -100.0, 100.0, "m/s^2")?,
                ))
            })
            .transpose()?;
        if tank.periodic_x {
            if spec.hand.is_some() {
                return Err(err(
                    "hand",
                    "a periodic tank (tank.periodic_x) takes no hand",
                ));
            }
            if water.has_free_surface() {
                return Err(err(
                    "tank.periodic_x",
                    "a periodic tank must be full (no fill_height or region)",
                ));
            }
            let support = 2.0 * numerics.smoothing_ratio * spacing;
            if tank.width < 3.0 * support {
                return Err(err(
                    "tank.width",
                    format!(
                        "a periodic tank must be at least three kernel supports ({:.4} m) wide",
                        3.0 * support
                    ),
                ));
            }
        }
        let object = spec
            .object
            .as_ref()
            .map(|o| check_object(o, &tank, spacing, density))
            .transpose()?;
        let hand = spec
            .hand
            .as_ref()
            .map(|h| check_hand(h, &tank, spacing, duration))
            .transpose()?;
        let hand_compliance = spec
            .hand
            .as_ref()
            .and_then(|h| h.compliance.as_ref())
            .map(|c| check_compliance("hand.compliance", c))
            .transpose()?;
        let scene = Scene {
            tank,
            density,
            spacing,
            viscosity,
            body_force,
            water,
            object,
            hand,
            hand_compliance,
            duration,
            preset: spec.preset,
            numerics,
            method_reason,
        };
        scene.check_clearance()?;
        if scene.numerics.method == Method::Grid {
            let cells = ((tank.width / spacing).round() * (tank.height / spacing).round()) as usize;
            if cells > MAX_CELLS {
                return Err(err(
                    "fluid.spacing",
                    format!(
                        "cell size {spacing} m needs {cells} grid cells, over the limit of \
                         {MAX_CELLS}; use a coarser spacing or a smaller tank"
                    ),
                ));
            }
            return Ok(scene);
        }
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
        let outline = hand.outline(self.spacing);
        let contact = self.numerics.contact_gap_m;
        let fingers = hand.finger_gap(&outline, &hand.links_at(0.0));
        if fingers <= contact {
            return Err(err(
                "hand.joints_deg",
                format!(
                    "the fingers start {fingers:.4} m from each other, within the contact gap \
                     numerics.contact_gap_m ({contact} m): open the joints"
                ),
            ));
        }
        if let Some(obj) = &self.object {
            let frame = obj.frame();
            let gap = Hand::outline_distance(&outline, &hand.links_at(0.0), |p| {
                obj.distance_in(&frame, p)
            });
            if gap <= 0.0 {
                return Err(err(
                    "hand",
                    "the hand overlaps the object at the start; move the palm or open the joints",
                ));
            }
            if gap <= contact {
                return Err(err(
                    "hand",
                    format!(
                        "a finger starts {gap:.4} m from the object, within the contact gap \
                         numerics.contact_gap_m ({contact} m): that is contact at the start"
                    ),
                ));
            }
        }
        let steps = 100;
        for i in 0..=steps {
            let t = self.duration * i as Real / steps as Real;
            let frames = link_frames(&hand.links_at(t));
            for (link, p) in &outline {
                let w = frames[*link].to_world(*p);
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
    if let Some(c) = n.cfl {
        positive("numerics.cfl", c, 0.5, "")?;
    }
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
    positive("numerics.contact_gap_m", n.contact_gap_m, 1.0, "m")?;
    Ok(n.clone())
}

/// What the grid method cannot simulate is refused naming `numerics.method`, and its bodies
/// must be two cells thick (the immersed boundary smears a surface over two cells).
fn check_grid_can_carry(spec: &SceneSpec, water: &Water, spacing: Real) -> Result<(), SceneError> {
    let refuse = |what: &str| {
        Err(err(
            "numerics.method",
            format!("the grid method cannot simulate {what}; use \"sph\" for this scene"),
        ))
    };
    if water.has_free_surface() {
        return refuse("a free surface (fluid.fill_height, fluid.region: dipping, dam break)");
    }
    if let Some(o) = &spec.object {
        if o.compliance.is_some() {
            return refuse("a compliant object (object.compliance)");
        }
    }
    if let Some(h) = &spec.hand {
        if h.compliance.is_some() {
            return refuse("flexible fingers (hand.compliance)");
        }
        if h.thickness.is_finite() && h.thickness < 2.0 * spacing {
            return Err(err(
                "hand.thickness",
                format!(
                    "fingers {} m thick are thinner than two grid cells ({spacing} m each): the \
                     immersed boundary cannot keep the water out; refine fluid.spacing to at most \
                     {}",
                    h.thickness,
                    0.5 * h.thickness
                ),
            ));
        }
    }
    Ok(())
}

fn check_fluid(f: &FluidSpec, tank: &Tank) -> Result<(Real, Real, Real, Water), SceneError> {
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
    let water = match (f.fill_height, f.region) {
        (Some(_), Some(_)) => {
            return Err(err(
                "fluid.region",
                "give either fill_height or region, not both",
            ))
        }
        (None, None) => Water::Full,
        (Some(h), None) => {
            in_range("fluid.fill_height", h, 0.0, tank.height, "m")?;
            if h < 4.0 * spacing {
                return Err(err(
                    "fluid.fill_height",
                    format!("{h} m of water is under four particle spacings ({spacing} m)"),
                ));
            }
            Water::UpTo(h)
        }
        (None, Some(r)) => {
            let limits = [tank.width, tank.height, tank.width, tank.height];
            for (k, (v, hi)) in r.iter().zip(limits).enumerate() {
                in_range(&format!("fluid.region[{k}]"), *v, 0.0, hi, "m")?;
            }
            let (lo, hi) = (Vec2::new(r[0], r[1]), Vec2::new(r[2], r[3]));
            if (hi - lo).min_element() < 4.0 * spacing {
                return Err(err(
                    "fluid.region",
                    format!(
                        "the box must be [x_min, y_min, x_max, y_max] with each side at least \
                         four particle spacings ({spacing} m) long"
                    ),
                ));
            }
            Water::Region { lo, hi }
        }
    };
    Ok((density, spacing, viscosity, water))
}

/// The stiffest spring accepted (N/m per metre): springs are integrated implicitly, so this is
/// a limit of meaning (a surface this stiff is rigid at any resolution), not of stability;
/// `hard_cases` runs it.
pub const MAX_STIFFNESS: Real = 1.0e9;

fn check_compliance(field: &str, c: &ComplianceSpec) -> Result<Compliance, SceneError> {
    Ok(Compliance {
        stiffness: positive(
            &format!("{field}.stiffness"),
            c.stiffness,
            MAX_STIFFNESS,
            "N/m",
        )?,
        damping: in_range(&format!("{field}.damping"), c.damping, 0.0, 1.0e6, "N s/m")?,
    })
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

fn check_object(
    o: &ObjectSpec,
    tank: &Tank,
    spacing: Real,
    fluid_density: Real,
) -> Result<Object, SceneError> {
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
    let density = match o.density {
        Some(d) => in_range("object.density", d, 1.0, 1.0e5, "kg/m^3")?,
        None => fluid_density,
    };
    let compliance = o
        .compliance
        .as_ref()
        .map(|c| check_compliance("object.compliance", c))
        .transpose()?;
    if compliance.is_some() && o.motion == Motion::Free {
        return Err(err(
            "object.compliance",
            "a deformable object must be \"fixed\" (free deformable bodies are not modelled)",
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
        motion: o.motion,
        density,
        compliance,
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
