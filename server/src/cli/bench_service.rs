//! `preshape bench service`: a bounded load test on loopback. The service runs in this process
//! on 127.0.0.1 with the committed models; `--concurrency` clients send `--requests`
//! preshape queries per preset. Reports answers by status (every request must get a 200 or a
//! 503), throughput, p50/p99 latency and the resident memory before and after.

use super::loopback;
use anyhow::Result;
use server::service::{self, Config};
use sim::scene::Preset;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

#[derive(clap::Args)]
pub struct Args {
    /// Requests per preset.
    #[arg(long, default_value_t = 40)]
    requests: usize,
    /// Clients sending at once.
    #[arg(long, default_value_t = 16)]
    concurrency: usize,
    #[arg(long, default_value = "fast,standard", value_delimiter = ',', value_parser = super::simulate::parse_preset)]
    presets: Vec<Preset>,
    /// Simulation workers and queue slots of the service.
    #[arg(long, default_value_t = 2)]
    workers: usize,
    #[arg(long, default_value_t = 8)]
    queue: usize,
    /// Recommendation mode of the queries: mlp or search.
    #[arg(long, default_value = "mlp")]
    mode: String,
}

/// Resident memory of this process (kB), from /proc where there is one.
fn rss_kb() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    s.lines()
        .find(|l| l.starts_with("VmRSS:"))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()
}

fn quantile(v: &[f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v[((v.len() - 1) as f64 * q).round() as usize]
}

pub fn run(a: Args) -> Result<()> {
    let dir = std::env::temp_dir().join(format!("preshape-load-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut config = Config::new(dir.clone());
    config.addr = "127.0.0.1:0".parse()?;
    config.workers = a.workers;
    config.queue = a.queue;
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()?;
    let state = service::AppState::open(config)?;
    let listener = rt.block_on(tokio::net::TcpListener::bind("127.0.0.1:0"))?;
    let addr = listener.local_addr()?;
    let app = service::router(state);
    rt.spawn(async move { axum::serve(listener, app).await });
    println!(
        "| preset | requests | concurrency | 200 | 503 | other | lost | throughput (answers/s) | p50 (s) | p99 (s) | RSS before (MB) | RSS after (MB) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for preset in &a.presets {
        let body = serde_json::json!({
            "desired": { "moment_z": -0.1 },
            "object": { "shape": "rectangle", "width": 0.2, "height": 0.2, "center": [0.5, 0.4] },
            "palm": { "position": [0.5, 0.7], "approach_deg": -90.0 },
            "preset": preset.name(),
            "mode": a.mode,
        })
        .to_string();
        let next = Arc::new(AtomicUsize::new(0));
        let results: Arc<Mutex<Vec<(u16, f64)>>> = Arc::new(Mutex::new(Vec::new()));
        let before = rss_kb();
        let t0 = Instant::now();
        let clients: Vec<_> = (0..a.concurrency)
            .map(|_| {
                let (next, results, body) = (next.clone(), results.clone(), body.clone());
                let n = a.requests;
                std::thread::spawn(move || {
                    while next.fetch_add(1, Ordering::Relaxed) < n {
                        let t = Instant::now();
                        let r = loopback::request(
                            addr,
                            "POST",
                            "/v1/preshape",
                            Some(&body),
                            &[],
                            Duration::from_secs(300),
                        );
                        let status = r.map(|r| r.status).unwrap_or(0);
                        results
                            .lock()
                            .unwrap_or_else(|p| p.into_inner())
                            .push((status, t.elapsed().as_secs_f64()));
                    }
                })
            })
            .collect();
        for c in clients {
            let _ = c.join();
        }
        let wall = t0.elapsed().as_secs_f64();
        let after = rss_kb();
        let r = results.lock().unwrap_or_else(|p| p.into_inner()).clone();
        let ok: Vec<f64> = {
            let mut v: Vec<f64> = r.iter().filter(|x| x.0 == 200).map(|x| x.1).collect();
            v.sort_by(|x, y| x.total_cmp(y));
            v
        };
        let busy = r.iter().filter(|x| x.0 == 503).count();
        let other = r
            .iter()
            .filter(|x| x.0 != 200 && x.0 != 503 && x.0 != 0)
            .count();
        let lost = a.requests - r.len() + r.iter().filter(|x| x.0 == 0).count();
        let mb =
            |k: Option<u64>| k.map_or("-".to_string(), |k| format!("{:.0}", k as f64 / 1024.0));
        println!(
            "| {} | {} | {} | {} | {} | {} | {} | {:.2} | {:.2} | {:.2} | {} | {} |",
            preset.name(),
            a.requests,
            a.concurrency,
            ok.len(),
            busy,
            other,
            lost,
            ok.len() as f64 / wall,
            quantile(&ok, 0.5),
            quantile(&ok, 0.99),
            mb(before),
            mb(after)
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
    Ok(())
}
