//! Helpers shared by the physics tests.
#![allow(dead_code)]

use sim::scene::{parse_spec, Scene, SceneSpec};
use sim::{SimResult, Simulation};

/// The example scene at the `fast` preset, modified by `f`.
pub fn example(f: impl FnOnce(&mut SceneSpec)) -> Scene {
    let mut spec = parse_spec(sim::scene::EXAMPLE_SCENE_JSON).expect("example parses");
    spec.preset = Some(sim::scene::Preset::Fast);
    // The SPH tests' scene: it names the method, as the example itself names none and runs
    // `auto` (the grid) since 0.4.0. Grid tests set `Method::Grid` in `f`.
    spec.numerics.method = sim::scene::Method::Sph;
    f(&mut spec);
    Scene::check(&spec).expect("scene is valid")
}

pub fn run(scene: Scene) -> SimResult {
    Simulation::new(scene)
        .expect("builds")
        .run(|_| {})
        .expect("runs")
}

/// A deterministic pseudo-random number in [-1, 1) from an integer (no rand dependency).
pub fn hash_unit(k: u64) -> f64 {
    let mut x = k.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0xD1B5_4A32_D192_ED03;
    x ^= x >> 31;
    x = x.wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x ^= x >> 27;
    (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// A circle of radius 0.1 m where the example's square is.
pub fn circle_object() -> sim::scene::spec::ObjectSpec {
    sim::scene::spec::ObjectSpec {
        shape: sim::scene::spec::ShapeKind::Circle,
        radius: Some(0.1),
        width: None,
        height: None,
        cells_per_face: None,
        ..Default::default()
    }
}
