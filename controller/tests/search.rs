//! Candidate search (issue 8): a small forward surrogate ensemble, neural-adjoint search that
//! respects the training ranges, and recommendations whose reported moments are the
//! simulator's and never worse than the plain MLP's answer among them.

use controller::dataset::read_dataset;
use controller::model::{
    self, recommend, search, simulate_like_samples, Checkpoint, Ensemble, Mode, Models, Query,
    RefineConfig, SearchConfig, Settings, Simulated, Source, Tandem, TandemConfig, TrainConfig,
};
use sim::scene::Preset;
use sim::units::Real;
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

/// The committed plain inverse MLP of the preshape map.
fn default_inverse() -> Checkpoint {
    Checkpoint::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/preshape-default"))
        .expect("inverse model")
}

/// The queries of the committed dataset's held-out samples, in order.
fn held_out_queries(inverse: &Checkpoint) -> Vec<Query> {
    let (_, samples) = read_dataset(&data()).expect("dataset");
    samples
        .iter()
        .filter(|s| inverse.meta.split.test.contains(&s.index))
        .filter_map(|s| inverse.meta.schema.query_of(s))
        .collect()
}

/// A short search, enough for the tests' stand-in simulator.
fn small_search() -> SearchConfig {
    SearchConfig {
        starts: 16,
        steps: 20,
        ..SearchConfig::default()
    }
}

/// A two-member ensemble of small surrogates in `dir/sur`.
fn small_ensemble(dir: &Path) -> Ensemble {
    model::train_ensemble(&data(), &dir.join("sur"), 2, &small(), "test", &|_, _| {})
        .expect("trains")
}

#[test]
fn search_respects_ranges_and_recommendations_report_simulated_moments() {
    let t = tempfile::tempdir().expect("tmp");
    let ens = small_ensemble(t.path());
    assert_eq!(ens.members.len(), 2);
    // Reloaded, it predicts what it predicted.
    let again = Ensemble::load(&t.path().join("sur")).expect("loads");
    let inverse = default_inverse();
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
    let found = search(&ens, &q, &inverse.meta.hand, &[], None, &cfg).expect("searches");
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
    // The starts descend in batches side by side: one, two or three threads find the same
    // points to the bit (an answer must not depend on the machine's core count).
    for threads in [1, 3] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        let again = pool
            .install(|| search(&ens, &q, &inverse.meta.hand, &[], None, &cfg))
            .expect("searches");
        assert_eq!(again, found, "{threads} threads");
    }

    let simulate =
        simulate_like_samples(inverse.meta.schema.target, inverse.meta.min_contact_time_s);
    let models = Models {
        inverse: &inverse,
        surrogate: Some(&ens),
        tandem: None,
    };
    let settings = Settings {
        search: cfg.clone(),
        ..Settings::new(Mode::Search, 3, Preset::Fast)
    };
    let r = recommend(models, &q, &settings, &simulate).expect("recommends");
    assert_eq!(r.simulator_calls, r.candidates.len());
    assert!(r.candidates.len() <= 3 && r.candidates[0].candidate.source == Source::Mlp);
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
        let direct = simulate(inverse.scene_for(&q, &answer, Preset::Fast), None);
        assert_eq!(
            c.simulated.moment_z, direct.moment_z,
            "{}",
            c.candidate.source
        );
    }
    // Without a surrogate, search is refused with a reason.
    let bare = Models {
        surrogate: None,
        ..models
    };
    for mode in [Mode::Tandem, Mode::Search, Mode::SearchRefine] {
        let e = recommend(bare, &q, &Settings::new(mode, 3, Preset::Fast), &simulate)
            .expect_err("no surrogate");
        assert!(e.to_string().contains("surrogate"), "{e}");
    }
}

/// A stand-in simulator whose moment is a smooth, known function of the joint angles, so
/// that the refinement's root finding is checked apart from the physics.
fn analytic(spec: sim::scene::SceneSpec, _stop: Option<model::Stop>) -> Simulated {
    let j = spec.hand.expect("a hand").joints_deg;
    let m = 0.004 * (j[0] + j[2]) + 0.0005 * (j[1] - j[3]) + 1e-5 * j[0] * j[0];
    analytic_moment(m)
}

