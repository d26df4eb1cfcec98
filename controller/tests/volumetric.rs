//! The 3D controller (issue 34 items 6-7) on the committed 3D preshape dataset: the forward
//! surrogate of the mean moment vector learns something a constant cannot, a 3D question is
//! answered by hands that start clear of the cube and proven by 3D simulations whose misses
//! are what they say, and a target a dataset does not have is refused naming the setting.

use controller::dataset::read_dataset;
use controller::model::{
    self, answer_3d, Ensemble, Miss3d, Prove3dConfig, Query3d, Role, SearchConfig, Target,
    TrainConfig,
};
use std::path::{Path, PathBuf};

fn committed(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../datasets")
        .join(name)
}

fn data_3d() -> PathBuf {
    committed("preshape3d-five-finger-fast-1800")
}

fn surrogate_config() -> TrainConfig {
    TrainConfig {
        target: Target::MeanMoment,
        max_epochs: 150,
        ..TrainConfig::default()
    }
}

/// Trained on the committed samples, the 3D surrogate explains a share of every component's
/// variance on its held-out rows (a constant explains none), and a held-out target's answer
/// is proven in 3D: every proof's hand is the question's palm over the question's cube, it
/// starts clear of the cube, its miss is its own run's; proven at a finer cell, the finer
/// runs start from the coarse refinement's best hand and the chosen proof is the closest of
/// them; a "finer" cell that is not is refused naming the setting.
#[test]
fn a_3d_surrogate_learns_the_moment_vector_and_its_answers_are_proven_in_3d() {
    let t = tempfile::tempdir().expect("tmp");
    let dir = t.path().join("surrogate");
    let ens = model::train_ensemble(&data_3d(), &dir, 2, &surrogate_config(), "test", &|_, _| {})
        .expect("trains");
    let meta = &ens.members[0].meta;
    let fingers = meta
        .fingers_3d
        .clone()
        .expect("a 3D surrogate names its fingers");
    assert_eq!(fingers.len(), 5);
    assert_eq!(meta.schema.inputs.len(), 20);
    for (component, r2) in &meta.test_metrics.r2 {
        // The committed ensemble's five members (default configuration, 600 epochs at most):
        // x 0.84-0.85, y 0.40-0.52, z 0.71-0.75; the bound only says something was learned.
        assert!(*r2 > 0.2, "{component}: R2 {r2}");
    }
    let (_, samples) = read_dataset(&data_3d()).expect("reads");
    let target = samples
        .iter()
        .find(|s| s.index == meta.split.test[0])
        .expect("a held-out sample");
    let scene = target.scene_3d.as_ref().expect("3D");
    let q = Query3d {
        desired: target.result_3d.as_ref().expect("ran").mean_moment,
        object: scene.object.clone().expect("cube"),
        palm: scene.hand.as_ref().expect("hand").palm.clone(),
    };
    let search = SearchConfig {
        starts: 24,
        steps: 40,
        ..SearchConfig::default()
    };
    // Proven at a finer cell than the search's: the refinement goes on there.
    let prove = Prove3dConfig {
        proofs: 1,
        refine_simulations: 4,
        finer_simulations: 2,
        ..Prove3dConfig::at(0.01, meta.duration_s, meta.min_contact_time_s)
    }
    .proven_at(0.0075);
    let coarse = Prove3dConfig {
        finer_spacing: Some(0.01),
        ..prove
    };
    let e = answer_3d(&ens, &fingers, &q, &search, &coarse).expect_err("not finer");
    assert!(e.to_string().contains("finer_spacing"), "{e}");
    let a = answer_3d(&ens, &fingers, &q, &search, &prove).expect("answers");
    assert_eq!(a.proof_spacing, 0.0075);
    assert!(!a.stop_reason.is_empty());
    assert!(!a.proofs.is_empty(), "nothing was proven");
    for p in &a.proofs {
        let spec = p.sample.scene_3d.as_ref().expect("scene");
        let hand = spec.hand.as_ref().expect("hand");
        assert_eq!(hand.palm, q.palm);
        assert_eq!(spec.object.as_ref(), Some(&q.object));
        let checked = sim::scene::Scene3d::check(spec).expect("checks");
        assert!(checked.gap_at(0.0).expect("gap") > spec.contact_gap_m);
        let own = p
            .sample
            .result_3d
            .as_ref()
            .filter(|_| p.sample.usable)
            .and_then(|r| Miss3d::of(r.mean_moment, q.desired));
        assert_eq!(p.miss, own);
    }
    let spacing = |p: &model::Proof3d| p.sample.scene_3d.as_ref().expect("scene").fluid.spacing;
    // The first run at the finer cell is the coarse refinement's best hand; the answer is the
    // closest of the finer runs.
    let coarse_best = a
        .proofs
        .iter()
        .filter(|p| spacing(p) == 0.01 && p.miss.is_some())
        .min_by(|x, y| {
            let m = |p: &model::Proof3d| p.miss.expect("usable").relative_norm;
            m(x).total_cmp(&m(y))
        })
        .expect("a usable coarse proof");
    let first_finer = a
        .proofs
        .iter()
        .find(|p| spacing(p) == 0.0075)
        .expect("a run at the finer cell");
    assert_eq!(first_finer.source, "finer 1");
    assert_eq!(first_finer.candidate.unit, coarse_best.candidate.unit);
    assert!(a.proofs.iter().filter(|p| spacing(p) == 0.0075).count() <= 2);
    let chosen = a.answer().expect("an answer");
    assert_eq!(spacing(chosen), 0.0075);
    let m = chosen.miss.expect("a usable proof").relative_norm;
    assert!(a
        .proofs
        .iter()
        .filter(|p| spacing(p) == 0.0075)
        .all(|p| p.miss.is_none_or(|x| x.relative_norm >= m)));
    // The saved ensemble reloads to the same predictions.
    let again = Ensemble::load(&dir).expect("reloads");
    let row: Vec<f64> = meta
        .schema
        .inputs
        .iter()
        .map(|c| target.features[&c.name])
        .collect();
    assert_eq!(
        again.predict_outputs(std::slice::from_ref(&row)),
        ens.predict_outputs(&[row])
    );
}

/// A scalar target on 3D data, and a 3D target on 2D data, are refused naming the setting.
#[test]
fn a_target_the_dataset_lacks_is_refused_naming_the_setting() {
    let t = tempfile::tempdir().expect("tmp");
    let train = |data: PathBuf, config: TrainConfig| {
        model::train(
            &model::TrainOptions {
                data,
                out: t.path().join(format!("m{}", config.seed)),
                config,
                command: "test".into(),
                stop_after_epochs: None,
                cancel: None,
            },
            &|_, _| {},
        )
    };
    let scalar = TrainConfig {
        role: Role::Forward,
        target: Target::MeanMomentZ,
        seed: 2,
        ..surrogate_config()
    };
    let e = train(data_3d(), scalar).expect_err("a 3D dataset learns the vector");
    assert!(e.to_string().contains("mean_moment"), "{e}");
    let on_2d = TrainConfig {
        role: Role::Forward,
        seed: 3,
        ..surrogate_config()
    };
    let e = train(committed("preshape-fast-2000"), on_2d).expect_err("2D data has no vector");
    assert!(e.to_string().contains("target"), "{e}");
}
