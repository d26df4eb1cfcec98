//! The free variables of each map's answer, and the rows and hands they make: the four joint
//! angles (preshape map), or palm x, palm y, approach angle and the base angle `a` that sets
//! the aperture (approach map: the base joints are `a + s` and `-(a - s)` with the query's
//! asymmetry `s`, the distal joints are the query's). Each is searched as `u` in [0, 1] over
//! its training range.

use super::schema::{Encoding, FeatureSchema, Query, FORWARD_INPUTS};
use super::surrogate::Ensemble;
use crate::model::error::ModelError;
use sim::scene::spec::HandSpec;
use sim::units::Real;
use std::collections::BTreeMap;

/// Which physical quantities are free for a map, with their training ranges; the search
/// works in the unit cube `u = (x - lo) / (hi - lo)` of these.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Free {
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
pub(crate) fn column_of(schema: &FeatureSchema, name: &str) -> usize {
    let mut k = 0;
    for c in &schema.inputs {
        if c.name == name {
            return k;
        }
        k += if c.encoding == Encoding::Angle { 2 } else { 1 };
    }
    k
}

/// The physical forward-input row of free values `x` (physical units) for a query.
pub(crate) fn row_of(q: &Query, x: &[f64; 4]) -> Vec<Real> {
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
pub(crate) fn hand_of(q: &Query, template: &HandSpec, x: &[f64; 4]) -> HandSpec {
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
pub(crate) fn free_values(q: &Query, h: &HandSpec) -> [f64; 4] {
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
pub(crate) fn outputs_of(q: &Query, h: &HandSpec) -> BTreeMap<String, Real> {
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
