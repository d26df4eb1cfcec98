//! The web page for people (`GET /`): its files are embedded in the binary, so the page works
//! with no network; it talks to the same API as any client, plus two helpers for drawing:
//! `GET /v1/example` (the built-in example scene) and `POST /v1/outline` (a scene's polygons
//! from the simulator's own geometry).

use super::problem::{ApiJson, Problem};
use axum::http::header;
use axum::response::IntoResponse;
use axum::Json;
use sim::output::{scene_outline, scene_outline_3d, SceneOutline, SceneOutline3d};

const INDEX: &str = include_str!("page/index.html");
const APP_JS: &str = include_str!("page/app.js");
const APP_CSS: &str = include_str!("page/app.css");

pub async fn index() -> impl IntoResponse {
    ([(header::CONTENT_TYPE, "text/html; charset=utf-8")], INDEX)
}

pub async fn app_js() -> impl IntoResponse {
    (
        [(header::CONTENT_TYPE, "text/javascript; charset=utf-8")],
        APP_JS,
    )
}

pub async fn app_css() -> impl IntoResponse {
    ([(header::CONTENT_TYPE, "text/css; charset=utf-8")], APP_CSS)
}

/// `GET /v1/example`: the built-in example scene (contract section 2).
pub async fn example() -> Result<Json<serde_json::Value>, Problem> {
    serde_json::from_str(sim::scene::EXAMPLE_SCENE_JSON)
        .map(Json)
        .map_err(|e| Problem::internal(e.to_string()))
}

/// `POST /v1/outline`'s answer: a 2D scene's polygons, or (since 0.4.11) a 3D scene's faces.
#[derive(Debug, Clone, serde::Serialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum OutlineAnswer {
    Planar(SceneOutline),
    Volumetric(SceneOutline3d),
}

/// `POST /v1/outline`: the scene checked as `/v1/simulate` would check it, then its tank,
/// object and hand (at the start) as polygons, or for a 3D scene (since 0.4.11; refused naming
/// `dimension` before) its bodies' faces; a scene that cannot run is a problem naming the
/// field, as it would be there.
pub async fn outline(
    ApiJson(body): ApiJson<serde_json::Value>,
) -> Result<Json<OutlineAnswer>, Problem> {
    if body.get("dimension").and_then(serde_json::Value::as_u64) == Some(3) {
        let spec: sim::scene::Scene3dSpec = super::problem::parse_value(body)?;
        let scene = sim::scene::Scene3d::check(&spec)
            .map_err(|e| Problem::unprocessable(e.field, e.reason))?;
        return Ok(Json(OutlineAnswer::Volumetric(scene_outline_3d(
            &scene, 0.0,
        ))));
    }
    let spec = super::simulate::scene_of(body)?;
    let scene = sim::Scene::check(&spec).map_err(|e| Problem::unprocessable(e.field, e.reason))?;
    Ok(Json(OutlineAnswer::Planar(scene_outline(&scene, 0.0))))
}
