//! The scene file as users write it (contract section 2). Every struct rejects unknown fields and
//! documents the default of each omitted field; the defaults are the example scene (contract section 2).
//! These types are checked into [`crate::scene::Scene`] before anything runs.

use crate::sph::kernel::KernelKind;
use crate::units::Real;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A whole scene file.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SceneSpec {
    /// Spatial dimension, default 2. A 3D scene (`"dimension": 3`) is a [`super::Scene3dSpec`]
    /// (since 0.4.6), checked, and simulated on the grid by the command line (since 0.4.7).
    #[serde(default = "default_dimension")]
    pub dimension: u32,
    #[serde(default)]
    pub tank: TankSpec,
    #[serde(default)]
    pub fluid: FluidSpec,
    /// The object; absent means a plain tank (validation cases).
    #[serde(default)]
    pub object: Option<ObjectSpec>,
    /// The hand; absent means no hand.
    #[serde(default)]
    pub hand: Option<HandSpec>,
    /// Longest simulated time (s), default 2.0. The run ends earlier at contact.
    #[serde(default = "default_duration")]
    pub duration_s: Real,
    /// A resolution preset (`fast`, `standard`, `accurate`); when given it sets
    /// `fluid.spacing` and `numerics.cfl` (see [`SceneSpec::with_resolution_written_out`]).
    #[serde(default)]
    pub preset: Option<Preset>,
    #[serde(default)]
    pub numerics: NumericsSpec,
}

impl SceneSpec {
    /// The same scene with `fluid.spacing` and `numerics.cfl` set to what runs: the preset's
    /// when it names one (the preset is kept, and sets the same values again), else the
    /// method's default CFL written out. A proof's scene says which resolution ran.
    pub fn with_resolution_written_out(&self) -> SceneSpec {
        let mut spec = self.clone();
        spec.numerics.method = self.resolved_method().0;
        let (spacing, cfl) = match spec.preset {
            Some(p) => p.settings_for(spec.numerics.method),
            None => (spec.fluid.spacing, spec.numerics.cfl()),
        };
        spec.fluid.spacing = spacing;
        spec.numerics.cfl = Some(cfl);
        spec
    }
}

impl SceneSpec {
    /// The method that runs and why: the one `numerics.method` names, or for `auto` the grid
    /// (on fully immersed scenes the more accurate and the faster method, docs/status.md)
    /// unless the scene needs what only SPH carries: a free surface, a compliant object,
    /// flexible fingers, or fingers thinner than two of the grid's cells at its resolution.
    /// Whether the water has a free surface (`fluid.fill_height` or `fluid.region`).
    pub fn has_free_surface(&self) -> bool {
        self.fluid.fill_height.is_some() || self.fluid.region.is_some()
    }

    pub fn resolved_method(&self) -> (Method, String) {
        if self.numerics.method != Method::Auto {
            return (
                self.numerics.method,
                format!(
                    "named by the scene (numerics.method \"{}\")",
                    self.numerics.method.name()
                ),
            );
        }
        let sph = |why: &str| {
            (
                Method::Sph,
                format!("auto: sph, the only method that carries {why}"),
            )
        };
        if self.has_free_surface() {
            return sph("a free surface (fluid.fill_height or fluid.region)");
        }
        if self.object.as_ref().is_some_and(|o| o.compliance.is_some()) {
            return sph("a compliant object (object.compliance)");
        }
        if let Some(h) = &self.hand {
            if h.compliance.is_some() {
                return sph("flexible fingers (hand.compliance)");
            }
            let cell = self
                .preset
                .map_or(self.fluid.spacing, |p| p.settings_for(Method::Grid).0);
            if h.thickness.is_finite() && h.thickness < 2.0 * cell {
                return (
                    Method::Sph,
                    format!(
                        "auto: sph, as fingers {} m thick are thinner than two grid cells of {cell} m",
                        h.thickness
                    ),
                );
            }
        }
        (
            Method::Grid,
            "auto: grid, the scene is fully immersed with rigid bodies".to_string(),
        )
    }
}

fn default_dimension() -> u32 {
    2
}
fn default_duration() -> Real {
    2.0
}

