//! Agreement with MFeval (M. Furlan, BSD-3; run under GNU Octave, see
//! `data/reference/mfeval/PROVENANCE.md`) on its own grid of 4744 points over the three
//! project tyres and an MF 5.2 fixture: pure and combined slip, camber, two pressures,
//! several speeds (low, reverse), limits exceeded, α* mode, limits off, turn slip and
//! given spin. Tolerance (issue 2): 0.1 % of the force or 0.5 N, 0.1 % of the moment or
//! 0.05 N m; geometry 0.1 % or 1 µm.

use std::collections::BTreeMap;
use std::path::Path;

use ringtire_mf::{MagicFormula, MfInput, MfOptions, MfOutput};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

fn tyre_path(file: &str) -> String {
    if file.starts_with("mf52") {
        format!("{ROOT}/crates/ringtire-mf/tests/fixtures/{file}")
    } else {
        format!("{ROOT}/data/tir/{file}")
    }
}

/// (column, our value, absolute floor) for one output row.
fn ours(o: &MfOutput, col: &str) -> Option<(f64, f64)> {
    let f = &o.forces;
    Some(match col {
        "fx_N" => (f.fx, 0.5),
        "fy_N" => (f.fy, 0.5),
        "mx_Nm" => (f.mx, 0.05),
        "my_Nm" => (f.my, 0.05),
        "mz_Nm" => (f.mz, 0.05),
        "t_m" => (f.t, 1e-6),
        "mzr_Nm" => (f.mzr, 0.05),
        "mux" => (f.mux, 1e-6),
        "muy" => (f.muy, 1e-6),
        "kxk_N" => (f.kxk, 0.5),
        "kya_Npr" => (f.kya, 0.5),
        "re_m" => (o.re, 1e-6),
        "rl_m" => (o.rl, 1e-6),
        "rho_m" => (o.rho, 1e-6),
        "two_a_m" => (2.0 * o.a, 1e-6),
        "two_b_m" => (2.0 * o.b, 1e-6),
        "omega_out_radps" => (o.omega, 1e-4),
        "cx_Npm" => (o.stiffness.cx, 0.5),
        "cy_Npm" => (o.stiffness.cy, 0.5),
        "cz_Npm" => (o.cz_secant, 0.5),
        "sigma_x_m" => (o.sigma_x, 1e-6),
        "sigma_y_m" => (o.sigma_y, 1e-6),
        _ => return None,
    })
}

#[test]
fn matches_mfeval_on_its_grid() {
    let text = std::fs::read_to_string(format!("{ROOT}/data/reference/mfeval/mfeval_grid.csv"))
        .expect("data/reference/mfeval/mfeval_grid.csv (MFeval outputs) must exist");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let mut tyres: BTreeMap<String, MagicFormula> = BTreeMap::new();
    // (column) -> (worst relative-to-tolerance ratio, worst absolute difference, row)
    let mut worst: BTreeMap<String, (f64, f64, usize)> = BTreeMap::new();
    let mut failures = Vec::new();
    let mut rows = 0;
    let mut skipped = 0;
    for (n, line) in lines.enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        let file = cells[0];
        let use_mode: u32 = cells[1].parse().unwrap();
        let v: Vec<f64> = cells[2..].iter().map(|c| c.parse().unwrap()).collect();
        let tyre = tyres
            .entry(file.to_string())
            .or_insert_with(|| MagicFormula::from_file(Path::new(&tyre_path(file))).unwrap());
        let tyre = tyre
            .clone()
            .with_options(MfOptions::from_use_mode(use_mode).unwrap());
        let input = MfInput {
            fz: v[0],
            kappa: v[1],
            alpha: v[2],
            gamma: v[3],
            phit: v[4],
            vx: v[5],
            p: Some(v[6]),
            omega: (v[7] != 0.0).then_some(v[7]),
        };
        let out = tyre.evaluate(&input);
        rows += 1;
        for (col, reference) in header[10..].iter().zip(&v[8..]) {
            let Some((mine, floor)) = ours(&out, col) else {
                continue;
            };
            // MFeval's Cz is Fz/ρ: where its ρ is infinite (failed secant) it reports 0.
            let rho_ref = v[8 + header[10..].iter().position(|h| *h == "rho_m").unwrap()];
            if !reference.is_finite() || (*col == "cz_Npm" && !rho_ref.is_finite()) {
                skipped += 1;
                assert!(mine.is_finite(), "line {}: {col} must be finite", n + 2);
                continue;
            }
            let tol = floor.max(1e-3 * reference.abs());
            let diff = (mine - reference).abs();
            let ratio = if diff.is_nan() {
                f64::INFINITY
            } else {
                diff / tol
            };
            let e = worst.entry(col.to_string()).or_insert((0.0, 0.0, 0));
            if ratio > e.0 {
                *e = (ratio, diff, n + 2);
            }
            if diff.is_nan() || diff > tol {
                failures.push(format!(
                    "line {} {file} mode {use_mode} {col}: ours {mine}, MFeval {reference}",
                    n + 2
                ));
            }
        }
    }
    println!("rows compared: {rows}; non-finite MFeval values skipped: {skipped}");
    println!(
        "{:<18} {:>14} {:>14} {:>6}",
        "quantity", "max |diff|", "diff/tol", "line"
    );
    for (col, (ratio, diff, line)) in &worst {
        println!("{col:<18} {diff:>14.3e} {ratio:>14.3e} {line:>6}");
    }
    assert_eq!(rows, 4744, "the reference grid is complete");
    assert!(
        failures.is_empty(),
        "{} disagreements, first: {:#?}",
        failures.len(),
        &failures[..failures.len().min(20)]
    );
}
