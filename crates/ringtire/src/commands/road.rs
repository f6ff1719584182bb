//! `ringtire road`: road heights at a CSV of world points.
//!
//! `--crg FILE`: an OpenCRG surface, evaluated as the official library does with its
//! defaults; the points are searched in order with one history, like one OpenCRG contact
//! point. Output `x_m,y_m,z_m,u_m,v_m`; where the library gives no height (border mode 0,
//! NaN cells kept) the z field is left empty and a warning counts them (as any u or v
//! that is not a number).
//! `--road FILE.toml`: any road description. Output `x_m,y_m,z_m`.

use std::path::Path;

use ringtire_road::crg::CrgHistory;
use ringtire_road::table::{format_number, read_points, write_atomic};
use ringtire_road::{CrgRoad, Road, RoadConfig};

use crate::CliResult;

/// The number, or an empty field where it is not finite (no NaN in an output file).
fn finite_or_empty(x: f64) -> String {
    if x.is_finite() {
        format_number(x)
    } else {
        String::new()
    }
}

pub fn run(crg: Option<&Path>, road: Option<&Path>, input: &Path, output: &Path) -> CliResult {
    let points = read_points(input)?;
    match (crg, road) {
        (Some(file), None) => {
            let surface = CrgRoad::from_file(file)?;
            let mut history = CrgHistory::default();
            let mut missing = 0;
            let rows: Vec<Vec<String>> = points
                .iter()
                .map(|&(x, y)| {
                    let (u, v) = surface.xy_to_uv_tracked(x, y, &mut history);
                    let z = surface.uv_to_z(u, v);
                    if !z.is_finite() {
                        missing += 1;
                    }
                    vec![
                        format_number(x),
                        format_number(y),
                        finite_or_empty(z),
                        finite_or_empty(u),
                        finite_or_empty(v),
                    ]
                })
                .collect();
            write_atomic(output, &["x_m", "y_m", "z_m", "u_m", "v_m"], &rows)?;
            if missing > 0 {
                eprintln!(
                    "ringtire: warning: {missing} points have no height in {} (z_m left empty)",
                    file.display()
                );
            }
            Ok(())
        }
        (None, Some(file)) => {
            let surface = RoadConfig::load(file)?;
            let rows: Vec<Vec<String>> = points
                .iter()
                .map(|&(x, y)| {
                    vec![
                        format_number(x),
                        format_number(y),
                        format_number(surface.height(x, y)),
                    ]
                })
                .collect();
            write_atomic(output, &["x_m", "y_m", "z_m"], &rows)?;
            Ok(())
        }
        _ => Err("give exactly one of --crg FILE or --road FILE.toml".into()),
    }
}
