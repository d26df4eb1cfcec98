//! The server and the controller reach the simulator only through what `sim` exports without
//! its `internals` feature. That feature makes `geometry`, `grid`, `sph` and `summary` public for
//! these physics tests; `cargo test --workspace` turns it on for every crate of the build, so a
//! server that used `sim::grid::..` compiled in the suite but not on its own (found in 0.4.15:
//! `cargo build -p preshape-server` failed on `sim::grid::Immersion`). This test reads the two
//! crates' sources, which the feature cannot hide.

use std::path::{Path, PathBuf};

/// The modules of `sim` that are public only with `internals` (sim/src/lib.rs).
const INTERNAL: [&str; 4] = ["geometry", "grid", "sph", "summary"];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("reads the folder") {
        let path = entry.expect("an entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The paths that follow `sim::` in `source`, with a `use sim::{..}` group split into its
/// members; line comments dropped.
fn sim_paths(source: &str) -> Vec<String> {
    let code: String = source
        .lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n");
    let mut paths = Vec::new();
    let mut rest = code.as_str();
    while let Some(at) = rest.find("sim::") {
        let before = rest[..at].chars().last();
        rest = &rest[at + 5..];
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue; // e.g. `preshape_sim::` or `mysim::`
        }
        if let Some(group) = rest.strip_prefix('{') {
            let (mut depth, mut end) = (1, group.len());
            for (i, c) in group.char_indices() {
                depth += match c {
                    '{' => 1,
                    '}' => -1,
                    _ => 0,
                };
                if depth == 0 {
                    end = i;
                    break;
                }
            }
            paths.extend(
                group[..end]
                    .split([',', '{'])
                    .map(|p| p.trim().to_string())
                    .filter(|p| !p.is_empty()),
            );
        } else {
            let end = rest
                .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
                .unwrap_or(rest.len());
            paths.push(rest[..end].to_string());
        }
    }
    paths
}

fn reaches_internals(path: &str) -> bool {
    let first = path.split("::").next().unwrap_or("");
    INTERNAL.contains(&first)
}

#[test]
fn the_scan_finds_internal_paths_in_every_form() {
    let source = "use sim::grid::Immersion;\nuse sim::{Scene, sph::Simulation};\n\
                  let x = sim::geometry::Vec2::ZERO; // sim::summary::x in a comment\n\
                  use preshape_sim::grid::Y;\nlet y = sim::IMMERSION_3D;";
    let found: Vec<String> = sim_paths(source)
        .into_iter()
        .filter(|p| reaches_internals(p))
        .collect();
    assert_eq!(
        found,
        ["grid::Immersion", "sph::Simulation", "geometry::Vec2::ZERO"]
    );
}

#[test]
fn the_server_and_the_controller_use_only_the_simulators_public_interface() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files = Vec::new();
    for crate_dir in ["server", "controller"] {
        for part in ["src", "tests", "benches", "examples"] {
            let dir = root.join(crate_dir).join(part);
            if dir.is_dir() {
                rust_files(&dir, &mut files);
            }
        }
    }
    assert!(files.len() > 20, "found only {} files", files.len());
    let mut offences = Vec::new();
    for file in &files {
        let source = std::fs::read_to_string(file).expect("reads the file");
        for path in sim_paths(&source) {
            if reaches_internals(&path) {
                offences.push(format!("{}: sim::{path}", file.display()));
            }
        }
    }
    assert!(
        offences.is_empty(),
        "these compile only with sim's `internals` feature (re-export them at sim's root):\n{}",
        offences.join("\n")
    );
}
