//! Controllers for the vehicle: a speed controller, path followers (constant-radius circle,
//! lane change with preview) and a slip-threshold ABS.
//!
//! Controllers see measurements ([`Measurements`]), never the vehicle. They are
//! discrete-time: each has its own sample period and holds its output between samples
//! (zero-order hold); call `update` at every simulation step, and it recomputes only
//! when a sample instant has passed.
#![warn(missing_docs)]

pub mod abs;
pub mod path;
pub mod speed;

pub use abs::{AbsConfig, AbsMode, SlipThresholdAbs, WheelSpeedSignal};
pub use path::{CircleFollower, LaneChange, LaneChangeFollower, SingleTrack};
pub use speed::{SpeedCommand, SpeedController};

/// What a driver or controller can measure on the vehicle (SI, ISO 8855).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Measurements {
    /// Simulated time [s].
    pub time: f64,
    /// CG position x, y in the earth frame [m].
    pub position: [f64; 2],
    /// Heading (yaw) angle, unwrapped [rad].
    pub yaw: f64,
    /// Forward speed in the intermediate (heading) frame [m/s].
    pub speed: f64,
    /// Lateral speed in the intermediate frame [m/s].
    pub lateral_speed: f64,
    /// Yaw rate [rad/s].
    pub yaw_rate: f64,
    /// Longitudinal acceleration in the intermediate frame [m/s²].
    pub longitudinal_acceleration: f64,
    /// Lateral acceleration in the intermediate frame [m/s²].
    pub lateral_acceleration: f64,
    /// Wheel spin rates FL, FR, RL, RR [rad/s].
    pub wheel_spin: [f64; 4],
}

/// Zero-order-hold timing shared by the controllers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampler {
    period: f64,
    next: f64,
}

impl Sampler {
    /// A sampler with `period` [s], first sample at time 0.
    pub fn new(period: f64) -> Self {
        Self {
            period: period.max(1e-6),
            next: f64::NEG_INFINITY,
        }
    }

    /// True when a sample is due at `time` (and schedules the next one).
    pub fn due(&mut self, time: f64) -> bool {
        if time + 1e-12 >= self.next {
            self.next = if self.next.is_finite() {
                self.next + self.period
            } else {
                time + self.period
            };
            if self.next <= time {
                self.next = time + self.period;
            }
            true
        } else {
            false
        }
    }

    /// The sample period [s].
    pub fn period(&self) -> f64 {
        self.period
    }
}
