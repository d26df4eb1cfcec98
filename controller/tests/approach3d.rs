//! The 3D approach question (issue 34 items 6-7) on the committed 3D approach dataset: its
//! surrogate learns the moment vector from the cube, the palm's pose, the aperture and the
//! preshape's distal bend; an approach answer moves the palm and opens the hand, keeps the
//! asked preshape, and is proven by 3D simulations whose misses are what they say; a
//! question put to the other map's surrogate is refused naming the model; the 3D inverse MLP
//! answers in one proven run.

use controller::dataset::{aperture_3d, read_dataset};
use controller::model::{
    self, answer_3d, answer_approach_3d, answer_mlp_approach_3d, ApproachQuery3d, Checkpoint,
    Ensemble, Miss3d, Prove3dConfig, Query3d, Role, SearchConfig, Target, TrainConfig,
};
use std::path::{Path, PathBuf};

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

/// Trained on the committed samples, the approach surrogate reads the aperture and the first
/// finger's distal angle in place of every joint and explains most of each component's
/// variance; a held-out target's approach is refined at 1 cm to within the tolerance or the
/// budget, each proof's hand the asked preshape (every distal bend the question's, the
/// proximal angles the symmetric ones that open the hand to the proof's aperture) over the
/// question's cube, starting clear of it, each miss its own run's, the answer the closest.
#[test]
fn a_3d_approach_is_answered_by_moving_the_palm_and_opening_the_hand() {
    let t = tempfile::tempdir().expect("tmp");
    let dir = t.path().join("surrogate");
    let data = repo("datasets/approach3d-five-finger-fast-2000");
    let config = TrainConfig {
        target: Target::MeanMoment,
        max_epochs: 150,
        ..TrainConfig::default()
    };
    let ens = model::train_ensemble(&data, &dir, 2, &config, "test", &|_, _| {}).expect("trains");
    let meta = &ens.members[0].meta;
    let inputs: Vec<&str> = meta.schema.inputs.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(inputs.len(), 12, "{inputs:?}");
    assert!(inputs.contains(&"aperture") && inputs.contains(&"index_distal_deg"));
    for (component, r2) in &meta.test_metrics.r2 {
        // The committed ensemble (600 epochs at most): 0.96-0.98 on every component.
        assert!(*r2 > 0.8, "{component}: R2 {r2}");
    }
    let fingers = meta.fingers_3d.clone().expect("fingers");
    let (_, samples) = read_dataset(&data).expect("reads");
    let target = samples
        .iter()
        .find(|s| s.index == meta.split.test[0])
        .expect("held out");
    let scene = target.scene_3d.as_ref().expect("3D");
    let bend = 45.0;
    let q = ApproachQuery3d {
        desired: target.result_3d.as_ref().expect("ran").mean_moment,
        object: scene.object.clone().expect("cube"),
        distal_bend_deg: bend,
    };
    let search = SearchConfig {
        starts: 24,
        steps: 40,
        ..SearchConfig::default()
    };
    let prove = Prove3dConfig {
        proofs: 1,
        refine_simulations: 5,
        tolerance: 0.05,
        ..Prove3dConfig::at(0.01, meta.duration_s, meta.min_contact_time_s)
    };
    let a = answer_approach_3d(&ens, &fingers, &q, &search, &prove).expect("answers");
    assert!(!a.proofs.is_empty() && a.proofs.len() <= 6);
    for p in &a.proofs {
        let spec = p.sample.scene_3d.as_ref().expect("scene");
        assert_eq!(spec.object.as_ref(), Some(&q.object));
        let hand = spec.hand.as_ref().expect("hand");
        let spec_fingers = hand.fingers.as_ref().expect("fingers");
        let a0 = spec_fingers[0].joints_deg[0].abs();
        for f in spec_fingers {
            let s = f.base[1].signum();
            assert!((f.joints_deg[1] + s * bend).abs() < 1e-12, "{f:?}");
            assert!((f.joints_deg[0] - s * a0).abs() < 1e-12, "{f:?}");
        }
        let checked = sim::scene::Scene3d::check(spec).expect("checks");
        assert!(checked.gap_at(0.0).expect("gap") > spec.contact_gap_m);
        let opened = aperture_3d(checked.hand.as_ref().expect("hand"));
        assert!((opened - p.sample.features["aperture"]).abs() < 1e-12);
        let own = p
            .sample
            .result_3d
            .as_ref()
            .filter(|_| p.sample.usable)
            .and_then(|r| Miss3d::of(r.mean_moment, q.desired));
        assert_eq!(p.miss, own);
    }
    let chosen = a.answer().expect("an answer");
    let m = chosen.miss.expect("usable").relative_norm;
    assert!(a
        .proofs
        .iter()
        .all(|p| p.miss.is_none_or(|x| x.relative_norm >= m)));
    // The refinement improves on the search's proof, or the search's was within the tolerance.
    let first = a.proofs[0].miss.map_or(f64::INFINITY, |x| x.relative_norm);
    assert!(m < first || first <= prove.tolerance, "{m} vs {first}");

    // The other map's surrogate cannot answer: it names the model.
    let preshape = Ensemble::load(&repo("models/preshape3d-surrogate")).expect("loads");
    let p_fingers = preshape.members[0]
        .meta
        .fingers_3d
        .clone()
        .expect("fingers");
    let e = answer_approach_3d(&preshape, &p_fingers, &q, &search, &prove).expect_err("other map");
    assert!(e.to_string().contains("model"), "{e}");
    let pq = Query3d {
        desired: q.desired,
        object: q.object.clone(),
        palm: scene.hand.as_ref().expect("hand").palm.clone(),
    };
    let e = answer_3d(&ens, &fingers, &pq, &search, &prove).expect_err("other map");
    assert!(e.to_string().contains("model"), "{e}");
    let bent = ApproachQuery3d {
        distal_bend_deg: 135.0,
        ..q.clone()
    };
    let e = answer_approach_3d(&ens, &fingers, &bent, &search, &prove).expect_err("bend");
    assert!(e.to_string().contains("distal_bend_deg"), "{e}");
}

