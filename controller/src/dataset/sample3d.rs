//! What a 3D sample keeps of its run (issue 34 item 6), and the flat features a model sees of
//! a 3D scene. Machine-dependent numbers (wall times) are left out, so a 3D samples file is
//! reproducible byte for byte as a 2D one is.

use super::design3d::aperture_3d;
use serde::{Deserialize, Serialize};
use sim::result::EndReason;
use sim::scene::{Scene3d, Scene3dSpec};
use sim::units::Real;
use sim::Grid3dResult;
use std::collections::BTreeMap;

/// The parts of a [`Grid3dResult`] a 3D dataset keeps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sample3dResult {
    pub end_reason: EndReason,
    pub sim_time_s: Real,
    pub steps: usize,
    pub cells: [usize; 3],
    pub spacing: Real,
    pub cfl: Real,
    /// The forcing's mean force (N) and moment about the centre of gravity (N m) over the run:
    /// the moment vector a 3D model learns.
    pub mean_force: [Real; 3],
    pub mean_moment: [Real; 3],
    /// The last step's, as the result's `force` and `moment`.
    pub force: [Real; 3],
    pub moment: [Real; 3],
    /// The surface integral's cross-check and its face cells' mean moments.
    pub surface_mean_moment: [Real; 3],
    pub cell_moments: Vec<[Real; 3]>,
    pub rotation_axis: Option<[Real; 3]>,
    pub translation: Option<[Real; 3]>,
    pub max_volume_error: Real,
    pub unconverged_solves: usize,
    pub rejected_steps: usize,
}

impl Sample3dResult {
    pub fn from_result(r: &Grid3dResult) -> Self {
        Sample3dResult {
            end_reason: r.end_reason,
            sim_time_s: r.sim_time_s,
            steps: r.steps,
            cells: r.cells,
            spacing: r.spacing,
            cfl: r.cfl,
            mean_force: r.mean_force,
            mean_moment: r.mean_moment,
            force: r.force,
            moment: r.moment,
            surface_mean_moment: r.surface_mean_moment,
            cell_moments: r.cell_moments.clone(),
            rotation_axis: r.tendency.rotation_axis,
            translation: r.tendency.translation,
            max_volume_error: r.max_volume_error,
            unconverged_solves: r.unconverged_solves,
            rejected_steps: r.rejected_steps,
        }
    }
}

/// The flat features of a 3D scene (degrees and metres): the cube's edge and orientation, the
/// wrist relative to the cube's centre, the palm's orientation, every finger's two joint
/// angles (`index_proximal_deg`, `index_distal_deg`, ...) and the aperture
/// ([`aperture_3d`]). Empty for a scene the simulator refuses.
pub fn features_3d(spec: &Scene3dSpec) -> BTreeMap<String, Real> {
    let mut f = BTreeMap::new();
    let Ok(scene) = Scene3d::check(spec) else {
        return f;
    };
    let centre = spec.object.as_ref().map_or([0.0; 3], |o| o.center);
    if let Some(o) = &spec.object {
        f.insert("cube_edge".into(), o.size.map_or(0.0, |s| s[0]));
        for (k, axis) in ["roll", "pitch", "yaw"].iter().enumerate() {
            f.insert(format!("cube_{axis}_deg"), o.orientation_deg[k]);
        }
    }
    if let (Some(h), Some(hand)) = (&spec.hand, &scene.hand) {
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            f.insert(format!("palm_d{axis}"), h.palm.position[k] - centre[k]);
        }
        for (k, axis) in ["roll", "pitch", "yaw"].iter().enumerate() {
            f.insert(format!("palm_{axis}_deg"), h.palm.orientation_deg[k]);
        }
        for finger in &hand.fingers {
            let [p, d] = finger.joints.map(Real::to_degrees);
            f.insert(format!("{}_proximal_deg", finger.name), p);
            f.insert(format!("{}_distal_deg", finger.name), d);
        }
        f.insert("aperture".into(), aperture_3d(hand));
    }
    f
}
