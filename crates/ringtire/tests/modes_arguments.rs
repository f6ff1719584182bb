//! `ringtire modes` with a negative number: the load is refused with the tool's own
//! message, and a negative speed (rolling backwards) is a speed like any other, not an
//! unknown option `-3`; a rigid-ring override out of range names the files.

use std::process::Command;

fn modes(fz_n: &str, speed_kmh: &str) -> std::process::Output {
    let tir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/tir/TNO_car205_60R15.tir"
    );
    Command::new(env!("CARGO_BIN_EXE_ringtire"))
        .args([
            "modes",
            "--tir",
            tir,
            "--fz-n",
            fz_n,
            "--speed-kmh",
            speed_kmh,
        ])
        .output()
        .expect("ringtire runs")
}

#[test]
fn a_negative_load_is_refused_by_name() {
    let out = modes("-10", "39");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("fz_n: load must be positive, got -10"),
        "{stderr}"
    );
}

#[test]
fn a_negative_speed_rolls_backwards() {
    let out = modes("4000", "-39");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("in_phase_rotation"), "{stdout}");
}

#[test]
fn an_override_out_of_range_names_the_files() {
    let dir = tempfile::tempdir().unwrap();
    let ring = dir.path().join("ring.toml");
    std::fs::write(&ring, "freq_lat_hz = -41.47\n").unwrap();
    let tir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/tir/TNO_car205_60R15.tir"
    );
    let out = Command::new(env!("CARGO_BIN_EXE_ringtire"))
        .args(["modes", "--tir", tir, "--ring"])
        .arg(&ring)
        .output()
        .expect("ringtire runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    let expected = format!(
        "TNO_car205_60R15.tir with {}: rigid-ring parameter `freq_lat_hz` must be positive",
        ring.display()
    );
    assert!(stderr.contains(&expected), "{stderr}");
}
