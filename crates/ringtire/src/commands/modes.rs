//! `ringtire modes`: eigenmodes of the loaded, rolling rigid-ring tire.

use std::path::Path;

use crate::CliResult;

pub fn run(_tir: &Path, _fz_n: f64, _speed_kmh: f64, _ring: Option<&Path>, _json: bool) -> CliResult {
    Err("`modes` is not built yet".into())
}
