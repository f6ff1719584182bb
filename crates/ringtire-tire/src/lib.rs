//! Tire models behind one [`Tire`] trait: the rigid-ring tire of the seed paper (belt,
//! contact mass, transient slip on the Magic Formula), the simpler MF models, the 3D
//! tandem elliptical cam enveloping model, the fixed-axle test rig and modal analysis.
#![warn(missing_docs)]

pub mod envelope;
mod error;
mod geometry;
pub mod models;
pub mod modes;
mod rest;
pub mod rig;
pub mod ring;
pub mod tire;

pub use error::TireError;
pub use models::{MfRelaxed, MfSteady};
pub use rest::rest_height;
pub use rig::{Rig, RigConfig};
pub use ring::{RigidRing, RingOverrides, RingParams};
pub use tire::{ContactOutput, EffectivePlane, MassProperties, Tire, TireInput, TireOutput};
