//! `preshape simulate --scene FILE [--out DIR] [--frames N] [--preset P]`.

use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use sim::scene::{self, Method, Preset};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Scene JSON file; the example scene (contract section 2) when omitted.
    #[arg(long)]
    scene: Option<PathBuf>,
    /// Directory for result.json, the pictures and the VTK frames.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Number of VTK particle frames to write into DIR/frames (needs --out).
    #[arg(long, default_value_t = 0)]
    frames: usize,
    /// Resolution preset overriding the scene's spacing: fast, standard or accurate.
    #[arg(long, value_parser = parse_preset)]
    preset: Option<Preset>,
    /// Fluid method overriding the scene's `numerics.method`: sph or grid.
    #[arg(long, value_parser = parse_method)]
    method: Option<Method>,
}

pub fn parse_method(s: &str) -> Result<Method, String> {
    Method::parse(s).ok_or_else(|| format!("unknown method '{s}'; expected sph or grid"))
}

pub fn parse_preset(s: &str) -> Result<Preset, String> {
    Preset::parse(s)
        .ok_or_else(|| format!("unknown preset '{s}'; expected fast, standard or accurate"))
}

/// The JSON of the `--scene` file, or the example scene when none is given.
pub fn read_scene(path: &Option<PathBuf>) -> Result<String> {
    match path {
        Some(p) => std::fs::read_to_string(p)
            .with_context(|| format!("--scene: cannot read {}", p.display())),
        None => Ok(scene::EXAMPLE_SCENE_JSON.to_string()),
    }
}

/// A 3D scene: on the grid alone, at its own spacing or a 3D preset's cell (since 0.4.8, each
/// one the 3D study measured, at its CFL number).
fn run_3d(a: &Args, json: &str) -> Result<()> {
    if a.method == Some(Method::Sph) {
        anyhow::bail!("--method: 3D scenes run on the grid only");
    }
    if a.frames > 0 {
        anyhow::bail!(
            "--frames: not written for 3D runs yet; `preshape scene --out` writes the bodies"
        );
    }
    let mut spec = scene::parse_spec3d(json)?;
    if let Some(p) = a.preset {
        spec.fluid.spacing = sim::scene::measured3d::preset_spacing_3d(p);
        spec.numerics.cfl = Some(sim::scene::measured3d::GRID_3D_MEASURED_CFL);
    }
    let checked = sim::scene::Scene3d::check(&spec)?;
    eprintln!("{}", checked.summary().describe());
    let (result, flow) = sim::simulate_3d_with_flow(&checked)?;
    let text = serde_json::to_string_pretty(&result)?;
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("--out: cannot create {}", dir.display()))?;
        std::fs::write(dir.join("result.json"), &text)?;
        // What ParaView opens: the flow at the end and the bodies where they are then.
        let mut vtk = std::io::BufWriter::new(std::fs::File::create(dir.join("flow_end.vtk"))?);
        sim::output::flow3d::write_flow_vtk(&mut vtk, &flow)?;
        let mut bodies =
            std::io::BufWriter::new(std::fs::File::create(dir.join("bodies_end.vtk"))?);
        let at_end = result.scene_at_end(&checked);
        sim::output::geometry3d::write_vtk(&mut bodies, &at_end, result.sim_time_s)?;
        write_pictures_3d(dir, &checked, &result, &flow)?;
    }
    println!("{text}");
    Ok(())
}

