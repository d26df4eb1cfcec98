//! `preshape generate --map preshape|approach --samples N --seed S [--method grid|sph] --preset P --out DIR
//! [--shard I/N]`.

use anyhow::Result;
use controller::dataset::{self, Design, GenerateOptions, MapKind, Ranges, Shard};
use indicatif::{ProgressBar, ProgressStyle};
use sim::scene::spec::Method;
use sim::scene::Preset;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Which inverse map the samples serve: preshape or approach.
    #[arg(long, value_parser = parse_map)]
    map: MapKind,
    /// Size of the design (all shards together).
    #[arg(long)]
    samples: usize,
    /// Seed of the sampling design.
    #[arg(long)]
    seed: u64,
    /// Fluid method: grid (the default, incompressible) or sph.
    #[arg(long, value_parser = super::simulate::parse_method, default_value = "grid")]
    method: Method,
    /// Resolution preset: fast, standard or accurate.
    #[arg(long, value_parser = super::simulate::parse_preset)]
    preset: Preset,
    /// Output directory; rerunning the same command there resumes an interrupted run.
    #[arg(long)]
    out: PathBuf,
    /// Compute only share I of N (0-based): samples k with k mod N = I.
    #[arg(long)]
    shard: Option<String>,
}

fn parse_map(s: &str) -> Result<MapKind, String> {
    MapKind::parse(s).ok_or_else(|| format!("unknown map '{s}'; expected preshape or approach"))
}

pub fn run(a: Args) -> Result<()> {
    let shard = a.shard.as_deref().map(Shard::parse).transpose()?;
    if a.samples == 0 {
        anyhow::bail!("--samples: must be at least 1");
    }
    let command = std::env::args().collect::<Vec<_>>().join(" ");
    let opts = GenerateOptions {
        design: Design {
            map: a.map,
            samples: a.samples,
            seed: a.seed,
            method: a.method,
            preset: a.preset,
            ranges: Ranges::default(),
        },
        shard,
        out: a.out.clone(),
        stop_after: None,
        cancel: None,
        command,
    };
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} samples, {per_sec}, eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let m = dataset::generate(&opts, &|done, total| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    })?;
    bar.finish_and_clear();
    let c = &m.counts;
    eprintln!(
        "{} samples in {}: {} usable, {} refused, {} without contact, {} with early contact, {} unstable, {} unreachable; {:.1} s wall, {:.1} samples/min",
        m.sample_count,
        a.out.display(),
        c.usable,
        c.refused,
        c.no_contact,
        c.early_contact,
        c.unstable,
        c.unreachable,
        m.timing.wall_time_s,
        m.timing.samples_per_minute
    );
    Ok(())
}
