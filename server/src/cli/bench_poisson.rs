//! `preshape bench poisson`: the pressure solve on one system (issue 34 items 2 and 5), the one
//! code over the dimension in 2D and 3D: iterations, time per solve and nanoseconds per cell
//! and CG iteration. Its loops use every thread on levels of 131,072 cells and more, as in a
//! run (`RAYON_NUM_THREADS=1` times one thread). Nothing is asserted.

use anyhow::Result;

#[derive(clap::Args)]
pub struct Args {
    /// Cells per side of the 2D box.
    #[arg(long, default_value_t = 400)]
    n: usize,
    /// Cells per side of the 3D box.
    #[arg(long, default_value_t = 64)]
    m: usize,
    /// Solves timed per solver (their mean is reported).
    #[arg(long, default_value_t = 5)]
    repeats: usize,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<()> {
    if a.n < 8 || a.m < 8 {
        anyhow::bail!("--n, --m: at least 8 cells a side");
    }
    let rows = sim::pressure_solves(a.n, a.m, a.repeats.max(1));
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
        return Ok(());
    }
    println!("| solver | cells | CG iterations | relative residual | ms per solve | ns per cell-iteration |");
    println!("|---|---|---|---|---|---|");
    for r in rows {
        let cells: Vec<String> = r.cells.iter().map(|c| c.to_string()).collect();
        println!(
            "| {} | {} | {} | {:.1e} | {:.2} | {:.1} |",
            r.solver,
            cells.join(" x "),
            r.iterations,
            r.relative_residual,
            1e3 * r.seconds,
            r.ns_per_cell_iteration
        );
    }
    Ok(())
}
