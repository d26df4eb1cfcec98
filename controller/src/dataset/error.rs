use thiserror::Error;

/// What can go wrong with a dataset; each names the file, field or flag at fault.
#[derive(Debug, Error)]
pub enum DatasetError {
    #[error("{path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: line {line}: {reason}")]
    Corrupt {
        path: String,
        line: usize,
        reason: String,
    },
    #[error("{field}: {reason}")]
    Invalid { field: String, reason: String },
}

impl DatasetError {
    pub fn io(path: &std::path::Path, source: std::io::Error) -> Self {
        DatasetError::Io {
            path: path.display().to_string(),
            source,
        }
    }
    pub fn invalid(field: impl Into<String>, reason: impl Into<String>) -> Self {
        DatasetError::Invalid {
            field: field.into(),
            reason: reason.into(),
        }
    }
}
