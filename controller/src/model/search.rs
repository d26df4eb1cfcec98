//! Candidate search by neural adjoint (Ren, Padilla and Malof 2020): from many starting points
//! of the training ranges (and from the plain MLP's answer), descend the forward surrogate's
//! error to the desired moment by gradients through burn's autodiff, with penalties for
//! leaving the training ranges and for the ensemble's disagreement; then rank and deduplicate.
//!
//! The free variables are those the map answers: the four joint angles (preshape map), or palm
//! x, palm y, approach angle and the base angle `a` that sets the aperture (approach map: the
//! base joints are `a + s` and `-(a - s)` with the query's asymmetry `s`, the distal joints are
//! the query's). Each is searched as `u` in [0, 1] over its training range.

use super::error::ModelError;
use super::schema::{Answer, FeatureSchema, Query, FORWARD_INPUTS};
use super::surrogate::Ensemble;
use burn::module::Module;
use burn::tensor::{activation, Device, Tensor, TensorData};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use sim::scene::spec::HandSpec;
use sim::units::Real;
use std::collections::BTreeMap;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SearchConfig {
    /// Random starting points (the seeds given by the caller come on top).
    pub starts: usize,
    pub steps: usize,
    /// Adam step in the unit cube of the free variables.
    pub learning_rate: f64,
    /// Weight of the squared distance outside the training ranges (unit-cube units); the
    /// descent also clamps every variable to its range, so this only shapes the gradient.
    pub range_weight: f64,
    /// Weight of the ensemble's variance (in units of the moment scale squared).
    pub disagreement_weight: f64,
    pub seed: u64,
}

impl Default for SearchConfig {
    fn default() -> Self {
        SearchConfig {
            starts: 96,
            steps: 120,
            learning_rate: 0.03,
            range_weight: 10.0,
            disagreement_weight: 1.0,
            seed: 7,
        }
    }
}

/// One candidate answer with what the surrogate says of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    /// `search` (from a random start), `search from mlp` (from a seed), or `mlp` (a seed as
    /// it was).
    pub source: String,
    pub hand: HandSpec,
    pub outputs: BTreeMap<String, Real>,
    /// The ensemble's mean and spread of the moment (surrogate values, not simulated).
    pub predicted: Real,
    pub predicted_std: Real,
    /// The search objective at the end (lower is better).
    pub objective: Real,
}

/// Which physical quantities are free for a map, with their training ranges; the search
/// works in the unit cube `u = (x - lo) / (hi - lo)` of these.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Free {
    pub lo: [f64; 4],
    pub hi: [f64; 4],
}

impl Free {
    pub fn of(ens: &Ensemble, q: &Query) -> Result<Free, ModelError> {
        let names = match q {
            Query::Preshape { .. } => ["t1_deg", "t2_deg", "t3_deg", "t4_deg"],
            Query::Approach { .. } => ["palm_x", "palm_y", "approach_deg", "t1_deg"],
        };
        let ranges = &ens.members[0].meta.input_ranges;
        let mut lo = [0.0; 4];
        let mut hi = [0.0; 4];
        for (k, n) in names.iter().enumerate() {
            let r = ranges.get(*n).ok_or_else(|| {
                ModelError::mismatch("surrogate", format!("no training range for {n}"))
            })?;
            lo[k] = r[0];
            hi[k] = r[1].max(r[0] + 1e-9);
        }
        Ok(Free { lo, hi })
    }
    /// The unit-cube point of the hand's free values, clamped into the ranges.
    pub fn unit_of(&self, q: &Query, h: &HandSpec) -> [f64; 4] {
        let x = free_values(q, h);
        std::array::from_fn(|k| ((x[k] - self.lo[k]) / (self.hi[k] - self.lo[k])).clamp(0.0, 1.0))
    }
    /// The hand at unit-cube point `u`.
    pub fn hand_at(&self, q: &Query, template: &HandSpec, u: &[f64; 4]) -> HandSpec {
        let x: [f64; 4] = std::array::from_fn(|k| self.lo[k] + (self.hi[k] - self.lo[k]) * u[k]);
        hand_of(q, template, &x)
    }
}

