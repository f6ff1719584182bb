//! Peak picking on a PSD: the resonances a user reads off the spectrum.
//!
//! The rule (documented for users in `docs/outputs.md`):
//! 1. Work on the level in decibels, `L = 10·log10(PSD)`: a resonance is a bump relative to
//!    its surroundings, whatever the absolute level, and PSDs span many decades.
//! 2. Candidates are the strict local maxima of `L` (a flat top counts once, at its middle;
//!    the first and last bins never count), as `scipy.signal.find_peaks`.
//! 3. The prominence of a candidate is its height above the higher of its two bases, each
//!    base being the lowest level between the candidate and the nearest higher bin on that
//!    side (or the spectrum's end), over the whole spectrum, as
//!    `scipy.signal.peak_prominences` with no window.
//! 4. Keep the candidates inside the band `[f_lo, f_hi]` whose prominence is at least the
//!    threshold (default 3 dB, half power); if more than `max_peaks` remain, keep the most
//!    prominent. Report them in increasing frequency.
//! 5. Each kept peak's frequency is refined by a parabola through the levels of its bin and
//!    its two neighbours (Smith, *Spectral Audio Signal Processing*, 2011, "Quadratic
//!    Interpolation of Spectral Peaks"); the refinement moves it by at most half a bin.

use super::psd::Psd;

/// Floor for the decibel conversion, relative to the largest density (−300 dB).
const DB_FLOOR_RELATIVE: f64 = 1e-30;

/// Which peaks to report.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakRule {
    /// Lower band edge [Hz].
    pub band_lo_hz: f64,
    /// Upper band edge [Hz].
    pub band_hi_hz: f64,
    /// Minimum prominence [dB].
    pub min_prominence_db: f64,
    /// Most peaks reported.
    pub max_peaks: usize,
}

/// One spectral peak.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// Refined (interpolated) frequency [Hz].
    pub freq_hz: f64,
    /// Index of the peak bin.
    pub bin: usize,
    /// Density at the peak bin [unit²/Hz].
    pub density: f64,
    /// Prominence [dB].
    pub prominence_db: f64,
}

/// The PSD level in dB, floored `DB_FLOOR_RELATIVE` below its maximum.
pub fn level_db(density: &[f64]) -> Vec<f64> {
    let max = density.iter().cloned().fold(0.0, f64::max);
    let floor = if max > 0.0 {
        max * DB_FLOOR_RELATIVE
    } else {
        f64::MIN_POSITIVE
    };
    density
        .iter()
        .map(|d| 10.0 * d.max(floor).log10())
        .collect()
}

/// Strict local maxima of `x`, flat tops at their middle (rounded down).
pub fn local_maxima(x: &[f64]) -> Vec<usize> {
    let mut peaks = Vec::new();
    let n = x.len();
    let mut i = 1;
    while i + 1 < n {
        if x[i - 1] < x[i] {
            let mut ahead = i + 1;
            while ahead + 1 < n && x[ahead] == x[i] {
                ahead += 1;
            }
            if x[ahead] < x[i] {
                peaks.push((i + ahead - 1) / 2);
                i = ahead;
            }
        }
        i += 1;
    }
    peaks
}

/// Prominence of the maximum at `peak` in `x` (rule 3 of the module doc).
pub fn prominence(x: &[f64], peak: usize) -> f64 {
    let top = x[peak];
    let base = |range: &mut dyn Iterator<Item = usize>| {
        let mut lowest = top;
        for i in range {
            if x[i] > top {
                break;
            }
            lowest = lowest.min(x[i]);
        }
        lowest
    };
    let left = base(&mut (0..=peak).rev());
    let right = base(&mut (peak..x.len()));
    top - left.max(right)
}

/// The peaks of `psd` under `rule` (see the module doc), in increasing frequency.
pub fn find_peaks(psd: &Psd, rule: &PeakRule) -> Vec<Peak> {
    let level = level_db(&psd.density);
    let mut peaks: Vec<Peak> = local_maxima(&level)
        .into_iter()
        .filter(|&k| psd.freq_hz[k] >= rule.band_lo_hz && psd.freq_hz[k] <= rule.band_hi_hz)
        .map(|k| Peak {
            freq_hz: refine(&psd.freq_hz, &level, k),
            bin: k,
            density: psd.density[k],
            prominence_db: prominence(&level, k),
        })
        .filter(|p| p.prominence_db >= rule.min_prominence_db)
        .collect();
    peaks.sort_by(|a, b| b.prominence_db.total_cmp(&a.prominence_db));
    peaks.truncate(rule.max_peaks);
    peaks.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz));
    peaks
}

/// Parabolic interpolation of the peak at interior bin `k` (rule 5).
fn refine(freq_hz: &[f64], level: &[f64], k: usize) -> f64 {
    let (a, b, c) = (level[k - 1], level[k], level[k + 1]);
    let curvature = a - 2.0 * b + c;
    let offset = if curvature < 0.0 {
        (0.5 * (a - c) / curvature).clamp(-0.5, 0.5)
    } else {
        0.0
    };
    freq_hz[k] + offset * (freq_hz[k + 1] - freq_hz[k])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn local_maxima_follow_the_scipy_rule() {
        // scipy.signal.find_peaks([0,1,0,2,2,2,0,3,3,1,5]) -> [1, 4, 7]
        let x = [0.0, 1.0, 0.0, 2.0, 2.0, 2.0, 0.0, 3.0, 3.0, 1.0, 5.0];
        assert_eq!(local_maxima(&x), vec![1, 4, 7]);
    }

    #[test]
    fn prominence_uses_the_higher_base() {
        // scipy.signal.peak_prominences([0,3,1,4,0,2,1], [1,3,5]) -> [2, 4, 1]
        let x = [0.0, 3.0, 1.0, 4.0, 0.0, 2.0, 1.0];
        let p: Vec<f64> = [1, 3, 5].iter().map(|&k| prominence(&x, k)).collect();
        assert_eq!(p, vec![2.0, 4.0, 1.0]);
    }

    #[test]
    fn the_band_and_the_threshold_select_peaks() {
        let freq_hz: Vec<f64> = (0..9).map(|k| k as f64 * 10.0).collect();
        let density = vec![1.0, 10.0, 1.0, 1.5, 1.0, 100.0, 1.0, 10.0, 1.0];
        let psd = Psd {
            freq_hz,
            density,
            segments: 1,
        };
        let rule = PeakRule {
            band_lo_hz: 15.0,
            band_hi_hz: 80.0,
            min_prominence_db: 3.0,
            max_peaks: 10,
        };
        let bins: Vec<usize> = find_peaks(&psd, &rule).iter().map(|p| p.bin).collect();
        // bin 1 outside the band, bin 3 only 1.8 dB prominent.
        assert_eq!(bins, vec![5, 7]);
        let one = find_peaks(
            &psd,
            &PeakRule {
                max_peaks: 1,
                ..rule
            },
        );
        assert_eq!(one[0].bin, 5);
        assert!(
            (one[0].freq_hz - 50.0).abs() < 1e-12,
            "symmetric peak stays on its bin"
        );
    }
}
