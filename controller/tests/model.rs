//! The neuro-controller (issue 6): training lowers the loss, one seed gives one set of weights,
//! an interrupted run resumes to the weights of an uninterrupted one, a reloaded checkpoint
//! answers as the trained model did, corrupt or mismatched checkpoints are refused, and
//! evaluation re-simulates answers through the real simulator.

use controller::dataset::read_dataset;
use controller::model::{
    self, Answer, Checkpoint, EvalOptions, ModelError, Query, TrainConfig, TrainOptions,
    TrainOutcome, Truth,
};
use sim::scene::Preset;
use std::path::{Path, PathBuf};

fn committed(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../datasets")
        .join(name)
}

fn preshape_data() -> PathBuf {
    committed("preshape-fast-2000")
}

/// A small network for a few epochs: seconds, not minutes.
fn small(seed: u64, epochs: usize) -> TrainConfig {
    TrainConfig {
        hidden: vec![16, 16],
        max_epochs: epochs,
        patience: 1000,
        seed,
        ..TrainConfig::default()
    }
}

fn train_to(out: &Path, data: &Path, config: TrainConfig, stop: Option<usize>) -> TrainOutcome {
    let opts = TrainOptions {
        data: data.to_path_buf(),
        out: out.to_path_buf(),
        config,
        command: "test".into(),
        stop_after_epochs: stop,
        cancel: None,
    };
    model::train(&opts, &|_, _| {}).expect("trains")
}

fn weights(dir: &Path) -> Vec<f32> {
    Checkpoint::load(dir)
        .expect("loads")
        .model
        .flat_parameters()
}

#[test]
fn training_lowers_the_loss_and_one_seed_gives_one_set_of_weights() {
    let t = tempfile::tempdir().expect("tmp");
    let (a, b, c) = (t.path().join("a"), t.path().join("b"), t.path().join("c"));
    let TrainOutcome::Finished(meta) = train_to(&a, &preshape_data(), small(3, 12), None) else {
        panic!("not finished")
    };
    train_to(&b, &preshape_data(), small(3, 12), None);
    train_to(&c, &preshape_data(), small(4, 12), None);
    let first = meta.curve.first().expect("an epoch").train_loss;
    let last = meta.curve.last().expect("an epoch").train_loss;
    assert!(last < 0.8 * first, "training loss {first} -> {last}");
    assert_eq!(weights(&a), weights(&b), "same seed, different weights");
    assert_ne!(weights(&a), weights(&c), "other seed, same weights");
    for f in ["model.bpk", "meta.json", "curve.csv", "curve.png"] {
        assert!(a.join(f).exists(), "{f} missing");
    }
    assert!(!a.join("resume").exists(), "resume state left behind");
    // The split is disjoint and held-out samples are recorded.
    let s = &meta.split;
    assert!(!s.test.is_empty() && !s.validation.is_empty());
    assert!(s
        .test
        .iter()
        .all(|i| !s.train.contains(i) && !s.validation.contains(i)));
}

/// A learning curve's point: a share of the training rows, the same validation and test rows,
/// and a share outside (0, 1] refused by name.
#[test]
fn a_train_share_keeps_the_held_out_rows_and_uses_the_first_training_rows() {
    let t = tempfile::tempdir().expect("tmp");
    let (all, half) = (t.path().join("all"), t.path().join("half"));
    let TrainOutcome::Finished(full) = train_to(&all, &preshape_data(), small(3, 2), None) else {
        panic!("not finished")
    };
    let config = TrainConfig {
        train_share: 0.5,
        ..small(3, 2)
    };
    let TrainOutcome::Finished(part) = train_to(&half, &preshape_data(), config, None) else {
        panic!("not finished")
    };
    let (f, p) = (&full.split, &part.split);
    assert_eq!((&p.validation, &p.test), (&f.validation, &f.test));
    assert_eq!(p.train.len(), (f.train.len() as f64 * 0.5).round() as usize);
    assert_eq!(p.train[..], f.train[..p.train.len()]);
    for share in [0.0, 1.5, f64::NAN] {
        let config = TrainConfig {
            train_share: share,
            ..small(3, 2)
        };
        let e = config.check().expect_err("refused");
        assert!(e.to_string().contains("train_share"), "{e}");
    }
}

