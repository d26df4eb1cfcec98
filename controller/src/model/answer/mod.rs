//! Answering a query with the learned maps: the inverse MLP's prediction, the candidate search
//! through the surrogate, the proof of each candidate by the simulator, the refinement with the
//! simulator in the loop, the recommendation that chooses among them, its correction by a finer resolution, and the evaluation of a
//! model by re-simulating its answers to held-out targets.

pub(crate) mod correct;
pub(crate) mod evaluate;
pub(crate) mod evaluate3d;
pub(crate) mod predict;
pub(crate) mod proof;
pub(crate) mod recommend;
pub(crate) mod refine;
pub(crate) mod search;
pub(crate) mod volumetric;
