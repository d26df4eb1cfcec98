//! The forward surrogate's differentiable objective over the free variables of a map: the
//! miss of the ensemble's mean to the desired moment, its disagreement and the distance outside
//! the training ranges, as burn tensors. The candidate search and the tandem inverse both
//! descend it; the refinement takes its slope.

use super::free::{column_of, outputs_of, row_of, Free};
use super::mlp::Mlp;
use super::schema::{FeatureSchema, Query};
use super::surrogate::Ensemble;
use crate::model::error::ModelError;
use burn::module::Module;
use burn::tensor::{activation, Device, Tensor, TensorData};
use serde::{Deserialize, Serialize};
use sim::scene::spec::HandSpec;
use sim::units::Real;
use std::collections::BTreeMap;

/// Default weight of the squared distance outside the training ranges (unit-cube units).
pub const RANGE_WEIGHT: f64 = 10.0;
/// Default weight of the ensemble's variance (in units of the moment scale squared).
pub const DISAGREEMENT_WEIGHT: f64 = 1.0;

/// Where a candidate answer came from; written as `mlp`, `tandem`, `search`, `search from mlp`,
/// `search from tandem` or `refine N` (the N-th simulation of the refinement).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(into = "String", try_from = "String")]
pub enum Source {
    /// The plain inverse MLP's answer, as it was.
    Mlp,
    /// The tandem inverse's answer, as it was.
    Tandem,
    /// The end of a descent from a random start.
    Search,
    /// The end of a descent from the MLP's answer.
    SearchFromMlp,
    /// The end of a descent from the tandem's answer.
    SearchFromTandem,
    /// The refinement's `n`-th simulated point.
    Refine(usize),
}

impl Source {
    /// What a descent started from this answer is called.
    pub fn searched(self) -> Source {
        match self {
            Source::Mlp => Source::SearchFromMlp,
            Source::Tandem => Source::SearchFromTandem,
            other => other,
        }
    }
}

impl std::fmt::Display for Source {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Source::Mlp => f.write_str("mlp"),
            Source::Tandem => f.write_str("tandem"),
            Source::Search => f.write_str("search"),
            Source::SearchFromMlp => f.write_str("search from mlp"),
            Source::SearchFromTandem => f.write_str("search from tandem"),
            Source::Refine(n) => write!(f, "refine {n}"),
        }
    }
}

impl From<Source> for String {
    fn from(s: Source) -> String {
        s.to_string()
    }
}

impl TryFrom<String> for Source {
    type Error = String;
    fn try_from(s: String) -> Result<Source, String> {
        let fixed = [
            Source::Mlp,
            Source::Tandem,
            Source::Search,
            Source::SearchFromMlp,
            Source::SearchFromTandem,
        ];
        if let Some(f) = fixed.into_iter().find(|f| f.to_string() == s) {
            return Ok(f);
        }
        s.strip_prefix("refine ")
            .and_then(|n| n.parse().ok())
            .map(Source::Refine)
            .ok_or_else(|| format!("unknown candidate source '{s}'"))
    }
}

/// One candidate answer with what the surrogate says of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    pub source: Source,
    pub hand: HandSpec,
    pub outputs: BTreeMap<String, Real>,
    /// The ensemble's mean and spread of the moment (surrogate values, not simulated).
    pub predicted: Real,
    pub predicted_std: Real,
    /// The search objective at the end (lower is better).
    pub objective: Real,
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
pub(crate) struct Objective {
    members: Vec<Mlp>,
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
pub(crate) struct Scored {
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
        let (mean, var) = members_mean_var(&moments);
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

/// The members' mean and (population) variance, element by element.
pub(crate) fn members_mean_var(moments: &[Tensor<2>]) -> (Tensor<2>, Tensor<2>) {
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
    (mean, var)
}

/// Adam on unit-cube points, by hand (the variables are few and the state is plain numbers):
/// `u` holds `rows` points of `width` variables row-major; `gradient` gives the objective's
/// gradient at a tensor of them (`None` ends the descent). Every step is clamped to the unit
/// cube: the surrogate knows nothing outside its training ranges.
pub(crate) fn descend_in_unit_cube(
    mut u: Vec<f32>,
    [rows, width]: [usize; 2],
    steps: usize,
    learning_rate: f64,
    device: &Device,
    gradient: impl Fn(Tensor<2>) -> Option<Vec<f32>>,
) -> Vec<f32> {
    let (mut m1, mut m2) = (vec![0.0f32; u.len()], vec![0.0f32; u.len()]);
    let (b1, b2, lr) = (0.9f32, 0.999f32, learning_rate as f32);
    for step in 1..=steps {
        let ut = Tensor::<2>::from_data(TensorData::new(u.clone(), [rows, width]), device);
        let Some(g) = gradient(ut) else { break };
        for i in 0..u.len() {
            if !g[i].is_finite() {
                continue;
            }
            m1[i] = b1 * m1[i] + (1.0 - b1) * g[i];
            m2[i] = b2 * m2[i] + (1.0 - b2) * g[i] * g[i];
            let mh = m1[i] / (1.0 - b1.powi(step as i32));
            let vh = m2[i] / (1.0 - b2.powi(step as i32));
            u[i] = (u[i] - lr * mh / (vh.sqrt() + 1e-8)).clamp(0.0, 1.0);
        }
    }
    u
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
pub(crate) fn slope(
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

/// Objective, mean and variance of the surrogate at unit-cube points, without gradients.
pub(crate) fn objective_for(
    ens: &Ensemble,
    q: &Query,
    free: &Free,
    disagreement_weight: f64,
    range_weight: f64,
    points: &[[f64; 4]],
) -> Result<(Vec<f32>, Vec<f32>, Vec<f32>), ModelError> {
    let device = Device::flex();
    let queries = vec![q.clone(); points.len()];
    let objective = Objective::new(
        ens,
        &queries,
        free,
        disagreement_weight,
        range_weight,
        &device,
    )?;
    let s = objective.score(unit_tensor(points, &device));
    Ok((values(s.objective), values(s.mean), values(s.var)))
}

/// The candidate at unit-cube point `u`, scored by the surrogate.
pub(crate) fn candidate_at(
    ens: &Ensemble,
    q: &Query,
    template: &HandSpec,
    free: &Free,
    u: &[f64; 4],
    source: Source,
) -> Result<Candidate, ModelError> {
    let (obj, mean, var) = objective_for(ens, q, free, DISAGREEMENT_WEIGHT, RANGE_WEIGHT, &[*u])?;
    let hand = free.hand_at(q, template, u);
    Ok(Candidate {
        source,
        outputs: outputs_of(q, &hand),
        hand,
        predicted: mean[0] as Real,
        predicted_std: (var[0].max(0.0) as Real).sqrt(),
        objective: obj[0] as Real,
    })
}
