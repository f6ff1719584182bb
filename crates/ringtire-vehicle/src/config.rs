//! The vehicle file (TOML, units in the keys) and its conversion to SI parameters.
//!
//! Every table uses `deny_unknown_fields` and every key is required, so a typo or a
//! missing value is an error that names the key. Angles are in degrees, lengths of
//! suspension travel in millimetres, speeds in km/h and pressures in MPa only here; the
//! model sees SI (see [`crate::params`]).

use crate::error::VehicleError;
use crate::params::{
    AeroParams, AxleParams, BrakeParams, Compliance, DrivelineParams, Kinematics, MassParams,
    SteeringParams, VehicleParams,
};
use crate::table::Table;
use serde::Deserialize;
use std::path::Path;

const DEG: f64 = std::f64::consts::PI / 180.0;
const MM: f64 = 1e-3;
const KMH: f64 = 1.0 / 3.6;
const RPM: f64 = std::f64::consts::PI / 30.0;

/// The whole vehicle file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleFile {
    /// Free-text name of the data set.
    pub name: String,
    /// Sprung mass, inertia and CG.
    pub sprung_mass: SprungMassFile,
    /// Front axle (both corners, mirrored).
    pub front: AxleFile,
    /// Rear axle (both corners, mirrored).
    pub rear: AxleFile,
    /// Steering system.
    pub steering: SteeringFile,
    /// Brakes.
    pub brakes: BrakesFile,
    /// Engine, gearbox, differential.
    pub driveline: DrivelineFile,
    /// Aerodynamic drag (off by default, as in the seed).
    pub aero: AeroFile,
}

/// `[sprung_mass]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct SprungMassFile {
    pub mass_kg: f64,
    pub ixx_kgm2: f64,
    pub iyy_kgm2: f64,
    pub izz_kgm2: f64,
    pub ixz_kgm2: f64,
    pub cg_to_front_axle_m: f64,
    pub cg_height_m: f64,
    pub wheelbase_m: f64,
}

/// `[front]` / `[rear]`: one axle, left corner given, right corner mirrored.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct AxleFile {
    pub track_m: f64,
    pub unsprung_mass_without_tire_kg: f64,
    pub wheel_spin_inertia_without_tire_kgm2: f64,
    pub wheel_centre_height_m: f64,
    pub tire_pressure_bar: f64,
    pub spring_motion_ratio: f64,
    pub spring_compression_mm: Vec<f64>,
    pub spring_force_n: Vec<f64>,
    pub damper_motion_ratio: f64,
    pub damper_velocity_mps: Vec<f64>,
    pub damper_force_n: Vec<f64>,
    pub bump_stop_clearance_mm: f64,
    pub bump_stop_compression_mm: Vec<f64>,
    pub bump_stop_force_n: Vec<f64>,
    pub rebound_stop_clearance_mm: f64,
    pub rebound_stop_stiffness_n_per_mm: f64,
    pub anti_roll_bar_nm_per_deg: f64,
    pub static_camber_deg: f64,
    pub static_toe_in_deg: f64,
    pub kinematics: KinematicsFile,
    pub compliance: ComplianceFile,
}

/// `[front.kinematics]`: K&C tables against wheel travel (+ = jounce), left wheel.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct KinematicsFile {
    pub travel_mm: Vec<f64>,
    pub camber_deg: Vec<f64>,
    pub toe_in_deg: Vec<f64>,
    pub contact_lateral_outward_mm: Vec<f64>,
    pub contact_longitudinal_mm: Vec<f64>,
}

/// `[front.compliance]`: linear compliances per wheel.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct ComplianceFile {
    pub steer_deg_per_kn_lateral: f64,
    pub camber_deg_per_kn_lateral: f64,
    pub toe_in_deg_per_kn_braking: f64,
    pub lag_s: f64,
}

/// `[steering]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct SteeringFile {
    pub rack_gain_mm_per_sw_deg: f64,
    pub column_stiffness_nm_per_deg: f64,
    pub mechanical_trail_m: f64,
    pub rack_travel_mm: f64,
    pub rack_mm: Vec<f64>,
    pub inner_wheel_deg: Vec<f64>,
    pub outer_wheel_deg: Vec<f64>,
}

