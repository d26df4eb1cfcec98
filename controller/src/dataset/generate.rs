//! `preshape generate`: simulate a design's samples in parallel, appending them in index order
//! so that an interrupted run resumes where it stopped and ends with exactly the file an
//! uninterrupted run writes; `--shard I/N` computes every N-th sample from the I-th.

use super::design::{Design, DIMS};
use super::error::DatasetError;
use super::manifest::{sha256_hex, Counts, Manifest, Timing, SCHEMA_VERSION};
use super::sample::{features, Sample, SampleResult};
use super::sample3d::{features_3d, Sample3dResult};
use super::shard::Shard;
use rayon::prelude::*;
use sim::result::EndReason;
use sim::scene::{Scene3dSpec, SceneSpec};
use sim::units::Real;
use sim::{Grid3dResult, SimError, SimResult};

/// How often a running generation records its time so far in the manifest.
const TIMING_CHECKPOINT: std::time::Duration = std::time::Duration::from_secs(5);
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

pub struct GenerateOptions {
    pub design: Design,
    pub shard: Option<Shard>,
    pub out: PathBuf,
    /// Stop after this many new samples (tests use it to interrupt a run).
    pub stop_after: Option<usize>,
    /// The command line, recorded in the manifest.
    pub command: String,
    /// Set from another thread to stop after the samples in flight (a cancelled job); the
    /// dataset is left incomplete and the same call resumes it.
    pub cancel: Option<Arc<AtomicBool>>,
}

/// Progress: `(samples done, samples in this share)`.
pub type Progress<'a> = &'a (dyn Fn(usize, usize) + Sync);

/// Simulates one design point into a sample; never fails: what goes wrong is its `reason`.
fn simulate(design: &Design, index: usize, u: &[Real; DIMS]) -> Sample {
    let unreachable = |reason: String| Sample {
        index,
        features: Default::default(),
        scene: None,
        usable: false,
        reason: Some(format!("unreachable: {reason}")),
        result: None,
        scene_3d: None,
        result_3d: None,
    };
    if let Some(r) = &design.ranges_3d {
        return match design.scene_3d(r, u) {
            Ok(spec) => simulate_spec_3d(index, spec, r.min_contact_time_s),
            Err(reason) => unreachable(reason),
        };
    }
    match design.scene(u) {
        Ok(spec) => simulate_spec(index, spec, design.ranges.min_contact_time_s),
        Err(reason) => unreachable(reason),
    }
}

/// Simulates one 3D scene on the grid into a sample, labelled as [`label`] labels a 2D one.
pub fn simulate_spec_3d(index: usize, spec: Scene3dSpec, min_contact_time_s: Real) -> Sample {
    let outcome = sim::scene::Scene3d::check(&spec)
        .map_err(SimError::Scene)
        .and_then(|scene| sim::simulate_3d(&scene));
    label_3d(index, spec, outcome, min_contact_time_s)
}

/// Labels a 3D run: usable when the hand touched the cube, not sooner than
/// `min_contact_time_s`; a run with unconverged pressure solves is kept and not learned from.
pub fn label_3d(
    index: usize,
    spec: Scene3dSpec,
    outcome: Result<Grid3dResult, SimError>,
    min_contact_time_s: Real,
) -> Sample {
    let features = features_3d(&spec);
    let kept = |r: &Grid3dResult| Some(Sample3dResult::from_result(r));
    let (usable, reason, result) = match outcome {
        Ok(r) if r.unconverged_solves > 0 => (
            false,
            Some(format!(
                "unstable: {} pressure solves did not converge",
                r.unconverged_solves
            )),
            kept(&r),
        ),
        Ok(r) if r.end_reason == EndReason::Contact && r.sim_time_s < min_contact_time_s => (
            false,
            Some(format!(
                "early contact at {:.3} s, before min_contact_time_s = {} s",
                r.sim_time_s, min_contact_time_s
            )),
            kept(&r),
        ),
        Ok(r) if r.end_reason == EndReason::Contact => (true, None, kept(&r)),
        Ok(r) => (
            false,
            Some(format!(
                "no contact within duration_s = {} s",
                spec.duration_s
            )),
            kept(&r),
        ),
        Err(SimError::Scene(e)) => (false, Some(format!("refused: {e}")), None),
        Err(SimError::Unstable(e)) => (false, Some(format!("unstable: {e}")), None),
        Err(e @ SimError::Stopped { .. }) => (false, Some(e.to_string()), None),
    };
    Sample {
        index,
        features,
        scene: None,
        usable,
        reason,
        result: None,
        scene_3d: Some(spec),
        result_3d: result,
    }
}

