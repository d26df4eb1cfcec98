//! `preshape openapi`: the service's OpenAPI document, without starting the service.

use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Write it to this file instead of standard output.
    #[arg(long)]
    out: Option<PathBuf>,
}

pub fn run(a: Args) -> anyhow::Result<()> {
    let text = serde_json::to_string_pretty(&server::service::openapi_document())? + "\n";
    match a.out {
        Some(path) => std::fs::write(&path, text)
            .map_err(|e| anyhow::anyhow!("--out: cannot write {}: {e}", path.display())),
        None => {
            print!("{text}");
            Ok(())
        }
    }
}