/// `[brakes]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct BrakesFile {
    pub front_torque_nm_per_mpa: f64,
    pub rear_torque_nm_per_mpa: f64,
    pub hydraulic_lag_s: f64,
    pub max_pressure_mpa: f64,
}

/// `[driveline]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct DrivelineFile {
    pub engine_speed_rpm: Vec<f64>,
    pub full_throttle_torque_nm: Vec<f64>,
    pub closed_throttle_torque_nm: Vec<f64>,
    pub idle_speed_rpm: f64,
    pub max_speed_rpm: f64,
    pub gear_ratios: Vec<f64>,
    pub final_drive_ratio: f64,
    pub efficiency: f64,
    pub shift_pedal: Vec<f64>,
    pub upshift_speed_kmh: Vec<Vec<f64>>,
    pub downshift_offset_kmh: Vec<f64>,
    pub min_time_between_shifts_s: f64,
}

/// `[aero]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct AeroFile {
    pub enabled: bool,
    pub drag_area_m2: f64,
    pub air_density_kg_per_m3: f64,
}

/// `value` if finite and > 0, else an error naming `key`.
pub(crate) fn positive(key: &str, value: f64) -> Result<f64, VehicleError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(VehicleError::BadParameter {
            key: key.into(),
            value,
            expected: "a finite value > 0".into(),
        })
    }
}

/// `value` if finite and ≥ 0, else an error naming `key`.
pub(crate) fn non_negative(key: &str, value: f64) -> Result<f64, VehicleError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(VehicleError::BadParameter {
            key: key.into(),
            value,
            expected: "a finite value >= 0".into(),
        })
    }
}

/// `value` if finite, else an error naming `key`.
pub(crate) fn finite(key: &str, value: f64) -> Result<f64, VehicleError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(VehicleError::BadParameter {
            key: key.into(),
            value,
            expected: "a finite value".into(),
        })
    }
}

impl VehicleFile {
    /// Parse a vehicle file from TOML text; `path` names it in errors.
    pub fn from_toml_str(text: &str, path: &str) -> Result<Self, VehicleError> {
        toml::from_str(text).map_err(|e| VehicleError::Parse {
            path: path.to_string(),
            message: e.to_string().trim().replace('\n', " "),
        })
    }

    /// Read and parse a vehicle file.
    pub fn read(path: &Path) -> Result<Self, VehicleError> {
        let text = std::fs::read_to_string(path).map_err(|source| VehicleError::Io {
            path: path.display().to_string(),
            source,
        })?;
        Self::from_toml_str(&text, &path.display().to_string())
    }

