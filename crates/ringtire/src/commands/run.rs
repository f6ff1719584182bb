//! `ringtire run`: one scenario.

use std::path::Path;

use crate::CliResult;

pub fn run(_scenario: &Path, _out: &Path) -> CliResult {
    Err("`run` is not built yet".into())
}
