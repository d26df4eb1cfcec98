//! Good and bad scene files (lumol's good/ and bad/ habit): every good file is accepted, and
//! every bad file is refused with the error its `.err` file states, naming the field at fault.

use std::path::{Path, PathBuf};

/// Parses and checks a scene file of either dimension (3D since 0.4.6; simulated on the grid by the command line since 0.4.7).
fn check(json: &str) -> Result<(), sim::SceneError> {
    if sim::scene::dimension_of(json) == Some(3) {
        sim::scene::Scene3d::check(&sim::scene::parse_spec3d(json)?).map(|_| ())
    } else {
        sim::scene::parse(json).map(|_| ())
    }
}

fn files(dir: &str) -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let mut v: Vec<PathBuf> = std::fs::read_dir(&root)
        .unwrap_or_else(|e| panic!("{}: {e}", root.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    v.sort();
    assert!(!v.is_empty(), "no scene files in {dir}");
    v
}

#[test]
fn good_scenes_are_accepted() {
    for p in files("scenes/good")
        .into_iter()
        .chain(files("../examples/scenes"))
    {
        let json = std::fs::read_to_string(&p).expect("readable");
        if let Err(e) = check(&json) {
            panic!("{} was refused: {e}", p.display());
        }
    }
}

#[test]
fn bad_scenes_are_refused_with_their_stated_error() {
    for p in files("scenes/bad") {
        let json = std::fs::read_to_string(&p).expect("readable");
        let expected = std::fs::read_to_string(p.with_extension("err"))
            .unwrap_or_else(|_| panic!("{} has no .err file", p.display()));
        let expected = expected.trim();
        match check(&json) {
            Ok(()) => panic!("{} was accepted; expected `{expected}`", p.display()),
            Err(e) => assert!(
                e.to_string().contains(expected),
                "{}: error `{e}` does not contain `{expected}`",
                p.display()
            ),
        }
    }
}

/// The embedded default scene is the contract's example: its numbers, written out here from the
/// contract's section 2 rather than read from the file they are compared with, parse to the same
/// scene as the committed file and as `SceneSpec::default()`; and the geometry the contract states
/// holds: the fingertips level with the square's top face (y = 0.5 m) and 3.5 cm beside its
/// side faces (x = 0.4 and 0.6 m).
#[test]
fn embedded_example_is_the_spec_example() {
    let spec_example = r#"{
      "tank": { "width": 1.0, "height": 1.0 },
      "fluid": { "density": 1000.0, "spacing": 0.01, "viscosity": 0.0, "fill_height": null },
      "object": { "shape": "rectangle", "width": 0.2, "height": 0.2, "center": [0.5, 0.4],
                  "angle_deg": 0.0, "cells_per_face": 4, "motion": "fixed", "density": null,
                  "compliance": null },
      "hand": { "palm": { "position": [0.5, 0.70], "approach_deg": -90.0, "width": 0.04,
                          "speed": 0.0 },
                "links": [0.14, 0.12], "thickness": 0.03,
                "joints_deg": [55.0, -55.0, -55.0, 55.0],
                "joint_speeds_rad_s": [-0.4, 0.0, 0.4, 0.0], "compliance": null },
      "duration_s": 2.0
    }"#;
    let expected = sim::scene::parse_spec(spec_example).expect("the example scene parses");
    let embedded = sim::scene::parse_spec(sim::scene::EXAMPLE_SCENE_JSON).expect("parses");
    assert_eq!(embedded, expected);
    assert_eq!(sim::scene::SceneSpec::default(), expected);
    let scene = sim::Scene::check(&expected).expect("valid");
    let mut tips = scene.hand.as_ref().expect("hand").tips_at(0.0);
    tips.sort_by(|a, b| a.x.total_cmp(&b.x));
    println!("fingertips at {tips:?}");
    for (tip, face, outward) in [(tips[0], 0.4, -1.0), (tips[1], 0.6, 1.0)] {
        assert!(
            (tip.y - 0.5).abs() < 1e-3,
            "{tip:?} not level with the top face"
        );
        assert!(
            (outward * (tip.x - face) - 0.035).abs() < 1e-3,
            "{tip:?} not 3.5 cm beside the face at x = {face}"
        );
    }
}
