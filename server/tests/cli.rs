//! The `preshape` binary end to end: `simulate` prints a result and writes its outputs; bad
//! input exits non-zero naming the field or flag.

use std::process::Command;

fn preshape() -> Command {
    Command::new(env!("CARGO_BIN_EXE_preshape"))
}

/// The pictures `simulate --out DIR` writes are there and are PNGs.
fn assert_pictures(dir: &std::path::Path) {
    for png in [
        "particles.png",
        "pressure.png",
        "moment.png",
        "cell_moments.png",
    ] {
        let bytes = std::fs::read(dir.join(png)).expect(png);
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{png} is not a PNG");
    }
}

/// SPH through the command line (the example names no method and runs the grid since 0.4.0;
/// the grid's frames are the next test's).
#[test]
fn simulate_writes_result_pictures_and_frames() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = preshape()
        .args([
            "simulate", "--method", "sph", "--preset", "fast", "--frames", "3", "--out",
        ])
        .arg(dir.path())
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    let saved: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("result.json")).expect("result.json"),
    )
    .expect("JSON");
    assert_eq!(printed, saved);
    for key in [
        "end_reason",
        "moment_z",
        "angular_impulse_z",
        "force",
        "cell_moments",
        "tendency",
        "series",
        "diagnostics",
        "particles",
        "effects",
    ] {
        assert!(printed.get(key).is_some(), "missing {key}");
    }
    assert_pictures(dir.path());
    let frames = dir.path().join("frames");
    let pvd = std::fs::read_to_string(frames.join("frames.pvd")).expect("pvd");
    assert_eq!(pvd.matches("<DataSet").count(), 3);
    let p = &printed["particles"];
    let n: u64 = ["fluid", "wall", "object", "fingers"]
        .iter()
        .map(|k| p[k].as_u64().expect("count"))
        .sum();
    let vtk = std::fs::read_to_string(frames.join("frame_0002.vtk")).expect("last frame");
    assert!(vtk.contains(&format!("POINTS {n} double")));
    assert!(vtk.contains(&format!("POINT_DATA {n}")));
}

/// The grid method through the same command: the same files, and frames ParaView opens as a
/// grid (structured points with one value per cell).
#[test]
fn simulate_with_the_grid_method_writes_grid_frames() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = preshape()
        .args([
            "simulate", "--method", "grid", "--preset", "fast", "--frames", "2", "--out",
        ])
        .arg(dir.path())
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(printed["resolution"]["method"], "grid");
    assert_pictures(dir.path());
    let vtk = std::fs::read_to_string(dir.path().join("frames").join("frame_0001.vtk"))
        .expect("last frame");
    assert!(vtk.contains("DATASET STRUCTURED_POINTS"));
    assert!(vtk.contains("DIMENSIONS 101 101 1"));
    assert!(vtk.contains("CELL_DATA 10000"));
    let bad = preshape()
        .args(["simulate", "--method", "lbm"])
        .output()
        .expect("runs");
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--method"));
}

/// A run that finishes unstable still prints and writes its result, but says so: a warning
/// line on stderr and exit status 3. The scene is the near-contact hard case (a fingertip 1.5
/// spacings from the square, SPH at 1 cm), whose squeezed water ends 3.4% off rest density.
#[test]
fn an_unstable_result_exits_3_with_a_warning() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut spec: serde_json::Value =
        serde_json::from_str(sim::scene::EXAMPLE_SCENE_JSON).expect("example");
    spec["numerics"] = serde_json::json!({ "contact_gap_m": 0.005, "method": "sph" });
    spec["object"]["center"] = serde_json::json!([0.52, 0.4]);
    let path = dir.path().join("near_contact.json");
    std::fs::write(&path, spec.to_string()).expect("write");
    let out = preshape()
        .args(["simulate", "--scene"])
        .arg(&path)
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(
        stderr.contains("warning: the run ended unstable"),
        "{stderr}"
    );
    let printed: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(printed["diagnostics"]["stable"], false);
    assert_eq!(printed["end_reason"], "contact");
}

