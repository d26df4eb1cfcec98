//! The 3D preshape question (thesis section 5.1 case 1 in 3D, issue 34 item 7): which joint
//! angles of every finger give the cube a desired mean moment *vector* from a given palm pose.
//! Answered as in 2D: a neural-adjoint search of the 3D forward surrogate (Ren, Padilla and
//! Malof 2020) from many starts inside the training ranges among hands that start clear of the
//! cube, the best candidates proven by 3D simulations, then a refinement by simulations in the
//! three joint combinations that move the moment; the answer is the proven one closest to the
//! desired vector. Its miss is the relative norm of the difference and the angle between
//! desired and achieved.

use super::search::SearchConfig;
use crate::dataset::{label_3d, scene_3d_of, Sample};
use crate::model::error::ModelError;
use crate::model::learn::objective::descend_in_unit_cube;
use crate::model::learn::objective3d::{Free3d, Objective3d};
use crate::model::learn::surrogate::Ensemble;
use burn::tensor::{Device, Tensor, TensorData};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use sim::scene::spec3d::{Finger3dSpec, Object3dSpec, Palm3dSpec};
use sim::scene::{Scene3d, Scene3dSpec};
use sim::units::Real;
use std::time::Instant;

/// Moments below this norm (N m) count as zero: their direction is not defined. It is about
/// 0.1% of the 3D datasets' moment norms (0.1-1.7 mN m).
pub const MOMENT_FLOOR_3D: Real = 1e-6;

/// A 3D preshape question: the desired mean moment vector on the cube (N m), the cube, the
/// palm's pose.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Query3d {
    pub desired: [Real; 3],
    pub object: Object3dSpec,
    pub palm: Palm3dSpec,
}

/// A searched candidate: every finger's `[proximal, distal]` angles (degrees) and what the
/// surrogate says of them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Candidate3d {
    /// The point in the unit cube of the free variables (each joint over its training range).
    pub unit: Vec<Real>,
    pub joints_deg: Vec<[Real; 2]>,
    pub predicted: [Real; 3],
    pub predicted_std: [Real; 3],
    pub objective: Real,
}

/// A candidate simulated: its scene, the labelled run, and its miss of the desired vector.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Proof3d {
    /// `search` or `refine N` (the refinement's N-th simulation).
    pub source: String,
    pub candidate: Candidate3d,
    pub sample: Sample,
    pub miss: Option<Miss3d>,
    /// Whether the run was stopped before its end (a service's deadline).
    #[serde(default)]
    pub stopped: bool,
    pub wall_time_s: f64,
}

impl Proof3d {
    /// The cell the proof ran at.
    pub fn spacing(&self) -> Option<Real> {
        self.sample.scene_3d.as_ref().map(|s| s.fluid.spacing)
    }
}

/// How far a moment vector lies from the desired one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Miss3d {
    /// `|achieved - desired| / |desired|`.
    pub relative_norm: Real,
    /// The angle between them (degrees).
    pub angle_deg: Real,
}

impl Miss3d {
    /// `None` when either vector is below [`MOMENT_FLOOR_3D`].
    pub fn of(achieved: [Real; 3], desired: [Real; 3]) -> Option<Miss3d> {
        let norm = |v: [Real; 3]| v.iter().map(|c| c * c).sum::<Real>().sqrt();
        let (a, d) = (norm(achieved), norm(desired));
        if a < MOMENT_FLOOR_3D || d < MOMENT_FLOOR_3D {
            return None;
        }
        let diff = norm(std::array::from_fn(|k| achieved[k] - desired[k]));
        let cos = (0..3).map(|k| achieved[k] * desired[k]).sum::<Real>() / (a * d);
        Some(Miss3d {
            relative_norm: diff / d,
            angle_deg: cos.clamp(-1.0, 1.0).acos().to_degrees(),
        })
    }
}

/// The answer: every proof, best first, and which one answers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Answer3d {
    pub proofs: Vec<Proof3d>,
    /// Index into `proofs` of the answer: the usable run at `proof_spacing` with the smallest
    /// relative miss.
    pub chosen: Option<usize>,
    /// The cell of the runs that answer (the search's, or the finer one that proves).
    #[serde(default)]
    pub proof_spacing: Real,
    /// Why the last refinement stopped.
    #[serde(default)]
    pub stop_reason: String,
    pub candidates_searched: usize,
    pub search_wall_time_s: f64,
    pub wall_time_s: f64,
}

impl Answer3d {
    pub fn answer(&self) -> Option<&Proof3d> {
        self.chosen.map(|k| &self.proofs[k])
    }
}

