//! `POST /v1/preshape` with `"dimension": 3` (since 0.4.11, issue 34 item 7): the 3D preshape
//! question (a desired mean moment vector on a cube, the cube, the palm's pose -> every finger's
//! two joint angles) answered by the 3D surrogate's search and refinement and proven by 3D
//! simulations, at the surrogate's dataset's cell or, by default, continued and proven at a
//! finer cell the 3D accuracy study measured. `POST /v1/approach` with `"dimension": 3`
//! (since 0.4.12) is the 3D approach question (a desired moment vector, the cube, the
//! preshape's distal bend -> the palm's pose and the aperture), answered the same way by the
//! approach map's 3D surrogate.

use super::problem::{parse_value, Problem};
use super::recommend::{model_problem, ModelInfo};
use super::AppState;
use controller::dataset::MapKind;
use controller::model::{
    answer_3d_until, answer_approach_3d_until, extrapolated_3d, extrapolated_approach_3d, Answer3d,
    ApproachQuery3d, Ensemble, FinerSteps, Miss3d, Proof3d, Prove3dConfig, Query3d, SearchConfig,
    MOMENT_FLOOR_3D,
};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use sim::result::PresetError;
use sim::scene::spec3d::{Motion3d, Object3dSpec, Palm3dSpec, Shape3dKind};
use sim::scene::{Scene3d, Scene3dSpec};
use sim::units::Real;
use std::sync::Arc;

/// Largest desired moment norm accepted (N m); the 3D datasets' norms are below 0.003.
const MAX_DESIRED_3D: Real = 1.0;

/// The cell a 3D answer is proven at unless the request names another: the 3D `standard`
/// preset's (5 mm, measured error 31.6% against 37.2% at the search's 1 cm since 0.4.15, the
/// first-order blend; 50.6% and 58.9% in 0.4.14, 14.5% and 30.0% in 0.4.13 with one placement).
pub const DEFAULT_PROOF_SPACING_3D: Real = 0.005;

#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Desired3d {
    /// The desired mean moment vector on the cube about its centre (N m), over the approach;
    /// finite, its norm between 1e-6 and 1.
    pub moment: [Real; 3],
}

/// A 3D preshape question.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PreshapeRequest3d {
    /// 3: a 3D question (contract section 7).
    #[schemars(range(min = 3, max = 3))]
    pub dimension: u8,
    pub desired: Desired3d,
    /// A fixed cube (a box with equal edges), as in a 3D scene (contract section 2a).
    pub object: Object3dSpec,
    /// The palm's pose, as in a 3D scene's hand.
    pub palm: Palm3dSpec,
    /// The cell (m) the answer is proven at: one the 3D accuracy study measured, no coarser
    /// than the surrogate's dataset's (where the search and first refinement run): 0.01,
    /// 0.0075, 0.006, 0.005 or 0.004; default 0.005. The dataset's own cell proves at it
    /// without a finer stage.
    #[serde(default)]
    pub proof_spacing: Option<Real>,
    /// The relative miss at which the refinement stops (default 0.02).
    #[serde(default)]
    #[schemars(range(max = 0.5), extend("exclusiveMinimum" = 0))]
    pub refine_tolerance: Option<Real>,
}

/// One finger of the answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FingerAnswer {
    pub name: String,
    /// `[proximal, distal]` (degrees), as a 3D scene's finger's `joints_deg`.
    pub joints_deg: [Real; 2],
}

/// The 3D proof of an answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Validation3d {
    /// The simulated mean moment vector over the approach (N m), the surrogate's target.
    pub mean_moment: [Real; 3],
    /// `|mean_moment - desired| / |desired|` and the angle between them (degrees).
    pub miss: Miss3d,
    pub contact_time_s: Option<Real>,
    pub end_reason: Option<String>,
    /// The cell (m) and CFL number the proof ran at.
    pub spacing: Real,
    pub cfl: Real,
    pub method: String,
    /// How the proof blended the solids into the flow: this build's 3D blend, which every proof
    /// runs (since 0.4.15: `first_order`).
    pub immersion: sim::Immersion,
    /// How far a 3D grid run at that cell was from the converged value in the committed 3D
    /// accuracy study (contract section 3a); `None` at a cell the study did not run.
    pub preset_error: Option<PresetError>,
    /// The exact scene the proof simulated: posted to `/v1/simulate`, it reproduces
    /// `mean_moment`.
    pub scene: Scene3dSpec,
    pub wall_time_s: f64,
}

