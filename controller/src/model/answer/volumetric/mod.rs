//! The two 3D questions (thesis section 5.1 in 3D, issue 34 items 6-7): *preshape*, which
//! joint angles of every finger give the cube a desired mean moment *vector* from a given palm
//! pose, and *approach* ([`approach`]), from where, at what orientation and aperture a given
//! preshape should close. Both are answered as in 2D: a neural-adjoint search of the map's 3D
//! forward surrogate (Ren, Padilla and Malof 2020) from many starts inside the training ranges
//! among hands that start clear of the cube ([`problem`]), the best candidates proven by 3D
//! simulations, then a refinement by simulations in the three directions of the free
//! variables that move the moment ([`newton`]); the answer is the proven one closest to the
//! desired vector. Its miss is the relative norm of the difference and the angle between
//! desired and achieved. The inverse MLP's one-run answer ([`inverse`]) is their baseline.

mod approach;
mod inverse;
mod newton;
mod problem;

pub use approach::{
    answer_approach_3d, answer_approach_3d_until, extrapolated_approach_3d, ApproachQuery3d,
};
pub use inverse::{
    answer_mlp_3d, answer_mlp_approach_3d, answer_tandem_3d, answer_tandem_approach_3d,
};
pub use problem::search_3d;

use super::search::SearchConfig;
use crate::dataset::Sample;
use crate::model::error::ModelError;
use crate::model::learn::surrogate::Ensemble;
use newton::{reaim_finer, refine, refine_finer};
use problem::{search_problem, Problem, Unknowns};
use serde::{Deserialize, Serialize};
use sim::scene::spec3d::{Finger3dSpec, Object3dSpec, Palm3dSpec};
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
    /// The moment vector the run was aimed at when that was not the desired one: a re-aimed
    /// refinement's run ([`FinerSteps::Reaim`]) aims at the desired vector less the cells'
    /// offset (N m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aim: Option<[Real; 3]>,
}

impl Proof3d {
    /// The run's mean moment vector (N m), when the run is usable.
    pub fn mean_moment(&self) -> Option<[Real; 3]> {
        self.sample
            .result_3d
            .as_ref()
            .filter(|_| self.sample.usable)
            .map(|r| r.mean_moment)
    }

    /// The run's miss of its aim ([`Proof3d::aim`]), when it was re-aimed and is usable.
    pub fn aim_miss(&self) -> Option<Miss3d> {
        Miss3d::of(self.mean_moment()?, self.aim?)
    }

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
    /// refinement's answer is run there, then the refinement goes on as `finer_steps` says.
    #[serde(default)]
    pub finer_spacing: Option<Real>,
    /// Most runs at `finer_spacing`.
    #[serde(default = "default_finer_simulations")]
    pub finer_simulations: usize,
    /// How the refinement goes on at `finer_spacing`.
    #[serde(default)]
    pub finer_steps: FinerSteps,
}

fn default_finer_simulations() -> usize {
    4
}

/// How the refinement goes on at the finer cell (since 0.4.17).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum FinerSteps {
    /// Newton steps at the finer cell, from the coarse cell's Jacobian, updated by Broyden's
    /// rule (`newton::refine_finer`; the only way until 0.4.16).
    #[default]
    Newton,
    /// The coarse cell's Newton steps re-aimed by the cells' offset, the finer cell only
    /// measuring it (`newton::reaim_finer`).
    Reaim,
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
            finer_steps: FinerSteps::Newton,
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
/// simulations (`newton::refine`), and, with a finer cell, refined again there
/// (`newton::refine_finer`); the answer is the proof at the proving cell with the smallest
/// miss.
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
    let unknowns = Unknowns::Joints {
        palm: q.palm.clone(),
    };
    answer_problem(
        |prove| Problem::new(ens, fingers, &q.object, q.desired, unknowns, prove, stop),
        search,
        prove,
    )
}

/// The question's given inputs (the cube's and the palm's columns) outside the surrogate's
/// training ranges, by column name: an answer there is the surrogate's extrapolation, which
/// the proof then tests.
pub fn extrapolated_3d(ens: &Ensemble, q: &Query3d) -> Result<Vec<String>, ModelError> {
    let unknowns = Unknowns::Joints {
        palm: q.palm.clone(),
    };
    // The preshape question gives no finger's column.
    problem::extrapolated(ens, &q.object, &[], &unknowns)
}

