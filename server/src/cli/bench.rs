//! `preshape bench`: simulator speed on this machine. Particle-steps per second over a fixed
//! number of steps of the example scene, then the example run to contact at each preset.
//! Numbers are printed as a Markdown table (and JSON with `--json`); nothing is asserted.

use anyhow::Result;
use sim::scene::{self, Preset};
use sim::Simulation;
use std::time::Instant;

#[derive(clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Args {
    #[command(subcommand)]
    what: Option<What>,
    /// Steps of the throughput measurement.
    #[arg(long, default_value_t = 200)]
    steps: u64,
    /// Presets to run the full example at (comma separated).
    #[arg(long, default_value = "fast,standard,accurate", value_delimiter = ',', value_parser = super::simulate::parse_preset)]
    presets: Vec<Preset>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(clap::Subcommand)]
enum What {
    /// The neuro-controller: training samples per second and query latency.
    Controller(super::bench_controller::Args),
    /// The HTTP service under a bounded loopback load: throughput and p50/p99 per preset.
    Service(super::bench_service::Args),
    /// What each optional physical effect costs on the example scene.
    Effects(super::bench_effects::Args),
}

pub fn run(a: Args) -> Result<()> {
    match a.what {
        Some(What::Controller(c)) => return super::bench_controller::run(c),
        Some(What::Service(s)) => return super::bench_service::run(s),
        Some(What::Effects(e)) => return super::bench_effects::run(e),
        None => {}
    }
    let threads = rayon::current_num_threads();
    let spec = scene::parse_spec(scene::EXAMPLE_SCENE_JSON)?;
    let mut rows = Vec::new();
    // Throughput: a fixed number of steps at the standard resolution.
    let mut s = spec.clone();
    s.preset = Some(Preset::Standard);
    let mut sim = Simulation::new(sim::Scene::check(&s)?)?;
    let particles = sim.fluid().len() + sim.solids().len();
    let t0 = Instant::now();
    let mut done = 0;
    while done < a.steps && sim.end_reason().is_none() {
        sim.step()?;
        done += 1;
    }
    let secs = t0.elapsed().as_secs_f64();
    let throughput = particles as f64 * done as f64 / secs;
    for p in &a.presets {
        let mut s = spec.clone();
        s.preset = Some(*p);
        let mut sim = Simulation::new(sim::Scene::check(&s)?)?;
        let r = sim.run(|_| {})?;
        rows.push(serde_json::json!({
            "preset": p.name(),
            "spacing": r.resolution.spacing,
            "particles": r.particles.fluid + r.particles.wall + r.particles.object + r.particles.fingers,
            "steps": r.steps,
            "sim_time_s": r.sim_time_s,
            "wall_time_s": r.wall_time_s,
            "particle_steps_per_s": (r.particles.fluid + r.particles.wall + r.particles.object + r.particles.fingers) as f64 * r.steps as f64 / r.wall_time_s,
            "moment_z": r.moment_z,
            "timings": r.timings,
        }));
    }
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({
                "threads": threads,
                "throughput": { "particles": particles, "steps": done, "seconds": secs, "particle_steps_per_s": throughput },
                "example": rows,
            }))?
        );
        return Ok(());
    }
    println!("threads: {threads}");
    println!(
        "throughput (standard example, {particles} particles, {done} steps): {:.3e} particle-steps/s\n",
        throughput
    );
    println!("| preset | spacing (m) | particles | steps | simulated (s) | wall (s) | particle-steps/s | moment_z (N m/m) |");
    println!("|---|---|---|---|---|---|---|---|");
    for r in rows {
        println!(
            "| {} | {} | {} | {} | {:.3} | {:.2} | {:.3e} | {:.4} |",
            r["preset"].as_str().unwrap_or(""),
            r["spacing"],
            r["particles"],
            r["steps"],
            r["sim_time_s"].as_f64().unwrap_or(0.0),
            r["wall_time_s"].as_f64().unwrap_or(0.0),
            r["particle_steps_per_s"].as_f64().unwrap_or(0.0),
            r["moment_z"].as_f64().unwrap_or(0.0),
        );
    }
    Ok(())
}