#[test]
fn an_interrupted_run_resumes_to_the_uninterrupted_weights() {
    let t = tempfile::tempdir().expect("tmp");
    let (whole, cut) = (t.path().join("whole"), t.path().join("cut"));
    train_to(&whole, &preshape_data(), small(9, 8), None);
    match train_to(&cut, &preshape_data(), small(9, 8), Some(3)) {
        TrainOutcome::Interrupted { epochs_done } => assert_eq!(epochs_done, 3),
        TrainOutcome::Finished(_) => panic!("should have stopped after 3 epochs"),
    }
    assert!(!cut.join("meta.json").exists());
    // A kill while epoch 4 was being saved: its model file written (other, valid weights), its
    // state not yet; planted under the epoch's name and under the single name earlier versions
    // overwrote. The resume must take epoch 3's set.
    for name in ["model-4.bpk", "model.bpk"] {
        std::fs::copy(
            whole.join(model::WEIGHTS_FILE),
            cut.join("resume").join(name),
        )
        .expect("plants a half-saved epoch");
    }
    let TrainOutcome::Finished(meta) = train_to(&cut, &preshape_data(), small(9, 8), None) else {
        panic!("not finished")
    };
    assert_eq!(meta.curve.len(), 8);
    assert_eq!(weights(&whole), weights(&cut), "resume changed the weights");
    // A finished checkpoint is not overwritten, and a resume with another config is refused.
    let again = model::train(
        &TrainOptions {
            data: preshape_data(),
            out: cut.clone(),
            config: small(9, 8),
            command: "test".into(),
            stop_after_epochs: None,
            cancel: None,
        },
        &|_, _| {},
    );
    assert!(matches!(again, Err(ModelError::Invalid { ref field, .. }) if field == "out"));
    let other = t.path().join("other");
    train_to(&other, &preshape_data(), small(9, 8), Some(2));
    let changed = model::train(
        &TrainOptions {
            data: preshape_data(),
            out: other,
            config: small(10, 8),
            command: "test".into(),
            stop_after_epochs: None,
            cancel: None,
        },
        &|_, _| {},
    );
    assert!(
        matches!(changed, Err(ModelError::Mismatch { .. })),
        "{changed:?}"
    );
}

/// The reloaded checkpoint reproduces the test RMSE the trained model had in memory.
#[test]
fn a_reloaded_checkpoint_answers_as_the_trained_model() {
    let t = tempfile::tempdir().expect("tmp");
    let dir = t.path().join("m");
    let TrainOutcome::Finished(meta) = train_to(&dir, &preshape_data(), small(5, 6), None) else {
        panic!("not finished")
    };
    let ck = Checkpoint::load(&dir).expect("loads");
    let (_, samples) = read_dataset(&preshape_data()).expect("dataset");
    let test: Vec<_> = samples
        .iter()
        .filter(|s| meta.split.test.contains(&s.index))
        .collect();
    let schema = &ck.meta.schema;
    let queries: Vec<Query> = test.iter().filter_map(|s| schema.query_of(s)).collect();
    let answers = ck.predict_batch(&queries);
    let mut sq = vec![0.0; 4];
    for (s, a) in test.iter().zip(&answers) {
        let a = a.as_ref().expect("answers");
        for (k, c) in schema.outputs.iter().enumerate() {
            let e = a.answer.outputs[&c.name] - s.features[&c.name];
            sq[k] += e * e / test.len() as f64;
        }
    }
    for (k, c) in schema.outputs.iter().enumerate() {
        let expected = meta.test_metrics.rmse[&c.name];
        assert!(
            (sq[k].sqrt() - expected).abs() < 1e-9 * expected.max(1.0),
            "{}: {} after reload, {} in training",
            c.name,
            sq[k].sqrt(),
            expected
        );
    }
    // One query alone gives the batch's answer.
    let single = ck.predict(&queries[0]).expect("answers");
    assert_eq!(&single, answers[0].as_ref().expect("answers"));
}

