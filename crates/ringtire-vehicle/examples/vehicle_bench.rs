//! Print the vehicle speed figures (same functions as `ringtire bench`); an argument `mf` or
//! `ring` runs only that figure (for profiling). `mf-count N` runs the `vehicle_mf_rtf`
//! maneuver exactly N times without a clock (for instruction counts: the difference of two
//! counts is the cost of the runs); `mf-trace` prints every recorded channel after every
//! step of one run (shortest round-trip decimals, to compare two builds bit for bit);
//! `ring-count N` and `ring-trace` do the same for the `vehicle_ring_rtf` run.
use ringtire_vehicle::Vehicle;
use ringtire_vehicle::bench::{MfRun, RingRun};

/// Every recorded channel of `v`, one line, shortest round-trip decimals.
fn print_channels<T: ringtire_tire::Tire>(v: &Vehicle<T>, out: &mut Vec<f64>) {
    out.resize(v.channels().len(), 0.0);
    v.sample(out);
    let line: Vec<String> = out.iter().map(|x| format!("{x:e}")).collect();
    println!("{}", line.join(" "));
}

fn main() {
    let mut args = std::env::args().skip(1);
    let only = args.next();
    match only.as_deref() {
        Some("mf-count") => {
            let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(1);
            let bench = MfRun::new();
            let simulated: f64 = (0..n).map(|_| bench.run(|_| ())).sum();
            println!("simulated {simulated} s");
            return;
        }
        Some("mf-trace") => {
            let bench = MfRun::new();
            let mut out = Vec::new();
            bench.run(|v| print_channels(v, &mut out));
            return;
        }
        Some("ring-count") => {
            let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(1);
            let bench = RingRun::new();
            let simulated: f64 = (0..n).map(|_| bench.run(|_| ())).sum();
            println!("simulated {simulated} s");
            return;
        }
        Some("ring-trace") => {
            let bench = RingRun::new();
            let mut out = Vec::new();
            bench.run(|v| print_channels(v, &mut out));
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