/// A run that goes unstable part way (a sound speed far too low for fast fingers) prints and
/// writes the result of its steps before, `end_reason: unstable` with where and when, and exits
/// 3 saying so: until 0.3.4 it exited 1 with the error alone.
#[test]
fn a_run_that_goes_unstable_prints_what_it_computed_and_exits_3() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut spec: serde_json::Value =
        serde_json::from_str(sim::scene::EXAMPLE_SCENE_JSON).expect("example");
    spec["numerics"] = serde_json::json!({ "sound_speed": 0.05, "method": "sph" });
    spec["hand"]["joint_speeds_rad_s"] = serde_json::json!([-2.0, 0.0, 2.0, 0.0]);
    let path = dir.path().join("too_soft.json");
    std::fs::write(&path, spec.to_string()).expect("write");
    let out = preshape()
        .args(["simulate", "--scene"])
        .arg(&path)
        .arg("--out")
        .arg(dir.path().join("out"))
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(
        stderr.contains("the run became unstable at step"),
        "{stderr}"
    );
    let printed: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(printed["end_reason"], "unstable");
    assert_eq!(printed["diagnostics"]["stable"], false);
    assert!(printed["diagnostics"]["instability"]["what"]
        .as_str()
        .is_some_and(|w| w.contains("density")));
    let written = std::fs::read_to_string(dir.path().join("out/result.json")).expect("written");
    assert_eq!(
        serde_json::from_str::<serde_json::Value>(&written).expect("JSON"),
        printed
    );
}

#[test]
fn bad_scene_fails_naming_the_field() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = dir.path().join("bad.json");
    std::fs::write(&scene, r#"{"hand": {"thickness": -1}}"#).expect("write");
    let out = preshape()
        .args(["simulate", "--scene"])
        .arg(&scene)
        .output()
        .expect("runs");
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("hand.thickness"), "{err}");
    assert!(out.stdout.is_empty());
}