/// Index of each forward input's first encoded column.
fn column_of(schema: &FeatureSchema, name: &str) -> usize {
    let mut k = 0;
    for c in &schema.inputs {
        if c.name == name {
            return k;
        }
        k += if c.encoding == super::schema::Encoding::Angle {
            2
        } else {
            1
        };
    }
    k
}

/// The physical forward-input row of free values `x` (physical units) for a query.
fn row_of(q: &Query, x: &[f64; 4]) -> Vec<Real> {
    let mut named = crate::dataset::object_features(q.object());
    match q {
        Query::Preshape { palm, .. } => {
            named.insert("palm_x".into(), palm.position[0]);
            named.insert("palm_y".into(), palm.position[1]);
            named.insert("approach_deg".into(), palm.approach_deg);
            for (k, v) in x.iter().enumerate() {
                named.insert(format!("t{}_deg", k + 1), *v);
            }
        }
        Query::Approach { joints_deg, .. } => {
            let asym = 0.5 * (joints_deg[0] + joints_deg[2]);
            named.insert("palm_x".into(), x[0]);
            named.insert("palm_y".into(), x[1]);
            named.insert("approach_deg".into(), x[2]);
            named.insert("t1_deg".into(), x[3] + asym);
            named.insert("t2_deg".into(), joints_deg[1]);
            named.insert("t3_deg".into(), -(x[3] - asym));
            named.insert("t4_deg".into(), joints_deg[3]);
        }
    }
    FORWARD_INPUTS
        .iter()
        .map(|n| named.get(*n).copied().unwrap_or(0.0))
        .collect()
}

/// The forward-input row of a hand for a query (object from the query).
pub fn forward_row(q: &Query, h: &HandSpec) -> Vec<Real> {
    row_of(q, &free_values(q, h))
}

/// The hand of free values `x` for a query.
fn hand_of(q: &Query, template: &HandSpec, x: &[f64; 4]) -> HandSpec {
    let mut h = template.clone();
    match q {
        Query::Preshape { palm, .. } => {
            h.palm.position = palm.position;
            h.palm.approach_deg = palm.approach_deg;
            h.joints_deg = *x;
        }
        Query::Approach { joints_deg, .. } => {
            let asym = 0.5 * (joints_deg[0] + joints_deg[2]);
            h.palm.position = [x[0], x[1]];
            h.palm.approach_deg = x[2];
            h.joints_deg = [x[3] + asym, joints_deg[1], -(x[3] - asym), joints_deg[3]];
        }
    }
    h
}

/// The free values of a hand (the inverse of [`hand_of`]).
fn free_values(q: &Query, h: &HandSpec) -> [f64; 4] {
    match q {
        Query::Preshape { .. } => h.joints_deg,
        Query::Approach { joints_deg, .. } => {
            let asym = 0.5 * (joints_deg[0] + joints_deg[2]);
            [
                h.palm.position[0],
                h.palm.position[1],
                h.palm.approach_deg,
                h.joints_deg[0] - asym,
            ]
        }
    }
}

/// Outputs as the inverse map would name them, for reporting.
fn outputs_of(q: &Query, h: &HandSpec) -> BTreeMap<String, Real> {
    let mut o = BTreeMap::new();
    match q {
        Query::Preshape { .. } => {
            for (k, j) in h.joints_deg.iter().enumerate() {
                o.insert(format!("t{}_deg", k + 1), *j);
            }
        }
        Query::Approach { .. } => {
            o.insert("palm_x".into(), h.palm.position[0]);
            o.insert("palm_y".into(), h.palm.position[1]);
            o.insert("approach_deg".into(), h.palm.approach_deg);
            o.insert("aperture".into(), crate::dataset::aperture_of_spec(h));
        }
    }
    o
}

fn full(rows: usize, row: &[f32], device: &Device) -> Tensor<2> {
    let flat: Vec<f32> = (0..rows).flat_map(|_| row.iter().copied()).collect();
    Tensor::from_data(TensorData::new(flat, [rows, row.len()]), device)
}