/// The stand-in's finer resolution, where every moment is [`FINER_OFFSET`] larger.
const FINER: model::Resolution = model::Resolution {
    spacing: 0.004,
    cfl: 0.3,
};
const FINER_OFFSET: Real = 0.01;

/// The stand-in at two resolutions: [`analytic`] at a preset, shifted by [`FINER_OFFSET`] at
/// [`FINER`].
fn analytic_two_levels(spec: sim::scene::SceneSpec, stop: Option<model::Stop>) -> Simulated {
    let finer = spec.preset.is_none()
        && spec.fluid.spacing == FINER.spacing
        && spec.numerics.cfl == Some(FINER.cfl);
    let mut s = analytic(spec, stop);
    if finer {
        s.moment_z = s.moment_z.map(|m| m + FINER_OFFSET);
    }
    s
}

fn analytic_moment(m: Real) -> Simulated {
    Simulated {
        moment_z: Some(m),
        end_window_moment_z: Some(m),
        end_reason: Some("analytic".into()),
        contact_time_s: Some(0.1),
        note: None,
        wall_time_s: 0.01,
        stopped: false,
        stable: Some(true),
    }
}

/// An ensemble directory is resumable, but only by the run that made it: members finished on
/// other samples or with another configuration are refused, naming the member, and kept as
/// they were.
#[test]
fn an_ensemble_is_not_resumed_from_members_of_other_samples_or_settings() {
    let t = tempfile::tempdir().expect("tmp");
    let ens = small_ensemble(t.path());
    let out = t.path().join("sur");
    let weights = std::fs::read(out.join("member-0").join("model.bpk")).expect("weights");
    // The same command resumes: nothing is retrained, the same ensemble comes back.
    let again =
        model::train_ensemble(&data(), &out, 2, &small(), "test", &|_, _| {}).expect("resumes");
    assert_eq!(again.meta, ens.meta);
    let other_data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../datasets/approach-fast-1500");
    let e = model::train_ensemble(&other_data, &out, 2, &small(), "test", &|_, _| {})
        .expect_err("members of other samples");
    let text = e.to_string();
    assert!(
        text.contains("member-0") && text.contains("other samples"),
        "{text}"
    );
    let wider = TrainConfig {
        hidden: vec![24, 24],
        ..small()
    };
    let e = model::train_ensemble(&data(), &out, 2, &wider, "test", &|_, _| {})
        .expect_err("members of another configuration");
    assert!(e.to_string().contains("another configuration"), "{e}");
    assert_eq!(
        std::fs::read(out.join("member-0").join("model.bpk")).expect("weights"),
        weights,
        "a refused run leaves the members as they were"
    );
}