/// `preshape scene` (since 0.4.6) checks a scene without running it: a 3D scene's summary and
/// its bodies as VTK surfaces, the 2D example's summary, and a bad 3D scene's field; and
/// `simulate` runs a 3D scene (since 0.4.7).
#[test]
fn scene_checks_2d_and_3d_scenes_without_running_them() {
    let dir = tempfile::tempdir().expect("tempdir");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let pinch = root.join("examples/scenes/cube_pinch_3d.json");
    let out = preshape()
        .args(["scene", "--frames", "2", "--scene"])
        .arg(&pinch)
        .arg("--out")
        .arg(dir.path())
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(v["dimension"], 3);
    assert_eq!(v["simulated"], false);
    assert_eq!(
        v["hand"]["fingers"],
        serde_json::json!(["index", "middle", "thumb"])
    );
    let contact = v["predicted_contact_s"].as_f64().expect("contact");
    assert!(contact > 0.0 && contact < 1.0, "{v}");
    assert!(v["gap_start_m"].as_f64().expect("gap") > 0.02, "{v}");
    for k in 0..2 {
        let vtk = std::fs::read_to_string(dir.path().join(format!("bodies_{k:04}.vtk")))
            .expect("frame written");
        assert!(vtk.starts_with("# vtk DataFile Version 3.0"));
        assert!(vtk.contains("POLYGONS 48 240"), "six faces of eight boxes");
    }
    let out = preshape().arg("scene").output().expect("runs");
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(
        (v["dimension"].as_u64(), v["method"].as_str()),
        (Some(2), Some("grid"))
    );
    let bad = root.join("tests/scenes/bad/thin_finger_3d.json");
    let out = preshape()
        .args(["scene", "--scene"])
        .arg(&bad)
        .output()
        .expect("runs");
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("hand.fingers[0].thickness"));
    // `simulate` runs a 3D scene on the grid (since 0.4.7), says what it is first, and refuses
    // what it cannot do in 3D naming the flag.
    let two = root.join("tests/scenes/good/two_finger_3d.json");
    let out = preshape()
        .args(["simulate", "--scene"])
        .arg(&two)
        .arg("--out")
        .arg(dir.path())
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("2 fingers (index, thumb)"), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(
        (v["dimension"].as_u64(), v["method"].as_str()),
        (Some(3), Some("grid"))
    );
    assert_eq!(v["end_reason"], "contact");
    assert_eq!(v["cells"], serde_json::json!([41, 60, 41]));
    assert!(
        v["mean_force"][1].as_f64().expect("force") < 0.0,
        "pushed along the approach: {v}"
    );
    // The face cells' loads (since 0.4.9): a box's 6 x 4 x 4 cells, summing to the surface
    // integral's mean moment, which cross-checks the forcing's.
    let cells = v["cell_moments"].as_array().expect("cell moments");
    assert_eq!(cells.len(), 96, "{v}");
    assert_eq!(v["cell_forces"].as_array().map(Vec::len), Some(96));
    let num = |x: &serde_json::Value| x.as_f64().expect("number");
    let surface = &v["surface_mean_moment"];
    let scale = (0..3).map(|k| num(&surface[k]).abs()).fold(0.0, f64::max);
    for k in 0..3 {
        let summed: f64 = cells.iter().map(|c| num(&c[k])).sum();
        assert!(
            (summed - num(&surface[k])).abs() <= 1e-9 * scale,
            "{k}: {summed} vs {surface}"
        );
    }
    let history = v["history"].as_array().expect("history");
    assert!(history.iter().all(|s| s["surface_moment"].is_array()));
    // At 1 cm and CFL 0.5 the 3D study measured the error (since 0.4.8), on two scenes (0.4.9).
    let e = &v["preset_error"];
    assert_eq!(e["source"], sim::scene::measured3d::GRID_3D_STUDY, "{v}");
    let measured =
        sim::scene::measured3d::grid_3d_measured_error(0.01, 0.5).expect("1 cm measured");
    assert_eq!(
        e["mean_moment_rel_error"].as_f64(),
        Some(measured.mean_moment_rel_error)
    );
    assert!(
        v["error_note"]
            .as_str()
            .expect("note")
            .contains("two scenes"),
        "{v}"
    );
    let written: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("result.json")).expect("result written"),
    )
    .expect("JSON");
    assert_eq!(written, v);
    flow_file_holds_the_run(&dir.path().join("flow_end.vtk"), [41, 60, 41]);
    // The pictures (since 0.4.9): the speed on two slices, the face cells' moments.
    for png in ["speed_slices.png", "cell_moments.png"] {
        let bytes = std::fs::read(dir.path().join(png)).expect(png);
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{png} is not a PNG");
    }
    let bodies =
        std::fs::read_to_string(dir.path().join("bodies_end.vtk")).expect("bodies written");
    assert!(bodies.starts_with("# vtk DataFile Version 3.0"));
    // A 3D preset sets the cell (since 0.4.8): the scene at 9 mm runs at `fast`'s 1 cm, and a
    // cell the study did not run has no error bar and says why.
    let json = std::fs::read_to_string(&two).expect("scene");
    let mut scene: serde_json::Value = serde_json::from_str(&json).expect("JSON");
    scene["fluid"]["spacing"] = serde_json::json!(0.009);
    let file = dir.path().join("nine_mm.json");
    std::fs::write(&file, scene.to_string()).expect("written");
    let run = |extra: &[&str]| -> serde_json::Value {
        let out = preshape()
            .arg("simulate")
            .args(extra)
            .arg("--scene")
            .arg(&file)
            .output()
            .expect("runs");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).expect("JSON")
    };
    let fast = run(&["--preset", "fast"]);
    assert_eq!(
        (fast["spacing"].as_f64(), fast["cfl"].as_f64()),
        (Some(0.01), Some(0.5))
    );
    assert_eq!(fast["preset_error"], v["preset_error"]);
    let own = run(&[]);
    // The tank's whole number of cells: 46 cells of 8.9 mm across 0.41 m.
    let own_cell = own["spacing"].as_f64().expect("cell");
    assert!((own_cell - 0.009).abs() < 0.02 * 0.009, "{own_cell}");
    assert!(own["preset_error"].is_null(), "{own}");
    assert!(own["error_note"]
        .as_str()
        .expect("note")
        .contains("not measured at this resolution"));
}

