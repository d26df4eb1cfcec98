//! Subcommands. Raw flags are parsed by clap here, then validated into library types.

mod bench;
mod dataset;
mod generate;
mod simulate;
mod study;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "preshape",
    version,
    about = "Which hand preshape gives an underwater object the moment you want, proven by simulation"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate a scene and print its result JSON (the SPEC example when no scene is given).
    Simulate(simulate::Args),
    /// Generate a dataset of simulated samples for one inverse map.
    Generate(generate::Args),
    /// Merge, inspect or export datasets.
    #[command(subcommand)]
    Dataset(dataset::Dataset),
    /// Studies of the simulator itself.
    #[command(subcommand)]
    Study(study::Study),
    /// Measure simulator speed: particle-steps per second and the example scene at three
    /// spacings.
    Bench(bench::Args),
}

pub fn main() -> ExitCode {
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| "warn".into()),
        )
        .with_writer(std::io::stderr)
        .init();
    let cli = Cli::parse();
    let r = match cli.command {
        Command::Simulate(a) => simulate::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Study(s) => study::run(s),
        Command::Generate(a) => generate::run(a),
        Command::Dataset(d) => dataset::run(d),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
