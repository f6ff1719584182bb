//! `ringtire mf`: steady-state Magic Formula over a CSV of conditions (`design.md` §1).
//!
//! Input columns (any order, header required): `fz_N,kappa,alpha_rad,gamma_rad,vx_mps`
//! and optional `p_Pa` (default: the file's INFLPRES). Other columns are echoed unchanged.
//! Output: the input columns, then `fx_N,fy_N,mx_Nm,my_Nm,mz_Nm`, then
//! `rl_m,re_m,a_m,b_m,sigma_x_m,sigma_y_m,kxk_N,kya_Npr,t_m,mzr_Nm`. The output is written to
//! a temporary file and renamed, so a failed run leaves no partial file.

use std::fmt::Write as _;
use std::path::Path;

use ringtire_mf::{LimitFlags, MagicFormula, MfInput};

use crate::CliResult;

/// Required input columns, in the order of [`MfInput`]'s fields.
const REQUIRED: [&str; 5] = ["fz_N", "kappa", "alpha_rad", "gamma_rad", "vx_mps"];
/// Columns appended to the input.
const OUTPUT: [&str; 15] = [
    "fx_N",
    "fy_N",
    "mx_Nm",
    "my_Nm",
    "mz_Nm",
    "rl_m",
    "re_m",
    "a_m",
    "b_m",
    "sigma_x_m",
    "sigma_y_m",
    "kxk_N",
    "kya_Npr",
    "t_m",
    "mzr_Nm",
];

pub fn run(tir: &Path, input: &Path, output: &Path) -> CliResult {
    let tyre = MagicFormula::from_file(tir)?;
    for w in tyre.warnings() {
        eprintln!("ringtire: warning: {}: {w}", tir.display());
    }
    let text = std::fs::read_to_string(input)
        .map_err(|e| format!("{}: cannot read: {e}", input.display()))?;
    let (table, flags) = evaluate(&tyre, &text, &input.display().to_string())?;
    write_atomically(output, &table)?;
    for d in flags.descriptions() {
        eprintln!("ringtire: warning: some rows: {d}");
    }
    Ok(())
}

/// Evaluates every row of `text` (a CSV named `origin`); returns the output CSV and the
/// union of the limit flags hit.
fn evaluate(tyre: &MagicFormula, text: &str, origin: &str) -> Result<(String, LimitFlags), String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let Some((_, header)) = lines.next() else {
        return Err(format!(
            "{origin}: empty file: expected a header with {}",
            REQUIRED.join(",")
        ));
    };
    let header = header.trim_start_matches('\u{feff}').trim_end_matches('\r');
    let names: Vec<&str> = header
        .split(',')
        .map(|s| s.trim().trim_matches('"'))
        .collect();
    let find = |name: &str| names.iter().position(|n| *n == name);
    let mut idx = [0usize; 5];
    for (slot, name) in idx.iter_mut().zip(REQUIRED) {
        *slot = find(name).ok_or_else(|| {
            format!(
                "{origin}:1: missing column `{name}` (expected {},[p_Pa])",
                REQUIRED.join(",")
            )
        })?;
    }
    let p_col = find("p_Pa");
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(format!("{origin}:1: column `{n}` appears twice"));
        }
        if OUTPUT.contains(n) {
            return Err(format!(
                "{origin}:1: input column `{n}` clashes with an output column"
            ));
        }
    }
    let mut out = String::new();
    out.push_str(&names.join(","));
    for o in OUTPUT {
        out.push(',');
        out.push_str(o);
    }
    out.push('\n');
    let mut flags = LimitFlags::default();
    for (i, line) in lines {
        let line_no = i + 1;
        let line = line.trim_end_matches('\r');
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if cells.len() != names.len() {
            return Err(format!(
                "{origin}:{line_no}: {} values, expected {} (one per header column)",
                cells.len(),
                names.len()
            ));
        }
        let value = |col: usize| -> Result<f64, String> {
            let cell = cells[col].trim_matches('"');
            cell.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    format!(
                        "{origin}:{line_no}: column `{}`: expected a finite number, found `{cell}`",
                        names[col]
                    )
                })
        };
        let [fz, kappa, alpha, gamma, vx] = [
            value(idx[0])?,
            value(idx[1])?,
            value(idx[2])?,
            value(idx[3])?,
            value(idx[4])?,
        ];
        if fz < 0.0 {
            return Err(format!(
                "{origin}:{line_no}: column `fz_N`: the load must be ≥ 0, found {fz}"
            ));
        }
        let p = match p_col {
            Some(c) => {
                let p = value(c)?;
                if p <= 0.0 {
                    return Err(format!(
                        "{origin}:{line_no}: column `p_Pa`: the pressure must be > 0, found {p}"
                    ));
                }
                Some(p)
            }
            None => None,
        };
        let input = MfInput {
            fz,
            kappa,
            alpha,
            gamma,
            phit: 0.0,
            vx,
            p,
            omega: None,
        };
        let r = tyre.evaluate(&input);
        let f = &r.forces;
        flags = flags.union(f.limits);
        let values = [
            f.fx, f.fy, f.mx, f.my, f.mz, r.rl, r.re, r.a, r.b, r.sigma_x, r.sigma_y, f.kxk, f.kya,
            f.t, f.mzr,
        ];
        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "{origin}:{line_no}: {} is not finite for these conditions",
                OUTPUT[k]
            ));
        }
        out.push_str(&cells.join(","));
        for v in values {
            let _ = write!(out, ",{v}");
        }
        out.push('\n');
    }
    Ok((out, flags))
}

