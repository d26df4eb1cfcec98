//! `preshape train --data DIR --out CHECKPOINT_DIR`: fit one map's MLP; rerunning the same
//! command after an interruption resumes from the last finished epoch.

use anyhow::Result;
use controller::model::{self, Activation, Target, TrainConfig, TrainOptions, TrainOutcome};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Dataset directory (its manifest says which map to train).
    #[arg(long)]
    data: PathBuf,
    /// Checkpoint directory to create (or to resume in).
    #[arg(long)]
    out: PathBuf,
    /// Hidden layer widths, comma separated (their count is the depth).
    #[arg(long, value_delimiter = ',', default_value = "64,64,64")]
    hidden: Vec<usize>,
    /// relu, gelu, silu or tanh.
    #[arg(long, default_value = "tanh", value_parser = parse_activation)]
    activation: Activation,
    /// What the desired moment means: mean_moment_z, moment_z or angular_impulse_z.
    #[arg(long, default_value = "mean_moment_z", value_parser = parse_target)]
    target: Target,
    #[arg(long, default_value_t = TrainConfig::default().learning_rate)]
    learning_rate: f64,
    #[arg(long, default_value_t = TrainConfig::default().batch_size)]
    batch_size: usize,
    #[arg(long, default_value_t = TrainConfig::default().max_epochs)]
    max_epochs: usize,
    /// Early stopping: epochs without a better validation loss.
    #[arg(long, default_value_t = TrainConfig::default().patience)]
    patience: usize,
    #[arg(long, default_value_t = TrainConfig::default().weight_decay)]
    weight_decay: f64,
    #[arg(long, default_value_t = TrainConfig::default().seed)]
    seed: u64,
    /// Train the forward surrogate ensemble (moment and force from the hand and object)
    /// instead of the inverse map; --out then holds one checkpoint per member.
    #[arg(long)]
    surrogate: bool,
    /// Ensemble members of the surrogate (seeds seed, seed + 1, ...).
    #[arg(long, default_value_t = 5)]
    members: usize,
}

fn parse_activation(s: &str) -> Result<Activation, String> {
    Activation::parse(s)
        .ok_or_else(|| format!("unknown activation '{s}'; expected relu, gelu, silu or tanh"))
}

fn parse_target(s: &str) -> Result<Target, String> {
    Target::parse(s).ok_or_else(|| {
        format!("unknown target '{s}'; expected mean_moment_z, moment_z or angular_impulse_z")
    })
}

pub fn run(a: Args) -> Result<()> {
    let config = TrainConfig {
        hidden: a.hidden,
        activation: a.activation,
        learning_rate: a.learning_rate,
        batch_size: a.batch_size,
        max_epochs: a.max_epochs,
        patience: a.patience,
        weight_decay: a.weight_decay,
        seed: a.seed,
        target: a.target,
        ..TrainConfig::default()
    };
    if a.surrogate {
        let command = std::env::args().collect::<Vec<_>>().join(" ");
        let e = model::train_ensemble(&a.data, &a.out, a.members, &config, &command, &|r, max| {
            eprint!(
                "\repoch {}/{max} train {:.4} validation {:.4}   ",
                r.epoch, r.train_loss, r.validation_loss
            );
        })?;
        eprintln!();
        for (name, m) in e.meta.members.iter().zip(&e.members) {
            eprintln!(
                "{}/{name}: {} epochs, best {}, test loss {:.4}, moment RMSE {:.4} N m/m",
                a.out.display(),
                m.meta.curve.len(),
                m.meta.best_epoch,
                m.meta.test_metrics.loss,
                m.meta
                    .test_metrics
                    .rmse
                    .get("moment")
                    .copied()
                    .unwrap_or(f64::NAN)
            );
        }
        return Ok(());
    }
    let opts = TrainOptions {
        data: a.data,
        out: a.out.clone(),
        config,
        command: std::env::args().collect::<Vec<_>>().join(" "),
        stop_after_epochs: None,
        cancel: None,
    };
    let bar = ProgressBar::new(opts.config.max_epochs as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} epoch {pos}/{len} {msg} ({elapsed})")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let outcome = model::train(&opts, &|r, _| {
        bar.set_position(r.epoch as u64);
        bar.set_message(format!(
            "train {:.4} validation {:.4} lr {:.1e}",
            r.train_loss, r.validation_loss, r.learning_rate
        ));
    })?;
    bar.finish_and_clear();
    match outcome {
        TrainOutcome::Finished(meta) => {
            let rmse: Vec<String> = meta
                .test_metrics
                .rmse
                .iter()
                .map(|(k, v)| format!("{k} {v:.3}"))
                .collect();
            eprintln!(
                "{}: {} epochs ({}), best epoch {}, test loss {:.4}, test RMSE {}; {:.1} s",
                a.out.display(),
                meta.curve.len(),
                meta.stop_reason,
                meta.best_epoch,
                meta.test_metrics.loss,
                rmse.join(", "),
                meta.training_wall_time_s
            );
        }
        TrainOutcome::Interrupted { epochs_done } => {
            eprintln!("interrupted after epoch {epochs_done}; rerun the same command to resume");
        }
    }
    Ok(())
}