/// The 3D run's pictures (thesis figures 5.7-5.8): `speed_slices.png`, the speed on two planes
/// through the object, and with a box `cell_moments.png`, its face cells' moments about the
/// mean moment's largest axis.
fn write_pictures_3d(
    dir: &std::path::Path,
    scene: &sim::scene::Scene3d,
    result: &sim::Grid3dResult,
    flow: &sim::Flow3dSnapshot,
) -> Result<()> {
    use sim::output::pictures3d::{draw_face_cell_moments, draw_speed_slices};
    let centre = scene
        .object
        .as_ref()
        .map_or(scene.tank * 0.5, |o| o.pose.origin)
        .to_array();
    draw_speed_slices(&dir.join("speed_slices.png"), flow, centre)
        .map_err(|e| anyhow::anyhow!("speed_slices.png: {e}"))?;
    if result.cell_moments.len() > 1 {
        let m = result.mean_moment;
        let axis = (0..3).fold(0, |a, k| if m[k].abs() > m[a].abs() { k } else { a });
        draw_face_cell_moments(&dir.join("cell_moments.png"), result, axis)
            .map_err(|e| anyhow::anyhow!("cell_moments.png: {e}"))?;
    }
    Ok(())
}

pub fn run(a: Args) -> Result<()> {
    if a.frames > 0 && a.out.is_none() {
        anyhow::bail!("--frames: needs --out DIR to write the frames into");
    }
    let json = read_scene(&a.scene)?;
    if scene::dimension_of(&json) == Some(3) {
        return run_3d(&a, &json);
    }
    let mut spec = scene::parse_spec(&json)?;
    if a.preset.is_some() {
        spec.preset = a.preset;
    }
    if let Some(m) = a.method {
        spec.numerics.method = m;
    }
    let checked = sim::Scene::check(&spec)?;
    let duration = checked.duration;
    let mut sim = sim::start(checked)?;
    let mut frames = match &a.out {
        Some(dir) => {
            std::fs::create_dir_all(dir)
                .with_context(|| format!("--out: cannot create {}", dir.display()))?;
            let mut w = sim::output::FrameWriter::new(dir.join("frames"), a.frames, sim.as_ref())?;
            w.observe(sim.as_ref())?;
            Some(w)
        }
        None => None,
    };
    let bar = ProgressBar::new(1000);
    bar.set_style(
        ProgressStyle::with_template(
            "{spinner} simulated {msg} [{bar:30}] {percent}% {elapsed} (eta {eta})",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let mut frame_error = None;
    let result = sim.run(|s| {
        bar.set_position((1000.0 * s.time() / duration) as u64);
        bar.set_message(format!("{:.3} s", s.time()));
        if let Some(f) = frames.as_mut() {
            if let Err(e) = f.observe(s) {
                frame_error.get_or_insert(e);
            }
        }
    });
    bar.finish_and_clear();
    let result = result?;
    if let Some(e) = frame_error {
        return Err(e).context("writing VTK frames");
    }
    let text = serde_json::to_string_pretty(&result)?;
    if let Some(dir) = &a.out {
        if let Some(f) = frames.as_mut() {
            f.finish(sim.as_ref())?;
        }
        std::fs::write(dir.join("result.json"), &text)?;
        sim::output::write_pictures(dir, sim.as_ref(), &result)?;
    }
    println!("{text}");
    let d = &result.diagnostics;
    if let Some(i) = &d.instability {
        return Err(UnstableResult(format!(
            "the run became unstable at step {} (t = {:.5} s) near ({:.4}, {:.4}) m: {}; the \
             result above holds the steps before it and is not one to trust",
            i.step, i.time_s, i.position[0], i.position[1], i.what
        ))
        .into());
    }
    if !d.stable {
        return Err(UnstableResult(format!(
            "the run ended unstable (density {:.1}% off rest, Mach {:.2}, Courant or pressure \
             solve out of bounds on the grid): the result above is written but is not one to \
             trust; refine fluid.spacing or lower numerics.cfl",
            100.0 * d.max_density_deviation,
            d.max_mach
        ))
        .into());
    }
    Ok(())
}

/// A run that finished but ended with `diagnostics.stable: false`: its result is printed and
/// written, and the command exits with [`UNSTABLE_EXIT_CODE`] and a warning line.
#[derive(Debug)]
pub struct UnstableResult(pub String);

impl std::fmt::Display for UnstableResult {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UnstableResult {}

/// The exit status of a simulation whose result is marked unstable.
pub const UNSTABLE_EXIT_CODE: u8 = 3;
