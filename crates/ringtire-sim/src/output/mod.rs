//! Writers of the result files: atomic folders, CSV, MAT, `summary.json`, `report.html`.

pub mod atomic;
pub mod csv;
pub mod index;
pub mod mat;
pub mod report;
pub mod summary;