/// Simulates one scene into a sample labelled as the generator labels it: usable when the
/// fingers touch the object, but not sooner than `min_contact_time_s`. Evaluation re-simulates
/// a model's answers through this same call.
pub fn simulate_spec(index: usize, spec: SceneSpec, min_contact_time_s: Real) -> Sample {
    let outcome = sim::run_spec(&spec, None);
    label(index, spec, outcome, min_contact_time_s)
}

/// Labels the outcome of simulating `spec` as a sample: usable when the fingers touched the
/// object, but not sooner than `min_contact_time_s`; otherwise the reason why not.
pub fn label(
    index: usize,
    spec: SceneSpec,
    outcome: Result<SimResult, SimError>,
    min_contact_time_s: Real,
) -> Sample {
    let features = features(&spec);
    let (usable, reason, result) = match outcome {
        // A run that finished but is marked unstable is kept, and never learned from.
        Ok(r) if !r.diagnostics.stable => (
            false,
            Some(format!(
                "unstable: the run ended with diagnostics.stable false (density {:.1}% off rest, Mach {:.2})",
                100.0 * r.diagnostics.max_density_deviation,
                r.diagnostics.max_mach
            )),
            Some(SampleResult::from_result(&r)),
        ),
        Ok(r) if r.end_reason == EndReason::Contact && r.sim_time_s < min_contact_time_s => (
            false,
            Some(format!(
                "early contact at {:.3} s, before min_contact_time_s = {} s",
                r.sim_time_s, min_contact_time_s
            )),
            Some(SampleResult::from_result(&r)),
        ),
        Ok(r) if r.end_reason == EndReason::Contact => {
            (true, None, Some(SampleResult::from_result(&r)))
        }
        Ok(r) if r.end_reason == EndReason::FingersMet => (
            false,
            Some(format!(
                "the fingers met each other at {:.3} s without touching the object",
                r.sim_time_s
            )),
            Some(SampleResult::from_result(&r)),
        ),
        Ok(r) => (
            false,
            Some(format!(
                "no contact within duration_s = {} s",
                spec.duration_s
            )),
            Some(SampleResult::from_result(&r)),
        ),
        Err(SimError::Scene(e)) => (false, Some(format!("refused: {e}")), None),
        Err(SimError::Unstable(e)) => (false, Some(format!("unstable: {e}")), None),
        Err(e @ SimError::Stopped { .. }) => (false, Some(e.to_string()), None),
    };
    Sample {
        index,
        features,
        scene: Some(spec),
        usable,
        reason,
        result,
        scene_3d: None,
        result_3d: None,
    }
}

/// Reads the complete lines of an existing samples file that continue `expected` in order,
/// truncating anything after them (a partial line from a crash, or a line out of place).
fn resume_prefix(path: &Path, expected: &[usize]) -> Result<Vec<Sample>, DatasetError> {
    let Ok(bytes) = std::fs::read(path) else {
        return Ok(Vec::new());
    };
    let mut kept = Vec::new();
    let mut good_len = 0;
    let mut start = 0;
    while let Some(nl) = bytes[start..].iter().position(|b| *b == b'\n') {
        let line = &bytes[start..start + nl];
        let Ok(s) = serde_json::from_slice::<Sample>(line) else {
            break;
        };
        if expected.get(kept.len()) != Some(&s.index) {
            break;
        }
        kept.push(s);
        start += nl + 1;
        good_len = start;
    }
    let f = std::fs::OpenOptions::new()
        .write(true)
        .open(path)
        .map_err(|e| DatasetError::io(path, e))?;
    f.set_len(good_len as u64)
        .map_err(|e| DatasetError::io(path, e))?;
    Ok(kept)
}

fn line(s: &Sample) -> Result<String, DatasetError> {
    serde_json::to_string(s).map_err(|e| DatasetError::invalid("sample", e.to_string()))
}