impl Default for SceneSpec {
    /// The example scene (contract section 2): a square under a symmetric two-finger pinch.
    fn default() -> Self {
        Self {
            dimension: 2,
            tank: TankSpec::default(),
            fluid: FluidSpec::default(),
            object: Some(ObjectSpec::default()),
            hand: Some(HandSpec::default()),
            duration_s: default_duration(),
            preset: None,
            numerics: NumericsSpec::default(),
        }
    }
}

/// The tank `[0, width] x [0, height]` (m), default 1 x 1.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct TankSpec {
    pub width: Real,
    pub height: Real,
    /// (ours) Periodic in x instead of closed by side walls: the water leaving at `x = width`
    /// comes back at `x = 0`, for validation channels (plane Poiseuille and Couette flows).
    /// Default false; no hand and no free surface in a periodic tank.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub periodic_x: bool,
}

impl Default for TankSpec {
    fn default() -> Self {
        Self {
            width: 1.0,
            height: 1.0,
            periodic_x: false,
        }
    }
}

/// The water.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct FluidSpec {
    /// Rest density rho0 (kg/m^3), default 1000.
    pub density: Real,
    /// Initial particle spacing (m), the resolution; default 0.01.
    pub spacing: Real,
    /// Kinematic viscosity (m^2/s), default 0 (inviscid; artificial viscosity only).
    pub viscosity: Real,
    /// Water depth (m) with air above, a free surface and gravity; `null` (default) fills the
    /// tank (no free surface, no gravity).
    pub fill_height: Option<Real>,
    /// `[x_min, y_min, x_max, y_max]`: fill only this box with water, with a free surface and
    /// gravity (a dam break); default `null`; not together with `fill_height`.
    pub region: Option<[Real; 4]>,
    /// (ours) A uniform body acceleration on the water (m/s^2), e.g. the pressure gradient
    /// that drives a channel flow; default `null` (none).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub body_force: Option<[Real; 2]>,
}

impl Default for FluidSpec {
    fn default() -> Self {
        Self {
            density: 1000.0,
            spacing: 0.01,
            viscosity: 0.0,
            fill_height: None,
            region: None,
            body_force: None,
        }
    }
}

/// The object's outline family.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, JsonSchema, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum ShapeKind {
    #[default]
    Rectangle,
    Circle,
    Polygon,
}

/// How the object moves.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, JsonSchema, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum Motion {
    /// Held in place; the moment on it is measured (default).
    #[default]
    Fixed,
    /// Turns and drifts under the fluid's force (eqs. 4.9-4.11).
    Free,
}

/// A damped spring network (section 4.3.8). On the object every spring of its surface
/// network has this stiffness and damping; on the hand they are the fingertip's lateral
/// stiffness and damping, a torsion spring `k L^2` at each distal joint.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ComplianceSpec {
    /// Spring stiffness (N/m per metre of depth), positive, at most `MAX_STIFFNESS`.
    pub stiffness: Real,
    /// Spring damping (N*s/m per metre of depth), at least 0.
    pub damping: Real,
}

/// The object. Which size fields apply depends on `shape`; a field of another shape is an error.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ObjectSpec {
    /// `rectangle` (default), `circle` or `polygon`.
    #[serde(default)]
    pub shape: ShapeKind,
    /// Rectangle width (m), default 0.2.
    #[serde(default)]
    pub width: Option<Real>,
    /// Rectangle height (m), default 0.2.
    #[serde(default)]
    pub height: Option<Real>,
    /// Circle radius (m), default 0.1.
    #[serde(default)]
    pub radius: Option<Real>,
    /// Polygon vertices in the object frame (m), counter-clockwise; required for a polygon.
    #[serde(default)]
    pub vertices: Option<Vec<[Real; 2]>>,
    /// Rectangle surface cells per face, default 4 (thesis table 4.1).
    #[serde(default)]
    pub cells_per_face: Option<u32>,
    /// Circle surface cells, default 16 (section 4.3.6).
    #[serde(default)]
    pub cells: Option<u32>,
    /// Polygon surface cells per edge, default 4.
    #[serde(default)]
    pub cells_per_edge: Option<u32>,
    /// Where the object frame's origin is (m), default (0.5, 0.4).
    #[serde(default = "default_center")]
    pub center: [Real; 2],
    /// Object frame rotation (degrees, counter-clockwise), default 0.
    #[serde(default)]
    pub angle_deg: Real,
    /// `fixed` (default) or `free`.
    #[serde(default)]
    pub motion: Motion,
    /// Object density (kg/m^3); default the fluid's.
    #[serde(default)]
    pub density: Option<Real>,
    /// Deformable surface (only for a `fixed` object); default none (rigid).
    #[serde(default)]
    pub compliance: Option<ComplianceSpec>,
}

