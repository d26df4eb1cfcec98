//! `preshape study placement`: 3D scenes run unchanged on grids shifted under them by shares
//! of a cell, at every cell of a ladder (sim/src/placement_study.rs says what it measures).

use super::{read_scenes, run_3d, Placed, TANK_SCENES};
use anyhow::{Context, Result};
use sim::scene;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct PlacementArgs {
    /// 3D scene JSON files, comma separated. Default: the two examples over the cube.
    #[arg(long, value_delimiter = ',')]
    scenes: Option<Vec<PathBuf>>,
    /// Cell sizes (m). Default 0.005,0.004,0.0035,0.003.
    #[arg(long, value_delimiter = ',')]
    spacings: Option<Vec<f64>>,
    /// The grid's shifts under the scene, shares of a cell along the diagonal in [0, 1); 0 (the
    /// grid every product run uses) is always run. Default 0.25,0.5,0.75.
    #[arg(long, value_delimiter = ',')]
    shifts: Option<Vec<f64>>,
    /// The direction of the shifts: `diagonal` (along (1, 1, 1), the default), or one axis,
    /// `x`, `y` or `z`, to see which of the scene's alignments the moment feels.
    #[arg(long, default_value = "diagonal")]
    along: String,
    /// The CFL number. Default 0.5.
    #[arg(long, default_value_t = 0.5)]
    cfl: f64,
    /// Directory for placement.md and placement.json; without it the tables are printed.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Directory that keeps each run as it ends (as `study convergence --runs` does, the shift
    /// named `g<shift>`), so that an interrupted study resumes.
    #[arg(long)]
    runs: Option<PathBuf>,
}

pub fn placement(a: PlacementArgs) -> Result<()> {
    let scenes = match &a.scenes {
        Some(paths) => read_scenes(paths)?,
        None => TANK_SCENES
            .iter()
            .map(|(n, j)| (n.to_string(), j.to_string()))
            .collect(),
    };
    let spacings = a
        .spacings
        .clone()
        .unwrap_or_else(|| vec![0.005, 0.004, 0.0035, 0.003]);
    if let Some(bad) = spacings.iter().find(|h| !(h.is_finite() && **h > 0.0)) {
        anyhow::bail!("--spacings: {bad} is not a positive number");
    }
    let mut shifts = vec![0.0];
    for s in a.shifts.clone().unwrap_or_else(|| vec![0.25, 0.5, 0.75]) {
        if !(0.0..1.0).contains(&s) {
            anyhow::bail!("--shifts: {s} is not a share of a cell in [0, 1)");
        }
        if !shifts.contains(&s) {
            shifts.push(s);
        }
    }
    let direction: [f64; 3] = match a.along.as_str() {
        "diagonal" => [1.0; 3],
        "x" => [1.0, 0.0, 0.0],
        "y" => [0.0, 1.0, 0.0],
        "z" => [0.0, 0.0, 1.0],
        other => anyhow::bail!("--along: {other} is not diagonal, x, y or z"),
    };
    let shift_of = |s: f64| direction.map(|d| d * s);
    if !(a.cfl.is_finite() && a.cfl > 0.0) {
        anyhow::bail!("--cfl: {} is not a positive number", a.cfl);
    }
    let mut reports = Vec::new();
    for (name, json) in &scenes {
        if scene::dimension_of(json) != Some(3) {
            anyhow::bail!(
                "--scenes: {name} is not a 3D scene; the placement study is for 3D scenes"
            );
        }
        let spec = scene::parse_spec3d(json).with_context(|| format!("scene {name}"))?;
        let mut runs = Vec::new();
        let mut axis = None;
        for &h in &spacings {
            for &s in &shifts {
                let kept = run_3d(
                    name,
                    &spec,
                    (h, a.cfl, Placed::Grid(shift_of(s))),
                    a.runs.as_deref(),
                )
                .with_context(|| format!("{name} at {h} m, the grid shifted by {s}"))?;
                let mm = kept.mean_moment;
                let k = *axis.get_or_insert_with(|| {
                    (0..3)
                        .max_by(|p, q| mm[*p].abs().total_cmp(&mm[*q].abs()))
                        .unwrap_or(2)
                });
                let c = &kept.components[k];
                eprintln!(
                    "{name}: cell {h} m, grid shifted by {s}: {:.4} mN m (cross-check {}; \
                     force {}), {:.1} s wall",
                    1e3 * mm[k],
                    kept.surface_mean_moment
                        .map_or("not kept".to_string(), |m| format!("{:.4}", 1e3 * m[k])),
                    kept.mean_force.map_or("not kept".to_string(), |f| format!(
                        "{:.3} {:.3} {:.3} mN",
                        1e3 * f[0],
                        1e3 * f[1],
                        1e3 * f[2]
                    )),
                    c.wall_time_s
                );
                runs.push(sim::placement_study::PlacementRun {
                    spacing: h,
                    shift: s,
                    cells: c.cells as u64,
                    steps: c.steps,
                    moment: 1e3 * mm[k],
                    surface_moment: kept.surface_mean_moment.map(|m| 1e3 * m[k]),
                    moment_end: c.moment_end,
                    sim_time_s: c.sim_time_s,
                    wall_time_s: c.wall_time_s,
                });
            }
        }
        let along = match a.along.as_str() {
            "diagonal" => String::new(),
            axis => format!(", shifted along {axis}"),
        };
        let label = format!("{name} (M_{}{along})", ["x", "y", "z"][axis.unwrap_or(2)]);
        reports.push(sim::placement_study::PlacementReport::new(
            &label, "mN m", a.cfl, runs,
        ));
    }
    let mut md = String::from(
        "## Where the scene falls on the grid\n\n`preshape study placement`: each scene run \
         unchanged on grids shifted under it along the diagonal (the object and the hand keep \
         their places in the tank), at every cell. sim/src/placement_study.rs says what the \
         spread means.\n\n",
    );
    for r in &reports {
        md += &r.to_markdown();
        md += "\n";
    }
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("--out: cannot create {}", dir.display()))?;
        std::fs::write(dir.join("placement.md"), &md)?;
        std::fs::write(
            dir.join("placement.json"),
            serde_json::to_string_pretty(&reports)?,
        )?;
    }
    println!("{md}");
    Ok(())
}
