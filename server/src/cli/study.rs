//! `preshape study accuracy [--scene FILE] [--out DIR]`: what accuracy costs in time.

use anyhow::{Context, Result};
use sim::scene::{self, Method, Preset};
use std::path::PathBuf;

#[derive(clap::Subcommand)]
pub enum Study {
    /// Run a scene at a ladder of spacings and time-step factors; report wall time against the
    /// error of the moment relative to the finest run.
    Accuracy(AccuracyArgs),
    /// Run grid scenes at every pair of a cell ladder and a CFL ladder: the observed orders in
    /// space and in time, a Richardson estimate of the converged mean moment with its
    /// uncertainty, and every run's and preset's error against it.
    Convergence(ConvergenceArgs),
}

#[derive(clap::Args)]
pub struct ConvergenceArgs {
    /// Scene JSON files, comma separated (run with the grid method). Default: the four study
    /// scenes of `examples/scenes/` (two dataset samples and two asymmetric pinches).
    #[arg(long, value_delimiter = ',')]
    scenes: Option<Vec<PathBuf>>,
    /// Cell sizes (m), at least three. Default 0.01,0.007,0.005,0.0035,0.0025,0.0018.
    #[arg(long, value_delimiter = ',')]
    spacings: Option<Vec<f64>>,
    /// CFL numbers, at least three. Default 0.5,0.25,0.125.
    #[arg(long, value_delimiter = ',')]
    cfls: Option<Vec<f64>>,
    /// Sub-cell placements: at every cell the scene is also run with its hand moved along the
    /// diagonal by these shares of a cell (each strictly between 0 and 1) and by a whole cell,
    /// at the largest CFL number, each placement less its share of the whole cell's change
    /// (the grid centres a cell on the object, so moving the whole scene changes nothing since
    /// 0.4.3); the estimate averages over them and each preset's error is its worst
    /// placement's. Default 0.25,0.5,0.75; `--offsets none` for the two-way study alone.
    #[arg(long, value_delimiter = ',', value_parser = parse_offset)]
    offsets: Option<Vec<Option<f64>>>,
    /// Directory for convergence.md, convergence.csv, convergence.json and one PNG per scene;
    /// without it the tables are printed.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// The two-way study's default scenes: `(name, JSON)`.
const CONVERGENCE_SCENES: [(&str, &str); 4] = [
    (
        "asymmetric_pinch",
        include_str!("../../../examples/scenes/study_asymmetric_pinch.json"),
    ),
    ("unequal_finger_speeds", DEFAULT_SCENE),
    (
        "preshape_sample_0",
        include_str!("../../../examples/scenes/study_preshape_sample_0.json"),
    ),
    (
        "approach_sample_2",
        include_str!("../../../examples/scenes/study_approach_sample_2.json"),
    ),
];

fn convergence(a: ConvergenceArgs) -> Result<()> {
    let scenes: Vec<(String, String)> = match &a.scenes {
        Some(paths) => paths
            .iter()
            .map(|p| {
                let name = p
                    .file_stem()
                    .map_or("scene".to_string(), |s| s.to_string_lossy().into_owned());
                std::fs::read_to_string(p)
                    .with_context(|| format!("--scenes: cannot read {}", p.display()))
                    .map(|json| (name, json))
            })
            .collect::<Result<_>>()?,
        None => CONVERGENCE_SCENES
            .iter()
            .map(|(n, j)| (n.to_string(), j.to_string()))
            .collect(),
    };
    let spacings = a
        .spacings
        .clone()
        .unwrap_or_else(|| vec![0.01, 0.007, 0.005, 0.0035, 0.0025, 0.0018]);
    let cfls = a.cfls.clone().unwrap_or_else(|| vec![0.5, 0.25, 0.125]);
    let offsets: Vec<f64> = match &a.offsets {
        Some(list) => list.iter().flatten().copied().collect(),
        None => vec![0.25, 0.5, 0.75],
    };
    let mut reports = Vec::new();
    for (name, json) in &scenes {
        let mut spec = scene::parse_spec(json).with_context(|| format!("scene {name}"))?;
        spec.numerics.method = Method::Grid;
        reports.push(sim::convergence::two_way_study(
            name,
            &spec,
            &spacings,
            &cfls,
            &offsets,
            |msg| eprintln!("{msg}"),
        )?);
    }
    let md = convergence_markdown(&reports);
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("--out: cannot create {}", dir.display()))?;
        std::fs::write(dir.join("convergence.md"), &md)?;
        let csv: String = reports
            .iter()
            .enumerate()
            .map(|(k, r)| {
                let c = r.to_csv();
                if k == 0 {
                    c
                } else {
                    c.lines().skip(1).map(|l| format!("{l}\n")).collect()
                }
            })
            .collect();
        std::fs::write(dir.join("convergence.csv"), csv)?;
        std::fs::write(
            dir.join("convergence.json"),
            serde_json::to_string_pretty(&reports)?,
        )?;
        for r in &reports {
            sim::output::draw_convergence(&dir.join(format!("{}.png", r.scene)), r)
                .map_err(|e| anyhow::anyhow!("drawing {}.png: {e}", r.scene))?;
        }
    }
    println!("{md}");
    Ok(())
}

