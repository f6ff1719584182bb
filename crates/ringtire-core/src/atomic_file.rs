//! Output files that are either complete or absent: written to a temporary file in the
//! same folder, then renamed into place (a rename within one file system is atomic), so a
//! failed run leaves no partial file behind.

use std::path::{Path, PathBuf};

/// Write `bytes` to `path` through a temporary sibling file and a rename. On error the
/// temporary file is removed and `path` is left as it was.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let temp = temporary_sibling(path);
    let result = std::fs::write(&temp, bytes).and_then(|()| std::fs::rename(&temp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&temp);
    }
    result
}

/// `dir/.name.tmp<pid>` next to `dir/name`.
fn temporary_sibling(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.tmp{}", std::process::id()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh, empty folder under the system's temporary folder, removed with everything
    /// in it when the returned guard is dropped (also when the test panics).
    fn scratch() -> tempfile::TempDir {
        tempfile::Builder::new()
            .prefix("ringtire-atomic-")
            .tempdir()
            .unwrap()
    }

    #[test]
    fn writes_the_whole_file_and_leaves_no_temporary_behind() {
        let dir = scratch();
        let path = dir.path().join("out.csv");
        write_atomically(&path, b"a,b\n1,2\n").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"a,b\n1,2\n");
        assert!(!temporary_sibling(&path).exists());
    }

    #[test]
    fn a_failed_write_leaves_nothing() {
        // `missing` is never created, so the write into it fails.
        let dir = scratch();
        let path = dir.path().join("missing").join("out.csv");
        assert!(write_atomically(&path, b"x").is_err());
        assert!(!path.exists() && !temporary_sibling(&path).exists());
    }
}
