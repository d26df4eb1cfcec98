//! The 3D forward surrogate's differentiable objective (issue 34 item 7): the squared relative
//! miss of the ensemble's mean moment *vector* to the desired one, the members' variance in
//! the same units and the squared distance outside the training ranges, as burn tensors over
//! the free variables in the unit cube. The 3D search descends it.
//!
//! Every 3D input column is linear, so the network input is `X = C + (lo + u span) M`: the
//! query's fixed columns `C`, and each free variable placed by `M` into the columns it sets
//! (one finger joint's column, or for a shared angle several).

use super::mlp::Mlp;
use super::objective::members_mean_var;
use super::surrogate::Ensemble;
use crate::model::error::ModelError;
use burn::module::Module;
use burn::tensor::{activation, Device, Tensor, TensorData};
use sim::units::Real;

/// The free variables: for each, its range and the input columns it sets.
#[derive(Debug, Clone, PartialEq)]
pub struct Free3d {
    pub names: Vec<String>,
    pub lo: Vec<Real>,
    pub hi: Vec<Real>,
    pub columns: Vec<Vec<usize>>,
}

impl Free3d {
    pub fn len(&self) -> usize {
        self.names.len()
    }
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }
    /// The physical values at unit-cube point `u`.
    pub fn values(&self, u: &[Real]) -> Vec<Real> {
        (0..self.len())
            .map(|k| self.lo[k] + u[k] * (self.hi[k] - self.lo[k]))
            .collect()
    }
}

/// The moment a relative miss is measured against when the desired moment is near zero: this
/// share of the training data's moment scale.
pub const SCALE_FLOOR_SHARE: Real = 0.05;

pub(crate) struct Objective3d {
    members: Vec<Mlp>,
    /// Per member: input mean, 1/std, output mean and std (rows of one).
    norms: Vec<[Tensor<2>; 4]>,
    fixed: Tensor<2>,
    placing: Tensor<2>,
    lo: Tensor<2>,
    span: Tensor<2>,
    /// Per row: the desired moment, and one over its squared scale.
    desired: Tensor<2>,
    inverse_scale_squared: Tensor<2>,
    disagreement_weight: f32,
    range_weight: f32,
}

/// The objective per row, with the ensemble's mean and variance of each moment component.
pub(crate) struct Scored3d {
    pub objective: Tensor<2>,
    pub mean: Tensor<2>,
    pub var: Tensor<2>,
}

fn row(values: &[f32], device: &Device) -> Tensor<2> {
    Tensor::from_data(TensorData::new(values.to_vec(), [1, values.len()]), device)
}

impl Objective3d {
    /// `fixed` holds the query's physical input row (free columns ignored), `desired` the
    /// moment vector (N m); `rows` is how many points are scored at once.
    pub fn new(
        ens: &Ensemble,
        fixed: &[Real],
        free: &Free3d,
        desired: [Real; 3],
        weights: (Real, Real),
        rows: usize,
        device: &Device,
    ) -> Result<Objective3d, ModelError> {
        let fixed_rows = vec![fixed.to_vec(); rows];
        Objective3d::batch(
            ens,
            &fixed_rows,
            free,
            &vec![desired; rows],
            weights,
            device,
        )
    }

    /// One question per row: row `r` scores its point against its own input row `fixed[r]`
    /// (free columns ignored) and its own desired moment `desired[r]`, each miss relative to
    /// its own desired norm (the tandem trains on many questions at once).
    pub fn batch(
        ens: &Ensemble,
        fixed: &[Vec<Real>],
        free: &Free3d,
        desired: &[[Real; 3]],
        (disagreement_weight, range_weight): (Real, Real),
        device: &Device,
    ) -> Result<Objective3d, ModelError> {
        let w = ens.schema().input_width();
        let rows = fixed.len();
        if fixed.iter().any(|r| r.len() != w) || free.is_empty() || desired.len() != rows {
            return Err(ModelError::invalid(
                "query",
                format!(
                    "{} input rows of widths {:?} and {} desired moments for a surrogate of {w} inputs",
                    rows,
                    fixed.iter().map(Vec::len).collect::<std::collections::BTreeSet<_>>(),
                    desired.len()
                ),
            ));
        }
        let mut m = vec![0.0f32; free.len() * w];
        for (k, cols) in free.columns.iter().enumerate() {
            for col in cols {
                m[k * w + col] = 1.0;
            }
        }
        let fixed_rows: Vec<f32> = fixed
            .iter()
            .flat_map(|r| {
                let mut c: Vec<f32> = r.iter().map(|v| *v as f32).collect();
                for col in free.columns.iter().flatten() {
                    c[*col] = 0.0;
                }
                c
            })
            .collect();
        let norms = ens
            .members
            .iter()
            .map(|mb| {
                let n = &mb.meta;
                let inv: Vec<f32> = n.input_norm.std.iter().map(|s| 1.0 / s).collect();
                [
                    row(&n.input_norm.mean, device),
                    row(&inv, device),
                    row(&n.output_norm.mean, device),
                    row(&n.output_norm.std, device),
                ]
            })
            .collect();
        let inverse_scale_squared: Vec<f32> = desired
            .iter()
            .map(|d| {
                let norm = d.iter().map(|x| x * x).sum::<Real>().sqrt();
                let scale = norm.max(SCALE_FLOOR_SHARE * ens.moment_scale()).max(1e-12);
                (1.0 / (scale * scale)) as f32
            })
            .collect();
        let f32s = |v: &[Real]| v.iter().map(|x| *x as f32).collect::<Vec<f32>>();
        let span: Vec<Real> = free.lo.iter().zip(&free.hi).map(|(l, h)| h - l).collect();
        let desired_rows: Vec<f32> = desired.iter().flat_map(|d| f32s(d)).collect();
        Ok(Objective3d {
            members: ens
                .members
                .iter()
                .map(|mb| mb.model.clone().to_device(device).no_grad())
                .collect(),
            norms,
            fixed: Tensor::from_data(TensorData::new(fixed_rows, [rows, w]), device),
            placing: Tensor::from_data(TensorData::new(m, [free.len(), w]), device),
            lo: row(&f32s(&free.lo), device),
            span: row(&f32s(&span), device),
            desired: Tensor::from_data(TensorData::new(desired_rows, [rows, 3]), device),
            inverse_scale_squared: Tensor::from_data(
                TensorData::new(inverse_scale_squared, [rows, 1]),
                device,
            ),
            disagreement_weight: disagreement_weight as f32,
            range_weight: range_weight as f32,
        })
    }