fn default_center() -> [Real; 2] {
    [0.5, 0.4]
}

impl Default for ObjectSpec {
    fn default() -> Self {
        Self {
            shape: ShapeKind::Rectangle,
            width: Some(0.2),
            height: Some(0.2),
            radius: None,
            vertices: None,
            cells_per_face: Some(4),
            cells: None,
            cells_per_edge: None,
            center: default_center(),
            angle_deg: 0.0,
            motion: Motion::Fixed,
            density: None,
            compliance: None,
        }
    }
}

/// The palm: its wrist point, where it points and how fast it moves that way.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct PalmSpec {
    /// Wrist point (m), default (0.5, 0.7).
    pub position: [Real; 2],
    /// Direction the hand points and moves in (degrees from +x), default -90 (down).
    pub approach_deg: Real,
    /// Distance between the two finger bases (m), default 0.04.
    pub width: Real,
    /// Palm speed along the approach direction (m/s), default 0.
    pub speed: Real,
}

impl Default for PalmSpec {
    fn default() -> Self {
        Self {
            position: [0.5, 0.7],
            approach_deg: -90.0,
            width: 0.04,
            speed: 0.0,
        }
    }
}

/// The two-finger, two-link planar hand (thesis figure 4.2b).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct HandSpec {
    pub palm: PalmSpec,
    /// Proximal and distal link lengths (m), default [0.14, 0.12].
    pub links: [Real; 2],
    /// Finger thickness (m), default 0.03.
    pub thickness: Real,
    /// `[t1, t2, t3, t4]` (degrees): left base from the approach direction, left distal from the
    /// left proximal link, then the same for the right finger; default [55, -55, -55, 55].
    pub joints_deg: [Real; 4],
    /// Joint speeds (rad/s), default [-0.4, 0, 0.4, 0]: both base joints close at 0.4 rad/s.
    pub joint_speeds_rad_s: [Real; 4],
    /// Time over which the joint and palm speeds rise smoothly from rest (s), default 0.05.
    /// Real joints accelerate in finite time; 0 starts impulsively (see docs/scenes.md).
    pub start_ramp_s: Real,
    /// Flexible distal links; default none (rigid).
    pub compliance: Option<ComplianceSpec>,
}

impl Default for HandSpec {
    fn default() -> Self {
        Self {
            palm: PalmSpec::default(),
            links: [0.14, 0.12],
            thickness: 0.03,
            joints_deg: [55.0, -55.0, -55.0, 55.0],
            joint_speeds_rad_s: [-0.4, 0.0, 0.4, 0.0],
            start_ramp_s: 0.05,
            compliance: None,
        }
    }
}

/// The fluid method of a run (`numerics.method`).
///
/// A scene that names none asks for `auto` (since 0.4.0; until 0.3.6 it ran SPH): the grid
/// unless it needs what only SPH carries ([`SceneSpec::resolved_method`]). A checked scene,
/// a result, a dataset and a model always name `sph` or `grid`. `Default` is `Sph`, what a
/// dataset manifest or a checkpoint that names no method was made with (before the grid).
#[derive(
    Debug, Clone, Copy, Serialize, Deserialize, JsonSchema, PartialEq, Eq, Default, PartialOrd, Ord,
)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Weakly compressible SPH, fingers and object as "solidified fluid" particles.
    #[default]
    Sph,
    /// Incompressible Navier-Stokes on a staggered grid with the solids immersed (BDIM).
    Grid,
    /// The scene's default: the grid unless the scene has a free surface, a compliant object
    /// or flexible fingers (or fingers thinner than two of the grid's cells), which SPH.
    Auto,
}

impl Method {
    /// The methods that run.
    pub const ALL: [Method; 2] = [Method::Sph, Method::Grid];

