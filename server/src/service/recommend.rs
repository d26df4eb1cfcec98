//! `POST /v1/preshape` and `POST /v1/approach`: the active model's recommendation, proven by
//! re-simulating it with the real simulator; the answer reports the moment it really produces.

use super::problem::{ApiJson, Problem};
use super::simulate::run_scene;
use super::AppState;
use axum::extract::State;
use axum::Json;
use controller::dataset::{MapKind, SampleResult};
use controller::model::{ModelError, Query};
use serde::{Deserialize, Serialize};
use sim::scene::spec::{HandSpec, ObjectSpec, PalmSpec};
use sim::scene::{Preset, SceneSpec};
use sim::units::Real;
use sim::SimError;

/// Largest desired moment accepted (N m per metre); the datasets' moments are below 2.
const MAX_DESIRED: Real = 100.0;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Desired {
    pub moment_z: Real,
}

/// The hand a request is for; refused unless it is the hand the model was trained for.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HandGeometry {
    pub links: [Real; 2],
    pub thickness: Real,
    #[serde(default)]
    pub joint_speeds_rad_s: Option<[Real; 4]>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PreshapeRequest {
    pub desired: Desired,
    pub object: ObjectSpec,
    pub palm: PalmSpec,
    #[serde(default)]
    pub preset: Option<String>,
    #[serde(default)]
    pub hand: Option<HandGeometry>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Preshape {
    pub joints_deg: [Real; 4],
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ApproachRequest {
    pub desired: Desired,
    pub object: ObjectSpec,
    pub preshape: Preshape,
    #[serde(default)]
    pub preset: Option<String>,
    #[serde(default)]
    pub hand: Option<HandGeometry>,
}

/// The re-simulation of an answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Validation {
    /// The re-simulated value of the model's target quantity (`quantity`); `None` when the
    /// answer could not be simulated (see `note`).
    pub moment_z: Option<Real>,
    /// Which simulated quantity `moment_z` and the desired moment are.
    pub quantity: String,
    /// The result's end-window moment, for reference.
    pub end_window_moment_z: Option<Real>,
    pub abs_error: Option<Real>,
    pub rel_error: Option<Real>,
    pub direction_agrees: Option<bool>,
    pub contact_time_s: Option<Real>,
    pub end_reason: Option<String>,
    pub preset: String,
    pub wall_time_s: f64,
    pub note: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelInfo {
    pub name: String,
    pub version: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PreshapeAnswer {
    pub joints_deg: [Real; 4],
    pub validation: Validation,
    pub model: ModelInfo,
    pub extrapolation: bool,
    /// The inputs outside the model's training ranges.
    pub extrapolated: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PalmAnswer {
    pub position: [Real; 2],
    pub approach_deg: Real,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ApproachAnswer {
    pub palm: PalmAnswer,
    pub aperture: Real,
    pub joints_deg: [Real; 4],
    pub validation: Validation,
    pub model: ModelInfo,
    pub extrapolation: bool,
    pub extrapolated: Vec<String>,
}

fn preset_of(p: &Option<String>) -> Result<Preset, Problem> {
    match p {
        None => Ok(Preset::Fast),
        Some(s) => Preset::parse(s).ok_or_else(|| {
            Problem::unprocessable("preset", format!("unknown preset '{s}'; expected fast, standard or accurate"))
        }),
    }
}

fn check_desired(d: &Desired) -> Result<(), Problem> {
    if !d.moment_z.is_finite() || d.moment_z.abs() > MAX_DESIRED {
        return Err(Problem::unprocessable(
            "desired.moment_z",
            format!("must be a finite moment within +-{MAX_DESIRED} N m per metre"),
        ));
    }
    Ok(())
}

/// The object alone must make a valid scene; its errors name `object.*` fields.
fn check_object(object: &ObjectSpec) -> Result<(), Problem> {
    let spec = SceneSpec {
        object: Some(object.clone()),
        hand: None,
        ..SceneSpec::default()
    };
    sim::Scene::check(&spec).map(|_| ()).map_err(|e| Problem::unprocessable(e.field, e.reason))
}

fn model_problem(e: ModelError) -> Problem {
    match e {
        ModelError::Invalid { field, reason } | ModelError::Mismatch { field, reason } => {
            Problem::unprocessable(field, reason)
        }
        other => Problem::internal(other.to_string()),
    }
}

/// The request's hand against the model's: links, thickness, palm width and joint speeds.
fn hand_for(template: &HandSpec, palm_width: Option<Real>, hand: &Option<HandGeometry>) -> HandSpec {
    let mut h = template.clone();
    if let Some(w) = palm_width {
        h.palm.width = w;
    }
    if let Some(g) = hand {
        h.links = g.links;
        h.thickness = g.thickness;
        if let Some(s) = g.joint_speeds_rad_s {
            h.joint_speeds_rad_s = s;
        }
    }
    h
}

struct Proven {
    prediction: controller::model::Prediction,
    validation: Validation,
    model: ModelInfo,
}

async fn recommend(
    state: &AppState,
    query: Query,
    hand: HandSpec,
    preset: Preset,
) -> Result<Proven, Problem> {
    let map = query.map();
    let model = state.registry.active(map).ok_or_else(|| {
        Problem::unavailable(format!("no model is loaded for the {} map", map.name()))
    })?;
    let ck = &model.checkpoint;
    ck.check_hand(&hand).map_err(model_problem)?;
    let prediction = ck.predict(&query).map_err(model_problem)?;
    let spec = ck.scene_for(&query, &prediction.answer, preset);
    let t0 = std::time::Instant::now();
    let simulated = run_scene(state, spec).await?;
    let wall_time_s = t0.elapsed().as_secs_f64();
    let target = ck.meta.schema.target;
    let desired = query.desired();
    let mut v = Validation {
        moment_z: None,
        quantity: target.name().into(),
        end_window_moment_z: None,
        abs_error: None,
        rel_error: None,
        direction_agrees: None,
        contact_time_s: None,
        end_reason: None,
        preset: preset.name().into(),
        wall_time_s,
        note: None,
    };
    match simulated {
        Ok(r) => {
            let actual = target.of(&SampleResult::from_result(&r));
            v.moment_z = Some(actual);
            v.end_window_moment_z = Some(r.moment_z);
            v.abs_error = Some((actual - desired).abs());
            v.rel_error = Some((actual - desired).abs() / desired.abs().max(Real::MIN_POSITIVE));
            v.direction_agrees = Some(actual.signum() == desired.signum());
            v.contact_time_s = r.contact_time_s;
            v.end_reason = Some(format!("{:?}", r.end_reason).to_lowercase());
            if r.contact_time_s.is_none() {
                v.note = Some("the fingers did not touch the object within the simulated time".into());
            }
            if let Some(rel) = v.rel_error {
                state
                    .metrics
                    .resim_rel_error
                    .get_or_create(&super::metrics::PresetLabels {
                        map: map.name().into(),
                        preset: preset.name().into(),
                    })
                    .observe(rel);
            }
        }
        Err(SimError::Stopped { time_s, reason }) => {
            return Err(Problem::timeout(format!(
                "the re-simulation stopped at t = {time_s:.3} s: {reason}"
            )))
        }
        Err(e) => v.note = Some(format!("the recommended hand could not be simulated: {e}")),
    }
    Ok(Proven {
        prediction,
        validation: v,
        model: ModelInfo {
            name: model.name.clone(),
            version: model.version.clone(),
        },
    })
}

pub async fn preshape(
    State(state): State<AppState>,
    ApiJson(req): ApiJson<PreshapeRequest>,
) -> Result<Json<PreshapeAnswer>, Problem> {
    check_desired(&req.desired)?;
    let preset = preset_of(&req.preset)?;
    check_object(&req.object)?;
    let template = state
        .registry
        .active(MapKind::Preshape)
        .map(|m| m.checkpoint.meta.hand.clone())
        .ok_or_else(|| Problem::unavailable("no model is loaded for the preshape map"))?;
    let hand = hand_for(&template, Some(req.palm.width), &req.hand);
    let query = Query::Preshape {
        desired: req.desired.moment_z,
        object: req.object,
        palm: req.palm,
    };
    let p = recommend(&state, query, hand, preset).await?;
    Ok(Json(PreshapeAnswer {
        joints_deg: p.prediction.answer.hand.joints_deg,
        extrapolation: p.prediction.extrapolation(),
        extrapolated: p.prediction.extrapolated,
        validation: p.validation,
        model: p.model,
    }))
}

pub async fn approach(
    State(state): State<AppState>,
    ApiJson(req): ApiJson<ApproachRequest>,
) -> Result<Json<ApproachAnswer>, Problem> {
    check_desired(&req.desired)?;
    let preset = preset_of(&req.preset)?;
    check_object(&req.object)?;
    if let Some(k) = req.preshape.joints_deg.iter().position(|j| !j.is_finite() || j.abs() > 180.0) {
        return Err(Problem::unprocessable(
            format!("preshape.joints_deg[{k}]"),
            "must be an angle within +-180 degrees",
        ));
    }
    let template = state
        .registry
        .active(MapKind::Approach)
        .map(|m| m.checkpoint.meta.hand.clone())
        .ok_or_else(|| Problem::unavailable("no model is loaded for the approach map"))?;
    let hand = hand_for(&template, None, &req.hand);
    let query = Query::Approach {
        desired: req.desired.moment_z,
        object: req.object,
        joints_deg: req.preshape.joints_deg,
    };
    let p = recommend(&state, query, hand, preset).await?;
    let h = &p.prediction.answer.hand;
    Ok(Json(ApproachAnswer {
        palm: PalmAnswer {
            position: h.palm.position,
            approach_deg: h.palm.approach_deg,
        },
        aperture: p.prediction.answer.outputs.get("aperture").copied().unwrap_or(0.0),
        joints_deg: h.joints_deg,
        extrapolation: p.prediction.extrapolation(),
        extrapolated: p.prediction.extrapolated,
        validation: p.validation,
        model: p.model,
    }))
}
