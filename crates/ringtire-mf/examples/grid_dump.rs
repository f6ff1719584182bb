//! Every output over a wide grid, to compare two builds of the crate bit for bit (speed
//! work must leave the results unchanged to rounding):
//! `old/grid_dump > old.bin` (or `old/grid_dump | new/grid_dump compare`).
//! The grid: the three files of `data/tir/` and the MF 5.2 and PAC2002 fixtures, the eight
//! MFeval `useMode` option sets, loads −100 N to 30 kN, Vx −25 to 45 m/s (with 0 and the
//! low-speed band), κ −1.49 to 1.51, α ±0.7 rad, γ ±0.2 rad, two pressures, given and
//! estimated spin, φt 0 and 0.05 /m. Per point: `forces` (12 values), `forces_with_trail` at
//! 0.9α + 0.01 (its forces and trail, 14) and `evaluate`'s geometry (10).
use std::io::{BufReader, BufWriter, Read, Write};

use ringtire_mf::{MagicFormula, MfForces, MfInput, MfOptions};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
const FILES: [&str; 5] = [
    "data/tir/MagicFormula62_Paramerters.tir",
    "data/tir/MagicFormula61_Paramerters.tir",
    "data/tir/TNO_car205_60R15.tir",
    "crates/ringtire-mf/tests/fixtures/mf52_sample.tir",
    "crates/ringtire-mf/tests/fixtures/pac2002_nofittyp.tir",
];
const NAMES: [&str; 36] = [
    "fx",
    "fy",
    "fz",
    "mx",
    "my",
    "mz",
    "t",
    "mzr",
    "kxk",
    "kya",
    "mux",
    "muy",
    "wt.fx",
    "wt.fy",
    "wt.fz",
    "wt.mx",
    "wt.my",
    "wt.mz",
    "wt.t",
    "wt.mzr",
    "wt.kxk",
    "wt.kya",
    "wt.mux",
    "wt.muy",
    "trail.t",
    "trail.mzr",
    "omega",
    "re",
    "r_omega",
    "rl",
    "rho",
    "a",
    "b",
    "cz",
    "sigma_x",
    "sigma_y",
];

fn push_forces(v: &mut Vec<f64>, f: &MfForces) {
    v.extend([
        f.fx, f.fy, f.fz, f.mx, f.my, f.mz, f.t, f.mzr, f.kxk, f.kya, f.mux, f.muy,
    ]);
}

/// Calls `sink` with the outputs of every grid point, in a fixed order.
fn run(mut sink: impl FnMut(&[f64])) {
    let mut v = Vec::with_capacity(NAMES.len());
    for file in FILES {
        let base = MagicFormula::from_file(format!("{ROOT}/{file}").as_ref()).unwrap();
        for use_mode in [111, 112, 121, 122, 211, 212, 221, 222] {
            let tyre = base
                .clone()
                .with_options(MfOptions::from_use_mode(use_mode).unwrap());
            for fz in [-100.0, 0.0, 300.0, 2000.0, 4500.0, 9000.0, 30000.0] {
                for vx in [-25.0, -0.5, 0.0, 0.3, 2.0, 16.7, 45.0] {
                    for kappa in [-1.49, -0.3, -0.02, 0.0, 0.07, 1.51] {
                        for alpha in [-0.7, -0.1, 0.0, 0.015, 0.25] {
                            for gamma in [-0.2, 0.0, 0.05] {
                                for p in [None, Some(2.6e5)] {
                                    for spin in [false, true] {
                                        for phit in [0.0, 0.05] {
                                            let omega = spin.then_some(vx * (1.0 + kappa) / 0.3);
                                            let input = MfInput {
                                                fz,
                                                kappa,
                                                alpha,
                                                gamma,
                                                phit,
                                                vx,
                                                p,
                                                omega,
                                            };
                                            v.clear();
                                            push_forces(&mut v, &tyre.forces(&input));
                                            let (f, tr) =
                                                tyre.forces_with_trail(&input, 0.9 * alpha + 0.01);
                                            push_forces(&mut v, &f);
                                            v.extend([tr.t, tr.mzr]);
                                            let o = tyre.evaluate(&input);
                                            v.extend([
                                                o.omega,
                                                o.re,
                                                o.r_omega,
                                                o.rl,
                                                o.rho,
                                                o.a,
                                                o.b,
                                                o.cz_secant,
                                                o.sigma_x,
                                                o.sigma_y,
                                            ]);
                                            assert_eq!(v.len(), NAMES.len(), "a value per name");
                                            sink(&v);
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
}

fn main() {
    if std::env::args().nth(1).as_deref() == Some("compare") {
        let mut old = BufReader::new(std::io::stdin().lock());
        let n = NAMES.len();
        // Per channel: worst relative difference with its two values, worst absolute
        // difference, NaN mismatches.
        let mut worst = vec![(0.0f64, 0.0, 0.0); n];
        let mut worst_abs = vec![0.0f64; n];
        let mut largest = vec![0.0f64; n];
        let (mut nan, mut same, mut total) = (vec![0u64; n], 0u64, 0u64);
        let mut buf = vec![0u8; 8 * n];
        run(|v| {
            old.read_exact(&mut buf)
                .expect("the old build's output is as long");
            for (i, (&b, chunk)) in v.iter().zip(buf.chunks(8)).enumerate() {
                let a = f64::from_le_bytes(chunk.try_into().unwrap());
                total += 1;
                if a.is_finite() {
                    largest[i] = largest[i].max(a.abs());
                }
                if a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()) {
                    same += 1;
                    continue;
                }
                if a.is_nan() != b.is_nan() {
                    nan[i] += 1;
                    continue;
                }
                let rel = (a - b).abs() / a.abs().max(b.abs());
                if rel > worst[i].0 {
                    worst[i] = (rel, a, b);
                }
                worst_abs[i] = worst_abs[i].max((a - b).abs());
            }
        });
        assert_eq!(
            old.read(&mut [0u8; 1])
                .expect("read the old build's output"),
            0,
            "the old build's output is longer"
        );
        println!("{total} values, {same} bit-identical");
        for (i, name) in NAMES.iter().enumerate() {
            let (rel, a, b) = worst[i];
            println!(
                "{name:<10} worst relative {rel:.2e} (old {a:e}, new {b:e}), worst absolute {:.2e} \
                 ({:.1e} of the largest value), NaN changes {}",
                worst_abs[i],
                worst_abs[i] / largest[i].max(f64::MIN_POSITIVE),
                nan[i]
            );
        }
    } else {
        let mut out = BufWriter::new(std::io::stdout().lock());
        run(|v| {
            for x in v {
                out.write_all(&x.to_le_bytes()).unwrap();
            }
        });
        out.flush().unwrap();
    }
}
