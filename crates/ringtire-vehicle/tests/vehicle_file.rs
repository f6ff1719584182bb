//! The vehicle file: unknown and missing keys are errors that name the key; bad values
//! name the key; the default file parses.
use ringtire_vehicle::{VehicleError, VehicleFile};

fn default_text() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/vehicles/b_class_hatchback.toml"
    ))
    .unwrap()
}

#[test]
fn the_default_file_parses_and_converts() {
    let p = VehicleFile::from_toml_str(&default_text(), "default")
        .unwrap()
        .to_params()
        .unwrap();
    assert_eq!(p.driveline.gear_ratios.len(), 6);
    // 17:1 on centre (seed).
    let ratio = ringtire_vehicle::steering::overall_ratio(&p.steering);
    assert!((ratio - 17.0).abs() < 0.1, "ratio {ratio}");
}

#[test]
fn an_unknown_key_is_an_error_naming_it() {
    let text = default_text().replace(
        "track_m = 1.48                          # [S2]\nunsprung",
        "track_m = 1.48\ntrack_mm = 1480.0\nunsprung",
    );
    let e = VehicleFile::from_toml_str(&text, "car.toml").unwrap_err();
    assert!(matches!(e, VehicleError::Parse { .. }));
    assert!(
        e.to_string().contains("track_mm") && e.to_string().contains("car.toml"),
        "{e}"
    );
}

#[test]
fn a_missing_key_is_an_error_naming_it() {
    let text = default_text().replace("hydraulic_lag_s = 0.03", "");
    let e = VehicleFile::from_toml_str(&text, "car.toml").unwrap_err();
    assert!(e.to_string().contains("hydraulic_lag_s"), "{e}");
}

#[test]
fn a_bad_value_names_its_key() {
    let text = default_text().replace("mass_kg = 1110.0", "mass_kg = -5.0");
    let e = VehicleFile::from_toml_str(&text, "car.toml")
        .unwrap()
        .to_params()
        .unwrap_err();
    assert!(e.to_string().contains("sprung_mass.mass_kg"), "{e}");
    let text = default_text().replace(
        "travel_mm = [-80.0, -60.0, -40.0, -20.0, 0.0, 20.0, 40.0, 60.0, 80.0]\ncamber_deg = [0.94",
        "travel_mm = [-80.0, -60.0, -40.0, -20.0, 0.0, 20.0, 40.0, 60.0, 60.0]\ncamber_deg = [0.94",
    );
    let e = VehicleFile::from_toml_str(&text, "car.toml")
        .unwrap()
        .to_params()
        .unwrap_err();
    assert!(e.to_string().contains("front.kinematics.camber_deg"), "{e}");
}
