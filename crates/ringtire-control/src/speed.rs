//! Speed controller: discrete PI on the speed error with feed-forward of the target's
//! rate, split into throttle (positive demand) and brake pressure (negative demand).

use crate::{Measurements, Sampler};

/// Pedal commands from the speed controller.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SpeedCommand {
    /// Throttle pedal in [0, 1].
    pub throttle: f64,
    /// Master-cylinder brake pressure [Pa].
    pub brake_pressure: f64,
}

/// PI speed controller with anti-windup (conditional integration), sampled.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedController {
    /// Proportional gain: demanded acceleration per speed error [1/s].
    pub kp: f64,
    /// Integral gain [1/s²].
    pub ki: f64,
    /// Acceleration demand per unit throttle [m/s²] (throttle = demand / this).
    pub accel_per_throttle: f64,
    /// Deceleration per brake pressure [m/s² per Pa] (pressure = −demand / this).
    pub decel_per_pressure: f64,
    sampler: Sampler,
    integral: f64,
    held: SpeedCommand,
}

impl SpeedController {
    /// A controller sampled every `period` [s] with the default gains for a passenger car
    /// (kp 1.0 /s, ki 0.3 /s², 3 m/s² at full throttle, 1 g at 10 MPa).
    pub fn new(period: f64) -> Self {
        Self {
            kp: 1.0,
            ki: 0.3,
            accel_per_throttle: 3.0,
            decel_per_pressure: 9.81 / 10e6,
            sampler: Sampler::new(period),
            integral: 0.0,
            held: SpeedCommand::default(),
        }
    }

    /// Command for the target `speed` [m/s] changing at `target_rate` [m/s²].
    pub fn update(&mut self, m: &Measurements, target: f64, target_rate: f64) -> SpeedCommand {
        if !self.sampler.due(m.time) {
            return self.held;
        }
        let error = target - m.speed;
        let unclamped = target_rate + self.kp * error + self.ki * self.integral;
        let saturated =
            !(-self.decel_per_pressure * 20e6..=self.accel_per_throttle).contains(&unclamped);
        if !saturated || unclamped.signum() != error.signum() {
            self.integral += error * self.sampler.period();
        }
        let demand = target_rate + self.kp * error + self.ki * self.integral;
        self.held = if demand >= 0.0 {
            SpeedCommand {
                throttle: (demand / self.accel_per_throttle).clamp(0.0, 1.0),
                brake_pressure: 0.0,
            }
        } else {
            SpeedCommand {
                throttle: 0.0,
                brake_pressure: -demand / self.decel_per_pressure,
            }
        };
        self.held
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A point mass with the controller's own plant model holds the target.
    #[test]
    fn holds_speed_on_a_point_mass_with_drag() {
        let mut c = SpeedController::new(0.01);
        let (mut v, h) = (10.0, 0.001);
        for k in 0..20000 {
            let m = Measurements {
                time: k as f64 * h,
                speed: v,
                ..Default::default()
            };
            let cmd = c.update(&m, 15.0, 0.0);
            let accel = cmd.throttle * 3.0 - cmd.brake_pressure * 9.81 / 10e6 - 0.3;
            v += h * accel;
        }
        assert!((v - 15.0).abs() < 0.01, "v {v}");
    }
}
