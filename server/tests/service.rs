//! The HTTP service (issue 7), driven through the router (`oneshot`) and through a real socket
//! on 127.0.0.1: answers proven by re-simulation and checked against direct simulator calls,
//! a table of bad requests with their status and field, jobs with token, cancel and restart,
//! a model switch while a request is in flight, a full pool, readiness, metrics and the
//! OpenAPI document.

use axum::body::Body;
use axum::http::{header, Request, StatusCode};
use axum::Router;
use base64::prelude::{Engine, BASE64_STANDARD};
use controller::model::{Checkpoint, Query, RefineConfig};
use http_body_util::BodyExt;
use serde_json::{json, Value};
// The binary's loopback client, shared by source with its load benchmark.
#[path = "../src/cli/loopback.rs"]
mod loopback;
use server::service::{self, AppState, Config};
use sim::scene::Preset;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};
use tower::ServiceExt;

/// The model the service starts the preshape map with (`models/defaults.json`): the one
/// trained on the grid `standard` samples.
const PRESHAPE_MODEL: &str = "preshape-grid";
const APPROACH_MODEL: &str = "approach-grid";

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn config(dir: &Path) -> Config {
    let mut c = Config::new(dir.to_path_buf());
    c.default_models = Some(repo().join("models"));
    c.committed_datasets = Some(repo().join("datasets"));
    c
}

async fn call(
    app: &Router,
    method: &str,
    path: &str,
    body: Option<&str>,
    token: Option<&str>,
) -> (StatusCode, axum::http::HeaderMap, Value) {
    let mut b = Request::builder().method(method).uri(path);
    if body.is_some() {
        b = b.header(header::CONTENT_TYPE, "application/json");
    }
    if let Some(t) = token {
        b = b.header(header::AUTHORIZATION, format!("Bearer {t}"));
    }
    let req = b
        .body(Body::from(body.unwrap_or("").to_string()))
        .expect("request");
    let r = app.clone().oneshot(req).await.expect("answers");
    let status = r.status();
    let headers = r.headers().clone();
    let bytes = r.into_body().collect().await.expect("body").to_bytes();
    let value = serde_json::from_slice(&bytes)
        .unwrap_or_else(|_| Value::String(String::from_utf8_lossy(&bytes).into_owned()));
    (status, headers, value)
}

fn object() -> Value {
    json!({ "shape": "rectangle", "width": 0.2, "height": 0.2, "center": [0.5, 0.4] })
}

fn preshape_request(preset: &str) -> Value {
    json!({ "desired": { "moment_z": -0.1 }, "object": object(),
            "palm": { "position": [0.5, 0.7], "approach_deg": -90.0 }, "preset": preset, "mode": "mlp" })
}

/// The mean moment of a scene, simulated directly with the method it names.
fn mean_moment(scene: &sim::scene::SceneSpec) -> f64 {
    let r = sim::run_spec(scene, None).expect("runs");
    let end = *r.series.t.last().expect("series");
    // The grid's series are step averages, SPH's instants.
    sim::measure::interval_average_of(
        &r.series.t,
        &r.series.moment_z,
        0.0,
        end,
        sim::study::sampling_of(&r),
    )
}

