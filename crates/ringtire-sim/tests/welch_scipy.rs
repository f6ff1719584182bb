//! Our Welch PSD and peak picking against `scipy.signal.welch` and `scipy.signal.find_peaks`
//! (the independent reference; `tests/welch_oracle.py`), over windows, detrending, overlaps,
//! odd and even segments and records that do not fill the last segment.
//! Tolerance: 1e-10 relative to the largest density (floating-point reordering only).

mod common;

use std::f64::consts::PI;

use ringtire_sim::analysis::peaks::{PeakRule, find_peaks};
use ringtire_sim::analysis::psd::{Detrend, WelchConfig, Window, welch};
use serde_json::{Value, json};

/// A reproducible test signal: two resonance-like sines, a ramp, an offset and
/// pseudo-random noise (xorshift64*, fixed seed).
fn signal(n: usize, fs: f64) -> Vec<f64> {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    (0..n)
        .map(|i| {
            state ^= state >> 12;
            state ^= state << 25;
            state ^= state >> 27;
            let r = (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64;
            let t = i as f64 / fs;
            3.0 + 0.4 * t
                + (2.0 * PI * 35.3 * t).sin()
                + 0.3 * (2.0 * PI * 86.0 * t).sin()
                + 0.5 * (r - 0.5)
        })
        .collect()
}

#[test]
fn welch_and_peaks_match_scipy() {
    let fs = 1000.0;
    let x = signal(3333, fs);
    let cases = [
        (
            256,
            128,
            Window::Hann,
            Detrend::Constant,
            "hann",
            "constant",
        ),
        (500, 250, Window::Hann, Detrend::Linear, "hann", "linear"),
        (301, 0, Window::Boxcar, Detrend::None, "boxcar", "none"),
        (1024, 768, Window::Hann, Detrend::None, "hann", "none"),
        (
            333,
            111,
            Window::Boxcar,
            Detrend::Constant,
            "boxcar",
            "constant",
        ),
    ];
    let prominence_db = 3.0;
    let input = json!({
        "cases": cases.iter().map(|(n, o, _, _, w, d)| json!({
            "x": x, "fs": fs, "nperseg": n, "noverlap": o, "window": w, "detrend": d,
            "prominence_db": prominence_db,
        })).collect::<Vec<_>>()
    });
    let out: Vec<Value> =
        serde_json::from_str(&common::python("welch_oracle.py", &[], &input.to_string())).unwrap();
    for ((nperseg, noverlap, window, detrend, wname, dname), reference) in cases.iter().zip(&out) {
        let label = format!("nperseg {nperseg}, noverlap {noverlap}, {wname}, {dname}");
        let psd = welch(
            &x,
            &WelchConfig {
                fs_hz: fs,
                nperseg: *nperseg,
                noverlap: *noverlap,
                window: *window,
                detrend: *detrend,
            },
        )
        .unwrap();
        let f_ref: Vec<f64> = serde_json::from_value(reference["f"].clone()).unwrap();
        let p_ref: Vec<f64> = serde_json::from_value(reference["p"].clone()).unwrap();
        assert_eq!(psd.freq_hz.len(), f_ref.len(), "{label}");
        let scale = p_ref.iter().cloned().fold(0.0, f64::max);
        for k in 0..f_ref.len() {
            assert!((psd.freq_hz[k] - f_ref[k]).abs() < 1e-9, "{label}: f[{k}]");
            assert!(
                (psd.density[k] - p_ref[k]).abs() < 1e-10 * scale,
                "{label}: p[{k}] {} vs {}",
                psd.density[k],
                p_ref[k]
            );
        }
        let rule = PeakRule {
            band_lo_hz: 0.0,
            band_hi_hz: f64::INFINITY,
            min_prominence_db: prominence_db,
            max_peaks: usize::MAX,
        };
        let peaks = find_peaks(&psd, &rule);
        let bins: Vec<usize> = peaks.iter().map(|p| p.bin).collect();
        let bins_ref: Vec<usize> = serde_json::from_value(reference["peaks"].clone()).unwrap();
        assert_eq!(bins, bins_ref, "{label}: peak bins");
        let prom_ref: Vec<f64> = serde_json::from_value(reference["prominences"].clone()).unwrap();
        for (p, r) in peaks.iter().zip(&prom_ref) {
            assert!(
                (p.prominence_db - r).abs() < 1e-8,
                "{label}: prominence {} vs {r}",
                p.prominence_db
            );
        }
        // The 35.3 Hz line is found, within half a bin after interpolation.
        let df = fs / *nperseg as f64;
        assert!(
            peaks.iter().any(|p| (p.freq_hz - 35.3).abs() < 0.5 * df),
            "{label}: {peaks:?}"
        );
    }
}
