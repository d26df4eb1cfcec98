//! `preshape bench sph`: SPH throughput on a 2D dam break, the case DualSPHysics is compared on
//! (docs/benchmarks.md). A 0.5 x 1.0 m column of water in a 1.6 x 1.0 m tank, particle
//! spacing 0.005 m (20,000 fluid particles), stepped a fixed number of steps with no output;
//! the table gives fluid particle-steps per second, how many cores the process kept busy (its
//! CPU time over the wall time, from /proc where there is one), and each stage's share of the
//! time. Alternate two builds in one run for a ratio (docs/benchmarks.md); nothing is asserted.

use anyhow::Result;
use sim::scene;
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    /// Initial particle spacing (m).
    #[arg(long, default_value_t = 0.005)]
    spacing: f64,
    /// Steps to time (the dam break's first 0.05 s takes about 1,400 at 0.005 m).
    #[arg(long, default_value_t = 1000)]
    steps: u64,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// The dam break: 0.5 x 1.0 m of water at rest against the left wall of a 1.6 x 1.0 m tank.
fn dam_break(spacing: f64) -> String {
    format!(
        r#"{{"tank": {{"width": 1.6, "height": 1.0}},
            "fluid": {{"spacing": {spacing}, "region": [0.0, 0.0, 0.5, 1.0]}},
            "duration_s": 1.0}}"#
    )
}

/// This process's user and system CPU time (s), from /proc where there is one (clock ticks of
/// 1/100 s, Linux's `USER_HZ`).
fn cpu_seconds() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the command name, which is in parentheses and may hold spaces.
    let rest = &s[s.rfind(')')? + 2..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

pub fn run(a: Args) -> Result<()> {
    let spec = scene::parse_spec(&dam_break(a.spacing))?;
    let mut sim = sim::start(sim::Scene::check(&spec)?)?;
    let cpu0 = cpu_seconds();
    let t0 = Instant::now();
    let mut done = 0;
    while done < a.steps && sim.end_reason().is_none() {
        sim.step()?;
        done += 1;
    }
    let wall = t0.elapsed();
    let busy = cpu_seconds()
        .zip(cpu0)
        .map(|(c1, c0)| (c1 - c0) / wall.as_secs_f64());
    let r = sim.result(wall);
    let fluid = r.particles.fluid;
    let rate = fluid as f64 * done as f64 / wall.as_secs_f64();
    let total: f64 = r.timings.values().sum();
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({
                "case": "dam_break",
                "threads": rayon::current_num_threads(),
                "spacing": a.spacing,
                "fluid_particles": fluid,
                "wall_particles": r.particles.wall,
                "steps": done,
                "sim_time_s": r.sim_time_s,
                "wall_time_s": wall.as_secs_f64(),
                "fluid_particle_steps_per_s": rate,
                "cores_busy": busy,
                "timings": r.timings,
            }))?
        );
        return Ok(());
    }
    println!(
        "dam break, spacing {} m: {fluid} fluid and {} wall particles, {done} steps to t = {:.4} s \
         in {:.2} s on {} threads",
        a.spacing,
        r.particles.wall,
        r.sim_time_s,
        wall.as_secs_f64(),
        rayon::current_num_threads()
    );
    println!("fluid particle-steps/s: {rate:.3e}");
    if let Some(b) = busy {
        println!("cores busy: {b:.2}");
    }
    println!("\n| stage | seconds | share |\n|---|---|---|");
    let mut stages: Vec<_> = r.timings.iter().collect();
    stages.sort_by(|x, y| y.1.total_cmp(x.1));
    for (name, t) in stages {
        println!("| {name} | {t:.3} | {:.1}% |", 100.0 * t / total.max(1e-12));
    }
    Ok(())
}