/// The surrogate's fixed input row for a query (the fingers' columns zero) and its free
/// variables: every finger joint column, over its training range.
fn inputs_of(ens: &Ensemble, q: &Query3d) -> Result<(Vec<Real>, Free3d), ModelError> {
    let schema = ens.schema();
    let ranges = &ens.members[0].meta.input_ranges;
    let size = q
        .object
        .size
        .ok_or_else(|| ModelError::invalid("object.size", "a 3D question is about a box"))?;
    let mut fixed = Vec::with_capacity(schema.inputs.len());
    let mut free = Free3d {
        names: Vec::new(),
        lo: Vec::new(),
        hi: Vec::new(),
        columns: Vec::new(),
    };
    for (k, c) in schema.inputs.iter().enumerate() {
        let axis = |name: &str| ["x", "y", "z"].iter().position(|a| name.ends_with(a));
        let v = match c.name.as_str() {
            "cube_edge" => size[0],
            "cube_roll_deg" => q.object.orientation_deg[0],
            "cube_pitch_deg" => q.object.orientation_deg[1],
            "cube_yaw_deg" => q.object.orientation_deg[2],
            "palm_roll_deg" => q.palm.orientation_deg[0],
            "palm_pitch_deg" => q.palm.orientation_deg[1],
            "palm_yaw_deg" => q.palm.orientation_deg[2],
            name if name.starts_with("palm_d") => {
                let a = axis(name).unwrap_or(0);
                q.palm.position[a] - q.object.center[a]
            }
            name => {
                let [lo, hi] = ranges.get(name).copied().ok_or_else(|| {
                    ModelError::invalid(name, "the surrogate has no training range for it")
                })?;
                free.names.push(name.to_string());
                free.lo.push(lo);
                free.hi.push(hi);
                free.columns.push(vec![k]);
                0.0
            }
        };
        if !v.is_finite() {
            return Err(ModelError::invalid(&c.name, "must be a finite number"));
        }
        fixed.push(v);
    }
    Ok((fixed, free))
}

/// The question's given inputs (the cube's and the palm's columns) outside the surrogate's
/// training ranges, by column name: an answer there is the surrogate's extrapolation, which
/// the proof then tests.
pub fn extrapolated_3d(ens: &Ensemble, q: &Query3d) -> Result<Vec<String>, ModelError> {
    let (fixed, free) = inputs_of(ens, q)?;
    let ranges = &ens.members[0].meta.input_ranges;
    Ok(ens
        .schema()
        .inputs
        .iter()
        .zip(&fixed)
        .filter(|(c, _)| !free.names.contains(&c.name))
        .filter(|(c, v)| {
            ranges
                .get(&c.name)
                .is_some_and(|[lo, hi]| **v < *lo || **v > *hi)
        })
        .map(|(c, _)| c.name.clone())
        .collect())
}

/// The fingers at the searched joints: `fingers` in order, each joint column by its name.
fn fingers_at(fingers: &[Finger3dSpec], free: &Free3d, values: &[Real]) -> Vec<Finger3dSpec> {
    let get = |name: String| {
        free.names
            .iter()
            .position(|n| *n == name)
            .map_or(0.0, |k| values[k])
    };
    fingers
        .iter()
        .map(|f| Finger3dSpec {
            joints_deg: [
                get(format!("{}_proximal_deg", f.name)),
                get(format!("{}_distal_deg", f.name)),
            ],
            ..f.clone()
        })
        .collect()
}

/// A 3D question with what answering it needs: the surrogate's fixed row and free variables,
/// and how its candidates are simulated.
struct Problem<'a> {
    ens: &'a Ensemble,
    fingers: &'a [Finger3dSpec],
    q: &'a Query3d,
    fixed: Vec<Real>,
    free: Free3d,
    prove: &'a Prove3dConfig,
    /// Asked before every step of every run: a reason stops the run (a service's deadline).
    stop: &'a (dyn Fn() -> Option<String> + Sync),
}

/// How far beyond the contact gap a candidate's hand must start (m).
const START_CLEARANCE: Real = 1e-3;

