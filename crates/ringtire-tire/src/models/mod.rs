//! The single-contact-point Magic Formula tyres behind the same [`crate::Tire`] trait as
//! the rigid ring, so that a maneuver can be rerun with each: [`MfSteady`] (steady-state
//! slip, no state) and [`MfRelaxed`] (first-order relaxation of κ' and α').

mod mf_relaxed;
mod mf_steady;
mod point_contact;

pub use mf_relaxed::{MfRelaxed, RelaxedState};
pub use mf_steady::MfSteady;
