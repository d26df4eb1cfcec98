//! Dataset generation (issue 5): same seed same file, other seed other samples, kill and
//! resume equals an uninterrupted run, shards merge into the unsharded file byte for byte, a
//! corrupted or truncated file is detected, bad arguments name their flag.

use controller::dataset::{self, Design, GenerateOptions, MapKind, Ranges, Shard};
use sim::scene::spec::Method;
use sim::scene::Preset;
use std::path::Path;

/// A small, quick design: short runs at the fast preset.
fn design(map: MapKind, seed: u64, samples: usize) -> Design {
    Design {
        map,
        samples,
        seed,
        method: Method::Sph,
        preset: Preset::Fast,
        ranges: Ranges {
            duration_s: 0.12,
            min_contact_time_s: 0.0,
            ..Ranges::default()
        },
        ranges_3d: None,
    }
}

fn opts(d: Design, out: &Path, shard: Option<Shard>, stop_after: Option<usize>) -> GenerateOptions {
    GenerateOptions {
        design: d,
        shard,
        out: out.to_path_buf(),
        stop_after,
        cancel: None,
        command: "test".into(),
    }
}

fn samples_bytes(dir: &Path) -> Vec<u8> {
    std::fs::read(dir.join("samples.jsonl")).expect("samples file")
}

fn gen(d: Design, out: &Path, shard: Option<Shard>) -> dataset::Manifest {
    dataset::generate(&opts(d, out, shard, None), &|_, _| {}).expect("generates")
}

#[test]
fn same_seed_same_file_other_seed_other_samples() {
    let t = tempfile::tempdir().expect("tmp");
    let (a, b, c) = (t.path().join("a"), t.path().join("b"), t.path().join("c"));
    let ma = gen(design(MapKind::Preshape, 5, 6), &a, None);
    gen(design(MapKind::Preshape, 5, 6), &b, None);
    gen(design(MapKind::Preshape, 6, 6), &c, None);
    assert!(
        samples_bytes(&a) == samples_bytes(&b),
        "same seed, different files"
    );
    assert!(
        samples_bytes(&a) != samples_bytes(&c),
        "other seed, same file"
    );
    assert!(ma.complete);
    assert_eq!(ma.sample_count, 6);
    assert_eq!(ma.samples_sha256, dataset::sha256_hex(&samples_bytes(&a)));
    let (_, samples) = dataset::read_dataset(&a).expect("reads back");
    assert_eq!(samples.len(), 6);
    assert!(samples.iter().any(|s| s.result.is_some()), "no sample ran");
    assert!(
        samples.iter().all(|s| s.usable || s.reason.is_some()),
        "unusable without a reason"
    );
    assert!(samples
        .iter()
        .filter(|s| s.usable)
        .all(|s| s.result.is_some() && s.scene.is_some()));
}

#[test]
fn kill_and_resume_equals_an_uninterrupted_run() {
    let t = tempfile::tempdir().expect("tmp");
    let (whole, resumed) = (t.path().join("whole"), t.path().join("resumed"));
    gen(design(MapKind::Approach, 9, 8), &whole, None);
    let d = design(MapKind::Approach, 9, 8);
    let m = dataset::generate(&opts(d.clone(), &resumed, None, Some(4)), &|_, _| {}).expect("part");
    assert!(!m.complete);
    assert!(
        dataset::read_dataset(&resumed).is_err(),
        "an incomplete dataset must not load"
    );
    // A crash in the middle of writing leaves a partial line.
    let mut f = std::fs::OpenOptions::new()
        .append(true)
        .open(resumed.join("samples.jsonl"))
        .expect("open");
    std::io::Write::write_all(&mut f, b"{\"index\": 4, \"feat").expect("write");
    drop(f);
    let first_wall = m.timing.wall_time_s;
    let m = dataset::generate(&opts(d.clone(), &resumed, None, None), &|_, _| {}).expect("resumes");
    assert!(m.complete);
    assert!(
        samples_bytes(&whole) == samples_bytes(&resumed),
        "resumed file differs"
    );
    // The timing is both runs': every sample simulated once, the first run's time kept.
    assert_eq!(m.timing.simulated, 8);
    assert!(m.timing.wall_time_s > first_wall, "{:?}", m.timing);
    // Rerunning a complete dataset simulates nothing and keeps its timing.
    let again = dataset::generate(&opts(d, &resumed, None, None), &|_, _| {}).expect("reruns");
    assert_eq!(again.timing.simulated, 8);
    assert!(
        again.timing.wall_time_s >= m.timing.wall_time_s,
        "{:?}",
        again.timing
    );
}