impl Problem<'_> {
    /// The scene of unit-cube point `u` at the search's cell.
    fn spec_at(&self, u: &[Real]) -> Scene3dSpec {
        self.spec_at_cell(u, self.prove.spacing)
    }

    /// The scene of unit-cube point `u` at cell `spacing`.
    fn spec_at_cell(&self, u: &[Real], spacing: Real) -> Scene3dSpec {
        let joints = fingers_at(self.fingers, &self.free, &self.free.values(u));
        scene_3d_of(
            self.q.object.clone(),
            self.q.palm.clone(),
            joints,
            spacing,
            self.prove.duration_s,
        )
    }

    /// The candidate at unit-cube point `u` (found by a refinement, not the search: no
    /// objective).
    fn candidate_at(&self, u: &[Real]) -> Candidate3d {
        Candidate3d {
            unit: u.to_vec(),
            joints_deg: fingers_at(self.fingers, &self.free, &self.free.values(u))
                .iter()
                .map(|f| f.joints_deg)
                .collect(),
            predicted: self.predict(&[u.to_vec()])[0],
            predicted_std: [0.0; 3],
            objective: Real::NAN,
        }
    }

    /// Whether the hand at `u` checks, starts clear of the cube and has not reached the contact
    /// gap by `min_contact_time_s` (by its kinematics): a run the samples would keep.
    fn feasible(&self, u: &[Real]) -> bool {
        let spec = self.spec_at(u);
        let Ok(scene) = Scene3d::check(&spec) else {
            return false;
        };
        let clear = |t: Real, margin: Real| {
            scene
                .gap_at(t)
                .is_some_and(|g| g > spec.contact_gap_m + margin)
        };
        clear(0.0, START_CLEARANCE) && clear(self.prove.min_contact_time_s, 0.0)
    }

    /// Whether the hand at `u` reaches the cube within the run by its kinematics (a hand
    /// whose fingers pass beside the cube gives no moment to prove).
    fn closes(&self, u: &[Real]) -> bool {
        Scene3d::check(&self.spec_at(u))
            .ok()
            .and_then(|scene| scene.predicted_contact_time())
            .is_some()
    }

    /// The last feasible point on the segment from a feasible `start` to `end`, by bisection.
    fn pull_back(&self, start: &[Real], end: &[Real]) -> Option<Vec<Real>> {
        let at = |t: Real| -> Vec<Real> {
            start
                .iter()
                .zip(end)
                .map(|(a, b)| a + t * (b - a))
                .collect()
        };
        if self.feasible(end) {
            return Some(end.to_vec());
        }
        if !self.feasible(start) {
            return None;
        }
        let (mut ok, mut bad) = (0.0, 1.0);
        for _ in 0..10 {
            let mid = 0.5 * (ok + bad);
            if self.feasible(&at(mid)) {
                ok = mid;
            } else {
                bad = mid;
            }
        }
        Some(at(ok))
    }

    /// The ensemble's mean moment at unit-cube points.
    fn predict(&self, points: &[Vec<Real>]) -> Vec<[Real; 3]> {
        let rows: Vec<Vec<Real>> = points
            .iter()
            .map(|u| {
                let mut row = self.fixed.clone();
                for (k, v) in self.free.values(u).into_iter().enumerate() {
                    for c in &self.free.columns[k] {
                        row[*c] = v;
                    }
                }
                row
            })
            .collect();
        self.ens
            .predict_outputs(&rows)
            .into_iter()
            .map(|o| std::array::from_fn(|k| o[k].0))
            .collect()
    }

    /// The surrogate's Jacobian at `u` (per free variable, the moment's change per unit-cube
    /// step), by central differences.
    fn jacobian(&self, u: &[Real]) -> Vec<[Real; 3]> {
        let h = 0.02;
        let mut points = Vec::with_capacity(2 * u.len());
        for k in 0..u.len() {
            for sign in [1.0, -1.0] {
                let mut p = u.to_vec();
                p[k] += sign * h;
                points.push(p);
            }
        }
        let m = self.predict(&points);
        (0..u.len())
            .map(|k| std::array::from_fn(|j| (m[2 * k][j] - m[2 * k + 1][j]) / (2.0 * h)))
            .collect()
    }

    /// Simulates a candidate at its unit-cube point, at cell `spacing`.
    fn simulate(&self, candidate: Candidate3d, source: String, spacing: Real) -> Proof3d {
        let spec = self.spec_at_cell(&candidate.unit, spacing);
        let t = Instant::now();
        let outcome = Scene3d::check(&spec)
            .map_err(sim::SimError::Scene)
            .and_then(|scene| sim::simulate_3d_until(&scene, self.stop).map(|(r, _)| r));
        let stopped = matches!(outcome, Err(sim::SimError::Stopped { .. }));
        let sample = label_3d(0, spec, outcome, self.prove.min_contact_time_s);
        let miss = sample
            .result_3d
            .as_ref()
            .filter(|_| sample.usable)
            .and_then(|r| Miss3d::of(r.mean_moment, self.q.desired));
        Proof3d {
            source,
            candidate,
            sample,
            miss,
            stopped,
            wall_time_s: t.elapsed().as_secs_f64(),
        }
    }
}

/// Searches candidate joint angles for `q`, best first (near-duplicates removed); every
/// candidate starts clear of the cube (random starts drawn among such hands, an end that is
/// not pulled back towards its start).
pub fn search_3d(
    ens: &Ensemble,
    fingers: &[Finger3dSpec],
    q: &Query3d,
    cfg: &SearchConfig,
    prove: &Prove3dConfig,
) -> Result<Vec<Candidate3d>, ModelError> {
    let (fixed, free) = inputs_of(ens, q)?;
    let problem = Problem {
        ens,
        fingers,
        q,
        fixed,
        free,
        prove,
        stop: &|| None,
    };
    search_problem(&problem, cfg)
}

fn search_problem(p: &Problem, cfg: &SearchConfig) -> Result<Vec<Candidate3d>, ModelError> {
    let (fixed, free) = (&p.fixed, &p.free);
    let n = cfg.starts.max(1);
    let starts: Vec<Vec<Real>> = (0..n)
        .into_par_iter()
        .map(|s| {
            let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
            rng.set_stream(s as u64);
            let mut draw = || {
                (0..free.len())
                    .map(|_| rng.random::<Real>())
                    .collect::<Vec<_>>()
            };
            let mut u = draw();
            for _ in 0..20 {
                if p.feasible(&u) {
                    break;
                }
                u = draw();
            }
            u
        })
        .collect();
    let weights = (cfg.disagreement_weight, cfg.range_weight);
    // Two batches side by side, their size fixed by the start count alone, so that an answer
    // does not depend on the machine's cores.
    let batch = n.div_ceil(2).max(1);
    let descended: Vec<Vec<Real>> = starts
        .par_chunks(batch)
        .map(|chunk| descend(p.ens, fixed, free, p.q.desired, weights, chunk, cfg))
        .collect::<Result<Vec<_>, _>>()?
        .concat();
    let ends: Vec<Vec<Real>> = descended
        .par_iter()
        .zip(&starts)
        .filter_map(|(end, start)| p.pull_back(start, end))
        .collect();
    if ends.is_empty() {
        return Ok(Vec::new());
    }
    let device = Device::flex();
    let objective = Objective3d::new(
        p.ens,
        fixed,
        free,
        p.q.desired,
        weights,
        ends.len(),
        &device,
    )?;
    let scored = objective.score(unit_tensor(&ends, &device));
    let values = |t: Tensor<2>| t.into_data().iter::<f32>().collect::<Vec<f32>>();
    let (obj, mean, var) = (
        values(scored.objective),
        values(scored.mean),
        values(scored.var),
    );
    let mut order: Vec<usize> = (0..ends.len()).filter(|i| obj[*i].is_finite()).collect();
    order.sort_by(|a, b| obj[*a].total_cmp(&obj[*b]));
    let mut kept: Vec<usize> = Vec::new();
    for i in order {
        let close = kept
            .iter()
            .any(|j| (0..free.len()).all(|k| (ends[i][k] - ends[*j][k]).abs() < 0.03));
        if !close {
            kept.push(i);
        }
    }
    Ok(kept
        .into_iter()
        .map(|i| {
            let joints = fingers_at(p.fingers, free, &free.values(&ends[i]));
            Candidate3d {
                unit: ends[i].clone(),
                joints_deg: joints.iter().map(|f| f.joints_deg).collect(),
                predicted: std::array::from_fn(|k| mean[i * 3 + k] as Real),
                predicted_std: std::array::from_fn(|k| (var[i * 3 + k].max(0.0) as Real).sqrt()),
                objective: obj[i] as Real,
            }
        })
        .collect())
}

