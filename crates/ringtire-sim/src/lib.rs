//! ringtire-sim: see ARCHITECTURE.md.
#![warn(missing_docs)]
