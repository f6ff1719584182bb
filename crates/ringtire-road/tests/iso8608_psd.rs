//! Generated ISO 8608 roads have the PSD level and slope of their class and the rms of
//! the theory (ISO 8608:2016: Gd(n) = Gd(n0)·(n/n0)^−w, n0 = 0.1 cycles/m).
//!
//! The road is sampled through `Road::height` on both tracks; the PSD is a Welch
//! estimate written here (Hann window, 50 % overlap, one-sided, density scaling as
//! `scipy.signal.welch`). Level and slope come from a least-squares line through
//! log10 PSD over 0.05–5 cycles/m (inside the generated band, away from its edges).
//! Tolerances: slope ±0.05, level at n0 ±10 % (the Welch estimate of a deterministic
//! amplitude spectrum has little scatter; 10 % is ~2 half-class widths below the ×2
//! class step in Gd); rms vs Σ Gd·Δn to 1e-9 (left, exact by construction), vs the
//! integral ∫Gd dn to 1 %, right track rms to 5 % (random mixing).

use std::f64::consts::PI;

use realfft::RealFftPlanner;
use ringtire_road::Road;
use ringtire_road::iso8608::{Iso8608, N0, TrackCoherence, class_gd_n0};

/// One-sided Welch PSD [m³] and cross-spectrum real part of two equally spaced signals.
fn welch(a: &[f64], b: &[f64], dx: f64, seg: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let w: Vec<f64> = (0..seg)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / seg as f64).cos())
        .collect();
    let scale = 1.0 / (w.iter().map(|v| v * v).sum::<f64>() / dx); // density: 1/(fs·Σw²)
    let fft = RealFftPlanner::<f64>::new().plan_fft_forward(seg);
    let bins = seg / 2 + 1;
    let (mut paa, mut pbb, mut pab) = (vec![0.0; bins], vec![0.0; bins], vec![0.0; bins]);
    let mut count = 0;
    let mut start = 0;
    while start + seg <= a.len() {
        let spectrum = |x: &[f64]| {
            let mean = x.iter().sum::<f64>() / seg as f64;
            let mut buf: Vec<f64> = x.iter().zip(&w).map(|(v, wi)| (v - mean) * wi).collect();
            let mut out = fft.make_output_vec();
            fft.process(&mut buf, &mut out).unwrap();
            out
        };
        let sa = spectrum(&a[start..start + seg]);
        let sb = spectrum(&b[start..start + seg]);
        for k in 0..bins {
            let one_sided = if k == 0 || k == seg / 2 { 1.0 } else { 2.0 };
            paa[k] += one_sided * scale * sa[k].norm_sqr();
            pbb[k] += one_sided * scale * sb[k].norm_sqr();
            pab[k] += one_sided * scale * (sa[k] * sb[k].conj()).re;
        }
        count += 1;
        start += seg / 2;
    }
    let n: Vec<f64> = (0..bins).map(|k| k as f64 / (seg as f64 * dx)).collect();
    let avg = |p: Vec<f64>| p.into_iter().map(|v| v / count as f64).collect::<Vec<_>>();
    (n, avg(paa), avg(pbb), avg(pab))
}

/// Least-squares fit log10 P = c + s·log10(n/n0) over [lo, hi]: (level at n0, slope).
fn fit(n: &[f64], p: &[f64], lo: f64, hi: f64) -> (f64, f64) {
    let pts: Vec<(f64, f64)> = n
        .iter()
        .zip(p)
        .filter(|(f, _)| **f >= lo && **f <= hi)
        .map(|(f, v)| ((f / N0).log10(), v.log10()))
        .collect();
    let m = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / m, sy / m);
    let sxy: f64 = pts.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = pts.iter().map(|(x, _)| (x - mx) * (x - mx)).sum();
    let slope = sxy / sxx;
    (10f64.powf(my - slope * mx), slope)
}

