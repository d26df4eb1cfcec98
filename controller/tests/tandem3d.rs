//! The 3D tandem (issue 34's fourth mode, since 0.4.13): trained through the committed 3D
//! approach surrogate on the committed approach MLP's split, its answers stay in the
//! surrogate's training ranges and miss the held-out moment vectors, by the surrogate, less
//! than the inverse MLP's answers do; one answer is proven by one 3D run of the asked
//! preshape; a tandem of the other map, or trained through another surrogate, is refused
//! naming `tandem`; a 3D tandem will not train twice into one directory.

use controller::dataset::read_dataset;
use controller::model::{
    self, answer_tandem_3d, answer_tandem_approach_3d, ApproachQuery3d, Checkpoint, Ensemble,
    Prove3dConfig, Query3d, Tandem3d, TandemConfig,
};
use std::path::{Path, PathBuf};

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

fn relative_miss(m: &[f64], d: &[f64; 3]) -> f64 {
    let diff: f64 = (0..3).map(|k| (m[k] - d[k]).powi(2)).sum();
    let norm: f64 = d.iter().map(|x| x * x).sum();
    (diff / norm).sqrt()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

#[test]
fn the_3d_tandem_answers_within_the_surrogates_ranges_and_beats_the_inverse_mlp() {
    let t = tempfile::tempdir().expect("tmp");
    let data = repo("datasets/approach3d-five-finger-fast-2000");
    let ens = Ensemble::load(&repo("models/approach3d-surrogate")).expect("loads");
    let mlp = Checkpoint::load(&repo("models/approach3d-mlp")).expect("loads");
    let out = t.path().join("tandem");
    let cfg = TandemConfig {
        max_epochs: 120,
        ..TandemConfig::default()
    };
    let train = || {
        model::train_tandem_3d(
            &data,
            &mlp,
            &ens,
            "approach3d-surrogate",
            &out,
            &cfg,
            "test",
            &|_, _| {},
        )
    };
    let tandem = train().expect("trains");
    assert_eq!(tandem.meta.split, mlp.meta.split, "the inverse MLP's split");
    assert!(tandem.trained_through(&ens));
    let again = train().expect_err("the directory holds one");
    assert!(again.to_string().contains("out"), "{again}");
    let reloaded = Tandem3d::load(&out).expect("reloads");

    // Every held-out question: both networks' answers scored by the surrogate.
    let fingers = ens.members[0].meta.fingers_3d.clone().expect("fingers");
    let (_, samples) = read_dataset(&data).expect("reads");
    let forward = ens.schema().clone();
    let names: Vec<&str> = reloaded
        .meta
        .schema
        .outputs
        .iter()
        .map(|c| c.name.as_str())
        .collect();
    let (mut tandem_misses, mut mlp_misses) = (Vec::new(), Vec::new());
    for index in &mlp.meta.split.test {
        let s = samples
            .iter()
            .find(|s| s.index == *index)
            .expect("held out");
        let (Some((inputs, _)), Some((row, desired))) =
            (mlp.meta.schema.row_of(s), forward.row_of(s))
        else {
            continue;
        };
        let desired = [desired[0], desired[1], desired[2]];
        let answered = [reloaded.answer(&inputs), {
            mlp.forward_physical(std::slice::from_ref(&inputs), &burn::tensor::Device::flex())
                .remove(0)
        }];
        for (k, values) in answered.iter().enumerate() {
            let mut row = row.clone();
            for (name, v) in names.iter().zip(values) {
                let col = forward
                    .inputs
                    .iter()
                    .position(|c| c.name == *name)
                    .expect("col");
                row[col] = *v;
                if k == 0 {
                    let [lo, hi] = ens.members[0].meta.input_ranges[*name];
                    assert!(
                        *v >= lo - 1e-9 && *v <= hi + 1e-9,
                        "{name} = {v} outside [{lo}, {hi}]"
                    );
                }
            }
            let m: Vec<f64> = ens.predict_outputs(&[row])[0].iter().map(|o| o.0).collect();
            let miss = relative_miss(&m, &desired);
            if k == 0 {
                tandem_misses.push(miss);
            } else {
                mlp_misses.push(miss);
            }
        }
    }
    assert!(
        tandem_misses.len() > 100,
        "{} held-out",
        tandem_misses.len()
    );
    let (tm, mm) = (median(tandem_misses), median(mlp_misses));
    eprintln!("held-out surrogate miss: tandem {tm:.3}, inverse MLP {mm:.3}");
    assert!(
        (tm - reloaded.meta.test_median_surrogate_miss).abs() < 0.01,
        "recomputed {tm} against the meta's {}",
        reloaded.meta.test_median_surrogate_miss
    );
    assert!(
        tm < 0.5 * mm,
        "tandem surrogate miss {tm} against the inverse MLP's {mm}"
    );

    // One answer, proven by one 3D run of the asked preshape.
    let target = samples
        .iter()
        .find(|s| s.index == mlp.meta.split.test[1])
        .expect("held out");
    let scene = target.scene_3d.as_ref().expect("3D");
    let q = ApproachQuery3d {
        desired: target.result_3d.as_ref().expect("ran").mean_moment,
        object: scene.object.clone().expect("cube"),
        distal_bend_deg: 55.0,
    };
    let prove = Prove3dConfig::at(0.01, 1.0, 0.1);
    let a = answer_tandem_approach_3d(&ens, &reloaded, &fingers, &q, &prove).expect("answers");
    assert_eq!(a.proofs.len(), 1);
    let p = &a.proofs[0];
    assert_eq!(p.source, "tandem");
    let spec = p
        .sample
        .scene_3d
        .as_ref()
        .expect("the tandem's hand is built");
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
        .and_then(|r| model::Miss3d::of(r.mean_moment, q.desired));
    assert_eq!(p.miss, own);

    // The other map's surrogate, or a tandem trained through another surrogate: refused.
    let preshape = Ensemble::load(&repo("models/preshape3d-surrogate")).expect("loads");
    let preshape_fingers = preshape.members[0]
        .meta
        .fingers_3d
        .clone()
        .expect("fingers");
    let palm = scene.hand.as_ref().expect("hand").palm.clone();
    let pq = Query3d {
        desired: q.desired,
        object: q.object.clone(),
        palm,
    };
    let e = answer_tandem_3d(&preshape, &reloaded, &preshape_fingers, &pq, &prove)
        .expect_err("the approach map's tandem");
    assert!(e.to_string().contains("tandem"), "{e}");
    let other = t.path().join("other-surrogate");
    let retrained = model::train_ensemble(
        &data,
        &other,
        1,
        &model::TrainConfig {
            target: model::Target::MeanMoment,
            max_epochs: 5,
            ..model::TrainConfig::default()
        },
        "test",
        &|_, _| {},
    )
    .expect("trains");
    let e = answer_tandem_approach_3d(&retrained, &reloaded, &fingers, &q, &prove)
        .expect_err("another surrogate");
    assert!(e.to_string().contains("tandem"), "{e}");
}
