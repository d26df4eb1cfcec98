//! `POST /v1/preshape` and `POST /v1/approach`: the active model's recommendation, proven by
//! re-simulating it with the real simulator; the answer reports the moment it really produces.

use super::problem::{ApiJson, Problem};
use super::AppState;
use axum::extract::State;
use axum::Json;
use controller::dataset::MapKind;
use controller::model::{
    prove_scene, CorrectionReport, Evaluated, Mode, ModelError, Models, Query, RefineConfig,
    RefineReport, Resolution, Settings, Simulated, Source, Stop, MOMENT_FLOOR,
};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use sim::scene::spec::{HandSpec, ObjectSpec, PalmSpec, ShapeKind};
use sim::scene::{Method, Preset, SceneSpec};
use sim::units::Real;

/// Largest desired moment accepted (N m per metre); the datasets' moments are below 2.
const MAX_DESIRED: Real = 100.0;
/// Candidates simulated per search-mode request: the MLP's answer and the best search
/// candidate by default (two simulations, in parallel on two workers' cores), at most 8.
const DEFAULT_K: usize = 2;
const MAX_K: usize = 8;

#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Desired {
    /// The desired moment (N m per metre): the model's target quantity, the mean moment over
    /// the approach; finite and within +-100.
    #[schemars(range(min = -100.0, max = 100.0))]
    pub moment_z: Real,
}

/// The hand a request is for; refused unless it is the hand the model was trained for.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct HandGeometry {
    pub links: [Real; 2],
    pub thickness: Real,
    #[serde(default)]
    pub joint_speeds_rad_s: Option<[Real; 4]>,
}

#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PreshapeRequest {
    pub desired: Desired,
    pub object: ObjectSpec,
    pub palm: PalmSpec,
    /// The preset the answer is proven at; by default the one the model's samples were
    /// simulated at.
    #[serde(default)]
    pub preset: Option<Preset>,
    #[serde(default)]
    pub hand: Option<HandGeometry>,
    /// `mlp`, `tandem`, `search` or `search+refine` (the default when a surrogate is
    /// loaded: the only mode several times more accurate than the plain MLP).
    #[serde(default)]
    pub mode: Option<Mode>,
    /// Candidates simulated in the search modes (default 2).
    #[serde(default)]
    #[schemars(range(min = 1, max = 8))]
    pub k: Option<usize>,
    /// Wall time (s) the refinement of `search+refine` may spend (default: none, so the answer
    /// does not depend on how busy the service is).
    #[serde(default)]
    #[schemars(range(min = 0.0, max = 600.0))]
    pub refine_budget_s: Option<f64>,
    /// The relative miss at which `search+refine` stops refining (default 0.02): once the
    /// simulated moment is within this fraction of the desired one (or within 0.001 N m/m).
    #[serde(default)]
    #[schemars(range(max = 0.5), extend("exclusiveMinimum" = 0))]
    pub refine_tolerance: Option<Real>,
    /// Since 0.4.5: correct the `search+refine` answer by a finer cell (m) and prove it there
    /// (grid models; a cell the grid's accuracy study measured, finer than the preset's:
    /// 0.0035, 0.0025 or 0.0018 below `standard`). The answer is run at that cell; when it
    /// misses there, the refinement runs again at the preset aimed at the desired moment less
    /// the measured difference, and its answer is run at that cell too. `validation` is then
    /// the finer run, with that cell's measured error. Two runs at the finer cell at most.
    #[serde(default)]
    pub correct_spacing: Option<Real>,
}

#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Preshape {
    pub joints_deg: [Real; 4],
}

