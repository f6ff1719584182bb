//! Typed errors of road construction and loading.

use std::path::PathBuf;

/// Why a road could not be built or loaded.
#[derive(Debug, thiserror::Error)]
pub enum RoadError {
    /// A file could not be read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// A TOML road description did not parse (the message names line and key).
    #[error("{path}: {message}")]
    Toml {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// A configuration key has an invalid value.
    #[error("key `{key}`: {message}")]
    Invalid {
        /// The key, as written in the file (`height_m`, `layers[1].angle_deg`).
        key: String,
        /// What was expected.
        message: String,
    },
    /// A data file (CSV profile, CRG) is malformed at a line.
    #[error("{path}: {}{message}", at_line(*line))]
    Data {
        /// The file.
        path: PathBuf,
        /// 1-based line number (0 when the file as a whole is wrong).
        line: usize,
        /// What was expected.
        message: String,
    },
    /// An error inside a file named by the road description.
    #[error("{path}: {source}")]
    InFile {
        /// The road description file.
        path: PathBuf,
        /// The error.
        source: Box<RoadError>,
    },
}

/// "line N: " for a 1-based line, nothing for 0 (the file as a whole).
fn at_line(line: usize) -> String {
    if line == 0 {
        String::new()
    } else {
        format!("line {line}: ")
    }
}

impl RoadError {
    /// An invalid value of `key`.
    pub fn invalid(key: impl Into<String>, message: impl Into<String>) -> Self {
        RoadError::Invalid {
            key: key.into(),
            message: message.into(),
        }
    }

    /// The same error, with its key prefixed by `prefix` (`layers[2]`).
    pub(crate) fn in_key(self, prefix: &str) -> Self {
        match self {
            RoadError::Invalid { key, message } => RoadError::Invalid {
                key: format!("{prefix}.{key}"),
                message,
            },
            other => other,
        }
    }
}

/// Checks that a configuration value is finite.
pub(crate) fn finite(key: &str, value: f64) -> Result<f64, RoadError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(RoadError::invalid(
            key,
            format!("must be a finite number, got {value}"),
        ))
    }
}

/// Checks that a configuration value is finite and > 0.
pub(crate) fn positive(key: &str, value: f64) -> Result<f64, RoadError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(RoadError::invalid(
            key,
            format!("must be a finite number > 0, got {value}"),
        ))
    }
}