/// The chosen candidate has the lowest simulated error, or is a clean run on target (within
/// the refinement's default tolerance) chosen over an unclean one on target with a smaller
/// error.
fn assert_chosen_by_the_rule(candidates: &[Value], chosen: usize, desired: f64) {
    let errors: Vec<f64> = candidates
        .iter()
        .map(|c| c["abs_error"].as_f64().unwrap_or(f64::INFINITY))
        .collect();
    let tolerance = RefineConfig::default().tolerance(desired);
    let clean = |i: usize| candidates[i]["note"].is_null();
    let lowest = (0..errors.len())
        .min_by(|a, b| errors[*a].total_cmp(&errors[*b]))
        .expect("candidates");
    assert!(
        errors[chosen] <= errors[lowest]
            || (clean(chosen)
                && errors[chosen] <= tolerance
                && !clean(lowest)
                && errors[lowest] <= tolerance),
        "{errors:?} chose {chosen}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_preshape_answer_is_the_re_simulation_of_the_models_answer() {
    let t = tempfile::tempdir().expect("tmp");
    let app = service::router(AppState::open(config(t.path())).expect("opens"));
    let (s, _, v) = call(
        &app,
        "POST",
        "/v1/preshape",
        Some(&preshape_request("fast").to_string()),
        None,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let val = &v["validation"];
    for k in [
        "moment_z",
        "abs_error",
        "rel_error",
        "direction_agrees",
        "contact_time_s",
        "preset",
        "wall_time_s",
    ] {
        assert!(val.get(k).is_some(), "validation.{k} missing: {v}");
    }
    assert_eq!(v["model"]["name"], PRESHAPE_MODEL);
    // The same answer and the same moment from the library and the simulator directly.
    let ck = Checkpoint::load(&repo().join("models").join(PRESHAPE_MODEL)).expect("model");
    let q: Query = serde_json::from_value(
        json!({ "map": "preshape", "desired": -0.1, "object": object(),
        "palm": { "position": [0.5, 0.7], "approach_deg": -90.0 } }),
    )
    .expect("query");
    let p = ck.predict(&q).expect("predicts");
    let joints: Vec<f64> = serde_json::from_value(v["joints_deg"].clone()).expect("joints");
    assert_eq!(joints, p.answer.hand.joints_deg.to_vec());
    let actual = mean_moment(&ck.scene_for(&q, &p.answer, Preset::Fast));
    assert_eq!(val["moment_z"].as_f64(), Some(actual));
    assert_eq!(val["abs_error"].as_f64(), Some((actual + 0.1).abs()));
    assert_eq!(val["direction_agrees"].as_bool(), Some(actual < 0.0));
    assert_eq!(val["quantity"], "mean_moment_z");
    assert_eq!(val["method"], "grid");
    assert_eq!(
        val["preset_error"]["mean_moment_rel_error"].as_f64(),
        Some(
            Preset::Fast
                .error(sim::scene::Method::Grid)
                .mean_moment_rel_error
        )
    );
    // The scene of record, posted to /v1/simulate, reproduces the reported moment exactly.
    let (s, _, r) = call(
        &app,
        "POST",
        "/v1/simulate",
        Some(&val["scene"].to_string()),
        None,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{r}");
    assert_eq!(r["mean_moment_z"].as_f64(), val["moment_z"].as_f64());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_approach_answer_is_the_re_simulation_of_the_models_answer() {
    let t = tempfile::tempdir().expect("tmp");
    let app = service::router(AppState::open(config(t.path())).expect("opens"));
    let body = json!({ "desired": { "moment_z": 0.05 }, "object": object(),
                       "preshape": { "joints_deg": [50.0, -55.0, -50.0, 55.0] }, "mode": "mlp",
                       "preset": "fast" });
    let (s, _, v) = call(&app, "POST", "/v1/approach", Some(&body.to_string()), None).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["model"]["name"], APPROACH_MODEL);
    let ck = Checkpoint::load(&repo().join("models").join(APPROACH_MODEL)).expect("model");
    let q: Query = serde_json::from_value(
        json!({ "map": "approach", "desired": 0.05, "object": object(),
        "joints_deg": [50.0, -55.0, -50.0, 55.0] }),
    )
    .expect("query");
    let p = ck.predict(&q).expect("predicts");
    let h = &p.answer.hand;
    assert_eq!(v["palm"]["position"], json!(h.palm.position));
    assert_eq!(v["palm"]["approach_deg"], json!(h.palm.approach_deg));
    assert_eq!(v["joints_deg"], json!(h.joints_deg));
    // The preshape's distal joints are kept; the base joints open to the aperture.
    assert_eq!(h.joints_deg[1], -55.0);
    assert_eq!(h.joints_deg[3], 55.0);
    let aperture = controller::dataset::aperture_of_spec(h);
    assert!(
        (aperture - v["aperture"].as_f64().expect("aperture")).abs() < 1e-6,
        "{aperture} {v}"
    );
    let actual = mean_moment(&ck.scene_for(&q, &p.answer, Preset::Fast));
    assert_eq!(v["validation"]["moment_z"].as_f64(), Some(actual));
}

/// Search mode: the plain MLP's answer and the search's
/// candidates are all simulated, their reported moments are the simulator's, and the chosen one
/// has the lowest simulated error (or is a clean run on target), so it is never worse than the
/// MLP's unless both are on target.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn search_mode_lists_simulated_candidates_and_chooses_the_best() {
    let t = tempfile::tempdir().expect("tmp");
    let app = service::router(AppState::open(config(t.path())).expect("opens"));
    let mut body = preshape_request("fast");
    body["mode"] = json!("search");
    body["k"] = json!(3);
    let (s, _, v) = call(&app, "POST", "/v1/preshape", Some(&body.to_string()), None).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let search = &v["search"];
    assert_eq!(search["mode"], "search", "{v}");
    let candidates = search["candidates"].as_array().expect("candidates");
    assert!(!candidates.is_empty() && candidates.len() <= 3, "{search}");
    assert_eq!(
        search["simulator_calls"].as_u64(),
        Some(candidates.len() as u64)
    );
    assert_eq!(candidates[0]["source"], "mlp");
    let chosen = search["chosen"].as_u64().expect("chosen") as usize;
    assert_chosen_by_the_rule(candidates, chosen, -0.1);
    assert_eq!(
        v["validation"]["moment_z"],
        candidates[chosen]["simulated_moment_z"]
    );
    assert_eq!(v["joints_deg"], candidates[chosen]["joints_deg"]);
    // Each simulated moment is the simulator's for that candidate's hand.
    let ck = Checkpoint::load(&repo().join("models").join(PRESHAPE_MODEL)).expect("model");
    let q: Query = serde_json::from_value(
        json!({ "map": "preshape", "desired": -0.1, "object": object(),
        "palm": { "position": [0.5, 0.7], "approach_deg": -90.0 } }),
    )
    .expect("query");
    for c in candidates {
        let mut hand = ck.meta.hand.clone();
        hand.palm.position = [0.5, 0.7];
        hand.palm.approach_deg = -90.0;
        hand.joints_deg = serde_json::from_value(c["joints_deg"].clone()).expect("joints");
        let answer = controller::model::Answer {
            outputs: Default::default(),
            hand,
        };
        let scene = ck.scene_for(&q, &answer, Preset::Fast);
        if c["simulated_moment_z"].is_null() {
            assert!(
                sim::Scene::check(&scene).is_err(),
                "{c}: not simulated, yet a valid scene"
            );
            continue;
        }
        assert_eq!(
            c["simulated_moment_z"].as_f64(),
            Some(mean_moment(&scene)),
            "{}",
            c["source"]
        );
    }
}

/// `tandem` simulates the tandem's one answer; `search+refine` (the default with a surrogate
/// loaded) adds the refinement's candidates within the request's budget, reports what it did,
/// and chooses the best of all.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn tandem_and_refinement_modes() {
    let t = tempfile::tempdir().expect("tmp");
    let app = service::router(AppState::open(config(t.path())).expect("opens"));
    let mut body = preshape_request("fast");
    body["mode"] = json!("tandem");
    let (s, _, v) = call(&app, "POST", "/v1/preshape", Some(&body.to_string()), None).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["search"]["mode"], "tandem", "{v}");
    assert_eq!(v["search"]["simulator_calls"], 1, "{v}");

    body.as_object_mut().map(|o| o.remove("mode"));
    body["refine_budget_s"] = json!(8.0);
    let (s, _, v) = call(&app, "POST", "/v1/preshape", Some(&body.to_string()), None).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let search = &v["search"];
    assert_eq!(search["mode"], "search+refine", "{v}");
    let report = &search["refine"];
    assert!(report["stop_reason"].is_string(), "{search}");
    let candidates = search["candidates"].as_array().expect("candidates");
    let refined = candidates
        .iter()
        .filter(|c| {
            c["source"]
                .as_str()
                .is_some_and(|s| s.starts_with("refine"))
        })
        .count();
    assert_eq!(
        report["simulations"].as_u64(),
        Some(refined as u64),
        "{search}"
    );
    assert_eq!(
        search["simulator_calls"].as_u64(),
        Some(candidates.len() as u64)
    );
    let chosen = search["chosen"].as_u64().expect("chosen") as usize;
    assert_chosen_by_the_rule(candidates, chosen, -0.1);
    assert_eq!(
        v["validation"]["moment_z"],
        candidates[chosen]["simulated_moment_z"]
    );
}

