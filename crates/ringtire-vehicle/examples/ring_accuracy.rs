//! Accuracy of the ring vehicle's step on the rough road (`docs/vehicle.md`, integration):
//! the `vehicle_ring_rtf` run (class C road, 80 km/h, light steer and throttle) for
//! `duration` seconds at each step given (ms) against a run at the reference step, every
//! channel sampled at the shortest period of at least 6 ms that is a whole number of every
//! step (6 ms for 1, 2 and 3 ms steps); prints the RMS difference over the reference's
//! standard deviation per channel.
//!
//! Usage: `ring_accuracy [duration_s] [reference_ms] step_ms...` (default 3 s, 0.25 ms
//! against 2 and 3 ms).
use ringtire_vehicle::bench::{RingRun, column_error};

/// Shortest sampling period of the comparison [µs].
const MIN_SAMPLE_US: u64 = 6000;

/// The shortest period of at least [`MIN_SAMPLE_US`] that is a whole number of each of
/// `steps_ms` [s].
fn sample_period(steps_ms: &[f64]) -> f64 {
    let gcd = |mut a: u64, mut b: u64| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    let lcm = steps_ms
        .iter()
        .map(|ms| (ms * 1e3).round() as u64)
        .fold(1, |l, us| l / gcd(l, us) * us);
    (MIN_SAMPLE_US.div_ceil(lcm) * lcm) as f64 * 1e-6
}

/// The channels compared.
const CHANNELS: [&str; 10] = [
    "fz",
    "fx",
    "fy",
    "mz",
    "slip_angle",
    "slip_ratio",
    "wheel_speed",
    "travel",
    "az",
    "ay",
];

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let duration = args.first().copied().unwrap_or(3.0);
    let reference_ms = args.get(1).copied().unwrap_or(0.25);
    let steps: Vec<f64> = if args.len() > 2 {
        args[2..].to_vec()
    } else {
        vec![2.0, 3.0]
    };
    let sample = sample_period(&[&steps[..], &[reference_ms]].concat());
    let bench = RingRun::new();
    let (names, reference) = bench.trace(reference_ms * 1e-3, duration, sample);
    let runs: Vec<Vec<Vec<f64>>> = steps
        .iter()
        .map(|ms| bench.trace(ms * 1e-3, duration, sample).1)
        .collect();
    println!("sampled every {:.1} ms", sample * 1e3);
    print!("| channel | σ |");
    for ms in &steps {
        print!(" {ms} ms |");
    }
    println!();
    for (j, name) in names.iter().enumerate() {
        if !CHANNELS
            .iter()
            .any(|c| name == c || name.strip_prefix(c).is_some_and(|r| r.starts_with('_')))
        {
            continue;
        }
        let sigma = column_error(&reference, &reference, j).1;
        print!("| {name} | {sigma:.4e} |");
        for run in &runs {
            let (err, sigma, _) = column_error(run, &reference, j);
            print!(" {:.2} % |", 100.0 * err / sigma);
        }
        println!();
    }
}
