//! The 3D answers of one network pass, proven by one simulation at the proof's cell: the
//! inverse MLP's, the thesis's own controller (section 5.1) in 3D, which maps the desired
//! moment vector and what the question gives straight to what it asks; and the tandem's
//! (since 0.4.13), the same map trained through the surrogate. They are the baselines the
//! search and the refinement are measured against (the four-mode comparison).

use super::approach::ApproachQuery3d;
use super::problem::{Problem, Unknowns};
use super::{Answer3d, Prove3dConfig, Query3d};
use crate::model::error::ModelError;
use crate::model::learn::checkpoint::Checkpoint;
use crate::model::learn::schema::{Role, Target, MOMENT_COLUMNS_3D};
use crate::model::learn::surrogate::Ensemble;
use crate::model::learn::tandem3d::Tandem3d;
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
    answer_network(
        &preshape_problem(ens, fingers, q, prove)?,
        Network::Mlp(inverse),
    )
}

/// The 3D approach question answered by `inverse` (a 3D inverse MLP of the approach map).
pub fn answer_mlp_approach_3d(
    ens: &Ensemble,
    inverse: &Checkpoint,
    fingers: &[Finger3dSpec],
    q: &ApproachQuery3d,
    prove: &Prove3dConfig,
) -> Result<Answer3d, ModelError> {
    answer_network(
        &approach_problem(ens, fingers, q, prove)?,
        Network::Mlp(inverse),
    )
}

/// The 3D preshape question answered by a 3D tandem of the preshape map (trained through
/// `ens`), proven by one run at `prove`'s proving cell (since 0.4.13).
pub fn answer_tandem_3d(
    ens: &Ensemble,
    tandem: &Tandem3d,
    fingers: &[Finger3dSpec],
    q: &Query3d,
    prove: &Prove3dConfig,
) -> Result<Answer3d, ModelError> {
    answer_network(
        &preshape_problem(ens, fingers, q, prove)?,
        Network::Tandem(tandem),
    )
}

/// The 3D approach question answered by a 3D tandem of the approach map (since 0.4.13).
pub fn answer_tandem_approach_3d(
    ens: &Ensemble,
    tandem: &Tandem3d,
    fingers: &[Finger3dSpec],
    q: &ApproachQuery3d,
    prove: &Prove3dConfig,
) -> Result<Answer3d, ModelError> {
    answer_network(
        &approach_problem(ens, fingers, q, prove)?,
        Network::Tandem(tandem),
    )
}

/// A one-pass answer's runs are not stopped by a deadline.
fn never() -> Option<String> {
    None
}

fn preshape_problem<'a>(
    ens: &'a Ensemble,
    fingers: &'a [Finger3dSpec],
    q: &'a Query3d,
    prove: &'a Prove3dConfig,
) -> Result<Problem<'a>, ModelError> {
    let unknowns = Unknowns::Joints {
        palm: q.palm.clone(),
    };
    Problem::new(ens, fingers, &q.object, q.desired, unknowns, prove, &never)
}

fn approach_problem<'a>(
    ens: &'a Ensemble,
    fingers: &'a [Finger3dSpec],
    q: &'a ApproachQuery3d,
    prove: &'a Prove3dConfig,
) -> Result<Problem<'a>, ModelError> {
    let unknowns = q.unknowns(fingers)?;
    Problem::new(ens, fingers, &q.object, q.desired, unknowns, prove, &never)
}

/// A network that answers a 3D question in one pass.
enum Network<'a> {
    /// The inverse MLP, fitted to the dataset's answers.
    Mlp(&'a Checkpoint),
    /// The tandem, trained through the surrogate.
    Tandem(&'a Tandem3d),
}

fn answer_network(p: &Problem, network: Network) -> Result<Answer3d, ModelError> {
    let t0 = Instant::now();
    let (schema, field, source) = match &network {
        Network::Mlp(ck) => (&ck.meta.schema, "inverse", "mlp"),
        Network::Tandem(t) => (&t.meta.schema, "tandem", "tandem"),
    };
    let surrogate_map = p.ens.schema().map;
    if schema.role != Role::Inverse
        || schema.target != Target::MeanMoment
        || schema.map != surrogate_map
    {
        return Err(ModelError::invalid(
            field,
            format!(
                "not a 3D {source} of the {} map (it is a {:?} model of the {} map, target {})",
                surrogate_map.name(),
                schema.role,
                schema.map.name(),
                schema.target.name()
            ),
        ));
    }
    if let Network::Tandem(t) = &network {
        if !t.trained_through(p.ens) {
            return Err(ModelError::invalid(
                "tandem",
                format!(
                    "it was trained through the surrogate {}, not this one",
                    t.meta.surrogate
                ),
            ));
        }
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
    let outputs = match &network {
        Network::Mlp(ck) => ck
            .forward_physical(&[row], &Device::flex())
            .pop()
            .unwrap_or_default(),
        Network::Tandem(t) => t.answer(&row),
    };
    // The network's values in the surrogate's unit cube (an MLP's outside it where it
    // extrapolates; a tandem's inside by its sigmoid).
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
                    ModelError::invalid(name, format!("the {source} does not answer this variable"))
                })?;
            Ok((outputs[j] - p.free.lo[k]) / (p.free.hi[k] - p.free.lo[k]))
        })
        .collect::<Result<Vec<_>, ModelError>>()?;
    let search_wall_time_s = t0.elapsed().as_secs_f64();
    let proof = p.simulate(p.candidate_at(&u), source.into(), p.prove.proof_spacing());
    let chosen = proof.miss.map(|_| 0);
    Ok(Answer3d {
        proofs: vec![proof],
        chosen,
        proof_spacing: p.prove.proof_spacing(),
        stop_reason: format!("the {source}'s answer, simulated once"),
        candidates_searched: 0,
        search_wall_time_s,
        wall_time_s: t0.elapsed().as_secs_f64(),
    })
}