#[test]
fn shards_merge_into_the_unsharded_file() {
    let t = tempfile::tempdir().expect("tmp");
    let whole = t.path().join("whole");
    gen(design(MapKind::Preshape, 3, 7), &whole, None);
    let shards: Vec<_> = (0..3)
        .map(|i| {
            let dir = t.path().join(format!("shard{i}"));
            gen(
                design(MapKind::Preshape, 3, 7),
                &dir,
                Some(Shard { index: i, count: 3 }),
            );
            dir
        })
        .collect();
    let merged = t.path().join("merged");
    let refs: Vec<&Path> = shards.iter().map(|p| p.as_path()).collect();
    let m = dataset::merge(&refs, &merged).expect("merges");
    assert_eq!(m.sample_count, 7);
    // The merged timing is the shards' together, not the first shard's.
    let parts: Vec<dataset::Manifest> = shards
        .iter()
        .map(|d| dataset::read_dataset(d).expect("shard").0)
        .collect();
    let wall: f64 = parts.iter().map(|p| p.timing.wall_time_s).sum();
    assert_eq!(m.timing.simulated, 7);
    assert!(
        (m.timing.wall_time_s - wall).abs() <= 1e-12 * wall,
        "{:?}",
        m.timing
    );
    assert!(
        samples_bytes(&whole) == samples_bytes(&merged),
        "merged shards differ from the unsharded file"
    );
    // A missing shard is refused.
    let e = dataset::merge(&refs[..2], &t.path().join("bad")).expect_err("incomplete");
    assert!(e.to_string().contains("missing"), "{e}");
}

#[test]
fn corrupted_or_truncated_files_are_detected() {
    let t = tempfile::tempdir().expect("tmp");
    let dir = t.path().join("d");
    gen(design(MapKind::Preshape, 1, 4), &dir, None);
    let path = dir.join("samples.jsonl");
    let good = samples_bytes(&dir);
    let mut bad = good.clone();
    let k = bad.len() / 2;
    bad[k] = if bad[k] == b'1' { b'2' } else { b'1' };
    std::fs::write(&path, &bad).expect("write");
    let e = dataset::read_dataset(&dir).expect_err("corrupt");
    assert!(e.to_string().contains("sha256"), "{e}");
    std::fs::write(&path, &good[..good.len() - 10]).expect("write");
    let e = dataset::read_dataset(&dir).expect_err("truncated");
    assert!(e.to_string().contains("samples.jsonl"), "{e}");
}

#[test]
fn bad_arguments_name_their_flag() {
    for s in ["3/2", "1", "a/b", "0/0"] {
        assert!(Shard::parse(s)
            .expect_err(s)
            .to_string()
            .starts_with("--shard"));
    }
    let t = tempfile::tempdir().expect("tmp");
    let e = dataset::generate(
        &opts(design(MapKind::Preshape, 1, 0), t.path(), None, None),
        &|_, _| {},
    )
    .expect_err("zero samples");
    assert!(e.to_string().starts_with("--samples"), "{e}");
    let dir = t.path().join("d");
    gen(design(MapKind::Preshape, 1, 2), &dir, None);
    let e = dataset::generate(
        &opts(design(MapKind::Preshape, 2, 2), &dir, None, None),
        &|_, _| {},
    )
    .expect_err("different dataset");
    assert!(e.to_string().starts_with("--out"), "{e}");
}

