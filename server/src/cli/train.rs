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
    /// What the desired moment means: mean_moment_z (the default), moment_z or
    /// angular_impulse_z; a 3D dataset's surrogate learns mean_moment, the mean moment vector,
    /// its default.
    #[arg(long, value_parser = parse_target)]
    target: Option<Target>,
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
    /// Share of the training rows to use (the validation and test rows stay the same): runs at
    /// several shares give a learning curve.
    #[arg(long, default_value_t = TrainConfig::default().train_share)]
    train_share: f64,
    /// Train the forward surrogate ensemble (moment and force from the hand and object)
    /// instead of the inverse map; --out then holds one checkpoint per member.
    #[arg(long)]
    surrogate: bool,
    /// Ensemble members of the surrogate (seeds seed, seed + 1, ...).
    #[arg(long, default_value_t = 5)]
    members: usize,
    /// Train a tandem inverse through the frozen surrogate given by --through, on the split
    /// of the inverse model given by --inverse.
    #[arg(long, requires_all = ["through", "inverse"], conflicts_with = "surrogate")]
    tandem: bool,
    /// The forward surrogate ensemble a tandem is trained through.
    #[arg(long)]
    through: Option<PathBuf>,
    /// The inverse checkpoint whose dataset split a tandem shares.
    #[arg(long)]
    inverse: Option<PathBuf>,
}

fn parse_activation(s: &str) -> Result<Activation, String> {
    Activation::parse(s)
        .ok_or_else(|| format!("unknown activation '{s}'; expected relu, gelu, silu or tanh"))
}

fn parse_target(s: &str) -> Result<Target, String> {
    Target::parse(s).ok_or_else(|| {
        format!("unknown target '{s}'; expected mean_moment_z, moment_z, angular_impulse_z or mean_moment (3D)")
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
        target: a.target.unwrap_or_else(|| {
            let volumetric =
                controller::dataset::Manifest::read(&a.data).is_ok_and(|m| m.ranges_3d.is_some());
            if volumetric {
                Target::MeanMoment
            } else {
                Target::MeanMomentZ
            }
        }),
        train_share: a.train_share,
        ..TrainConfig::default()
    };
    if let (true, Some(through), Some(inverse)) = (a.tandem, &a.through, &a.inverse) {
        let ens = model::Ensemble::load(through)?;
        let inverse = model::Checkpoint::load(inverse)?;
        let cfg = model::TandemConfig {
            hidden: config.hidden.clone(),
            activation: config.activation,
            learning_rate: config.learning_rate,
            batch_size: config.batch_size,
            seed: config.seed,
            ..model::TandemConfig::default()
        };
        let name = through
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let command = std::env::args().collect::<Vec<_>>().join(" ");
        let progress = |r: &model::EpochRecord, max: usize| {
            eprint!(
                "\repoch {}/{max} train {:.4} validation {:.4}   ",
                r.epoch, r.train_loss, r.validation_loss
            );
        };
        // (epochs, best epoch, held-out surrogate miss median and p95 and its unit, seconds)
        let (epochs, best, median, p95, unit, seconds) = if inverse.meta.fingers_3d.is_some() {
            let t = model::train_tandem_3d(
                &a.data, &inverse, &ens, &name, &a.out, &cfg, &command, &progress,
            )?;
            let m = t.meta;
            let (median, p95) = (m.test_median_surrogate_miss, m.test_p95_surrogate_miss);
            (
                m.curve.len(),
                m.best_epoch,
                median,
                p95,
                "relative",
                m.training_wall_time_s,
            )
        } else {
            let t = model::train_tandem(
                &a.data, &inverse, &ens, &name, &a.out, &cfg, &command, &progress,
            )?;
            let m = t.meta;
            let (median, p95) = (m.test_median_surrogate_miss, m.test_p95_surrogate_miss);
            (
                m.curve.len(),
                m.best_epoch,
                median,
                p95,
                "N m/m",
                m.training_wall_time_s,
            )
        };
        eprintln!();
        eprintln!(
            "{}: {epochs} epochs, best {best}, held-out surrogate miss median {median:.4} / p95 {p95:.4} ({unit}), {seconds:.1} s",
            a.out.display(),
        );
        return Ok(());
    }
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
            let t = &m.meta.test_metrics;
            // A 2D surrogate's moment RMSE; a 3D one's R2 per component of the moment vector.
            let fit = match t.rmse.get("moment") {
                Some(rmse) => format!("moment RMSE {rmse:.4} N m/m"),
                None => {
                    t.r2.iter()
                        .map(|(c, r2)| format!("{c} R2 {r2:.3}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                }
            };
            eprintln!(
                "{}/{name}: {} epochs, best {}, test loss {:.4}, {fit}",
                a.out.display(),
                m.meta.curve.len(),
                m.meta.best_epoch,
                t.loss,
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
