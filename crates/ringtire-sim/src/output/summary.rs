//! `summary.json`: the run's facts and metrics (`design.md` §1).

use std::path::Path;

use serde::Serialize;

use crate::error::SimError;
use crate::output::atomic::write_file;

/// Scenario-specific metrics, keyed by name with the unit in the key
/// (`braking_distance_m`, `psd_peaks_hz`, …).
pub type Metrics = serde_json::Map<String, serde_json::Value>;

/// Smallest wall time used for the real-time factor [s] (keeps it finite).
const MIN_WALL_S: f64 = 1e-9;

/// The content of `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// `[scenario] name`.
    pub scenario: String,
    /// `rig` or `vehicle`.
    pub kind: String,
    /// Simulated time [s].
    pub simulated_s: f64,
    /// Wall-clock time of the main run's stepping loop [s] (not the baseline, not writing).
    pub wall_s: f64,
    /// `simulated_s / wall_s` [-].
    pub real_time_factor: f64,
    /// Integrator steps of the main run.
    pub steps: usize,
    /// Integrator step [s].
    pub step_s: f64,
    /// Recording rate [Hz].
    pub output_rate_hz: f64,
    /// Warnings of the model and of the analysis.
    pub warnings: Vec<String>,
    /// Metrics.
    pub metrics: Metrics,
}

impl Summary {
    /// The real-time factor of `simulated_s` in `wall_s`.
    pub fn real_time_factor(simulated_s: f64, wall_s: f64) -> f64 {
        simulated_s / wall_s.max(MIN_WALL_S)
    }

    /// Write as pretty JSON to `path`.
    pub fn write(&self, path: &Path) -> Result<(), SimError> {
        let text = serde_json::to_string_pretty(self).map_err(|e| SimError::Output {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        write_file(path, format!("{text}\n").as_bytes())
    }
}
