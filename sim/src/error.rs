//! Typed errors: a scene that cannot run names its field; a run that goes unstable says when
//! and where.

use crate::units::{Real, Vec2};
use thiserror::Error;

/// A scene was refused before anything ran.
#[derive(Debug, Clone, Error, PartialEq)]
#[error("{field}: {reason}")]
pub struct SceneError {
    /// The JSON path of the offending field, e.g. `hand.thickness`.
    pub field: String,
    /// What was wrong and what was expected.
    pub reason: String,
}

impl SceneError {
    pub fn new(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            reason: reason.into(),
        }
    }
}

/// A run was stopped because its numbers stopped being physical.
#[derive(Debug, Clone, Error, PartialEq)]
#[error("simulation unstable at step {step} (t = {time_s:.5} s) near ({:.4}, {:.4}) m: {what}", .position.x, .position.y)]
pub struct Instability {
    pub step: u64,
    pub time_s: Real,
    /// Where the worst particle was.
    pub position: Vec2,
    pub what: String,
}

/// Everything that can go wrong running a scene.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum SimError {
    /// (Its message carries the scene error's, so the scene error is not also its `source`:
    /// a chain printed whole, as the command line prints errors, would say it twice.)
    #[error("invalid scene: {0}")]
    Scene(SceneError),
    #[error(transparent)]
    Unstable(#[from] Instability),
    /// The caller stopped the run (a deadline passed, a job was cancelled).
    #[error("stopped at t = {time_s} s: {reason}")]
    Stopped { time_s: f64, reason: String },
}

impl From<SceneError> for SimError {
    fn from(e: SceneError) -> SimError {
        SimError::Scene(e)
    }
}