/// Searches and proves the answer to the problem `problem` builds: the search, the best
/// closing candidates simulated, the refinement at the search's cell and, with a finer cell,
/// the refinement there; the answer is the proof at the proving cell with the smallest miss.
fn answer_problem<'a>(
    problem: impl FnOnce(&'a Prove3dConfig) -> Result<Problem<'a>, ModelError>,
    search: &SearchConfig,
    prove: &'a Prove3dConfig,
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
    let p = problem(prove)?;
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
            Some(newton) => {
                stop = match prove.finer_steps {
                    FinerSteps::Newton => refine_finer(&p, newton, h, &mut proofs, &on_target),
                    FinerSteps::Reaim => reaim_finer(&p, newton, h, &mut proofs, &on_target),
                }
            }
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
pub(super) fn best_at(proofs: &[Proof3d], spacing: Real) -> Option<usize> {
    let m = |k: usize| proofs[k].miss.map_or(Real::INFINITY, |m| m.relative_norm);
    (0..proofs.len())
        .filter(|k| proofs[*k].miss.is_some() && proofs[*k].spacing() == Some(spacing))
        .min_by(|a, b| m(*a).total_cmp(&m(*b)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn distance(a: [Real; 3], b: [Real; 3]) -> Real {
        (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<Real>().sqrt()
    }

    /// The refinement at a finer cell keeps its Newton steps at the coarse cell, aimed at the
    /// desired vector less the two cells' offset at the hand the finer cell last ran: a
    /// held-out preshape target of the committed model, searched at its 1 cm and proven at
    /// 8 mm with a tolerance tight enough that it re-aims. After every finer run that misses,
    /// the coarse runs that follow (`reaim N`) are compared with that aim, and the next finer
    /// run is the hand among them (and the one the finer cell ran) nearest to it; the answer is
    /// a finer run.
    #[test]
    fn the_finer_cell_re_aims_the_coarse_one_by_their_offset() {
        let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let ens = Ensemble::load(&repo.join("models/preshape3d-surrogate")).expect("loads");
        let meta = &ens.members[0].meta;
        let fingers = meta.fingers_3d.clone().expect("3D");
        let (manifest, samples) =
            crate::dataset::read_dataset(&repo.join("datasets/preshape3d-five-finger-fast-1800"))
                .expect("reads");
        let held_out = meta.split.test[1];
        let sample = samples
            .iter()
            .find(|s| s.index == held_out)
            .expect("held out");
        let scene = sample.scene_3d.as_ref().expect("3D");
        let q = Query3d {
            desired: sample.result_3d.as_ref().expect("ran").mean_moment,
            object: scene.object.clone().expect("object"),
            palm: scene.hand.as_ref().expect("hand").palm.clone(),
        };
        let mut prove =
            Prove3dConfig::at(manifest.spacing, meta.duration_s, meta.min_contact_time_s)
                .proven_at(0.008);
        (
            prove.refine_simulations,
            prove.finer_simulations,
            prove.tolerance,
        ) = (4, 3, 0.002);
        prove.finer_steps = FinerSteps::Reaim;
        let a = answer_3d(&ens, &fingers, &q, &SearchConfig::default(), &prove).expect("answers");
        let p = &a.proofs;
        let at = |k: usize| p[k].spacing().expect("scene");
        let finer: Vec<usize> = (0..p.len()).filter(|k| at(*k) == 0.008).collect();
        assert!(
            finer.len() >= 2,
            "it re-aimed at least once: {:?}",
            a.stop_reason
        );
        for w in finer.windows(2) {
            let (f, next) = (w[0], w[1]);
            let fine = p[f].mean_moment().expect("usable");
            // The coarse run of the hand the finer cell ran.
            let coarse = (0..f)
                .rev()
                .find(|k| at(*k) == 0.01 && p[*k].candidate.unit == p[f].candidate.unit)
                .expect("the finer cell runs a hand the coarse cell ran");
            let aim: [Real; 3] = std::array::from_fn(|k| {
                q.desired[k] - (fine[k] - p[coarse].mean_moment().expect("usable")[k])
            });
            let reaimed: Vec<usize> = (f + 1..next).collect();
            assert!(!reaimed.is_empty());
            assert!(reaimed
                .iter()
                .all(|k| at(*k) == 0.01 && p[*k].source.starts_with("reaim")));
            // Each re-aimed run records the vector it was aimed at.
            for k in &reaimed {
                let recorded = p[*k].aim.expect("a re-aimed run records its aim");
                assert!(
                    distance(recorded, aim) <= 1e-9 * distance(aim, [0.0; 3]),
                    "run {k}"
                );
            }
            let nearest = std::iter::once(coarse)
                .chain(reaimed.iter().copied())
                .filter(|k| p[*k].mean_moment().is_some())
                .min_by(|a, b| {
                    let d = |k: usize| distance(p[k].mean_moment().expect("usable"), aim);
                    d(*a).total_cmp(&d(*b))
                })
                .expect("a usable coarse run");
            assert_eq!(
                p[next].candidate.unit, p[nearest].candidate.unit,
                "finer run {next}"
            );
        }
        assert!(p
            .iter()
            .filter(|proof| !proof.source.starts_with("reaim"))
            .all(|proof| proof.aim.is_none()));
        let chosen = a.chosen.expect("answered");
        assert_eq!(at(chosen), 0.008);
        assert!(finer
            .iter()
            .all(|k| p[*k].miss.map_or(Real::INFINITY, |m| m.relative_norm)
                >= p[chosen].miss.expect("usable").relative_norm));
    }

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
}