/// One `--offsets` value: a share of a cell, or `none`.
fn parse_offset(v: &str) -> std::result::Result<Option<f64>, String> {
    if v == "none" {
        return Ok(None);
    }
    v.parse::<f64>()
        .map(Some)
        .map_err(|e| format!("{v:?} is not a number or `none`: {e}"))
}

/// Every scene's table, then each grid preset's largest error against the estimates.
fn convergence_markdown(reports: &[sim::convergence::ConvergenceReport]) -> String {
    let mut md = String::from(
        "## The grid converged in space and time\n\n`preshape study convergence`: every scene at \
         every pair of cell size and CFL number, and at every cell moved within it (when the \
         study has placements), the mean moment extrapolated to dt -> 0 per cell and averaged \
         over the placements, then to h -> 0 over the three finest cells \
         (sim/src/convergence.rs says how the uncertainty is made). Each cell: the mean \
         moment's error against the estimate, the worst over the placements (the estimate's \
         uncertainty), then the end-window `moment_z`'s.\n\n| preset | cell (m) | CFL |",
    );
    for r in reports {
        md += &format!(" {} |", r.scene);
    }
    md += " largest |\n|---|---|---|";
    md += &"---|".repeat(reports.len() + 1);
    md += "\n";
    for p in Preset::ALL {
        let (dx, cfl) = p.settings_for(Method::Grid);
        md += &format!("| `{}` | {dx} | {cfl} |", p.name());
        let mut worst: Option<(f64, f64)> = None;
        for r in reports {
            match (r.error_at(dx, cfl), r.end_error_at(dx, cfl)) {
                (Some((e, u)), Some((end, _))) => {
                    md += &format!(
                        " {:.1}% (+- {:.1}%), {:.1}% |",
                        100.0 * e,
                        100.0 * u,
                        100.0 * end
                    );
                    worst = Some(worst.map_or((e, end), |(w, we)| (w.max(e), we.max(end))));
                }
                _ => md += " (not run) |",
            }
        }
        md += &match worst {
            Some((w, we)) => format!(" {:.1}%, {:.1}% |\n", 100.0 * w, 100.0 * we),
            None => " |\n".to_string(),
        };
    }
    md += "\n";
    for r in reports {
        md += &r.to_markdown();
        md += "\n";
    }
    md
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
    /// The method studied: `sph`, `grid`, or `both` side by side (each on its own ladder,
    /// every run measured against the finest grid run).
    #[arg(long, default_value = "sph", value_parser = ["sph", "grid", "both"])]
    method: String,
    /// Spacings of the ladder (m), comma separated; the finest is the reference. Default: SPH
    /// 0.02,0.014,0.01,0.007,0.005; grid 0.014,0.01,0.007,0.005,0.0035,0.0025,0.0018.
    #[arg(long, value_delimiter = ',')]
    spacings: Option<Vec<f64>>,
    /// Time-step safety factors to try at `--cfl-spacing`. Default: SPH 0.35,0.15; grid 0.25.
    #[arg(long, value_delimiter = ',')]
    cfls: Option<Vec<f64>>,
    /// Spacing of the CFL runs (m). Default: SPH 0.01; grid 0.0035.
    #[arg(long)]
    cfl_spacing: Option<f64>,
}

