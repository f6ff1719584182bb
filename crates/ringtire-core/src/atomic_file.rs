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

    #[test]
    fn writes_the_whole_file_and_leaves_no_temporary_behind() {
        let dir = std::env::temp_dir().join(format!("ringtire-atomic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("out.csv");
        write_atomically(&path, b"a,b\n1,2\n").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"a,b\n1,2\n");
        assert!(!temporary_sibling(&path).exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_failed_write_leaves_nothing() {
        let path = std::env::temp_dir()
            .join(format!("ringtire-atomic-missing-{}", std::process::id()))
            .join("out.csv");
        assert!(write_atomically(&path, b"x").is_err());
        assert!(!path.exists() && !temporary_sibling(&path).exists());
    }
}
