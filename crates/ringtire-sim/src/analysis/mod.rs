//! Analysis of a recording: Welch PSDs with their peaks, and scalar metrics.

pub mod metrics;
pub mod peaks;
pub mod psd;

use crate::error::SimError;
use crate::recording::Recording;
use crate::scenario::AnalysisSection;
use peaks::{Peak, PeakRule, find_peaks};
use psd::{Psd, WelchConfig, welch};

/// The spectrum of one channel and its peaks.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// Channel name.
    pub channel: String,
    /// Channel unit (the density is in unit²/Hz).
    pub unit: &'static str,
    /// Welch PSD.
    pub psd: Psd,
    /// Peaks under the scenario's rule, increasing in frequency.
    pub peaks: Vec<Peak>,
}

/// First sample index at or after `start_s`.
pub fn start_index(recording: &Recording, start_s: f64) -> usize {
    let t0 = recording.time.first().copied().unwrap_or(0.0);
    recording
        .time
        .partition_point(|t| *t < t0 + start_s - 1e-12)
}

/// Welch PSDs and peaks of the `[analysis]` channels, from `start_s` on. Warnings (segment
/// shortened to the record) are appended to `warnings`.
pub fn spectra(
    recording: &Recording,
    analysis: &AnalysisSection,
    warnings: &mut Vec<String>,
) -> Result<Vec<Spectrum>, SimError> {
    if analysis.psd_channels.is_empty() {
        return Ok(Vec::new());
    }
    let fs_hz = recording.sample_rate_hz();
    let first = start_index(recording, analysis.start_s);
    let available = recording.len().saturating_sub(first);
    let mut nperseg = (analysis.psd_segment_s * fs_hz).round() as usize;
    if nperseg > available {
        warnings.push(format!(
            "analysis.psd_segment_s = {} s is longer than the analysed record ({} s); one segment of the whole record is used",
            analysis.psd_segment_s,
            available as f64 / fs_hz
        ));
        nperseg = available;
    }
    let cfg = WelchConfig {
        fs_hz,
        nperseg,
        noverlap: (analysis.psd_overlap * nperseg as f64).floor() as usize,
        window: analysis.psd_window,
        detrend: analysis.psd_detrend,
    };
    let [lo, hi] = analysis.psd_band_hz.unwrap_or([0.0, fs_hz / 2.0]);
    let rule = PeakRule {
        band_lo_hz: lo,
        band_hi_hz: hi,
        min_prominence_db: analysis.psd_prominence_db,
        max_peaks: analysis.psd_max_peaks,
    };
    analysis
        .psd_channels
        .iter()
        .map(|name| {
            let (x, unit) = recording.get(name).ok_or_else(|| {
                SimError::Analysis(format!(
                    "analysis.psd_channels: `{name}` is not a recorded channel (recorded: {})",
                    recording
                        .channels
                        .iter()
                        .map(|c| c.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
            })?;
            let psd = welch(&x[first..], &cfg)
                .map_err(|e| SimError::Analysis(format!("PSD of `{name}`: {e}")))?;
            let peaks = find_peaks(&psd, &rule);
            Ok(Spectrum {
                channel: name.clone(),
                unit,
                psd,
                peaks,
            })
        })
        .collect()
}