/// The ladder a method is studied on by default: `(spacings, cfls, cfl spacing)`.
fn default_ladder(method: Method) -> (Vec<f64>, Vec<f64>, f64) {
    match method {
        Method::Sph => (
            vec![0.02, 0.014, 0.01, 0.007, 0.005],
            vec![0.35, 0.15],
            0.01,
        ),
        Method::Grid | Method::Auto => (
            vec![0.014, 0.01, 0.007, 0.005, 0.0035, 0.0025, 0.0018],
            vec![0.25],
            0.0035,
        ),
    }
}

/// The study's default scene.
const DEFAULT_SCENE: &str = include_str!("../../../examples/scenes/unequal_finger_speeds.json");

pub fn run(s: Study) -> Result<()> {
    let a = match s {
        Study::Accuracy(a) => a,
        Study::Convergence(c) => return convergence(c),
    };
    let json = match &a.scene {
        Some(p) => std::fs::read_to_string(p)
            .with_context(|| format!("--scene: cannot read {}", p.display()))?,
        None => DEFAULT_SCENE.to_string(),
    };
    let base = scene::parse_spec(&json)?;
    let methods = match a.method.as_str() {
        "both" => vec![Method::Sph, Method::Grid],
        m => vec![Method::parse(m).context("--method: expected sph, grid or both")?],
    };
    let mut reports = Vec::new();
    for m in &methods {
        let (spacings, cfls, cfl_spacing) = default_ladder(*m);
        let spacings = a.spacings.clone().unwrap_or(spacings);
        let cfls = a.cfls.clone().unwrap_or(cfls);
        let cfl_spacing = a.cfl_spacing.unwrap_or(cfl_spacing);
        if spacings.len() < 2 {
            anyhow::bail!("--spacings: needs at least two spacings");
        }
        if let Some(bad) = spacings
            .iter()
            .chain(&cfls)
            .find(|x| !(x.is_finite() && **x > 0.0))
        {
            anyhow::bail!("--spacings/--cfls: {bad} is not a positive number");
        }
        let mut spec = base.clone();
        spec.numerics.method = *m;
        if *m == Method::Grid {
            // The grid ladder at the grid presets' CFL.
            spec.numerics.cfl = Some(Preset::Fast.settings_for(Method::Grid).1);
        }
        reports.push(sim::study::accuracy_study(
            &spec,
            &spacings,
            &cfls,
            cfl_spacing,
            |msg| eprintln!("{}: {msg}", m.name()),
        )?);
    }
    if methods.len() == 1 {
        let report = &reports[0];
        let md = report.to_markdown();
        if let Some(dir) = &a.out {
            std::fs::create_dir_all(dir)
                .with_context(|| format!("--out: cannot create {}", dir.display()))?;
            std::fs::write(dir.join("accuracy.csv"), report.to_csv())?;
            std::fs::write(dir.join("accuracy.md"), &md)?;
            std::fs::write(
                dir.join("accuracy.json"),
                serde_json::to_string_pretty(report)?,
            )?;
            sim::output::draw_study(&dir.join("accuracy.png"), report)
                .map_err(|e| anyhow::anyhow!("drawing accuracy.png: {e}"))?;
        }
        println!("{md}");
        return Ok(());
    }
    let per_method: Vec<String> = reports
        .iter()
        .zip(&methods)
        .map(|(r, m)| format!("## {}\n\n{}", m.name(), r.to_markdown()))
        .collect();
    let comparison = sim::study::Comparison::new(reports, 1);
    let md = format!(
        "## Both methods against the finest grid run\n\n{}\n{}",
        comparison.to_markdown(),
        per_method.join("\n")
    );
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("--out: cannot create {}", dir.display()))?;
        std::fs::write(dir.join("accuracy.csv"), comparison.to_csv())?;
        std::fs::write(dir.join("accuracy.md"), &md)?;
        std::fs::write(
            dir.join("accuracy.json"),
            serde_json::to_string_pretty(&comparison)?,
        )?;
        sim::output::draw_comparison(&dir.join("accuracy.png"), &comparison)
            .map_err(|e| anyhow::anyhow!("drawing accuracy.png: {e}"))?;
    }
    println!("{md}");
    Ok(())
}
