//! `ringtire paper`: the seed paper's studies.

use std::path::Path;

use crate::CliResult;

pub fn run(_out: &Path) -> CliResult {
    Err("`paper` is not built yet".into())
}
