//! `preshape bench controller`: training throughput (samples per second through forward,
//! backward and Adam), inference latency (one query, and per query in a batch), and the cost
//! of the surrogate-side work of the other modes (a tandem answer, one candidate search,
//! simulations excluded) on this machine. Nothing is asserted; the numbers go to docs/benchmarks.md
//! with the machine.

use anyhow::{Context, Result};
use controller::dataset::read_dataset;
use controller::model::{self, Checkpoint, Query, TrainConfig, TrainOptions};
use std::path::PathBuf;
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    /// Dataset to train and query on.
    #[arg(long, default_value = "datasets/preshape-fast-2000")]
    data: PathBuf,
    /// Epochs of the training measurement.
    #[arg(long, default_value_t = 40)]
    epochs: usize,
    /// Single queries timed.
    #[arg(long, default_value_t = 2000)]
    queries: usize,
    /// Committed surrogate and tandem of the dataset's map (`MAP-surrogate`, `MAP-tandem`),
    /// whose answer and search times are measured when present.
    #[arg(long, default_value = "models")]
    models: PathBuf,
    /// Candidate searches timed.
    #[arg(long, default_value_t = 10)]
    searches: usize,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

/// p50 of a tandem answer and of one candidate search (microseconds and seconds), when the
/// map's surrogate and tandem are in `dir`.
fn surrogate_side(
    dir: &std::path::Path,
    ck: &Checkpoint,
    queries: &[Query],
    searches: usize,
) -> Result<Option<(f64, f64)>> {
    let map = ck.meta.schema.map.name();
    let (sur, tan) = (
        dir.join(format!("{map}-surrogate")),
        dir.join(format!("{map}-tandem")),
    );
    if !sur.is_dir() || !tan.is_dir() {
        return Ok(None);
    }
    let ens = model::Ensemble::load(&sur)?;
    let tandem = model::Tandem::load(&tan)?;
    let hand = &ck.meta.hand;
    let mut tandem_us: Vec<f64> = (0..200)
        .map(|k| {
            let t = Instant::now();
            std::hint::black_box(tandem.answer(&ens, &queries[k % queries.len()], hand)).ok();
            t.elapsed().as_secs_f64() * 1e6
        })
        .collect();
    tandem_us.sort_by(|x, y| x.total_cmp(y));
    let mut search_s: Vec<f64> = (0..searches.max(1))
        .map(|k| {
            let t = Instant::now();
            let cfg = model::SearchConfig::default();
            std::hint::black_box(model::search(
                &ens,
                &queries[k % queries.len()],
                hand,
                &[],
                None,
                &cfg,
            ))
            .ok();
            t.elapsed().as_secs_f64()
        })
        .collect();
    search_s.sort_by(|x, y| x.total_cmp(y));
    Ok(Some((quantile(&tandem_us, 0.5), quantile(&search_s, 0.5))))
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * q).round() as usize]
}

pub fn run(a: Args) -> Result<()> {
    let out = std::env::temp_dir().join(format!("preshape-bench-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let config = TrainConfig {
        max_epochs: a.epochs,
        patience: usize::MAX,
        ..TrainConfig::default()
    };
    let opts = TrainOptions {
        data: a.data.clone(),
        out: out.clone(),
        config: config.clone(),
        command: "preshape bench controller".into(),
        stop_after_epochs: None,
        cancel: None,
    };
    let t0 = Instant::now();
    let outcome = model::train(&opts, &|_, _| {})?;
    let train_s = t0.elapsed().as_secs_f64();
    let model::TrainOutcome::Finished(meta) = outcome else {
        anyhow::bail!("training did not finish");
    };
    let rows = meta.split.train.len();
    let samples_per_s = (rows * a.epochs) as f64 / train_s;

    let ck = Checkpoint::load(&out).context("loading the benchmark checkpoint")?;
    let (_, samples) = read_dataset(&a.data)?;
    let queries: Vec<Query> = samples
        .iter()
        .filter(|s| s.usable)
        .filter_map(|s| ck.meta.schema.query_of(s))
        .collect();
    anyhow::ensure!(!queries.is_empty(), "--data: no usable sample to query");
    let mut lat: Vec<f64> = (0..a.queries)
        .map(|k| {
            let q = &queries[k % queries.len()];
            let t = Instant::now();
            let p = ck.predict(q);
            let us = t.elapsed().as_secs_f64() * 1e6;
            std::hint::black_box(p).ok();
            us
        })
        .collect();
    lat.sort_by(|x, y| x.total_cmp(y));
    let batch: Vec<Query> = (0..1024)
        .map(|k| queries[k % queries.len()].clone())
        .collect();
    let t = Instant::now();
    let answers = ck.predict_batch(&batch);
    let batch_us = t.elapsed().as_secs_f64() * 1e6 / batch.len() as f64;
    std::hint::black_box(answers);
    let _ = std::fs::remove_dir_all(&out);
    let side = surrogate_side(&a.models, &ck, &queries, a.searches)?;

    let report = serde_json::json!({
        "threads": rayon::current_num_threads(),
        "model": { "hidden": config.hidden, "activation": config.activation, "parameters": ck.model.flat_parameters().len() },
        "training": { "rows": rows, "epochs": a.epochs, "batch_size": config.batch_size, "wall_time_s": train_s, "samples_per_s": samples_per_s },
        "inference": { "single_p50_us": quantile(&lat, 0.5), "single_p99_us": quantile(&lat, 0.99), "single_mean_us": lat.iter().sum::<f64>() / lat.len() as f64, "batch_1024_per_query_us": batch_us },
        "tandem_answer_p50_us": side.map(|s| s.0),
        "search_p50_s": side.map(|s| s.1),
    });
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        println!(
            "training: {rows} rows x {} epochs in {train_s:.2} s = {samples_per_s:.0} samples/s (batch {})",
            a.epochs, config.batch_size
        );
        println!(
            "inference: single query p50 {:.1} us, p99 {:.1} us; batch of 1024 {:.2} us per query",
            quantile(&lat, 0.5),
            quantile(&lat, 0.99),
            batch_us
        );
        if let Some((tandem_us, search_s)) = side {
            let cfg = model::SearchConfig::default();
            println!(
                "surrogate side: tandem answer p50 {tandem_us:.0} us; candidate search ({} starts x {} steps, 5 members) p50 {search_s:.2} s",
                cfg.starts, cfg.steps
            );
        }
    }
    Ok(())
}