/// The 3D inverse MLP of the approach map (since 0.4.12) reads the desired moment vector, the
/// cube and the distal bend, answers the wrist's offset, the palm's orientation and the
/// aperture, and its answer is proven by one 3D run of the asked preshape; a checkpoint of
/// the other map is refused naming `inverse`.
#[test]
fn the_3d_inverse_mlp_answers_in_one_proven_run() {
    let t = tempfile::tempdir().expect("tmp");
    let data = repo("datasets/approach3d-five-finger-fast-2000");
    let out = t.path().join("mlp");
    let config = TrainConfig {
        role: Role::Inverse,
        target: Target::MeanMoment,
        max_epochs: 60,
        ..TrainConfig::default()
    };
    model::train(
        &model::TrainOptions {
            data: data.clone(),
            out: out.clone(),
            config,
            command: "test".into(),
            stop_after_epochs: None,
            cancel: None,
        },
        &|_, _| {},
    )
    .expect("trains");
    let ck = Checkpoint::load(&out).expect("reloads");
    let names = |cols: &[model::Column]| cols.iter().map(|c| c.name.clone()).collect::<Vec<_>>();
    assert_eq!(
        names(&ck.meta.schema.inputs),
        [
            "mean_moment_x",
            "mean_moment_y",
            "mean_moment_z",
            "cube_edge",
            "cube_roll_deg",
            "cube_pitch_deg",
            "cube_yaw_deg",
            "index_distal_deg"
        ]
    );
    assert_eq!(
        names(&ck.meta.schema.outputs),
        [
            "palm_dx",
            "palm_dy",
            "palm_dz",
            "palm_roll_deg",
            "palm_pitch_deg",
            "palm_yaw_deg",
            "aperture"
        ]
    );
    let ens = Ensemble::load(&repo("models/approach3d-surrogate")).expect("loads");
    let fingers = ens.members[0].meta.fingers_3d.clone().expect("fingers");
    let (_, samples) = read_dataset(&data).expect("reads");
    let target = samples
        .iter()
        .find(|s| s.index == ens.members[0].meta.split.test[1])
        .expect("held out");
    let scene = target.scene_3d.as_ref().expect("3D");
    let q = ApproachQuery3d {
        desired: target.result_3d.as_ref().expect("ran").mean_moment,
        object: scene.object.clone().expect("cube"),
        distal_bend_deg: 55.0,
    };
    let prove = Prove3dConfig::at(0.01, 1.0, 0.1);
    let a = answer_mlp_approach_3d(&ens, &ck, &fingers, &q, &prove).expect("answers");
    assert_eq!(a.proofs.len(), 1);
    let p = &a.proofs[0];
    assert_eq!(p.source, "mlp");
    let spec = p.sample.scene_3d.as_ref().expect("the MLP's hand is built");
    for f in spec
        .hand
        .as_ref()
        .and_then(|h| h.fingers.as_ref())
        .expect("fingers")
    {
        assert!((f.joints_deg[1].abs() - 55.0).abs() < 1e-12, "{f:?}");
    }
    let own = p
        .sample
        .result_3d
        .as_ref()
        .filter(|_| p.sample.usable)
        .and_then(|r| Miss3d::of(r.mean_moment, q.desired));
    assert_eq!(p.miss, own);
    assert_eq!(a.chosen, own.map(|_| 0));
    let other = Checkpoint::load(&repo("models/preshape3d-mlp")).expect("loads");
    let e = answer_mlp_approach_3d(&ens, &other, &fingers, &q, &prove).expect_err("other map");
    assert!(e.to_string().contains("inverse"), "{e}");
}
