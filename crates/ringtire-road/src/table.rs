//! Tables of points for `ringtire road`: reading `x_m,y_m` CSV files and writing result
//! tables atomically (a temporary file renamed into place, so no partial output remains).

use std::path::Path;

use crate::RoadError;

/// Reads the `x_m` and `y_m` columns of a CSV file (other columns are ignored).
pub fn read_points(path: &Path) -> Result<Vec<(f64, f64)>, RoadError> {
    Ok(read_columns(path, ["x_m", "y_m"])?
        .into_iter()
        .map(|(_, [x, y])| (x, y))
        .collect())
}

/// Reads the named columns of a CSV file (found by name in its header; other columns are
/// ignored; `#` starts a comment line), each value a finite number: rows as (line, values).
/// Errors name the file and line.
pub fn read_columns<const N: usize>(
    path: &Path,
    names: [&str; N],
) -> Result<Vec<(usize, [f64; N])>, RoadError> {
    let data = |line: usize, message: String| RoadError::Data {
        path: path.to_path_buf(),
        line,
        message,
    };
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_path(path)
        .map_err(|e| data(0, e.to_string()))?;
    let header = reader
        .headers()
        .map_err(|e| data(1, e.to_string()))?
        .clone();
    let mut index = [0; N];
    for (i, name) in index.iter_mut().zip(names) {
        *i = header.iter().position(|h| h == name).ok_or_else(|| {
            data(
                1,
                format!(
                    "needs a column `{name}` (header: `{}`)",
                    header.iter().collect::<Vec<_>>().join(",")
                ),
            )
        })?;
    }
    let mut rows = Vec::new();
    for record in reader.records() {
        let record = record
            .map_err(|e| data(e.position().map_or(0, |p| p.line() as usize), e.to_string()))?;
        let line = record.position().map_or(0, |p| p.line() as usize);
        let mut values = [0.0; N];
        for ((v, &i), name) in values.iter_mut().zip(&index).zip(names) {
            let field = record.get(i).unwrap_or("");
            *v = field
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    data(
                        line,
                        format!("`{name}` must be a finite number, got `{field}`"),
                    )
                })?;
        }
        rows.push((line, values));
    }
    Ok(rows)
}

/// Writes `header` and `rows` (already formatted fields) as CSV to `path`, atomically.
pub fn write_atomic(path: &Path, header: &[&str], rows: &[Vec<String>]) -> Result<(), RoadError> {
    let mut text = header.join(",");
    text.push('\n');
    for row in rows {
        text.push_str(&row.join(","));
        text.push('\n');
    }
    ringtire_core::atomic_file::write_atomically(path, text.as_bytes()).map_err(|source| {
        RoadError::Io {
            path: path.to_path_buf(),
            source,
        }
    })
}

/// A number in the shortest form that reads back to the same f64.
pub fn format_number(v: f64) -> String {
    format!("{v:?}")
}
