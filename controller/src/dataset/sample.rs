//! One line of `samples.jsonl`: a forward simulation stored in full, minus anything that
//! depends on the machine (wall times), so the file is reproducible byte for byte.

use serde::{Deserialize, Serialize};
use sim::result::{Diagnostics, EndReason, HandSummary, Tendency};
use sim::scene::spec::{ObjectSpec, ShapeKind};
use sim::scene::{Method, SceneSpec};
use sim::units::Real;
use sim::SimResult;
use std::collections::BTreeMap;

fn scene_named_sph_if_unnamed<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<Option<SceneSpec>, D::Error> {
    let mut scene: Option<SceneSpec> = Option::deserialize(d)?;
    if let Some(s) = scene.as_mut() {
        if s.numerics.method == Method::Auto {
            s.numerics.method = Method::Sph;
        }
    }
    Ok(scene)
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Position in the design, 0-based.
    pub index: usize,
    /// Flat named inputs for learning (degrees and metres; `object_circle` is 0 or 1).
    pub features: BTreeMap<String, Real>,
    /// The whole scene that was simulated, naming its method. Samples written before 0.4.0
    /// left the method out when it was SPH, then the default; read back, such a scene names
    /// SPH, not the `auto` an unnamed method now means.
    #[serde(deserialize_with = "scene_named_sph_if_unnamed", default)]
    pub scene: Option<SceneSpec>,
    /// Whether training should use the sample.
    pub usable: bool,
    /// Why not, when it is not.
    pub reason: Option<String>,
    pub result: Option<SampleResult>,
    /// A 3D sample's scene (since 0.4.10; absent in 2D samples, whose `scene` it replaces).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scene_3d: Option<sim::scene::Scene3dSpec>,
    /// A 3D sample's result, in place of `result`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub result_3d: Option<super::sample3d::Sample3dResult>,
}

/// The parts of a [`SimResult`] a dataset keeps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SampleResult {
    pub end_reason: EndReason,
    pub contact_time_s: Option<Real>,
    pub steps: u64,
    pub sim_time_s: Real,
    pub moment_z: Real,
    /// Mean moment over the whole run: reproducible across resolutions where `moment_z` is
    /// not (docs/accuracy-and-cost.md).
    pub mean_moment_z: Real,
    pub angular_impulse_z: Real,
    pub force: [Real; 2],
    pub cell_moments: Vec<Real>,
    pub tendency: Tendency,
    pub diagnostics: Diagnostics,
    pub hand: Option<HandSummary>,
}

impl SampleResult {
    pub fn from_result(r: &SimResult) -> Self {
        SampleResult {
            end_reason: r.end_reason,
            contact_time_s: r.contact_time_s,
            steps: r.steps,
            sim_time_s: r.sim_time_s,
            moment_z: r.moment_z,
            mean_moment_z: r.mean_moment_z,
            angular_impulse_z: r.angular_impulse_z,
            force: r.force,
            cell_moments: r.cell_moments.clone(),
            tendency: r.tendency.clone(),
            diagnostics: r.diagnostics.clone(),
            hand: r.hand.clone(),
        }
    }
}

/// The flat features of a scene: what a model sees of it.
pub fn features(scene: &SceneSpec) -> BTreeMap<String, Real> {
    let mut f = scene
        .object
        .as_ref()
        .map(object_features)
        .unwrap_or_default();
    if let Some(h) = &scene.hand {
        f.insert("palm_x".into(), h.palm.position[0]);
        f.insert("palm_y".into(), h.palm.position[1]);
        f.insert("approach_deg".into(), h.palm.approach_deg);
        for (k, j) in h.joints_deg.iter().enumerate() {
            f.insert(format!("t{}_deg", k + 1), *j);
        }
        f.insert(
            "aperture".into(),
            crate::dataset::design::aperture_of_spec(h),
        );
    }
    f
}

/// The flat features of an object: shape flag, size across and along, centre and angle.
pub fn object_features(o: &ObjectSpec) -> BTreeMap<String, Real> {
    let mut f = BTreeMap::new();
    let circle = o.shape == ShapeKind::Circle;
    f.insert("object_circle".into(), if circle { 1.0 } else { 0.0 });
    let (w, h) = if circle {
        let d = 2.0 * o.radius.unwrap_or(0.1);
        (d, d)
    } else {
        (o.width.unwrap_or(0.2), o.height.unwrap_or(0.2))
    };
    f.insert("object_width".into(), w);
    f.insert("object_height".into(), h);
    f.insert("object_x".into(), o.center[0]);
    f.insert("object_y".into(), o.center[1]);
    f.insert("object_angle_deg".into(), o.angle_deg);
    f
}