#[test]
fn bad_flag_fails_naming_the_flag() {
    let out = preshape()
        .args(["simulate", "--preset", "ultra"])
        .output()
        .expect("runs");
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--preset"));
    let out = preshape()
        .args(["simulate", "--frames", "2"])
        .output()
        .expect("runs");
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--frames"));
}

/// `preshape generate --map MAP --samples 2 --seed 1 --preset fast [extra...] --out OUT`.
fn generate(map: &str, out: &std::path::Path, extra: &[&str]) -> std::process::Output {
    preshape()
        .args([
            "generate",
            "--map",
            map,
            "--samples",
            "2",
            "--seed",
            "1",
            "--preset",
            "fast",
        ])
        .args(extra)
        .arg("--out")
        .arg(out)
        .output()
        .expect("runs")
}

#[test]
fn generate_flags_are_checked_and_a_small_dataset_round_trips() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = generate("preshape", &dir.path().join("x"), &["--shard", "2/2"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--shard"));
    let out = generate("grasp", &dir.path().join("y"), &[]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--map"));
    let data = dir.path().join("d");
    let out = generate("approach", &data, &[]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let info = preshape()
        .args(["dataset", "info"])
        .arg(&data)
        .output()
        .expect("runs");
    assert!(info.status.success());
    let v: serde_json::Value = serde_json::from_slice(&info.stdout).expect("JSON");
    assert_eq!(v["samples"], 2);
    assert!(data.join("info.png").exists());
    let csv = preshape()
        .args(["dataset", "export"])
        .arg(&data)
        .arg("--csv")
        .output()
        .expect("runs");
    assert_eq!(String::from_utf8_lossy(&csv.stdout).lines().count(), 3);
}

/// `preshape train` then `preshape evaluate` on the committed dataset: a checkpoint with its
/// curve, an evaluation with its picture, and flag errors naming the flag.
#[test]
fn train_and_evaluate_end_to_end() {
    let dir = tempfile::tempdir().expect("tempdir");
    let data =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../datasets/preshape-fast-2000");
    let model = dir.path().join("m");
    let out = preshape()
        .args(["train", "--max-epochs", "3", "--hidden", "8,8", "--data"])
        .arg(&data)
        .arg("--out")
        .arg(&model)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for f in ["model.bpk", "meta.json", "curve.csv", "curve.png"] {
        assert!(model.join(f).exists(), "{f}");
    }
    let eval = dir.path().join("e");
    let out = preshape()
        .args(["evaluate", "--limit", "1", "--model"])
        .arg(&model)
        .arg("--data")
        .arg(&data)
        .arg("--out")
        .arg(&eval)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(summary["queries"], 1);
    for k in [
        "median_rel_error",
        "p95_rel_error",
        "within_5pct",
        "within_10pct",
        "direction_agreement",
        "query_time_us",
    ] {
        assert!(summary.get(k).is_some(), "{k}");
    }
    assert!(eval.join("evaluation.json").exists() && eval.join("desired_vs_actual.png").exists());
    let out = preshape()
        .args(["train", "--activation", "sigmoid", "--data"])
        .arg(&data)
        .arg("--out")
        .arg(dir.path().join("n"))
        .output()
        .expect("runs");
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--activation"));
    let out = preshape()
        .args(["evaluate", "--model"])
        .arg(dir.path().join("missing"))
        .arg("--data")
        .arg(&data)
        .output()
        .expect("runs");
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("meta.json"));
}

/// A study asked for a cell too coarse for the scene's fingers is refused naming the field, and
/// says the reason once (the refusal used to be printed twice, once as the error and once as
/// its source).
#[test]
fn a_refused_study_says_why_once() {
    let out = preshape()
        .args(["study", "convergence", "--scenes"])
        .arg(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../examples/scenes/unequal_finger_speeds.json"),
        )
        .args(["--spacings", "0.02,0.014,0.01", "--offsets", "none"])
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{stderr}");
    assert_eq!(stderr.matches("hand.thickness").count(), 1, "{stderr}");
    assert!(stderr.contains("refine fluid.spacing"), "{stderr}");
}

/// The two-finger pinch of `tests/scenes/good` with the thumb at half speed (it turns the cube
/// about -z), written to `dir/asymmetric_3d.json`.
fn asymmetric_two_finger_scene(dir: &std::path::Path) -> std::path::PathBuf {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let json =
        std::fs::read_to_string(root.join("tests/scenes/good/two_finger_3d.json")).expect("scene");
    let mut scene: serde_json::Value = serde_json::from_str(&json).expect("JSON");
    scene["hand"]["fingers"][1]["joint_speeds_rad_s"][0] = serde_json::json!(0.2);
    let file = dir.join("asymmetric_3d.json");
    std::fs::write(&file, scene.to_string()).expect("written");
    file
}

/// `preshape study convergence` takes a 3D scene (since 0.4.8): the two-way study of its mean
/// moment's largest component, in mN m, every run's error finite; with `--runs` each run is
/// kept as it ends, and the same study started again reads them all and gives the same report.
#[test]
fn the_two_way_study_runs_a_3d_scene_and_resumes_from_its_kept_runs() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = asymmetric_two_finger_scene(dir.path());
    let (runs, out_a, out_b) = (
        dir.path().join("runs"),
        dir.path().join("a"),
        dir.path().join("b"),
    );
    let study = |out: &std::path::Path| {
        let out = preshape()
            .args(["study", "convergence", "--spacings", "0.01,0.0095,0.009"])
            .args(["--cfls", "0.5,0.4,0.3", "--offsets", "none", "--scenes"])
            .arg(&file)
            .arg("--runs")
            .arg(&runs)
            .arg("--out")
            .arg(out)
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&out.stderr).into_owned();
        assert!(out.status.success(), "{err}");
        err
    };
    let first = study(&out_a);
    assert_eq!(
        first.matches("read from").count(),
        1,
        "only the axis's run read back: {first}"
    );
    assert_eq!(
        std::fs::read_dir(&runs).expect("kept").count(),
        9,
        "one file per run"
    );
    let again = study(&out_b);
    assert_eq!(
        again.matches("read from").count(),
        10,
        "every run read back: {again}"
    );
    let report =
        |d: &std::path::Path| std::fs::read_to_string(d.join("convergence.json")).expect("report");
    assert_eq!(report(&out_a), report(&out_b));
    let v: serde_json::Value = serde_json::from_str(&report(&out_a)).expect("JSON");
    let r = &v[0];
    assert_eq!(r["scene"], "asymmetric_3d (M_z)");
    assert_eq!(r["unit"], "mN m");
    let rows = r["rows"].as_array().expect("rows");
    assert_eq!(rows.len(), 9);
    for row in rows {
        let e = row["rel_error"].as_f64().expect("error");
        assert!(e.is_finite() && e < 1.0, "{row}");
        assert!(
            row["mean_moment"].as_f64().expect("moment") < 0.0,
            "turns about -z: {row}"
        );
    }
}

