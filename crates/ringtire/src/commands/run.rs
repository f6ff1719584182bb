//! `ringtire run`: one scenario (`design.md` §1; the file format is `docs/scenarios.md`).

use std::path::Path;

use crate::{CliResult, say};

pub fn run(scenario: &Path, out: &Path) -> CliResult {
    let summary = ringtire_sim::run_scenario(scenario, out)?;
    say(format_args!(
        "{}: {:.3} s simulated in {:.3} s ({:.1}× real time), {} warning(s); results in {}",
        summary.scenario,
        summary.simulated_s,
        summary.wall_s,
        summary.real_time_factor,
        summary.warnings.len(),
        out.display()
    ))
}
