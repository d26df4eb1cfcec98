//! Good and bad scene files (lumol's good/ and bad/ habit): every good file is accepted, and
//! every bad file is refused with the error its `.err` file states, naming the field at fault.

use std::path::{Path, PathBuf};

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
        if let Err(e) = sim::scene::parse(&json) {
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
        match sim::scene::parse(&json) {
            Ok(_) => panic!("{} was accepted; expected `{expected}`", p.display()),
            Err(e) => assert!(
                e.to_string().contains(expected),
                "{}: error `{e}` does not contain `{expected}`",
                p.display()
            ),
        }
    }
}

/// The embedded default scene is the SPEC's example, byte for byte the committed file.
#[test]
fn embedded_example_is_the_committed_file() {
    let committed = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/scenes/pinch_centered.json"),
    )
    .expect("readable");
    assert_eq!(committed, sim::scene::EXAMPLE_SCENE_JSON);
    let spec = sim::scene::parse_spec(&committed).expect("parses");
    assert_eq!(spec, sim::scene::SceneSpec::default());
}
