//! Front-wheel drive: engine torque map, six-speed automatic with a shift schedule, open
//! differential (`vehicle.md` §1.8).
//!
//! DEVIATION: the torque converter is simplified. The engine is quasi-static: its speed
//! is the front-wheel speed through the gear and final drive (held at idle below that),
//! and its inertia is not added to the wheels. The converter is treated as open (no
//! torque) while the brake is applied or when the closed-throttle engine would turn
//! below idle, so ABS stops run with the engine decoupled (`vehicle.md` §2.4 item 10).
//! Shifts are instantaneous, at most one per `min_time_between_shifts`, and never
//! upward while braking.

use crate::params::DrivelineParams;

/// Discrete driveline state (outside the ODE).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gearbox {
    /// Engaged gear, 0 = first.
    pub gear: usize,
    /// Time of the last shift [s].
    pub last_shift: f64,
}

/// Engine speed [rad/s] and the drive torque at each front wheel [N m] (open
/// differential: equal torques) for `throttle` in [0, 1] and the mean front-wheel spin
/// `omega_front` [rad/s].
pub fn drive_torque(
    p: &DrivelineParams,
    gear: usize,
    throttle: f64,
    braking: bool,
    omega_front: f64,
) -> (f64, f64) {
    let ratio = p.gear_ratios[gear] * p.final_drive;
    let coupled = ratio * omega_front.max(0.0);
    let engine_speed = coupled.max(p.idle_speed);
    if braking || (throttle <= 0.0 && coupled < p.idle_speed) {
        return (engine_speed, 0.0);
    }
    let full = if engine_speed >= p.max_speed {
        p.closed_throttle.value(engine_speed)
    } else {
        p.full_throttle.value(engine_speed)
    };
    let closed = p.closed_throttle.value(engine_speed);
    let torque = closed + throttle.clamp(0.0, 1.0) * (full - closed);
    let efficiency = if torque >= 0.0 {
        p.efficiency
    } else {
        1.0 / p.efficiency
    };
    (engine_speed, 0.5 * torque * ratio * efficiency)
}

impl Gearbox {
    /// The gear to start in at `speed` [m/s] with a light pedal.
    pub fn for_speed(p: &DrivelineParams, speed: f64, pedal: f64) -> Self {
        let gear = p
            .upshift
            .iter()
            .take_while(|t| speed > t.value(pedal))
            .count();
        Self {
            gear,
            last_shift: f64::NEG_INFINITY,
        }
    }

    /// Apply the shift schedule at time `t` for vehicle speed `speed` [m/s].
    pub fn update(&mut self, p: &DrivelineParams, t: f64, speed: f64, pedal: f64, braking: bool) {
        if t - self.last_shift < p.min_time_between_shifts {
            return;
        }
        let pedal = pedal.clamp(0.0, 1.0);
        if !braking && self.gear < p.upshift.len() && speed > p.upshift[self.gear].value(pedal) {
            self.gear += 1;
            self.last_shift = t;
        } else if self.gear > 0
            && speed < p.upshift[self.gear - 1].value(pedal) - p.downshift_offset.value(pedal)
        {
            self.gear -= 1;
            self.last_shift = t;
        }
    }
}