fn column(values: &[f32], device: &Device) -> Tensor<2> {
    Tensor::from_data(TensorData::new(values.to_vec(), [values.len(), 1]), device)
}

/// The surrogate's objective for a batch of queries of one map, differentiable in the free
/// variables `u` (one row per query): the squared miss of the ensemble's mean to each desired
/// moment in units of the moment scale, the members' variance in the same units, and the
/// squared distance outside the unit cube.
///
/// The network input is `X = C + P(x) M`: the fixed columns `C` of each query, and the free
/// quantities `P` (joint angles; or palm x, y, cos and sin of the approach angle and the base
/// angle) placed into their columns by `M`.
pub(super) struct Objective {
    members: Vec<super::mlp::Mlp>,
    norms: Vec<(Tensor<2>, Tensor<2>, f32, f32)>,
    m_t: Tensor<2>,
    c_t: Tensor<2>,
    desired_t: Tensor<2>,
    lo_t: Tensor<2>,
    span_t: Tensor<2>,
    scale: f32,
    approach: bool,
    disagreement_weight: f32,
    range_weight: f32,
}

/// The objective per row, with the ensemble's mean and variance of the moment.
pub(super) struct Scored {
    pub objective: Tensor<2>,
    pub mean: Tensor<2>,
    pub var: Tensor<2>,
}

impl Objective {
    /// `queries` must all be of the ensemble's map; the ensemble's members are frozen.
    pub fn new(
        ens: &Ensemble,
        queries: &[Query],
        free: &Free,
        disagreement_weight: f64,
        range_weight: f64,
        device: &Device,
    ) -> Result<Objective, ModelError> {
        let schema = ens.schema();
        if let Some(q) = queries.iter().find(|q| q.map() != ens.meta.map) {
            return Err(ModelError::invalid(
                "map",
                format!(
                    "the surrogate is for the {} map, the query for the {} map",
                    ens.meta.map.name(),
                    q.map().name()
                ),
            ));
        }
        let n = queries.len();
        let approach = ens.meta.map == crate::dataset::MapKind::Approach;
        let w = schema.input_width();
        let placed: Vec<(usize, f32)> = if approach {
            let (px, py, ac) = (
                column_of(schema, "palm_x"),
                column_of(schema, "palm_y"),
                column_of(schema, "approach_deg"),
            );
            let (t1, t3) = (column_of(schema, "t1_deg"), column_of(schema, "t3_deg"));
            // P = [px, py, cos, sin, a]: t1 = a + s (s already in C), t3 = -a + s.
            vec![
                (px, 1.0),
                (py, 1.0),
                (ac, 1.0),
                (ac + 1, 1.0),
                (t1, 1.0),
                (t3, -1.0),
            ]
        } else {
            (1..=4)
                .map(|k| (column_of(schema, &format!("t{k}_deg")), 1.0))
                .collect()
        };
        let cleared: Vec<usize> = if approach {
            placed[..4].iter().map(|p| p.0).collect()
        } else {
            placed.iter().map(|p| p.0).collect()
        };
        let mut c = Vec::with_capacity(n * w);
        for q in queries {
            let mut row = FeatureSchema::encode(&schema.inputs, &row_of(q, &[0.0; 4]));
            for k in &cleared {
                row[*k] = 0.0;
            }
            c.extend(row);
        }
        let c_t = Tensor::<2>::from_data(TensorData::new(c, [n, w]), device);
        let p_width = if approach { 5 } else { 4 };
        let mut m = vec![0.0f32; p_width * w];
        for (j, (col, sign)) in placed.iter().enumerate() {
            let row = if approach && j >= 4 { 4 } else { j };
            m[row * w + col] = *sign;
        }
        let m_t = Tensor::<2>::from_data(TensorData::new(m, [p_width, w]), device);
        let lo: Vec<f32> = free.lo.iter().map(|v| *v as f32).collect();
        let span: Vec<f32> = free
            .lo
            .iter()
            .zip(&free.hi)
            .map(|(l, h)| (h - l) as f32)
            .collect();
        let norms = ens
            .members
            .iter()
            .map(|mb| {
                let inv: Vec<f32> = mb.meta.input_norm.std.iter().map(|s| 1.0 / s).collect();
                (
                    full(1, &mb.meta.input_norm.mean, device),
                    full(1, &inv, device),
                    mb.meta.output_norm.mean[0],
                    mb.meta.output_norm.std[0],
                )
            })
            .collect();
        let desired: Vec<f32> = queries.iter().map(|q| q.desired() as f32).collect();
        Ok(Objective {
            members: ens
                .members
                .iter()
                .map(|m| m.model.clone().to_device(device).no_grad())
                .collect(),
            norms,
            m_t,
            c_t,
            desired_t: column(&desired, device),
            lo_t: full(1, &lo, device),
            span_t: full(1, &span, device),
            scale: ens.moment_scale().max(1e-9) as f32,
            approach,
            disagreement_weight: disagreement_weight as f32,
            range_weight: range_weight as f32,
        })
    }

