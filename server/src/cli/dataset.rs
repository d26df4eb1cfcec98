//! `preshape dataset merge DIR... --out DIR`, `dataset info DIR`, `dataset export DIR --csv`.

use anyhow::Result;
use controller::dataset;
use std::path::PathBuf;

#[derive(clap::Subcommand)]
pub enum Dataset {
    /// Join shards into the dataset one unsharded run would have written.
    Merge {
        /// Shard directories.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        #[arg(long)]
        out: PathBuf,
    },
    /// Counts, ranges and a PNG of moments against the main parameters.
    Info {
        dir: PathBuf,
        /// Where to draw the plot (default DIR/info.png).
        #[arg(long)]
        plot: Option<PathBuf>,
    },
    /// Write the samples as CSV.
    Export {
        dir: PathBuf,
        /// CSV (the only format for now).
        #[arg(long, required = true)]
        csv: bool,
        /// Output file; standard output when omitted.
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

pub fn run(d: Dataset) -> Result<()> {
    match d {
        Dataset::Merge { dirs, out } => {
            let refs: Vec<&std::path::Path> = dirs.iter().map(|p| p.as_path()).collect();
            let m = dataset::merge(&refs, &out)?;
            eprintln!(
                "merged {} shards: {} samples into {}",
                dirs.len(),
                m.sample_count,
                out.display()
            );
        }
        Dataset::Info { dir, plot } => {
            let plot = plot.unwrap_or_else(|| dir.join("info.png"));
            let i = dataset::info(&dir, Some(&plot))?;
            println!("{}", serde_json::to_string_pretty(&i)?);
        }
        Dataset::Export { dir, csv: _, out } => {
            let text = dataset::export_csv(&dir)?;
            match out {
                Some(p) => std::fs::write(&p, text)?,
                None => print!("{text}"),
            }
        }
    }
    Ok(())
}