#[test]
fn info_and_export_describe_the_samples() {
    let t = tempfile::tempdir().expect("tmp");
    let dir = t.path().join("d");
    let m = gen(design(MapKind::Approach, 4, 5), &dir, None);
    let plot = t.path().join("info.png");
    let i = dataset::info(&dir, Some(&plot)).expect("info");
    assert_eq!(i.samples, 5);
    assert_eq!(i.counts, m.counts);
    let csv = dataset::export_csv(&dir).expect("csv");
    assert_eq!(csv.lines().count(), 6);
    assert!(csv.lines().next().expect("header").contains("aperture"));
}

/// A sample whose run finished but is marked unstable is stored with its result and is not
/// usable: the near-contact hard case (a fingertip 1.5 spacings from the square, SPH at 1 cm),
/// whose squeezed water ends 3.4% off rest density.
#[test]
fn an_unstable_run_is_an_unusable_sample() {
    let mut spec = sim::scene::parse_spec(sim::scene::EXAMPLE_SCENE_JSON).expect("example");
    spec.numerics.method = sim::scene::Method::Sph;
    spec.numerics.contact_gap_m = 0.005;
    spec.object.as_mut().expect("object").center = [0.52, 0.4];
    let s = dataset::simulate_spec(0, spec, 0.0);
    let r = s.result.as_ref().expect("the result is kept");
    assert!(!r.diagnostics.stable);
    assert!(!s.usable);
    assert!(
        s.reason
            .as_deref()
            .is_some_and(|r| r.starts_with("unstable")),
        "{:?}",
        s.reason
    );
    assert_eq!(dataset::Counts::of(&[s]).unstable, 1);
}

/// A 3D design (issue 34 item 6): the five-finger hand over the cube at the fast 3D preset.
fn design_3d(map: MapKind, seed: u64, samples: usize) -> Design {
    Design {
        map,
        samples,
        seed,
        method: Method::Grid,
        preset: Preset::Fast,
        ranges: Ranges::default(),
        ranges_3d: Some(dataset::Ranges3d::default()),
    }
}

/// Every point of a 3D design is a scene the simulator accepts, or says why it has none: the
/// hand starts clear of the cube by the clearance and, by its kinematics, reaches it no
/// sooner than 1.2 `min_contact_time_s` and within the run; the preshape map varies every
/// finger's two joints inside their ranges, the approach map shares one family's angles.
#[test]
fn a_3d_design_places_every_hand_clear_of_the_cube() {
    for map in [MapKind::Preshape, MapKind::Approach] {
        let d = design_3d(map, 11, 60);
        let r = d.ranges_3d.clone().expect("3D");
        let mut placed = 0;
        for u in d.unit_points() {
            let spec = match d.scene_3d(&r, &u) {
                Ok(s) => s,
                Err(why) => {
                    assert!(
                        map == MapKind::Approach && why.contains("aperture"),
                        "{why}"
                    );
                    continue;
                }
            };
            let scene = sim::scene::Scene3d::check(&spec).expect("a placed scene checks");
            let gap = scene.gap_at(0.0).expect("hand and cube");
            assert!(
                gap >= spec.contact_gap_m + r.start_clearance_m,
                "{map:?}: starts {gap} m away"
            );
            // A hand whose fingers pass beside the cube is a sample without contact, which
            // the generator labels as such; most close onto it.
            let Some(contact) = scene.predicted_contact_time() else {
                eprintln!(
                    "{map:?}: no contact {:?}",
                    spec.hand.as_ref().map(|h| &h.palm)
                );
                continue;
            };
            assert!(
                contact >= 1.2 * r.min_contact_time_s,
                "{map:?}: contact at {contact} s"
            );
            let hand = scene.hand.as_ref().expect("hand");
            let proximal: Vec<f64> = hand
                .fingers
                .iter()
                .map(|f| f.joints[0].to_degrees().abs())
                .collect();
            let distal: Vec<f64> = hand
                .fingers
                .iter()
                .map(|f| f.joints[1].to_degrees().abs())
                .collect();
            match map {
                MapKind::Preshape => {
                    for (p, q) in proximal.iter().zip(&distal) {
                        assert!((r.proximal_deg[0]..=r.proximal_deg[1]).contains(p), "{p}");
                        assert!((r.distal_deg[0]..=r.distal_deg[1]).contains(q), "{q}");
                    }
                }
                MapKind::Approach => {
                    assert!(proximal.iter().all(|p| (p - proximal[0]).abs() < 1e-9));
                    assert!(r
                        .distal_bends_deg
                        .iter()
                        .any(|b| (b - distal[0]).abs() < 1e-9));
                }
            }
            placed += 1;
        }
        // The design is not mostly refusals.
        assert!(placed >= 45, "{map:?}: {placed} of 60 placed");
    }
}

