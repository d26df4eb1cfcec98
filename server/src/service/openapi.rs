//! `GET /openapi.json`: the OpenAPI 3.1 description of every endpoint. The schemas of every
//! request and answer body are derived from the Rust types the handlers parse and send
//! (`schemars`, JSON Schema 2020-12, the dialect of OpenAPI 3.1), so the document cannot drift
//! from the code: a field added to a type appears here with its doc comment as description.
//! The paths are listed here, each naming its types; a test checks that the document and the
//! router list the same paths, and CI validates the document (`openapi-spec-validator`).

use super::job_types::JobRequest;
use super::problem::Problem;
use super::recommend::{ApproachBody, ApproachResponse, PreshapeBody, PreshapeResponse};
use super::simulate::Picture;
use super::views;
use axum::Json;
use schemars::generate::{SchemaGenerator, SchemaSettings};
use schemars::transform::RecursiveTransform;
use schemars::{JsonSchema, Schema};
use serde_json::{json, Map, Value};
use sim::scene::SceneSpec;

/// The document under construction: the paths, and the generator that collects every type
/// they name under `#/components/schemas`.
struct Document {
    generator: SchemaGenerator,
}

impl Document {
    fn new() -> Self {
        let settings = SchemaSettings::draft2020_12()
            .with(|s| {
                s.definitions_path = "/components/schemas".into();
                s.meta_schema = None;
            })
            .with_transform(RecursiveTransform(unwrap_description))
            .with_transform(RecursiveTransform(string_enum));
        Document {
            generator: settings.into_generator(),
        }
    }

    /// A `$ref` to `T`'s schema (or the schema itself for a plain type), registering `T`.
    fn schema<T: JsonSchema>(&mut self) -> Value {
        self.generator.subschema_for::<T>().to_value()
    }

    fn body<T: JsonSchema>(&mut self) -> Value {
        json!({ "required": true, "content": { "application/json": { "schema": self.schema::<T>() } } })
    }

    fn ok<T: JsonSchema>(&mut self, description: &str) -> Value {
        json!({ "description": description, "content": { "application/json": { "schema": self.schema::<T>() } } })
    }

    fn problem(&mut self, description: &str) -> Value {
        json!({ "description": description,
                "content": { "application/problem+json": { "schema": self.schema::<Problem>() } } })
    }

    /// The problems every body-taking endpoint can answer with, added to `responses`.
    fn with_problems(&mut self, mut responses: Value) -> Value {
        let p = "problem details (RFC 9457) naming the field at fault";
        let mut problems = Map::new();
        for status in ["400", "413", "415", "422", "504"] {
            problems.insert(status.into(), self.problem(p));
        }
        problems.insert(
            "503".into(),
            self.problem("every simulation worker and queue slot is taken; see Retry-After"),
        );
        if let Some(r) = responses.as_object_mut() {
            for (status, v) in problems {
                r.entry(status).or_insert(v);
            }
        }
        responses
    }

    /// 422 on the recommendation endpoints: a field out of range (`type` .../invalid-value, with
    /// `field`), or no candidate answer could be proven (`type` .../unproven: every candidate's
    /// re-simulation was refused or ended unstable; `detail` lists why).
    fn unproven(&mut self) -> Value {
        self.problem("problem details: type https://preshape.dev/problems/invalid-value naming the field, or https://preshape.dev/problems/unproven when no candidate answer re-simulated to a stable result (detail says why for each)")
    }

