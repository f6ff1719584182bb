//! Prints `ringtire_mf::bench::mf_evals_per_s()`: `cargo run --release -p ringtire-mf --example speed`.
//! With an argument N, instead runs exactly N evaluations (for instruction counting; `trail N`:
//! N calls of `forces_with_trail`, `patch N` of `contact_patch`); with
//! `chained`, prints the time per `forces` and per `forces_with_trail` call when each input
//! depends on the previous output (as in the rigid ring's RK4 stages).
use std::hint::black_box;

use ringtire_core::fastest_rate;
use ringtire_mf::{MagicFormula, MfInput};

fn main() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/tir/MagicFormula62_Paramerters.tir"
    );
    let input = |i: usize| {
        let f = (i % 1000) as f64 / 1000.0;
        MfInput::new(1000.0 + 7000.0 * f, 16.7)
            .with_slip(0.3 - 0.6 * f, 0.1 - 0.2 * f)
            .with_camber(0.05 * f)
    };
    match std::env::args().nth(1).as_deref() {
        None => println!("mf_evals_per_s {:.0}", ringtire_mf::bench::mf_evals_per_s()),
        Some("chained") => {
            let tyre = MagicFormula::from_file(path.as_ref()).unwrap();
            // µs per call; `carry` is 0, but each input waits for the previous output.
            let chained = |f: &dyn Fn(&MfInput) -> f64| {
                let mut carry = 0.0;
                let calls_per_s = fastest_rate(1.5, || {
                    for i in 0..1000 {
                        let x = input(i);
                        carry = f(&x.with_slip(x.kappa + carry, x.alpha + carry)) * 0.0;
                    }
                    1000.0
                });
                1e6 / calls_per_s
            };
            let forces = chained(&|x| {
                let f = tyre.forces(x);
                f.fx + f.fy + f.mz + f.mx + f.my
            });
            let with_trail = chained(&|x| {
                let (f, t) = tyre.forces_with_trail(x, x.alpha * 0.9);
                f.fx + f.fy + f.mz + f.mx + f.my + t.t + t.mzr
            });
            println!("chained_us forces {forces:.4} forces_with_trail {with_trail:.4}");
        }
        Some(arg) => {
            // `trail N`: N calls of `forces_with_trail` instead; `patch N`: of `contact_patch`.
            let (mode, arg) = match arg {
                "trail" | "patch" => (arg, std::env::args().nth(2).unwrap_or_default()),
                _ => ("forces", arg.to_string()),
            };
            let n: usize = arg.parse().expect("a number of evaluations or `chained`");
            let tyre = MagicFormula::from_file(path.as_ref()).unwrap();
            let mut sink = 0.0;
            if mode == "patch" {
                for i in 0..n {
                    let (a, b) = tyre.contact_patch(black_box(input(i).fz), 2.2e5);
                    sink += a + b;
                }
            } else if mode == "trail" {
                for i in 0..n {
                    let x = black_box(input(i));
                    let (r, t) = tyre.forces_with_trail(&x, x.alpha * 0.9);
                    sink += r.fx + r.fy + r.mz + r.mx + r.my + t.t + t.mzr;
                }
            } else {
                for i in 0..n {
                    let r = tyre.forces(black_box(&input(i)));
                    sink += r.fx + r.fy + r.mz + r.mx + r.my;
                }
            }
            println!("{sink}");
        }
    }
}
