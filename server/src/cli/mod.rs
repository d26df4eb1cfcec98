//! Subcommands. Raw flags are parsed by clap here, then validated into library types.

mod bench;
mod bench_controller;
mod bench_effects;
mod bench_flow;
mod bench_poisson;
mod bench_service;
mod bench_sph;
mod dataset;
mod evaluate;
mod generate;
mod loopback;
mod openapi;
mod scene;
mod serve;
mod simulate;
mod study;
mod train;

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
    /// Simulate a scene and print its result JSON (the example scene when no scene is given).
    Simulate(simulate::Args),
    /// Check a 2D or 3D scene without running it: what it is, or the field at fault; a 3D
    /// scene's bodies as ParaView surfaces with --out.
    Scene(scene::Args),
    /// Generate a dataset of simulated samples for one inverse map.
    Generate(generate::Args),
    /// Merge, inspect or export datasets.
    #[command(subcommand)]
    Dataset(dataset::Dataset),
    /// Serve recommendations over HTTP, each proven by re-simulation.
    Serve(serve::Args),
    /// Train a map's MLP on a dataset into a checkpoint directory.
    Train(train::Args),
    /// Re-simulate a model's answers for held-out targets; desired against actual moment.
    Evaluate(evaluate::Args),
    /// Studies of the simulator itself.
    #[command(subcommand)]
    Study(study::Study),
    /// Print the service's OpenAPI 3.1 document (what `GET /openapi.json` serves), e.g. to
    /// regenerate the Python client (`clients/python/regenerate.sh`).
    Openapi(openapi::Args),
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
        Command::Scene(a) => scene::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Study(s) => study::run(s),
        Command::Generate(a) => generate::run(a),
        Command::Dataset(d) => dataset::run(d),
        Command::Train(a) => train::run(a),
        Command::Serve(a) => serve::run(a),
        Command::Evaluate(a) => evaluate::run(a),
        Command::Openapi(a) => openapi::run(a),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.downcast_ref::<simulate::UnstableResult>().is_some() => {
            eprintln!("warning: {e}");
            ExitCode::from(simulate::UNSTABLE_EXIT_CODE)
        }
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