    /// Scores `u` (`[queries, 4]`, unit cube).
    pub fn score(&self, u: Tensor<2>) -> Scored {
        let x = u.clone() * self.span_t.clone() + self.lo_t.clone();
        let p = if self.approach {
            let angle = x
                .clone()
                .narrow(1, 2, 1)
                .mul_scalar(std::f32::consts::PI / 180.0);
            Tensor::cat(
                vec![
                    x.clone().narrow(1, 0, 2),
                    angle.clone().cos(),
                    angle.sin(),
                    x.narrow(1, 3, 1),
                ],
                1,
            )
        } else {
            x
        };
        let xp = self.c_t.clone() + p.matmul(self.m_t.clone());
        let moments: Vec<Tensor<2>> = self
            .members
            .iter()
            .zip(&self.norms)
            .map(|(mb, (mean, inv, om, os))| {
                let z = (xp.clone() - mean.clone()) * inv.clone();
                mb.forward(z)
                    .narrow(1, 0, 1)
                    .mul_scalar(*os)
                    .add_scalar(*om)
            })
            .collect();
        let k = moments.len() as f32;
        let mean = moments
            .iter()
            .skip(1)
            .fold(moments[0].clone(), |a, b| a + b.clone())
            .div_scalar(k);
        let var = moments
            .iter()
            .map(|mk| {
                let d = mk.clone() - mean.clone();
                d.clone() * d
            })
            .reduce(|a, b| a + b)
            .map(|v| v.div_scalar(k))
            .unwrap_or_else(|| mean.clone().mul_scalar(0.0));
        let miss = (mean.clone() - self.desired_t.clone()).div_scalar(self.scale);
        let below = activation::relu(u.clone().neg());
        let above = activation::relu(u.sub_scalar(1.0));
        let out_of_range = (below.clone() * below + above.clone() * above).sum_dim(1);
        let objective = miss.clone() * miss
            + var
                .clone()
                .div_scalar(self.scale * self.scale)
                .mul_scalar(self.disagreement_weight)
            + out_of_range.mul_scalar(self.range_weight);
        Scored {
            objective,
            mean,
            var,
        }
    }
}

fn unit_tensor(u: &[[f64; 4]], device: &Device) -> Tensor<2> {
    let flat: Vec<f32> = u.iter().flat_map(|r| r.iter().map(|v| *v as f32)).collect();
    Tensor::from_data(TensorData::new(flat, [u.len(), 4]), device)
}

fn values(t: Tensor<2>) -> Vec<f32> {
    t.into_data().iter::<f32>().collect()
}

