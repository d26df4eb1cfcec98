//! The 3D inverse MLP's answer, the thesis's own controller (section 5.1) in 3D: the network
//! maps the desired moment vector and what the question gives straight to what it asks, and
//! one simulation at the proof's cell proves it. It is the baseline the search and the
//! refinement are measured against (the four-mode comparison).

use super::approach::ApproachQuery3d;
use super::problem::{Problem, Unknowns};
use super::{Answer3d, Prove3dConfig, Query3d};
use crate::model::error::ModelError;
use crate::model::learn::checkpoint::Checkpoint;
use crate::model::learn::schema::{Role, Target, MOMENT_COLUMNS_3D};
use crate::model::learn::surrogate::Ensemble;
use burn::tensor::Device;
use sim::scene::spec3d::Finger3dSpec;
use std::time::Instant;

/// The 3D preshape question answered by `inverse` (a 3D inverse MLP of the preshape map),
/// proven by one run at `prove`'s proving cell. `ens`, the map's surrogate, gives the free
/// variables' order and ranges, as for the search.
pub fn answer_mlp_3d(
    ens: &Ensemble,
    inverse: &Checkpoint,
    fingers: &[Finger3dSpec],
    q: &Query3d,
    prove: &Prove3dConfig,
) -> Result<Answer3d, ModelError> {
    let unknowns = Unknowns::Joints {
        palm: q.palm.clone(),
    };
    let p = Problem::new(ens, fingers, &q.object, q.desired, unknowns, prove, &|| {
        None
    })?;
    answer_mlp(&p, inverse)
}

/// The 3D approach question answered by `inverse` (a 3D inverse MLP of the approach map).
pub fn answer_mlp_approach_3d(
    ens: &Ensemble,
    inverse: &Checkpoint,
    fingers: &[Finger3dSpec],
    q: &ApproachQuery3d,
    prove: &Prove3dConfig,
) -> Result<Answer3d, ModelError> {
    let unknowns = q.unknowns(fingers)?;
    let p = Problem::new(ens, fingers, &q.object, q.desired, unknowns, prove, &|| {
        None
    })?;
    answer_mlp(&p, inverse)
}

fn answer_mlp(p: &Problem, inverse: &Checkpoint) -> Result<Answer3d, ModelError> {
    let t0 = Instant::now();
    let schema = &inverse.meta.schema;
    let surrogate_map = p.ens.schema().map;
    if schema.role != Role::Inverse
        || schema.target != Target::MeanMoment
        || schema.map != surrogate_map
    {
        return Err(ModelError::invalid(
            "inverse",
            &format!(
                "not a 3D inverse MLP of the {} map (it is a {:?} model of the {} map, target {})",
                surrogate_map.name(),
                schema.role,
                schema.map.name(),
                schema.target.name()
            ),
        ));
    }
    let row = schema
        .inputs
        .iter()
        .map(
            |c| match MOMENT_COLUMNS_3D.iter().position(|m| *m == c.name) {
                Some(k) => Ok(p.desired[k]),
                None => p.given(&c.name).ok_or_else(|| {
                    ModelError::invalid(&c.name, "the question does not give this input")
                }),
            },
        )
        .collect::<Result<Vec<_>, _>>()?;
    let outputs = inverse
        .forward_physical(&[row], &Device::flex())
        .pop()
        .unwrap_or_default();
    // The MLP's values in the surrogate's unit cube (outside it where the MLP extrapolates).
    let u = p
        .free
        .names
        .iter()
        .enumerate()
        .map(|(k, name)| {
            let j = schema
                .outputs
                .iter()
                .position(|c| c.name == *name)
                .ok_or_else(|| {
                    ModelError::invalid(name, "the inverse MLP does not answer this variable")
                })?;
            Ok((outputs[j] - p.free.lo[k]) / (p.free.hi[k] - p.free.lo[k]))
        })
        .collect::<Result<Vec<_>, ModelError>>()?;
    let search_wall_time_s = t0.elapsed().as_secs_f64();
    let proof = p.simulate(p.candidate_at(&u), "mlp".into(), p.prove.proof_spacing());
    let chosen = proof.miss.map(|_| 0);
    Ok(Answer3d {
        proofs: vec![proof],
        chosen,
        proof_spacing: p.prove.proof_spacing(),
        stop_reason: "the MLP's answer, simulated once".into(),
        candidates_searched: 0,
        search_wall_time_s,
        wall_time_s: t0.elapsed().as_secs_f64(),
    })
}