/// A 3D dataset is a dataset like a 2D one: interrupted and resumed it is the uninterrupted
/// file byte for byte, it reads back with its checksum, its samples carry the 3D scene and
/// result (finite moment vectors, the face cells' moments summing to the cross-check), and a
/// sample's scene rerun alone gives its result.
#[test]
fn a_3d_dataset_resumes_reads_back_and_reruns() {
    let t = tempfile::tempdir().expect("tmp");
    let (whole, resumed) = (t.path().join("whole"), t.path().join("resumed"));
    let d = design_3d(MapKind::Preshape, 4, 3);
    let m = gen(d.clone(), &whole, None);
    assert!(m.complete && m.ranges_3d.is_some());
    assert_eq!(m.spacing, 0.01);
    dataset::generate(&opts(d.clone(), &resumed, None, Some(1)), &|_, _| {}).expect("part");
    dataset::generate(&opts(d, &resumed, None, None), &|_, _| {}).expect("resumes");
    assert!(
        samples_bytes(&whole) == samples_bytes(&resumed),
        "resumed file differs"
    );
    let (_, samples) = dataset::read_dataset(&whole).expect("reads back");
    let usable: Vec<_> = samples.iter().filter(|s| s.usable).collect();
    assert!(
        !usable.is_empty(),
        "{:?}",
        samples.iter().map(|s| &s.reason).collect::<Vec<_>>()
    );
    for s in &usable {
        let r = s.result_3d.as_ref().expect("3D result");
        assert!(s.scene.is_none() && s.result.is_none());
        assert!(r.mean_moment.iter().all(|m| m.is_finite()) && r.mean_moment != [0.0; 3]);
        let cells: [f64; 3] = std::array::from_fn(|k| r.cell_moments.iter().map(|c| c[k]).sum());
        for k in 0..3 {
            assert!(
                (cells[k] - r.surface_mean_moment[k]).abs()
                    <= 1e-9 * (1.0 + r.surface_mean_moment[k].abs())
            );
        }
        for key in [
            "cube_edge",
            "palm_dx",
            "palm_roll_deg",
            "thumb_distal_deg",
            "aperture",
        ] {
            assert!(s.features.contains_key(key), "{key}");
        }
    }
    let first = usable[0];
    let again = dataset::simulate_spec_3d(first.index, first.scene_3d.clone().expect("scene"), 0.1);
    assert_eq!(
        again.result_3d, first.result_3d,
        "a sample's scene reruns to its result"
    );
    let info = dataset::info(&whole, None).expect("info");
    assert!(info.moment_ranges.contains_key("mean_moment_norm"));
    let csv = dataset::export_csv(&whole).expect("csv");
    assert!(csv
        .lines()
        .next()
        .is_some_and(|h| h.ends_with("mean_force_z")));
}