/// The surrogate's mean moment at `u` and its gradient in the unit cube: the direction the
/// simulator-in-the-loop refinement first steps along.
pub(super) fn slope(
    ens: &Ensemble,
    q: &Query,
    free: &Free,
    u: &[f64; 4],
) -> Result<(Real, [f64; 4]), ModelError> {
    let device = Device::flex().autodiff();
    let objective = Objective::new(ens, std::slice::from_ref(q), free, 0.0, 0.0, &device)?;
    let ut = unit_tensor(&[*u], &device).require_grad();
    let mean = objective.score(ut.clone()).mean;
    let m = values(mean.clone().detach())[0] as Real;
    let grads = mean.sum().backward();
    let g = ut
        .grad(&grads)
        .map(|g| g.into_data().iter::<f32>().collect::<Vec<f32>>())
        .unwrap_or_else(|| vec![0.0; 4]);
    Ok((m, std::array::from_fn(|k| g[k] as f64)))
}

/// Whether a candidate hand can be simulated (no overlap with the object at the start, inside
/// the tank): the surrogate knows nothing of geometry; the caller's scene check does.
pub type Feasible<'a> = &'a (dyn Fn(&HandSpec) -> bool + Sync);

/// Pulls an infeasible end point back along the straight line towards its feasible start,
/// by bisection, to the last feasible point found (`None` when the start is infeasible too).
fn pull_back(
    free: &Free,
    q: &Query,
    template: &HandSpec,
    feasible: Feasible,
    start: &[f64; 4],
    end: &[f64; 4],
) -> Option<[f64; 4]> {
    let at = |t: f64| -> [f64; 4] { std::array::from_fn(|k| start[k] + t * (end[k] - start[k])) };
    if feasible(&free.hand_at(q, template, end)) {
        return Some(*end);
    }
    if !feasible(&free.hand_at(q, template, start)) {
        return None;
    }
    let (mut ok, mut bad) = (0.0, 1.0);
    for _ in 0..12 {
        let mid = 0.5 * (ok + bad);
        if feasible(&free.hand_at(q, template, &at(mid))) {
            ok = mid;
        } else {
            bad = mid;
        }
    }
    Some(at(ok))
}

