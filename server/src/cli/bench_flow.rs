//! `preshape bench flow`: the grid's flow step per cell in 2D and in 3D (issue 34 item 5), the
//! same code over the dimension on a towed ball (a circle, a sphere) in a closed box: wall
//! nanoseconds per cell and step, with the shares of the pressure solve, convection, the blend
//! and sampling the solids, CG iterations per solve and the peak memory per cell. The step uses
//! every thread for convection and sampling (`RAYON_NUM_THREADS=1` gives one thread's cost, the
//! unit of WaterLily.jl's 146-268 ns per cell-step). The sphere runs with the 3D grid's
//! first-order blend, then the zeroth order, then the first again, for the term's cost as a
//! ratio in one run (since 0.4.15). Nothing is asserted.

use anyhow::Result;

#[derive(clap::Args)]
pub struct Args {
    /// Cells per side of the 2D box.
    #[arg(long, default_value_t = 400)]
    n2: usize,
    /// Cells per side of the 3D box.
    #[arg(long, default_value_t = 64)]
    n3: usize,
    /// Steps timed per flow.
    #[arg(long, default_value_t = 20)]
    steps: usize,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<()> {
    if a.n2 < 16 || a.n3 < 16 {
        anyhow::bail!("--n2, --n3: at least 16 cells a side (the ball is a fifth of the side)");
    }
    if a.steps == 0 {
        anyhow::bail!("--steps: at least 1");
    }
    let rows = sim::flow_steps(a.n2, a.n3, a.steps);
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
        return Ok(());
    }
    println!(
        "threads: {}\n\n| dimension | blend | cells | steps | wall ns per cell-step | Poisson | convection | blend and rest | sampling | CG iterations per solve | peak bytes per cell |",
        rayon::current_num_threads()
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        let cells: Vec<String> = r.cells.iter().map(|c| c.to_string()).collect();
        let pct = |x: f64| format!("{:.0}%", 100.0 * x);
        println!(
            "| {}D | {:?} | {} | {} | {:.0} | {} | {} | {} | {} | {:.1} | {} |",
            r.dimension,
            r.immersion,
            cells.join(" x "),
            r.steps,
            r.ns_per_cell_step,
            pct(r.poisson_share),
            pct(r.convection_share),
            pct(r.blend_share),
            pct(r.sampling_share),
            r.iterations_per_solve,
            r.peak_bytes_per_cell
                .map_or("-".into(), |b| format!("{b:.0}"))
        );
    }
    Ok(())
}
