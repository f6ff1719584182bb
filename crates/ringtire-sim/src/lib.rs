//! ringtire-sim: scenarios (TOML), the fixed-step runner, recording, analysis (Welch PSD,
//! peaks, metrics), writers (CSV, MAT, JSON), SVG plots and the HTML report.
//!
//! `ringtire run` is [`run_scenario`]: load a [`Scenario`], build the experiment its `kind`
//! names (the fixed-axle rig or the vehicle, adapted to the [`Experiment`] trait), step it
//! with [`runner::run`], and write the results atomically with [`pipeline::execute`].
//! Any model that implements [`Experiment`] can use the same pipeline.
#![warn(missing_docs)]

pub mod analysis;
pub mod error;
pub mod experiment;
mod kinds;
pub mod output;
pub mod pipeline;
pub mod plots;
pub mod recording;
pub mod runner;
pub mod scenario;

use std::path::Path;

pub use error::{ModelError, SimError};
pub use experiment::Experiment;
pub use output::summary::Summary;
pub use pipeline::{RoadChoice, Setup};
pub use recording::Recording;
pub use scenario::Scenario;

/// Run the scenario file `file` and write its results into the folder `out`.
pub fn run_scenario(file: &Path, out: &Path) -> Result<Summary, SimError> {
    let scenario = Scenario::load(file)?;
    pipeline::execute(&scenario, &mut |road| kinds::build(&scenario, road), out)
}