/// One simulation of the answer's search and refinement.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Proof3dView {
    /// `search`, `refine N` (at the search's cell), `finer N` (at the proof's) or, with
    /// `finer_steps` `reaim`, `reaim N` (at the search's cell, aimed at the desired vector less
    /// the cells' offset that the last `finer` run measured).
    pub source: String,
    pub spacing: Real,
    pub mean_moment: Option<[Real; 3]>,
    pub miss: Option<Miss3d>,
    /// Why the run is not usable, when it is not.
    pub note: Option<String>,
    pub wall_time_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Search3dReport {
    pub mode: String,
    /// The cell of the search's and the first refinement's runs (the surrogate's dataset's).
    pub search_spacing: Real,
    /// The cell whose runs answer.
    pub proof_spacing: Real,
    /// How the refinement went on at `proof_spacing` when that is finer than the search's cell
    /// (since 0.4.18; `None` otherwise): Newton steps there (`newton`, the approach
    /// question's) or the search cell's steps re-aimed by the two cells' offset (`reaim`, the
    /// preshape question's since 0.4.18).
    pub finer_steps: Option<FinerSteps>,
    /// Every simulation in order; `chosen` indexes the answer's.
    pub proofs: Vec<Proof3dView>,
    pub chosen: usize,
    pub stop_reason: String,
    pub candidates_searched: usize,
    pub simulator_calls: usize,
    pub search_time_s: f64,
    pub simulation_time_s: f64,
}

/// The answer to a 3D preshape question.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PreshapeAnswer3d {
    pub dimension: u8,
    /// Every finger of the model's hand, in its order, with its joints.
    pub fingers: Vec<FingerAnswer>,
    pub validation: Validation3d,
    pub model: ModelInfo,
    pub extrapolation: bool,
    /// The question's inputs outside the surrogate's training ranges.
    pub extrapolated: Vec<String>,
    pub search: Search3dReport,
}

/// The preshape an approach question closes: one of the approach map's families.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Preshape3dFamily {
    /// Every finger's distal bend (degrees, 0-90): the approach map's families are 35, 45, 55
    /// and 65; another angle between them is the surrogate's interpolation, outside them its
    /// extrapolation (`extrapolated` names it).
    pub distal_bend_deg: Real,
}

/// A 3D approach question.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ApproachRequest3d {
    /// 3: a 3D question (contract section 8).
    #[schemars(range(min = 3, max = 3))]
    pub dimension: u8,
    pub desired: Desired3d,
    /// A fixed cube (a box with equal edges), as in a 3D scene (contract section 2a).
    pub object: Object3dSpec,
    pub preshape: Preshape3dFamily,
    /// As in the 3D preshape question: the cell (m) the answer is proven at (default 0.005).
    #[serde(default)]
    pub proof_spacing: Option<Real>,
    /// The relative miss at which the refinement stops (default 0.02).
    #[serde(default)]
    #[schemars(range(max = 0.5), extend("exclusiveMinimum" = 0))]
    pub refine_tolerance: Option<Real>,
}

/// The answer to a 3D approach question: where the palm starts and how the hand is opened.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ApproachAnswer3d {
    pub dimension: u8,
    /// The wrist's position (m) and the palm's orientation (degrees), as a 3D scene's palm.
    pub palm: Palm3dSpec,
    /// The fingertips' opening across the palm at the start (m): the fingers' side's mean
    /// tip less the thumb's side's.
    pub aperture: Real,
    /// Every finger's joints in that preshape, in the model's order.
    pub fingers: Vec<FingerAnswer>,
    pub validation: Validation3d,
    pub model: ModelInfo,
    pub extrapolation: bool,
    /// The question's inputs outside the surrogate's training ranges.
    pub extrapolated: Vec<String>,
    pub search: Search3dReport,
}

fn check_desired(d: &Desired3d) -> Result<(), Problem> {
    if let Some(k) = d.moment.iter().position(|v| !v.is_finite()) {
        return Err(Problem::unprocessable(
            format!("desired.moment[{k}]"),
            "must be a finite moment (N m)",
        ));
    }
    let norm = d.moment.iter().map(|v| v * v).sum::<Real>().sqrt();
    if !(MOMENT_FLOOR_3D..=MAX_DESIRED_3D).contains(&norm) {
        return Err(Problem::unprocessable(
            "desired.moment",
            format!(
                "its norm {norm:e} N m must lie in {MOMENT_FLOOR_3D:e}..={MAX_DESIRED_3D} (below, a moment has no direction to aim at)"
            ),
        ));
    }
    Ok(())
}

