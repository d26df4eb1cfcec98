//! The 3D approach question (thesis section 5.1 case 2 in 3D, issue 34 item 6-7): from where,
//! at what orientation and aperture a given preshape should start closing so that the cube
//! receives a desired mean moment *vector*. The preshape is one of the approach map's
//! families: every finger's distal bend the same, each finger's proximal angle the one that
//! opens the hand to the aperture ([`crate::dataset::proximal_for_aperture`]). Answered as
//! the preshape question is ([`super::answer_3d`]): a search of the approach map's surrogate
//! over the wrist's offset from the cube, the palm's orientation and the aperture, then the
//! refinement by simulations, at the search's cell and at a finer one.

use super::problem::{extrapolated, Problem, Unknowns};
use super::{answer_problem, Answer3d, Prove3dConfig};
use crate::dataset::ApertureCurve;
use crate::model::answer::search::SearchConfig;
use crate::model::error::ModelError;
use crate::model::learn::surrogate::Ensemble;
use serde::{Deserialize, Serialize};
use sim::scene::spec3d::{Finger3dSpec, Object3dSpec};
use sim::units::Real;

/// A 3D approach question: the desired mean moment vector on the cube (N m), the cube, and the
/// preshape's distal bend (degrees, every finger's; the approach map's families are 35, 45, 55
/// and 65).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ApproachQuery3d {
    pub desired: [Real; 3],
    pub object: Object3dSpec,
    pub distal_bend_deg: Real,
}

impl ApproachQuery3d {
    /// The free variables, with the table of the preshape's aperture over its proximal angle.
    pub(super) fn unknowns(&self, fingers: &[Finger3dSpec]) -> Result<Unknowns, ModelError> {
        if !(self.distal_bend_deg.is_finite() && (0.0..=90.0).contains(&self.distal_bend_deg)) {
            return Err(ModelError::invalid(
                "distal_bend_deg",
                &format!(
                    "must be an angle in 0..90 degrees, got {}",
                    self.distal_bend_deg
                ),
            ));
        }
        let curve = ApertureCurve::new(fingers, self.distal_bend_deg).ok_or_else(|| {
            ModelError::invalid(
                "distal_bend_deg",
                &format!(
                    "at a distal bend of {} degrees the fingers overlap at every proximal angle",
                    self.distal_bend_deg
                ),
            )
        })?;
        Ok(Unknowns::Approach {
            distal_bend_deg: self.distal_bend_deg,
            curve,
        })
    }
}

/// Searches and proves the answer to `q` with the approach map's surrogate `ens`: the palm's
/// pose and the aperture, the answer's proof holding the hand's every joint.
pub fn answer_approach_3d(
    ens: &Ensemble,
    fingers: &[Finger3dSpec],
    q: &ApproachQuery3d,
    search: &SearchConfig,
    prove: &Prove3dConfig,
) -> Result<Answer3d, ModelError> {
    answer_approach_3d_until(ens, fingers, q, search, prove, &|| None)
}

/// [`answer_approach_3d`] with every run asking `stop` before each step.
pub fn answer_approach_3d_until(
    ens: &Ensemble,
    fingers: &[Finger3dSpec],
    q: &ApproachQuery3d,
    search: &SearchConfig,
    prove: &Prove3dConfig,
    stop: &(dyn Fn() -> Option<String> + Sync),
) -> Result<Answer3d, ModelError> {
    let unknowns = q.unknowns(fingers)?;
    answer_problem(
        |prove| Problem::new(ens, fingers, &q.object, q.desired, unknowns, prove, stop),
        search,
        prove,
    )
}

/// The question's given inputs (the cube's columns and the distal bend) outside the
/// surrogate's training ranges, by column name.
pub fn extrapolated_approach_3d(
    ens: &Ensemble,
    fingers: &[Finger3dSpec],
    q: &ApproachQuery3d,
) -> Result<Vec<String>, ModelError> {
    extrapolated(ens, &q.object, fingers, &q.unknowns(fingers)?)
}