/// Trains a small tandem through a small ensemble, and checks the tandem and search+refine
/// modes: ranges, limits, reported moments, never worse than the search alone, and that the
/// refinement lands within its tolerance on a smooth function in a few simulations.
#[test]
fn tandem_and_refinement() {
    let t = tempfile::tempdir().expect("tmp");
    let ens = small_ensemble(t.path());
    let inverse = default_inverse();
    let cfg = TandemConfig {
        hidden: vec![16, 16],
        max_epochs: 4,
        ..TandemConfig::default()
    };
    let dir = t.path().join("tandem");
    let tandem = model::train_tandem(
        &data(),
        &inverse,
        &ens,
        "sur",
        &dir,
        &cfg,
        "test",
        &|_, _| {},
    )
    .expect("tandem trains");
    assert_eq!(tandem.meta.curve.len(), 4);
    assert!(tandem.trained_through(&ens));
    // Reloaded, it answers the same; with changed weights it is refused.
    let again = Tandem::load(&dir).expect("loads");
    let (_, samples) = read_dataset(&data()).expect("dataset");
    // Held-out scenes, each asking for the stand-in's moment of its own hand: reachable.
    let queries: Vec<Query> = samples
        .iter()
        .filter(|s| inverse.meta.split.test.contains(&s.index))
        .filter_map(|s| {
            let mut q = inverse.meta.schema.query_of(s)?;
            let m = analytic(s.scene.clone()?, None).moment_z?;
            match &mut q {
                Query::Preshape { desired, .. } | Query::Approach { desired, .. } => *desired = m,
            }
            Some(q)
        })
        .filter(|q| q.desired().abs() > 0.02)
        .take(3)
        .collect();
    assert_eq!(queries.len(), 3);
    let ranges = &ens.members[0].meta.input_ranges;
    for q in &queries {
        let a = tandem.answer(&ens, q, &inverse.meta.hand).expect("answers");
        assert_eq!(
            a,
            again.answer(&ens, q, &inverse.meta.hand).expect("answers")
        );
        for (k, j) in a.hand.joints_deg.iter().enumerate() {
            let r = ranges[&format!("t{}_deg", k + 1)];
            assert!(
                *j >= r[0] - 1e-6 && *j <= r[1] + 1e-6,
                "t{} = {j} outside {r:?}",
                k + 1
            );
        }
    }
    let bytes = std::fs::read(dir.join(model::WEIGHTS_FILE)).expect("weights");
    std::fs::write(dir.join(model::WEIGHTS_FILE), &bytes[..bytes.len() / 2]).expect("truncate");
    let e = Tandem::load(&dir).expect_err("truncated weights");
    assert!(e.to_string().contains("sha256"), "{e}");

    let models = Models {
        inverse: &inverse,
        surrogate: Some(&ens),
        tandem: Some(&tandem),
    };
    let search_cfg = small_search();
    // The tandem mode simulates its one answer: the tandem's own whenever it can be simulated;
    // only an answer that overlaps the object or leaves the tank falls back to the MLP's,
    // saying so. At least one of the queries takes the tandem's path, so the mode is exercised.
    let simulate =
        simulate_like_samples(inverse.meta.schema.target, inverse.meta.min_contact_time_s);
    let mut tandem_chosen = 0;
    for q in &queries {
        let r = recommend(
            models,
            q,
            &Settings::new(Mode::Tandem, 1, Preset::Fast),
            &simulate,
        )
        .expect("tandem recommends");
        assert_eq!(r.simulator_calls, 1);
        let t = tandem.answer(&ens, q, &inverse.meta.hand).expect("answers");
        let t_answer = model::Answer {
            outputs: t.outputs.clone(),
            hand: t.hand.clone(),
        };
        let feasible = sim::Scene::check(&inverse.scene_for(q, &t_answer, Preset::Fast)).is_ok();
        println!(
            "tandem answer feasible: {feasible}; chosen {}",
            r.best().candidate.source
        );
        if feasible {
            assert_eq!(r.best().candidate.source, Source::Tandem);
            assert_eq!(r.best().candidate.hand, t.hand);
            tandem_chosen += 1;
        } else {
            assert_eq!(r.best().candidate.source, Source::Mlp);
            assert!(r.reason.contains("tandem"), "{}", r.reason);
        }
    }
    assert!(tandem_chosen > 0, "no query took the tandem's own answer");

    // search+refine on the analytic stand-in: within tolerance, in the limits.
    let refine = RefineConfig {
        max_simulations: 8,
        ..RefineConfig::default()
    };
    for q in &queries {
        let plain = Settings {
            search: search_cfg.clone(),
            ..Settings::new(Mode::Search, 2, Preset::Fast)
        };
        let refined = Settings {
            mode: Mode::SearchRefine,
            refine: refine.clone(),
            ..plain.clone()
        };
        let s = recommend(models, q, &plain, &analytic).expect("search");
        let r = recommend(models, q, &refined, &analytic).expect("search+refine");
        let report = r.refine.as_ref().expect("a refinement report");
        let tolerance = refine.tolerance(q.desired());
        assert!(r.simulator_calls <= 2 + refine.max_simulations);
        assert_eq!(r.simulator_calls, r.candidates.len());
        // A round is one point or a point and its companion.
        assert!(
            report.rounds <= report.simulations && report.simulations <= 2 * report.rounds,
            "{} simulations in {} rounds",
            report.simulations,
            report.rounds
        );
        // The first round's candidates come first, each as proven without refinement
        // (compared as printed: the MLP's answer has no search objective, NaN); one is left
        // out only when another kept one is on target.
        let first_round: Vec<String> = r
            .candidates
            .iter()
            .take_while(|c| !matches!(c.candidate.source, Source::Refine(_)))
            .map(|c| format!("{c:?}"))
            .collect();
        let searched: Vec<String> = s.candidates.iter().map(|c| format!("{c:?}")).collect();
        assert!(first_round.iter().all(|c| searched.contains(c)));
        if first_round.len() < searched.len() {
            assert!(r.candidates[..first_round.len()]
                .iter()
                .any(|c| c.clean_on_target(tolerance)));
        }
        let err = r.best().abs_error.expect("simulated");
        assert!(err <= s.best().abs_error.expect("simulated"));
        assert!(
            err <= tolerance,
            "miss {err} > {tolerance} after {} refinement simulations: {}",
            report.simulations,
            report.stop_reason
        );
        for c in &r.candidates {
            for (k, j) in c.candidate.hand.joints_deg.iter().enumerate() {
                let rg = ranges[&format!("t{}_deg", k + 1)];
                assert!(
                    *j >= rg[0] - 1e-6 && *j <= rg[1] + 1e-6,
                    "{j} outside {rg:?}"
                );
            }
            let direct = analytic(
                inverse.scene_for(
                    q,
                    &model::Answer {
                        outputs: c.candidate.outputs.clone(),
                        hand: c.candidate.hand.clone(),
                    },
                    Preset::Fast,
                ),
                None,
            );
            assert_eq!(c.simulated.moment_z, direct.moment_z);
        }
    }
    // A budget of zero runs no refinement simulation and says why.
    let zero = Settings {
        mode: Mode::SearchRefine,
        search: search_cfg.clone(),
        refine: RefineConfig {
            budget_s: Some(0.0),
            ..RefineConfig::default()
        },
        ..Settings::new(Mode::SearchRefine, 2, Preset::Fast)
    };
    let r = recommend(models, &queries[0], &zero, &analytic).expect("recommends");
    let report = r.refine.expect("report");
    assert_eq!(report.simulations, 0);
    assert!(
        report.stop_reason.contains("budget") || report.stop_reason.contains("within"),
        "{}",
        report.stop_reason
    );

    // Corrected by a finer resolution whose moments are the preset's plus an offset, each
    // query asking for its own hand's moment there: the answer is proven at the finer
    // resolution, on target there, never further off there than the preset's answer, and
    // the offset is measured as it is.
    let corrected = Settings {
        mode: Mode::SearchRefine,
        search: search_cfg,
        refine: refine.clone(),
        correct: Some(FINER),
        ..Settings::new(Mode::SearchRefine, 2, Preset::Fast)
    };
    let mut retargeted = 0;
    for q in &queries {
        let q = q.with_desired(q.desired() + FINER_OFFSET);
        let tolerance = refine.tolerance(q.desired());
        let r = recommend(models, &q, &corrected, &analytic_two_levels).expect("corrected");
        let c = r.correction.as_ref().expect("a correction report");
        let best = r.best();
        let answer = model::Answer {
            outputs: best.candidate.outputs.clone(),
            hand: best.candidate.hand.clone(),
        };
        let direct = analytic_two_levels(
            FINER.apply(inverse.scene_for(&q, &answer, Preset::Fast)),
            None,
        );
        assert_eq!(
            best.simulated.moment_z, direct.moment_z,
            "{}",
            c.stop_reason
        );
        let err = best.abs_error.expect("simulated");
        assert!(
            err <= tolerance,
            "miss {err} > {tolerance} at the finer resolution: {}",
            c.stop_reason
        );
        assert!(err <= c.first.abs_error.expect("simulated"));
        if let Some(offset) = c.offset {
            assert!((offset - FINER_OFFSET).abs() < 1e-12, "offset {offset}");
            retargeted += 1;
        }
        assert_eq!(r.simulator_calls, r.candidates.len() + c.simulations());
        assert!(r.reason.contains("corrected at"), "{}", r.reason);
    }
    assert!(retargeted > 0, "no query needed the second refinement");
}