    /// The name in scenes and results (`resolution.method`).
    pub fn name(self) -> &'static str {
        match self {
            Method::Sph => "sph",
            Method::Grid => "grid",
            Method::Auto => "auto",
        }
    }

    /// The CFL number of a scene that names none: SPH 0.25, the grid 0.5 (its presets' value).
    /// `Auto` is resolved per scene before anything runs; asked directly, it answers for the
    /// grid, what it picks for a fully immersed scene (so do the other per-method tables).
    pub fn default_cfl(self) -> Real {
        match self {
            Method::Sph => 0.25,
            Method::Grid | Method::Auto => GRID_STANDARD.1,
        }
    }

    /// What `resolution.method` says.
    pub fn result_name(self) -> &'static str {
        self.name()
    }

    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == s)
    }
}

fn is_auto(m: &Method) -> bool {
    *m == Method::Auto
}

fn is_default_gap(g: &Real) -> bool {
    *g == DEFAULT_CONTACT_GAP_M
}

/// The default `numerics.contact_gap_m`: the run ends when a finger's surface is this close to
/// the object (m), whatever the method and resolution. 2 cm is the gap at which the SPH `fast`
/// datasets (spacing 0.02 m, contact "within one spacing") ended, so their samples keep their
/// meaning.
pub const DEFAULT_CONTACT_GAP_M: Real = 0.02;

/// Resolution presets: accuracy traded for time (contract section 4), one ladder per method.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Preset {
    Fast,
    Standard,
    Accurate,
}

impl Preset {
    pub const ALL: [Preset; 3] = [Preset::Fast, Preset::Standard, Preset::Accurate];

    /// `(spacing m, CFL safety factor)` of the preset for `method`.
    pub fn settings_for(self, method: Method) -> (Real, Real) {
        match (method, self) {
            (Method::Sph, Preset::Fast) => (0.02, 0.3),
            (Method::Sph, Preset::Standard) => (0.01, 0.25),
            (Method::Sph, Preset::Accurate) => (0.007, 0.2),
            (Method::Grid | Method::Auto, Preset::Fast) => GRID_FAST,
            (Method::Grid | Method::Auto, Preset::Standard) => GRID_STANDARD,
            (Method::Grid | Method::Auto, Preset::Accurate) => GRID_ACCURATE,
        }
    }

    /// The SPH settings (the datasets' method).
    pub fn settings(self) -> (Real, Real) {
        self.settings_for(Method::Sph)
    }

    /// The relative errors of the preset's moments measured by the committed accuracy studies:
    /// `(mean moment over the common interval, end-window moment_z)`.
    pub fn measured_error_for(self, method: Method) -> (Real, Real) {
        match (method, self) {
            (Method::Sph, Preset::Fast) => SPH_FAST_ERR,
            (Method::Sph, Preset::Standard) => SPH_STANDARD_ERR,
            (Method::Sph, Preset::Accurate) => SPH_ACCURATE_ERR,
            (Method::Grid | Method::Auto, p) => {
                let (spacing, _) = p.settings_for(Method::Grid);
                let e = grid_measured_error(spacing, GRID_MEASURED_CFL)
                    .expect("every grid preset's cell is one the study measured");
                (e.mean_moment_rel_error, e.moment_z_rel_error)
            }
        }
    }

    /// The error this preset carried in its method's committed study, for a result: the grid's
    /// against the two-way study's converged estimate, SPH's against the finest grid run.
    pub fn error(self, method: Method) -> crate::result::PresetError {
        match method {
            Method::Grid | Method::Auto => {
                let (spacing, cfl) = self.settings_for(Method::Grid);
                grid_measured_error(spacing, cfl)
                    .expect("every grid preset's cell and CFL are ones the study measured")
            }
            Method::Sph => {
                let (mean, end) = self.measured_error_for(method);
                crate::result::PresetError {
                    mean_moment_rel_error: mean,
                    moment_z_rel_error: end,
                    source: "docs/accuracy/both/accuracy.md, docs/accuracy/both-tilted/accuracy.md"
                        .into(),
                    measured_against: "the finest grid run (1.8 mm cells at CFL 0.5), the larger \
                                       error of two scenes"
                        .into(),
                    reference_uncertainty: None,
                }
            }
        }
    }

