//! Speed figures for `ringtire bench`.

use std::hint::black_box;
use std::time::Instant;

use crate::{MagicFormula, MfInput};

/// The MFeval sample MF 6.2 tyre, embedded so the benchmark needs no file.
const BENCH_TIR: &str = include_str!("../../../data/tir/MagicFormula62_Paramerters.tir");

/// Full combined-slip evaluations (Fx, Fy, Mz, Mx, My) per second on one core, measured
/// for about 1.5 s over a sweep of load, slip, slip angle and camber.
pub fn mf_evals_per_s() -> f64 {
    let tyre = MagicFormula::from_tir_str(BENCH_TIR, "MagicFormula62_Paramerters.tir")
        .expect("embedded file parses");
    let inputs: Vec<MfInput> = (0..1024)
        .map(|i| {
            let f = i as f64 / 1024.0;
            MfInput::new(1000.0 + 7000.0 * f, 16.7)
                .with_slip(
                    -0.3 + 0.6 * ((i * 7) % 1024) as f64 / 1024.0,
                    -0.2 + 0.4 * ((i * 13) % 1024) as f64 / 1024.0,
                )
                .with_camber(-0.06 + 0.12 * ((i * 29) % 1024) as f64 / 1024.0)
        })
        .collect();
    let start = Instant::now();
    let mut n = 0u64;
    let mut sink = 0.0;
    while start.elapsed().as_secs_f64() < 1.5 {
        for input in &inputs {
            let f = tyre.forces(black_box(input));
            sink += f.fx + f.fy + f.mz + f.mx + f.my;
        }
        n += inputs.len() as u64;
    }
    black_box(sink);
    n as f64 / start.elapsed().as_secs_f64()
}
