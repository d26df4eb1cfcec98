//! `preshape bench`: simulator speed on this machine, per method. Particle-steps (SPH) or
//! cell-steps (grid) per second over a fixed number of steps of the example scene, then the
//! example run to contact at each preset, with the pressure solver's share of the grid's time
//! and the cost of one particle- or cell-step in nanoseconds of one thread (wall time times
//! the threads, over the steps and the particles or cells: comparable with what other solvers
//! report per cell and step on one thread, WaterLily.jl's 146-268 ns in 3D for one).
//! Numbers are printed as a Markdown table (and JSON with `--json`); nothing is asserted.

use anyhow::Result;
use sim::scene::{self, Method, Preset};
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
    /// Methods to measure (comma separated).
    #[arg(long, default_value = "sph,grid", value_delimiter = ',', value_parser = super::simulate::parse_method)]
    methods: Vec<Method>,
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
    /// SPH throughput and its stages on a 2D dam break (20,000 fluid particles).
    Sph(super::bench_sph::Args),
    /// The pressure solvers on one system: the 2D grid's and the one over the dimension, in 2D
    /// and 3D.
    Poisson(super::bench_poisson::Args),
    /// The grid's flow step per cell in 2D and 3D (one code over the dimension) on a towed ball.
    Flow(super::bench_flow::Args),
}

pub fn run(a: Args) -> Result<()> {
    match a.what {
        Some(What::Controller(c)) => return super::bench_controller::run(c),
        Some(What::Service(s)) => return super::bench_service::run(s),
        Some(What::Effects(e)) => return super::bench_effects::run(e),
        Some(What::Sph(s)) => return super::bench_sph::run(s),
        Some(What::Poisson(p)) => return super::bench_poisson::run(p),
        Some(What::Flow(f)) => return super::bench_flow::run(f),
        None => {}
    }
    let threads = rayon::current_num_threads();
    let spec = scene::parse_spec(scene::EXAMPLE_SCENE_JSON)?;
    let mut rows = Vec::new();
    let mut throughputs = Vec::new();
    for method in &a.methods {
        // Throughput: a fixed number of steps at the standard resolution.
        let mut s = spec.clone();
        s.preset = Some(Preset::Standard);
        s.numerics.method = *method;
        let mut sim = sim::start(sim::Scene::check(&s)?)?;
        let size = sim.size();
        let t0 = Instant::now();
        let mut done = 0;
        while done < a.steps && sim.end_reason().is_none() {
            sim.step()?;
            done += 1;
        }
        let secs = t0.elapsed().as_secs_f64();
        throughputs.push(serde_json::json!({
            "method": method.name(), "size": size, "steps": done, "seconds": secs,
            "steps_per_s": size as f64 * done as f64 / secs,
            "thread_ns_per_step": thread_ns(secs, threads, size as f64 * done as f64),
        }));
        for p in &a.presets {
            let mut s = spec.clone();
            s.preset = Some(*p);
            s.numerics.method = *method;
            let r = sim::run_spec(&s, None)?;
            let size =
                r.particles.fluid + r.particles.wall + r.particles.object + r.particles.fingers;
            let total: f64 = r.timings.values().sum();
            rows.push(serde_json::json!({
                "method": method.name(),
                "preset": p.name(),
                "spacing": r.resolution.spacing,
                "size": size,
                "steps": r.steps,
                "sim_time_s": r.sim_time_s,
                "wall_time_s": r.wall_time_s,
                "steps_per_s": size as f64 * r.steps as f64 / r.wall_time_s,
                "thread_ns_per_step": thread_ns(r.wall_time_s, threads, size as f64 * r.steps as f64),
                "poisson_share": r.timings.get("poisson").map_or(0.0, |t| t / total.max(1e-12)),
                "moment_z": r.moment_z,
                "timings": r.timings,
            }));
        }
    }
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({
                "threads": threads,
                "throughput": throughputs,
                "example": rows,
            }))?
        );
        return Ok(());
    }
    println!("threads: {threads}");
    for t in &throughputs {
        println!(
            "throughput ({} at standard, {} {}, {} steps): {:.3e} {}-steps/s, {:.0} thread-ns each",
            t["method"].as_str().unwrap_or(""),
            t["size"],
            if t["method"] == "grid" {
                "cells"
            } else {
                "particles"
            },
            t["steps"],
            t["steps_per_s"].as_f64().unwrap_or(0.0),
            if t["method"] == "grid" {
                "cell"
            } else {
                "particle"
            },
            t["thread_ns_per_step"].as_f64().unwrap_or(0.0),
        );
    }
    println!("\n| method | preset | spacing (m) | particles or cells | steps | simulated (s) | wall (s) | particle- or cell-steps/s | thread-ns per particle- or cell-step | Poisson share | moment_z (N m/m) |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        println!(
            "| {} | {} | {} | {} | {} | {:.3} | {:.2} | {:.3e} | {:.0} | {:.0}% | {:.4} |",
            r["method"].as_str().unwrap_or(""),
            r["preset"].as_str().unwrap_or(""),
            r["spacing"],
            r["size"],
            r["steps"],
            r["sim_time_s"].as_f64().unwrap_or(0.0),
            r["wall_time_s"].as_f64().unwrap_or(0.0),
            r["steps_per_s"].as_f64().unwrap_or(0.0),
            r["thread_ns_per_step"].as_f64().unwrap_or(0.0),
            100.0 * r["poisson_share"].as_f64().unwrap_or(0.0),
            r["moment_z"].as_f64().unwrap_or(0.0),
        );
    }
    Ok(())
}

/// Nanoseconds of one thread per step of one particle or cell: `seconds` of wall time on
/// `threads` threads over `work` particle- or cell-steps.
fn thread_ns(seconds: f64, threads: usize, work: f64) -> f64 {
    seconds * threads as f64 * 1e9 / work.max(1.0)
}