#[test]
fn corrupt_or_mismatched_checkpoints_are_refused() {
    let t = tempfile::tempdir().expect("tmp");
    let dir = t.path().join("m");
    train_to(&dir, &preshape_data(), small(1, 2), None);
    let copy = |name: &str| {
        let d = t.path().join(name);
        std::fs::create_dir_all(&d).expect("dir");
        for f in ["model.bpk", "meta.json"] {
            std::fs::copy(dir.join(f), d.join(f)).expect("copy");
        }
        d
    };
    // A flipped byte in the weights.
    let flipped = copy("flipped");
    let mut bytes = std::fs::read(flipped.join("model.bpk")).expect("weights");
    let k = bytes.len() / 2;
    bytes[k] ^= 0x40;
    std::fs::write(flipped.join("model.bpk"), bytes).expect("write");
    let e = Checkpoint::load(&flipped).expect_err("corrupt weights");
    assert!(
        matches!(e, ModelError::Corrupt { .. }) && e.to_string().contains("sha256"),
        "{e}"
    );
    // Truncated meta.
    let truncated = copy("truncated");
    let meta = std::fs::read_to_string(truncated.join("meta.json")).expect("meta");
    std::fs::write(truncated.join("meta.json"), &meta[..meta.len() / 2]).expect("write");
    let e = Checkpoint::load(&truncated).expect_err("truncated meta");
    assert!(matches!(e, ModelError::Corrupt { .. }), "{e}");
    // A schema this build does not produce (an input renamed).
    let renamed = copy("renamed");
    std::fs::write(
        renamed.join("meta.json"),
        meta.replacen("\"palm_x\"", "\"palm_u\"", 1),
    )
    .expect("write");
    let e = Checkpoint::load(&renamed).expect_err("schema");
    assert!(
        matches!(e, ModelError::Mismatch { ref field, .. } if field == "schema"),
        "{e}"
    );
    // Weights of another shape under a matching checksum.
    let reshaped = copy("reshaped");
    let value: serde_json::Value = serde_json::from_str(&meta).expect("json");
    let mut value = value;
    value["model"]["hidden"] = serde_json::json!([16, 17]);
    std::fs::write(reshaped.join("meta.json"), value.to_string()).expect("write");
    let e = Checkpoint::load(&reshaped).expect_err("shape");
    assert!(matches!(e, ModelError::Corrupt { .. }), "{e}");
    // A missing weights file.
    let missing = copy("missing");
    std::fs::remove_file(missing.join("model.bpk")).expect("rm");
    assert!(matches!(
        Checkpoint::load(&missing),
        Err(ModelError::Io { .. })
    ));

    // Sound, but for another question: another map's query, another hand, another dataset.
    let ck = Checkpoint::load(&dir).expect("loads");
    let q = Query::Approach {
        desired: 0.1,
        object: Default::default(),
        joints_deg: [55.0, -55.0, -55.0, 55.0],
    };
    assert!(ck.predict(&q).is_err());
    let mut hand = ck.meta.hand.clone();
    assert!(ck.check_hand(&hand).is_ok());
    hand.links = [0.15, 0.12];
    let e = ck.check_hand(&hand).expect_err("other hand");
    assert!(e.to_string().starts_with("hand:"), "{e}");
    let e = model::evaluate(
        &EvalOptions {
            only: Vec::new(),
            model: dir.clone(),
            data: committed("approach-fast-1500"),
            out: None,
            limit: Some(1),
            preset: None,
            modes: vec![],
            surrogate: None,
            tandem: None,
            k: 1,
            refine: Default::default(),
            truth: None,
            correct: None,
        },
        &|_, _| {},
    )
    .expect_err("approach data for a preshape model");
    assert!(
        matches!(e, ModelError::Mismatch { ref field, .. } if field == "data"),
        "{e}"
    );
}

/// The evaluation of the model in `dir` on the first two held-out preshape targets, proven at
/// `fast`, restricted to the samples `only` (all when empty).
fn fast_evaluation(dir: &Path, only: Vec<usize>, out: Option<PathBuf>) -> EvalOptions {
    EvalOptions {
        only,
        model: dir.to_path_buf(),
        data: preshape_data(),
        out,
        limit: Some(2),
        preset: Some(Preset::Fast),
        modes: vec![],
        surrogate: None,
        tandem: None,
        k: 1,
        refine: Default::default(),
        truth: None,
        correct: None,
    }
}

