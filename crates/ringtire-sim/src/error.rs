//! The errors of loading, running and writing a scenario. Each names what the user has to
//! look at: the file and key, the channel and time, or the output path.

use std::path::PathBuf;

/// An error from a model's step (the rig, the vehicle, a test fixture).
pub type ModelError = Box<dyn std::error::Error + Send + Sync>;

/// Everything that can go wrong between a scenario file and its results.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file or folder concerned.
        path: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// The scenario file is not valid TOML or does not match the schema.
    #[error("{file}:{line}:{column}: {message}")]
    Parse {
        /// The scenario file.
        file: PathBuf,
        /// 1-based line of the offending key or value (0 when unknown).
        line: usize,
        /// 1-based column.
        column: usize,
        /// What was wrong, naming the table and key.
        message: String,
    },
    /// A value is well-formed but not acceptable (out of range, inconsistent).
    #[error("{file}: key `{key}`: {message}")]
    Invalid {
        /// The scenario file.
        file: PathBuf,
        /// Dotted key, e.g. `scenario.output_rate_hz`.
        key: String,
        /// What was expected.
        message: String,
    },
    /// A state entry or recorded channel became NaN or infinite.
    #[error("`{channel}` is not finite at t = {t_s:.6} s")]
    NonFinite {
        /// The channel or state path, e.g. `tire.belt.z`.
        channel: String,
        /// Simulated time [s].
        t_s: f64,
    },
    /// The model refused to step.
    #[error("model error at t = {t_s:.6} s: {source}")]
    Model {
        /// Simulated time [s].
        t_s: f64,
        /// The model's error.
        source: ModelError,
    },
    /// The memory for the recording cannot be had.
    #[error(
        "cannot hold the recording of {samples} samples × {channels} channels ({:.1} GB): \
         {reason}; shorten scenario.duration_s or lower scenario.output_rate_hz",
        bytes / 1e9
    )]
    Recording {
        /// Samples per channel.
        samples: usize,
        /// Channels recorded.
        channels: usize,
        /// Its size, the time and every channel [bytes].
        bytes: f64,
        /// What the allocator said.
        reason: String,
    },
    /// An analysis was asked for something the recording cannot give.
    #[error("analysis: {0}")]
    Analysis(String),
    /// An output (plot, MAT file) could not be produced.
    #[error("{path}: {message}")]
    Output {
        /// The output file.
        path: PathBuf,
        /// What failed.
        message: String,
    },
}

impl SimError {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io {
            path: path.into(),
            source,
        }
    }
}
