//! Scalar results read off time histories: extremes, RMS, braking distance.

/// Speed below which a braked vehicle counts as stopped [m/s]. Rolling the last 0.1 m/s at
/// 8 m/s² adds 0.6 mm, far below any braking-distance tolerance.
pub const STOP_SPEED_MPS: f64 = 0.1;

/// Largest absolute value (0 for an empty slice).
pub fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// Root mean square (0 for an empty slice).
pub fn rms(x: &[f64]) -> f64 {
    if x.is_empty() {
        0.0
    } else {
        (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
    }
}

/// Largest minus smallest value (0 for an empty slice).
pub fn peak_to_peak(x: &[f64]) -> f64 {
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(*v), hi.max(*v))
        });
    if x.is_empty() { 0.0 } else { hi - lo }
}

/// A stop from the brake onset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stop {
    /// Time the brake signal first exceeded its threshold [s].
    pub onset_s: f64,
    /// Time the speed fell below [`STOP_SPEED_MPS`] [s] (interpolated).
    pub stop_s: f64,
    /// Distance travelled from onset to stop [m] (trapezoidal integral of the speed).
    pub distance_m: f64,
    /// Speed at onset [m/s].
    pub onset_speed_mps: f64,
}

/// Braking distance from the first sample where `brake > threshold` to the first later
/// time the `speed` (m/s, magnitude of the horizontal velocity) falls below
/// [`STOP_SPEED_MPS`]. `None` if the brake never comes on or the vehicle never stops.
pub fn braking_stop(time: &[f64], speed: &[f64], brake: &[f64], threshold: f64) -> Option<Stop> {
    let onset = brake.iter().position(|b| *b > threshold)?;
    let mut distance = 0.0;
    for k in onset + 1..time.len() {
        let (t0, t1, v0, v1) = (time[k - 1], time[k], speed[k - 1], speed[k]);
        if v1 < STOP_SPEED_MPS {
            // Interpolate the crossing within this sample interval.
            let f = if v0 > v1 {
                ((v0 - STOP_SPEED_MPS) / (v0 - v1)).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let v_cross = v0 + f * (v1 - v0);
            distance += 0.5 * (v0 + v_cross) * f * (t1 - t0);
            return Some(Stop {
                onset_s: time[onset],
                stop_s: t0 + f * (t1 - t0),
                distance_m: distance,
                onset_speed_mps: speed[onset],
            });
        }
        distance += 0.5 * (v0 + v1) * (t1 - t0);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extremes() {
        let x = [1.0, -3.0, 2.0];
        assert_eq!(max_abs(&x), 3.0);
        assert_eq!(peak_to_peak(&x), 5.0);
        assert!((rms(&x) - (14.0f64 / 3.0).sqrt()).abs() < 1e-15);
        assert_eq!(max_abs(&[]), 0.0);
    }

    #[test]
    fn constant_deceleration_stops_in_v_squared_over_two_a() {
        // v0 = 20 m/s, a = 8 m/s², brake at 0.5 s: distance v0²/(2a) minus the last
        // 0.1 m/s (analytic: (v0² − vs²)/(2a)).
        let dt = 1e-3;
        let time: Vec<f64> = (0..5000).map(|k| k as f64 * dt).collect();
        let speed: Vec<f64> = time
            .iter()
            .map(|t| {
                if *t < 0.5 {
                    20.0
                } else {
                    (20.0 - 8.0 * (t - 0.5)).max(0.0)
                }
            })
            .collect();
        let brake: Vec<f64> = time
            .iter()
            .map(|t| if *t < 0.5 { 0.0 } else { 1.0 })
            .collect();
        let stop = braking_stop(&time, &speed, &brake, 0.5).unwrap();
        let exact = (20.0f64.powi(2) - STOP_SPEED_MPS.powi(2)) / 16.0;
        assert!(
            (stop.distance_m - exact).abs() < 1e-6,
            "{} vs {exact}",
            stop.distance_m
        );
        assert!((stop.stop_s - (0.5 + 19.9 / 8.0)).abs() < 1e-9);
        assert!(braking_stop(&time, &speed, &vec![0.0; 5000], 0.5).is_none());
    }
}