/// The finer truth simulates each chosen answer once more at the resolution it names: at the
/// proof's own resolution it is the proof to the bit (proof error 0), at a finer one a run of
/// its own whose distance from the proof and from the desired moment are both reported.
#[test]
fn evaluation_measures_answers_against_a_finer_truth() {
    let t = tempfile::tempdir().expect("tmp");
    let dir = t.path().join("m");
    train_to(&dir, &preshape_data(), small(2, 4), None);
    let ck = Checkpoint::load(&dir).expect("loads");
    let (spacing, cfl) = Preset::Fast.settings_for(ck.meta.dataset.method);
    let at = |truth: Truth| {
        let opts = EvalOptions {
            truth: Some(truth),
            ..fast_evaluation(&dir, Vec::new(), None)
        };
        model::evaluate(&opts, &|_, _| {}).expect("evaluates").modes[0].clone()
    };
    let same = at(Truth { spacing, cfl });
    for row in &same.rows {
        assert!(row.actual.is_some(), "row {}", row.index);
        assert_eq!(row.truth_actual, row.actual, "row {}", row.index);
        assert_eq!(row.truth_rel_error, row.rel_error, "row {}", row.index);
    }
    let s = same.summary.truth.as_ref().expect("truth summary");
    assert_eq!((s.simulated, s.median_proof_error), (2, 0.0));
    let finer = at(Truth {
        spacing: 0.7 * spacing,
        cfl,
    });
    let s = finer.summary.truth.as_ref().expect("truth summary");
    assert_eq!(s.simulated, 2);
    assert!(
        s.median_proof_error > 0.0 && s.median_proof_error.is_finite(),
        "{s:?}"
    );
    for row in &finer.rows {
        let (p, m) = (row.actual.expect("proof"), row.truth_actual.expect("truth"));
        assert!(m.is_finite() && m != p, "row {}: {p} vs {m}", row.index);
    }
}

/// Evaluation simulates each answer with the real simulator: the reported actual moment is
/// what a direct simulation of the answer's scene gives, and the scene an answer is simulated
/// in is the one the dataset simulated when the answer equals the dataset's own parameters.
#[test]
fn evaluation_re_simulates_answers_through_the_simulator() {
    let t = tempfile::tempdir().expect("tmp");
    let dir = t.path().join("m");
    train_to(&dir, &preshape_data(), small(2, 4), None);
    let out = t.path().join("eval");
    let e = model::evaluate(
        &fast_evaluation(&dir, Vec::new(), Some(out.clone())),
        &|_, _| {},
    )
    .expect("evaluates");
    let e = &e.modes[0];
    assert_eq!(e.rows.len(), 2);
    assert!(out.join("evaluation.json").exists() && out.join("desired_vs_actual.png").exists());
    let ck = Checkpoint::load(&dir).expect("loads");
    let (_, samples) = read_dataset(&preshape_data()).expect("dataset");
    for row in &e.rows {
        let s = samples
            .iter()
            .find(|s| s.index == row.index)
            .expect("sample");
        assert!(ck.meta.split.test.contains(&s.index), "not held out");
        let q = ck.meta.schema.query_of(s).expect("query");
        let p = ck.predict(&q).expect("answers");
        let spec = ck.scene_for(&q, &p.answer, Preset::Fast);
        let direct = sim::Simulation::new(sim::Scene::check(&spec).expect("valid"))
            .expect("builds")
            .run(|_| {})
            .expect("runs");
        let end = *direct.series.t.last().expect("series");
        let mean = sim::measure::interval_average_of(
            &direct.series.t,
            &direct.series.moment_z,
            0.0,
            end,
            sim::study::sampling_of(&direct),
        );
        assert_eq!(row.actual, Some(mean), "row {}", row.index);
        assert_eq!(
            row.desired,
            s.result.as_ref().expect("result").mean_moment_z
        );
        // With the dataset's own parameters the re-simulation scene is the sample's scene, its
        // preset's resolution written out.
        let values: Vec<f64> = ck.meta.schema.output_values(s).expect("outputs");
        let own =
            Answer::from_outputs(&ck.meta.schema, &q, &ck.meta.hand, &values).expect("answer");
        assert_eq!(
            Some(ck.scene_for(&q, &own, Preset::Fast)),
            s.scene.as_ref().map(|s| s.with_resolution_written_out()),
            "row {}",
            row.index
        );
    }
    // The machine's speed is recorded beside the answers: the reference run before and after.
    let reference = e.summary.reference_sim_s;
    assert!(reference.iter().all(|t| *t > 0.0), "{reference:?}");
    // One target alone (`--only`) is answered exactly as within the whole run.
    let second = e.rows[1].index;
    let one = model::evaluate(&fast_evaluation(&dir, vec![second], None), &|_, _| {})
        .expect("evaluates one target");
    let rows = &one.modes[0].rows;
    assert_eq!(rows.len(), 1);
    assert_eq!((rows[0].index, rows[0].actual), (second, e.rows[1].actual));
    // A sample that is not a held-out target is refused, naming the option.
    let unknown = model::evaluate(
        &fast_evaluation(&dir, vec![second, usize::MAX], None),
        &|_, _| {},
    )
    .expect_err("not a held-out target");
    assert!(
        matches!(unknown, ModelError::Invalid { ref field, .. } if field == "only"),
        "{unknown}"
    );
}
