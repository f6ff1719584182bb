//! `index.html` of a study (`ringtire paper`): one row per scenario with its status, speed
//! and headline metrics, linking to each scenario's own `report.html`.

use std::fmt::Write as _;
use std::path::Path;

use crate::error::SimError;
use crate::output::atomic::write_file;
use crate::output::report::{STYLE, esc};
use crate::output::summary::Summary;

/// The outcome of one scenario of a study.
#[derive(Debug)]
pub struct Entry {
    /// Scenario file name without extension; also its results sub-folder.
    pub name: String,
    /// The summary, or the one-line error.
    pub result: Result<Summary, String>,
}

/// Scalar metrics shown in the index (when a scenario has them).
const HEADLINE: [&str; 6] = [
    "delta_fx_over_delta_fy_p2p",
    "braking_distance_m",
    "max_abs_lateral_accel_mps2",
    "max_abs_roll_deg",
    "mean_deceleration_mps2",
    "min_wheel_load_n",
];

/// Write `dir/index.html` for `entries` under `title`.
pub fn write_index(dir: &Path, title: &str, entries: &[Entry]) -> Result<(), SimError> {
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{0}</title><style>{STYLE}</style></head><body>\n<h1>{0}</h1>\n\
         <p class=\"legend\">One row per scenario. Follow a name to its report (plots, metrics, warnings); \
         each folder also holds summary.json and timeseries.csv. The real-time factor is simulated time \
         over wall-clock time on this machine.</p>\n<table><tr><th>scenario</th><th>kind</th><th>status</th>\
         <th>real-time factor</th><th>headline metrics</th><th>spectral peaks [Hz]</th></tr>\n",
        esc(title)
    );
    for e in entries {
        match &e.result {
            Ok(s) => {
                let metrics: Vec<String> = HEADLINE
                    .iter()
                    .filter_map(|k| {
                        s.metrics
                            .get(*k)
                            .and_then(|v| v.as_f64())
                            .map(|v| format!("{k} = {v:.4}"))
                    })
                    .collect();
                let peaks: Vec<String> = s
                    .metrics
                    .get("psd_peaks_hz")
                    .and_then(|v| v.as_object())
                    .map(|m| {
                        m.iter()
                            .map(|(ch, list)| {
                                format!(
                                    "{ch}: {}",
                                    list.as_array().map_or(String::new(), |l| l
                                        .iter()
                                        .map(|f| f.to_string())
                                        .collect::<Vec<_>>()
                                        .join(", "))
                                )
                            })
                            .collect()
                    })
                    .unwrap_or_default();
                let warn = if s.warnings.is_empty() {
                    String::new()
                } else {
                    format!(" ({} warnings)", s.warnings.len())
                };
                let _ = writeln!(
                    h,
                    "<tr><td><a href=\"{0}/report.html\">{0}</a></td><td>{1}</td><td>ok{2}</td><td class=\"num\">{3:.1}</td><td>{4}</td><td>{5}</td></tr>",
                    esc(&e.name),
                    esc(&s.kind),
                    esc(&warn),
                    s.real_time_factor,
                    esc(&metrics.join("; ")),
                    esc(&peaks.join("; "))
                );
            }
            Err(message) => {
                let _ = writeln!(
                    h,
                    "<tr><td>{}</td><td></td><td class=\"warn\">failed: {}</td><td></td><td></td><td></td></tr>",
                    esc(&e.name),
                    esc(message)
                );
            }
        }
    }
    h.push_str("</table>\n</body></html>\n");
    write_file(&dir.join("index.html"), h.as_bytes())
}