/// A small ensemble (in the returned directory), the default inverse and its first held-out query.
fn ensemble_and_first_held_out_query() -> (tempfile::TempDir, Ensemble, Checkpoint, Query) {
    let t = tempfile::tempdir().expect("tmp");
    let ens = small_ensemble(t.path());
    let inverse = default_inverse();
    let q = held_out_queries(&inverse)
        .into_iter()
        .next()
        .expect("a held-out query");
    (t, ens, inverse, q)
}

/// An answer whose run is not like the training samples (here every run touches the object
/// too early) is still chosen by its simulated error, and its reason says what it ran with;
/// which of two runs on target wins is `choose`'s unit test.
#[test]
fn an_answer_with_early_contact_says_so() {
    let (_dir, ens, inverse, q) = ensemble_and_first_held_out_query();
    let models = Models {
        inverse: &inverse,
        surrogate: Some(&ens),
        tandem: None,
    };
    let settings = Settings {
        search: small_search(),
        ..Settings::new(Mode::Search, 2, Preset::Fast)
    };
    let all_early = |spec: sim::scene::SceneSpec, _: Option<model::Stop>| {
        let mut s = analytic(spec, None);
        s.note = Some("early contact at 0.050 s, before min_contact_time_s = 0.1 s".into());
        s
    };
    let r = recommend(models, &q, &settings, &all_early).expect("recommends");
    let lowest = r
        .candidates
        .iter()
        .filter_map(|c| c.abs_error)
        .fold(f64::INFINITY, f64::min);
    assert_eq!(r.best().abs_error, Some(lowest));
    assert!(
        r.reason
            .contains("not like the training samples: early contact"),
        "{}",
        r.reason
    );
    // With clean runs the reason says nothing of the kind.
    let r = recommend(models, &q, &settings, &analytic).expect("recommends");
    assert!(!r.reason.contains("not like"), "{}", r.reason);
}

