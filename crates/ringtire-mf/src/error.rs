//! Errors and warnings of the property-file reader.

use std::path::PathBuf;

/// Why a property file could not be read. Every variant names the file (`origin`: its
/// path or the label given to [`crate::MagicFormula::from_tir_str`]) and, where it
/// applies, the 1-based line, column and key.
#[derive(Debug, thiserror::Error)]
pub enum TirError {
    /// The file could not be opened or read.
    #[error("{}: cannot read: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// A line is neither a comment, a `[SECTION]`, a `KEY = value` nor a table row.
    #[error("{origin}:{line}:{column}: {message}")]
    Syntax {
        /// The file.
        origin: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What was expected.
        message: String,
    },
    /// A numeric key whose value is not a finite (Fortran-style) number.
    #[error("{origin}:{line}:{column}: key {key}: expected a number, found `{text}`")]
    BadNumber {
        /// The file.
        origin: String,
        /// 1-based line.
        line: usize,
        /// 1-based column of the value.
        column: usize,
        /// The key.
        key: String,
        /// The text that is not a number.
        text: String,
    },
    /// A quoted string with no closing quote.
    #[error("{origin}:{line}:{column}: key {key}: unterminated quoted string")]
    UnterminatedString {
        /// The file.
        origin: String,
        /// 1-based line.
        line: usize,
        /// 1-based column of the opening quote.
        column: usize,
        /// The key.
        key: String,
    },
    /// A `[UNITS]` entry naming a unit this reader does not know.
    #[error("{origin}:{line}: [UNITS] {key}: unknown unit `{unit}`")]
    UnknownUnit {
        /// The file.
        origin: String,
        /// 1-based line.
        line: usize,
        /// `LENGTH`, `FORCE`, `ANGLE`, `MASS` or `TIME`.
        key: String,
        /// The unit name found.
        unit: String,
    },
    /// `FITTYP` is missing (and cannot be inferred) or not an MF 5.2/6.1/6.2 value.
    #[error("{origin}: [MODEL] FITTYP: {message}")]
    UnsupportedVersion {
        /// The file.
        origin: String,
        /// What was found.
        message: String,
    },
    /// A value the model cannot work with (e.g. a non-positive radius or load).
    #[error("{origin}: {key}: {message}")]
    InvalidValue {
        /// The file.
        origin: String,
        /// `[SECTION] KEY`.
        key: String,
        /// What is wrong.
        message: String,
    },
}

/// A non-fatal finding while reading a property file (unknown section or key, a key in an
/// unexpected section, a duplicate, an inferred version, ...). The model is still usable.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TirWarning {
    /// 1-based line it refers to (0 when it refers to the whole file).
    pub line: usize,
    /// What was found and what was done about it.
    pub message: String,
}

impl std::fmt::Display for TirWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line > 0 {
            write!(f, "line {}: {}", self.line, self.message)
        } else {
            f.write_str(&self.message)
        }
    }
}
