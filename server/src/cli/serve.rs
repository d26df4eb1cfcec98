//! `preshape serve [--addr 127.0.0.1:PORT] [--data-dir DIR]`.

use anyhow::Result;
use server::service::{self, Config};
use std::net::SocketAddr;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Address to listen on; anything but loopback needs a bearer token.
    #[arg(long, default_value = "127.0.0.1:8080")]
    addr: SocketAddr,
    /// Where the database, datasets and models live.
    #[arg(long, default_value = "preshape-data")]
    data_dir: PathBuf,
    /// Bearer token for job and model-activation endpoints (or PRESHAPE_TOKEN).
    #[arg(long, env = "PRESHAPE_TOKEN", hide_env_values = true)]
    token: Option<String>,
    /// Simulations run at once.
    #[arg(long, default_value_t = 2)]
    workers: usize,
    /// Simulation requests that may wait for a worker before the service answers 503.
    #[arg(long, default_value_t = 8)]
    queue: usize,
    /// Time limit of one request (s).
    #[arg(long, default_value_t = 120)]
    request_timeout_s: u64,
    /// Time limit of one 3D question (s; since 0.4.11): a 3D answer searches at the
    /// surrogate's 1 cm and is proven at 5 mm, 2-6 minutes on 2 cores.
    #[arg(long, default_value_t = 900)]
    request_timeout_3d_s: u64,
}

pub fn run(a: Args) -> Result<()> {
    let mut config = Config::new(a.data_dir);
    config.addr = a.addr;
    config.token = a.token;
    config.workers = a.workers;
    config.queue = a.queue;
    config.request_timeout = std::time::Duration::from_secs(a.request_timeout_s.max(1));
    config.request_timeout_3d = std::time::Duration::from_secs(a.request_timeout_3d_s.max(1));
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()?;
    rt.block_on(service::serve(config))
}
