//! ringtire-control: see ARCHITECTURE.md.
#![warn(missing_docs)]
