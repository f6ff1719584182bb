//! Shared foundations of ringtire: frames and vector aliases, state packing for the
//! integrators, fixed-step and adaptive integrators, and channel metadata.
//!
//! Conventions (see `ARCHITECTURE.md`): SI units and `f64` everywhere; vehicle axes
//! ISO 8855 (x forward, y left, z up); tire forces in ISO-W at the contact point, hub
//! wrench in ISO-C at the wheel centre; wheel order FL, FR, RL, RR.
#![warn(missing_docs)]

pub mod atomic_file;
pub mod channel;
pub mod events;
pub mod ode;
pub mod timing;
pub mod units;

pub use channel::Channel;
pub use events::EventLog;
pub use ode::{AdaptiveError, DormandPrince45, OdeState, Rk4, System};
pub use timing::fastest_rate;

/// 3-vector of `f64` (positions, velocities, forces).
pub type Vec3 = nalgebra::Vector3<f64>;
/// Rotation matrix (orientation of one frame in another).
pub type Rot3 = nalgebra::Rotation3<f64>;
