//! `ringtire road`: road heights at a CSV of world points.

use std::path::Path;

use crate::CliResult;

pub fn run(_crg: Option<&Path>, _road: Option<&Path>, _input: &Path, _output: &Path) -> CliResult {
    Err("`road` is not built yet".into())
}
