//! `ringtire paper`: the seed paper's study. Runs every scenario in `scenarios/` (the
//! oblique-cleat validation on the rig, the vehicle maneuvers) into `<out>/<name>/` and
//! writes `<out>/index.html` linking their reports. The scenarios run in parallel, one per
//! core (each is independent: its own road, models and output folder), and their lines are
//! printed in name order once all have finished. A failing scenario is reported and the
//! others still run; the command fails at the end if any did.

use std::path::{Path, PathBuf};

use rayon::prelude::*;
use ringtire_sim::output::index::{Entry, write_index};

use crate::{CliResult, say};

/// Folder of the study's scenario files, relative to the working directory.
const SCENARIOS: &str = "scenarios";

pub fn run(out: &Path) -> CliResult {
    let files = scenario_files(Path::new(SCENARIOS))?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let entries: Vec<Entry> = files
        .par_iter()
        .map(|file| {
            let name = file
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            let result =
                ringtire_sim::run_scenario(file, &out.join(&name)).map_err(|e| e.to_string());
            Entry { name, result }
        })
        .collect();
    for Entry { name, result } in &entries {
        match result {
            Ok(s) => say(format_args!(
                "{name}: ok, {:.3} s simulated, {:.1}× real time",
                s.simulated_s, s.real_time_factor
            ))?,
            Err(e) => eprintln!("{name}: FAILED: {e}"),
        }
    }
    write_index(
        out,
        "ringtire: the seed paper's study (Siramdasu & Taheri 2016)",
        &entries,
    )?;
    let failed: Vec<&str> = entries
        .iter()
        .filter(|e| e.result.is_err())
        .map(|e| e.name.as_str())
        .collect();
    say(format_args!("index: {}", out.join("index.html").display()))?;
    if failed.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{} of {} scenarios failed: {}",
            failed.len(),
            entries.len(),
            failed.join(", ")
        )
        .into())
    }
}

/// The `.toml` files in `dir`, sorted by name.
fn scenario_files(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let read = std::fs::read_dir(dir).map_err(|e| {
        format!(
            "{}: {e} (run `ringtire paper` from the project folder)",
            dir.display()
        )
    })?;
    let mut files: Vec<PathBuf> = read
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(format!("{}: no scenario files (*.toml)", dir.display()));
    }
    Ok(files)
}