/// The cube alone must make a valid 3D scene, and be what the surrogate knows: a fixed box
/// with equal edges.
fn check_object(object: &Object3dSpec) -> Result<(), Problem> {
    let spec = Scene3dSpec {
        hand: None,
        ..controller::dataset::scene_3d_of(
            object.clone(),
            Palm3dSpec::default(),
            Vec::new(),
            0.01,
            1.0,
        )
    };
    Scene3d::check(&spec).map_err(|e| Problem::unprocessable(e.field, e.reason))?;
    if object.shape != Shape3dKind::Box {
        return Err(Problem::unprocessable(
            "object.shape",
            "the 3D preshape model was trained on cubes: `box` with equal edges",
        ));
    }
    let size = object.size.unwrap_or([0.2; 3]);
    if size
        .iter()
        .any(|e| (e - size[0]).abs() > 1e-9 * size[0].abs())
    {
        return Err(Problem::unprocessable(
            "object.size",
            format!("the 3D preshape model was trained on cubes; got edges {size:?}"),
        ));
    }
    if object.motion != Motion3d::Fixed {
        return Err(Problem::unprocessable(
            "object.motion",
            "the 3D models were trained on a held cube, so the question is about a fixed one \
             (a free cube's motion is simulated by POST /v1/simulate)",
        ));
    }
    Ok(())
}

/// The palm's pose: finite, the wrist inside the default tank.
fn check_palm(palm: &Palm3dSpec, tank: [Real; 3]) -> Result<(), Problem> {
    for (k, (v, size)) in palm.position.iter().zip(tank).enumerate() {
        if !(v.is_finite() && *v > 0.0 && *v < size) {
            return Err(Problem::unprocessable(
                format!("palm.position[{k}]"),
                format!("{v} m is outside the tank (0 to {size} m)"),
            ));
        }
    }
    if let Some(k) = palm.orientation_deg.iter().position(|v| !v.is_finite()) {
        return Err(Problem::unprocessable(
            format!("palm.orientation_deg[{k}]"),
            "must be a finite angle (degrees)",
        ));
    }
    Ok(())
}

/// The proof's cell: the request's or the default, one the 3D study measured, finer than the
/// search's.
fn proof_spacing_of(asked: Option<Real>, search_spacing: Real) -> Result<Real, Problem> {
    let h = asked.unwrap_or(DEFAULT_PROOF_SPACING_3D);
    let cfl = sim::scene::measured3d::GRID_3D_MEASURED_CFL;
    if !h.is_finite() || sim::scene::measured3d::grid_3d_measured_error(h, cfl).is_none() {
        return Err(Problem::unprocessable(
            "proof_spacing",
            format!("{h} m is not a cell the 3D accuracy study measured (0.01, 0.0075, 0.006, 0.005, 0.004)"),
        ));
    }
    if h > search_spacing * (1.0 + 1e-9) {
        return Err(Problem::unprocessable(
            "proof_spacing",
            format!("{h} m is coarser than the search's cell, {search_spacing} m"),
        ));
    }
    Ok(h)
}

/// The 3D surrogate of `map` among the loaded ones, with its directory's name.
fn surrogate_3d(state: &AppState, map: MapKind) -> Result<(String, Arc<Ensemble>), Problem> {
    state.registry.surrogate_3d(map).ok_or_else(|| {
        Problem::unavailable(format!(
            "no 3D surrogate is loaded for the {} map",
            map.name()
        ))
    })
}

fn view_of(p: &Proof3d) -> Proof3dView {
    Proof3dView {
        source: p.source.clone(),
        spacing: p.spacing().unwrap_or(0.0),
        mean_moment: p.mean_moment(),
        miss: p.miss,
        note: p.sample.reason.clone(),
        wall_time_s: p.wall_time_s,
    }
}

/// The 3D surrogate of `map`, the proving configuration a request asks for, and the
/// surrogate's fingers and search cell.
struct Setup {
    name: String,
    ens: Arc<Ensemble>,
    fingers: Vec<sim::scene::spec3d::Finger3dSpec>,
    search_spacing: Real,
    prove: Prove3dConfig,
}

fn setup(
    state: &AppState,
    map: MapKind,
    proof_spacing: Option<Real>,
    refine_tolerance: Option<Real>,
) -> Result<Setup, Problem> {
    let (name, ens) = surrogate_3d(state, map)?;
    let meta = &ens.members[0].meta;
    let fingers = meta.fingers_3d.clone().unwrap_or_default();
    let search_spacing = sim::scene::measured3d::preset_spacing_3d(meta.dataset.preset);
    let proof_spacing = proof_spacing_of(proof_spacing, search_spacing)?;
    let mut prove = Prove3dConfig::at(search_spacing, meta.duration_s, meta.min_contact_time_s);
    if proof_spacing < search_spacing * (1.0 - 1e-9) {
        prove = prove.proven_at(proof_spacing);
    }
    prove.finer_steps = finer_steps_of(map);
    if let Some(t) = refine_tolerance {
        if !(t.is_finite() && t > 0.0 && t <= 0.5) {
            return Err(Problem::unprocessable(
                "refine_tolerance",
                "must lie in (0, 0.5]",
            ));
        }
        prove.tolerance = t;
    }
    Ok(Setup {
        name,
        ens,
        fingers,
        search_spacing,
        prove,
    })
}