    /// The error a run by `method` reports for this preset: SPH's with a free surface from
    /// its own dipping ladder ([`Preset::free_surface_error`]), every other from the method's
    /// study ([`Preset::error`]). The one place that choice is made, for results and for the
    /// service's proofs.
    pub fn error_for(self, method: Method, free_surface: bool) -> crate::result::PresetError {
        if method == Method::Sph && free_surface {
            self.free_surface_error()
        } else {
            self.error(method)
        }
    }

    /// The error an SPH run with a free surface reports (since 0.4.1): no grid run carries a
    /// free surface, so it is the spread of SPH's own ladder on an asymmetric dipping pinch,
    /// each preset's spacing against the finest run ([`SPH_FREE_SURFACE_STUDY`]).
    pub fn free_surface_error(self) -> crate::result::PresetError {
        let (mean, end) = match self {
            Preset::Fast => SPH_FREE_SURFACE_FAST_ERR,
            Preset::Standard => SPH_FREE_SURFACE_STANDARD_ERR,
            Preset::Accurate => SPH_FREE_SURFACE_ACCURATE_ERR,
        };
        crate::result::PresetError {
            mean_moment_rel_error: mean,
            moment_z_rel_error: end,
            source: SPH_FREE_SURFACE_STUDY.into(),
            measured_against: "SPH's own finest run (spacing 0.005 m) of an asymmetric dipping \
                               pinch (examples/scenes/dipping_pinch_asymmetric.json): the \
                               spread of a ladder of spacings, not a distance from a \
                               converged value"
                .into(),
            reference_uncertainty: None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Preset::Fast => "fast",
            Preset::Standard => "standard",
            Preset::Accurate => "accurate",
        }
    }

    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == s)
    }
}

