//! `manifest.json`: what a dataset is, how it was made, and the checksum of its samples; plus
//! reading a dataset back with every line checked, and merging shards.

use super::design::{Design, MapKind, Ranges};
use super::design3d::Ranges3d;
use super::error::DatasetError;
use super::sample::Sample;
use super::shard::Shard;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use sim::scene::spec::Method;
use sim::scene::Preset;
use sim::units::Real;
use std::path::Path;

/// Version of the manifest and sample format.
pub const SCHEMA_VERSION: u32 = 1;

#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counts {
    pub usable: usize,
    /// Scenes the simulator refused (overlap, out of the tank, ...).
    pub refused: usize,
    /// Runs that reached `duration_s` without contact.
    pub no_contact: usize,
    /// Runs whose contact came before `min_contact_time_s`.
    pub early_contact: usize,
    /// Runs stopped as unstable.
    pub unstable: usize,
    /// Design points with no scene (an aperture the preshape cannot reach).
    pub unreachable: usize,
}

impl Counts {
    pub fn of(samples: &[Sample]) -> Counts {
        let mut c = Counts::default();
        for s in samples {
            match (s.usable, s.reason.as_deref()) {
                (true, _) => c.usable += 1,
                (false, Some(r)) if r.starts_with("refused") => c.refused += 1,
                (false, Some(r)) if r.starts_with("no contact") => c.no_contact += 1,
                (false, Some(r)) if r.starts_with("early contact") => c.early_contact += 1,
                (false, Some(r)) if r.starts_with("unstable") => c.unstable += 1,
                _ => c.unreachable += 1,
            }
        }
        c
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Timing {
    /// Wall time of the runs that simulated the samples (s): every run of a resumed shard
    /// added, and for a merged dataset the sum over its shards (machine time, not the time the
    /// shards took side by side). (Until 0.3.3 a shard kept its last run's alone, zero after a
    /// rerun that found it complete, and a merge copied the first shard's.)
    pub wall_time_s: Real,
    /// Samples those runs simulated.
    pub simulated: usize,
    /// `60 simulated / wall_time_s`: the rate of one process with `threads` threads.
    pub samples_per_minute: Real,
    /// Threads of the run (for a merge, the most any shard used).
    pub threads: usize,
}

impl Timing {
    /// This timing with a run of `wall` seconds that simulated `simulated` samples added.
    pub fn plus(&self, wall: Real, simulated: usize, threads: usize) -> Timing {
        let (wall, simulated) = (self.wall_time_s + wall, self.simulated + simulated);
        Timing {
            wall_time_s: wall,
            simulated,
            samples_per_minute: if wall > 0.0 {
                60.0 * simulated as Real / wall
            } else {
                0.0
            },
            threads: self.threads.max(threads),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub schema_version: u32,
    pub map: MapKind,
    /// Version of the generator and simulator that made the samples.
    pub generator_version: String,
    pub seed: u64,
    /// The fluid method that simulated the samples (datasets made before the grid method
    /// existed were SPH and do not name it).
    #[serde(default)]
    pub method: Method,
    pub preset: Preset,
    /// Particle spacing (SPH) or cell size (grid) of the preset (m).
    pub spacing: Real,
    /// Size of the design; a shard holds a share of it.
    pub design_samples: usize,
    pub ranges: Ranges,
    /// A 3D dataset's ranges (since 0.4.10; absent in 2D datasets): its samples carry
    /// `scene_3d` and `result_3d` in place of `scene` and `result`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ranges_3d: Option<Ranges3d>,
    pub shard: Option<Shard>,
    /// Samples in this directory's `samples.jsonl`.
    pub sample_count: usize,
    /// False while generation is under way or was interrupted.
    pub complete: bool,
    pub samples_sha256: String,
    pub counts: Counts,
    pub timing: Timing,
    /// The command that generated the dataset.
    pub command: String,
}

impl Manifest {
    pub fn design(&self) -> Design {
        Design {
            map: self.map,
            samples: self.design_samples,
            seed: self.seed,
            method: self.method,
            preset: self.preset,
            ranges: self.ranges.clone(),
            ranges_3d: self.ranges_3d.clone(),
        }
    }

    pub fn read(dir: &Path) -> Result<Manifest, DatasetError> {
        let path = dir.join("manifest.json");
        let text = std::fs::read_to_string(&path).map_err(|e| DatasetError::io(&path, e))?;
        serde_json::from_str(&text).map_err(|e| DatasetError::Corrupt {
            path: path.display().to_string(),
            line: e.line(),
            reason: e.to_string(),
        })
    }

    pub fn write(&self, dir: &Path) -> Result<(), DatasetError> {
        let path = dir.join("manifest.json");
        let tmp = dir.join("manifest.json.tmp");
        let text = serde_json::to_string_pretty(self)
            .map_err(|e| DatasetError::invalid("manifest", e.to_string()))?;
        std::fs::write(&tmp, text + "\n").map_err(|e| DatasetError::io(&tmp, e))?;
        std::fs::rename(&tmp, &path).map_err(|e| DatasetError::io(&path, e))
    }
}

/// Lowercase hex SHA-256 of some bytes.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Reads a complete dataset, checking the checksum and every line.
pub fn read_dataset(dir: &Path) -> Result<(Manifest, Vec<Sample>), DatasetError> {
    let m = Manifest::read(dir)?;
    let path = dir.join("samples.jsonl");
    let bytes = std::fs::read(&path).map_err(|e| DatasetError::io(&path, e))?;
    if !m.complete {
        return Err(DatasetError::invalid(
            dir.display().to_string(),
            "the dataset is incomplete (generation was interrupted); rerun the same generate command to finish it",
        ));
    }
    let sum = sha256_hex(&bytes);
    if sum != m.samples_sha256 {
        return Err(DatasetError::Corrupt {
            path: path.display().to_string(),
            line: 0,
            reason: format!(
                "sha256 {sum} does not match the manifest's {}: the file was changed or truncated",
                m.samples_sha256
            ),
        });
    }
    let samples = parse_samples(&path, &bytes)?;
    if samples.len() != m.sample_count {
        return Err(DatasetError::Corrupt {
            path: path.display().to_string(),
            line: samples.len(),
            reason: format!(
                "{} samples, the manifest says {}",
                samples.len(),
                m.sample_count
            ),
        });
    }
    Ok((m, samples))
}

fn parse_samples(path: &Path, bytes: &[u8]) -> Result<Vec<Sample>, DatasetError> {
    let text = std::str::from_utf8(bytes).map_err(|e| DatasetError::Corrupt {
        path: path.display().to_string(),
        line: 0,
        reason: e.to_string(),
    })?;
    text.lines()
        .enumerate()
        .map(|(k, line)| {
            serde_json::from_str(line).map_err(|e| DatasetError::Corrupt {
                path: path.display().to_string(),
                line: k + 1,
                reason: e.to_string(),
            })
        })
        .collect()
}

/// Joins the shards in `dirs` into `out`: the same design, every index exactly once; the
/// samples file is byte for byte what one unsharded run writes.
pub fn merge(dirs: &[&Path], out: &Path) -> Result<Manifest, DatasetError> {
    if dirs.is_empty() {
        return Err(DatasetError::invalid(
            "DIR",
            "name at least one shard directory",
        ));
    }
    let mut parts = Vec::new();
    for d in dirs {
        parts.push(read_dataset(d)?);
    }
    let first = parts[0].0.clone();
    let zero = Timing {
        wall_time_s: 0.0,
        simulated: 0,
        samples_per_minute: 0.0,
        threads: 0,
    };
    let timing = parts.iter().fold(zero, |t, (m, _)| {
        t.plus(m.timing.wall_time_s, m.timing.simulated, m.timing.threads)
    });
    for (m, _) in &parts {
        if m.design() != first.design() || m.generator_version != first.generator_version {
            return Err(DatasetError::invalid(
                "DIR",
                "the shards come from different designs or generator versions",
            ));
        }
    }
    let mut samples: Vec<Sample> = parts.into_iter().flat_map(|(_, s)| s).collect();
    samples.sort_by_key(|s| s.index);
    for (k, s) in samples.iter().enumerate() {
        if s.index != k {
            return Err(DatasetError::invalid(
                "DIR",
                format!("sample {k} is missing or doubled: the shards do not cover the design exactly once"),
            ));
        }
    }
    if samples.len() != first.design_samples {
        return Err(DatasetError::invalid(
            "DIR",
            format!(
                "{} samples, the design has {}",
                samples.len(),
                first.design_samples
            ),
        ));
    }
    std::fs::create_dir_all(out).map_err(|e| DatasetError::io(out, e))?;
    let mut text = String::new();
    for s in &samples {
        text.push_str(
            &serde_json::to_string(s)
                .map_err(|e| DatasetError::invalid("sample", e.to_string()))?,
        );
        text.push('\n');
    }
    let path = out.join("samples.jsonl");
    std::fs::write(&path, &text).map_err(|e| DatasetError::io(&path, e))?;
    let m = Manifest {
        shard: None,
        sample_count: samples.len(),
        complete: true,
        samples_sha256: sha256_hex(text.as_bytes()),
        counts: Counts::of(&samples),
        timing,
        command: format!("preshape dataset merge ... --out {}", out.display()),
        ..first
    };
    m.write(out)?;
    Ok(m)
}