/// A 3D run's `flow_end.vtk` (since 0.4.8): ParaView image data of `cells`, each with a
/// velocity, a pressure and the distance to the nearest solid, all finite; the cube's centre
/// cell is inside a solid and the tank's corner cell is not, and the water moves.
fn flow_file_holds_the_run(path: &std::path::Path, cells: [usize; 3]) {
    let bytes = std::fs::read(path).expect("flow written");
    let n = cells.iter().product::<usize>();
    let find = |key: &str| -> usize {
        bytes
            .windows(key.len())
            .position(|w| w == key.as_bytes())
            .unwrap_or_else(|| panic!("{key:?} not in the file"))
    };
    find(&format!(
        "DIMENSIONS {} {} {}\n",
        cells[0] + 1,
        cells[1] + 1,
        cells[2] + 1
    ));
    find(&format!("CELL_DATA {n}\n"));
    // Each block: its header, then 4-byte big-endian floats.
    let block = |header: &str, width: usize| -> Vec<f32> {
        let start = find(header) + header.len();
        bytes[start..start + 4 * width * n]
            .chunks_exact(4)
            .map(|c| f32::from_be_bytes([c[0], c[1], c[2], c[3]]))
            .collect()
    };
    let velocity = block("VECTORS velocity float\n", 3);
    let scalar = |name: &str| {
        block(
            &format!("SCALARS {name} float 1\nLOOKUP_TABLE default\n"),
            1,
        )
    };
    let (pressure, distance) = (scalar("pressure"), scalar("solid_distance"));
    assert!(velocity
        .iter()
        .chain(&pressure)
        .chain(&distance)
        .all(|v| v.is_finite()));
    let fastest = velocity.iter().fold(0.0_f32, |m, v| m.max(v.abs()));
    assert!(
        fastest > 1e-3 && fastest < 1.0,
        "fastest water {fastest} m/s"
    );
    // The cube (0.2 m across, centred at 0.25 m up) holds cell (20, 25, 20).
    let centre = (20 * cells[1] + 25) * cells[0] + 20;
    assert!(
        distance[centre] < 0.0,
        "the cube's centre is inside: {}",
        distance[centre]
    );
    assert!(distance[0] > 0.0, "the corner is water");
}

