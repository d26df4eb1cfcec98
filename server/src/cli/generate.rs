//! `preshape generate --map preshape|approach --samples N --seed S [--method grid|sph] --preset P --out DIR
//! [--shard I/N] [--dimension 3 [--hand five_finger|pinch]]`.

use anyhow::Result;
use controller::dataset::{self, Design, GenerateOptions, MapKind, Ranges, Ranges3d, Shard};
use indicatif::{ProgressBar, ProgressStyle};
use sim::scene::spec::Method;
use sim::scene::spec3d::BuiltinHand;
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
    /// 2 (the default) or 3: a 3D design (since 0.4.10) samples a cube and a built-in hand
    /// above it (docs/3d.md), on the grid at the 3D preset's cell.
    #[arg(long, default_value_t = 2)]
    dimension: u32,
    /// A 3D design's hand: five_finger (the default) or pinch.
    #[arg(long, value_parser = parse_hand)]
    hand: Option<BuiltinHand>,
}

fn parse_hand(s: &str) -> Result<BuiltinHand, String> {
    match s {
        "five_finger" => Ok(BuiltinHand::FiveFinger),
        "pinch" => Ok(BuiltinHand::Pinch),
        _ => Err(format!("unknown hand '{s}'; expected five_finger or pinch")),
    }
}

fn parse_map(s: &str) -> Result<MapKind, String> {
    MapKind::parse(s).ok_or_else(|| format!("unknown map '{s}'; expected preshape or approach"))
}

pub fn run(a: Args) -> Result<()> {
    let shard = a.shard.as_deref().map(Shard::parse).transpose()?;
    if a.samples == 0 {
        anyhow::bail!("--samples: must be at least 1");
    }
    let ranges_3d = match a.dimension {
        2 if a.hand.is_some() => {
            anyhow::bail!("--hand: only a 3D design (--dimension 3) names a hand")
        }
        2 => None,
        3 if a.method != Method::Grid => anyhow::bail!("--method: 3D designs run on the grid only"),
        3 => Some(Ranges3d {
            hand: a.hand.unwrap_or(BuiltinHand::FiveFinger),
            ..Ranges3d::default()
        }),
        d => anyhow::bail!("--dimension: 2 or 3, got {d}"),
    };
    let command = std::env::args().collect::<Vec<_>>().join(" ");
    let opts = GenerateOptions {
        design: Design {
            map: a.map,
            samples: a.samples,
            seed: a.seed,
            method: a.method,
            preset: a.preset,
            ranges: Ranges::default(),
            ranges_3d,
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