    /// Scores `u` (`[rows, free]`, unit cube).
    pub fn score(&self, u: Tensor<2>) -> Scored3d {
        let x = u.clone() * self.span.clone() + self.lo.clone();
        let input = self.fixed.clone() + x.matmul(self.placing.clone());
        let moments: Vec<Tensor<2>> = self
            .members
            .iter()
            .zip(&self.norms)
            .map(|(mb, [mean, inv, om, os])| {
                let z = (input.clone() - mean.clone()) * inv.clone();
                mb.forward(z) * os.clone() + om.clone()
            })
            .collect();
        let (mean, var) = members_mean_var(&moments);
        let miss = mean.clone() - self.desired.clone();
        let below = activation::relu(u.clone().neg());
        let above = activation::relu(u.sub_scalar(1.0));
        let out_of_range = (below.clone() * below + above.clone() * above).sum_dim(1);
        let scale = &self.inverse_scale_squared;
        let objective = (miss.clone() * miss).sum_dim(1) * scale.clone()
            + var.clone().sum_dim(1) * scale.clone().mul_scalar(self.disagreement_weight)
            + out_of_range.mul_scalar(self.range_weight);
        Scored3d {
            objective,
            mean,
            var,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    /// Two questions scored in one batch score as each does alone: each row's miss is against
    /// its own desired vector and scale, its inputs its own fixed row.
    #[test]
    fn a_batch_scores_each_row_as_its_own_question() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/approach3d-surrogate");
        let ens = Ensemble::load(&dir).expect("loads");
        let schema = ens.schema();
        let ranges = &ens.members[0].meta.input_ranges;
        let free_names = ["palm_dx", "aperture"];
        let mut free = Free3d {
            names: Vec::new(),
            lo: Vec::new(),
            hi: Vec::new(),
            columns: Vec::new(),
        };
        for n in free_names {
            let [lo, hi] = ranges[n];
            free.names.push(n.into());
            free.lo.push(lo);
            free.hi.push(hi);
            free.columns.push(vec![schema
                .inputs
                .iter()
                .position(|c| c.name == n)
                .expect("col")]);
        }
        let row_at = |share: Real| -> Vec<Real> {
            schema
                .inputs
                .iter()
                .map(|c| {
                    let [lo, hi] = ranges[&c.name];
                    lo + share * (hi - lo)
                })
                .collect()
        };
        let fixed = [row_at(0.3), row_at(0.7)];
        let desired = [[1e-4, -2e-4, 3e-4], [-5e-4, 1e-5, 2e-4]];
        let device = Device::flex();
        let u = [[0.2f32, 0.9], [0.6, 0.1]];
        let score = |o: &Objective3d, rows: &[[f32; 2]]| -> (Vec<f32>, Vec<f32>) {
            let flat: Vec<f32> = rows.iter().flatten().copied().collect();
            let s = o.score(Tensor::from_data(
                TensorData::new(flat, [rows.len(), 2]),
                &device,
            ));
            (
                s.objective.into_data().iter::<f32>().collect(),
                s.mean.into_data().iter::<f32>().collect(),
            )
        };
        let both =
            Objective3d::batch(&ens, &fixed, &free, &desired, (1.0, 10.0), &device).expect("batch");
        let (objective, mean) = score(&both, &u);
        for r in 0..2 {
            let alone =
                Objective3d::new(&ens, &fixed[r], &free, desired[r], (1.0, 10.0), 1, &device)
                    .expect("one");
            let (o, m) = score(&alone, &u[r..r + 1]);
            assert!(
                (o[0] - objective[r]).abs() <= 1e-6 * o[0].abs(),
                "{o:?} {objective:?}"
            );
            assert_eq!(m, mean[3 * r..3 * r + 3].to_vec());
        }
        assert!(objective[0] != objective[1]);
        let e = Objective3d::batch(&ens, &fixed, &free, &desired[..1], (1.0, 0.0), &device);
        assert!(e.is_err(), "one desired moment for two rows");
    }
}
