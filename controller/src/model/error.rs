use crate::dataset::DatasetError;
use thiserror::Error;

/// What can go wrong with a model; each names the file, field or flag at fault.
#[derive(Debug, Error)]
pub enum ModelError {
    #[error("{path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    /// A checkpoint that cannot be trusted: nothing of it is loaded.
    #[error("{path}: corrupt checkpoint: {reason}")]
    Corrupt { path: String, reason: String },
    /// A checkpoint or dataset that is sound but does not fit the request.
    #[error("{field}: {reason}")]
    Mismatch { field: String, reason: String },
    #[error("{field}: {reason}")]
    Invalid { field: String, reason: String },
    #[error(transparent)]
    Dataset(#[from] DatasetError),
}

impl ModelError {
    pub fn io(path: &std::path::Path, source: std::io::Error) -> Self {
        ModelError::Io {
            path: path.display().to_string(),
            source,
        }
    }
    pub fn corrupt(path: &std::path::Path, reason: impl Into<String>) -> Self {
        ModelError::Corrupt {
            path: path.display().to_string(),
            reason: reason.into(),
        }
    }
    pub fn mismatch(field: impl Into<String>, reason: impl Into<String>) -> Self {
        ModelError::Mismatch {
            field: field.into(),
            reason: reason.into(),
        }
    }
    pub fn invalid(field: impl Into<String>, reason: impl Into<String>) -> Self {
        ModelError::Invalid {
            field: field.into(),
            reason: reason.into(),
        }
    }
}
