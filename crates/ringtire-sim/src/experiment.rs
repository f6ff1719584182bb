//! The interface the runner drives: anything that can be stepped at a fixed step and
//! reports named, unit-carrying channels (the fixed-axle rig, the vehicle, test fixtures).

use ringtire_core::Channel;

use crate::error::ModelError;

/// A simulated experiment, stepped by [`crate::runner::run`] at a fixed step.
///
/// The runner calls [`Experiment::step`] repeatedly, checks [`Experiment::non_finite_state`]
/// after every step, and calls [`Experiment::sample`] at the recording rate. A step must not
/// allocate or do I/O; warnings are collected and returned at the end, not printed.
pub trait Experiment {
    /// The recorded channels (name, SI unit), in the order [`Experiment::sample`] writes them.
    fn channels(&self) -> Vec<Channel>;

    /// Current simulated time [s].
    fn time(&self) -> f64;

    /// Advance the experiment by `h` seconds.
    fn step(&mut self, h: f64) -> Result<(), ModelError>;

    /// Write the value of every channel at [`Experiment::sample_time`] into `out` (same
    /// order as [`Experiment::channels`]; `out.len()` equals the channel count).
    fn sample(&mut self, out: &mut [f64]);

    /// The time [s] the values of [`Experiment::sample`] belong to, or `None` while there
    /// is no valid sample yet. Most experiments sample their current state (the default);
    /// a model that reports the evaluation made at the start of its last step (the
    /// vehicle) returns that step's start time.
    fn sample_time(&self) -> Option<f64> {
        Some(self.time())
    }

    /// True when the experiment has ended before the scenario's duration (e.g. a braking
    /// test once the vehicle is at rest).
    fn finished(&self) -> bool {
        false
    }

    /// Name (layout path) of the first state entry that is NaN or infinite, if any.
    fn non_finite_state(&self) -> Option<String>;

    /// Warnings collected so far (e.g. a .tir value outside its range, a wheel that left
    /// the ground), one sentence each.
    fn warnings(&self) -> Vec<String> {
        Vec::new()
    }
}
