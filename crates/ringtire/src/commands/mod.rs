//! One module per subcommand.

pub mod bench;
pub mod mf;
pub mod modes;
pub mod paper;
pub mod road;
pub mod run;