/// The scene `hand` would be proven in for `q`, if the scene check passes, and its hand's
/// outline.
fn checked_scene(
    inverse: &Checkpoint,
    q: &Query,
    hand: &sim::scene::spec::HandSpec,
) -> Option<(sim::Scene, Vec<(usize, sim::units::Vec2)>)> {
    let answer = model::Answer {
        outputs: Default::default(),
        hand: hand.clone(),
    };
    let scene = sim::Scene::check(&inverse.scene_for(q, &answer, Preset::Fast)).ok()?;
    let outline = scene.hand.as_ref().expect("a hand").outline(scene.spacing);
    Some((scene, outline))
}

/// The kinematic end of `hand`'s run for `q` (s): how `search+refine` ranks its proofs.
fn run_length(inverse: &Checkpoint, q: &Query, hand: &sim::scene::spec::HandSpec) -> f64 {
    let (scene, outline) = checked_scene(inverse, q, hand).expect("checks");
    sim::contact::predicted_end_time(&scene, &outline)
}

/// In `search+refine` the best-ranked clean proof on target (the shortest predicted run ranks
/// first) ends the first round: the runs of lower-ranked candidates are stopped and left out,
/// and the reason says so; `search` proves all of its candidates. Which candidate is kept does
/// not depend on which run ends first.
#[test]
fn the_best_ranked_proof_on_target_ends_the_round_in_search_refine_however_timed() {
    use std::time::{Duration, Instant};
    let (_dir, ens, inverse, q) = ensemble_and_first_held_out_query();
    let models = Models {
        inverse: &inverse,
        surrogate: Some(&ens),
        tandem: None,
    };
    let mlp = inverse.predict(&q).expect("answers");
    let mlp_scene = inverse.scene_for(&q, &mlp.answer, Preset::Fast);
    // Every run lands on the target; the slow ones take 2 s and end early when told to.
    let timed = |mlp_is_slow: bool| {
        let mlp_scene = mlp_scene.clone();
        let desired = q.desired();
        move |spec: sim::scene::SceneSpec, stop: Option<model::Stop>| {
            let slow = (spec == mlp_scene) == mlp_is_slow;
            let mut s = analytic(spec, None);
            s.moment_z = Some(desired);
            let started = Instant::now();
            while slow && started.elapsed() < Duration::from_secs(2) {
                if let Some(reason) = stop.and_then(|f| f()) {
                    s.stopped = true;
                    s.moment_z = None;
                    s.note = Some(reason);
                    return s;
                }
                std::thread::sleep(Duration::from_millis(2));
            }
            s
        }
    };
    let settings = |mode| Settings {
        search: small_search(),
        ..Settings::new(mode, 2, Preset::Fast)
    };
    let all = recommend(models, &q, &settings(Mode::Search), &analytic).expect("recommends");
    assert_eq!(all.candidates.len(), 2);
    let lengths: Vec<f64> = all
        .candidates
        .iter()
        .map(|c| run_length(&inverse, &q, &c.candidate.hand))
        .collect();
    assert_ne!(lengths[0], lengths[1], "the test needs two run lengths");
    let shortest = &all.candidates[usize::from(lengths[1] < lengths[0])].candidate;
    for mlp_is_slow in [false, true] {
        let simulate = timed(mlp_is_slow);
        for (mode, proofs) in [(Mode::SearchRefine, 1), (Mode::Search, 2)] {
            let r = recommend(models, &q, &settings(mode), &simulate).expect("recommends");
            let what = format!("{}, MLP slow {mlp_is_slow}: {}", mode.name(), r.reason);
            assert_eq!(r.candidates.len(), proofs, "{what}");
            assert!(r.candidates.iter().all(|c| !c.simulated.stopped), "{what}");
            assert_eq!(r.best().abs_error, Some(0.0));
            if mode == Mode::SearchRefine {
                // The shortest run's candidate is the answer, whichever run ended first.
                assert_eq!(r.candidates[0].candidate.hand, shortest.hand, "{what}");
            }
            assert_eq!(
                r.reason.contains("left out once a better-ranked one"),
                mode == Mode::SearchRefine,
                "{what}"
            );
        }
    }
}

