//! Candidate search (issue 8): a small forward surrogate ensemble, neural-adjoint search that
//! respects the training ranges, and recommendations whose reported moments are the
//! simulator's and never worse than the plain MLP's answer among them.

use controller::dataset::read_dataset;
use controller::model::{
    self, recommend, search, simulate_like_samples, Checkpoint, Ensemble, Mode, Query,
    SearchConfig, TrainConfig,
};
use sim::scene::Preset;
use std::path::{Path, PathBuf};

fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../datasets/preshape-fast-2000")
}

fn small() -> TrainConfig {
    TrainConfig {
        hidden: vec![16, 16],
        max_epochs: 6,
        patience: 1000,
        ..TrainConfig::default()
    }
}

#[test]
fn search_respects_ranges_and_recommendations_report_simulated_moments() {
    let t = tempfile::tempdir().expect("tmp");
    let ens = model::train_ensemble(
        &data(),
        &t.path().join("sur"),
        2,
        &small(),
        "test",
        &|_, _| {},
    )
    .expect("trains");
    assert_eq!(ens.members.len(), 2);
    // Reloaded, it predicts what it predicted.
    let again = Ensemble::load(&t.path().join("sur")).expect("loads");
    let inverse =
        Checkpoint::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/preshape-default"))
            .expect("inverse model");
    let (_, samples) = read_dataset(&data()).expect("dataset");
    let sample = samples
        .iter()
        .find(|s| inverse.meta.split.test.contains(&s.index))
        .expect("a held-out sample");
    let q: Query = inverse.meta.schema.query_of(sample).expect("query");
    let row = model::forward_row(
        &q,
        &sample
            .scene
            .as_ref()
            .and_then(|s| s.hand.clone())
            .expect("hand"),
    );
    assert_eq!(
        ens.predict(std::slice::from_ref(&row)),
        again.predict(&[row])
    );

    let cfg = SearchConfig {
        starts: 24,
        steps: 30,
        ..SearchConfig::default()
    };
    let found = search(&ens, &q, &inverse.meta.hand, &[], &cfg).expect("searches");
    assert!(!found.is_empty());
    let ranges = &ens.members[0].meta.input_ranges;
    for c in &found {
        for (k, j) in c.hand.joints_deg.iter().enumerate() {
            let r = ranges[&format!("t{}_deg", k + 1)];
            assert!(
                *j >= r[0] - 1e-9 && *j <= r[1] + 1e-9,
                "t{} = {j} outside {r:?}",
                k + 1
            );
        }
    }
    // Ranked best first by the objective.
    assert!(found.windows(2).all(|w| w[0].objective <= w[1].objective));

    let simulate =
        simulate_like_samples(inverse.meta.schema.target, inverse.meta.min_contact_time_s);
    let r = recommend(
        &inverse,
        Some(&ens),
        &q,
        Mode::Search,
        3,
        Preset::Fast,
        &cfg,
        &simulate,
    )
    .expect("recommends");
    assert_eq!(r.simulator_calls, r.candidates.len());
    assert!(r.candidates.len() <= 3 && r.candidates[0].candidate.source == "mlp");
    let mlp_error = r.candidates[0]
        .abs_error
        .expect("the MLP's answer simulates");
    let best = r.best();
    assert!(
        best.abs_error.expect("simulated") <= mlp_error,
        "search chose a worse answer than the MLP's"
    );
    // Every reported moment is a direct simulation of that candidate's scene.
    for c in &r.candidates {
        let answer = model::Answer {
            outputs: c.candidate.outputs.clone(),
            hand: c.candidate.hand.clone(),
        };
        let direct = simulate(inverse.scene_for(&q, &answer, Preset::Fast));
        assert_eq!(
            c.simulated.moment_z, direct.moment_z,
            "{}",
            c.candidate.source
        );
    }
    // Without a surrogate, search is refused with a reason.
    let e = recommend(
        &inverse,
        None,
        &q,
        Mode::Search,
        3,
        Preset::Fast,
        &cfg,
        &simulate,
    )
    .expect_err("no surrogate");
    assert!(e.to_string().contains("surrogate"), "{e}");
}