    /// Convert to SI parameters, checking ranges.
    pub fn to_params(&self) -> Result<VehicleParams, VehicleError> {
        let m = &self.sprung_mass;
        let wheelbase = positive("sprung_mass.wheelbase_m", m.wheelbase_m)?;
        let a = positive("sprung_mass.cg_to_front_axle_m", m.cg_to_front_axle_m)?;
        if a >= wheelbase {
            return Err(VehicleError::BadParameter {
                key: "sprung_mass.cg_to_front_axle_m".into(),
                value: a,
                expected: format!("less than the wheelbase {wheelbase} m"),
            });
        }
        let mass = MassParams {
            mass: positive("sprung_mass.mass_kg", m.mass_kg)?,
            ixx: positive("sprung_mass.ixx_kgm2", m.ixx_kgm2)?,
            iyy: positive("sprung_mass.iyy_kgm2", m.iyy_kgm2)?,
            izz: positive("sprung_mass.izz_kgm2", m.izz_kgm2)?,
            ixz: finite("sprung_mass.ixz_kgm2", m.ixz_kgm2)?,
            cg_to_front_axle: a,
            cg_height: positive("sprung_mass.cg_height_m", m.cg_height_m)?,
            wheelbase,
        };
        let s = &self.steering;
        let steering = SteeringParams {
            rack_gain: positive(
                "steering.rack_gain_mm_per_sw_deg",
                s.rack_gain_mm_per_sw_deg,
            )? * MM
                / DEG,
            column_stiffness: positive(
                "steering.column_stiffness_nm_per_deg",
                s.column_stiffness_nm_per_deg,
            )? / DEG,
            mechanical_trail: finite("steering.mechanical_trail_m", s.mechanical_trail_m)?,
            rack_travel: positive("steering.rack_travel_mm", s.rack_travel_mm)? * MM,
            inner: Table::scaled(
                "steering.inner_wheel_deg",
                &s.rack_mm,
                MM,
                &s.inner_wheel_deg,
                DEG,
            )?,
            outer: Table::scaled(
                "steering.outer_wheel_deg",
                &s.rack_mm,
                MM,
                &s.outer_wheel_deg,
                DEG,
            )?,
        };
        let b = &self.brakes;
        let mpa = 1e6;
        let brakes = BrakeParams {
            front_gain: non_negative("brakes.front_torque_nm_per_mpa", b.front_torque_nm_per_mpa)?
                / mpa,
            rear_gain: non_negative("brakes.rear_torque_nm_per_mpa", b.rear_torque_nm_per_mpa)?
                / mpa,
            lag: positive("brakes.hydraulic_lag_s", b.hydraulic_lag_s)?,
            max_pressure: positive("brakes.max_pressure_mpa", b.max_pressure_mpa)? * mpa,
        };
        let d = &self.driveline;
        let gears: Vec<f64> = d
            .gear_ratios
            .iter()
            .map(|&g| positive("driveline.gear_ratios", g))
            .collect::<Result<_, _>>()?;
        if gears.is_empty() {
            return Err(VehicleError::BadTable {
                key: "driveline.gear_ratios".into(),
                reason: "needs at least one gear".into(),
            });
        }
        if d.upshift_speed_kmh.len() != d.shift_pedal.len()
            || d.downshift_offset_kmh.len() != d.shift_pedal.len()
        {
            return Err(VehicleError::BadTable {
                key: "driveline.upshift_speed_kmh".into(),
                reason: "needs one row per entry of shift_pedal (and so does downshift_offset_kmh)"
                    .into(),
            });
        }
        let mut upshift = Vec::new();
        for shift in 0..gears.len() - 1 {
            let mut speeds = Vec::new();
            for row in &d.upshift_speed_kmh {
                if row.len() != gears.len() - 1 {
                    return Err(VehicleError::BadTable {
                        key: "driveline.upshift_speed_kmh".into(),
                        reason: format!(
                            "each row needs {} shift speeds (one per upshift)",
                            gears.len() - 1
                        ),
                    });
                }
                speeds.push(row[shift]);
            }
            upshift.push(Table::scaled(
                "driveline.upshift_speed_kmh",
                &d.shift_pedal,
                1.0,
                &speeds,
                KMH,
            )?);
        }
        let driveline = DrivelineParams {
            full_throttle: Table::scaled(
                "driveline.full_throttle_torque_nm",
                &d.engine_speed_rpm,
                RPM,
                &d.full_throttle_torque_nm,
                1.0,
            )?,
            closed_throttle: Table::scaled(
                "driveline.closed_throttle_torque_nm",
                &d.engine_speed_rpm,
                RPM,
                &d.closed_throttle_torque_nm,
                1.0,
            )?,
            idle_speed: positive("driveline.idle_speed_rpm", d.idle_speed_rpm)? * RPM,
            max_speed: positive("driveline.max_speed_rpm", d.max_speed_rpm)? * RPM,
            gear_ratios: gears,
            final_drive: positive("driveline.final_drive_ratio", d.final_drive_ratio)?,
            efficiency: positive("driveline.efficiency", d.efficiency)?.min(1.0),
            upshift,
            downshift_offset: Table::scaled(
                "driveline.downshift_offset_kmh",
                &d.shift_pedal,
                1.0,
                &d.downshift_offset_kmh,
                KMH,
            )?,
            min_time_between_shifts: non_negative(
                "driveline.min_time_between_shifts_s",
                d.min_time_between_shifts_s,
            )?,
        };
        let aero = AeroParams {
            enabled: self.aero.enabled,
            drag_area: non_negative("aero.drag_area_m2", self.aero.drag_area_m2)?,
            air_density: non_negative(
                "aero.air_density_kg_per_m3",
                self.aero.air_density_kg_per_m3,
            )?,
        };
        Ok(VehicleParams {
            name: self.name.clone(),
            mass,
            front: self.front.to_params("front")?,
            rear: self.rear.to_params("rear")?,
            steering,
            brakes,
            driveline,
            aero,
        })
    }
}

