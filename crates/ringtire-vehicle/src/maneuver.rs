//! The `[vehicle]` and `[maneuver]` tables of a scenario file, and the maneuver driver
//! that turns them into [`Controls`] from measurements at each step.
//!
//! Open-loop inputs: steering-wheel step (with a ramp), table, sine; brake pressure step
//! or table. Closed loop: a speed controller (hold the initial speed, a target, or a
//! constant-acceleration ramp), for the ISO 4138 steady-state circle a constant-radius
//! path follower, for a lane change a previewing driver, and a slip-threshold ABS on the
//! brake pressure (`ringtire_control`).
//! Controllers are sampled with their own period and hold their output in between
//! (zero-order hold).

use crate::config::{finite, non_negative, positive};
use crate::error::VehicleError;
use crate::table::Table;
use crate::vehicle::Controls;
use ringtire_control::{
    AbsConfig, CircleFollower, LaneChange, LaneChangeFollower, Measurements, SingleTrack,
    SlipThresholdAbs, SpeedController,
};
use serde::Deserialize;
use std::path::PathBuf;

const DEG: f64 = std::f64::consts::PI / 180.0;
const BAR: f64 = 1e5;

/// `[vehicle]` of a scenario.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSection {
    /// Vehicle file, relative to the scenario file.
    pub file: PathBuf,
    /// Initial forward speed [km/h].
    pub speed_kmh: f64,
}

/// Steering-wheel input.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum SteeringInput {
    /// Straight ahead.
    None,
    /// Step from 0 to `angle_deg`, starting at `start_s`, linear over `ramp_s`.
    Step {
        /// Start time [s].
        start_s: f64,
        /// Ramp duration [s].
        ramp_s: f64,
        /// Final steering-wheel angle [deg] (+ = left).
        angle_deg: f64,
    },
    /// Piecewise-linear table of steering-wheel angle against time (held after the end).
    Table {
        /// Times [s], increasing.
        time_s: Vec<f64>,
        /// Steering-wheel angles [deg].
        angle_deg: Vec<f64>,
    },
    /// Sine from `start_s` for `cycles` periods.
    Sine {
        /// Start time [s].
        start_s: f64,
        /// Amplitude [deg].
        amplitude_deg: f64,
        /// Frequency [Hz].
        frequency_hz: f64,
        /// Number of periods.
        cycles: f64,
    },
    /// Hold a circle of `radius_m` (+ = left turn) through the start point (ISO 4138
    /// constant radius), by a pure-pursuit path follower.
    Circle {
        /// Radius [m].
        radius_m: f64,
        /// Preview time [s].
        preview_s: f64,
    },
    /// Change lane along the earth x axis by a previewing driver: a half-cosine path from
    /// y = 0 at `start_m` to `offset_m` (+ = left) at `start_m + length_m`.
    LaneChange {
        /// Where the change starts (earth x) [m].
        start_m: f64,
        /// Its length along x [m].
        length_m: f64,
        /// Lateral offset [m].
        offset_m: f64,
        /// Preview time [s].
        preview_s: f64,
    },
}

/// Brake line pressure input (master cylinder, all wheels).
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum BrakeInput {
    /// No braking.
    None,
    /// Step to `pressure_bar` at `start_s`, linear over `ramp_s`.
    Step {
        /// Start time [s].
        start_s: f64,
        /// Ramp duration [s].
        ramp_s: f64,
        /// Pressure [bar].
        pressure_bar: f64,
    },
    /// Piecewise-linear table (held after the end).
    Table {
        /// Times [s].
        time_s: Vec<f64>,
        /// Pressures [bar].
        pressure_bar: Vec<f64>,
    },
}

