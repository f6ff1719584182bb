//! `ringtire modes`: eigenmodes of the loaded, rolling rigid-ring tire.

use std::path::Path;

use ringtire_tire::modes::rolling_modes;
use ringtire_tire::{RigidRing, TireError};

use crate::{CliResult, say};

pub fn run(tir: &Path, fz_n: f64, speed_kmh: f64, ring: Option<&Path>, json: bool) -> CliResult {
    // a derived parameter out of range names the files it came from
    let tire = RigidRing::from_files(tir, ring).map_err(|e| match e {
        TireError::RingParam(p) => {
            let overrides = ring.map_or(String::new(), |r| format!(" with {}", r.display()));
            format!("{}{overrides}: {p}", tir.display()).into()
        }
        e => Box::<dyn std::error::Error>::from(e),
    })?;
    for w in tire.warnings() {
        eprintln!("ringtire: warning: {}: {w}", tir.display());
    }
    let modes = rolling_modes(tire, fz_n, speed_kmh)?;
    if json {
        say(serde_json::to_string_pretty(&modes)?)?;
    } else {
        say(format_args!(
            "{:<22} {:>14} {:>14}",
            "mode", "frequency_hz", "damping_ratio"
        ))?;
        for m in &modes {
            say(format_args!(
                "{:<22} {:>14.2} {:>14.4}",
                m.name, m.frequency_hz, m.damping_ratio
            ))?;
        }
    }
    Ok(())
}