/// SPH: the larger of the two committed comparisons (`docs/accuracy/both/`, the unequal-speed
/// pinch, and `docs/accuracy/both-tilted/`, the tilted pinch) against the finest grid run
/// (1.8 mm cells, with the forcing's moment as the grid's record: since 0.4.3, the grid centred
/// on the object, its three finest runs give -0.0733, -0.0756, -0.0756 and -0.1297, -0.1369,
/// -0.1387 N m/m; on 0.4.2 -0.0741, -0.0749, -0.0757 and -0.1325, -0.1345, -0.1415), as (mean
/// moment, end-window moment), for the ladder's run at the preset's spacing. Re-run 2026-12-22
/// on 0.4.2 (the packed fill, the bounded shift and the filled hinges of `physics::shifting`):
/// mean moment 38.4%, 19.0% and 31.7% (0.4.1: 25.0%, 27.4%, 35.4%), end window 48.2%, 111.2%
/// and 66.0% (38.1%, 30.4%, 86.5%); the unequal pinch's SPH end-window moment is near zero at
/// `standard` (0.014 against the grid's -0.123 N m/m). Re-run on 0.4.3 for the new grid
/// reference (the SPH runs are the same): mean moment 37.2%, 17.7% and 31.8%, end window
/// 48.2%, 111.2% and 66.0%.
/// Before the grid existed they were measured against SPH's own finest run (`docs/accuracy/`,
/// `docs/accuracy/tilted/`), which is not converged. The test
/// `every_preset_reports_the_error_its_study_measured` reads them back from the studies.
const SPH_FAST_ERR: (Real, Real) = (0.3716, 0.4821);
const SPH_STANDARD_ERR: (Real, Real) = (0.1768, 1.1119);
const SPH_ACCURATE_ERR: (Real, Real) = (0.3176, 0.6601);
/// The free-surface study: `preshape study accuracy --scene
/// examples/scenes/dipping_pinch_asymmetric.json --spacings 0.02,0.014,0.01,0.007,0.005 --cfls
/// 0.15 --out docs/accuracy/dipping`.
pub const SPH_FREE_SURFACE_STUDY: &str = "docs/accuracy/dipping/accuracy.md";
/// SPH with a free surface: the dipping study's runs at the presets' spacings against its
/// finest (0.005 m), as (mean moment, end-window moment), measured 2026-12-22 on 0.4.2. The
/// mean moment goes -0.0331, -0.0505, -0.0266, -0.0339, -0.0254 N m/m from 0.02 to 0.005 m
/// (0.4.1: -0.0024, -0.0560, -0.0266, -0.0283, -0.0254; the packed start and the bounded shift
/// leave 0.01 and 0.005 as they were; CFL 0.15 moves 0.01 by 0.4%); the end-window moment does
/// not settle (-0.873, -0.657, -0.289, -0.303, -0.215). The test
/// `every_preset_reports_the_error_its_study_measured` reads them back.
const SPH_FREE_SURFACE_FAST_ERR: (Real, Real) = (0.3008, 3.0543);
const SPH_FREE_SURFACE_STANDARD_ERR: (Real, Real) = (0.0473, 0.3417);
const SPH_FREE_SURFACE_ACCURATE_ERR: (Real, Real) = (0.3349, 0.4058);
/// Grid presets `(cell size m, CFL)`.
const GRID_FAST: (Real, Real) = (0.01, 0.5);
const GRID_STANDARD: (Real, Real) = (0.005, 0.5);
const GRID_ACCURATE: (Real, Real) = (0.0035, 0.5);
/// The grid presets' study: `preshape study convergence --out docs/accuracy/convergence`.
pub const GRID_STUDY: &str = "docs/accuracy/convergence/convergence.md";
/// The largest relative uncertainty of the study's estimates of the converged mean moment over
/// its scenes (0.0778 in 0.3.5-0.4.2, 0.1792 before 0.3.5, when one placement's luck decided
/// each cell's value).
const GRID_REFERENCE_UNCERTAINTY: Real = 0.0728;
/// Grid: measured by `preshape study convergence` (`docs/accuracy/convergence/`: four scenes,
/// two of them dataset samples, at cells 10 to 1.8 mm and CFL 0.5, 0.25 and 0.125, and each
/// cell at CFL 0.5 with the hand moved by 1/4, 1/2 and 3/4 of a cell along the diagonal, each
/// less its share of a whole cell's move), the largest over the scenes and their placements of
/// the runs at each cell and CFL 0.5 against the Richardson estimate, as (cell m, mean moment,
/// end-window moment), the forcing's moment being the record. The presets are three of these
/// cells (`fast` 10 mm, `standard` 5 mm, `accurate` 3.5 mm); since 0.4.5 a grid run at any
/// of them without a preset reports its error too ([`grid_measured_error`]). The 1.8, 2.5 and
/// 3.5 mm cells are also the ones the estimate is extrapolated from, so their distance from it
/// is bounded below by its uncertainty ([`GRID_REFERENCE_UNCERTAINTY`]), not by zero. Since
/// 0.4.3 the grid centres a cell on the object (`grid::run::object_centred_layout`): until then
/// where a scene fell within a cell moved a fixed axis-aligned square's moment by up to +-16%
/// at 5 mm, and the presets measured (0.5972, 0.5798), (0.3008, 0.2308) and (0.1193, 0.0899)
/// with the scene moved as a whole. Until 0.3.5 one placement per cell hid that (`standard`
/// said 14.2%), and until 0.3.2 they were measured against the finest run of a ladder refined
/// at a fixed CFL of 0.5, whose step-dependent band cancelled part of the error in space
/// (`standard` said 1.8%).
const GRID_MEASURED_CELLS: [(Real, Real, Real); 6] = [
    (0.01, 0.3078, 0.3533),
    (0.007, 0.1695, 0.2584),
    (0.005, 0.0654, 0.1099),
    (0.0035, 0.0503, 0.1250),
    (0.0025, 0.0280, 0.0547),
    (0.0018, 0.0186, 0.0290),
];
/// The CFL number of the study's runs with placements, the grid's default
/// ([`Method::default_cfl`]); its runs at 0.25 and 0.125 are of the unmoved scenes only.
pub const GRID_MEASURED_CFL: Real = 0.5;

/// The cells (m) at which the grid's error is measured ([`grid_measured_error`]), coarsest
/// first.
pub fn grid_measured_cells() -> impl Iterator<Item = Real> {
    GRID_MEASURED_CELLS.iter().map(|c| c.0)
}

