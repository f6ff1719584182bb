//! The previewing lane-change driver on the full vehicle: the seed's lane change (3.5 m
//! over 35 m at 80 km/h, preview 0.5 s; `scenarios/lane_change_80kph.toml`) with the
//! steady-state MF tires on a flat road.
mod common;
use common::*;
use ringtire_control::LaneChange;
use ringtire_vehicle::linear::driver_model;
use ringtire_vehicle::{Maneuver, ManeuverConfig};

const MANEUVER: &str = r#"
steering = { kind = "lane_change", start_m = 60.0, length_m = 35.0, offset_m = 3.5, preview_s = 0.5 }
brake = { kind = "none" }
speed = { kind = "hold" }
controller_period_s = 0.01
stop_when_stopped = false
"#;

/// The car ends in the new lane (within 5 cm) and stays within 0.25 m of the path on the
/// way, overshoot included: a 1.7 m wide car in a 3.5 m lane has 0.9 m either side, and a
/// previewing driver cuts the corners, so the error is not zero. (The pure-pursuit driver
/// this one replaced overshot by 0.75 m here.)
#[test]
fn the_full_vehicle_changes_lane_on_the_path() {
    let mut v = vehicle_at(mf_tire(), 80.0 / 3.6);
    let config = ManeuverConfig::from_toml_str(MANEUVER, "test").unwrap();
    let mut driver = Maneuver::new(&config, &driver_model(&v, &flat()), &v.measurements()).unwrap();
    let path = LaneChange {
        start: 60.0,
        length: 35.0,
        offset: 3.5,
    };
    let (i_x, i_y) = (channel(&v, "x"), channel(&v, "y"));
    let mut s = vec![0.0; v.channels().len()];
    let (mut max_err, mut max_y, mut last_y): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for _ in 0..(8.0 / 0.005) as usize {
        let c = driver.controls(&v.measurements());
        v.step(0.005, &c, &flat()).expect("finite run");
        v.sample(&mut s);
        max_err = max_err.max((s[i_y] - path.y(s[i_x])).abs());
        max_y = max_y.max(s[i_y]);
        last_y = s[i_y];
    }
    println!("lane change: path error {max_err:.3} m, max y {max_y:.3} m, end {last_y:.3} m");
    assert!((last_y - 3.5).abs() < 0.05, "ends at y = {last_y}");
    assert!(max_y < 3.5 + 0.25, "overshoot to {max_y}");
    assert!(max_err < 0.25, "path error {max_err} m");
}
