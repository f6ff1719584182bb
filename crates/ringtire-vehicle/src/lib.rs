//! The full vehicle of the seed study, in place of CarSim: a nonlinear 3D vehicle with
//! K&C-table suspension, steering with column compliance and Ackermann tables, brakes,
//! FWD driveline with a six-speed automatic, and any [`ringtire_tire::Tire`] on each
//! wheel (seed "Vehicle Modeling"; `docs/vehicle.md`).
#![warn(missing_docs)]

pub mod bench;
pub mod brakes;
pub mod config;
pub mod driveline;
pub mod error;
pub mod linear;
pub mod maneuver;
pub mod modes;
pub mod params;
pub mod steering;
pub mod suspension;
pub mod table;
pub mod vehicle;

pub use config::{VehicleFile, load_vehicle};
pub use error::VehicleError;
pub use maneuver::{Maneuver, ManeuverConfig, VehicleSection};
pub use params::VehicleParams;
pub use vehicle::{ChassisState, Controls, GRAVITY, InitialConditions, Vehicle, WHEELS};