fn unit_tensor(u: &[Vec<Real>], device: &Device) -> Tensor<2> {
    let width = u.first().map_or(0, Vec::len);
    let flat: Vec<f32> = u.iter().flat_map(|r| r.iter().map(|v| *v as f32)).collect();
    Tensor::from_data(TensorData::new(flat, [u.len(), width]), device)
}

/// Adam on the unit-cube points `starts` down the objective, clamped to the training ranges.
fn descend(
    ens: &Ensemble,
    fixed: &[Real],
    free: &Free3d,
    desired: [Real; 3],
    weights: (Real, Real),
    starts: &[Vec<Real>],
    cfg: &SearchConfig,
) -> Result<Vec<Vec<Real>>, ModelError> {
    let (n, w) = (starts.len(), free.len());
    let device = Device::flex().autodiff();
    let objective = Objective3d::new(ens, fixed, free, desired, weights, n, &device)?;
    let u: Vec<f32> = starts
        .iter()
        .flat_map(|r| r.iter().map(|v| *v as f32))
        .collect();
    let u = descend_in_unit_cube(u, [n, w], cfg.steps, cfg.learning_rate, &device, |ut| {
        let ut = ut.require_grad();
        let grads = objective.score(ut.clone()).objective.sum().backward();
        Some(ut.grad(&grads)?.into_data().iter::<f32>().collect())
    });
    Ok(u.chunks(w)
        .map(|r| r.iter().map(|v| *v as Real).collect())
        .collect())
}

/// How an answer is proven: at which cell, with which run length, how many simulations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Prove3dConfig {
    /// The search's and the first refinement's cell (the surrogate's dataset's).
    pub spacing: Real,
    pub duration_s: Real,
    pub min_contact_time_s: Real,
    /// Search candidates simulated before refining (the best ones).
    pub proofs: usize,
    /// Most simulations of the refinement after them.
    pub refine_simulations: usize,
    /// A proof within this relative miss ends the answer.
    pub tolerance: Real,
    /// A finer cell that proves the answer (`None`: the answer is proven at `spacing`): the
    /// refinement's answer is run there, then Newton steps there start from the Jacobian the
    /// first refinement measured ([`refine_finer`]).
    #[serde(default)]
    pub finer_spacing: Option<Real>,
    /// Most runs at `finer_spacing`.
    #[serde(default = "default_finer_simulations")]
    pub finer_simulations: usize,
}

fn default_finer_simulations() -> usize {
    4
}

impl Prove3dConfig {
    /// At a dataset's cell and run length: two search candidates, up to eight refinement
    /// simulations (three measure the Jacobian), 2% tolerance, no finer cell.
    pub fn at(spacing: Real, duration_s: Real, min_contact_time_s: Real) -> Self {
        Prove3dConfig {
            spacing,
            duration_s,
            min_contact_time_s,
            proofs: 2,
            refine_simulations: 8,
            tolerance: 0.02,
            finer_spacing: None,
            finer_simulations: default_finer_simulations(),
        }
    }

    /// The same, proven at the finer cell `spacing`.
    pub fn proven_at(self, spacing: Real) -> Self {
        Prove3dConfig {
            finer_spacing: Some(spacing),
            ..self
        }
    }

    /// The cell whose runs answer.
    pub fn proof_spacing(&self) -> Real {
        self.finer_spacing.unwrap_or(self.spacing)
    }
}

/// Searches and proves the answer to `q`: the best search candidates whose hands close onto the
/// cube by their kinematics are simulated, then the best of those proofs is refined by
/// simulations ([`refine`]), and, with a finer cell, refined again there ([`refine_finer`]);
/// the answer is the proof at the proving cell with the smallest miss.
pub fn answer_3d(
    ens: &Ensemble,
    fingers: &[Finger3dSpec],
    q: &Query3d,
    search: &SearchConfig,
    prove: &Prove3dConfig,
) -> Result<Answer3d, ModelError> {
    answer_3d_until(ens, fingers, q, search, prove, &|| None)
}