/// How each question's refinement goes on at a finer proof cell, each the one measured
/// better on its held-out targets (docs/3d.md, "The re-aimed refinement on all ten"). The
/// preshape question re-aims (on ten held-out targets its 5 mm proofs missed by a median 2.4%
/// and a 4 mm truth by 6.7%, Newton steps at 5 mm by 6.1% and 8.8%); the approach question
/// keeps Newton steps, which meet the bar there (2.9%, section "The approach map at first
/// order").
fn finer_steps_of(map: MapKind) -> FinerSteps {
    match map {
        MapKind::Preshape => FinerSteps::Reaim,
        MapKind::Approach => FinerSteps::Newton,
    }
}

/// Runs `answer` on the simulation pool under the 3D time limit.
async fn answer_on_pool(
    state: &AppState,
    answer: impl FnOnce(
            &(dyn Fn() -> Option<String> + Sync),
        ) -> Result<Answer3d, controller::model::ModelError>
        + Send
        + 'static,
) -> Result<Answer3d, Problem> {
    let timeout = state.config.request_timeout_3d;
    let answer: Answer3d = state
        .pool
        .run(timeout, move |deadline| {
            let stop = super::simulate::deadline_stop(deadline, timeout.as_secs_f64());
            answer(&stop)
        })
        .await?
        .map_err(model_problem)?;
    state.metrics.simulations.inc_by(answer.proofs.len() as u64);
    if let Some(p) = answer.proofs.iter().find(|p| p.stopped) {
        let done = answer.proofs.iter().filter(|p| !p.stopped).count();
        return Err(Problem::timeout(format!(
            "the 3D answer's time limit of {} s passed before it was proven ({done} of {} simulations finished): {}",
            timeout.as_secs(),
            answer.proofs.len(),
            p.sample.reason.clone().unwrap_or_default()
        )));
    }
    Ok(answer)
}

/// What both 3D answers report of their proof: the chosen proof, its validation, the search's
/// report and the model.
struct Proven<'a> {
    proof: &'a Proof3d,
    validation: Validation3d,
    search: Search3dReport,
    model: ModelInfo,
}

fn proven<'a>(answer: &'a Answer3d, setup: &Setup) -> Result<Proven<'a>, Problem> {
    let Some((chosen, proof)) = answer.chosen.map(|k| (k, &answer.proofs[k])) else {
        let why: Vec<String> = answer
            .proofs
            .iter()
            .map(|p| {
                format!(
                    "{}: {}",
                    p.source,
                    p.sample.reason.as_deref().unwrap_or("no usable moment")
                )
            })
            .collect();
        return Err(Problem::new(
            axum::http::StatusCode::UNPROCESSABLE_ENTITY,
            "unproven",
            format!(
                "no answer could be proven at {} m: {} simulation(s) ({})",
                answer.proof_spacing,
                why.len(),
                why.join("; ")
            ),
        ));
    };
    let (Some(scene), Some(result), Some(miss)) =
        (&proof.sample.scene_3d, &proof.sample.result_3d, proof.miss)
    else {
        return Err(Problem::internal("the chosen proof has no usable run"));
    };
    let cfl = scene
        .numerics
        .cfl
        .unwrap_or(sim::scene::measured3d::GRID_3D_MEASURED_CFL);
    let validation = Validation3d {
        mean_moment: result.mean_moment,
        miss,
        contact_time_s: Some(result.sim_time_s),
        end_reason: Some(result.end_reason.name().into()),
        spacing: scene.fluid.spacing,
        cfl,
        method: "grid".into(),
        immersion: sim::IMMERSION_3D,
        preset_error: sim::scene::measured3d::grid_3d_measured_error(scene.fluid.spacing, cfl),
        scene: scene.clone(),
        wall_time_s: proof.wall_time_s,
    };
    let meta = &setup.ens.members[0].meta;
    Ok(Proven {
        proof,
        validation,
        search: Search3dReport {
            mode: "search+refine".into(),
            search_spacing: setup.search_spacing,
            proof_spacing: answer.proof_spacing,
            finer_steps: setup.prove.finer_spacing.map(|_| setup.prove.finer_steps),
            proofs: answer.proofs.iter().map(view_of).collect(),
            chosen,
            stop_reason: answer.stop_reason.clone(),
            candidates_searched: answer.candidates_searched,
            simulator_calls: answer.proofs.len(),
            search_time_s: answer.search_wall_time_s,
            simulation_time_s: answer.proofs.iter().map(|p| p.wall_time_s).sum(),
        },
        model: ModelInfo {
            name: setup.name.clone(),
            version: meta.weights_sha256.chars().take(12).collect(),
        },
    })
}

