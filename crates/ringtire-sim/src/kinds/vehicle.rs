//! The full vehicle (`[vehicle]`, `[maneuver]`, `ringtire_vehicle::Vehicle`) as an
//! [`Experiment`]: at each step the maneuver driver turns the measurements into controls
//! (its controllers sample and hold at their own period) and each wheel's road contact
//! gives the effective plane under it.

use ringtire_core::Channel;
use ringtire_road::AnyRoad;
use ringtire_tire::envelope::RoadContact;
use ringtire_tire::{EffectivePlane, MfSteady, Tire};
use ringtire_vehicle::linear::driver_model;
use ringtire_vehicle::{
    InitialConditions, Maneuver, ManeuverConfig, Vehicle, VehicleSection, WHEELS, load_vehicle,
};
use serde_json::json;

use crate::analysis::metrics::{braking_stop, max_abs};
use crate::error::{ModelError, SimError};
use crate::experiment::Experiment;
use crate::output::summary::Metrics;
use crate::pipeline::{KindMetrics, Setup};
use crate::recording::Recording;
use crate::scenario::Scenario;

/// Brake line pressure above which the brake counts as applied [Pa] (0.1 bar).
const BRAKE_ON_PA: f64 = 1e4;

/// Channels drawn by default.
const TIME_CHANNELS: [&str; 12] = [
    "vx",
    "ax",
    "ay",
    "yaw_rate",
    "roll",
    "steering_wheel_angle",
    "fz_fl",
    "fz_fr",
    "fz_rl",
    "fz_rr",
    "slip_ratio_fl",
    "slip_angle_fl",
];

/// The vehicle, its driver, road and wheel contacts.
struct VehicleExperiment<T: Tire> {
    vehicle: Vehicle<T>,
    maneuver: Maneuver,
    road: AnyRoad,
    contacts: [RoadContact; 4],
    stepped: bool,
    /// Warnings from the construction (tire file, road), in front of the vehicle's own.
    warnings: Vec<String>,
}

impl<T: Tire> Experiment for VehicleExperiment<T> {
    fn channels(&self) -> Vec<Channel> {
        self.vehicle.channels()
    }

    fn time(&self) -> f64 {
        self.vehicle.time()
    }

    fn step(&mut self, h: f64) -> Result<(), ModelError> {
        let controls = self.maneuver.controls(&self.vehicle.measurements());
        // The road planes at RK4's stage positions of each wheel (docs/vehicle.md).
        self.vehicle
            .step_on(h, &controls, &self.road, &mut self.contacts)?;
        self.stepped = true;
        Ok(())
    }

    fn sample(&mut self, out: &mut [f64]) {
        self.vehicle.sample(out);
    }

    fn sample_time(&self) -> Option<f64> {
        self.stepped.then(|| self.vehicle.sample_time())
    }

    fn finished(&self) -> bool {
        self.maneuver.finished(&self.vehicle.measurements())
    }

    fn non_finite_state(&self) -> Option<String> {
        let s = self.vehicle.state();
        let groups: [(&str, &[f64]); 7] = [
            ("chassis.position", s.p_E.as_slice()),
            ("chassis.velocity", s.v_B.as_slice()),
            ("chassis.angular_velocity", s.w_B.as_slice()),
            ("chassis.orientation", s.q_EB.coords.as_slice()),
            ("wheel.travel", &s.travel),
            ("wheel.travel_rate", &s.travel_rate),
            ("wheel.spin", &s.spin),
        ];
        groups.iter().find_map(|(name, values)| {
            values.iter().position(|v| !v.is_finite()).map(|i| {
                if values.len() == 4 {
                    format!("{name}.{}", WHEELS[i])
                } else {
                    format!("{name}[{i}]")
                }
            })
        })
    }

    fn warnings(&self) -> Vec<String> {
        self.warnings
            .iter()
            .cloned()
            .chain(self.vehicle.warnings())
            .collect()
    }
}

