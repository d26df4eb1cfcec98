//! Scenes: the JSON format users write ([`spec`]) and the checked scene the simulator runs
//! ([`Scene`]). Parsing and validation stop at the first problem and name its field.

mod checked;
pub mod spec;

pub use checked::{
    Compliance, Object, Scene, Tank, Water, MAX_CELLS, MAX_PARTICLES, MAX_STIFFNESS,
};
pub use spec::Motion;
pub use spec::{
    grid_measured_cells, grid_measured_error, Method, Preset, SceneSpec, DEFAULT_CONTACT_GAP_M,
    GRID_MEASURED_CFL, GRID_STUDY, SPH_FREE_SURFACE_STUDY,
};

use crate::error::SceneError;

/// The example scene (contract section 2), embedded so that the main job runs with no file at all.
pub const EXAMPLE_SCENE_JSON: &str = include_str!("../../../examples/scenes/pinch_centered.json");

/// Parses scene JSON; an unknown field, a wrong type or malformed JSON is an error naming the
/// JSON path at fault.
pub fn parse_spec(json: &str) -> Result<SceneSpec, SceneError> {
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

/// Parses and checks scene JSON, ready to run.
pub fn parse(json: &str) -> Result<Scene, SceneError> {
    Scene::check(&parse_spec(json)?)
}