#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ApproachRequest {
    pub desired: Desired,
    pub object: ObjectSpec,
    pub preshape: Preshape,
    /// The preset the answer is proven at; by default the one the model's samples were
    /// simulated at.
    #[serde(default)]
    pub preset: Option<Preset>,
    #[serde(default)]
    pub hand: Option<HandGeometry>,
    /// As in a preshape request.
    #[serde(default)]
    pub mode: Option<Mode>,
    /// Candidates simulated in the search modes (default 2).
    #[serde(default)]
    #[schemars(range(min = 1, max = 8))]
    pub k: Option<usize>,
    /// Wall time (s) the refinement of `search+refine` may spend (default: none).
    #[serde(default)]
    #[schemars(range(min = 0.0, max = 600.0))]
    pub refine_budget_s: Option<f64>,
    /// The relative miss at which `search+refine` stops refining (default 0.02).
    #[serde(default)]
    #[schemars(range(max = 0.5), extend("exclusiveMinimum" = 0))]
    pub refine_tolerance: Option<Real>,
    /// As in a preshape request (since 0.4.5).
    #[serde(default)]
    pub correct_spacing: Option<Real>,
}

/// The re-simulation of an answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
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
    /// The preset the answer was searched and refined at; the proof ran at it unless the
    /// request asked for `correct_spacing` (then at `spacing` and `cfl`, and `preset_error` is
    /// that cell's).
    pub preset: String,
    /// The cell size (m) and CFL number the proof ran at (since 0.4.5): the preset's, or the
    /// correction's finer cell.
    pub spacing: Real,
    pub cfl: Real,
    /// The fluid method of the proof (the model's training samples' method).
    pub method: String,
    /// How far this method at the proof's resolution was from the converged value in the
    /// committed accuracy studies: what a proof at a coarse preset is worth (for a corrected
    /// answer, since 0.4.5, the finer cell's error in the same study).
    pub preset_error: sim::result::PresetError,
    /// The exact scene the proof simulated: posted to `/v1/simulate`, it reproduces `moment_z`
    /// (as that result's `quantity` field) to the last digit.
    pub scene: SceneSpec,
    pub wall_time_s: f64,
    pub note: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ModelInfo {
    pub name: String,
    pub version: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PreshapeAnswer {
    pub joints_deg: [Real; 4],
    pub validation: Validation,
    pub model: ModelInfo,
    pub extrapolation: bool,
    /// The inputs outside the model's training ranges.
    pub extrapolated: Vec<String>,
    pub search: SearchReport,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PalmAnswer {
    pub position: [Real; 2],
    pub approach_deg: Real,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ApproachAnswer {
    pub palm: PalmAnswer,
    pub aperture: Real,
    pub joints_deg: [Real; 4],
    pub validation: Validation,
    pub model: ModelInfo,
    pub extrapolation: bool,
    pub extrapolated: Vec<String>,
    pub search: SearchReport,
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

/// A circle cannot be given a moment: the fluid's pressure acts through its centre (thesis eqs.
/// 4.7-4.11). What the grid's moment of record gives a circle since 0.3.3 is the band's
/// tangential pull on the water over a boundary layer no method here resolves (a median 3.3e-3
/// N m/m over the `preshape` dataset's circles, up to 1.1e-2, shrinking with the cell; the
/// pressure's alone, `diagnostics.pressure_mean_moment_z`, about 1e-4): not a moment a hand can
/// be aimed at. Refused at once rather than searched for.
fn check_reachable(object: &ObjectSpec, d: &Desired) -> Result<(), Problem> {
    if object.shape == ShapeKind::Circle && d.moment_z.abs() >= MOMENT_FLOOR {
        return Err(Problem::unprocessable(
            "desired.moment_z",
            format!(
                "a circle receives no moment from the fluid's pressure, which acts through its centre (what a simulation shows on one, up to about 0.01 N m per metre, is the unresolved drag of its boundary layer); only |moment_z| < {MOMENT_FLOOR} N m per metre is reachable"
            ),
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
    sim::Scene::check(&spec)
        .map(|_| ())
        .map_err(|e| Problem::unprocessable(e.field, e.reason))
}

/// The palm pose of a query, checked before any model runs: each field in range and the wrist
/// inside the tank, by the simulator's own checks of the trained hand at that pose (422 naming
/// `palm.*`). Whether the answer's fingers fit is the proof's business, not the query's.
fn check_palm(template: &HandSpec, palm: &sim::scene::spec::PalmSpec) -> Result<(), Problem> {
    let mut hand = template.clone();
    hand.palm = palm.clone();
    let spec = SceneSpec {
        object: None,
        hand: Some(hand),
        ..SceneSpec::default()
    };
    let [x, y] = palm.position;
    let tank = &spec.tank;
    for (k, (v, size)) in [(x, tank.width), (y, tank.height)].into_iter().enumerate() {
        if !(v.is_finite() && v > 0.0 && v < size) {
            return Err(Problem::unprocessable(
                format!("palm.position[{k}]"),
                format!("{v} m is outside the tank (0 to {size} m)"),
            ));
        }
    }
    match sim::Scene::check(&spec) {
        Err(e) if e.field.starts_with("hand.palm") => Err(Problem::unprocessable(
            e.field.trim_start_matches("hand."),
            e.reason,
        )),
        _ => Ok(()),
    }
}

pub(super) fn model_problem(e: ModelError) -> Problem {
    match e {
        ModelError::Invalid { field, reason } | ModelError::Mismatch { field, reason } => {
            Problem::unprocessable(field, reason)
        }
        other => Problem::internal(other.to_string()),
    }
}

/// The request's hand against the model's: links, thickness, palm width and joint speeds.
fn hand_for(
    template: &HandSpec,
    palm_width: Option<Real>,
    hand: &Option<HandGeometry>,
) -> HandSpec {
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
    answer: controller::model::Answer,
    extrapolated: Vec<String>,
    validation: Validation,
    model: ModelInfo,
    search: SearchReport,
}

/// How an answer was found: the candidates, each with its simulated moment, and the choice.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct SearchReport {
    pub mode: String,
    pub chosen: usize,
    pub reason: String,
    pub candidates: Vec<CandidateReport>,
    pub simulator_calls: usize,
    pub search_time_s: f64,
    pub simulation_time_s: f64,
    /// What the refinement with the simulator did (`search+refine`).
    pub refine: Option<RefineReport>,
    /// What the correction by a finer cell did (`correct_spacing`, since 0.4.5); `chosen` and
    /// `candidates` are then the search and refinement at the preset before it.
    pub correction: Option<CorrectionView>,
}

/// What the correction by a finer cell did: the answer at the preset run at the finer cell,
/// and, when it missed there, a second refinement at the preset aimed at the desired moment
/// less the difference the finer run measured, whose answer was run at the finer cell too.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct CorrectionView {
    /// The finer cell (m) and CFL number.
    pub spacing: Real,
    pub cfl: Real,
    /// The preset's answer (`candidates[chosen]`) run at the finer cell.
    pub first_moment_z: Option<Real>,
    /// That finer run less the preset's run of the same hand (N m/m): how far the second
    /// refinement's aim moved from the desired moment; null when no second refinement ran.
    pub offset: Option<Real>,
    /// The second refinement's runs at the preset; their `abs_error` is against its aim.
    pub retargeted: Vec<CandidateReport>,
    pub refine: Option<RefineReport>,
    /// The second refinement's answer run at the finer cell, when it differs from the first.
    pub second_moment_z: Option<Real>,
    /// Whether the answer is the second (else the first).
    pub second_chosen: bool,
    /// Simulations the correction ran, at both resolutions.
    pub simulations: usize,
    pub stop_reason: String,
    pub wall_time_s: f64,
}

impl CorrectionView {
    fn of(c: &CorrectionReport) -> CorrectionView {
        CorrectionView {
            spacing: c.resolution.spacing,
            cfl: c.resolution.cfl,
            first_moment_z: c.first.simulated.moment_z,
            offset: c.offset,
            retargeted: c.retargeted.iter().map(CandidateReport::of).collect(),
            refine: c.refine.clone(),
            second_moment_z: c.second.as_ref().and_then(|e| e.simulated.moment_z),
            second_chosen: c.second_chosen,
            simulations: c.simulations(),
            stop_reason: c.stop_reason.clone(),
            wall_time_s: c.wall_time_s,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct CandidateReport {
    pub source: Source,
    pub joints_deg: [Real; 4],
    pub palm: PalmAnswer,
    /// What the forward surrogate predicted (not simulated); null for the plain MLP mode.
    pub predicted_moment_z: Option<Real>,
    pub predicted_std: Option<Real>,
    /// What the simulator gave.
    pub simulated_moment_z: Option<Real>,
    pub abs_error: Option<Real>,
    pub note: Option<String>,
}

impl CandidateReport {
    fn of(c: &Evaluated) -> CandidateReport {
        CandidateReport {
            source: c.candidate.source,
            joints_deg: c.candidate.hand.joints_deg,
            palm: PalmAnswer {
                position: c.candidate.hand.palm.position,
                approach_deg: c.candidate.hand.palm.approach_deg,
            },
            predicted_moment_z: finite(c.candidate.predicted),
            predicted_std: finite(c.candidate.predicted_std),
            simulated_moment_z: c.simulated.moment_z,
            abs_error: c.abs_error,
            note: c.simulated.note.clone(),
        }
    }
}

/// The finer resolution a request's `correct_spacing` asks for, checked: a grid model, the
/// `search+refine` mode, and a cell the grid's study measured (so the proof reports a measured
/// error) finer than the preset's.
fn correction_of(
    spacing: Option<Real>,
    mode: Mode,
    preset: Preset,
    method: Method,
) -> Result<Option<Resolution>, Problem> {
    let Some(spacing) = spacing else {
        return Ok(None);
    };
    let refuse = |reason: String| Err(Problem::unprocessable("correct_spacing", reason));
    if method != Method::Grid {
        return refuse(format!(
            "a correction runs on the grid, and this model's answers are proven by {}",
            method.name()
        ));
    }
    if mode != Mode::SearchRefine {
        return refuse(format!(
            "corrects search+refine answers, and the mode asked for is {}",
            mode.name()
        ));
    }
    let (preset_spacing, _) = preset.settings_for(Method::Grid);
    let finer: Vec<Real> = sim::scene::grid_measured_cells()
        .filter(|c| *c < preset_spacing * (1.0 - 1e-9))
        .collect();
    let cfl = sim::scene::GRID_MEASURED_CFL;
    if !finer.iter().any(|c| (spacing - c).abs() <= 1e-9 * c) {
        let list: Vec<String> = finer.iter().map(|c| c.to_string()).collect();
        return refuse(format!(
            "{spacing} m is not a cell the grid's accuracy study measured finer than the {} preset's {preset_spacing} m; one of {}",
            preset.name(),
            list.join(", ")
        ));
    }
    Ok(Some(Resolution { spacing, cfl }))
}

/// The mode asked for, else `search+refine` when a surrogate is loaded (the only mode several
/// times more accurate than the plain MLP), else `mlp`.
fn mode_of(m: Option<Mode>, has_surrogate: bool) -> Mode {
    m.unwrap_or(if has_surrogate {
        Mode::SearchRefine
    } else {
        Mode::Mlp
    })
}

fn finite(v: Real) -> Option<Real> {
    v.is_finite().then_some(v)
}

/// The simulator for the service: the answer's scene proven by the same rule as the datasets
/// and `preshape evaluate` ([`prove_scene`]), stopped at the request's deadline.
fn simulate_until(
    target: controller::model::Target,
    min_contact_time_s: Real,
    deadline: std::time::Instant,
    limit_s: f64,
) -> impl Fn(SceneSpec, Option<Stop>) -> Simulated + Sync {
    move |spec, caller: Option<Stop>| {
        let deadline = super::simulate::deadline_stop(deadline, limit_s);
        let stop = || deadline().or_else(|| caller.and_then(|c| c()));
        prove_scene(spec, target, min_contact_time_s, Some(&stop))
    }
}

/// How a request wants to be answered.
struct Asked {
    mode: Option<Mode>,
    preset: Option<Preset>,
    k: Option<usize>,
    refine_budget_s: Option<f64>,
    refine_tolerance: Option<Real>,
    correct_spacing: Option<Real>,
}

async fn recommend(
    state: &AppState,
    query: Query,
    hand: HandSpec,
    asked: Asked,
) -> Result<Proven, Problem> {
    let map = query.map();
    let model = state.registry.active(map).ok_or_else(|| {
        Problem::unavailable(format!("no model is loaded for the {} map", map.name()))
    })?;
    let surrogate = state.registry.surrogate_for(&model);
    let tandem = state.registry.tandem_for(&model);
    let mode = mode_of(asked.mode, surrogate.is_some());
    let preset = asked.preset.unwrap_or(model.checkpoint.meta.dataset.preset);
    if mode.needs_surrogate() && surrogate.is_none() {
        return Err(Problem::unprocessable(
            "mode",
            format!(
                "{} needs a forward surrogate for the {} map; none is loaded",
                mode.name(),
                map.name()
            ),
        ));
    }
    if mode == Mode::Tandem && tandem.is_none() {
        return Err(Problem::unprocessable(
            "mode",
            format!(
                "tandem needs a tandem inverse for the {} map; none is loaded",
                map.name()
            ),
        ));
    }
    let k = asked.k.unwrap_or(DEFAULT_K);
    if k == 0 || k > MAX_K {
        return Err(Problem::unprocessable(
            "k",
            format!("must lie in 1..={MAX_K}"),
        ));
    }
    let timeout = state.config.request_timeout;
    let defaults = RefineConfig::default();
    let refine = RefineConfig {
        budget_s: asked.refine_budget_s,
        rel_tolerance: asked.refine_tolerance.unwrap_or(defaults.rel_tolerance),
        ..defaults
    };
    refine.check().map_err(model_problem)?;
    let ck = &model.checkpoint;
    let correct = correction_of(asked.correct_spacing, mode, preset, ck.meta.dataset.method)?;
    ck.check_hand(&hand).map_err(model_problem)?;
    let prediction = ck.predict(&query).map_err(model_problem)?;
    let (m, q) = (model.clone(), query.clone());
    let recommendation = state
        .pool
        .run(timeout, move |deadline| {
            let simulate = simulate_until(
                m.checkpoint.meta.schema.target,
                m.checkpoint.meta.min_contact_time_s,
                deadline,
                timeout.as_secs_f64(),
            );
            // The search and refinement are bounded by numbers of simulations, so the answer does
            // not depend on how busy the machine is; the request's deadline only stops runs (a
            // 504 below), it never shortens the search into a worse answer.
            let settings = Settings {
                refine,
                correct,
                ..Settings::new(mode, k, preset)
            };
            let models = Models {
                inverse: &m.checkpoint,
                surrogate: surrogate.as_deref(),
                tandem: tandem.as_deref(),
            };
            controller::model::recommend(models, &q, &settings, &simulate)
        })
        .await?
        .map_err(model_problem)?;
    state
        .metrics
        .simulations
        .inc_by(recommendation.simulator_calls as u64);
    // Any simulation cut short by the deadline makes the whole answer a 504: the search did not
    // finish, and the best of what it had may be worse than what it would have found.
    let correction = recommendation.correction.as_ref();
    let runs: Vec<&Evaluated> = recommendation
        .candidates
        .iter()
        .chain(correction.into_iter().flat_map(|c| {
            std::iter::once(&c.first)
                .chain(&c.retargeted)
                .chain(c.second.as_ref())
        }))
        .collect();
    if let Some(c) = runs.iter().find(|c| c.simulated.stopped) {
        let done = runs.iter().filter(|c| !c.simulated.stopped).count();
        return Err(Problem::timeout(format!(
            "the request's time limit passed before the answer was proven ({done} of {} simulations finished): {}",
            runs.len(),
            c.simulated.note.clone().unwrap_or_default()
        )));
    }
    let desired = query.desired();
    let best = recommendation.best();
    // A 200 is a proven answer: the chosen candidate is the best one whose re-simulation ran to
    // a stable result. When none did, the answer is a problem saying why, never numbers of nulls.
    if best.abs_error.is_none() {
        let why: Vec<String> = recommendation
            .candidates
            .iter()
            .map(|c| {
                let note = c.simulated.note.as_deref().unwrap_or("no stable result");
                format!("{}: {note}", c.candidate.source)
            })
            .collect();
        return Err(Problem::new(
            axum::http::StatusCode::UNPROCESSABLE_ENTITY,
            "unproven",
            format!(
                "no answer could be proven: {} candidate(s) tried, none re-simulated to a stable result ({})",
                why.len(),
                why.join("; ")
            ),
        ));
    }
    let s = &best.simulated;
    let proven_answer = controller::model::Answer {
        outputs: best.candidate.outputs.clone(),
        hand: best.candidate.hand.clone(),
    };
    let at_preset = ck.scene_for(&query, &proven_answer, preset);
    let (scene, preset_error) = match correction {
        Some(c) => (
            c.resolution.apply(at_preset),
            sim::scene::grid_measured_error(c.resolution.spacing, c.resolution.cfl)
                .ok_or_else(|| Problem::internal("a correction at an unmeasured cell"))?,
        ),
        None => {
            let e = preset.error_for(ck.meta.dataset.method, at_preset.has_free_surface());
            (at_preset, e)
        }
    };
    let validation = Validation {
        moment_z: s.moment_z,
        quantity: ck.meta.schema.target.name().into(),
        end_window_moment_z: s.end_window_moment_z,
        abs_error: best.abs_error,
        rel_error: best
            .abs_error
            .map(|e| e / desired.abs().max(Real::MIN_POSITIVE)),
        direction_agrees: s.moment_z.map(|a| a.signum() == desired.signum()),
        contact_time_s: s.contact_time_s,
        end_reason: s.end_reason.clone(),
        preset: preset.name().into(),
        spacing: scene.fluid.spacing,
        cfl: scene.numerics.cfl(),
        method: ck.meta.dataset.method.name().into(),
        preset_error,
        scene,
        wall_time_s: recommendation.simulation_time_s,
        note: s.note.clone(),
    };
    if let Some(rel) = validation.rel_error {
        // A corrected answer is counted under its preset and finer cell ("standard+0.0025").
        let label = match correction {
            Some(c) => format!("{}+{}", preset.name(), c.resolution.spacing),
            None => preset.name().into(),
        };
        state
            .metrics
            .resim_rel_error
            .get_or_create(&super::metrics::PresetLabels {
                map: map.name().into(),
                preset: label,
            })
            .observe(rel);
    }
    let candidates = recommendation
        .candidates
        .iter()
        .map(CandidateReport::of)
        .collect();
    let answer = controller::model::Answer {
        outputs: best.candidate.outputs.clone(),
        hand: best.candidate.hand.clone(),
    };
    let extrapolated = if best.candidate.source == Source::Mlp {
        prediction.extrapolated
    } else {
        Vec::new()
    };
    Ok(Proven {
        answer,
        extrapolated,
        validation,
        model: ModelInfo {
            name: model.name.clone(),
            version: model.version.clone(),
        },
        search: SearchReport {
            mode: mode.name().into(),
            chosen: recommendation.chosen,
            reason: recommendation.reason.clone(),
            candidates,
            simulator_calls: recommendation.simulator_calls,
            search_time_s: recommendation.search_time_s,
            simulation_time_s: recommendation.simulation_time_s,
            refine: recommendation.refine.clone(),
            correction: correction.map(CorrectionView::of),
        },
    })
}

/// The hand the active model of `map` was trained for.
fn trained_hand(state: &AppState, map: MapKind) -> Result<HandSpec, Problem> {
    state
        .registry
        .active(map)
        .map(|m| m.checkpoint.meta.hand.clone())
        .ok_or_else(|| {
            Problem::unavailable(format!("no model is loaded for the {} map", map.name()))
        })
}

/// `POST /v1/preshape`'s answer: a 2D question's, or (since 0.4.11) a 3D one's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum PreshapeResponse {
    Planar(PreshapeAnswer),
    Volumetric(super::recommend3d::PreshapeAnswer3d),
}

/// `POST /v1/preshape`'s body: a 2D question, or (since 0.4.11) a 3D one (`"dimension": 3`).
/// The OpenAPI document's schema only: the handler tells them apart by `dimension` and parses
/// each as its own type, so that an error names the field of the question that was meant.
#[derive(JsonSchema)]
#[schemars(untagged)]
#[allow(dead_code)]
pub enum PreshapeBody {
    Planar(PreshapeRequest),
    Volumetric(super::recommend3d::PreshapeRequest3d),
}

pub async fn preshape(
    State(state): State<AppState>,
    ApiJson(body): ApiJson<serde_json::Value>,
) -> Result<Json<PreshapeResponse>, Problem> {
    if body.get("dimension").and_then(serde_json::Value::as_u64) == Some(3) {
        let answer = super::recommend3d::preshape_3d(&state, body).await?;
        return Ok(Json(PreshapeResponse::Volumetric(answer)));
    }
    let req: PreshapeRequest = super::problem::parse_value(body)?;
    check_desired(&req.desired)?;
    check_object(&req.object)?;
    check_reachable(&req.object, &req.desired)?;
    let template = trained_hand(&state, MapKind::Preshape)?;
    check_palm(&template, &req.palm)?;
    let hand = hand_for(&template, Some(req.palm.width), &req.hand);
    let query = Query::Preshape {
        desired: req.desired.moment_z,
        object: req.object,
        palm: req.palm,
    };
    let asked = Asked {
        mode: req.mode,
        preset: req.preset,
        k: req.k,
        refine_budget_s: req.refine_budget_s,
        refine_tolerance: req.refine_tolerance,
        correct_spacing: req.correct_spacing,
    };
    let p = recommend(&state, query, hand, asked).await?;
    Ok(Json(PreshapeResponse::Planar(PreshapeAnswer {
        joints_deg: p.answer.hand.joints_deg,
        extrapolation: !p.extrapolated.is_empty(),
        extrapolated: p.extrapolated,
        validation: p.validation,
        model: p.model,
        search: p.search,
    })))
}

/// `POST /v1/approach`'s answer: a 2D question's, or (since 0.4.12) a 3D one's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum ApproachResponse {
    Planar(ApproachAnswer),
    Volumetric(super::recommend3d::ApproachAnswer3d),
}

/// `POST /v1/approach`'s body: a 2D question, or (since 0.4.12) a 3D one (`"dimension": 3`);
/// the OpenAPI document's schema only, as [`PreshapeBody`].
#[derive(JsonSchema)]
#[schemars(untagged)]
#[allow(dead_code)]
pub enum ApproachBody {
    Planar(ApproachRequest),
    Volumetric(super::recommend3d::ApproachRequest3d),
}

pub async fn approach(
    State(state): State<AppState>,
    ApiJson(body): ApiJson<serde_json::Value>,
) -> Result<Json<ApproachResponse>, Problem> {
    if body.get("dimension").and_then(serde_json::Value::as_u64) == Some(3) {
        let answer = super::recommend3d::approach_3d(&state, body).await?;
        return Ok(Json(ApproachResponse::Volumetric(answer)));
    }
    let req: ApproachRequest = super::problem::parse_value(body)?;
    check_desired(&req.desired)?;
    check_object(&req.object)?;
    check_reachable(&req.object, &req.desired)?;
    if let Some(k) = req
        .preshape
        .joints_deg
        .iter()
        .position(|j| !j.is_finite() || j.abs() > 180.0)
    {
        return Err(Problem::unprocessable(
            format!("preshape.joints_deg[{k}]"),
            "must be an angle within +-180 degrees",
        ));
    }
    let template = trained_hand(&state, MapKind::Approach)?;
    let hand = hand_for(&template, None, &req.hand);
    let query = Query::Approach {
        desired: req.desired.moment_z,
        object: req.object,
        joints_deg: req.preshape.joints_deg,
    };
    let asked = Asked {
        mode: req.mode,
        preset: req.preset,
        k: req.k,
        refine_budget_s: req.refine_budget_s,
        refine_tolerance: req.refine_tolerance,
        correct_spacing: req.correct_spacing,
    };
    let p = recommend(&state, query, hand, asked).await?;
    let h = &p.answer.hand;
    Ok(Json(ApproachResponse::Planar(ApproachAnswer {
        palm: PalmAnswer {
            position: h.palm.position,
            approach_deg: h.palm.approach_deg,
        },
        aperture: p.answer.outputs.get("aperture").copied().unwrap_or(0.0),
        joints_deg: h.joints_deg,
        extrapolation: !p.extrapolated.is_empty(),
        extrapolated: p.extrapolated,
        validation: p.validation,
        model: p.model,
        search: p.search,
    })))
}
