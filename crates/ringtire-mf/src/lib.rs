//! ringtire-mf: the MF-Tyre property file (.tir) reader and the steady-state Magic
//! Formula 5.2 / 6.1 / 6.2 in ISO-W with MF-Tyre / MFeval conventions, plus the
//! constructive relations (radii, load–deflection, contact patch, carcass stiffness,
//! relaxation lengths). Usable on its own, like MFeval.
//!
//! ```no_run
//! use ringtire_mf::{MagicFormula, MfInput};
//! let tyre = MagicFormula::from_file("data/tir/TNO_car205_60R15.tir".as_ref())?;
//! let out = tyre.evaluate(&MfInput::new(4000.0, 16.7).with_slip(0.05, 0.02));
//! println!("Fx {} N, Fy {} N, Mz {} N m", out.forces.fx, out.forces.fy, out.forces.mz);
//! # Ok::<(), ringtire_mf::TirError>(())
//! ```
//!
//! Public API:
//! - [`MagicFormula::from_file`], [`MagicFormula::from_tir_str`], [`MagicFormula::warnings`],
//!   [`MagicFormula::params`] (every value in SI by section: `params().c.structural.belt_mass`…).
//! - [`MagicFormula::forces`] (hot path) and [`MagicFormula::evaluate`] (with diagnostics),
//!   [`MfOptions`] (MFeval useMode digits).
//! - Constructive relations: [`MagicFormula::free_radius`], [`MagicFormula::effective_rolling_radius`],
//!   [`MagicFormula::vertical_load`], [`MagicFormula::deflection`], [`MagicFormula::loaded_radius`],
//!   [`MagicFormula::contact_patch`], [`MagicFormula::carcass_stiffness`],
//!   [`MagicFormula::slip_stiffness`], [`MagicFormula::relaxation_lengths`].
//!
//! Sources: Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. 2012 [P2012]; Besselink,
//! Schmeitz, Pacejka, VSD 48:S1 (2010) [B2010]; MFeval (M. Furlan, BSD-3) for the choices
//! where TNO MF-Tyre departs from the book (see `docs/magic-formula.md`).
#![warn(missing_docs)]

mod aligning;
pub mod bench;
mod carcass;
mod common;
mod conditions;
mod error;
mod lanes;
mod lateral;
mod longitudinal;
mod model;
mod overturning;
pub mod params;
mod patch;
mod radii;
mod rolling;
mod scaled;
pub mod tir;
mod turn_slip;
pub mod units;
mod vertical;

pub use carcass::CarcassStiffness;
pub use conditions::{LimitFlags, MfInput};
pub use error::{TirError, TirWarning};
pub use model::{MagicFormula, MfForces, MfOptions, MfOutput, Trail};
pub use params::{MfParams, MfVersion};
pub use vertical::VerticalState;