/// Writes `text` to `path` completely or not at all.
fn write_atomically(path: &Path, text: &str) -> Result<(), String> {
    ringtire_core::atomic_file::write_atomically(path, text.as_bytes())
        .map_err(|e| format!("{}: cannot write: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tyre() -> MagicFormula {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../data/tir/TNO_car205_60R15.tir"
        );
        MagicFormula::from_file(Path::new(path)).unwrap()
    }

    /// The values of the first data row of an output CSV.
    fn first_row(out: &str) -> Vec<f64> {
        let line = out.lines().nth(1).unwrap();
        line.split(',').map(|v| v.parse().unwrap()).collect()
    }

    #[test]
    fn columns_follow_the_contract() {
        let (out, _) = evaluate(
            &tyre(),
            "fz_N,kappa,alpha_rad,gamma_rad,vx_mps\n4000,0.05,0.02,0,16.7\n",
            "t.csv",
        )
        .unwrap();
        let header = out.lines().next().unwrap();
        assert_eq!(
            header,
            "fz_N,kappa,alpha_rad,gamma_rad,vx_mps,fx_N,fy_N,mx_Nm,my_Nm,mz_Nm,rl_m,re_m,a_m,b_m,\
             sigma_x_m,sigma_y_m,kxk_N,kya_Npr,t_m,mzr_Nm"
        );
        let row = first_row(&out);
        let f = tyre().forces(&MfInput::new(4000.0, 16.7).with_slip(0.05, 0.02));
        assert_eq!(row[5], f.fx);
        assert_eq!(row[6], f.fy);
        assert_eq!(row[9], f.mz);
    }

    #[test]
    fn optional_pressure_column_is_used() {
        let csv = "p_Pa,fz_N,kappa,alpha_rad,gamma_rad,vx_mps\n260000,4000,0.05,0.02,0,16.7\n";
        let (out, _) = evaluate(&tyre(), csv, "t.csv").unwrap();
        let row = first_row(&out);
        let f = tyre().forces(
            &MfInput::new(4000.0, 16.7)
                .with_slip(0.05, 0.02)
                .with_pressure(260000.0),
        );
        assert_eq!(row[6], f.fx);
    }

    #[test]
    fn errors_name_file_line_and_column() {
        const HEADER: &str = "fz_N,kappa,alpha_rad,gamma_rad,vx_mps\n";
        // (input, what the message must name)
        let cases: [(String, &[&str]); 5] = [
            (
                "fz_N,kappa,alpha_rad,gamma_rad\n".into(),
                &["c.csv:1", "vx_mps"],
            ),
            (format!("{HEADER}4000,x,0,0,10\n"), &["c.csv:2", "kappa"]),
            (format!("{HEADER}4000,NaN,0,0,10\n"), &["kappa"]),
            (format!("{HEADER}-5,0,0,0,10\n"), &["fz_N"]),
            (format!("{HEADER}4000,0,0,10\n"), &["c.csv:2"]),
        ];
        for (input, names) in cases {
            let e = evaluate(&tyre(), &input, "c.csv").unwrap_err();
            assert!(names.iter().all(|n| e.contains(n)), "{input:?}: {e}");
        }
    }

    #[test]
    fn failed_run_leaves_no_output_file() {
        // Removed with its content when `tmp` is dropped, also when the test panics.
        let tmp = tempfile::Builder::new()
            .prefix("ringtire-mf-cli-")
            .tempdir()
            .unwrap();
        let dir = tmp.path();
        let input = dir.join("in.csv");
        let output = dir.join("out.csv");
        std::fs::write(
            &input,
            "fz_N,kappa,alpha_rad,gamma_rad,vx_mps\n4000,0,0,0,10\n4000,bad,0,0,10\n",
        )
        .unwrap();
        let tir = Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../data/tir/TNO_car205_60R15.tir"
        ));
        assert!(run(tir, &input, &output).is_err());
        assert!(!output.exists());
        assert_eq!(
            std::fs::read_dir(dir).unwrap().count(),
            1,
            "no temporary file left"
        );
    }
}
