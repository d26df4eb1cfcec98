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
