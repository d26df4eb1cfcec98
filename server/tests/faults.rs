//! Faults and load, tested on the real binary: `preshape serve` killed with SIGKILL in the
//! middle of a training job and started again on the same data directory resumes the job from
//! its last saved epoch and ends with exactly the weights (and loss curve) of an uninterrupted
//! training; a minute of mixed requests and jobs loses no job, answers no 500 and keeps its
//! memory flat.

// The binary's loopback client, shared by source with its load benchmark.
mod common;
#[path = "../src/cli/loopback.rs"]
mod loopback;

use std::net::SocketAddr;
use std::time::{Duration, Instant};

fn job(addr: SocketAddr, id: i64) -> serde_json::Value {
    loopback::request(
        addr,
        "GET",
        &format!("/v1/jobs/{id}"),
        None,
        &[],
        Duration::from_secs(10),
    )
    .expect("answers")
    .json()
}

#[test]
fn a_training_job_killed_with_sigkill_resumes_and_ends_with_the_uninterrupted_weights() {
    let data = tempfile::tempdir().expect("tmp");
    let mut first = common::Service::start(data.path(), &[]);
    let addr = first.addr();
    let request =
        serde_json::json!({ "kind": "train", "name": "killed", "dataset": "approach-fast-1500",
        "max_epochs": 120, "seed": 11 })
        .to_string();
    let a = loopback::request(
        addr,
        "POST",
        "/v1/jobs",
        Some(&request),
        &[],
        Duration::from_secs(10),
    )
    .expect("answers");
    assert_eq!(a.status, 202, "{}", a.body);
    let id = a.json()["id"].as_i64().expect("id");
    // Kill it once a few epochs are saved, well before the end.
    let t0 = Instant::now();
    let killed_at = loop {
        let v = job(addr, id);
        let done = v["progress"]["done"].as_u64().unwrap_or(0);
        if done >= 5 {
            break done;
        }
        assert!(
            v["state"] != "succeeded",
            "finished before it could be killed: {v}"
        );
        assert!(t0.elapsed() < Duration::from_secs(300), "no progress: {v}");
        std::thread::sleep(Duration::from_millis(20));
    };
    first.kill();
    assert!(
        data.path().join("models/killed/resume").is_dir(),
        "no saved training state to resume from"
    );
    let second = common::Service::start(data.path(), &[]);
    let addr = second.addr();
    let t0 = Instant::now();
    let mut first_seen = None;
    let v = loop {
        let v = job(addr, id);
        first_seen.get_or_insert(v["progress"]["done"].as_u64().unwrap_or(0));
        if v["state"] == "succeeded" || v["state"] == "failed" {
            break v;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(600),
            "never finished: {v}"
        );
        std::thread::sleep(Duration::from_millis(200));
    };
    drop(second);
    assert_eq!(v["state"], "succeeded", "{v}");
    let epochs = v["result"]["epochs"].as_u64().expect("epochs");
    println!(
        "killed after {killed_at} epochs; after the restart the job was first seen at epoch {:?} and ended after {epochs}",
        first_seen
    );
    assert!(epochs > killed_at, "{v}");
    // It went on from its saved state rather than starting again (an epoch takes tens of ms,
    // so a fresh start would first be seen near epoch 0).
    assert!(
        first_seen.is_some_and(|d| d + 1 >= killed_at),
        "first seen at {first_seen:?} after being killed at {killed_at}"
    );
    let resumed = controller::model::Checkpoint::load(&data.path().join("models/killed"))
        .expect("the resumed model loads");

    // The same training, never interrupted.
    let reference = tempfile::tempdir().expect("tmp");
    let repo = common::repo_file("");
    let opts = controller::model::TrainOptions {
        data: repo.join("datasets/approach-fast-1500"),
        out: reference.path().join("m"),
        config: controller::model::TrainConfig {
            max_epochs: 120,
            seed: 11,
            ..controller::model::TrainConfig::default()
        },
        command: "reference".into(),
        stop_after_epochs: None,
        cancel: None,
    };
    controller::model::train(&opts, &|_, _| {}).expect("trains");
    let uninterrupted =
        controller::model::Checkpoint::load(&reference.path().join("m")).expect("loads");

    // The same losses epoch by epoch (wall times aside).
    let losses = |c: &controller::model::Checkpoint| -> Vec<(usize, f64, f64)> {
        c.meta
            .curve
            .iter()
            .map(|e| (e.epoch, e.train_loss, e.validation_loss))
            .collect()
    };
    let (r, u) = (losses(&resumed), losses(&uninterrupted));
    if let Some(k) = (0..r.len().min(u.len())).find(|k| r[*k] != u[*k]) {
        panic!(
            "the curves part at epoch {}: resumed {:?}, uninterrupted {:?} (killed after {killed_at})",
            r[k].0, r[k], u[k]
        );
    }
    assert_eq!(r.len(), u.len());
    // The weights themselves, bit for bit (the burnpack file's own bytes are not a function of
    // the weights alone, so its checksum is not compared).
    assert_eq!(
        resumed.model.flat_parameters(),
        uninterrupted.model.flat_parameters()
    );
}