/// Whether `hand` can run like the samples before anything is simulated: the scene check
/// passes and its kinematics keep it clear of contact for the inverse's `min_contact_time_s`.
fn runs_like_the_samples(
    inverse: &Checkpoint,
    q: &Query,
    hand: &sim::scene::spec::HandSpec,
) -> bool {
    checked_scene(inverse, q, hand).is_some_and(|(scene, outline)| {
        sim::contact::first_touch(&scene, &outline, inverse.meta.min_contact_time_s).is_none()
    })
}

/// The search modes prove only hands that can run like the samples: for a held-out query
/// whose plain MLP answer touches the object too early, that answer is left out, and every
/// proven candidate, the refinement's too, keeps clear for `min_contact_time_s`.
#[test]
fn the_search_modes_prove_only_hands_that_can_run_like_the_samples() {
    let t = tempfile::tempdir().expect("tmp");
    let ens = small_ensemble(t.path());
    let inverse = default_inverse();
    let q = held_out_queries(&inverse)
        .into_iter()
        .find(|q| {
            let mlp = inverse.predict(q).expect("answers");
            !runs_like_the_samples(&inverse, q, &mlp.answer.hand)
        })
        .expect("a held-out query whose MLP answer touches too early");
    let models = Models {
        inverse: &inverse,
        surrogate: Some(&ens),
        tandem: None,
    };
    for mode in [Mode::Search, Mode::SearchRefine] {
        let settings = Settings {
            search: small_search(),
            ..Settings::new(mode, 2, Preset::Fast)
        };
        let r = recommend(models, &q, &settings, &analytic).expect("recommends");
        assert!(r.candidates.len() >= 2, "{} candidates", r.candidates.len());
        for c in &r.candidates {
            assert_ne!(c.candidate.source, Source::Mlp, "{}", mode.name());
            assert!(runs_like_the_samples(&inverse, &q, &c.candidate.hand));
        }
    }
}