/// Build the vehicle experiment of `scenario` with `tire` on every wheel, on `road`.
pub fn build<T: Tire + Clone + 'static>(
    scenario: &Scenario,
    tire: T,
    steady: MfSteady,
    road: AnyRoad,
    contact: RoadContact,
    warnings: Vec<String>,
) -> Result<Setup, SimError> {
    let section: VehicleSection = scenario.required_table("vehicle")?;
    let maneuver_config: ManeuverConfig = scenario.required_table("maneuver")?;
    let params = load_vehicle(&scenario.resolve(&section.file))
        .map_err(|e| scenario.invalid("vehicle.file", e.to_string()))?;
    let init = InitialConditions {
        speed: section.speed_kmh / 3.6,
        ..InitialConditions::default()
    };
    let invalid = |e: ringtire_vehicle::VehicleError| scenario.invalid("vehicle", e.to_string());
    // Find the wheel positions on level planes, then start on the road under them.
    let level = [EffectivePlane::level(0.0); 4];
    let probe = Vehicle::new(params.clone(), tire.clone(), init, &level).map_err(invalid)?;
    // The driver's single-track model: the same car on the steady-state MF of the .tir.
    let model = driver_model(
        &Vehicle::new(params.clone(), steady, init, &level).map_err(invalid)?,
        &level,
    );
    let maneuver = Maneuver::new(&maneuver_config, &model, &probe.measurements())
        .map_err(|e| scenario.invalid("maneuver", e.to_string()))?;
    let mut contacts = std::array::from_fn(|_| contact.clone());
    let mut planes = level;
    probe.update_planes(&road, &mut contacts, &mut planes);
    let exp = VehicleExperiment {
        vehicle: Vehicle::new(params, tire, init, &planes).map_err(invalid)?,
        maneuver,
        road,
        contacts,
        stepped: false,
        warnings,
    };
    Ok(Setup {
        experiment: Box::new(exp),
        time_channels: TIME_CHANNELS.iter().map(|s| s.to_string()).collect(),
        loops: vec![
            ["slip_ratio_fl".into(), "fx_fl".into()],
            ["slip_angle_fl".into(), "fy_fl".into()],
        ],
        metrics: vehicle_metrics(),
    })
}

/// Handling and braking metrics: extremes of lateral acceleration, roll, yaw rate, pitch,
/// the smallest wheel load, and the stop from brake onset.
fn vehicle_metrics() -> KindMetrics {
    Box::new(|rec: &Recording, first: usize| {
        let mut m = Metrics::new();
        let from = |name: &str| rec.get(name).map(|(x, _)| &x[first..]);
        let deg = 180.0 / std::f64::consts::PI;
        if let Some(ay) = from("ay") {
            m.insert("max_abs_lateral_accel_mps2".into(), json!(max_abs(ay)));
        }
        if let Some(ax) = from("ax") {
            m.insert("max_abs_longitudinal_accel_mps2".into(), json!(max_abs(ax)));
        }
        for (name, key) in [
            ("roll", "max_abs_roll_deg"),
            ("pitch", "max_abs_pitch_deg"),
            ("yaw_rate", "max_abs_yaw_rate_degps"),
        ] {
            if let Some(x) = from(name) {
                m.insert(key.into(), json!(max_abs(x) * deg));
            }
        }
        let loads: Vec<&[f64]> = WHEELS
            .iter()
            .filter_map(|w| from(&format!("fz_{w}")))
            .collect();
        if !loads.is_empty() {
            let min = loads
                .iter()
                .flat_map(|x| x.iter())
                .fold(f64::INFINITY, |a, b| a.min(*b));
            m.insert("min_wheel_load_n".into(), json!(min));
        }
        let pressures: Vec<&[f64]> = WHEELS
            .iter()
            .filter_map(|w| from(&format!("brake_pressure_{w}")))
            .collect();
        if let (Some(vx), Some(vy), 4) = (from("vx"), from("vy"), pressures.len()) {
            let speed: Vec<f64> = vx.iter().zip(vy).map(|(a, b)| a.hypot(*b)).collect();
            let brake: Vec<f64> = (0..speed.len())
                .map(|k| pressures.iter().fold(0.0f64, |p, x| p.max(x[k])))
                .collect();
            m.insert(
                "final_speed_kmh".into(),
                json!(speed.last().copied().unwrap_or(0.0) * 3.6),
            );
            if let Some(stop) = braking_stop(&rec.time[first..], &speed, &brake, BRAKE_ON_PA) {
                m.insert("braking_distance_m".into(), json!(stop.distance_m));
                m.insert("braking_time_s".into(), json!(stop.stop_s - stop.onset_s));
                m.insert(
                    "brake_onset_speed_kmh".into(),
                    json!(stop.onset_speed_mps * 3.6),
                );
                if stop.stop_s > stop.onset_s {
                    m.insert(
                        "mean_deceleration_mps2".into(),
                        json!(stop.onset_speed_mps / (stop.stop_s - stop.onset_s)),
                    );
                }
            }
        }
        m
    })
}
