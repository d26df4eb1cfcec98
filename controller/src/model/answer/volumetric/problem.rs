//! A 3D question as the search and the refinement see it: the surrogate's row, split into the
//! columns the question gives and the free variables it asks for, and how a point of those
//! variables becomes a hand and a simulated proof. One code for both of the thesis's questions
//! (section 5.1): the preshape (free: every finger's joints) and the approach (free: the palm's
//! pose about the cube and the aperture).

use super::{Candidate3d, Miss3d, Proof3d, Prove3dConfig, Query3d};
use crate::dataset::{label_3d, scene_3d_of, symmetric_preshape, ApertureCurve, MapKind, Sample};
use crate::model::answer::search::SearchConfig;
use crate::model::error::ModelError;
use crate::model::learn::objective::descend_in_unit_cube;
use crate::model::learn::objective3d::{Free3d, Objective3d};
use crate::model::learn::surrogate::Ensemble;
use burn::tensor::{Device, Tensor, TensorData};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use sim::scene::spec3d::{Finger3dSpec, Object3dSpec, Palm3dSpec};
use sim::scene::{Scene3d, Scene3dSpec};
use sim::units::Real;
use std::time::Instant;

/// What a 3D question leaves free, and so how a point of its free variables becomes a hand.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Unknowns {
    /// The preshape question: every finger's two joints; the palm is the question's.
    Joints { palm: Palm3dSpec },
    /// The approach question: the wrist's offset from the cube's centre (`palm_dx`, `_dy`,
    /// `_dz`), the palm's orientation and the aperture; every finger in the symmetric preshape
    /// of the question's distal bend (degrees), its proximal angle the one that opens the hand
    /// to the aperture.
    Approach {
        distal_bend_deg: Real,
        curve: ApertureCurve,
    },
}

/// The palm's columns of the surrogate's row, in [`Palm3dSpec`]'s order.
const PALM_OFFSET_COLUMNS: [&str; 3] = ["palm_dx", "palm_dy", "palm_dz"];
const PALM_ANGLE_COLUMNS: [&str; 3] = ["palm_roll_deg", "palm_pitch_deg", "palm_yaw_deg"];

impl Unknowns {
    /// The value the question gives a surrogate column, `None` for a free one.
    fn given(&self, column: &str, object: &Object3dSpec, fingers: &[Finger3dSpec]) -> Option<Real> {
        let cube = match column {
            "cube_edge" => object.size.map(|s| s[0]),
            "cube_roll_deg" => Some(object.orientation_deg[0]),
            "cube_pitch_deg" => Some(object.orientation_deg[1]),
            "cube_yaw_deg" => Some(object.orientation_deg[2]),
            _ => None,
        };
        if cube.is_some() {
            return cube;
        }
        match self {
            Unknowns::Joints { palm } => {
                if let Some(a) = PALM_OFFSET_COLUMNS.iter().position(|c| *c == column) {
                    Some(palm.position[a] - object.center[a])
                } else {
                    let a = PALM_ANGLE_COLUMNS.iter().position(|c| *c == column)?;
                    Some(palm.orientation_deg[a])
                }
            }
            Unknowns::Approach {
                distal_bend_deg, ..
            } => fingers
                .iter()
                .find(|f| column == format!("{}_distal_deg", f.name))
                .map(|f| -f.base[1].signum() * distal_bend_deg),
        }
    }

    /// The hand at the free variables' physical `values` (named by `free`), or `None` where
    /// the approach's aperture is out of the fingers' reach.
    fn hand(
        &self,
        object: &Object3dSpec,
        fingers: &[Finger3dSpec],
        free: &Free3d,
        values: &[Real],
    ) -> Option<(Palm3dSpec, Vec<Finger3dSpec>)> {
        let get = |name: &str| free.names.iter().position(|n| n == name).map(|k| values[k]);
        match self {
            Unknowns::Joints { palm } => {
                let joint = |name: String| get(&name).unwrap_or(0.0);
                let fingers = fingers
                    .iter()
                    .map(|f| Finger3dSpec {
                        joints_deg: [
                            joint(format!("{}_proximal_deg", f.name)),
                            joint(format!("{}_distal_deg", f.name)),
                        ],
                        ..f.clone()
                    })
                    .collect();
                Some((palm.clone(), fingers))
            }
            Unknowns::Approach {
                distal_bend_deg,
                curve,
            } => {
                let offset: [Real; 3] =
                    std::array::from_fn(|a| get(PALM_OFFSET_COLUMNS[a]).unwrap_or(0.0));
                let orientation: [Real; 3] =
                    std::array::from_fn(|a| get(PALM_ANGLE_COLUMNS[a]).unwrap_or(0.0));
                let aperture = get("aperture")?;
                let a = curve.proximal_for(aperture)?;
                let palm = Palm3dSpec {
                    position: std::array::from_fn(|k| object.center[k] + offset[k]),
                    orientation_deg: orientation,
                    ..Palm3dSpec::default()
                };
                Some((palm, symmetric_preshape(fingers, a, *distal_bend_deg)))
            }
        }
    }
}