/// `correct_spacing` (since 0.4.5): the `search+refine` answer at `fast` corrected by the 5 mm
/// cell and proven there. The validation is the finer run, says the cell and CFL that ran and
/// carries that cell's measured error; its scene, posted to `/v1/simulate`, reproduces the
/// moment and reports the same error; the report adds up.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_corrected_answer_is_proven_at_the_finer_cell() {
    let t = tempfile::tempdir().expect("tmp");
    let app = service::router(AppState::open(config(t.path())).expect("opens"));
    let mut body = preshape_request("fast");
    body.as_object_mut().map(|o| o.remove("mode"));
    body["correct_spacing"] = json!(0.005);
    let (s, _, v) = call(&app, "POST", "/v1/preshape", Some(&body.to_string()), None).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let (val, search) = (&v["validation"], &v["search"]);
    let c = &search["correction"];
    assert_eq!(search["mode"], "search+refine", "{v}");
    assert_eq!(c["spacing"].as_f64(), Some(0.005), "{c}");
    assert_eq!(val["preset"], "fast");
    assert_eq!(val["spacing"].as_f64(), Some(0.005));
    assert_eq!(val["cfl"].as_f64(), Some(sim::scene::GRID_MEASURED_CFL));
    assert_eq!(val["scene"]["preset"], Value::Null, "{}", val["scene"]);
    assert_eq!(val["scene"]["fluid"]["spacing"].as_f64(), Some(0.005));
    let standard = Preset::Standard.error(sim::scene::Method::Grid);
    assert_eq!(
        val["preset_error"]["mean_moment_rel_error"].as_f64(),
        Some(standard.mean_moment_rel_error)
    );
    // The answer's moment is a finer run's: the second's when chosen, else the first's.
    let finer = if c["second_chosen"] == json!(true) {
        &c["second_moment_z"]
    } else {
        &c["first_moment_z"]
    };
    let moment = val["moment_z"].as_f64().expect("proven");
    assert_eq!(finer.as_f64(), Some(moment), "{c}");
    assert_eq!(val["abs_error"].as_f64(), Some((moment + 0.1).abs()));
    let candidates = search["candidates"].as_array().expect("candidates");
    assert_eq!(
        search["simulator_calls"].as_u64(),
        Some(candidates.len() as u64 + c["simulations"].as_u64().expect("simulations")),
        "{search}"
    );
    // A second refinement ran exactly when the first finer run missed, aimed by the offset.
    assert_eq!(c["offset"].is_null(), c["refine"].is_null(), "{c}");
    if !c["offset"].is_null() {
        let chosen = search["chosen"].as_u64().expect("chosen") as usize;
        let at_preset = candidates[chosen]["simulated_moment_z"]
            .as_f64()
            .expect("run");
        let first = c["first_moment_z"].as_f64().expect("run");
        let offset = c["offset"].as_f64().expect("offset");
        assert!((offset - (first - at_preset)).abs() <= 1e-12, "{c}");
    }
    let (s, _, r) = call(
        &app,
        "POST",
        "/v1/simulate",
        Some(&val["scene"].to_string()),
        None,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{r}");
    assert_eq!(r["mean_moment_z"].as_f64(), Some(moment));
    assert_eq!(r["resolution"]["preset_error"], val["preset_error"]);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn simulate_returns_what_the_simulator_returns() {
    let t = tempfile::tempdir().expect("tmp");
    let app = service::router(AppState::open(config(t.path())).expect("opens"));
    let mut scene: Value = serde_json::from_str(sim::scene::EXAMPLE_SCENE_JSON).expect("example");
    scene["duration_s"] = json!(0.1);
    scene["preset"] = json!("fast");
    let (s, _, v) = call(&app, "POST", "/v1/simulate", Some(&scene.to_string()), None).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let direct = sim::simulate_json(&scene.to_string()).expect("runs");
    assert_eq!(v["moment_z"].as_f64(), Some(direct.moment_z));
    assert_eq!(v["steps"].as_u64(), Some(direct.steps));
    // A run that goes unstable part way is answered with the result of its steps before,
    // marked (since 0.3.5; it was a 422 that lost them).
    scene["numerics"] = json!({ "sound_speed": 0.05, "method": "sph" });
    scene["hand"]["joint_speeds_rad_s"] = json!([-2.0, 0.0, 2.0, 0.0]);
    let (s, _, v) = call(&app, "POST", "/v1/simulate", Some(&scene.to_string()), None).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["end_reason"], "unstable", "{v}");
    assert_eq!(v["diagnostics"]["stable"], false);
    let step = v["diagnostics"]["instability"]["step"]
        .as_u64()
        .expect("step");
    assert_eq!(v["steps"].as_u64(), Some(step), "{v}");
}

/// Every bad request gets a 4xx problem+json naming the field and the reason; none is a 500.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_requests_get_problems_naming_the_field() {
    let t = tempfile::tempdir().expect("tmp");
    let mut c = config(t.path());
    c.max_body_bytes = 4096;
    let app = service::router(AppState::open(c).expect("opens"));
    let good = preshape_request("fast");
    let with = |f: &dyn Fn(&mut Value)| {
        let mut v = good.clone();
        f(&mut v);
        v.to_string()
    };
    let huge = format!("{{\"pad\": \"{}\"}}", "x".repeat(10_000));
    let cases: Vec<(&str, &str, String, u16, &str)> = vec![
        (
            "/v1/preshape",
            "malformed JSON",
            "{\"desired\": ".into(),
            400,
            "body",
        ),
        (
            "/v1/preshape",
            "trailing garbage",
            format!("{} x", good),
            400,
            "body",
        ),
        (
            "/v1/preshape",
            "NaN literal",
            good.to_string().replace("-0.1", "NaN"),
            400,
            "body",
        ),
        (
            "/v1/preshape",
            "number beyond f64",
            good.to_string().replace("-0.1", "1e999"),
            400,
            "body",
        ),
        (
            "/v1/preshape",
            "wrong type",
            with(&|v| v["desired"]["moment_z"] = json!("big")),
            422,
            "desired.moment_z",
        ),
        (
            "/v1/preshape",
            "missing field",
            with(&|v| {
                v.as_object_mut().map(|o| o.remove("palm"));
            }),
            422,
            "palm",
        ),
        (
            "/v1/preshape",
            "unknown field",
            with(&|v| v["palm"]["colour"] = json!("red")),
            422,
            "palm",
        ),
        (
            "/v1/preshape",
            "out of range moment",
            with(&|v| v["desired"]["moment_z"] = json!(1e6)),
            422,
            "desired.moment_z",
        ),
        (
            "/v1/preshape",
            "unknown preset",
            with(&|v| v["preset"] = json!("exact")),
            422,
            "preset",
        ),
        (
            "/v1/preshape",
            "unknown mode",
            with(&|v| v["mode"] = json!("guess")),
            422,
            "mode",
        ),
        (
            "/v1/preshape",
            "a moment for a circle",
            with(&|v| {
                v["object"] = json!({ "shape": "circle", "radius": 0.1, "center": [0.5, 0.4] });
            }),
            422,
            "desired.moment_z",
        ),
        (
            "/v1/preshape",
            "negative refinement budget",
            with(&|v| {
                v["mode"] = json!("search+refine");
                v["refine_budget_s"] = json!(-1.0);
            }),
            422,
            "refine_budget_s",
        ),
        (
            "/v1/preshape",
            "zero refinement tolerance",
            with(&|v| {
                v["mode"] = json!("search+refine");
                v["refine_tolerance"] = json!(0.0);
            }),
            422,
            "refine_tolerance",
        ),
        (
            "/v1/preshape",
            "a correction outside search+refine",
            with(&|v| {
                v["mode"] = json!("search");
                v["correct_spacing"] = json!(0.005);
            }),
            422,
            "correct_spacing",
        ),
        (
            "/v1/preshape",
            "a correction at a cell no study measured",
            with(&|v| {
                v["mode"] = json!("search+refine");
                v["correct_spacing"] = json!(0.004);
            }),
            422,
            "correct_spacing",
        ),
        (
            "/v1/preshape",
            "a correction no finer than the preset",
            with(&|v| {
                v["mode"] = json!("search+refine");
                v["correct_spacing"] = json!(0.01);
            }),
            422,
            "correct_spacing",
        ),
        (
            "/v1/preshape",
            "no candidates",
            with(&|v| {
                v["mode"] = json!("search");
                v["k"] = json!(0);
            }),
            422,
            "k",
        ),
        (
            "/v1/preshape",
            "negative k",
            with(&|v| v["k"] = json!(-1)),
            422,
            "k",
        ),
        (
            "/v1/preshape",
            "negative width",
            with(&|v| v["object"]["width"] = json!(-0.2)),
            422,
            "object.width",
        ),
        (
            "/v1/preshape",
            "object outside the tank",
            with(&|v| v["object"]["center"] = json!([5.0, 0.4])),
            422,
            "object",
        ),
        (
            "/v1/preshape",
            "another hand",
            with(&|v| v["hand"] = json!({ "links": [0.2, 0.12], "thickness": 0.03 })),
            422,
            "hand",
        ),
        (
            "/v1/preshape",
            "palm outside the tank",
            with(&|v| v["palm"]["position"] = json!([7.0, 0.7])),
            422,
            "palm.position[0]",
        ),
        (
            "/v1/preshape",
            "another palm width",
            with(&|v| v["palm"]["width"] = json!(0.08)),
            422,
            "hand",
        ),
        ("/v1/preshape", "oversized body", huge.clone(), 413, "body"),
        (
            "/v1/approach",
            "joint out of range",
            json!({ "desired": { "moment_z": 0.1 }, "object": object(),
            "preshape": { "joints_deg": [50.0, -55.0, 500.0, 55.0] } })
            .to_string(),
            422,
            "preshape.joints_deg[2]",
        ),
        (
            "/v1/approach",
            "three joints",
            json!({ "desired": { "moment_z": 0.1 }, "object": object(),
            "preshape": { "joints_deg": [50.0, -55.0, 55.0] } })
            .to_string(),
            422,
            "preshape.joints_deg",
        ),
        (
            "/v1/simulate",
            "bad scene value",
            json!({ "fluid": { "spacing": -1.0 } }).to_string(),
            422,
            "fluid.spacing",
        ),
        (
            "/v1/simulate",
            "unknown scene field",
            json!({ "gravity": 9.81 }).to_string(),
            422,
            "gravity",
        ),
        (
            "/v1/outline",
            "a bad 3D scene to draw",
            {
                let text =
                    std::fs::read_to_string(repo().join("examples/scenes/cube_pinch_3d.json"))
                        .expect("example");
                let mut v: Value = serde_json::from_str(&text).expect("json");
                v["hand"]["palm"]["size"] = json!([0.06, -0.1]);
                v.to_string()
            },
            422,
            "hand.palm.size",
        ),
        (
            "/v1/simulate",
            "a bad 3D scene",
            {
                let text =
                    std::fs::read_to_string(repo().join("examples/scenes/cube_pinch_3d.json"))
                        .expect("example");
                let mut v: Value = serde_json::from_str(&text).expect("json");
                v["object"]["radius"] = json!(0.1);
                v.to_string()
            },
            422,
            "object.radius",
        ),
        (
            "/v1/jobs/abc",
            "job id not a number",
            String::new(),
            400,
            "id",
        ),
    ];
    for (path, what, body, status, field) in cases {
        let method = if path.starts_with("/v1/jobs/") {
            "GET"
        } else {
            "POST"
        };
        let body = (method == "POST").then_some(body.as_str());
        let (s, h, v) = call(&app, method, path, body, None).await;
        assert_eq!(s.as_u16(), status, "{what}: {v}");
        assert_eq!(
            h.get(header::CONTENT_TYPE).and_then(|v| v.to_str().ok()),
            Some("application/problem+json"),
            "{what}"
        );
        let got = v["field"].as_str().unwrap_or("");
        assert!(
            got.starts_with(field),
            "{what}: field '{got}', expected '{field}': {v}"
        );
        assert!(
            !v["detail"].as_str().unwrap_or("").is_empty(),
            "{what}: no reason"
        );
    }
    // Not JSON at all.
    let req = Request::builder()
        .method("POST")
        .uri("/v1/preshape")
        .header(header::CONTENT_TYPE, "text/plain")
        .body(Body::from(good.to_string()))
        .expect("request");
    assert_eq!(
        app.clone().oneshot(req).await.expect("answers").status(),
        StatusCode::UNSUPPORTED_MEDIA_TYPE
    );
    let (s, _, _) = call(&app, "GET", "/v1/nothing", None, None).await;
    assert_eq!(s, StatusCode::NOT_FOUND);
    // A palm inside the tank whose fingers would reach out of it: the model answers, but its
    // answer cannot be simulated, so there is no proof and no 200.
    let (s, h, v) = call(
        &app,
        "POST",
        "/v1/preshape",
        Some(&with(&|v| v["palm"]["position"] = json!([0.04, 0.7]))),
        None,
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(
        h.get(header::CONTENT_TYPE).and_then(|v| v.to_str().ok()),
        Some("application/problem+json")
    );
    assert_eq!(v["type"], "https://preshape.dev/problems/unproven", "{v}");
    assert!(
        v["detail"]
            .as_str()
            .unwrap_or("")
            .contains("mlp: refused: "),
        "{v}"
    );
}

