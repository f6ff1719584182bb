//! Bad `[maneuver]` input is an error naming its key, before any step: a ramp or a
//! schedule that would be clamped, a sine that never starts, a NaN that would reach the
//! steering.
mod common;
use common::*;
use ringtire_vehicle::linear::driver_model;
use ringtire_vehicle::{Maneuver, ManeuverConfig};

/// The maneuver with `steering` and `brake` (TOML inline tables), or its error message.
fn build(steering: &str, brake: &str) -> Result<(), String> {
    let text = format!(
        "steering = {steering}\nbrake = {brake}\nspeed = {{ kind = \"hold\" }}\n\
         controller_period_s = 0.01\nstop_when_stopped = false\n"
    );
    let v = vehicle_at(mf_tire(), 80.0 / 3.6);
    let config = ManeuverConfig::from_toml_str(&text, "test").map_err(|e| e.to_string())?;
    Maneuver::new(&config, &driver_model(&v, &flat()), &v.measurements())
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[test]
fn each_bad_value_is_an_error_naming_its_key() {
    let none = r#"{ kind = "none" }"#;
    let brake = |start: &str, ramp: &str| {
        format!(r#"{{ kind = "step", start_s = {start}, ramp_s = {ramp}, pressure_bar = 100.0 }}"#)
    };
    let sine = |amplitude: &str, frequency: &str, cycles: &str| {
        format!(
            r#"{{ kind = "sine", start_s = 0.5, amplitude_deg = {amplitude}, frequency_hz = {frequency}, cycles = {cycles} }}"#
        )
    };
    let lane = |length: &str, offset: &str, preview: &str| {
        format!(
            r#"{{ kind = "lane_change", start_m = 10.0, length_m = {length}, offset_m = {offset}, preview_s = {preview} }}"#
        )
    };
    let cases = [
        (
            none.to_string(),
            brake("0.5", "-1.0"),
            "maneuver.brake.ramp_s",
        ),
        (
            none.to_string(),
            brake("0.5", "nan"),
            "maneuver.brake.ramp_s",
        ),
        (
            none.to_string(),
            brake("nan", "0.1"),
            "maneuver.brake.start_s",
        ),
        (
            r#"{ kind = "step", start_s = 0.5, ramp_s = -0.1, angle_deg = 10.0 }"#.into(),
            none.into(),
            "maneuver.steering.ramp_s",
        ),
        (
            sine("nan", "1.0", "1.0"),
            none.into(),
            "maneuver.steering.amplitude_deg",
        ),
        (
            sine("90.0", "-1.0", "1.0"),
            none.into(),
            "maneuver.steering.frequency_hz",
        ),
        (
            sine("90.0", "1.0", "0.0"),
            none.into(),
            "maneuver.steering.cycles",
        ),
        (
            lane("0.0", "3.5", "0.5"),
            none.into(),
            "maneuver.steering.length_m",
        ),
        (
            lane("35.0", "nan", "0.5"),
            none.into(),
            "maneuver.steering.offset_m",
        ),
        (
            lane("35.0", "3.5", "0.0"),
            none.into(),
            "maneuver.steering.preview_s",
        ),
        (
            r#"{ kind = "circle", radius_m = 40.0, preview_s = nan }"#.into(),
            none.into(),
            "maneuver.steering.preview_s",
        ),
    ];
    for (steering, brake, key) in cases {
        let message = build(&steering, &brake).expect_err(key);
        assert!(message.contains(key), "{steering} {brake}: {message}");
    }
    // the valid neighbours build
    build(&sine("90.0", "1.0", "1.0"), &brake("0.5", "0.0")).unwrap();
    build(&lane("35.0", "3.5", "0.5"), none).unwrap();
}