/// Searches candidate answers for `q`; `seeds` (e.g. the plain MLP's answer) start the descent
/// too and keep their source name. With `feasible`, random starts are drawn among feasible
/// hands and an end point that is not feasible is pulled back towards its start (then
/// re-scored), so that every candidate returned can be simulated. Returns candidates best
/// first, near-duplicates removed.
pub fn search(
    ens: &Ensemble,
    q: &Query,
    template: &HandSpec,
    seeds: &[(String, Answer)],
    feasible: Option<Feasible>,
    cfg: &SearchConfig,
) -> Result<Vec<Candidate>, ModelError> {
    let free = Free::of(ens, q)?;
    // Starting points in the unit cube: seeds first, then seeded random points.
    let mut sources: Vec<String> = Vec::new();
    let mut u0: Vec<[f64; 4]> = Vec::new();
    for (name, a) in seeds {
        sources.push(format!("search from {name}"));
        u0.push(free.unit_of(q, &a.hand));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
    for _ in 0..cfg.starts {
        // Up to 20 draws for a feasible start; the last draw is kept either way.
        let mut u: [f64; 4] = std::array::from_fn(|_| rng.random::<f64>());
        if let Some(ok) = feasible {
            for _ in 0..20 {
                if ok(&free.hand_at(q, template, &u)) {
                    break;
                }
                u = std::array::from_fn(|_| rng.random::<f64>());
            }
        }
        sources.push("search".into());
        u0.push(u);
    }
    let n = u0.len();
    let device = Device::flex().autodiff();
    let queries = vec![q.clone(); n];
    let objective = Objective::new(
        ens,
        &queries,
        &free,
        cfg.disagreement_weight,
        cfg.range_weight,
        &device,
    )?;
    // Adam on u, by hand: the variables are few and the state is plain numbers.
    let mut u: Vec<f32> = u0
        .iter()
        .flat_map(|r| r.iter().map(|v| *v as f32))
        .collect();
    let (mut m1, mut m2) = (vec![0.0f32; u.len()], vec![0.0f32; u.len()]);
    let (b1, b2, lr) = (0.9f32, 0.999f32, cfg.learning_rate as f32);
    for step in 1..=cfg.steps {
        let ut = Tensor::<2>::from_data(TensorData::new(u.clone(), [n, 4]), &device).require_grad();
        let grads = objective.score(ut.clone()).objective.sum().backward();
        let Some(g) = ut.grad(&grads) else { break };
        let g: Vec<f32> = g.into_data().iter::<f32>().collect();
        for i in 0..u.len() {
            if !g[i].is_finite() {
                continue;
            }
            m1[i] = b1 * m1[i] + (1.0 - b1) * g[i];
            m2[i] = b2 * m2[i] + (1.0 - b2) * g[i] * g[i];
            let mh = m1[i] / (1.0 - b1.powi(step as i32));
            let vh = m2[i] / (1.0 - b2.powi(step as i32));
            u[i] -= lr * mh / (vh.sqrt() + 1e-8);
            // Never leave the training ranges: the surrogate knows nothing outside them.
            u[i] = u[i].clamp(0.0, 1.0);
        }
    }
    let mut ends: Vec<Option<[f64; 4]>> = (0..n)
        .map(|i| Some(std::array::from_fn(|k| u[i * 4 + k] as f64)))
        .collect();
    if let Some(ok) = feasible {
        ends = ends
            .iter()
            .zip(&u0)
            .map(|(end, start)| pull_back(&free, q, template, ok, start, &(*end)?))
            .collect();
    }
    let live: Vec<usize> = (0..n).filter(|i| ends[*i].is_some()).collect();
    if live.is_empty() {
        return Ok(Vec::new());
    }
    let points: Vec<[f64; 4]> = live.iter().filter_map(|i| ends[*i]).collect();
    let scored = objective_for(ens, q, &free, cfg, &points)?;
    let mut order: Vec<usize> = (0..points.len())
        .filter(|i| scored.0[*i].is_finite())
        .collect();
    order.sort_by(|a, b| scored.0[*a].total_cmp(&scored.0[*b]));
    let mut kept: Vec<usize> = Vec::new();
    for i in order {
        let close = kept
            .iter()
            .any(|j| (0..4).all(|k| (points[i][k] - points[*j][k]).abs() < 0.03));
        if !close {
            kept.push(i);
        }
    }
    Ok(kept
        .into_iter()
        .map(|i| {
            let hand = free.hand_at(q, template, &points[i]);
            Candidate {
                source: sources[live[i]].clone(),
                outputs: outputs_of(q, &hand),
                hand,
                predicted: scored.1[i] as Real,
                predicted_std: (scored.2[i].max(0.0) as Real).sqrt(),
                objective: scored.0[i] as Real,
            }
        })
        .collect())
}

/// Objective, mean and variance of the surrogate at unit-cube points, without gradients.
fn objective_for(
    ens: &Ensemble,
    q: &Query,
    free: &Free,
    cfg: &SearchConfig,
    points: &[[f64; 4]],
) -> Result<(Vec<f32>, Vec<f32>, Vec<f32>), ModelError> {
    let device = Device::flex();
    let queries = vec![q.clone(); points.len()];
    let objective = Objective::new(
        ens,
        &queries,
        free,
        cfg.disagreement_weight,
        cfg.range_weight,
        &device,
    )?;
    let s = objective.score(unit_tensor(points, &device));
    Ok((values(s.objective), values(s.mean), values(s.var)))
}

/// The candidate at unit-cube point `u`, scored by the surrogate.
pub(super) fn candidate_at(
    ens: &Ensemble,
    q: &Query,
    template: &HandSpec,
    free: &Free,
    u: &[f64; 4],
    source: &str,
) -> Result<Candidate, ModelError> {
    let (obj, mean, var) = objective_for(ens, q, free, &SearchConfig::default(), &[*u])?;
    let hand = free.hand_at(q, template, u);
    Ok(Candidate {
        source: source.to_string(),
        outputs: outputs_of(q, &hand),
        hand,
        predicted: mean[0] as Real,
        predicted_std: (var[0].max(0.0) as Real).sqrt(),
        objective: obj[0] as Real,
    })
}
