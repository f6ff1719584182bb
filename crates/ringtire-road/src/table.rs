//! Tables of points for `ringtire road`: reading `x_m,y_m` CSV files and writing result
//! tables atomically (a temporary file renamed into place, so no partial output remains).

use std::io::Write;
use std::path::Path;

use crate::RoadError;

/// Reads the `x_m` and `y_m` columns of a CSV file (other columns are ignored).
pub fn read_points(path: &Path) -> Result<Vec<(f64, f64)>, RoadError> {
    let data = |line: usize, message: String| RoadError::Data {
        path: path.to_path_buf(),
        line,
        message,
    };
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_path(path)
        .map_err(|e| data(0, e.to_string()))?;
    let header = reader
        .headers()
        .map_err(|e| data(1, e.to_string()))?
        .clone();
    let column = |name: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| {
            data(
                1,
                format!(
                    "needs a column `{name}` (header: `{}`)",
                    header.iter().collect::<Vec<_>>().join(",")
                ),
            )
        })
    };
    let (ix, iy) = (column("x_m")?, column("y_m")?);
    let mut points = Vec::new();
    for record in reader.records() {
        let record = record
            .map_err(|e| data(e.position().map_or(0, |p| p.line() as usize), e.to_string()))?;
        let line = record.position().map_or(0, |p| p.line() as usize);
        let value = |i: usize, name: &str| {
            let field = record.get(i).unwrap_or("");
            field
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    data(
                        line,
                        format!("`{name}` must be a finite number, got `{field}`"),
                    )
                })
        };
        points.push((value(ix, "x_m")?, value(iy, "y_m")?));
    }
    Ok(points)
}

/// Writes `header` and `rows` (already formatted fields) as CSV to `path`, atomically.
pub fn write_atomic(path: &Path, header: &[&str], rows: &[Vec<String>]) -> Result<(), RoadError> {
    let io = |source| RoadError::Io {
        path: path.to_path_buf(),
        source,
    };
    let file_name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{file_name}.tmp{}", std::process::id()));
    let result = (|| {
        let mut out = std::io::BufWriter::new(std::fs::File::create(&tmp)?);
        writeln!(out, "{}", header.join(","))?;
        for row in rows {
            writeln!(out, "{}", row.join(","))?;
        }
        out.into_inner().map_err(|e| e.into_error())?.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(io)
}

/// A number in the shortest form that reads back to the same f64.
pub fn format_number(v: f64) -> String {
    format!("{v:?}")
}
