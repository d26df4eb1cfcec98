//! `preshape bench`: particle-steps per second, and the example scene at three spacings.
pub fn run(_a: Args) -> anyhow::Result<()> { Ok(()) }
#[derive(clap::Args)]
pub struct Args {}