/// Generates (or resumes) a dataset. Returns its manifest; `complete` is false if
/// `stop_after` cut it short.
pub fn generate(opts: &GenerateOptions, progress: Progress) -> Result<Manifest, DatasetError> {
    let d = &opts.design;
    if d.samples == 0 {
        return Err(DatasetError::invalid("--samples", "must be at least 1"));
    }
    let out = &opts.out;
    std::fs::create_dir_all(out).map_err(|e| DatasetError::io(out, e))?;
    let indices: Vec<usize> = (0..d.samples)
        .filter(|k| opts.shard.is_none_or(|s| s.contains(*k)))
        .collect();
    let mut manifest = Manifest {
        schema_version: SCHEMA_VERSION,
        map: d.map,
        // Any change to the design or to the simulator's numbers changes the samples: bump the
        // workspace version with it, so that resuming or merging refuses to mix the two.
        generator_version: format!("preshape {}", env!("CARGO_PKG_VERSION")),
        seed: d.seed,
        method: d.method,
        preset: d.preset,
        spacing: match d.ranges_3d {
            Some(_) => sim::scene::measured3d::preset_spacing_3d(d.preset),
            None => d.preset.settings_for(d.method).0,
        },
        design_samples: d.samples,
        ranges: d.ranges.clone(),
        ranges_3d: d.ranges_3d.clone(),
        shard: opts.shard,
        sample_count: 0,
        complete: false,
        samples_sha256: String::new(),
        counts: Counts::default(),
        timing: Timing {
            wall_time_s: 0.0,
            simulated: 0,
            samples_per_minute: 0.0,
            threads: rayon::current_num_threads(),
        },
        command: opts.command.clone(),
    };
    let samples_path = out.join("samples.jsonl");
    if let Ok(old) = Manifest::read(out) {
        // A resumed run adds its time to the runs before it.
        manifest.timing = old.timing.plus(0.0, 0, manifest.timing.threads);
        if old.design() != manifest.design()
            || old.shard != manifest.shard
            || old.generator_version != manifest.generator_version
        {
            return Err(DatasetError::invalid(
                "--out",
                format!("{} holds a different dataset (map, seed, samples, preset, shard or generator); choose another directory", out.display()),
            ));
        }
    } else if samples_path.exists() {
        return Err(DatasetError::invalid(
            "--out",
            format!(
                "{} has samples but no manifest; refusing to overwrite them",
                out.display()
            ),
        ));
    }
    manifest.write(out)?;
    let mut done = resume_prefix(&samples_path, &indices)?;
    let points = d.unit_points();
    let mut file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&samples_path)
        .map_err(|e| DatasetError::io(&samples_path, e))?;
    let t0 = Instant::now();
    let run_timing = manifest.timing.clone();
    let mut last_checkpoint = t0;
    let todo: Vec<usize> = indices[done.len()..].to_vec();
    let limit = opts.stop_after.unwrap_or(usize::MAX).min(todo.len());
    let mut simulated = 0;
    progress(done.len(), indices.len());
    // Every worker takes the next sample as soon as it is free (no barrier between blocks,
    // where the longest of a few samples kept the other core idle), and this thread writes
    // each sample once every one before it is in: the file is in index order whatever order
    // they finish in. A cancel or a failed write stops the workers after the samples in flight.
    let stop = AtomicBool::new(false);
    let stopped = || {
        stop.load(Ordering::Relaxed)
            || opts
                .cancel
                .as_ref()
                .is_some_and(|c| c.load(Ordering::Relaxed))
    };
    let (sender, finished) = std::sync::mpsc::channel::<(usize, Sample)>();
    let mut written: Result<(), DatasetError> = Ok(());
    rayon::in_place_scope(|scope| {
        let (work, stopped, points) = (&todo[..limit], &stopped, &points);
        scope.spawn(move |_| {
            work.iter()
                .enumerate()
                .par_bridge()
                .for_each_with(sender, |sender, (position, k)| {
                    if !stopped() {
                        // The receiver outlives every worker; a send cannot fail.
                        let _ = sender.send((position, simulate(d, *k, &points[*k])));
                    }
                });
        });
        let mut waiting = std::collections::BTreeMap::new();
        for (position, sample) in finished.iter() {
            waiting.insert(position, sample);
            while let Some(sample) = waiting.remove(&simulated) {
                if written.is_err() {
                    break;
                }
                written = line(&sample).and_then(|mut text| {
                    text.push('\n');
                    file.write_all(text.as_bytes())
                        .and_then(|_| file.flush())
                        .map_err(|e| DatasetError::io(&samples_path, e))
                });
                if written.is_err() {
                    stop.store(true, Ordering::Relaxed);
                    break;
                }
                simulated += 1;
                done.push(sample);
                progress(done.len(), indices.len());
                // The time so far goes into the manifest every few seconds, so that a run
                // killed by a scheduler still counts in the shard's timing when it resumes.
                if last_checkpoint.elapsed() >= TIMING_CHECKPOINT {
                    last_checkpoint = Instant::now();
                    let mut m = manifest.clone();
                    m.timing = run_timing.plus(t0.elapsed().as_secs_f64(), simulated, 0);
                    if let Err(e) = m.write(out) {
                        written = Err(e);
                        stop.store(true, Ordering::Relaxed);
                        break;
                    }
                }
            }
        }
    });
    written?;
    drop(file);
    let wall = t0.elapsed().as_secs_f64();
    let bytes = std::fs::read(&samples_path).map_err(|e| DatasetError::io(&samples_path, e))?;
    manifest.sample_count = done.len();
    manifest.complete = done.len() == indices.len();
    manifest.samples_sha256 = sha256_hex(&bytes);
    manifest.counts = Counts::of(&done);
    manifest.timing = run_timing.plus(wall, simulated, 0);
    manifest.write(out)?;
    Ok(manifest)
}
