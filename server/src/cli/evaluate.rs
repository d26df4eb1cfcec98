//! `preshape evaluate --model CHECKPOINT_DIR --data DIR [--out DIR]`: re-simulate the model's
//! answers for held-out targets and compare desired with actual moments.

use anyhow::Result;
use controller::model::{self, EvalOptions, Mode, RefineConfig, Resolution, Truth};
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
    /// Evaluate only the held-out targets with these sample indices (comma separated; the
    /// rows' `index`), after `--limit`.
    #[arg(long, value_delimiter = ',')]
    only: Vec<usize>,
    /// Re-simulate at this preset instead of the dataset's.
    #[arg(long, value_parser = super::simulate::parse_preset)]
    preset: Option<Preset>,
    /// Modes to compare on the same targets: mlp, tandem, search, search+refine (comma
    /// separated).
    #[arg(long, value_delimiter = ',', default_value = "mlp", value_parser = parse_mode)]
    modes: Vec<Mode>,
    /// Forward surrogate ensemble directory (needed by every mode but mlp).
    #[arg(long)]
    surrogate: Option<PathBuf>,
    /// On a 3D dataset: a 3D inverse MLP of the same map, whose answers to the same targets
    /// are run once at the proof's cell (and at `--truth-spacing`) beside the search's.
    #[arg(long)]
    inverse: Option<PathBuf>,
    /// Tandem inverse directory (needed by tandem; search seeds from it when given). On a 3D
    /// dataset: a 3D tandem of the same map, whose answers are run as `--inverse`'s.
    #[arg(long)]
    tandem: Option<PathBuf>,
    /// Candidates simulated per query in the search modes.
    #[arg(long, default_value_t = 2)]
    k: usize,
    /// Wall-time budget of the refinement in search+refine (s); without it the refinement stops
    /// on `--refine-simulations` alone, so answers do not depend on the machine's speed.
    #[arg(long)]
    refine_budget_s: Option<f64>,
    /// Most simulations of the refinement in search+refine.
    #[arg(long, default_value_t = RefineConfig::default().max_simulations)]
    refine_simulations: usize,
    /// Relative miss at which search+refine stops refining.
    #[arg(long, default_value_t = RefineConfig::default().rel_tolerance)]
    refine_tolerance: f64,
    /// Also simulate each chosen answer at this finer cell or spacing (m) and measure it there:
    /// the answers against a finer truth than their proof (e.g. 0.0025, half the grid
    /// `standard` cell).
    #[arg(long)]
    truth_spacing: Option<f64>,
    /// The CFL number of the truth runs (0.5 by default: the grid's moment moves by under 0.3%
    /// from there to 0.125 at 2.5 mm, docs/accuracy/convergence).
    #[arg(long, default_value_t = 0.5, requires = "truth_spacing")]
    truth_cfl: f64,
    /// In search+refine, correct each answer by this finer cell or spacing (m): run the answer
    /// there, aim a second refinement at the desired moment less the difference, and prove the
    /// answer there (two finer runs at most; e.g. 0.0025)
    #[arg(long)]
    correct_spacing: Option<f64>,
    /// The CFL number of the correction's runs.
    #[arg(long, default_value_t = 0.5, requires = "correct_spacing")]
    correct_cfl: f64,
    /// On a 3D dataset: how the refinement goes on at `--correct-spacing`: `newton` (Newton
    /// steps at that cell, the service's) or `reaim` (the dataset's cell's Newton steps re-aimed
    /// by the two cells' offset; since 0.4.17)
    #[arg(long, default_value = "newton", value_parser = parse_finer_steps, requires = "correct_spacing")]
    finer_steps: model::FinerSteps,
}

fn parse_finer_steps(s: &str) -> Result<model::FinerSteps, String> {
    match s {
        "newton" => Ok(model::FinerSteps::Newton),
        "reaim" => Ok(model::FinerSteps::Reaim),
        _ => Err(format!(
            "unknown finer steps '{s}'; expected newton or reaim"
        )),
    }
}

fn parse_mode(s: &str) -> Result<Mode, String> {
    Mode::parse(s)
        .ok_or_else(|| format!("unknown mode '{s}'; expected mlp, tandem, search or search+refine"))
}

/// A 3D dataset (since 0.4.10): `--model` is the 3D surrogate ensemble, the answers are
/// searched and proven in 3D, `--correct-spacing` proves them at a finer cell (the
/// refinement continued there from the dataset's cell's Jacobian), `--truth-spacing` checks
/// them at a cell finer than the proof's.
fn run_3d(a: Args) -> Result<()> {
    // Each row is appended to DIR/rows.jsonl as it is done, so that a long evaluation that is
    // stopped keeps what it measured (`--only` then runs the rest).
    let rows_file = a.out.as_ref().map(|dir| dir.join("rows.jsonl"));
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)?;
    }
    let on_row = |row: &model::Eval3dRow| {
        let Some(path) = &rows_file else { return };
        let line = serde_json::to_string(row).unwrap_or_default();
        let written = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .and_then(|mut f| std::io::Write::write_all(&mut f, format!("{line}\n").as_bytes()));
        if let Err(e) = written {
            eprintln!("{}: {e}", path.display());
        }
    };
    let e = model::evaluate_3d(
        &a.model,
        (a.inverse.as_deref(), a.tandem.as_deref()),
        &a.data,
        a.limit,
        &a.only,
        (a.correct_spacing, a.finer_steps),
        a.truth_spacing,
        &model::SearchConfig::default(),
        &on_row,
    )?;
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)?;
        std::fs::write(
            dir.join("evaluation.json"),
            serde_json::to_string_pretty(&e)?,
        )?;
    }
    let brief = serde_json::json!({
        "targets": e.targets,
        "search_spacing": e.search_spacing,
        "proof_spacing": e.proof_spacing,
        "proof": e.proof,
        "truth_spacing": e.truth_spacing,
        "truth": e.truth,
        "median_wall_time_s": e.median_wall_time_s,
        "mlp_proof": e.mlp_proof,
        "mlp_truth": e.mlp_truth,
        "tandem_proof": e.tandem_proof,
        "tandem_truth": e.tandem_truth,
    });
    println!("{}", serde_json::to_string_pretty(&brief)?);
    Ok(())
}

pub fn run(a: Args) -> Result<()> {
    let volumetric = controller::dataset::Manifest::read(&a.data)
        .map(|m| m.ranges_3d.is_some())
        .unwrap_or(false);
    if volumetric {
        return run_3d(a);
    }
    let opts = EvalOptions {
        model: a.model,
        data: a.data,
        out: a.out,
        limit: a.limit,
        only: a.only,
        preset: a.preset,
        modes: a.modes,
        surrogate: a.surrogate,
        tandem: a.tandem,
        k: a.k,
        refine: RefineConfig {
            budget_s: a.refine_budget_s,
            max_simulations: a.refine_simulations,
            rel_tolerance: a.refine_tolerance,
            ..RefineConfig::default()
        },
        truth: a.truth_spacing.map(|spacing| Truth {
            spacing,
            cfl: a.truth_cfl,
        }),
        correct: a.correct_spacing.map(|spacing| Resolution {
            spacing,
            cfl: a.correct_cfl,
        }),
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
    if e.modes.len() == 1 {
        println!("{}", serde_json::to_string_pretty(&e.modes[0].summary)?);
    } else {
        let summaries: Vec<_> = e.modes.iter().map(|m| &m.summary).collect();
        println!("{}", serde_json::to_string_pretty(&summaries)?);
    }
    Ok(())
}
