//! All-or-nothing output folders: results are written into a hidden sibling folder and
//! renamed into place only when complete, so an error never leaves a half-written result.

use std::path::{Path, PathBuf};

use crate::error::SimError;

/// A folder being filled; becomes `target` on [`Staging::commit`], vanishes if dropped.
#[derive(Debug)]
pub struct Staging {
    target: PathBuf,
    temp: PathBuf,
    /// Where the previous results wait while the new ones are renamed into place.
    old: PathBuf,
    committed: bool,
}

impl Staging {
    /// Start writing results that will end up in `target` (a folder, or nothing yet).
    pub fn new(target: &Path) -> Result<Self, SimError> {
        if target.exists() && !target.is_dir() {
            return Err(SimError::io(
                target,
                std::io::Error::new(
                    std::io::ErrorKind::NotADirectory,
                    "exists and is not a folder (the results are a folder)",
                ),
            ));
        }
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "results".to_string());
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        std::fs::create_dir_all(&parent).map_err(|e| SimError::io(&parent, e))?;
        let id = std::process::id();
        let temp = parent.join(format!(".{name}.partial-{id}"));
        if temp.exists() {
            std::fs::remove_dir_all(&temp).map_err(|e| SimError::io(&temp, e))?;
        }
        // named by the folder asked for (the hidden sibling is ours, not the user's)
        std::fs::create_dir(&temp).map_err(|e| SimError::io(target, e))?;
        Ok(Self {
            target: target.to_path_buf(),
            temp,
            old: parent.join(format!(".{name}.old-{id}")),
            committed: false,
        })
    }

    /// The folder to write into now.
    pub fn path(&self) -> &Path {
        &self.temp
    }

    /// Replace `target` (if it exists) with the completed folder.
    pub fn commit(mut self) -> Result<PathBuf, SimError> {
        let old = self.old.clone();
        if self.target.exists() {
            std::fs::rename(&self.target, &old).map_err(|e| SimError::io(&self.target, e))?;
        }
        if let Err(e) = std::fs::rename(&self.temp, &self.target) {
            // Put the previous results back before reporting.
            if old.exists() {
                let _ = std::fs::rename(&old, &self.target);
            }
            return Err(SimError::io(&self.target, e));
        }
        self.committed = true;
        if old.exists() {
            std::fs::remove_dir_all(&old).map_err(|e| SimError::io(&old, e))?;
        }
        Ok(self.target.clone())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.temp);
        }
    }
}

/// Write `bytes` to `path` through a temporary file in the same folder and a rename.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), SimError> {
    ringtire_core::atomic_file::write_atomically(path, bytes).map_err(|e| SimError::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh, empty folder `ringtire-sim-atomic-<name>-<random>` under the system's
    /// temporary folder, removed with everything in it when the returned guard is dropped
    /// (also when the test panics).
    fn scratch(name: &str) -> tempfile::TempDir {
        tempfile::Builder::new()
            .prefix(&format!("ringtire-sim-atomic-{name}-"))
            .tempdir()
            .unwrap()
    }

    #[test]
    fn a_dropped_staging_leaves_nothing_and_keeps_old_results() {
        let tmp = scratch("drop");
        let root = tmp.path();
        let target = root.join("out");
        std::fs::create_dir_all(&target).unwrap();
        std::fs::write(target.join("old.txt"), "old").unwrap();
        {
            let s = Staging::new(&target).unwrap();
            std::fs::write(s.path().join("new.txt"), "new").unwrap();
        }
        let names: Vec<_> = std::fs::read_dir(root)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("out")]);
        assert!(target.join("old.txt").exists() && !target.join("new.txt").exists());
    }

    #[test]
    fn a_committed_staging_replaces_the_target() {
        let tmp = scratch("commit");
        let root = tmp.path();
        let target = root.join("out");
        std::fs::create_dir_all(&target).unwrap();
        std::fs::write(target.join("old.txt"), "old").unwrap();
        let s = Staging::new(&target).unwrap();
        std::fs::write(s.path().join("new.txt"), "new").unwrap();
        s.commit().unwrap();
        assert!(target.join("new.txt").exists() && !target.join("old.txt").exists());
        assert_eq!(std::fs::read_dir(root).unwrap().count(), 1);
    }

    #[test]
    fn a_file_in_the_way_is_an_error_and_stays_as_it_was() {
        let tmp = scratch("file");
        let root = tmp.path();
        let target = root.join("out");
        std::fs::write(&target, "a file").unwrap();
        let msg = Staging::new(&target).unwrap_err().to_string();
        assert!(msg.contains("is not a folder"), "{msg}");
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "a file");
        assert_eq!(std::fs::read_dir(root).unwrap().count(), 1);
    }

    /// /proc takes no new folders, not even from root.
    #[cfg(target_os = "linux")]
    #[test]
    fn a_folder_that_cannot_be_made_is_named_as_asked() {
        let msg = Staging::new(Path::new("/proc/ringtire-results"))
            .unwrap_err()
            .to_string();
        assert!(msg.starts_with("/proc/ringtire-results: "), "{msg}");
    }
}