/// `POST /v1/simulate` runs a 3D scene on the grid (since 0.4.9) and answers with the 3D result
/// (contract section 3a): the two-finger pinch over the cube with the thumb at half speed
/// reaches contact and turns the cube about -z, its face cells' moments summing to the
/// surface integral's; `?picture=speed` adds the slices as a PNG, `?picture=pressure` is
/// refused naming `picture`; a 3D run past the request's time limit is stopped and answered
/// 504, as a 2D one is.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_3d_scene_is_simulated_and_answered_with_the_3d_result() {
    let t = tempfile::tempdir().expect("tmp");
    let app = service::router(AppState::open(config(t.path())).expect("opens"));
    let text = std::fs::read_to_string(repo().join("tests/scenes/good/two_finger_3d.json"))
        .expect("scene");
    let mut scene: Value = serde_json::from_str(&text).expect("json");
    scene["hand"]["fingers"][1]["joint_speeds_rad_s"][0] = json!(0.2);
    let body = scene.to_string();
    let (s, _, v) = call(
        &app,
        "POST",
        "/v1/simulate?picture=speed",
        Some(&body),
        None,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(
        (v["dimension"].as_u64(), v["method"].as_str()),
        (Some(3), Some("grid"))
    );
    assert_eq!(v["end_reason"], "contact", "{v}");
    assert!(v["free_body"].is_null(), "a held cube: {}", v["free_body"]);
    let m = v["mean_moment"][2].as_f64().expect("M_z");
    assert!(m < 0.0, "turns about -z: {m}");
    let cells = v["cell_moments"].as_array().expect("cells");
    assert_eq!(cells.len(), 96);
    let summed: f64 = cells.iter().map(|c| c[2].as_f64().expect("cell")).sum();
    let surface = v["surface_mean_moment"][2].as_f64().expect("surface");
    assert!(
        (summed - surface).abs() <= 1e-9 * surface.abs(),
        "{summed} vs {surface}"
    );
    let png = BASE64_STANDARD
        .decode(v["picture_png"].as_str().expect("picture"))
        .expect("base64");
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    // Since 0.4.16 a free cube is simulated too: the same pinch turns it about -z.
    let mut free = scene.clone();
    free["object"]["motion"] = json!("free");
    let (s, _, v) = call(&app, "POST", "/v1/simulate", Some(&free.to_string()), None).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let turn = &v["free_body"]["rotation_vector_deg"];
    assert!(turn[2].as_f64().is_some_and(|z| z < 0.0), "{turn}");
    let (s, _, v) = call(
        &app,
        "POST",
        "/v1/simulate?picture=pressure",
        Some(&body),
        None,
    )
    .await;
    assert_eq!(s.as_u16(), 422, "{v}");
    assert_eq!(v["field"], "picture");
    // Since 0.4.11 the outline draws a 3D scene: the bodies' faces, six per box.
    let (s, _, v) = call(&app, "POST", "/v1/outline", Some(&body), None).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["dimension"], 3);
    let faces = v["faces"].as_array().expect("faces");
    let fingers = v["fingers"].as_array().expect("fingers").len();
    assert_eq!(faces.len(), 6 * (2 + 2 * fingers), "{v}");

    let mut c = config(t.path());
    c.request_timeout = Duration::from_millis(300);
    let slow = service::router(AppState::open(c).expect("opens"));
    scene["fluid"]["spacing"] = json!(0.005);
    let (s, _, v) = call(
        &slow,
        "POST",
        "/v1/simulate",
        Some(&scene.to_string()),
        None,
    )
    .await;
    assert_eq!(s, StatusCode::GATEWAY_TIMEOUT, "{v}");
}

