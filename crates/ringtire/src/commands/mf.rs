//! `ringtire mf`: steady-state Magic Formula over a CSV of conditions.

use std::path::Path;

use crate::CliResult;

pub fn run(_tir: &Path, _input: &Path, _output: &Path) -> CliResult {
    Err("`mf` is not built yet".into())
}
