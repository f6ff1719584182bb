//! Typed errors of the vehicle crate.

use thiserror::Error;

/// Everything that can go wrong building or running a vehicle.
#[derive(Debug, Error)]
pub enum VehicleError {
    /// A vehicle or maneuver file could not be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// A TOML file is malformed, has an unknown key or misses a key (the message names it).
    #[error("{path}: {message}")]
    Parse {
        /// The file (or `<string>`).
        path: String,
        /// The parser's message, naming the key and line.
        message: String,
    },
    /// A parameter is out of its physical range.
    #[error("parameter `{key}` = {value}: {expected}")]
    BadParameter {
        /// Key of the parameter in the vehicle file.
        key: String,
        /// The offending value.
        value: f64,
        /// What was expected.
        expected: String,
    },
    /// A lookup table is malformed.
    #[error("table `{key}`: {reason}")]
    BadTable {
        /// Key of the table in the vehicle file.
        key: String,
        /// What is wrong.
        reason: String,
    },
    /// The static equilibrium could not be found (e.g. a tire that carries no load).
    #[error("static equilibrium not found: {0}")]
    NoEquilibrium(String),
    /// The state became non-finite during a run: the integration diverged.
    #[error(
        "the chassis state became non-finite at t = {time_s:.6} s: the integration \
         diverged; a step shorter than {step_s} s helps where the tires' fast states outrun \
         it (rigid-ring tires at high speed or light load: docs/vehicle.md, \"Why the step \
         stays at 2 ms\")"
    )]
    NonFinite {
        /// Simulated time [s].
        time_s: f64,
        /// The step [s].
        step_s: f64,
    },
}