/// The surrogate's fixed input row for a question (its free columns zero) and its free
/// variables, each over its training range.
pub(super) fn inputs_of(
    ens: &Ensemble,
    object: &Object3dSpec,
    fingers: &[Finger3dSpec],
    unknowns: &Unknowns,
) -> Result<(Vec<Real>, Free3d), ModelError> {
    let schema = ens.schema();
    let ranges = &ens.members[0].meta.input_ranges;
    if object.size.is_none() {
        return Err(ModelError::invalid(
            "object.size",
            "a 3D question is about a box",
        ));
    }
    let mut fixed = Vec::with_capacity(schema.inputs.len());
    let mut free = Free3d {
        names: Vec::new(),
        lo: Vec::new(),
        hi: Vec::new(),
        columns: Vec::new(),
    };
    for (k, c) in schema.inputs.iter().enumerate() {
        let v = match unknowns.given(&c.name, object, fingers) {
            Some(v) => v,
            None => {
                let [lo, hi] = ranges.get(&c.name).copied().ok_or_else(|| {
                    ModelError::invalid(&c.name, "the surrogate has no training range for it")
                })?;
                free.names.push(c.name.clone());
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

/// The question's given inputs outside the surrogate's training ranges, by column name: an
/// answer there is the surrogate's extrapolation, which the proof then tests.
pub(super) fn extrapolated(
    ens: &Ensemble,
    object: &Object3dSpec,
    fingers: &[Finger3dSpec],
    unknowns: &Unknowns,
) -> Result<Vec<String>, ModelError> {
    let (fixed, free) = inputs_of(ens, object, fingers, unknowns)?;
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

/// A 3D question with what answering it needs: the surrogate's fixed row and free variables,
/// and how its candidates are simulated.
pub(super) struct Problem<'a> {
    pub ens: &'a Ensemble,
    pub fingers: &'a [Finger3dSpec],
    pub object: &'a Object3dSpec,
    pub desired: [Real; 3],
    pub unknowns: Unknowns,
    pub fixed: Vec<Real>,
    pub free: Free3d,
    pub prove: &'a Prove3dConfig,
    /// Asked before every step of every run: a reason stops the run (a service's deadline).
    pub stop: &'a (dyn Fn() -> Option<String> + Sync),
}

/// How far beyond the contact gap a candidate's hand must start (m).
const START_CLEARANCE: Real = 1e-3;

impl<'a> Problem<'a> {
    /// The question's problem: its row and free variables from the surrogate's schema.
    pub fn new(
        ens: &'a Ensemble,
        fingers: &'a [Finger3dSpec],
        object: &'a Object3dSpec,
        desired: [Real; 3],
        unknowns: Unknowns,
        prove: &'a Prove3dConfig,
        stop: &'a (dyn Fn() -> Option<String> + Sync),
    ) -> Result<Self, ModelError> {
        let map = ens.schema().map;
        let asks = match unknowns {
            Unknowns::Joints { .. } => MapKind::Preshape,
            Unknowns::Approach { .. } => MapKind::Approach,
        };
        if map != asks {
            return Err(ModelError::invalid(
                "model",
                &format!(
                    "the {} question needs the {} map's surrogate, this one learned the {} map",
                    asks.name(),
                    asks.name(),
                    map.name()
                ),
            ));
        }
        let (fixed, free) = inputs_of(ens, object, fingers, &unknowns)?;
        Ok(Problem {
            ens,
            fingers,
            object,
            desired,
            unknowns,
            fixed,
            free,
            prove,
            stop,
        })
    }

    /// The value the question gives a model's input column, `None` for a free one.
    pub fn given(&self, column: &str) -> Option<Real> {
        self.unknowns.given(column, self.object, self.fingers)
    }

    /// The hand at unit-cube point `u`.
    fn hand_at(&self, u: &[Real]) -> Option<(Palm3dSpec, Vec<Finger3dSpec>)> {
        self.unknowns
            .hand(self.object, self.fingers, &self.free, &self.free.values(u))
    }

    /// Every finger's joints at unit-cube point `u` (none where the hand cannot be built).
    pub fn joints_at(&self, u: &[Real]) -> Vec<[Real; 2]> {
        self.hand_at(u)
            .map(|(_, fingers)| fingers.iter().map(|f| f.joints_deg).collect())
            .unwrap_or_default()
    }

    /// The scene of unit-cube point `u` at the search's cell.
    fn spec_at(&self, u: &[Real]) -> Option<Scene3dSpec> {
        self.spec_at_cell(u, self.prove.spacing)
    }

    /// The scene of unit-cube point `u` at cell `spacing`.
    fn spec_at_cell(&self, u: &[Real], spacing: Real) -> Option<Scene3dSpec> {
        let (palm, fingers) = self.hand_at(u)?;
        Some(scene_3d_of(
            self.object.clone(),
            palm,
            fingers,
            spacing,
            self.prove.duration_s,
        ))
    }

    /// The candidate at unit-cube point `u` (found by a refinement, not the search: no
    /// objective).
    pub fn candidate_at(&self, u: &[Real]) -> Candidate3d {
        Candidate3d {
            unit: u.to_vec(),
            joints_deg: self.joints_at(u),
            predicted: self.predict(&[u.to_vec()])[0],
            predicted_std: [0.0; 3],
            objective: Real::NAN,
        }
    }

    /// Whether the hand at `u` checks, starts clear of the cube and has not reached the contact
    /// gap by `min_contact_time_s` (by its kinematics): a run the samples would keep.
    pub fn feasible(&self, u: &[Real]) -> bool {
        let Some(spec) = self.spec_at(u) else {
            return false;
        };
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
    pub fn closes(&self, u: &[Real]) -> bool {
        self.spec_at(u)
            .and_then(|spec| Scene3d::check(&spec).ok())
            .and_then(|scene| scene.predicted_contact_time())
            .is_some()
    }

    /// The last feasible point on the segment from a feasible `start` to `end`, by bisection.
    pub fn pull_back(&self, start: &[Real], end: &[Real]) -> Option<Vec<Real>> {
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
    pub fn predict(&self, points: &[Vec<Real>]) -> Vec<[Real; 3]> {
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
    pub fn jacobian(&self, u: &[Real]) -> Vec<[Real; 3]> {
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
    /// A point whose hand cannot be built (an aperture out of reach) is not simulated: its
    /// proof is unusable with the reason.
    pub fn simulate(&self, candidate: Candidate3d, source: String, spacing: Real) -> Proof3d {
        let t = Instant::now();
        let Some(spec) = self.spec_at_cell(&candidate.unit, spacing) else {
            return Proof3d {
                source,
                candidate,
                sample: Sample {
                    index: 0,
                    features: Default::default(),
                    scene: None,
                    usable: false,
                    reason: Some("the aperture is out of the fingers' reach".into()),
                    result: None,
                    scene_3d: None,
                    result_3d: None,
                },
                miss: None,
                stopped: false,
                wall_time_s: t.elapsed().as_secs_f64(),
                aim: None,
            };
        };
        let outcome = Scene3d::check(&spec)
            .map_err(sim::SimError::Scene)
            .and_then(|scene| sim::simulate_3d_until(&scene, self.stop).map(|(r, _)| r));
        let stopped = matches!(outcome, Err(sim::SimError::Stopped { .. }));
        let sample = label_3d(0, spec, outcome, self.prove.min_contact_time_s);
        let miss = sample
            .result_3d
            .as_ref()
            .filter(|_| sample.usable)
            .and_then(|r| Miss3d::of(r.mean_moment, self.desired));
        Proof3d {
            source,
            candidate,
            sample,
            miss,
            stopped,
            wall_time_s: t.elapsed().as_secs_f64(),
            aim: None,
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
    let unknowns = Unknowns::Joints {
        palm: q.palm.clone(),
    };
    let problem = Problem::new(ens, fingers, &q.object, q.desired, unknowns, prove, &|| {
        None
    })?;
    search_problem(&problem, cfg)
}

/// The search of [`search_3d`] for any 3D question.
pub(super) fn search_problem(
    p: &Problem,
    cfg: &SearchConfig,
) -> Result<Vec<Candidate3d>, ModelError> {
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
        .map(|chunk| descend(p.ens, fixed, free, p.desired, weights, chunk, cfg))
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
    let objective = Objective3d::new(p.ens, fixed, free, p.desired, weights, ends.len(), &device)?;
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
        .map(|i| Candidate3d {
            joints_deg: p.joints_at(&ends[i]),
            unit: ends[i].clone(),
            predicted: std::array::from_fn(|k| mean[i * 3 + k] as Real),
            predicted_std: std::array::from_fn(|k| (var[i * 3 + k].max(0.0) as Real).sqrt()),
            objective: obj[i] as Real,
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