/// [`answer_3d`] with every run asking `stop` before each step: a reason stops that run (its
/// proof `stopped`, not usable) and every later one.
pub fn answer_3d_until(
    ens: &Ensemble,
    fingers: &[Finger3dSpec],
    q: &Query3d,
    search: &SearchConfig,
    prove: &Prove3dConfig,
    stop: &(dyn Fn() -> Option<String> + Sync),
) -> Result<Answer3d, ModelError> {
    let t0 = Instant::now();
    if let Some(h) = prove.finer_spacing {
        if !(h.is_finite() && h > 0.0 && h < prove.spacing) {
            return Err(ModelError::invalid(
                "finer_spacing",
                &format!(
                    "must be a cell finer than the search's {} m, got {h}",
                    prove.spacing
                ),
            ));
        }
    }
    let (fixed, free) = inputs_of(ens, q)?;
    let p = Problem {
        ens,
        fingers,
        q,
        fixed,
        free,
        prove,
        stop,
    };
    let candidates = search_problem(&p, search)?;
    let search_wall_time_s = t0.elapsed().as_secs_f64();
    let on_target = |proof: &Proof3d| {
        proof
            .miss
            .is_some_and(|m| m.relative_norm <= prove.tolerance)
    };
    let mut proofs: Vec<Proof3d> = Vec::new();
    for c in candidates
        .iter()
        .filter(|c| p.closes(&c.unit))
        .take(prove.proofs)
    {
        proofs.push(p.simulate(c.clone(), "search".into(), prove.spacing));
        if proofs.last().is_some_and(on_target) {
            break;
        }
    }
    let (newton, mut stop) = refine(&p, &mut proofs, &on_target);
    if let Some(h) = prove.finer_spacing {
        match newton {
            Some(newton) => stop = refine_finer(&p, newton, h, &mut proofs, &on_target),
            // No subspace to refine in: the best coarse proof is still proven at the finer cell.
            None => {
                if let Some(b) = best_at(&proofs, prove.spacing) {
                    let c = proofs[b].candidate.clone();
                    proofs.push(p.simulate(c, "finer 1".into(), h));
                }
            }
        }
    }
    let chosen = best_at(&proofs, prove.proof_spacing());
    Ok(Answer3d {
        proofs,
        chosen,
        proof_spacing: prove.proof_spacing(),
        stop_reason: stop.to_string(),
        candidates_searched: search.starts,
        search_wall_time_s,
        wall_time_s: t0.elapsed().as_secs_f64(),
    })
}

/// The proof at cell `spacing` with the smallest relative miss.
fn best_at(proofs: &[Proof3d], spacing: Real) -> Option<usize> {
    let m = |k: usize| proofs[k].miss.map_or(Real::INFINITY, |m| m.relative_norm);
    (0..proofs.len())
        .filter(|k| proofs[*k].miss.is_some() && proofs[*k].spacing() == Some(spacing))
        .min_by(|a, b| m(*a).total_cmp(&m(*b)))
}

/// The unit-cube step of the finite differences that measure the refinement's Jacobian
/// (about 1.5 degrees of a joint's range).
const DIFFERENCE_STEP: Real = 0.05;

/// The refinement's state: its three directions in the unit cube (orthonormal), the
/// simulator's Jacobian in their coordinates (column k for direction k), the best point so far
/// with its moment and miss, and the trust radius.
struct Newton {
    directions: Vec<Vec<Real>>,
    a: [[Real; 3]; 3],
    x: Vec<Real>,
    m: [Real; 3],
    miss: Real,
    radius: Real,
}

/// Why a refinement stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Stop {
    OnTarget,
    Budget,
    NoUsableRun,
    NoDirections,
    Singular,
    NoFeasibleStep,
    TrustRegion,
}

impl std::fmt::Display for Stop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Stop::OnTarget => "within the tolerance",
            Stop::Budget => "its simulations were spent",
            Stop::NoUsableRun => "no usable run to start from",
            Stop::NoDirections => "the surrogate's Jacobian has fewer than three independent rows",
            Stop::Singular => "no step in the subspace improves the linear model",
            Stop::NoFeasibleStep => "no step keeps the hand clear of the cube",
            Stop::TrustRegion => "the trust radius shrank below 0.005 without progress",
        })
    }
}

fn moment_of(proof: &Proof3d) -> Option<[Real; 3]> {
    proof
        .sample
        .result_3d
        .as_ref()
        .filter(|_| proof.sample.usable)
        .map(|r| r.mean_moment)
}

