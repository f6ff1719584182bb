//! Shared test fixtures: the analytic damped-oscillator experiment and the Python oracle.
#![allow(dead_code)]

pub mod oscillator;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// A fresh, empty scratch folder for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ringtire-sim-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Run the Python `script` (a file next to this one, in `tests/`) with `args`, feeding
/// `stdin`; return its standard output. Panics with a clear message if Python or its
/// packages (numpy, scipy from `.ci/requirements.txt`) are missing.
pub fn python(script: &str, args: &[&str], stdin: &str) -> String {
    let python = std::env::var("RINGTIRE_PYTHON").unwrap_or_else(|_| "python3".to_string());
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join(script);
    let mut child = Command::new(&python)
        .arg(&path)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| {
            panic!("oracle missing: cannot start `{python}` ({e}); install Python 3 with `pip install -r .ci/requirements.txt`")
        });
    child
        .stdin
        .take()
        .unwrap()
        .write_all(stdin.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "oracle `{} {}` failed (are numpy and scipy installed? `pip install -r .ci/requirements.txt`):\n{stderr}",
        python,
        path.display()
    );
    String::from_utf8(out.stdout).unwrap()
}
