//! Shared test fixtures: the analytic damped-oscillator experiment and the Python oracle.
#![allow(dead_code)]

pub mod oscillator;

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};

/// A fresh, empty scratch folder `ringtire-sim-test-<name>-<random>` for one test, under the
/// system's temporary folder; it is removed with everything in it when the returned guard is
/// dropped (also when the test panics), so a test holds it for its whole body.
pub fn scratch(name: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("ringtire-sim-test-{name}-"))
        .tempdir()
        .unwrap()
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