/// POSTs `body` to `path` and reads the whole answer (three minutes at most).
fn post(addr: SocketAddr, path: &str, body: &str) -> loopback::Answer {
    loopback::request(
        addr,
        "POST",
        path,
        Some(body),
        &[],
        Duration::from_secs(180),
    )
    .expect("answers")
}

/// The service's resident memory (kB), from `/proc` (Linux).
fn rss_kb(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.split_whitespace().next())
        .and_then(|v| v.parse().ok())
}

/// A mixed load on the real binary over loopback for `PRESHAPE_LOAD_S` seconds (default 60):
/// four clients sending `/v1/simulate`, `/v1/preshape` and `/v1/approach` requests as fast as
/// they are answered, while generation jobs are queued. No request gets a 5xx other than a 503
/// "busy" (with Retry-After), every job ends `succeeded`, and the resident memory after the
/// load is within 25 MB of its level after the first round of requests (measured on 2 cores:
/// 37 answers, 3 jobs, 15.9 MB before and 21.0 MB after).
#[test]
fn a_mixed_load_loses_no_job_answers_no_500_and_keeps_memory_flat() {
    let seconds: u64 = std::env::var("PRESHAPE_LOAD_S")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(60);
    let data = tempfile::tempdir().expect("tmp");
    let service = common::Service::start(data.path(), &[]);
    let (addr, pid) = (service.addr(), service.pid());
    let repo = common::repo_file("");
    let scene =
        std::fs::read_to_string(repo.join("examples/scenes/pinch_centered.json")).expect("example");
    let mut quick: serde_json::Value = serde_json::from_str(&scene).expect("json");
    quick["preset"] = serde_json::json!("fast");
    quick["duration_s"] = serde_json::json!(0.1);
    let object = serde_json::json!({ "shape": "rectangle", "width": 0.2, "height": 0.2, "center": [0.5, 0.4] });
    let requests: Vec<(&str, String)> = vec![
        ("/v1/simulate", quick.to_string()),
        (
            "/v1/preshape",
            serde_json::json!({ "desired": { "moment_z": -0.1 }, "object": object,
                "palm": { "position": [0.5, 0.7], "approach_deg": -90 }, "preset": "fast", "mode": "mlp" })
            .to_string(),
        ),
        (
            "/v1/approach",
            serde_json::json!({ "desired": { "moment_z": 0.05 }, "object": object,
                "preshape": { "joints_deg": [50, -55, -50, 55] }, "preset": "fast", "mode": "mlp" })
            .to_string(),
        ),
    ];
    // One round first, so the memory baseline includes the models and the pools.
    for (path, body) in &requests {
        let a = post(addr, path, body);
        assert!(a.status < 500, "{path}: {} {}", a.status, a.body);
    }
    let baseline = rss_kb(pid);
    let mut jobs = Vec::new();
    for k in 0..3 {
        let job =
            serde_json::json!({ "kind": "generate", "name": format!("load{k}"), "map": "preshape",
            "samples": 8, "seed": k, "method": "sph", "preset": "fast" })
            .to_string();
        let a = post(addr, "/v1/jobs", &job);
        assert_eq!(a.status, 202, "{}", a.body);
        jobs.push(a.json()["id"].as_i64().expect("id"));
    }
    let end = Instant::now() + Duration::from_secs(seconds);
    let clients: Vec<_> = (0..4)
        .map(|c| {
            let requests = requests.clone();
            std::thread::spawn(move || {
                let mut counts = std::collections::BTreeMap::<u16, usize>::new();
                let mut k = c;
                while Instant::now() < end {
                    let (path, body) = &requests[k % requests.len()];
                    k += 1;
                    let a = post(addr, path, body);
                    if a.status == 503 {
                        assert!(a.header("retry-after").is_some(), "503 without Retry-After");
                        std::thread::sleep(Duration::from_millis(200));
                    }
                    assert!(
                        a.status < 500 || a.status == 503,
                        "{path}: {} {}",
                        a.status,
                        a.body
                    );
                    *counts.entry(a.status).or_default() += 1;
                }
                counts
            })
        })
        .collect();
    let mut counts = std::collections::BTreeMap::<u16, usize>::new();
    for c in clients {
        for (s, n) in c.join().expect("client") {
            *counts.entry(s).or_default() += n;
        }
    }
    let t0 = Instant::now();
    for id in &jobs {
        loop {
            let v = job(addr, *id);
            if v["state"] == "succeeded" {
                break;
            }
            assert!(
                v["state"] == "queued" || v["state"] == "running",
                "job {id}: {v}"
            );
            assert!(
                t0.elapsed() < Duration::from_secs(600),
                "job {id} never ended: {v}"
            );
            std::thread::sleep(Duration::from_millis(200));
        }
    }
    let after = rss_kb(pid);
    drop(service);
    println!(
        "{seconds} s of load: answers by status {counts:?}; {} jobs succeeded; resident memory {baseline:?} kB after the first round, {after:?} kB after the load",
        jobs.len()
    );
    assert!(counts.get(&200).copied().unwrap_or(0) > 0, "{counts:?}");
    if let (Some(b), Some(a)) = (baseline, after) {
        assert!(a < b + 25_000, "memory grew from {b} kB to {a} kB");
    }
}
