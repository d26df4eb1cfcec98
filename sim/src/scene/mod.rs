//! Scenes: the JSON format users write ([`spec`]) and the checked scene the simulator runs
//! ([`Scene`]). Parsing and validation stop at the first problem and name its field.

mod checked;
mod checked3d;
pub mod measured3d;
pub mod spec;
pub mod spec3d;

pub use checked::{
    Compliance, Object, Scene, Tank, Water, MAX_CELLS, MAX_PARTICLES, MAX_STIFFNESS,
};
pub use checked3d::{Object3d, Scene3d, Scene3dSummary, MAX_FINGERS};
pub use spec::Motion;
pub use spec::{
    grid_measured_cells, grid_measured_error, Method, Preset, SceneSpec, DEFAULT_CONTACT_GAP_M,
    GRID_MEASURED_CFL, GRID_STUDY, SPH_FREE_SURFACE_STUDY,
};
pub use spec3d::Scene3dSpec;

use crate::error::SceneError;

/// The example scene (contract section 2), embedded so that the main job runs with no file at all.
pub const EXAMPLE_SCENE_JSON: &str = include_str!("../../../examples/scenes/pinch_centered.json");

/// Parses scene JSON; an unknown field, a wrong type or malformed JSON is an error naming the
/// JSON path at fault.
pub fn parse_spec(json: &str) -> Result<SceneSpec, SceneError> {
    parse_json(json)
}

/// Deserialises `json`, an error naming the JSON path of the field at fault.
fn parse_json<T: serde::de::DeserializeOwned>(json: &str) -> Result<T, SceneError> {
    let de = &mut serde_json::Deserializer::from_str(json);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let field = if path == "." {
            "scene".to_string()
        } else {
            path
        };
        SceneError::new(field, e.into_inner().to_string())
    })
}

/// The `dimension` a scene's JSON names (2 when it names none); `None` for JSON that is not an
/// object or names a dimension that is not a whole number (the parser says why).
pub fn dimension_of(json: &str) -> Option<u64> {
    let v: serde_json::Value = serde_json::from_str(json).ok()?;
    match v.as_object()?.get("dimension") {
        None => Some(2),
        Some(d) => d.as_u64(),
    }
}

/// Parses a 3D scene file (`"dimension": 3`); errors name the field as [`parse_spec`]'s do.
pub fn parse_spec3d(json: &str) -> Result<Scene3dSpec, SceneError> {
    parse_json(json)
}

/// Parses and checks scene JSON, ready to run.
pub fn parse(json: &str) -> Result<Scene, SceneError> {
    Scene::check(&parse_spec(json)?)
}
