//! The experiment kinds a scenario can name, built from their tables.

use crate::error::SimError;
use crate::pipeline::{RoadChoice, Setup};
use crate::scenario::{Kind, Scenario};

/// Build the experiment of `scenario`'s kind on `road`.
pub fn build(scenario: &Scenario, _road: RoadChoice) -> Result<Setup, SimError> {
    match scenario.scenario.kind {
        Kind::Rig | Kind::Vehicle => Err(scenario.invalid(
            "scenario.kind",
            format!(
                "kind `{}` is not available in this build",
                scenario.scenario.kind.as_str()
            ),
        )),
    }
}
