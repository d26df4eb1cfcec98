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
    /// Run 3D scenes in tanks grown by margins on every side (the object and the hand moved
    /// with the tank's centre): how much the walls move the mean moment, extrapolated to an
    /// unbounded tank, and the smallest tank within a tolerance of it.
    Tank(TankArgs),
    /// Run 3D scenes unchanged on grids shifted under them by shares of a cell, at every cell
    /// of a ladder: how much the moment depends on where the scene falls on the grid, and the
    /// shifts' mean extrapolated beside the unshifted runs.
    Placement(placement::PlacementArgs),
}

mod placement;

#[derive(clap::Args)]
pub struct TankArgs {
    /// 3D scene JSON files, comma separated. Default: the two examples over the cube.
    #[arg(long, value_delimiter = ',')]
    scenes: Option<Vec<PathBuf>>,
    /// Margins (m) added on every side of each scene's tank, at least three; negative shrinks
    /// it. Default -0.04,0,0.1,0.2,0.3 (tanks of 0.52 to 1.2 m around the examples' cube).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    margins: Option<Vec<f64>>,
    /// The cell (m). Default 0.01.
    #[arg(long, default_value_t = 0.01)]
    spacing: f64,
    /// The CFL number. Default 0.5.
    #[arg(long, default_value_t = 0.5)]
    cfl: f64,
    /// The tolerance (relative) a tank's moment must be within of the unbounded tank's, with
    /// the estimate's uncertainty added, to be named the smallest sufficient tank.
    #[arg(long, default_value_t = 0.02)]
    tolerance: f64,
    /// Directory for tank.md and tank.json; without it the tables are printed.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Directory that keeps each run as it ends (as `study convergence --runs` does), so that
    /// an interrupted study resumes.
    #[arg(long)]
    runs: Option<PathBuf>,
}

/// The examples over the cube, the tank study's default scenes.
const TANK_SCENES: [(&str, &str); 2] = [
    (
        "cube_pinch_3d",
        include_str!("../../../examples/scenes/cube_pinch_3d.json"),
    ),
    (
        "cube_five_finger_3d",
        include_str!("../../../examples/scenes/cube_five_finger_3d.json"),
    ),
];

fn tank(a: TankArgs) -> Result<()> {
    let scenes = match &a.scenes {
        Some(paths) => read_scenes(paths)?,
        None => TANK_SCENES
            .iter()
            .map(|(n, j)| (n.to_string(), j.to_string()))
            .collect(),
    };
    let margins = a
        .margins
        .clone()
        .unwrap_or_else(|| vec![-0.04, 0.0, 0.1, 0.2, 0.3]);
    if margins.len() < 3 {
        anyhow::bail!("--margins: needs at least three margins");
    }
    if !(a.spacing.is_finite() && a.spacing > 0.0) {
        anyhow::bail!("--spacing: {} is not a positive number", a.spacing);
    }
    let mut reports = Vec::new();
    for (name, json) in &scenes {
        if scene::dimension_of(json) != Some(3) {
            anyhow::bail!("--scenes: {name} is not a 3D scene; the tank study is for 3D scenes");
        }
        let spec = scene::parse_spec3d(json).with_context(|| format!("scene {name}"))?;
        let mut runs = Vec::new();
        let mut axis = None;
        for &m in &margins {
            let grown = sim::tank_study::with_margin(&spec, m);
            let label = format!("{name}_margin{m}");
            let kept = run_3d(
                &label,
                &grown,
                (a.spacing, a.cfl, Placed::Hand(0.0)),
                a.runs.as_deref(),
            )
            .with_context(|| format!("{name} with a margin of {m} m"))?;
            // The component studied: the largest of the first tank's mean moment.
            let mm = kept.mean_moment;
            let k = *axis.get_or_insert_with(|| {
                (0..3)
                    .max_by(|p, q| mm[*p].abs().total_cmp(&mm[*q].abs()))
                    .unwrap_or(2)
            });
            let c = &kept.components[k];
            eprintln!(
                "{name}: margin {m} m, {} cells: {:.4} mN m, {:.1} s wall",
                c.cells,
                1e3 * mm[k],
                c.wall_time_s
            );
            runs.push(sim::tank_study::TankRun {
                margin: m,
                tank: [grown.tank.width, grown.tank.height, grown.tank.depth],
                cells: c.cells as u64,
                moment: 1e3 * mm[k],
                wall_time_s: c.wall_time_s,
            });
        }
        let label = format!("{name} (M_{})", ["x", "y", "z"][axis.unwrap_or(2)]);
        reports.push(
            sim::tank_study::TankReport::new(&label, "mN m", a.spacing, a.cfl, runs)
                .context("--margins: needs at least three margins")?,
        );
    }
    let mut md = String::from(
        "## The tank's walls on the moment\n\n`preshape study tank`: each scene in tanks grown \
         by a margin on every side, the object and the hand moved with the tank's centre, so \
         that only the walls move (the grid centres a cell on the object). \
         sim/src/tank_study.rs says how the unbounded tank's value is estimated.\n\n",
    );
    for r in &reports {
        md += &r.to_markdown();
        md += &match r.smallest_within(a.tolerance) {
            Some(t) => format!(
                "Smallest tank within {:.0}% (with the estimate's uncertainty): {:.2} x {:.2} x \
                 {:.2} m (margin {} m).\n\n",
                100.0 * a.tolerance,
                t.tank[0],
                t.tank[1],
                t.tank[2],
                t.margin
            ),
            None => format!(
                "No tank run is within {:.0}% of the unbounded tank's with the estimate's \
                 uncertainty.\n\n",
                100.0 * a.tolerance
            ),
        };
    }
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("--out: cannot create {}", dir.display()))?;
        std::fs::write(dir.join("tank.md"), &md)?;
        std::fs::write(
            dir.join("tank.json"),
            serde_json::to_string_pretty(&reports)?,
        )?;
    }
    println!("{md}");
    Ok(())
}

