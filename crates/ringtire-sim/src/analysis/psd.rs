//! Welch's averaged, modified periodogram (Welch 1967, IEEE Trans. Audio Electroacoust.
//! 15(2)): split the record into overlapping segments, detrend and window each, average the
//! squared FFT magnitudes, and scale to a one-sided power spectral density.
//!
//! The conventions are those of `scipy.signal.welch` (default `average="mean"`,
//! `nfft = nperseg`), so results compare one to one:
//! - segments start at `k·(nperseg − noverlap)`; a trailing part shorter than one segment
//!   is dropped;
//! - the Hann window is the periodic ("DFT-even") one, `w[n] = 0.5 − 0.5 cos(2πn/N)`;
//! - density scaling `1 / (fs · Σ w²)`, doubled for every bin except DC and (for even N)
//!   Nyquist, so that `∫ PSD df` equals the mean square of the detrended, windowed signal.

use std::f64::consts::PI;

use realfft::RealFftPlanner;
use serde::Deserialize;

/// Taper applied to each segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Window {
    /// Periodic Hann window.
    #[default]
    Hann,
    /// No taper (rectangular window).
    Boxcar,
}

impl Window {
    /// The `n` window coefficients.
    pub fn coefficients(self, n: usize) -> Vec<f64> {
        match self {
            Self::Hann => (0..n)
                .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / n as f64).cos())
                .collect(),
            Self::Boxcar => vec![1.0; n],
        }
    }
}

/// Trend removed from each segment before windowing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Detrend {
    /// Subtract the segment mean.
    #[default]
    Constant,
    /// Subtract the least-squares straight line.
    Linear,
    /// Leave the segment as it is.
    None,
}

/// Welch parameters, in samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WelchConfig {
    /// Sample rate [Hz].
    pub fs_hz: f64,
    /// Segment length [samples], ≥ 2.
    pub nperseg: usize,
    /// Overlap between consecutive segments [samples], < `nperseg`.
    pub noverlap: usize,
    /// Segment taper.
    pub window: Window,
    /// Segment detrending.
    pub detrend: Detrend,
}

/// A one-sided power spectral density.
#[derive(Debug, Clone, PartialEq)]
pub struct Psd {
    /// Bin frequencies `k·fs/nperseg` [Hz], from 0 to Nyquist.
    pub freq_hz: Vec<f64>,
    /// Density in (channel unit)²/Hz.
    pub density: Vec<f64>,
    /// Number of averaged segments.
    pub segments: usize,
}

impl Psd {
    /// Bin spacing [Hz].
    pub fn resolution_hz(&self) -> f64 {
        self.freq_hz.get(1).copied().unwrap_or(0.0)
    }
}

/// Why a PSD cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PsdError {
    /// Segment shorter than two samples or longer than the record.
    #[error("segment of {nperseg} samples does not fit a record of {len} samples")]
    Segment {
        /// Requested segment length.
        nperseg: usize,
        /// Record length.
        len: usize,
    },
    /// Overlap not smaller than the segment.
    #[error("overlap of {noverlap} samples must be smaller than the segment ({nperseg})")]
    Overlap {
        /// Requested overlap.
        noverlap: usize,
        /// Segment length.
        nperseg: usize,
    },
    /// Sample rate not positive and finite.
    #[error("sample rate {0} Hz must be positive")]
    Rate(f64),
}

/// Welch PSD of `x` (see the module doc for the exact conventions).
pub fn welch(x: &[f64], cfg: &WelchConfig) -> Result<Psd, PsdError> {
    let n = cfg.nperseg;
    if n < 2 || n > x.len() {
        return Err(PsdError::Segment {
            nperseg: n,
            len: x.len(),
        });
    }
    if cfg.noverlap >= n {
        return Err(PsdError::Overlap {
            noverlap: cfg.noverlap,
            nperseg: n,
        });
    }
    if !(cfg.fs_hz.is_finite() && cfg.fs_hz > 0.0) {
        return Err(PsdError::Rate(cfg.fs_hz));
    }
    let window = cfg.window.coefficients(n);
    let hop = n - cfg.noverlap;
    let segments = (x.len() - cfg.noverlap) / hop;
    let fft = RealFftPlanner::<f64>::new().plan_fft_forward(n);
    let mut buffer = fft.make_input_vec();
    let mut spectrum = fft.make_output_vec();
    let mut scratch = fft.make_scratch_vec();
    let bins = n / 2 + 1;
    let mut density = vec![0.0; bins];
    for s in 0..segments {
        // Detrend, then taper, one segment.
        buffer.copy_from_slice(&x[s * hop..s * hop + n]);
        detrend(&mut buffer, cfg.detrend);
        for (b, w) in buffer.iter_mut().zip(&window) {
            *b *= w;
        }
        fft.process_with_scratch(&mut buffer, &mut spectrum, &mut scratch)
            .expect("buffers come from the same plan");
        for (d, c) in density.iter_mut().zip(&spectrum) {
            *d += c.norm_sqr();
        }
    }
    // Density scaling, one-sided doubling, mean over segments.
    let sum_w2: f64 = window.iter().map(|w| w * w).sum();
    let scale = 1.0 / (cfg.fs_hz * sum_w2 * segments as f64);
    let last_doubled = if n.is_multiple_of(2) { bins - 1 } else { bins };
    for (k, d) in density.iter_mut().enumerate() {
        *d *= if k == 0 || k >= last_doubled {
            scale
        } else {
            2.0 * scale
        };
    }
    let freq_hz = (0..bins).map(|k| k as f64 * cfg.fs_hz / n as f64).collect();
    Ok(Psd {
        freq_hz,
        density,
        segments,
    })
}