    fn paths(&mut self) -> Value {
        let secured = json!([{ "bearer": [] }]);
        let id = json!([{ "name": "id", "in": "path", "required": true, "schema": { "type": "integer" } }]);
        let name = json!([{ "name": "name", "in": "path", "required": true, "schema": { "type": "string" } }]);
        let unauthorised = self.problem("missing or wrong bearer token");
        let no_job = self.problem("no such job");
        let r = json!({ "200": self.ok::<PreshapeResponse>("a proven recommendation: its re-simulation ran to a stable result (a 2D question's answer, or a 3D one's with dimension 3)"), "422": self.unproven() });
        let preshape_r = self.with_problems(r);
        let r = json!({ "200": self.ok::<ApproachResponse>("a proven recommendation: its re-simulation ran to a stable result (a 2D question's answer, or a 3D one's with dimension 3)"), "422": self.unproven() });
        let approach_r = self.with_problems(r);
        let r = json!({ "200": self.ok::<views::SimulateAnswer>("the simulation result: a 2D scene's (contract section 3) or a 3D scene's (section 3a, dimension 3)") });
        let simulate_r = self.with_problems(r);
        let r = json!({ "200": self.ok::<super::page::OutlineAnswer>("the scene's polygons, or a 3D scene's faces (dimension 3)") });
        let outline_r = self.with_problems(r);
        let r = json!({ "202": self.ok::<views::JobView>("the job, queued; Location names it"),
                        "401": unauthorised.clone(),
                        "409": self.problem("a dataset or model of that name exists") });
        let create_job_r = self.with_problems(r);
        json!({
            "/v1/preshape": { "post": { "operationId": "preshape",
                "summary": "Joint angles that give the desired moment (2D) or moment vector (3D, dimension 3) from a palm pose, re-simulated",
                "requestBody": self.body::<PreshapeBody>(),
                "responses": preshape_r } },
            "/v1/approach": { "post": { "operationId": "approach",
                "summary": "Palm pose and aperture for a preshape that give the desired moment (2D) or moment vector (3D, dimension 3), re-simulated",
                "requestBody": self.body::<ApproachBody>(),
                "responses": approach_r } },
            "/v1/simulate": { "post": { "operationId": "simulate",
                "summary": "Simulate a scene (contract section 2, or 2a in 3D) and return its result (section 3, or 3a)",
                "parameters": [{ "name": "picture", "in": "query", "required": false, "schema": self.schema::<Picture>(),
                    "description": "adds picture_png: the state at the end, coloured by this field, as a base64 PNG" }],
                "requestBody": self.body::<views::SimulateBody>(),
                "responses": simulate_r } },
            "/v1/outline": { "post": { "operationId": "outline",
                "summary": "A scene's tank, object and hand at the start as polygons (m), or a 3D scene's faces, from the simulator's geometry, checked as /v1/simulate checks it",
                "requestBody": self.body::<views::SimulateBody>(),
                "responses": outline_r } },
            "/v1/example": { "get": { "operationId": "example", "summary": "The built-in example scene (contract section 2)",
                "responses": { "200": self.ok::<SceneSpec>("the example scene") } } },
            "/": { "get": { "operationId": "page", "summary": "The web page: ask, simulate, jobs and models",
                "responses": { "200": { "description": "the page", "content": { "text/html": { "schema": { "type": "string" } } } } } } },
            "/v1/jobs": {
                "get": { "operationId": "list_jobs", "summary": "List jobs",
                    "responses": { "200": self.ok::<views::JobList>("every job") } },
                "post": { "operationId": "create_job", "summary": "Start a dataset generation or training job", "security": secured,
                    "requestBody": self.body::<JobRequest>(),
                    "responses": create_job_r } },
            "/v1/jobs/{id}": { "get": { "operationId": "get_job", "summary": "A job's state and progress", "parameters": id,
                "responses": { "200": self.ok::<views::JobView>("the job"), "400": self.problem("not a job id"), "404": no_job } } },
            "/v1/jobs/{id}/cancel": { "post": { "operationId": "cancel_job",
                "summary": "Stop a job after the work in flight; finished work is kept",
                "parameters": id, "security": secured,
                "responses": { "200": self.ok::<views::JobView>("the job, cancelling or cancelled"), "401": unauthorised,
                               "400": self.problem("not a job id"), "404": no_job,
                               "409": self.problem("the job has ended already") } } },
            "/v1/models": { "get": { "operationId": "list_models", "summary": "Checkpoints with their metrics, and which is active per map",
                "responses": { "200": self.ok::<views::ModelList>("the model registry") } } },
            "/v1/models/{name}/activate": { "post": { "operationId": "activate_model",
                "summary": "Make a checkpoint the active model of its map, without a restart",
                "parameters": name, "security": secured,
                "responses": { "200": self.ok::<views::Activated>("activated"), "401": unauthorised,
                               "404": self.problem("no such model"), "422": self.problem("the checkpoint cannot be loaded") } } },
            "/healthz": { "get": { "operationId": "healthz", "summary": "Liveness",
                "responses": { "200": self.ok::<views::Health>("alive") } } },
            "/readyz": { "get": { "operationId": "readyz", "summary": "Ready once a model is loaded",
                "responses": { "200": self.ok::<views::Readiness>("ready"), "503": self.ok::<views::Readiness>("no model loaded") } } },
            "/metrics": { "get": { "operationId": "metrics",
                "summary": "Prometheus text: requests, latencies, simulations, queue depth, re-simulation error",
                "responses": { "200": { "description": "metrics", "content": { "text/plain": { "schema": { "type": "string" } } } } } } },
            "/openapi.json": { "get": { "operationId": "openapi", "summary": "This document",
                "responses": { "200": { "description": "OpenAPI 3.1", "content": { "application/json": { "schema": { "type": "object" } } } } } } }
        })
    }
}