/// `preshape study tank` (since 0.4.9): a 3D scene in three tanks, the object and the hand
/// moved with the tank's centre; every tank's moment finite and of the scene's sign, the
/// unbounded estimate finite, the report written; a 2D scene is refused naming `--scenes`.
#[test]
fn the_tank_study_runs_a_3d_scene_in_growing_tanks() {
    let dir = tempfile::tempdir().expect("tempdir");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let file = asymmetric_two_finger_scene(dir.path());
    let out = preshape()
        .args([
            "study",
            "tank",
            "--spacing",
            "0.01",
            "--margins",
            "0,0.04,0.08",
        ])
        .arg("--scenes")
        .arg(&file)
        .arg("--out")
        .arg(dir.path())
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("tank.json")).expect("report"),
    )
    .expect("JSON");
    let r = &v[0];
    assert_eq!(r["scene"], "asymmetric_3d (M_z)");
    let runs = r["runs"].as_array().expect("runs");
    assert_eq!(runs.len(), 3);
    let tanks: Vec<f64> = runs
        .iter()
        .map(|t| t["tank"][0].as_f64().expect("tank"))
        .collect();
    assert!(
        (tanks[0] - 0.41).abs() < 1e-9 && (tanks[2] - 0.57).abs() < 1e-9,
        "{tanks:?}"
    );
    for t in runs {
        let m = t["moment"].as_f64().expect("moment");
        assert!(m.is_finite() && m < 0.0, "turns about -z: {t}");
    }
    assert!(r["unbounded"]["value"]
        .as_f64()
        .expect("estimate")
        .is_finite());
    assert!(std::fs::read_to_string(dir.path().join("tank.md"))
        .expect("markdown")
        .contains("Unbounded tank"));
    let flat = preshape()
        .args(["study", "tank", "--scenes"])
        .arg(root.join("examples/scenes/unequal_finger_speeds.json"))
        .output()
        .expect("runs");
    assert!(!flat.status.success());
    assert!(String::from_utf8_lossy(&flat.stderr).contains("--scenes"));
}