/// A held-out sample of the committed 3D preshape dataset, as a 3D question: its moment vector,
/// its cube, its palm.
/// A 3D answer's validation's miss, checked to be its own moment's against the question's.
fn own_miss_3d(body: &Value, val: &Value) -> controller::model::Miss3d {
    let moment: Vec<f64> = serde_json::from_value(val["mean_moment"].clone()).expect("vector");
    let desired: Vec<f64> = serde_json::from_value(body["desired"]["moment"].clone()).expect("d");
    let miss = controller::model::Miss3d::of(
        [moment[0], moment[1], moment[2]],
        [desired[0], desired[1], desired[2]],
    )
    .expect("defined");
    assert_eq!(
        val["miss"]["relative_norm"].as_f64(),
        Some(miss.relative_norm)
    );
    miss
}

/// The scene of record of a 3D answer, posted to `/v1/simulate`, gives its proven moment.
async fn reproduces_3d(app: &Router, val: &Value) {
    let (s, _, r) = call(
        app,
        "POST",
        "/v1/simulate",
        Some(&val["scene"].to_string()),
        None,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{r}");
    assert_eq!(r["mean_moment"], val["mean_moment"]);
}

/// Each case's body, posted to `path`, is a 422 whose problem names the case's field.
async fn each_is_a_422_naming_its_field(
    app: &Router,
    path: &str,
    cases: Vec<(&str, String, &str)>,
) {
    for (what, body, field) in cases {
        let (s, _, v) = call(app, "POST", path, Some(&body), None).await;
        assert_eq!(s.as_u16(), 422, "{what}: {v}");
        assert!(
            v["field"].as_str().is_some_and(|f| f.starts_with(field)),
            "{what}: field {} (wanted {field}): {v}",
            v["field"]
        );
    }
}

fn preshape_3d_request() -> Value {
    let data = repo().join("datasets/preshape3d-five-finger-fast-1800");
    let (_, samples) = controller::dataset::read_dataset(&data).expect("reads");
    let ens = controller::model::Ensemble::load(&repo().join("models/preshape3d-surrogate"))
        .expect("loads");
    let held_out = ens.members[0].meta.split.test[0];
    let sample = samples
        .iter()
        .find(|s| s.index == held_out)
        .expect("held out");
    let scene = sample.scene_3d.as_ref().expect("3D");
    json!({
        "dimension": 3,
        "desired": { "moment": sample.result_3d.as_ref().expect("ran").mean_moment },
        "object": scene.object,
        "palm": scene.hand.as_ref().expect("hand").palm,
    })
}

/// A 3D preshape question (since 0.4.11) is answered by the 3D surrogate and proven by a 3D
/// run: every finger named, the proof's miss its own run's against the desired vector, the
/// chosen proof the closest at the proof's cell, and the scene of record, posted to
/// `/v1/simulate`, reproduces the proven moment to the last digit. Proven at the dataset's
/// 1 cm with a loose tolerance, so that the suite can afford it.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_3d_preshape_question_is_answered_and_proven_in_3d() {
    let t = tempfile::tempdir().expect("tmp");
    let app = service::router(AppState::open(config(t.path())).expect("opens"));
    let mut body = preshape_3d_request();
    body["proof_spacing"] = json!(0.01);
    body["refine_tolerance"] = json!(0.3);
    let (s, _, v) = call(&app, "POST", "/v1/preshape", Some(&body.to_string()), None).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["dimension"], 3);
    let names: Vec<&str> = v["fingers"]
        .as_array()
        .expect("fingers")
        .iter()
        .map(|f| f["name"].as_str().expect("name"))
        .collect();
    assert_eq!(names, ["index", "middle", "ring", "little", "thumb"]);
    let val = &v["validation"];
    assert_eq!(val["spacing"].as_f64(), Some(0.01), "{val}");
    assert_eq!(val["method"], "grid");
    assert!(val["preset_error"]["mean_moment_rel_error"]
        .as_f64()
        .is_some());
    let miss = own_miss_3d(&body, val);
    let search = &v["search"];
    // Proven at the search's cell: there is no finer cell's refinement to name.
    assert!(search["finer_steps"].is_null(), "{search}");
    let proofs = search["proofs"].as_array().expect("proofs");
    let chosen = search["chosen"].as_u64().expect("chosen") as usize;
    assert_eq!(proofs[chosen]["mean_moment"], val["mean_moment"]);
    assert!(proofs
        .iter()
        .filter_map(|p| p["miss"]["relative_norm"].as_f64())
        .all(|m| m >= miss.relative_norm));
    assert_eq!(
        search["simulator_calls"].as_u64(),
        Some(proofs.len() as u64)
    );
    // The scene of record reproduces the proven moment.
    reproduces_3d(&app, val).await;
}

/// Bad 3D questions get a 422 naming the field, before any model or simulation runs.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_3d_questions_get_problems_naming_the_field() {
    let t = tempfile::tempdir().expect("tmp");
    let app = service::router(AppState::open(config(t.path())).expect("opens"));
    let good = preshape_3d_request();
    let with = |f: &dyn Fn(&mut Value)| {
        let mut v = good.clone();
        f(&mut v);
        v.to_string()
    };
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "a moment of two components",
            with(&|v| v["desired"]["moment"] = json!([1e-4, 2e-4])),
            "desired.moment",
        ),
        (
            "a zero moment",
            with(&|v| v["desired"]["moment"] = json!([0.0, 0.0, 0.0])),
            "desired.moment",
        ),
        (
            "a moment of 10 N m",
            with(&|v| v["desired"]["moment"] = json!([10.0, 0.0, 0.0])),
            "desired.moment",
        ),
        (
            "a sphere",
            with(&|v| {
                v["object"] = json!({ "shape": "sphere", "radius": 0.1, "center": [0.3, 0.2, 0.3] })
            }),
            "object.shape",
        ),
        (
            "a box that is not a cube",
            with(&|v| v["object"]["size"] = json!([0.2, 0.1, 0.2])),
            "object.size",
        ),
        (
            "a free cube",
            with(&|v| {
                v["object"]["motion"] = json!("free");
                v["object"]["density"] = json!(1200.0);
            }),
            "object.motion",
        ),
        (
            "a wrist outside the tank",
            with(&|v| v["palm"]["position"][1] = json!(0.9)),
            "palm.position[1]",
        ),
        (
            "a proof cell the study did not run",
            with(&|v| v["proof_spacing"] = json!(0.0045)),
            "proof_spacing",
        ),
        (
            "a proof cell coarser than the search's",
            with(&|v| v["proof_spacing"] = json!(0.02)),
            "proof_spacing",
        ),
        (
            "a tolerance of 90%",
            with(&|v| v["refine_tolerance"] = json!(0.9)),
            "refine_tolerance",
        ),
        (
            "an unknown field",
            with(&|v| v["mode"] = json!("mlp")),
            "mode",
        ),
    ];
    each_is_a_422_naming_its_field(&app, "/v1/preshape", cases).await;
}

