//! `preshape evaluate --model CHECKPOINT_DIR --data DIR [--out DIR]`: re-simulate the model's
//! answers for held-out targets and compare desired with actual moments.

use anyhow::Result;
use controller::model::{self, EvalOptions};
use indicatif::{ProgressBar, ProgressStyle};
use sim::scene::Preset;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Checkpoint directory.
    #[arg(long)]
    model: PathBuf,
    /// Dataset: the model's own (its test split is used) or another of the same map (all of
    /// its usable samples are used).
    #[arg(long)]
    data: PathBuf,
    /// Where to write evaluation.json and desired_vs_actual.png.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Evaluate only the first N held-out targets.
    #[arg(long)]
    limit: Option<usize>,
    /// Re-simulate at this preset instead of the dataset's.
    #[arg(long, value_parser = super::simulate::parse_preset)]
    preset: Option<Preset>,
}

pub fn run(a: Args) -> Result<()> {
    let opts = EvalOptions {
        model: a.model,
        data: a.data,
        out: a.out,
        limit: a.limit,
        preset: a.preset,
    };
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} answers re-simulated, eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let e = model::evaluate(&opts, &|done, total| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    })?;
    bar.finish_and_clear();
    println!("{}", serde_json::to_string_pretty(&e.summary)?);
    Ok(())
}
