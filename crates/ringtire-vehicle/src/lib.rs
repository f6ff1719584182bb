//! ringtire-vehicle: see ARCHITECTURE.md.
#![warn(missing_docs)]
