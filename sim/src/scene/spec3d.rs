//! The 3D scene file (`"dimension": 3`, issue 34; contract section 2a): a box tank, an object
//! that is a box, a sphere or a cylinder in any orientation, and a hand of any number of
//! two-link fingers on a palm, each bending in its own plane (thesis section 4.2: "5 fingers
//! made up with 2 joints each which are revolute; the fingers undergo individually pitch
//! motion within their own finger plane"). Every struct rejects unknown fields and documents
//! the default of each omitted field; [`crate::scene::Scene3d::check`] checks them.
//!
//! Frames: the tank's corner is the origin, x right, y up, z towards the viewer (so a 2D scene
//! is the slice z = const of a 3D one). An orientation is `[roll, pitch, yaw]` in degrees about
//! the fixed x, y and z axes, applied in that order (`R = Rz(yaw) Ry(pitch) Rx(roll)`, ROS's
//! RPY convention).

use crate::units::Real;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A whole 3D scene file.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Scene3dSpec {
    /// Must be 3.
    pub dimension: u32,
    #[serde(default)]
    pub tank: Tank3dSpec,
    #[serde(default)]
    pub fluid: Fluid3dSpec,
    /// The object; absent means a plain tank.
    #[serde(default)]
    pub object: Option<Object3dSpec>,
    /// The hand; absent means no hand.
    #[serde(default)]
    pub hand: Option<Hand3dSpec>,
    /// Longest simulated time (s), default 2.0. The run ends earlier at contact.
    #[serde(default = "default_duration")]
    pub duration_s: Real,
    /// The run ends when a finger's surface comes within this gap of the object (m), default
    /// [`crate::scene::DEFAULT_CONTACT_GAP_M`], as in 2D. A scene whose fingers start this close
    /// is refused.
    #[serde(default = "default_contact_gap")]
    pub contact_gap_m: Real,
    /// The time step's CFL number (since 0.4.7), default 0.5 as in 2D: a study refines the
    /// step at a fixed cell with it.
    #[serde(default)]
    pub numerics: Numerics3dSpec,
}

/// How a 3D scene is stepped.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Numerics3dSpec {
    /// The CFL number, in (0, 0.5] as in 2D; absent: 0.5.
    pub cfl: Option<Real>,
    /// Where the grid falls on the scene (since 0.4.17): the grid centres a cell on the
    /// object's centre moved by these shares of a cell along x, y and z, each 0 to 1 (a whole
    /// cell is the unshifted grid); absent: none. The same scene on shifted grids measures how
    /// much a result owes to where the cells fall (docs/3d.md, "Where the scene falls on the
    /// grid").
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grid_shift: Option<[Real; 3]>,
}

fn default_duration() -> Real {
    2.0
}

fn default_contact_gap() -> Real {
    super::spec::DEFAULT_CONTACT_GAP_M
}

/// The tank: a closed box from the origin to `[width, height, depth]` (m), default 0.6 m each
/// way (the object's size times three).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Tank3dSpec {
    pub width: Real,
    pub height: Real,
    pub depth: Real,
}

impl Default for Tank3dSpec {
    fn default() -> Self {
        Self {
            width: 0.6,
            height: 0.6,
            depth: 0.6,
        }
    }
}

/// The water, filling the tank.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Fluid3dSpec {
    /// kg/m^3, default 1000.
    pub density: Real,
    /// The grid's cell size (m), default 0.01.
    pub spacing: Real,
    /// Kinematic viscosity (m^2/s), default 0 (as the 2D datasets).
    pub viscosity: Real,
    /// (ours, since 0.4.16) A uniform acceleration on the water alone (m/s^2), as the 2D
    /// scene's: its pressure gradient pushes a free object as buoyancy would; default `null`
    /// (none).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub body_force: Option<[Real; 3]>,
}

impl Default for Fluid3dSpec {
    fn default() -> Self {
        Self {
            density: 1000.0,
            spacing: 0.01,
            viscosity: 0.0,
            body_force: None,
        }
    }
}

/// The object's shape.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Shape3dKind {
    /// Edges `size` along its own x, y and z.
    Box,
    /// `radius`.
    Sphere,
    /// `radius` and `length` along its own z axis.
    Cylinder,
}

/// Whether the object is held in place or moves with the water's push.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, JsonSchema, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum Motion3d {
    /// Held: the loads on it are measured (the datasets' case).
    #[default]
    Fixed,
    /// A 6-DOF rigid body of `density`.
    Free,
}

