//! Errors of building a tyre model or a rig from files.

use std::path::PathBuf;

use crate::ring::RingParamError;

/// Why a tyre model (or the rig around it) cannot be built.
#[derive(Debug, thiserror::Error)]
pub enum TireError {
    /// The property file could not be read or understood.
    #[error(transparent)]
    Tir(#[from] ringtire_mf::TirError),
    /// A rigid-ring parameter is out of range.
    #[error(transparent)]
    RingParam(#[from] RingParamError),
    /// A file could not be read.
    #[error("{}: {message}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// A TOML file has a syntax error, an unknown key or a wrong type.
    #[error("{}: {message}", path.display())]
    Toml {
        /// The file.
        path: PathBuf,
        /// The parser's message (with line and key).
        message: String,
    },
    /// A configuration value is out of range.
    #[error("{key}: {message}")]
    Config {
        /// The key (e.g. `rig.speed_kmh`).
        key: String,
        /// What was expected.
        message: String,
    },
}