/// Speed control.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum SpeedInput {
    /// No throttle (coast).
    None,
    /// Hold the initial speed.
    Hold,
    /// Go to and hold `speed_kmh`.
    Target {
        /// Target speed [km/h].
        speed_kmh: f64,
    },
    /// Increase the speed at `accel_mps2` from the initial speed (ISO 4138 slowly
    /// increasing speed), up to `max_speed_kmh`.
    Ramp {
        /// Target acceleration [m/s²].
        accel_mps2: f64,
        /// Speed at which the ramp stops [km/h].
        max_speed_kmh: f64,
    },
}

/// `[maneuver]` of a scenario.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ManeuverConfig {
    /// Steering-wheel input.
    pub steering: SteeringInput,
    /// Brake pressure input.
    pub brake: BrakeInput,
    /// Speed controller.
    pub speed: SpeedInput,
    /// Sample period of the controllers [s].
    pub controller_period_s: f64,
    /// End the run once the vehicle has come to rest (braking tests).
    pub stop_when_stopped: bool,
    /// Slip-threshold ABS on the brake pressure (`abs = {}` for the defaults of
    /// `ringtire_control::AbsConfig`); absent: no ABS, the wheels may lock.
    #[serde(default)]
    pub abs: Option<AbsConfig>,
}

enum Steering {
    Open(Table),
    Sine {
        start: f64,
        amplitude: f64,
        frequency: f64,
        cycles: f64,
    },
    Circle(CircleFollower),
    LaneChange(LaneChangeFollower),
}

/// The maneuver driver: controls from measurements.
pub struct Maneuver {
    steering: Steering,
    brake: Table,
    speed: SpeedInput,
    speed_controller: SpeedController,
    initial_speed: f64,
    stop_when_stopped: bool,
    brake_started: bool,
    abs: Option<SlipThresholdAbs>,
}

/// Rolling radius the ABS starts from when the run starts too slowly to learn it [m].
const DEFAULT_ROLLING_RADIUS: f64 = 0.3;

/// A step from 0 to `value` starting at `start` with a linear ramp of `ramp` [s].
fn step_table(key: &str, start: f64, ramp: f64, value: f64) -> Result<Table, VehicleError> {
    let ramp = ramp.max(1e-6);
    Table::new_linear(
        key,
        vec![start - 1.0, start, start + ramp, start + ramp + 1.0],
        vec![0.0, 0.0, value, value],
    )
}

/// Value of a schedule at `t`.
fn linear(t_table: &Table, t: f64) -> f64 {
    t_table.value(t)
}

impl ManeuverConfig {
    /// Parse `[maneuver]` from TOML text.
    pub fn from_toml_str(text: &str, path: &str) -> Result<Self, VehicleError> {
        toml::from_str(text).map_err(|e| VehicleError::Parse {
            path: path.into(),
            message: e.to_string().trim().replace('\n', " "),
        })
    }