/// Every finger's name with its joints in a proof.
fn fingers_of(setup: &Setup, proof: &Proof3d) -> Vec<FingerAnswer> {
    setup
        .fingers
        .iter()
        .zip(&proof.candidate.joints_deg)
        .map(|(f, j)| FingerAnswer {
            name: f.name.clone(),
            joints_deg: *j,
        })
        .collect()
}

/// `POST /v1/preshape` on a body with `"dimension": 3`.
pub async fn preshape_3d(
    state: &AppState,
    body: serde_json::Value,
) -> Result<PreshapeAnswer3d, Problem> {
    let req: PreshapeRequest3d = parse_value(body)?;
    if req.dimension != 3 {
        return Err(Problem::unprocessable("dimension", "a 3D question has 3"));
    }
    check_desired(&req.desired)?;
    check_object(&req.object)?;
    let tank = sim::scene::spec3d::Tank3dSpec::default();
    check_palm(&req.palm, [tank.width, tank.height, tank.depth])?;
    let setup = setup(
        state,
        MapKind::Preshape,
        req.proof_spacing,
        req.refine_tolerance,
    )?;
    let q = Query3d {
        desired: req.desired.moment,
        object: req.object,
        palm: req.palm,
    };
    let extrapolated = extrapolated_3d(&setup.ens, &q).map_err(model_problem)?;
    let (e, f, prove) = (setup.ens.clone(), setup.fingers.clone(), setup.prove);
    let answer = answer_on_pool(state, move |stop| {
        answer_3d_until(&e, &f, &q, &SearchConfig::default(), &prove, stop)
    })
    .await?;
    let p = proven(&answer, &setup)?;
    Ok(PreshapeAnswer3d {
        dimension: 3,
        fingers: fingers_of(&setup, p.proof),
        validation: p.validation,
        model: p.model,
        extrapolation: !extrapolated.is_empty(),
        extrapolated,
        search: p.search,
    })
}

/// `POST /v1/approach` on a body with `"dimension": 3`.
pub async fn approach_3d(
    state: &AppState,
    body: serde_json::Value,
) -> Result<ApproachAnswer3d, Problem> {
    let req: ApproachRequest3d = parse_value(body)?;
    if req.dimension != 3 {
        return Err(Problem::unprocessable("dimension", "a 3D question has 3"));
    }
    check_desired(&req.desired)?;
    check_object(&req.object)?;
    let bend = req.preshape.distal_bend_deg;
    if !(bend.is_finite() && (0.0..=90.0).contains(&bend)) {
        return Err(Problem::unprocessable(
            "preshape.distal_bend_deg",
            format!("{bend} must be an angle in 0..90 degrees"),
        ));
    }
    let setup = setup(
        state,
        MapKind::Approach,
        req.proof_spacing,
        req.refine_tolerance,
    )?;
    let q = ApproachQuery3d {
        desired: req.desired.moment,
        object: req.object,
        distal_bend_deg: bend,
    };
    let extrapolated =
        extrapolated_approach_3d(&setup.ens, &setup.fingers, &q).map_err(model_problem)?;
    let (e, f, prove) = (setup.ens.clone(), setup.fingers.clone(), setup.prove);
    let answer = answer_on_pool(state, move |stop| {
        answer_approach_3d_until(&e, &f, &q, &SearchConfig::default(), &prove, stop)
    })
    .await?;
    let p = proven(&answer, &setup)?;
    let Some(hand) = p.validation.scene.hand.as_ref() else {
        return Err(Problem::internal("the chosen proof has no hand"));
    };
    let aperture = p
        .proof
        .sample
        .features
        .get("aperture")
        .copied()
        .ok_or_else(|| Problem::internal("the chosen proof has no aperture"))?;
    Ok(ApproachAnswer3d {
        dimension: 3,
        palm: hand.palm.clone(),
        aperture,
        fingers: fingers_of(&setup, p.proof),
        validation: p.validation.clone(),
        model: p.model,
        extrapolation: !extrapolated.is_empty(),
        extrapolated,
        search: p.search,
    })
}