/// Reads `--scenes` files as `(file stem, JSON)`.
fn read_scenes(paths: &[PathBuf]) -> Result<Vec<(String, String)>> {
    paths
        .iter()
        .map(|p| {
            let name = p
                .file_stem()
                .map_or("scene".to_string(), |s| s.to_string_lossy().into_owned());
            std::fs::read_to_string(p)
                .with_context(|| format!("--scenes: cannot read {}", p.display()))
                .map(|json| (name, json))
        })
        .collect()
}

#[derive(clap::Args)]
pub struct ConvergenceArgs {
    /// Scene JSON files, comma separated (run with the grid method; a 3D scene is studied on its
    /// mean moment's largest component, in mN m). Default: the four study scenes of
    /// `examples/scenes/` (two dataset samples and two asymmetric pinches).
    #[arg(long, value_delimiter = ',')]
    scenes: Option<Vec<PathBuf>>,
    /// Cell sizes (m), at least three. Default 0.01,0.007,0.005,0.0035,0.0025,0.0018 for a 2D
    /// scene, 0.01,0.0075,0.006,0.005,0.004 for a 3D one.
    #[arg(long, value_delimiter = ',')]
    spacings: Option<Vec<f64>>,
    /// CFL numbers, at least three. Default 0.5,0.25,0.125.
    #[arg(long, value_delimiter = ',')]
    cfls: Option<Vec<f64>>,
    /// Sub-cell placements: at every cell the scene is also run, at the largest CFL number,
    /// placed by these shares of a cell along the diagonal (each strictly between 0 and 1) as
    /// `--placements` says; the estimate averages over them and each preset's error is its
    /// worst placement's. Default 0.25,0.5,0.75; `--offsets none` for the two-way study alone.
    #[arg(long, value_delimiter = ',', value_parser = parse_offset)]
    offsets: Option<Vec<Option<f64>>>,
    /// What a placement moves: `grid` (3D scenes' default since 0.4.14) runs the unchanged
    /// scene on a grid shifted under it, the same physics on cells that fall differently;
    /// `hand` (2D scenes' only choice, 3D's before 0.4.14) moves the hand and also by a whole
    /// cell, taking each placement's share of that move's change off (the grid centres a cell
    /// on the object, so moving the whole scene changes nothing).
    #[arg(long)]
    placements: Option<String>,
    /// Directory for convergence.md, convergence.csv, convergence.json and one PNG per scene;
    /// without it the tables are printed.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Directory that keeps each 3D run's moment history as it ends
    /// (`<scene>_<cell>_<cfl>_<offset>.json`): a study started again reads the runs it finds
    /// there instead of running them, so an interrupted study resumes.
    #[arg(long)]
    runs: Option<PathBuf>,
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
        Some(paths) => read_scenes(paths)?,
        None => CONVERGENCE_SCENES
            .iter()
            .map(|(n, j)| (n.to_string(), j.to_string()))
            .collect(),
    };
    let spacings_2d = a
        .spacings
        .clone()
        .unwrap_or_else(|| vec![0.01, 0.007, 0.005, 0.0035, 0.0025, 0.0018]);
    let spacings_3d = a.spacings.clone().unwrap_or_else(|| SPACINGS_3D.to_vec());
    let cfls = a.cfls.clone().unwrap_or_else(|| vec![0.5, 0.25, 0.125]);
    let offsets: Vec<f64> = match &a.offsets {
        Some(list) => list.iter().flatten().copied().collect(),
        None => vec![0.25, 0.5, 0.75],
    };
    let grid_placements = match a.placements.as_deref() {
        None | Some("grid") => true,
        Some("hand") => false,
        Some(other) => anyhow::bail!("--placements: {other} is not grid or hand"),
    };
    let mut reports = Vec::new();
    for (name, json) in &scenes {
        if scene::dimension_of(json) == Some(3) {
            let ladders = (&spacings_3d[..], &cfls[..], &offsets[..]);
            reports.push(convergence_3d(
                name,
                json,
                ladders,
                grid_placements,
                a.runs.as_deref(),
            )?);
            continue;
        }
        if a.placements.as_deref() == Some("grid") {
            anyhow::bail!(
                "--placements grid: {name} is a 2D scene, whose study moves the hand \
                 (the grid shift is 3D's)"
            );
        }
        let mut spec = scene::parse_spec(json).with_context(|| format!("scene {name}"))?;
        spec.numerics.method = Method::Grid;
        reports.push(sim::convergence::two_way_study(
            name,
            &spec,
            &spacings_2d,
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

/// A 3D scene's default cells (m): 60 to 150 across the examples' 0.6 m tank.
const SPACINGS_3D: [f64; 5] = [0.01, 0.0075, 0.006, 0.005, 0.004];

/// A 3D run as the study keeps it: its mean moment (N m), and what the study reads of each of
/// its three components.
#[derive(serde::Serialize, serde::Deserialize)]
struct Kept3dRun {
    mean_moment: [f64; 3],
    /// The cross-check's mean moment (N m; since 0.4.14, absent from earlier runs).
    #[serde(default)]
    surface_mean_moment: Option<[f64; 3]>,
    /// The mean force (N; since 0.4.14, absent from earlier runs).
    #[serde(default)]
    mean_force: Option<[f64; 3]>,
    /// The blend that made it (since 0.4.15; absent from earlier runs, which were zeroth
    /// order).
    #[serde(default)]
    immersion: sim::Immersion,
    components: Vec<sim::convergence::StudyRun>,
}

/// Where a 3D run puts the scene on its grid: the hand moved along the diagonal by a share of
/// a cell (the two-way study's placements; 0 is the scene as written), or the whole scene
/// unchanged on a grid shifted under it (the placement study).
#[derive(Clone, Copy)]
enum Placed {
    Hand(f64),
    Grid([f64; 3]),
}

/// Runs `spec` at a cell, CFL number and placement, or reads the run from `dir` when an
/// earlier study kept it there (and keeps it there when it runs; a file that cannot be written
/// is said and the study goes on).
fn run_3d(
    name: &str,
    spec: &scene::Scene3dSpec,
    (dx, cfl, placed): (f64, f64, Placed),
    dir: Option<&std::path::Path>,
) -> std::result::Result<Kept3dRun, sim::SimError> {
    let (tag, what) = match placed {
        Placed::Hand(o) => (o.to_string(), format!("offset {o}")),
        Placed::Grid([x, y, z]) if x == y && y == z => {
            (format!("g{x}"), format!("grid shifted by {x}"))
        }
        Placed::Grid([x, y, z]) => (
            format!("g{x}_{y}_{z}"),
            format!("grid shifted by ({x}, {y}, {z})"),
        ),
    };
    let file = dir.map(|d| d.join(format!("{name}_{dx}_{cfl}_{tag}.json")));
    if let Some(json) = file.as_ref().and_then(|f| std::fs::read_to_string(f).ok()) {
        if let Ok(kept) = serde_json::from_str::<Kept3dRun>(&json) {
            if kept.immersion != sim::IMMERSION_3D {
                return Err(sim::SimError::Scene(sim::SceneError::new(
                    "--runs",
                    format!(
                        "{} was run with the {:?} blend, this build runs {:?}: keep the runs \
                         of each blend in their own directory",
                        file.as_ref()
                            .map_or(String::new(), |f| f.display().to_string()),
                        kept.immersion,
                        sim::IMMERSION_3D
                    ),
                )));
            }
            eprintln!(
                "{name}: cell {dx} cfl {cfl} {what}: read from {}",
                file.as_ref()
                    .map_or(String::new(), |f| f.display().to_string())
            );
            return Ok(kept);
        }
    }
    let r = match placed {
        Placed::Hand(o) => sim::study::run_3d_at(spec, dx, cfl, o)?,
        Placed::Grid(s) => sim::study::run_3d_on_shifted_grid(spec, dx, cfl, s)?,
    };
    let kept = Kept3dRun {
        mean_moment: r.mean_moment,
        surface_mean_moment: Some(r.surface_mean_moment),
        mean_force: Some(r.mean_force),
        immersion: r.immersion,
        components: (0..3)
            .map(|axis| sim::study::study_run_of_3d(&r, axis))
            .collect(),
    };
    if let (Some(dir), Some(file)) = (dir, &file) {
        let written = std::fs::create_dir_all(dir)
            .and_then(|_| std::fs::write(file, serde_json::to_string(&kept).unwrap_or_default()));
        if let Err(e) = written {
            eprintln!(
                "--runs: cannot keep {}: {e}; the study goes on",
                file.display()
            );
        }
    }
    Ok(kept)
}

/// The two-way study of a 3D scene on the grid, of the mean moment's largest component (the
/// one the coarsest run at the largest CFL number gives), in mN m; its placements shift the
/// grid under the scene (`grid_placements`) or move the hand.
fn convergence_3d(
    name: &str,
    json: &str,
    (spacings, cfls, offsets): (&[f64], &[f64], &[f64]),
    grid_placements: bool,
    dir: Option<&std::path::Path>,
) -> Result<sim::convergence::ConvergenceReport> {
    let spec = scene::parse_spec3d(json).with_context(|| format!("scene {name}"))?;
    let (coarsest, largest) = (
        spacings.iter().copied().fold(f64::NAN, f64::max),
        cfls.iter().copied().fold(f64::NAN, f64::max),
    );
    let m = run_3d(name, &spec, (coarsest, largest, Placed::Hand(0.0)), dir)?.mean_moment;
    let axis = (0..3)
        .max_by(|a, b| m[*a].abs().total_cmp(&m[*b].abs()))
        .unwrap_or(2);
    let run = |dx: f64, cfl: f64, offset: f64| {
        // The unmoved run is the scene as written, whichever the placements move.
        let placed = match (grid_placements, offset) {
            (true, o) if o != 0.0 => Placed::Grid([o; 3]),
            (_, o) => Placed::Hand(o),
        };
        let mut kept = run_3d(name, &spec, (dx, cfl, placed), dir)?;
        Ok(kept.components.swap_remove(axis))
    };
    let label = format!("{name} (M_{})", ["x", "y", "z"][axis]);
    let moves = if grid_placements {
        sim::convergence::PlacementMove::Grid
    } else {
        sim::convergence::PlacementMove::Hand
    };
    Ok(sim::convergence::two_way_study_of(
        &label,
        "mN m",
        spacings,
        cfls,
        (offsets, moves),
        run,
        |msg| eprintln!("{msg}"),
    )?)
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
         uncertainty), then the end-window moment's.\n\n| preset | cell (m) | CFL |",
    );
    for r in reports {
        md += &format!(" {} |", r.scene);
    }
    md += " largest |\n|---|---|---|";
    md += &"---|".repeat(reports.len() + 1);
    md += "\n";
    // The 2D presets, or every studied 3D cell at the largest CFL.
    let lines: Vec<(String, f64, f64)> = if reports.iter().all(|r| r.unit == "N m/m") {
        Preset::ALL
            .iter()
            .map(|p| {
                let (dx, cfl) = p.settings_for(Method::Grid);
                (format!("`{}`", p.name()), dx, cfl)
            })
            .collect()
    } else {
        let mut cells: Vec<(f64, f64)> = Vec::new();
        for row in reports.iter().flat_map(|r| &r.rows) {
            match cells.iter_mut().find(|(dx, _)| *dx == row.spacing) {
                Some(c) => c.1 = c.1.max(row.cfl),
                None => cells.push((row.spacing, row.cfl)),
            }
        }
        // Each 3D cell named by the 3D preset set at it (since 0.4.8), if one is.
        let name = |dx: f64| {
            Preset::ALL
                .iter()
                .find(|p| (scene::measured3d::preset_spacing_3d(**p) - dx).abs() < 1e-12)
                .map_or("(3D)".to_string(), |p| format!("`{}` (3D)", p.name()))
        };
        cells
            .into_iter()
            .map(|(dx, cfl)| (name(dx), dx, cfl))
            .collect()
    };
    for (name, dx, cfl) in lines {
        md += &format!("| {name} | {dx} | {cfl} |");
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
        Study::Tank(t) => return tank(t),
        Study::Placement(p) => return placement::placement(p),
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