    /// An error naming the first value out of its range (tables are checked where they
    /// are built).
    fn validate(&self) -> Result<(), VehicleError> {
        positive("maneuver.controller_period_s", self.controller_period_s)?;
        match self.steering {
            SteeringInput::None | SteeringInput::Table { .. } => {}
            SteeringInput::Step {
                start_s,
                ramp_s,
                angle_deg,
            } => {
                finite("maneuver.steering.start_s", start_s)?;
                non_negative("maneuver.steering.ramp_s", ramp_s)?;
                finite("maneuver.steering.angle_deg", angle_deg)?;
            }
            SteeringInput::Sine {
                start_s,
                amplitude_deg,
                frequency_hz,
                cycles,
            } => {
                finite("maneuver.steering.start_s", start_s)?;
                finite("maneuver.steering.amplitude_deg", amplitude_deg)?;
                positive("maneuver.steering.frequency_hz", frequency_hz)?;
                positive("maneuver.steering.cycles", cycles)?;
            }
            SteeringInput::Circle {
                radius_m,
                preview_s,
            } => {
                if !(radius_m.is_finite() && radius_m.abs() > 1.0) {
                    return Err(VehicleError::BadParameter {
                        key: "maneuver.steering.radius_m".into(),
                        value: radius_m,
                        expected: "|radius| > 1 m".into(),
                    });
                }
                non_negative("maneuver.steering.preview_s", preview_s)?;
            }
            SteeringInput::LaneChange {
                start_m,
                length_m,
                offset_m,
                preview_s,
            } => {
                finite("maneuver.steering.start_m", start_m)?;
                positive("maneuver.steering.length_m", length_m)?;
                finite("maneuver.steering.offset_m", offset_m)?;
                positive("maneuver.steering.preview_s", preview_s)?;
            }
        }
        match &self.brake {
            BrakeInput::None => {}
            BrakeInput::Step {
                start_s,
                ramp_s,
                pressure_bar,
            } => {
                finite("maneuver.brake.start_s", *start_s)?;
                non_negative("maneuver.brake.ramp_s", *ramp_s)?;
                non_negative("maneuver.brake.pressure_bar", *pressure_bar)?;
            }
            BrakeInput::Table { pressure_bar, .. } => {
                for &p in pressure_bar {
                    non_negative("maneuver.brake.pressure_bar", p)?;
                }
            }
        }
        // The driveline has no reverse gear: the controller can only drive forwards.
        match self.speed {
            SpeedInput::None | SpeedInput::Hold => {}
            SpeedInput::Target { speed_kmh } => {
                non_negative("maneuver.speed.speed_kmh", speed_kmh)?;
            }
            SpeedInput::Ramp {
                accel_mps2,
                max_speed_kmh,
            } => {
                non_negative("maneuver.speed.accel_mps2", accel_mps2)?;
                non_negative("maneuver.speed.max_speed_kmh", max_speed_kmh)?;
            }
        }
        match self.abs.and_then(|a| a.invalid()) {
            Some((key, value, expected)) => Err(VehicleError::BadParameter {
                key: format!("maneuver.abs.{key}"),
                value,
                expected: expected.into(),
            }),
            None => Ok(()),
        }
    }
}

impl Maneuver {
    /// Build the driver for `config` on a vehicle whose linear single-track model is
    /// `model` ([`crate::linear::driver_model`]), starting at `initial`.
    pub fn new(
        config: &ManeuverConfig,
        model: &SingleTrack,
        initial: &Measurements,
    ) -> Result<Self, VehicleError> {
        config.validate()?;
        let period = config.controller_period_s;
        let steering = match &config.steering {
            SteeringInput::None => Steering::Open(step_table("maneuver.steering", 0.0, 1.0, 0.0)?),
            SteeringInput::Step {
                start_s,
                ramp_s,
                angle_deg,
            } => Steering::Open(step_table(
                "maneuver.steering.angle_deg",
                *start_s,
                *ramp_s,
                angle_deg * DEG,
            )?),
            SteeringInput::Table { time_s, angle_deg } => Steering::Open(linear_table(
                "maneuver.steering.angle_deg",
                time_s,
                angle_deg,
                DEG,
            )?),
            SteeringInput::Sine {
                start_s,
                amplitude_deg,
                frequency_hz,
                cycles,
            } => Steering::Sine {
                start: *start_s,
                amplitude: amplitude_deg * DEG,
                frequency: *frequency_hz,
                cycles: *cycles,
            },
            SteeringInput::Circle {
                radius_m,
                preview_s,
            } => {
                let mut f = CircleFollower::through(
                    initial.position,
                    initial.yaw,
                    *radius_m,
                    model.wheelbase(),
                    model.steering_ratio,
                    period,
                );
                f.preview_time = *preview_s;
                Steering::Circle(f)
            }
            SteeringInput::LaneChange {
                start_m,
                length_m,
                offset_m,
                preview_s,
            } => {
                if !model.is_physical() {
                    return Err(VehicleError::BadParameter {
                        key: "maneuver.steering".into(),
                        value: model.front_cornering,
                        expected: "a car whose single-track model (the lane-change driver's) has positive mass, inertia, axle distances and axle cornering stiffnesses".into(),
                    });
                }
                let path = LaneChange {
                    start: *start_m,
                    length: *length_m,
                    offset: *offset_m,
                };
                Steering::LaneChange(LaneChangeFollower::new(path, *preview_s, *model, period))
            }
        };
        let brake = match &config.brake {
            BrakeInput::None => step_table("maneuver.brake", 0.0, 1.0, 0.0)?,
            BrakeInput::Step {
                start_s,
                ramp_s,
                pressure_bar,
            } => step_table(
                "maneuver.brake.pressure_bar",
                *start_s,
                *ramp_s,
                pressure_bar * BAR,
            )?,
            BrakeInput::Table {
                time_s,
                pressure_bar,
            } => linear_table("maneuver.brake.pressure_bar", time_s, pressure_bar, BAR)?,
        };
        Ok(Self {
            steering,
            brake,
            speed: config.speed.clone(),
            speed_controller: SpeedController::new(period),
            initial_speed: initial.speed,
            stop_when_stopped: config.stop_when_stopped,
            brake_started: false,
            abs: config
                .abs
                .map(|a| SlipThresholdAbs::new(a, DEFAULT_ROLLING_RADIUS)),
        })
    }