/// The refinement of [`answer_3d`] at the search's cell, appending its proofs. The surrogate's
/// Jacobian chooses three directions (its rows, orthonormalised: the joints' combinations that
/// move the moment at all); three simulations a small step along each measure the simulator's
/// own 3x3 Jacobian there (the surrogate's column where no such step keeps the hand clear of
/// the cube or its run is not usable); then Newton steps in that subspace ([`newton_steps`]).
/// Returns the state it ended in (for [`refine_finer`]) and why it stopped. A search proof
/// already on target keeps the surrogate's Jacobian.
fn refine(
    p: &Problem,
    proofs: &mut Vec<Proof3d>,
    on_target: &impl Fn(&Proof3d) -> bool,
) -> (Option<Newton>, Stop) {
    let Some(start) = best_at(proofs, p.prove.spacing) else {
        return (None, Stop::NoUsableRun);
    };
    let Some(m) = moment_of(&proofs[start]) else {
        return (None, Stop::NoUsableRun);
    };
    let x = proofs[start].candidate.unit.clone();
    let miss = proofs[start]
        .miss
        .map_or(Real::INFINITY, |m| m.relative_norm);
    let surrogate = p.jacobian(&x);
    let directions = orthonormal_rows(&surrogate);
    if directions.len() < 3 {
        return (None, Stop::NoDirections);
    }
    // The surrogate's derivative along a direction: the column used where the simulator's
    // cannot be measured.
    let along = |v: &[Real]| -> [Real; 3] {
        std::array::from_fn(|j| (0..v.len()).map(|i| surrogate[i][j] * v[i]).sum())
    };
    let mut a = [[0.0; 3]; 3];
    for (k, v) in directions.iter().enumerate() {
        let column = along(v);
        (0..3).for_each(|j| a[j][k] = column[j]);
    }
    let mut newton = Newton {
        directions,
        a,
        x,
        m,
        miss,
        radius: 0.15,
    };
    if on_target(&proofs[start]) {
        return (Some(newton), Stop::OnTarget);
    }
    let budget = p.prove.refine_simulations;
    let mut used = 0;
    for k in 0..3 {
        if used >= budget {
            return (Some(newton), Stop::Budget);
        }
        let v = newton.directions[k].clone();
        // A step along the direction or against it, halved until the hand starts clear.
        let mut found = None;
        let mut h = DIFFERENCE_STEP;
        for _ in 0..3 {
            for sign in [1.0, -1.0] {
                let point: Vec<Real> = newton
                    .x
                    .iter()
                    .zip(&v)
                    .map(|(a, b)| a + sign * h * b)
                    .collect();
                if found.is_none() && inside(&point) && p.feasible(&point) {
                    found = Some((point, sign * h));
                }
            }
            if found.is_some() {
                break;
            }
            h *= 0.5;
        }
        // No step keeps the hand clear of the cube along this direction: the surrogate's
        // column stays (the Newton steps' runs then correct it by Broyden's update).
        let Some((point, signed_step)) = found else {
            continue;
        };
        used += 1;
        let proof = p.simulate(
            p.candidate_at(&point),
            format!("refine {used}"),
            p.prove.spacing,
        );
        let done = on_target(&proof);
        if let Some(mk) = moment_of(&proof) {
            (0..3).for_each(|j| newton.a[j][k] = (mk[j] - m[j]) / signed_step);
        }
        proofs.push(proof);
        if done {
            break;
        }
    }
    // Newton from the best point so far.
    if let Some(b) = best_at(proofs, p.prove.spacing) {
        if let (Some(mb), Some(mi)) = (moment_of(&proofs[b]), proofs[b].miss) {
            if mi.relative_norm < newton.miss {
                newton.x = proofs[b].candidate.unit.clone();
                (newton.m, newton.miss) = (mb, mi.relative_norm);
            }
        }
    }
    if proofs.last().is_some_and(on_target) {
        return (Some(newton), Stop::OnTarget);
    }
    let stop = newton_steps(
        p,
        &mut newton,
        (&mut used, budget),
        p.prove.spacing,
        "refine",
        proofs,
        on_target,
    );
    (Some(newton), stop)
}

/// The refinement at the finer cell `spacing` (a space mapping with the coarse cell's Jacobian
/// as the first model of the fine one's: Bandler et al. 1994, IEEE Trans. Microw. Theory
/// Tech. 42(12)): the first refinement's answer is run there; unless within the tolerance,
/// Newton steps start there from the Jacobian the first refinement measured (in the same
/// three directions), each step simulated at the finer cell and the Jacobian updated by
/// Broyden's rule. Where the cells' moments differ mostly by an offset that changes slowly
/// with the joints, the first step removes it.
fn refine_finer(
    p: &Problem,
    mut newton: Newton,
    spacing: Real,
    proofs: &mut Vec<Proof3d>,
    on_target: &impl Fn(&Proof3d) -> bool,
) -> Stop {
    let budget = p.prove.finer_simulations;
    if budget == 0 {
        return Stop::Budget;
    }
    let first = p.simulate(p.candidate_at(&newton.x), "finer 1".into(), spacing);
    let start = (moment_of(&first), first.miss);
    let done = on_target(&first);
    proofs.push(first);
    if done {
        return Stop::OnTarget;
    }
    let (Some(m), Some(miss)) = start else {
        return Stop::NoUsableRun;
    };
    (newton.m, newton.miss, newton.radius) = (m, miss.relative_norm, 0.15);
    let mut used = 1;
    newton_steps(
        p,
        &mut newton,
        (&mut used, budget),
        spacing,
        "finer",
        proofs,
        on_target,
    )
}

