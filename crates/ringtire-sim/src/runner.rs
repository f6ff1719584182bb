//! The fixed-step runner: steps an [`Experiment`], checks finiteness after every step,
//! records at the output rate (decimated from the step rate) and measures wall-clock time.

use std::time::Instant;

use crate::error::SimError;
use crate::experiment::Experiment;
use crate::recording::Recording;

/// Relative tolerance on the step/duration/rate ratios being whole numbers.
const RATIO_TOLERANCE: f64 = 1e-6;

/// The time grid of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeGrid {
    /// Simulated duration [s].
    pub duration_s: f64,
    /// Integrator step [s].
    pub step_s: f64,
    /// Recording rate [Hz]; a whole fraction of the step rate.
    pub output_rate_hz: f64,
}

/// Why a time grid is not acceptable: the offending key and the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct GridError {
    /// Key in the `[scenario]` table.
    pub key: &'static str,
    /// What was expected.
    pub message: String,
}

impl TimeGrid {
    /// Number of integrator steps and the decimation (steps per recorded sample).
    pub fn counts(&self) -> Result<(usize, usize), GridError> {
        let positive = |key: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(GridError {
                    key,
                    message: format!("must be a positive number, got {v}"),
                })
            }
        };
        positive("duration_s", self.duration_s)?;
        positive("step_s", self.step_s)?;
        positive("output_rate_hz", self.output_rate_hz)?;
        let whole = |ratio: f64| {
            let n = ratio.round();
            (n >= 1.0 && (ratio - n).abs() <= RATIO_TOLERANCE * n).then_some(n as usize)
        };
        let steps_per_sample = 1.0 / (self.step_s * self.output_rate_hz);
        let decimation = whole(steps_per_sample).ok_or_else(|| GridError {
            key: "output_rate_hz",
            message: format!(
                "the step rate 1/step_s = {} Hz must be a whole multiple of output_rate_hz (ratio {steps_per_sample})",
                1.0 / self.step_s
            ),
        })?;
        let steps = whole(self.duration_s / self.step_s).ok_or_else(|| GridError {
            key: "duration_s",
            message: format!(
                "must be a whole number of steps of {} s (ratio {})",
                self.step_s,
                self.duration_s / self.step_s
            ),
        })?;
        if steps < decimation {
            return Err(GridError {
                key: "duration_s",
                message: "shorter than one output sample".to_string(),
            });
        }
        Ok((steps, decimation))
    }
}

/// What a run produced.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// Recorded channels on the output grid (multiples of the output period).
    pub recording: Recording,
    /// Integrator steps taken.
    pub steps: usize,
    /// Simulated time reached, steps × step [s] (less than the duration if the experiment
    /// finished early).
    pub simulated_s: f64,
    /// Wall-clock time of the stepping loop (including recording) [s].
    pub wall_s: f64,
    /// The experiment's warnings.
    pub warnings: Vec<String>,
}

/// Largest recording a run may hold [bytes] (the time and every channel, `f64` each).
const MAX_RECORDING_BYTES: f64 = 64e9;

/// Step `experiment` up to `steps` times by `step_s`, recording whenever its sample time
/// lands on the output grid (every `decimation` steps), until it reports
/// [`Experiment::finished`].
///
/// After each step the state is checked for NaN/infinity (the error names the state entry
/// and the time); each recorded sample is checked the same way. Model errors carry the time.
pub fn run<E: Experiment + ?Sized>(
    experiment: &mut E,
    steps: usize,
    decimation: usize,
    step_s: f64,
) -> Result<RunOutput, SimError> {
    let channels = experiment.channels();
    let (samples, count) = (steps / decimation + 1, channels.len());
    let bytes = samples as f64 * (count + 1) as f64 * std::mem::size_of::<f64>() as f64;
    let too_large = |reason: String| SimError::Recording {
        samples,
        channels: count,
        bytes,
        reason,
    };
    // A bound that holds whatever the operating system promises (with overcommit, a
    // reservation of any size may succeed and fail only when written).
    if bytes > MAX_RECORDING_BYTES {
        return Err(too_large(format!(
            "more than the {:.0} GB a recording may take",
            MAX_RECORDING_BYTES / 1e9
        )));
    }
    let recording = Recording::try_new(channels, samples).map_err(|e| too_large(e.to_string()))?;
    let mut recorder = Recorder {
        row: vec![0.0; count],
        recording,
        period_s: decimation as f64 * step_s,
        tolerance_s: 1e-6 * step_s,
        next: 0,
    };
    let start = Instant::now();
    recorder.offer(experiment)?;
    let mut taken = 0;
    while taken < steps && !experiment.finished() {
        experiment.step(step_s).map_err(|source| SimError::Model {
            t_s: experiment.time(),
            source,
        })?;
        taken += 1;
        if let Some(channel) = experiment.non_finite_state() {
            return Err(SimError::NonFinite {
                channel,
                t_s: experiment.time(),
            });
        }
        recorder.offer(experiment)?;
    }
    let wall_s = start.elapsed().as_secs_f64();
    Ok(RunOutput {
        recording: recorder.recording,
        steps: taken,
        simulated_s: taken as f64 * step_s,
        wall_s,
        warnings: experiment.warnings(),
    })
}

/// Records samples that fall on the output grid, each grid point once.
struct Recorder {
    recording: Recording,
    row: Vec<f64>,
    period_s: f64,
    tolerance_s: f64,
    /// Index of the next grid point to record.
    next: usize,
}

impl Recorder {
    /// Record the experiment's sample if its time is the next grid point (or a later one).
    fn offer<E: Experiment + ?Sized>(&mut self, experiment: &mut E) -> Result<(), SimError> {
        let Some(t_s) = experiment.sample_time() else {
            return Ok(());
        };
        let index = (t_s / self.period_s).round();
        if index < self.next as f64 || (t_s - index * self.period_s).abs() > self.tolerance_s {
            return Ok(());
        }
        experiment.sample(&mut self.row);
        if let Some(i) = self.row.iter().position(|v| !v.is_finite()) {
            return Err(SimError::NonFinite {
                channel: self.recording.channels[i].name.clone(),
                t_s,
            });
        }
        // Time stamps on the exact grid (the model's clock accumulates rounding).
        self.recording.push(index * self.period_s, &self.row);
        self.next = index as usize + 1;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(duration_s: f64, step_s: f64, output_rate_hz: f64) -> TimeGrid {
        TimeGrid {
            duration_s,
            step_s,
            output_rate_hz,
        }
    }

    #[test]
    fn counts_accept_whole_ratios_and_name_the_bad_key() {
        assert_eq!(grid(2.0, 0.0002, 1000.0).counts(), Ok((10_000, 5)));
        assert_eq!(
            grid(2.0, 0.0002, 300.0).counts().unwrap_err().key,
            "output_rate_hz"
        );
        assert_eq!(
            grid(2.00005, 0.0002, 1000.0).counts().unwrap_err().key,
            "duration_s"
        );
        assert_eq!(
            grid(-1.0, 0.0002, 1000.0).counts().unwrap_err().key,
            "duration_s"
        );
        assert_eq!(
            grid(1.0, f64::NAN, 1000.0).counts().unwrap_err().key,
            "step_s"
        );
        assert_eq!(
            grid(1.0, 0.001, 2000.0).counts().unwrap_err().key,
            "output_rate_hz"
        );
    }
}