/// A held-out sample of the 3D approach map as a question: its moment, its cube, its preshape.
fn approach_3d_request() -> Value {
    let data = repo().join("datasets/approach3d-five-finger-fast-2000");
    let (_, samples) = controller::dataset::read_dataset(&data).expect("reads");
    let ens = controller::model::Ensemble::load(&repo().join("models/approach3d-surrogate"))
        .expect("loads");
    let held_out = ens.members[0].meta.split.test[0];
    let sample = samples
        .iter()
        .find(|s| s.index == held_out)
        .expect("held out");
    let scene = sample.scene_3d.as_ref().expect("3D");
    let fingers = scene
        .hand
        .as_ref()
        .and_then(|h| h.fingers.clone())
        .expect("fingers");
    json!({
        "dimension": 3,
        "desired": { "moment": sample.result_3d.as_ref().expect("ran").mean_moment },
        "object": scene.object,
        "preshape": { "distal_bend_deg": fingers[0].joints_deg[1].abs() },
    })
}

/// A 3D approach question (since 0.4.12) is answered by the approach map's 3D surrogate and
/// proven by a 3D run: the answer's palm, aperture and every finger's joints are the proof's
/// scene's (each finger at the asked distal bend, the thumb's side mirrored), the miss is that
/// run's, and the scene of record reproduces the proven moment on `/v1/simulate`. Proven at
/// the dataset's 1 cm with a loose tolerance, so that the suite can afford it.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_3d_approach_question_is_answered_and_proven_in_3d() {
    let t = tempfile::tempdir().expect("tmp");
    let app = service::router(AppState::open(config(t.path())).expect("opens"));
    let mut body = approach_3d_request();
    body["proof_spacing"] = json!(0.01);
    body["refine_tolerance"] = json!(0.3);
    let (s, _, v) = call(&app, "POST", "/v1/approach", Some(&body.to_string()), None).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["dimension"], 3);
    let val = &v["validation"];
    assert_eq!(val["spacing"].as_f64(), Some(0.01), "{val}");
    let hand = &val["scene"]["hand"];
    assert_eq!(v["palm"], hand["palm"]);
    let bend = body["preshape"]["distal_bend_deg"].as_f64().expect("bend");
    let fingers = v["fingers"].as_array().expect("fingers");
    assert_eq!(fingers.len(), 5);
    for (answer, simulated) in fingers
        .iter()
        .zip(hand["fingers"].as_array().expect("fingers"))
    {
        assert_eq!(answer["name"], simulated["name"]);
        assert_eq!(answer["joints_deg"], simulated["joints_deg"]);
        let distal = answer["joints_deg"][1].as_f64().expect("distal");
        assert!((distal.abs() - bend).abs() < 1e-9, "{answer}");
    }
    let aperture = v["aperture"].as_f64().expect("aperture");
    assert!((0.1..0.6).contains(&aperture), "{aperture}");
    own_miss_3d(&body, val);
    reproduces_3d(&app, val).await;
}

/// Bad 3D approach questions get a 422 naming the field, before any simulation runs.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_3d_approach_questions_get_problems_naming_the_field() {
    let t = tempfile::tempdir().expect("tmp");
    let app = service::router(AppState::open(config(t.path())).expect("opens"));
    let good = approach_3d_request();
    let with = |f: &dyn Fn(&mut Value)| {
        let mut v = good.clone();
        f(&mut v);
        v.to_string()
    };
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "a bend past a right angle",
            with(&|v| v["preshape"]["distal_bend_deg"] = json!(120.0)),
            "preshape.distal_bend_deg",
        ),
        (
            "joints instead of a bend",
            with(&|v| v["preshape"] = json!({ "joints_deg": [55.0, -55.0] })),
            "preshape",
        ),
        (
            "a palm, which the approach answers",
            with(&|v| v["palm"] = json!({ "position": [0.3, 0.5, 0.3] })),
            "palm",
        ),
        (
            "a zero moment",
            with(&|v| v["desired"]["moment"] = json!([0.0, 0.0, 0.0])),
            "desired.moment",
        ),
        (
            "a box that is not a cube",
            with(&|v| v["object"]["size"] = json!([0.2, 0.1, 0.2])),
            "object.size",
        ),
        (
            "a proof cell the study did not run",
            with(&|v| v["proof_spacing"] = json!(0.0045)),
            "proof_spacing",
        ),
    ];
    each_is_a_422_naming_its_field(&app, "/v1/approach", cases).await;
}

/// A request that outlives its time limit is stopped between two steps and answered 504.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_slow_simulation_is_stopped_at_the_request_time_limit() {
    let t = tempfile::tempdir().expect("tmp");
    let mut c = config(t.path());
    c.request_timeout = Duration::from_millis(300);
    let app = service::router(AppState::open(c).expect("opens"));
    let mut scene: Value = serde_json::from_str(sim::scene::EXAMPLE_SCENE_JSON).expect("example");
    scene["preset"] = json!("accurate");
    let t0 = Instant::now();
    let (s, _, v) = call(&app, "POST", "/v1/simulate", Some(&scene.to_string()), None).await;
    assert_eq!(s, StatusCode::GATEWAY_TIMEOUT, "{v}");
    assert!(
        t0.elapsed() < Duration::from_secs(20),
        "took {:?}",
        t0.elapsed()
    );
}

/// With one worker and no queue, concurrent simulations beyond the first are refused with 503
/// and Retry-After, never queued without bound; the admitted one still answers.
#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn a_full_pool_answers_503_with_retry_after() {
    let t = tempfile::tempdir().expect("tmp");
    let mut c = config(t.path());
    c.workers = 1;
    c.queue = 0;
    let app = service::router(AppState::open(c).expect("opens"));
    let mut scene: Value = serde_json::from_str(sim::scene::EXAMPLE_SCENE_JSON).expect("example");
    scene["duration_s"] = json!(0.3);
    scene["preset"] = json!("fast");
    // SPH at `fast` takes long enough (about 0.4 s) for the four calls to overlap.
    scene["numerics"] = json!({ "method": "sph" });
    let body = scene.to_string();
    let calls: Vec<_> = (0..4)
        .map(|_| {
            let (app, body) = (app.clone(), body.clone());
            tokio::spawn(async move { call(&app, "POST", "/v1/simulate", Some(&body), None).await })
        })
        .collect();
    let mut ok = 0;
    let mut busy = 0;
    for c in calls {
        let (s, h, v) = c.await.expect("joins");
        match s {
            StatusCode::OK => ok += 1,
            StatusCode::SERVICE_UNAVAILABLE => {
                busy += 1;
                assert!(h.get(header::RETRY_AFTER).is_some(), "{v}");
            }
            other => panic!("unexpected {other}: {v}"),
        }
    }
    assert!(ok >= 1 && busy >= 1, "{ok} answered, {busy} refused");
}

