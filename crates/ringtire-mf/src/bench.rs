//! Speed figures for `ringtire bench`.

use std::hint::black_box;

use ringtire_core::fastest_rate;

use crate::{MagicFormula, MfInput};

/// The MFeval sample MF 6.2 tyre (every term active), embedded so the benchmark needs no file.
const BENCH_TIR: &str = include_str!("../../../data/tir/MagicFormula62_Paramerters.tir");

/// Full combined-slip evaluations (Fx, Fy, Mz, Mx, My with their combined-slip weights)
/// per second on one core, over a sweep of load, slip, slip angle and camber, measured for
/// about 1.5 s: the rate of the fastest sweep ([`fastest_rate`]).
pub fn mf_evals_per_s() -> f64 {
    let tyre = MagicFormula::from_tir_str(BENCH_TIR, "MagicFormula62_Paramerters.tir")
        .expect("embedded file parses");
    let inputs: Vec<MfInput> = (0..1024)
        .map(|i| {
            let f = |m: usize| ((i * m) % 1024) as f64 / 1024.0;
            MfInput::new(1000.0 + 7000.0 * f(1), 16.7)
                .with_slip(-0.3 + 0.6 * f(7), -0.2 + 0.4 * f(13))
                .with_camber(-0.06 + 0.12 * f(29))
        })
        .collect();
    let mut sink = 0.0;
    let rate = fastest_rate(1.5, || {
        for input in &inputs {
            let f = tyre.forces(black_box(input));
            sink += f.fx + f.fy + f.mz + f.mx + f.my;
        }
        inputs.len() as f64
    });
    black_box(sink);
    rate
}