impl AxleFile {
    fn to_params(&self, axle: &str) -> Result<AxleParams, VehicleError> {
        let key = |k: &str| format!("{axle}.{k}");
        let k = &self.kinematics;
        let kin_key = |k: &str| format!("{axle}.kinematics.{k}");
        let kinematics = Kinematics::new(
            &kin_key("travel_mm"),
            Table::scaled(&kin_key("camber_deg"), &k.travel_mm, MM, &k.camber_deg, DEG)?,
            Table::scaled(&kin_key("toe_in_deg"), &k.travel_mm, MM, &k.toe_in_deg, DEG)?,
            Table::scaled(
                &kin_key("contact_lateral_outward_mm"),
                &k.travel_mm,
                MM,
                &k.contact_lateral_outward_mm,
                MM,
            )?,
            Table::scaled(
                &kin_key("contact_longitudinal_mm"),
                &k.travel_mm,
                MM,
                &k.contact_longitudinal_mm,
                MM,
            )?,
        )?;
        let c = &self.compliance;
        let per_kn = DEG / 1000.0;
        let compliance = Compliance {
            steer_per_lateral: finite(
                &key("compliance.steer_deg_per_kn_lateral"),
                c.steer_deg_per_kn_lateral,
            )? * per_kn,
            camber_per_lateral: finite(
                &key("compliance.camber_deg_per_kn_lateral"),
                c.camber_deg_per_kn_lateral,
            )? * per_kn,
            toe_in_per_braking: finite(
                &key("compliance.toe_in_deg_per_kn_braking"),
                c.toe_in_deg_per_kn_braking,
            )? * per_kn,
            lag: positive(&key("compliance.lag_s"), c.lag_s)?,
        };
        Ok(AxleParams {
            track: positive(&key("track_m"), self.track_m)?,
            unsprung_mass: positive(
                &key("unsprung_mass_without_tire_kg"),
                self.unsprung_mass_without_tire_kg,
            )?,
            spin_inertia: positive(
                &key("wheel_spin_inertia_without_tire_kgm2"),
                self.wheel_spin_inertia_without_tire_kgm2,
            )?,
            wheel_centre_height: positive(
                &key("wheel_centre_height_m"),
                self.wheel_centre_height_m,
            )?,
            tire_pressure: ringtire_core::units::pascal_from_bar(positive(
                &key("tire_pressure_bar"),
                self.tire_pressure_bar,
            )?),
            spring_ratio: positive(&key("spring_motion_ratio"), self.spring_motion_ratio)?,
            spring: Table::scaled(
                &key("spring_force_n"),
                &self.spring_compression_mm,
                MM,
                &self.spring_force_n,
                1.0,
            )?,
            damper_ratio: positive(&key("damper_motion_ratio"), self.damper_motion_ratio)?,
            damper: Table::new(
                &key("damper_force_n"),
                self.damper_velocity_mps.clone(),
                self.damper_force_n.clone(),
            )?,
            bump_clearance: non_negative(
                &key("bump_stop_clearance_mm"),
                self.bump_stop_clearance_mm,
            )? * MM,
            bump_stop: Table::scaled(
                &key("bump_stop_force_n"),
                &self.bump_stop_compression_mm,
                MM,
                &self.bump_stop_force_n,
                1.0,
            )?,
            rebound_clearance: non_negative(
                &key("rebound_stop_clearance_mm"),
                self.rebound_stop_clearance_mm,
            )? * MM,
            rebound_stiffness: non_negative(
                &key("rebound_stop_stiffness_n_per_mm"),
                self.rebound_stop_stiffness_n_per_mm,
            )? / MM,
            anti_roll_bar: non_negative(
                &key("anti_roll_bar_nm_per_deg"),
                self.anti_roll_bar_nm_per_deg,
            )? / DEG,
            static_camber: finite(&key("static_camber_deg"), self.static_camber_deg)? * DEG,
            static_toe_in: finite(&key("static_toe_in_deg"), self.static_toe_in_deg)? * DEG,
            kinematics,
            compliance,
        })
    }
}

/// Read a vehicle file and convert it to parameters in one go.
pub fn load_vehicle(path: &Path) -> Result<VehicleParams, VehicleError> {
    VehicleFile::read(path)?.to_params()
}