/// The grid's measured error for a run at `spacing` and `cfl`, when the committed study ran
/// that cell at that CFL with its placements: the largest over its scenes and placements
/// against the Richardson estimate of the converged value ([`GRID_STUDY`]). `None` for any
/// other resolution: the study says nothing about it.
pub fn grid_measured_error(spacing: Real, cfl: Real) -> Option<crate::result::PresetError> {
    let same = |a: Real, b: Real| (a - b).abs() <= 1e-9 * b.abs();
    if !same(cfl, GRID_MEASURED_CFL) {
        return None;
    }
    let &(_, mean, end) = GRID_MEASURED_CELLS.iter().find(|c| same(spacing, c.0))?;
    Some(crate::result::PresetError {
        mean_moment_rel_error: mean,
        moment_z_rel_error: end,
        source: GRID_STUDY.into(),
        measured_against: "the Richardson estimate of the converged value in space, time and \
                           placement (cells 3.5, 2.5 and 1.8 mm, each at CFL 0.5, 0.25 and \
                           0.125 and with the hand moved by 1/4, 1/2 and 3/4 of a cell on a grid \
                           centred on the object), the largest error over four scenes and their \
                           placements within a cell"
            .into(),
        reference_uncertainty: Some(GRID_REFERENCE_UNCERTAINTY),
    })
}

/// Numerical settings; every one has a physically chosen default.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct NumericsSpec {
    /// Smoothing kernel, default `wendland_c2`.
    pub kernel: KernelKind,
    /// Smoothing length over spacing, `h / dx`, default 1.3.
    pub smoothing_ratio: Real,
    /// CFL safety factor of the time step; default `null` = the method's
    /// ([`Method::default_cfl`]: 0.25 for SPH on `h / (c0 + v_max)` and `sqrt(h / a_max)`, 0.5
    /// for the grid on `dx / v_max`), whether or not a preset sets the spacing. A checked
    /// scene always holds the value that runs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cfl: Option<Real>,
    /// Artificial sound speed c0 (m/s); default `null` = `sound_speed_factor` times the largest
    /// speed the hand's kinematics reach, and at least ten times each speed that gravity or a
    /// body force gives the water or a free object (docs/scenes.md), never below 1 m/s.
    pub sound_speed: Option<Real>,
    /// c0 over the largest body speed, default 100. Water squeezed out between closing fingers
    /// and the object moves up to about ten times as fast as the fingers (measured: 1.3 m/s
    /// jets for 0.1 m/s fingertips in the example), and c0 must stay ten times above that.
    pub sound_speed_factor: Real,
    /// Tait exponent gamma, default 7.
    pub eos_exponent: Real,
    /// Background pressure (Pa) that keeps the absolute pressure positive; default `null` =
    /// `rho0 (5 v_body)^2` with `v_body` the largest hand speed.
    pub background_pressure: Option<Real>,
    /// Monaghan artificial viscosity alpha, default 0.02.
    pub artificial_viscosity: Real,
    /// delta-SPH density diffusion coefficient (Molteni & Colagrossi 2009), default 0.1.
    pub density_diffusion: Real,
    /// Particle shifting (Sun et al. 2017) keeps particles evenly spread, default true.
    pub particle_shifting: bool,
    /// Window at the end of the run over which `moment_z`, `force` and `cell_moments` are
    /// averaged (s), default 0.05.
    pub moment_window_s: Real,
    /// `auto` (default since 0.4.0), `sph` or `grid`: the fluid method (see docs/methods.md).
    #[serde(skip_serializing_if = "is_auto")]
    pub method: Method,
    /// The run ends at contact: when a finger's surface comes within this gap of the object
    /// (m), default [`DEFAULT_CONTACT_GAP_M`] for every method and resolution. A scene whose
    /// fingers start this close is refused.
    #[serde(skip_serializing_if = "is_default_gap")]
    pub contact_gap_m: Real,
}

impl NumericsSpec {
    /// The CFL number that runs: the one given, else the method's default.
    pub fn cfl(&self) -> Real {
        self.cfl.unwrap_or(self.method.default_cfl())
    }
}

impl Default for NumericsSpec {
    fn default() -> Self {
        Self {
            kernel: KernelKind::WendlandC2,
            smoothing_ratio: 1.3,
            cfl: None,
            sound_speed: None,
            sound_speed_factor: 100.0,
            eos_exponent: 7.0,
            background_pressure: None,
            artificial_viscosity: 0.02,
            density_diffusion: 0.1,
            particle_shifting: true,
            moment_window_s: 0.05,
            method: Method::Auto,
            contact_gap_m: DEFAULT_CONTACT_GAP_M,
        }
    }
}