/// Newton steps in the refinement's subspace at cell `spacing`, each simulated, until `used`
/// reaches the budget: the Jacobian updated by Broyden's rule from each, the step the linear
/// model's best within a trust radius ([`trust_region_step`]) that halves when a run gives less
/// than a quarter of what the model promised and doubles when it gives more than three
/// quarters at the radius, pulled back to hands that start clear of the cube; the best point
/// moves only to a run that misses less. The proofs are named `label N`, N counting `used`.
fn newton_steps(
    p: &Problem,
    n: &mut Newton,
    (used, budget): (&mut usize, usize),
    spacing: Real,
    label: &str,
    proofs: &mut Vec<Proof3d>,
    on_target: &impl Fn(&Proof3d) -> bool,
) -> Stop {
    while *used < budget {
        let residual: [Real; 3] = std::array::from_fn(|k| p.q.desired[k] - n.m[k]);
        let Some(c) = trust_region_step(n.a, residual, n.radius) else {
            return Stop::Singular;
        };
        let target: Vec<Real> = (0..n.x.len())
            .map(|i| {
                (n.x[i] + (0..3).map(|k| c[k] * n.directions[k][i]).sum::<Real>()).clamp(0.0, 1.0)
            })
            .collect();
        let Some(next) = p.pull_back(&n.x, &target) else {
            return Stop::NoFeasibleStep;
        };
        let step: Vec<Real> = next.iter().zip(&n.x).map(|(a, b)| a - b).collect();
        // The step taken, in the subspace's coordinates (clamping and pulling back leave it
        // there only approximately).
        let taken: [Real; 3] =
            std::array::from_fn(|k| (0..step.len()).map(|i| step[i] * n.directions[k][i]).sum());
        let taken_norm2: Real = taken.iter().map(|v| v * v).sum();
        if taken_norm2 < 1e-12 {
            return Stop::NoFeasibleStep;
        }
        *used += 1;
        let proof = p.simulate(p.candidate_at(&next), format!("{label} {used}"), spacing);
        let done = on_target(&proof);
        match (moment_of(&proof), proof.miss) {
            (Some(m_new), Some(new_miss)) => {
                // What the model promised for this step (before Broyden's update) against what
                // the run gave: the trust region's ratio test (Nocedal & Wright 2006, Numerical
                // Optimization, algorithm 4.1).
                let norm3 = |v: [Real; 3]| v.iter().map(|x| x * x).sum::<Real>().sqrt();
                let promised = norm3(residual)
                    - norm3(std::array::from_fn(|j| {
                        residual[j] - (0..3).map(|k| n.a[j][k] * taken[k]).sum::<Real>()
                    }));
                let gained =
                    norm3(residual) - norm3(std::array::from_fn(|j| p.q.desired[j] - m_new[j]));
                let ratio = if promised > 0.0 {
                    gained / promised
                } else {
                    -1.0
                };
                let seen: [Real; 3] = std::array::from_fn(|j| {
                    m_new[j] - n.m[j] - (0..3).map(|k| n.a[j][k] * taken[k]).sum::<Real>()
                });
                for j in 0..3 {
                    for k in 0..3 {
                        n.a[j][k] += seen[j] * taken[k] / taken_norm2;
                    }
                }
                let at_edge = taken_norm2.sqrt() >= 0.9 * n.radius;
                if ratio < 0.25 {
                    n.radius *= 0.5;
                } else if ratio > 0.75 && at_edge {
                    n.radius = (2.0 * n.radius).min(0.5);
                }
                if new_miss.relative_norm < n.miss {
                    (n.x, n.m, n.miss) = (next, m_new, new_miss.relative_norm);
                }
            }
            _ => n.radius *= 0.5,
        }
        proofs.push(proof);
        if done {
            return Stop::OnTarget;
        }
        if n.radius < 0.005 {
            return Stop::TrustRegion;
        }
    }
    Stop::Budget
}

/// Whether a unit-cube point lies inside the training ranges.
fn inside(u: &[Real]) -> bool {
    u.iter().all(|v| (0.0..=1.0).contains(v))
}

/// The three rows of a Jacobian (one column per free variable in `jacobian`'s layout),
/// orthonormalised by Gram-Schmidt; fewer when they are not independent.
fn orthonormal_rows(jacobian: &[[Real; 3]]) -> Vec<Vec<Real>> {
    let mut out: Vec<Vec<Real>> = Vec::new();
    for k in 0..3 {
        let mut v: Vec<Real> = jacobian.iter().map(|row| row[k]).collect();
        for w in &out {
            let d: Real = v.iter().zip(w).map(|(a, b)| a * b).sum();
            v.iter_mut().zip(w).for_each(|(a, b)| *a -= d * b);
        }
        let norm = v.iter().map(|a| a * a).sum::<Real>().sqrt();
        if norm > 1e-12 {
            out.push(v.into_iter().map(|a| a / norm).collect());
        }
    }
    out
}

/// The step `c` within `|c| <= radius` that minimises the linear model's residual
/// `|r - a c|`: the Newton step when it lies inside, else the Levenberg-Marquardt step
/// `(a^T a + lambda I)^-1 a^T r` whose length is the radius (Moré 1978, Lecture Notes in
/// Mathematics 630), lambda found by bisection. Unlike the Newton step cut to the radius, it
/// turns away from the directions the Jacobian barely moves, where a short model residual asks
/// for a long step. `None` when `a^T r` vanishes (no direction improves the model).
fn trust_region_step(a: [[Real; 3]; 3], r: [Real; 3], radius: Real) -> Option<[Real; 3]> {
    let norm = |v: [Real; 3]| v.iter().map(|x| x * x).sum::<Real>().sqrt();
    if let Some(c) = solve3(a, r) {
        if norm(c) <= radius {
            return Some(c);
        }
    }
    let ata: [[Real; 3]; 3] =
        std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[k][i] * a[k][j]).sum()));
    let atr: [Real; 3] = std::array::from_fn(|i| (0..3).map(|k| a[k][i] * r[k]).sum());
    if norm(atr) == 0.0 || !(radius > 0.0) {
        return None;
    }
    let step = |lambda: Real| {
        let mut m = ata;
        (0..3).for_each(|i| m[i][i] += lambda);
        solve3(m, atr)
    };
    // |c(lambda)| falls with lambda; at |a^T r| / radius it is at most the radius.
    let (mut lo, mut hi) = (0.0, norm(atr) / radius);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        match step(mid) {
            Some(c) if norm(c) > radius => lo = mid,
            _ => hi = mid,
        }
    }
    step(hi)
}

