//! `ringtire bench`: the canonical speed figures on one core (`design.md` §1, §6).
//!
//! Each figure is measured by a function of the library that owns the model; a figure
//! whose model does not exist yet is left out.

use crate::{CliResult, say};

/// One measured figure: its key in the JSON contract and its value.
type Figure = (&'static str, f64);

/// Every canonical figure, in the contract's order.
fn measure() -> Vec<Figure> {
    vec![
        ("mf_evals_per_s", ringtire_mf::bench::mf_evals_per_s()),
        ("crg_height_ns", ringtire_road::bench::crg_height_ns()),
        ("rig_flat_rtf", ringtire_tire::rig::rig_flat_rtf()),
        (
            "rig_oblique_cleat_rtf",
            ringtire_tire::envelope::bench::rig_oblique_cleat_rtf(),
        ),
        ("vehicle_mf_rtf", ringtire_vehicle::bench::vehicle_mf_rtf()),
        (
            "vehicle_ring_rtf",
            ringtire_vehicle::bench::vehicle_ring_rtf(),
        ),
    ]
}

pub fn run(json: bool) -> CliResult {
    let figures = measure();
    if json {
        let map: serde_json::Map<String, serde_json::Value> = figures
            .iter()
            .map(|(k, v)| (k.to_string(), serde_json::json!(v)))
            .collect();
        say(serde_json::Value::Object(map))?;
    } else {
        for (k, v) in &figures {
            say(format_args!("{k:<24} {v:>14.1}"))?;
        }
    }
    Ok(())
}