/// The object (default: the 0.2 m cube in the middle of the default tank).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Object3dSpec {
    pub shape: Shape3dKind,
    /// A box's edges along its own x, y, z (m), default [0.2, 0.2, 0.2]; only for a box.
    pub size: Option<[Real; 3]>,
    /// A sphere's or a cylinder's radius (m); only for those.
    pub radius: Option<Real>,
    /// A cylinder's length along its own z (m); only for a cylinder.
    pub length: Option<Real>,
    /// Centre (m), default the tank's middle of the default tank, [0.3, 0.3, 0.3].
    pub center: [Real; 3],
    /// `[roll, pitch, yaw]` (degrees), default [0, 0, 0].
    pub orientation_deg: [Real; 3],
    /// `fixed` (default) or `free`.
    pub motion: Motion3d,
    /// A free object's density (kg/m^3), default the water's; only with `motion: free`.
    pub density: Option<Real>,
    /// Surface cells along each edge of each face of a box, for the per-cell moments (the 3D
    /// thesis table 4.1), default 4.
    pub cells_per_edge: usize,
}

impl Default for Object3dSpec {
    fn default() -> Self {
        Self {
            shape: Shape3dKind::Box,
            size: None,
            radius: None,
            length: None,
            center: [0.3, 0.3, 0.3],
            orientation_deg: [0.0; 3],
            motion: Motion3d::Fixed,
            density: None,
            cells_per_edge: 4,
        }
    }
}

/// A built-in hand: its palm and fingers, to which a scene's `palm` gives the pose.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum BuiltinHand {
    /// The thesis's five-finger hand in a cylindrical preshape (figure 5.7): four fingers side by
    /// side on one side of the palm, the thumb opposite them, all closing towards the palm's
    /// middle plane.
    FiveFinger,
    /// Index, middle finger and thumb (figure 5.8): two fingers on one side, the thumb
    /// opposite between them.
    Pinch,
}

/// The palm: a box from the wrist point along the approach direction, and its pose.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Palm3dSpec {
    /// Wrist point (m), default [0.3, 0.55, 0.3], above the default object.
    pub position: [Real; 3],
    /// `[roll, pitch, yaw]` (degrees) of the palm's frame: its x axis is the approach direction,
    /// its y axis runs across the palm from the thumb's side to the fingers', its z axis along
    /// the row of fingers. Default [0, 0, -90]: approaching downwards (-y in the tank), as the
    /// 2D hand's default.
    pub orientation_deg: [Real; 3],
    /// The palm's extent (m) across (its y) and along the row of fingers (its z), default
    /// [0.06, 0.1]; the finger bases lie on its far face.
    pub size: [Real; 2],
    /// Palm speed along the approach direction (m/s), default 0.
    pub speed: Real,
}

impl Default for Palm3dSpec {
    fn default() -> Self {
        Self {
            position: [0.3, 0.55, 0.3],
            orientation_deg: [0.0, 0.0, -90.0],
            size: [0.06, 0.1],
            speed: 0.0,
        }
    }
}

/// One finger: two links from a base on the palm, both joints turning about the normal of the
/// finger's plane, like one finger of the 2D hand inside its plane.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Finger3dSpec {
    /// A name unique in the hand (`index`, `thumb`, ..), for the results' per-finger loads.
    pub name: String,
    /// The base joint in the palm's frame (m): `[0, y, z]` puts it on the wrist's plane, `y` its
    /// side (positive: the fingers' side, negative: the thumb's), `z` its place along the row.
    pub base: [Real; 3],
    /// The turn of the finger's plane about the palm's x axis (degrees), default 0: the plane
    /// holds the palm's x and y axes, so the finger closes across the palm.
    #[serde(default)]
    pub plane_deg: Real,
    /// Proximal and distal link lengths (m).
    pub links: [Real; 2],
    /// The links' thickness (m), in the finger's plane and across it.
    pub thickness: Real,
    /// `[proximal, distal]` (degrees): the proximal link from the approach direction towards
    /// the finger's own side in its plane (so positive opens the finger outwards), the distal
    /// from the proximal, as one finger of the 2D hand.
    pub joints_deg: [Real; 2],
    /// Joint speeds after the start ramp (rad/s), default [0, 0]; negative closes a finger
    /// towards the palm's middle.
    #[serde(default)]
    pub joint_speeds_rad_s: [Real; 2],
}

/// The hand: a built-in one or explicit fingers, and the palm's pose.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Hand3dSpec {
    /// A built-in hand (`five_finger`, `pinch`); leave out to give `fingers`.
    #[serde(default)]
    pub builtin: Option<BuiltinHand>,
    #[serde(default)]
    pub palm: Palm3dSpec,
    /// The fingers, when no `builtin` is named (1 to 8).
    #[serde(default)]
    pub fingers: Option<Vec<Finger3dSpec>>,
    /// Time over which the joint and palm speeds rise smoothly from rest (s), default 0.05.
    #[serde(default = "default_ramp")]
    pub start_ramp_s: Real,
}

fn default_ramp() -> Real {
    0.05
}
