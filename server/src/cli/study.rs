//! `preshape study accuracy [--scene FILE] [--out DIR]`: what accuracy costs in time.

use anyhow::{Context, Result};
use sim::scene;
use std::path::PathBuf;

#[derive(clap::Subcommand)]
pub enum Study {
    /// Run a scene at a ladder of spacings and time-step factors; report wall time against the
    /// error of the moment relative to the finest run.
    Accuracy(AccuracyArgs),
}

#[derive(clap::Args)]
pub struct AccuracyArgs {
    /// Scene JSON; default the unequal-finger-speed pinch (an example whose moment is not zero
    /// by symmetry).
    #[arg(long)]
    scene: Option<PathBuf>,
    /// Directory for accuracy.csv, accuracy.md and accuracy.png; without it the table is printed.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Spacings of the ladder (m), comma separated; the finest is the reference.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "0.02,0.014,0.01,0.007,0.005"
    )]
    spacings: Vec<f64>,
    /// Time-step safety factors to try at `--cfl-spacing`.
    #[arg(long, value_delimiter = ',', default_value = "0.35,0.15")]
    cfls: Vec<f64>,
    /// Spacing of the CFL runs (m).
    #[arg(long, default_value_t = 0.01)]
    cfl_spacing: f64,
}

/// The study's default scene.
const DEFAULT_SCENE: &str = include_str!("../../../examples/scenes/unequal_finger_speeds.json");

pub fn run(s: Study) -> Result<()> {
    let Study::Accuracy(a) = s;
    if a.spacings.len() < 2 {
        anyhow::bail!("--spacings: needs at least two spacings");
    }
    if let Some(bad) = a
        .spacings
        .iter()
        .chain(&a.cfls)
        .find(|x| !(x.is_finite() && **x > 0.0))
    {
        anyhow::bail!("--spacings/--cfls: {bad} is not a positive number");
    }
    let json = match &a.scene {
        Some(p) => std::fs::read_to_string(p)
            .with_context(|| format!("--scene: cannot read {}", p.display()))?,
        None => DEFAULT_SCENE.to_string(),
    };
    let spec = scene::parse_spec(&json)?;
    let report = sim::study::accuracy_study(&spec, &a.spacings, &a.cfls, a.cfl_spacing, |m| {
        eprintln!("{m}")
    })?;
    let md = report.to_markdown();
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("--out: cannot create {}", dir.display()))?;
        std::fs::write(dir.join("accuracy.csv"), report.to_csv())?;
        std::fs::write(dir.join("accuracy.md"), &md)?;
        std::fs::write(
            dir.join("accuracy.json"),
            serde_json::to_string_pretty(&report)?,
        )?;
        sim::output::draw_study(&dir.join("accuracy.png"), &report)
            .map_err(|e| anyhow::anyhow!("drawing accuracy.png: {e}"))?;
    }
    println!("{md}");
    Ok(())
}