    /// Controls at the time of `m`.
    pub fn controls(&mut self, m: &Measurements) -> Controls {
        let t = m.time;
        let sw = match &mut self.steering {
            Steering::Open(table) => linear(table, t),
            Steering::Sine {
                start,
                amplitude,
                frequency,
                cycles,
            } => {
                let phase = (t - *start) * *frequency;
                if phase > 0.0 && phase < *cycles {
                    *amplitude * (std::f64::consts::TAU * phase).sin()
                } else {
                    0.0
                }
            }
            Steering::Circle(f) => f.update(m),
            Steering::LaneChange(f) => f.update(m),
        };
        let pressure = linear(&self.brake, t).max(0.0);
        self.brake_started |= pressure > 0.0;
        let (target, rate) = match self.speed {
            SpeedInput::None => (None, 0.0),
            SpeedInput::Hold => (Some(self.initial_speed), 0.0),
            SpeedInput::Target { speed_kmh } => (Some(speed_kmh / 3.6), 0.0),
            SpeedInput::Ramp {
                accel_mps2,
                max_speed_kmh,
            } => {
                let v = (self.initial_speed + accel_mps2 * t).min(max_speed_kmh / 3.6);
                (
                    Some(v),
                    if v < max_speed_kmh / 3.6 {
                        accel_mps2
                    } else {
                        0.0
                    },
                )
            }
        };
        let (throttle, controller_brake) = match target {
            Some(v) if !self.brake_started => {
                let c = self.speed_controller.update(m, v, rate);
                (c.throttle, c.brake_pressure)
            }
            _ => (0.0, 0.0),
        };
        let demand = [pressure.max(controller_brake); 4];
        Controls {
            steering_wheel_angle: sw,
            throttle,
            brake_pressure: match &mut self.abs {
                Some(abs) => abs.update(m, demand),
                None => demand,
            },
        }
    }

    /// True when the run should end (the vehicle has stopped after braking).
    pub fn finished(&self, m: &Measurements) -> bool {
        self.stop_when_stopped
            && self.brake_started
            && m.speed.abs() < 0.01
            && m.wheel_spin.iter().all(|w| w.abs() < 0.05)
    }
}

/// A linear schedule from `time_s` / values (scaled to SI).
fn linear_table(key: &str, t: &[f64], v: &[f64], scale: f64) -> Result<Table, VehicleError> {
    if t.len() == 1 && v.len() == 1 {
        return Table::new_linear(key, vec![t[0], t[0] + 1.0], vec![v[0] * scale; 2]);
    }
    Table::new_linear(key, t.to_vec(), v.iter().map(|x| x * scale).collect())
}