/// Remove the trend of `seg` in place.
fn detrend(seg: &mut [f64], kind: Detrend) {
    let n = seg.len() as f64;
    match kind {
        Detrend::None => {}
        Detrend::Constant => {
            let mean = seg.iter().sum::<f64>() / n;
            seg.iter_mut().for_each(|v| *v -= mean);
        }
        Detrend::Linear => {
            // Least-squares line a + b·(i − ī) over the sample index i.
            let i_mean = (n - 1.0) / 2.0;
            let mean = seg.iter().sum::<f64>() / n;
            let (mut sxy, mut sxx) = (0.0, 0.0);
            for (i, v) in seg.iter().enumerate() {
                let di = i as f64 - i_mean;
                sxy += di * (v - mean);
                sxx += di * di;
            }
            let slope = sxy / sxx;
            for (i, v) in seg.iter_mut().enumerate() {
                *v -= mean + slope * (i as f64 - i_mean);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg(fs_hz: f64, nperseg: usize, noverlap: usize) -> WelchConfig {
        WelchConfig {
            fs_hz,
            nperseg,
            noverlap,
            window: Window::Hann,
            detrend: Detrend::Constant,
        }
    }

    #[test]
    fn parseval_holds_for_white_noise_with_a_boxcar_window() {
        // With a boxcar window, no overlap and no detrend, ∫PSD df equals the mean square.
        let x: Vec<f64> = (0..4096u64)
            .map(|i| ((i.wrapping_mul(2654435761) % 1000) as f64 / 500.0) - 1.0)
            .collect();
        let c = WelchConfig {
            window: Window::Boxcar,
            detrend: Detrend::None,
            ..cfg(100.0, 256, 0)
        };
        let psd = welch(&x, &c).unwrap();
        let power: f64 = psd.density.iter().sum::<f64>() * psd.resolution_hz();
        let mean_square = x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64;
        assert!(
            (power / mean_square - 1.0).abs() < 1e-12,
            "{power} vs {mean_square}"
        );
    }

    #[test]
    fn a_sine_puts_its_mean_square_in_its_bin() {
        // A sine of amplitude A exactly on bin 10 with a Hann window: Hann spreads the line
        // over bins k−1, k, k+1 with magnitudes 1/2, 1, 1/2, and with Σw² = 3N/8 the three
        // bins integrate to the mean square A²/2 exactly.
        let (fs, n) = (256.0, 256);
        let x: Vec<f64> = (0..2048)
            .map(|i| 3.0 * (2.0 * PI * 10.0 * i as f64 / fs).sin())
            .collect();
        let psd = welch(&x, &cfg(fs, n, n / 2)).unwrap();
        let power: f64 = psd.density[9..=11].iter().sum::<f64>() * psd.resolution_hz();
        assert!((power - 4.5).abs() < 1e-9, "{power}");
        assert_eq!(psd.segments, 15);
    }

    #[test]
    fn linear_detrend_removes_a_ramp_completely() {
        let x: Vec<f64> = (0..512).map(|i| 2.0 + 0.01 * i as f64).collect();
        let c = WelchConfig {
            detrend: Detrend::Linear,
            ..cfg(100.0, 128, 64)
        };
        let psd = welch(&x, &c).unwrap();
        assert!(psd.density.iter().all(|d| *d < 1e-25));
    }

    #[test]
    fn bad_parameters_are_errors() {
        let x = vec![0.0; 100];
        assert!(matches!(
            welch(&x, &cfg(100.0, 200, 0)),
            Err(PsdError::Segment { .. })
        ));
        assert!(matches!(
            welch(&x, &cfg(100.0, 50, 50)),
            Err(PsdError::Overlap { .. })
        ));
        assert!(matches!(
            welch(&x, &cfg(0.0, 50, 0)),
            Err(PsdError::Rate(_))
        ));
    }
}
