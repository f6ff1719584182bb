//! Print the vehicle speed figures (same functions as `ringtire bench`); an argument `mf` or
//! `ring` runs only that figure (for profiling). `mf-count N` runs the `vehicle_mf_rtf`
//! maneuver exactly N times without a clock (for instruction counts: the difference of two
//! counts is the cost of the runs; valgrind needs a build with
//! `RUSTFLAGS="-C target-cpu=x86-64"`); `mf-trace` prints every recorded channel after every
//! step of one run (shortest round-trip decimals, to compare two builds bit for bit);
//! `ring-count N` and `ring-trace` do the same for the `vehicle_ring_rtf` run.
//! `mf-accuracy [ms …]` prints each channel's RMS error of `vehicle_mf_rtf` runs at those
//! steps (default 5 and 10 ms) against a 0.3125 ms reference, relative to the reference's σ
//! and RMS.
use ringtire_vehicle::Vehicle;
use ringtire_vehicle::bench::{MfRun, RingRun, step_error};

/// Step of the accuracy reference [s] (5 ms / 16).
const REFERENCE_STEP_S: f64 = 0.3125e-3;

/// Every recorded channel of `v`, one line, shortest round-trip decimals.
fn print_channels<T: ringtire_tire::Tire>(v: &Vehicle<T>, out: &mut Vec<f64>) {
    out.resize(v.channels().len(), 0.0);
    v.sample(out);
    let line: Vec<String> = out.iter().map(|x| format!("{x:e}")).collect();
    println!("{}", line.join(" "));
}

/// Build a bench with `build`, then `run` it N times (N the next argument, default 1)
/// and print the simulated time.
fn count<B>(
    args: &mut impl Iterator<Item = String>,
    build: impl FnOnce() -> B,
    run: impl Fn(&B) -> f64,
) {
    let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(1);
    let bench = build();
    let simulated: f64 = (0..n).map(|_| run(&bench)).sum();
    println!("simulated {simulated} s");
}

fn main() {
    let mut args = std::env::args().skip(1);
    let only = args.next();
    match only.as_deref() {
        Some("mf-count") => return count(&mut args, MfRun::new, |b| b.run(|_| ())),
        Some("ring-count") => return count(&mut args, RingRun::new, |b| b.run(|_| ())),
        Some("mf-trace") => {
            let mut out = Vec::new();
            MfRun::new().run(|v| print_channels(v, &mut out));
            return;
        }
        Some("ring-trace") => {
            let mut out = Vec::new();
            RingRun::new().run(|v| print_channels(v, &mut out));
            return;
        }
        Some("mf-accuracy") => {
            // Steps [ms] to compare against a fine reference (default 5 and 10).
            let steps: Vec<f64> = args.filter_map(|a| a.parse().ok()).collect();
            let steps = if steps.is_empty() {
                vec![5.0, 10.0]
            } else {
                steps
            };
            // the traces are sampled every 10 ms: each step must divide it
            if let Some(ms) = steps.iter().find(|&&ms| {
                let k = (10.0 / ms).round();
                !(k >= 1.0 && (k * ms - 10.0).abs() < 1e-9)
            }) {
                eprintln!("mf-accuracy: step {ms} ms does not divide the 10 ms trace period");
                std::process::exit(2);
            }
            let bench = MfRun::new();
            let reference = bench.trace(REFERENCE_STEP_S);
            let errors: Vec<_> = steps
                .iter()
                .map(|ms| step_error(&bench.trace(ms * 1e-3), &reference))
                .collect();
            print!("| channel | σ | RMS |");
            for ms in &steps {
                print!(" {ms} ms: err/σ | err/RMS |");
            }
            println!();
            for (k, e) in errors[0].iter().enumerate() {
                print!("| {} | {:.4e} | {:.4e} |", e.name, e.sigma, e.rms);
                for run in &errors {
                    let e = run[k];
                    print!(
                        " {:.3} % | {:.3} % |",
                        100.0 * e.rms_error / e.sigma,
                        100.0 * e.rms_error / e.rms
                    );
                }
                println!();
            }
            return;
        }
        _ => {}
    }
    let run = |name: &str| only.as_deref().is_none_or(|o| o == name);
    if run("mf") {
        println!(
            "vehicle_mf_rtf {:.1}",
            ringtire_vehicle::bench::vehicle_mf_rtf()
        );
    }
    if run("ring") {
        println!(
            "vehicle_ring_rtf {:.1}",
            ringtire_vehicle::bench::vehicle_ring_rtf()
        );
    }
}
