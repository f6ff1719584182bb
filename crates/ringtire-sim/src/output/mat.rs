//! `timeseries.mat` (MATLAB level-5 / v7, compressed) through `matrw`.
//!
//! Variables: `time` (N×1, s); one N×1 column per channel, named after the channel with
//! every character that MATLAB does not allow in a name replaced by `_` (`delta.fx` →
//! `delta_fx`); `names` and `units`, 1×M cell arrays of the original channel names and their
//! units, in the same order as the columns of `timeseries.csv` after `time`.

use std::collections::HashSet;
use std::path::Path;

use matrw::{MatFile, MatVariable, MatlabType, NumericArray, save_matfile_v7};

use crate::error::SimError;
use crate::recording::Recording;

/// Longest MATLAB variable name.
const MAX_NAME: usize = 63;
/// Names the file uses for its own variables.
const RESERVED: [&str; 3] = ["time", "names", "units"];

/// Write `recording` to `path` as a MAT file.
pub fn write_mat(recording: &Recording, path: &Path) -> Result<(), SimError> {
    let fail = |message: String| SimError::Output {
        path: path.to_path_buf(),
        message,
    };
    let mut mat = MatFile::new();
    mat.insert("time", column(&recording.time).map_err(&fail)?);
    let mut used: HashSet<String> = RESERVED.iter().map(|s| s.to_string()).collect();
    for (channel, values) in recording.channels.iter().zip(&recording.columns) {
        let name = unique(matlab_name(&channel.name), &mut used);
        mat.insert(&name, column(values).map_err(&fail)?);
    }
    let cell = |items: Vec<MatVariable>| MatVariable::from(items);
    mat.insert(
        "names",
        cell(
            recording
                .channels
                .iter()
                .map(|c| MatVariable::from(c.name.as_str()))
                .collect(),
        ),
    );
    mat.insert(
        "units",
        cell(
            recording
                .channels
                .iter()
                .map(|c| MatVariable::from(c.unit))
                .collect(),
        ),
    );
    let text = path
        .to_str()
        .ok_or_else(|| fail("path is not valid UTF-8".to_string()))?;
    save_matfile_v7(text, mat, true).map_err(|e| fail(e.to_string()))?;
    // matrw does not report write failures: check the file reads back.
    matrw::load_matfile(text)
        .map(|_| ())
        .map_err(|e| fail(format!("written file does not read back: {e}")))
}

/// An N×1 double column.
fn column(values: &[f64]) -> Result<MatVariable, String> {
    NumericArray::new(
        vec![values.len(), 1],
        MatlabType::from(values.to_vec()),
        None,
    )
    .map(MatVariable::NumericArray)
    .map_err(|e| e.to_string())
}

/// A valid MATLAB identifier for `name`.
pub fn matlab_name(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if !s.starts_with(|c: char| c.is_ascii_alphabetic()) {
        s.insert(0, 'x');
    }
    s.truncate(MAX_NAME);
    s
}

/// `name`, or `name_2`, `name_3`, … if taken; records the result as taken.
fn unique(name: String, used: &mut HashSet<String>) -> String {
    let mut candidate = name.clone();
    let mut k = 2;
    while used.contains(&candidate) {
        let suffix = format!("_{k}");
        let keep = MAX_NAME - suffix.len();
        candidate = format!("{}{suffix}", &name[..name.len().min(keep)]);
        k += 1;
    }
    used.insert(candidate.clone());
    candidate
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_valid_and_unique() {
        assert_eq!(matlab_name("delta.fx"), "delta_fx");
        assert_eq!(matlab_name("3d"), "x3d");
        let mut used: HashSet<String> = RESERVED.iter().map(|s| s.to_string()).collect();
        assert_eq!(unique("time".into(), &mut used), "time_2");
        assert_eq!(unique("a_b".into(), &mut used), "a_b");
        assert_eq!(unique("a_b".into(), &mut used), "a_b_2");
    }
}
