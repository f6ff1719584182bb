//! `ringtire modes | head -1`: a reader that goes away early ends the output quietly (exit
//! status 0), not with a panic on the broken pipe.

use std::process::{Command, Stdio};

#[test]
fn a_closed_stdout_is_not_a_failure() {
    let tir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/tir/TNO_car205_60R15.tir"
    );
    let mut child = Command::new(env!("CARGO_BIN_EXE_ringtire"))
        .args(["modes", "--tir", tir, "--fz-n", "4000", "--speed-kmh", "39"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("ringtire starts");
    drop(child.stdout.take()); // the reader leaves before the modes are printed
    let out = child.wait_with_output().expect("ringtire ends");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "status {:?}: {stderr}", out.status);
    assert!(!stderr.contains("panicked"), "{stderr}");
}
