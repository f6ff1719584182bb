//! `timeseries.csv`: a `time[s]` column, then one column per channel headed `name[unit]`.

use std::path::Path;

use crate::error::SimError;
use crate::output::atomic::write_file;
use crate::recording::Recording;

/// Write `recording` as CSV to `path` (through a temporary file).
pub fn write_csv(recording: &Recording, path: &Path) -> Result<(), SimError> {
    let fail = |e: csv::Error| SimError::Output {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let mut w = csv::Writer::from_writer(Vec::new());
    let header =
        std::iter::once("time[s]".to_string()).chain(recording.channels.iter().map(|c| c.header()));
    w.write_record(header).map_err(fail)?;
    let mut row = Vec::with_capacity(recording.columns.len() + 1);
    for (k, t) in recording.time.iter().enumerate() {
        row.clear();
        row.push(number(*t));
        row.extend(recording.columns.iter().map(|c| number(c[k])));
        w.write_record(&row).map_err(fail)?;
    }
    let bytes = w.into_inner().map_err(|e| SimError::Output {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    write_file(path, &bytes)
}

/// Shortest text that reads back to the same `f64`, in plain or exponent form.
pub fn number(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || (1e-4..1e15).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ringtire_core::Channel;

    #[test]
    fn numbers_round_trip() {
        for v in [0.0, -1.5, 1e-7, 123456.789, 1e300, -2.5e-12, 0.1 + 0.2] {
            assert_eq!(number(v).parse::<f64>().unwrap(), v);
        }
    }

    #[test]
    fn the_header_carries_units() {
        let mut r = Recording::try_new(
            vec![Channel::new("fx", "N"), Channel::new("omega", "rad/s")],
            1,
        )
        .unwrap();
        r.push(0.0, &[1.0, 2.0]);
        // Removed with its content when `dir` is dropped, also when the test panics.
        let dir = tempfile::Builder::new()
            .prefix("ringtire-sim-csv-")
            .tempdir()
            .unwrap();
        let path = dir.path().join("timeseries.csv");
        write_csv(&r, &path).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text, "time[s],fx[N],omega[rad/s]\n0,1,2\n");
    }
}