async fn wait_for_job(
    app: &Router,
    id: i64,
    until: &dyn Fn(&Value) -> bool,
    limit: Duration,
) -> Value {
    let t0 = Instant::now();
    loop {
        let (_, _, v) = call(app, "GET", &format!("/v1/jobs/{id}"), None, None).await;
        if until(&v) {
            return v;
        }
        assert!(t0.elapsed() < limit, "job {id} did not get there: {v}");
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn jobs_need_the_token_and_a_cancelled_job_keeps_its_samples() {
    let t = tempfile::tempdir().expect("tmp");
    let mut c = config(t.path());
    c.token = Some("s3cret".into());
    let state = AppState::open(c).expect("opens");
    let _runner = state.start_jobs();
    let app = service::router(state);
    let job = json!({ "kind": "generate", "name": "big", "map": "preshape", "samples": 400, "seed": 1, "preset": "fast" }).to_string();
    let (s, _, v) = call(&app, "POST", "/v1/jobs", Some(&job), None).await;
    assert_eq!(s, StatusCode::UNAUTHORIZED, "{v}");
    let (s, _, v) = call(&app, "POST", "/v1/jobs", Some(&job), Some("wrong")).await;
    assert_eq!(s, StatusCode::UNAUTHORIZED, "{v}");
    for (bad, field) in [
        (
            json!({ "kind": "generate", "name": "../escape", "map": "preshape", "samples": 4 }),
            "name",
        ),
        (
            json!({ "kind": "generate", "name": "a/b", "map": "preshape", "samples": 4 }),
            "name",
        ),
        (
            json!({ "kind": "train", "name": "m", "dataset": "../../etc" }),
            "dataset",
        ),
        (
            json!({ "kind": "train", "name": "m", "dataset": "no-such-dataset" }),
            "dataset",
        ),
        (
            json!({ "kind": "generate", "name": "x", "map": "preshape", "samples": 0 }),
            "samples",
        ),
        (
            json!({ "kind": "generate", "name": "x", "map": "preshape", "samples": 4, "method": "auto" }),
            "method",
        ),
        (json!({ "kind": "bake", "name": "x" }), "kind"),
    ] {
        let (s, _, v) = call(
            &app,
            "POST",
            "/v1/jobs",
            Some(&bad.to_string()),
            Some("s3cret"),
        )
        .await;
        assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{bad}: {v}");
        assert_eq!(v["field"], field, "{bad}: {v}");
    }
    let (s, h, v) = call(&app, "POST", "/v1/jobs", Some(&job), Some("s3cret")).await;
    assert_eq!(s, StatusCode::ACCEPTED, "{v}");
    let id = v["id"].as_i64().expect("id");
    assert_eq!(
        h.get(header::LOCATION).and_then(|l| l.to_str().ok()),
        Some(format!("/v1/jobs/{id}").as_str())
    );
    wait_for_job(
        &app,
        id,
        &|v| v["progress"]["done"].as_u64() >= Some(1),
        Duration::from_secs(60),
    )
    .await;
    let (s, _, v) = call(&app, "POST", &format!("/v1/jobs/{id}/cancel"), None, None).await;
    assert_eq!(s, StatusCode::UNAUTHORIZED, "{v}");
    let (s, _, v) = call(
        &app,
        "POST",
        &format!("/v1/jobs/{id}/cancel"),
        None,
        Some("s3cret"),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let v = wait_for_job(
        &app,
        id,
        &|v| v["state"] == "cancelled",
        Duration::from_secs(60),
    )
    .await;
    let done = v["progress"]["done"].as_u64().expect("done");
    assert!(done > 0 && done < 400, "{v}");
    // The samples finished before the cancel are kept, in a dataset that can be resumed.
    let m = controller::dataset::Manifest::read(&t.path().join("datasets/big")).expect("manifest");
    assert!(!m.complete && m.sample_count as u64 >= done, "{m:?}");
    let (s, _, v) = call(
        &app,
        "POST",
        &format!("/v1/jobs/{id}/cancel"),
        None,
        Some("s3cret"),
    )
    .await;
    assert_eq!(s, StatusCode::CONFLICT, "{v}");
    let (_, _, list) = call(&app, "GET", "/v1/jobs", None, None).await;
    assert_eq!(list["jobs"].as_array().map(Vec::len), Some(1));
}

/// A generation job stopped by a shutdown is queued again, resumes at the next start from its
/// finished samples and completes; the dataset reads back whole.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_job_in_flight_resumes_after_a_restart() {
    let t = tempfile::tempdir().expect("tmp");
    let job = json!({ "kind": "generate", "name": "small", "map": "preshape", "samples": 12, "seed": 3, "preset": "fast" }).to_string();
    let id;
    {
        let state = AppState::open(config(t.path())).expect("opens");
        let runner = state.start_jobs();
        let app = service::router(state.clone());
        let (s, _, v) = call(&app, "POST", "/v1/jobs", Some(&job), None).await;
        assert_eq!(s, StatusCode::ACCEPTED, "{v}");
        id = v["id"].as_i64().expect("id");
        wait_for_job(
            &app,
            id,
            &|v| v["progress"]["done"].as_u64() >= Some(1),
            Duration::from_secs(60),
        )
        .await;
        state.shutdown(Duration::from_secs(60)).await;
        runner.abort();
        let (_, _, v) = call(&app, "GET", &format!("/v1/jobs/{id}"), None, None).await;
        assert_eq!(v["state"], "queued", "{v}");
        assert!(
            v["progress"]["done"].as_u64() < Some(12),
            "finished before the shutdown: {v}"
        );
    }
    let state = AppState::open(config(t.path())).expect("reopens");
    let _runner = state.start_jobs();
    let app = service::router(state);
    let v = wait_for_job(
        &app,
        id,
        &|v| v["state"] == "succeeded",
        Duration::from_secs(120),
    )
    .await;
    assert_eq!(v["result"]["samples"], 12, "{v}");
    let (m, samples) =
        controller::dataset::read_dataset(&t.path().join("datasets/small")).expect("reads");
    assert!(m.complete && samples.len() == 12);
    // The timing counts both runs (since 0.3.3): every sample simulated exactly once means
    // the restart resumed; simulating everything again would count more than 12.
    assert_eq!(
        m.timing.simulated, 12,
        "the two runs simulated {} samples for 12",
        m.timing.simulated
    );
}

/// A request in flight finishes on the model it started with; the next gets the new one.
#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn switching_models_while_a_request_is_in_flight() {
    let t = tempfile::tempdir().expect("tmp");
    let state = AppState::open(config(t.path())).expect("opens");
    let _runner = state.start_jobs();
    let app = service::router(state.clone());
    let job = json!({ "kind": "train", "name": "alt", "dataset": "preshape-fast-2000", "max_epochs": 3, "hidden": [8] }).to_string();
    let (s, _, v) = call(&app, "POST", "/v1/jobs", Some(&job), None).await;
    assert_eq!(s, StatusCode::ACCEPTED, "{v}");
    let id = v["id"].as_i64().expect("id");
    let v = wait_for_job(
        &app,
        id,
        &|v| v["state"] != "queued" && v["state"] != "running",
        Duration::from_secs(120),
    )
    .await;
    assert_eq!(v["state"], "succeeded", "{v}");
    let body = preshape_request("fast").to_string();
    let in_flight = {
        let (app, body) = (app.clone(), body.clone());
        tokio::spawn(async move { call(&app, "POST", "/v1/preshape", Some(&body), None).await })
    };
    let t0 = Instant::now();
    while state.pool.running() == 0 {
        assert!(
            t0.elapsed() < Duration::from_secs(30),
            "the request never started simulating"
        );
        tokio::time::sleep(Duration::from_millis(5)).await;
    }
    let (s, _, v) = call(&app, "POST", "/v1/models/alt/activate", None, None).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let (s, _, first) = in_flight.await.expect("joins");
    assert_eq!(s, StatusCode::OK, "{first}");
    assert_eq!(first["model"]["name"], PRESHAPE_MODEL);
    let (_, _, second) = call(&app, "POST", "/v1/preshape", Some(&body), None).await;
    assert_eq!(second["model"]["name"], "alt", "{second}");
    let (_, _, models) = call(&app, "GET", "/v1/models", None, None).await;
    let active: Vec<&str> = models["models"]
        .as_array()
        .expect("models")
        .iter()
        .filter(|m| m["active"] == true)
        .filter_map(|m| m["name"].as_str())
        .collect();
    assert!(
        active.contains(&"alt") && active.contains(&APPROACH_MODEL),
        "{models}"
    );
    let (s, _, _) = call(&app, "POST", "/v1/models/nothing/activate", None, None).await;
    assert_eq!(s, StatusCode::NOT_FOUND);
    // The choice survives a restart.
    drop(app);
    let again = service::router(AppState::open(config(t.path())).expect("reopens"));
    let (_, _, after) = call(&again, "POST", "/v1/preshape", Some(&body), None).await;
    assert_eq!(after["model"]["name"], "alt", "{after}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn readiness_metrics_openapi_and_binding() {
    let t = tempfile::tempdir().expect("tmp");
    let mut bare = config(&t.path().join("bare"));
    bare.default_models = None;
    let app = service::router(AppState::open(bare).expect("opens"));
    assert_eq!(
        call(&app, "GET", "/readyz", None, None).await.0,
        StatusCode::SERVICE_UNAVAILABLE
    );
    let (s, _, v) = call(
        &app,
        "POST",
        "/v1/preshape",
        Some(&preshape_request("fast").to_string()),
        None,
    )
    .await;
    assert_eq!(s, StatusCode::SERVICE_UNAVAILABLE, "{v}");
    let app = service::router(AppState::open(config(&t.path().join("full"))).expect("opens"));
    assert_eq!(
        call(&app, "GET", "/healthz", None, None).await.0,
        StatusCode::OK
    );
    let (s, _, v) = call(&app, "GET", "/readyz", None, None).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let mut scene: Value = serde_json::from_str(sim::scene::EXAMPLE_SCENE_JSON).expect("example");
    scene["duration_s"] = json!(0.05);
    call(&app, "POST", "/v1/simulate", Some(&scene.to_string()), None).await;
    let (s, _, text) = call(&app, "GET", "/metrics", None, None).await;
    assert_eq!(s, StatusCode::OK);
    let text = text.as_str().unwrap_or_default().to_string();
    for m in [
        "preshape_requests_total",
        "preshape_request_duration_seconds",
        "preshape_simulations_total 1",
        "preshape_pool_queue_depth",
    ] {
        assert!(text.contains(m), "{m} missing from\n{text}");
    }
    // The OpenAPI document and the router serve the same paths.
    let (_, _, doc) = call(&app, "GET", "/openapi.json", None, None).await;
    let paths = doc["paths"].as_object().expect("paths");
    for (path, methods) in paths {
        for method in methods.as_object().expect("methods").keys() {
            let concrete = path.replace("{id}", "1").replace("{name}", PRESHAPE_MODEL);
            let (s, _, v) = call(&app, &method.to_uppercase(), &concrete, None, None).await;
            assert!(
                s != StatusCode::NOT_FOUND
                    || v["detail"]
                        .as_str()
                        .is_some_and(|d| !d.contains("no such endpoint")),
                "{method} {path} documented but not served"
            );
            assert_ne!(s, StatusCode::METHOD_NOT_ALLOWED, "{method} {path}");
        }
    }
    assert_eq!(paths.len(), 15, "{:?}", paths.keys().collect::<Vec<_>>());
    // Another address than loopback needs a token.
    let mut open = config(&t.path().join("open"));
    open.addr = "0.0.0.0:0".parse().expect("addr");
    assert!(AppState::open(open.clone()).is_err());
    open.token = Some("t".into());
    assert!(AppState::open(open).is_ok());
}

/// Over a real socket on 127.0.0.1: health and a recommendation, then a bounded burst of
/// concurrent queries against a small pool where every request gets a 200 or a 503.
#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn over_a_real_socket_every_request_gets_an_answer() {
    let t = tempfile::tempdir().expect("tmp");
    let mut c = config(t.path());
    c.workers = 1;
    c.queue = 2;
    let app = service::router(AppState::open(c).expect("opens"));
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("binds");
    let addr = listener.local_addr().expect("addr");
    tokio::spawn(async move { axum::serve(listener, app).await });
    let body = preshape_request("fast").to_string();
    let answers = tokio::task::spawn_blocking(move || {
        let health = loopback::request(addr, "GET", "/healthz", None, &[], Duration::from_secs(10))
            .expect("health");
        assert_eq!(health.status, 200);
        let threads: Vec<_> = (0..8)
            .map(|_| {
                let body = body.clone();
                std::thread::spawn(move || {
                    loopback::request(
                        addr,
                        "POST",
                        "/v1/preshape",
                        Some(&body),
                        &[],
                        Duration::from_secs(120),
                    )
                })
            })
            .collect();
        threads
            .into_iter()
            .map(|t| t.join().expect("thread"))
            .collect::<Vec<_>>()
    })
    .await
    .expect("joins");
    let statuses: Vec<u16> = answers
        .iter()
        .map(|a| a.as_ref().map(|a| a.status).unwrap_or(0))
        .collect();
    assert_eq!(statuses.len(), 8);
    assert!(
        statuses.iter().all(|s| *s == 200 || *s == 503),
        "{statuses:?}"
    );
    assert!(statuses.contains(&200), "{statuses:?}");
    for a in answers.iter().flatten().filter(|a| a.status == 200) {
        assert!(a.json()["validation"]["moment_z"].is_number(), "{}", a.body);
    }
}

/// The same query gives the same answer: the README's `/v1/preshape` query in its default
/// mode (`search+refine`), asked alone and then again while three `/v1/simulate` requests keep
/// both workers busy, returns the same joints and the same proven moment to the last digit (the
/// search and refinement stop on numbers of simulations, not on wall time).
#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn the_same_query_alone_and_under_load_gets_the_same_answer() {
    let t = tempfile::tempdir().expect("tmp");
    let app = service::router(AppState::open(config(t.path())).expect("opens"));
    let query = json!({ "desired": { "moment_z": -0.1 }, "object": object(),
        "palm": { "position": [0.5, 0.7], "approach_deg": -90 }, "preset": "fast" })
    .to_string();
    let (s, _, alone) = call(&app, "POST", "/v1/preshape", Some(&query), None).await;
    assert_eq!(s, StatusCode::OK, "{alone}");
    assert_eq!(alone["search"]["mode"], "search+refine");
    let scene = std::fs::read_to_string(repo().join("examples/scenes/pinch_centered.json"))
        .expect("example");
    let load: Vec<_> = (0..3)
        .map(|_| {
            let (app, scene) = (app.clone(), scene.clone());
            tokio::spawn(
                async move { call(&app, "POST", "/v1/simulate", Some(&scene), None).await },
            )
        })
        .collect();
    let (s, _, busy) = call(&app, "POST", "/v1/preshape", Some(&query), None).await;
    for l in load {
        let (s, _, v) = l.await.expect("joins");
        assert!(
            s == StatusCode::OK || s == StatusCode::SERVICE_UNAVAILABLE,
            "{s}: {v}"
        );
    }
    assert_eq!(s, StatusCode::OK, "{busy}");
    println!(
        "alone {} {}, busy {} {}",
        alone["joints_deg"],
        alone["validation"]["moment_z"],
        busy["joints_deg"],
        busy["validation"]["moment_z"]
    );
    assert_eq!(alone["joints_deg"], busy["joints_deg"]);
    assert_eq!(
        alone["validation"]["moment_z"],
        busy["validation"]["moment_z"]
    );
    assert_eq!(
        alone["search"]["simulator_calls"],
        busy["search"]["simulator_calls"]
    );
}
