//! Prints `ringtire_mf::bench::mf_evals_per_s()`: `cargo run --release -p ringtire-mf --example speed`.
//! With an argument N, instead runs exactly N evaluations (for instruction counting).
use std::hint::black_box;

use ringtire_mf::{MagicFormula, MfInput};

fn main() {
    match std::env::args()
        .nth(1)
        .and_then(|n| n.parse::<usize>().ok())
    {
        None => println!("mf_evals_per_s {:.0}", ringtire_mf::bench::mf_evals_per_s()),
        Some(n) => {
            let path = concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../data/tir/MagicFormula62_Paramerters.tir"
            );
            let tyre = MagicFormula::from_file(path.as_ref()).unwrap();
            let mut sink = 0.0;
            for i in 0..n {
                let f = (i % 1000) as f64 / 1000.0;
                let input = MfInput::new(1000.0 + 7000.0 * f, 16.7)
                    .with_slip(0.3 - 0.6 * f, 0.1 - 0.2 * f)
                    .with_camber(0.05 * f);
                let r = tyre.forces(black_box(&input));
                sink += r.fx + r.fy + r.mz + r.mx + r.my;
            }
            println!("{sink}");
        }
    }
}