/// A doc comment as a description: its hard-wrapped lines joined into paragraphs, and rustdoc's
/// link brackets (``[`Method::default_cfl`]``) dropped for the code span inside.
fn unwrap_description(schema: &mut Schema) {
    let Some(Value::String(text)) = schema.get_mut("description") else {
        return;
    };
    let paragraphs: Vec<String> = text
        .split("\n\n")
        .map(|p| p.split('\n').map(str::trim).collect::<Vec<_>>().join(" "))
        .collect();
    let mut joined = paragraphs.join("\n\n");
    while let Some(start) = joined.find("[`") {
        let Some(len) = joined[start..].find("`]") else {
            break;
        };
        let end = start + len;
        joined.replace_range(end + 1..end + 2, "");
        joined.replace_range(start..start + 1, "");
    }
    *text = joined;
}

/// A unit-variant enum as `{"type": "string", "enum": [...]}`. schemars writes an enum whose
/// variants have doc comments as a `oneOf` of `const`s, one per variant, to keep each one's
/// description; client generators read a plain `enum` best (openapi-python-client 0.29 parses
/// such a `oneOf` as its first `const` only). Each variant's description moves into the
/// enum's as "`name`: description".
fn string_enum(schema: &mut Schema) {
    let Some(Value::Array(variants)) = schema.get("oneOf") else {
        return;
    };
    let mut names = Vec::new();
    let mut described = Vec::new();
    for v in variants {
        let (Some(Value::String(name)), Some("string") | None) =
            (v.get("const"), v.get("type").and_then(Value::as_str))
        else {
            return;
        };
        if v.as_object().is_some_and(|o| {
            o.keys()
                .any(|k| !matches!(k.as_str(), "const" | "type" | "description"))
        }) {
            return;
        }
        if let Some(Value::String(d)) = v.get("description") {
            described.push(format!("`{name}`: {d}"));
        }
        names.push(Value::String(name.clone()));
    }
    let Some(object) = schema.as_object_mut() else {
        return;
    };
    object.remove("oneOf");
    object.insert("type".into(), "string".into());
    object.insert("enum".into(), Value::Array(names));
    if !described.is_empty() {
        let own = object
            .get("description")
            .and_then(Value::as_str)
            .map(|d| format!("{d} "))
            .unwrap_or_default();
        let text = format!("{own}{}", described.join("; "));
        object.insert("description".into(), text.into());
    }
}

/// The whole document.
pub fn spec() -> Value {
    let mut doc = Document::new();
    let paths = doc.paths();
    let schemas = doc.generator.take_definitions(true);
    json!({
        "openapi": "3.1.0",
        "info": { "title": "preshape", "version": env!("CARGO_PKG_VERSION"),
                  "description": "Hand preshapes and approaches that give an underwater object a desired moment, each answer proven by re-simulation. Contract: docs/contract.md.",
                  "license": { "name": "MIT OR Apache-2.0", "identifier": "MIT OR Apache-2.0" } },
        "servers": [{ "url": "http://127.0.0.1:8080", "description": "preshape serve on its defaults" }],
        "paths": paths,
        "components": {
            "securitySchemes": { "bearer": { "type": "http", "scheme": "bearer" } },
            "schemas": schemas
        }
    })
}

pub async fn document() -> Json<Value> {
    Json(spec())
}
