//! ringtire-mf: see ARCHITECTURE.md.
#![warn(missing_docs)]