/// Solves the 3x3 system `a x = b` by Gaussian elimination with partial pivoting.
fn solve3(mut a: [[Real; 3]; 3], mut b: [Real; 3]) -> Option<[Real; 3]> {
    for c in 0..3 {
        let p = (c..3).max_by(|i, j| a[*i][c].abs().total_cmp(&a[*j][c].abs()))?;
        if a[p][c].abs() < 1e-300 {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..3 {
            let f = a[r][c] / a[c][c];
            for k in c..3 {
                a[r][k] -= f * a[c][k];
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = [0.0; 3];
    for r in (0..3).rev() {
        let tail: Real = (r + 1..3).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - tail) / a[r][r];
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The miss is the difference's norm over the desired norm and the angle between the two;
    /// a vector below the floor has no direction, so no miss.
    #[test]
    fn a_3d_miss_is_a_relative_norm_and_an_angle() {
        let d = [0.0, 0.0, -2e-4];
        let same = Miss3d::of(d, d).expect("defined");
        assert!(same.relative_norm == 0.0 && same.angle_deg.abs() < 1e-6);
        let turned = Miss3d::of([2e-4, 0.0, 0.0], d).expect("defined");
        assert!((turned.relative_norm - 2f64.sqrt()).abs() < 1e-12);
        assert!((turned.angle_deg - 90.0).abs() < 1e-9);
        let short = Miss3d::of([0.0, 0.0, -1e-4], d).expect("defined");
        assert!((short.relative_norm - 0.5).abs() < 1e-12 && short.angle_deg.abs() < 1e-6);
        let opposite = Miss3d::of([0.0, 0.0, 2e-4], d).expect("defined");
        assert!((opposite.angle_deg - 180.0).abs() < 1e-9);
        assert!(Miss3d::of([0.0; 3], d).is_none());
        assert!(Miss3d::of(d, [1e-9, 0.0, 0.0]).is_none());
    }

    /// The refinement's 3x3 solve, with a pivot that must be swapped in; a singular system
    /// has no solution.
    #[test]
    fn the_3x3_solve_pivots() {
        let x = solve3(
            [[0.0, 2.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 3.0]],
            [5.0, 1.0, 10.0],
        )
        .expect("regular");
        assert!(
            (x[0] - 1.0).abs() < 1e-12 && (x[1] - 1.0).abs() < 1e-12 && (x[2] - 3.0).abs() < 1e-12
        );
        assert!(solve3(
            [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 1.0]],
            [1.0; 3]
        )
        .is_none());
    }

    /// The trust-region step: the Newton step when it fits; otherwise a step of the radius's
    /// length whose model residual is no larger than the cut Newton step's, and on a Jacobian
    /// with one weak direction, much smaller; a singular Jacobian still gives a step.
    #[test]
    fn the_trust_region_step_minimises_the_model_within_the_radius() {
        let norm = |v: [Real; 3]| v.iter().map(|x| x * x).sum::<Real>().sqrt();
        let residual = |a: [[Real; 3]; 3], r: [Real; 3], c: [Real; 3]| {
            norm(std::array::from_fn(|j| {
                r[j] - (0..3).map(|k| a[j][k] * c[k]).sum::<Real>()
            }))
        };
        let a = [[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1e-3]];
        let small = [0.02, 0.01, 0.0];
        let c = trust_region_step(a, small, 1.0).expect("step");
        assert!((c[0] - 0.01).abs() < 1e-12 && (c[1] - 0.01).abs() < 1e-12 && c[2].abs() < 1e-12);
        // A residual mostly along the weak direction: Newton asks for a step of 10.
        let r = [0.2, 0.1, 0.01];
        let radius = 0.5;
        let c = trust_region_step(a, r, radius).expect("step");
        assert!((norm(c) - radius).abs() < 1e-9, "{c:?}");
        let newton = solve3(a, r).expect("regular");
        let cut = newton.map(|v| v * radius / norm(newton));
        let (tr, cut_r) = (residual(a, r, c), residual(a, r, cut));
        assert!(tr < 0.5 * cut_r, "trust region {tr} vs cut Newton {cut_r}");
        let singular = [[1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]];
        let c = trust_region_step(singular, [1.0, 1.0, 0.0], 0.1).expect("step");
        assert!((c[0] - 0.1).abs() < 1e-6 && c[1].abs() < 1e-12, "{c:?}");
        assert!(trust_region_step(singular, [0.0, 1.0, 0.0], 0.1).is_none());
    }

    /// The refinement's directions are orthonormal and span the Jacobian's rows; dependent
    /// rows give fewer.
    #[test]
    fn the_refinement_directions_span_the_jacobian_rows() {
        let j: Vec<[Real; 3]> = vec![
            [1.0, 0.0, 2.0],
            [0.0, 3.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.5, 0.0, -1.0],
        ];
        let d = orthonormal_rows(&j);
        assert_eq!(d.len(), 3);
        for a in 0..3 {
            for b in 0..3 {
                let dot: Real = d[a].iter().zip(&d[b]).map(|(x, y)| x * y).sum();
                assert!((dot - if a == b { 1.0 } else { 0.0 }).abs() < 1e-12);
            }
            // Each row of J (a column here) lies in the span.
            let row: Vec<Real> = j.iter().map(|r| r[a]).collect();
            let projected: Vec<Real> = (0..4)
                .map(|i| {
                    (0..3)
                        .map(|k| d[k][i] * d[k].iter().zip(&row).map(|(x, y)| x * y).sum::<Real>())
                        .sum()
                })
                .collect();
            assert!(row
                .iter()
                .zip(&projected)
                .all(|(x, y)| (x - y).abs() < 1e-12));
        }
        let dependent: Vec<[Real; 3]> = vec![[1.0, 2.0, 0.0], [0.0, 0.0, 1.0]];
        assert_eq!(orthonormal_rows(&dependent).len(), 2);
    }
}