fn check(road_def: Iso8608) {
    let road = road_def.generate();
    let dx = road_def.dx;
    let n_pts = road_def.points();
    let half = 0.5 * road_def.track_width;
    let left: Vec<f64> = (0..n_pts)
        .map(|i| road.height(road_def.x0 + i as f64 * dx, half))
        .collect();
    let right: Vec<f64> = (0..n_pts)
        .map(|i| road.height(road_def.x0 + i as f64 * dx, -half))
        .collect();
    let (n, pl, pr, plr) = welch(&left, &right, dx, 1 << 14);
    for (name, p) in [("left", &pl), ("right", &pr)] {
        let (level, slope) = fit(&n, p, 0.05, 5.0);
        eprintln!(
            "Gd(n0) = {:.3e} m³, w = {}, {name}: level {level:.4e} ({:+.2} %), slope {slope:.4}",
            road_def.gd_n0,
            road_def.waviness,
            100.0 * (level / road_def.gd_n0 - 1.0)
        );
        assert!(
            (slope + road_def.waviness).abs() < 0.05,
            "{name}: PSD slope {slope:.3}, expected −{}",
            road_def.waviness
        );
        assert!(
            (level / road_def.gd_n0 - 1.0).abs() < 0.10,
            "{name}: Gd(n0) = {level:.4e}, expected {:.4e}",
            road_def.gd_n0
        );
    }
    // rms against theory
    let rms = |z: &[f64]| {
        let m = z.iter().sum::<f64>() / z.len() as f64;
        (z.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / z.len() as f64).sqrt()
    };
    let discrete = road_def.variance().sqrt();
    let w = road_def.waviness;
    let integral = (road_def.gd_n0
        * N0.powf(w)
        * (road_def.n_max.powf(1.0 - w) - road_def.n_min.powf(1.0 - w))
        / (1.0 - w))
        .sqrt();
    eprintln!(
        "  rms left {:.4e} right {:.4e} theory Σ {discrete:.4e} ∫ {integral:.4e} m",
        rms(&left),
        rms(&right)
    );
    assert!(
        (rms(&left) / discrete - 1.0).abs() < 1e-9,
        "left rms {} vs {discrete}",
        rms(&left)
    );
    // the sum over bins k·Δn ≥ n_min exceeds the integral by at most one end bin,
    // Gd(n_min)·Δn, i.e. a relative variance error below Δn/n_min (w ≥ 1)
    let dn = 1.0 / (n_pts as f64 * dx);
    let bound = (dn / road_def.n_min).min(0.5);
    assert!(
        ((discrete / integral).powi(2) - 1.0).abs() < bound,
        "Σ Gd·Δn = {:.4e} vs ∫ Gd dn = {:.4e} (bound {bound:.3})",
        discrete * discrete,
        integral * integral
    );
    assert!(
        (rms(&right) / discrete - 1.0).abs() < 0.05,
        "right rms {} vs {discrete}",
        rms(&right)
    );
    // coherence (normalised co-spectrum) against the model, averaged over octave bands
    // Each generated harmonic mixes the tracks with one random phase, so the estimate over
    // a band of N harmonics scatters by about (1 − γ²)/√N: allow 4 of those plus 0.02.
    for band in [(0.05, 0.1), (0.1, 0.2), (0.4, 0.8), (1.6, 3.2)] {
        let idx: Vec<usize> = (0..n.len())
            .filter(|&k| n[k] >= band.0 && n[k] < band.1)
            .collect();
        let measured: f64 = idx
            .iter()
            .map(|&k| plr[k] / (pl[k] * pr[k]).sqrt())
            .sum::<f64>()
            / idx.len() as f64;
        let model: f64 =
            idx.iter().map(|&k| road_def.coherence(n[k])).sum::<f64>() / idx.len() as f64;
        let harmonics = (band.1 - band.0) * road_def.length;
        let tol = 4.0 * (1.0 - model * model) / harmonics.sqrt() + 0.02;
        assert!(
            (measured - model).abs() < tol,
            "coherence in {band:?}: {measured:.3} vs model {model:.3} (tolerance {tol:.3})"
        );
    }
}

#[test]
fn bad_asphalt_has_class_c_level_and_slope() {
    check(Iso8608 {
        length: 2000.0,
        dx: 0.02,
        ..Iso8608::bad_asphalt(1)
    });
}

#[test]
fn every_class_and_other_waviness() {
    for (class, w, seed) in [
        ('A', 2.0, 2),
        ('E', 2.0, 3),
        ('H', 2.0, 4),
        ('B', 2.5, 5),
        ('D', 1.8, 6),
    ] {
        check(Iso8608 {
            gd_n0: class_gd_n0(class).unwrap(),
            waviness: w,
            length: 1500.0,
            dx: 0.02,
            seed,
            lateral: if seed % 2 == 0 {
                TrackCoherence::Isotropic
            } else {
                TrackCoherence::Constant(0.6)
            },
            ..Iso8608::bad_asphalt(seed)
        });
    }
}
