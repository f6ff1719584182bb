//! `run_scenario` on the real models: the fixed-axle rig (rigid ring, 3D enveloping, over a
//! cleat, with a smooth baseline), the vehicle (the project's straight-line brake tests, the
//! seed's emergency stop on several road realisations) and every shipped scenario.

mod common;

use std::path::Path;

use common::scratch;
use ringtire_sim::run_scenario;

/// The repository root (two levels above this crate).
fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// The text of the shipped scenario `scenarios/<name>.toml` with its data paths made
/// absolute (so it can be written and run from any folder).
fn shipped(name: &str) -> String {
    std::fs::read_to_string(root().join(format!("scenarios/{name}.toml")))
        .unwrap()
        .replace("../data/", &format!("{}/data/", root().display()))
}

fn rig_scenario(extra_rig: &str) -> String {
    let tir = root().join("data/tir/TNO_car205_60R15.tir");
    format!(
        r#"
[scenario]
name = "rig_cleat"
kind = "rig"
duration_s = 0.3
step_s = 0.0002
output_rate_hz = 1000.0

[tire]
tir = "{}"
model = "rigid_ring"
enveloping = true

[road]
kind = "cleat"
height_m = 0.010
length_m = 0.020
x_m = 1.5
angle_deg = 43.5

[rig]
speed_kmh = 39.0
fz_n = 4000.0
{extra_rig}

[analysis]
psd_channels = ["delta.fx"]
psd_segment_s = 0.2
baseline = "smooth"
delta_channels = ["fx", "fy", "fz"]
"#,
        tir.display()
    )
}

/// The `timeseries.csv` of the run in `out`: the column index of a header (`name[unit]`)
/// and the rows.
fn timeseries(out: &Path) -> (impl Fn(&str) -> usize + use<>, Vec<Vec<f64>>) {
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let header: Vec<String> = csv
        .lines()
        .next()
        .unwrap()
        .split(',')
        .map(String::from)
        .collect();
    let rows = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let col = move |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no {name} in {header:?}"))
    };
    (col, rows)
}

/// Run the scenario `text` written to `<dir>/<file>`: it must fail without leaving an
/// output folder; its message is returned.
fn error_of(dir: &Path, file: &str, text: &str) -> String {
    let path = dir.join(file);
    std::fs::write(&path, text).unwrap();
    let out = dir.join("out");
    let msg = run_scenario(&path, &out).unwrap_err().to_string();
    assert!(!out.exists(), "{file}: partial output left");
    msg
}

#[test]
fn the_rig_rolls_over_an_enveloped_cleat() {
    let tmp = scratch("rig");
    let dir = tmp.path();
    let file = dir.join("rig.toml");
    std::fs::write(&file, rig_scenario("")).unwrap();
    let summary = run_scenario(&file, &dir.join("out")).unwrap();
    assert_eq!(summary.steps, 1500);
    assert!(summary.warnings.is_empty(), "{:?}", summary.warnings);

    let (col, rows) = timeseries(&dir.join("out"));
    let (t, w, dfx, fz) = (
        col("time[s]"),
        col("road.height[m]"),
        col("delta.fx[N]"),
        col("fz[N]"),
    );
    // The cleat is met at x = 1.5 m (t ≈ 0.14 s at 10.8 m/s); the cams see it a little
    // earlier (their reach), never before 0.08 s.
    for r in rows.iter().filter(|r| r[t] < 0.08) {
        assert_eq!(
            r[w], 0.0,
            "effective height before the cleat at t = {}",
            r[t]
        );
        assert_eq!(r[dfx], 0.0, "delta.fx before the cleat at t = {}", r[t]);
    }
    // Enveloping: the effective height rises, but less than the 10 mm cleat.
    let w_max = rows.iter().map(|r| r[w]).fold(0.0, f64::max);
    assert!(
        w_max > 0.001 && w_max < 0.010,
        "effective height peak {w_max}"
    );
    // The static load is carried on the smooth part.
    assert!(
        (rows[50][fz].abs() - 4000.0).abs() < 40.0,
        "fz {}",
        rows[50][fz]
    );
    let p2p = summary.metrics["peak_to_peak"]["delta.fx"]
        .as_f64()
        .unwrap();
    assert!(p2p > 100.0, "the cleat excites fx: {p2p} N");
}

/// The seed's oblique-cleat validation (Figs. 7–8) as shipped: every rigid-ring mode the
/// seed names is a PSD peak within 10 % of the seed's frequency (the tolerance of the
/// issue's modal check) in the channel that carries it, and ΔFx is about four times ΔFy
/// ("the former is four times higher": 3.5–4.5 accepted).
#[test]
fn the_oblique_cleat_scenario_shows_the_seeds_modes_as_psd_peaks() {
    let tmp = scratch("oblique");
    let dir = tmp.path();
    let summary = run_scenario(
        &root().join("scenarios/oblique_cleat_39kph.toml"),
        &dir.join("out"),
    )
    .unwrap();
    let peaks = |channel: &str| -> Vec<f64> {
        summary.metrics["psd_peaks_hz"][channel]
            .as_array()
            .unwrap_or_else(|| panic!("no peaks for {channel}"))
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    for (mode, seed_hz, channel) in [
        ("in-phase rotation", 35.0, "delta.fx"),
        ("in-phase rotation", 35.0, "delta.omega"),
        ("camber", 43.0, "delta.fy"),
        ("camber", 43.0, "delta.mode.camber"),
        ("yaw", 51.0, "delta.mode.yaw"),
        ("vertical", 78.0, "delta.fz"),
        ("anti-phase rotation", 86.0, "delta.omega"),
    ] {
        let found = peaks(channel);
        assert!(
            found.iter().any(|f| (f / seed_hz - 1.0).abs() < 0.10),
            "{mode} ({seed_hz} Hz) not among the {channel} peaks {found:?}"
        );
    }
    let ratio = summary.metrics["delta_fx_over_delta_fy_p2p"]
        .as_f64()
        .unwrap();
    assert!((3.5..4.5).contains(&ratio), "ΔFx/ΔFy = {ratio}");
}

#[test]
fn modal_coordinates_need_the_rigid_ring() {
    let text = rig_scenario("").replace(
        "model = \"rigid_ring\"",
        "model = \"mf_relaxed\"\nmodal_coordinates = true",
    );
    let tmp = scratch("modalkey");
    let msg = error_of(tmp.path(), "rig.toml", &text);
    assert!(msg.contains("tire.modal_coordinates"), "{msg}");
}

#[test]
fn a_diverging_rig_run_is_an_error_that_names_the_step() {
    // 10 ms is five times the flat rig's recommended 1.9 ms: the belt and slip states
    // outrun RK4 within a few steps (until session 10 the rig reset itself to rest and
    // the run ended "ok" with a warning)
    let text = rig_scenario("").replace(
        "step_s = 0.0002\noutput_rate_hz = 1000.0",
        "step_s = 0.01\noutput_rate_hz = 100.0",
    );
    let tmp = scratch("diverge");
    let msg = error_of(tmp.path(), "rig.toml", &text);
    assert!(
        msg.contains("the integration diverged; a step shorter than 0.01 s helps"),
        "{msg}"
    );
}

#[test]
fn an_unknown_rig_key_names_the_file_line_and_key() {
    let tmp = scratch("rigkey");
    let msg = error_of(tmp.path(), "rig.toml", &rig_scenario("speed_kph = 3.0"));
    assert!(
        msg.contains("rig.toml:24:1: in [rig]: unknown field `speed_kph`"),
        "{msg}"
    );
}

#[test]
fn the_straight_brake_scenario_stops_and_reports_its_distance() {
    let tmp = scratch("brake");
    let dir = tmp.path();
    let summary = run_scenario(
        &root().join("scenarios/straight_brake.toml"),
        &dir.join("out"),
    )
    .unwrap();
    assert!(
        summary.simulated_s < 8.0,
        "the run ends when the car is at rest"
    );
    let d = summary.metrics["braking_distance_m"].as_f64().unwrap();
    let v0: f64 = summary.metrics["brake_onset_speed_kmh"].as_f64().unwrap() / 3.6;
    // Bounded by friction: between μ = 1.5 and μ = 0.5 stops (v²/(2 μ g)).
    assert!(
        d > v0 * v0 / (2.0 * 1.5 * 9.81) && d < v0 * v0 / (2.0 * 0.5 * 9.81),
        "{d} m from {v0} m/s"
    );
    let a = summary.metrics["mean_deceleration_mps2"].as_f64().unwrap();
    assert!(
        (v0 * v0 / (2.0 * d) / a - 1.0).abs() < 0.35,
        "mean deceleration {a} vs distance {d}"
    );
    assert!(dir.join("out/report.html").exists());
}

/// The shipped ABS stop (`scenarios/straight_brake_abs.toml`) is at least 10 % shorter
/// than the same stop with locked wheels (`straight_brake.toml`; the tire's peak friction
/// is 1.4 times its sliding friction), and a bad ABS value is an error naming its key.
#[test]
fn the_abs_scenario_stops_shorter_than_the_locked_wheel_scenario() {
    let tmp = scratch("abs");
    let dir = tmp.path();
    let distance = |name: &str| {
        let s = run_scenario(
            &root().join(format!("scenarios/{name}.toml")),
            &dir.join(name),
        )
        .unwrap();
        s.metrics["braking_distance_m"].as_f64().unwrap()
    };
    let (locked, abs) = (distance("straight_brake"), distance("straight_brake_abs"));
    println!("locked {locked:.2} m, ABS {abs:.2} m");
    assert!(abs < 0.9 * locked, "ABS {abs} m against locked {locked} m");

    let text = shipped("straight_brake_abs").replace("abs = {}", "abs = { dump_slip = 1.5 }");
    let msg = error_of(dir, "bad_abs.toml", &text);
    assert!(msg.contains("maneuver.abs.dump_slip"), "{msg}");
}

/// The seed's finding for its emergency steer-and-brake maneuver, that the ABS stop is
/// longer on the rough road than on the smooth one (seed "Emergency Steering and Braking
/// Maneuver": +0.8 m), holds on four other realisations of the bad-asphalt road, not only
/// on the shipped scenario's seed 2016 (there +2.0 m; seeds 1–12 give +1.6 to +2.9 m,
/// `docs/vehicle.md`).
#[test]
fn the_emergency_stop_is_longer_on_every_rough_road_realisation() {
    let tmp = scratch("emergency");
    let dir = tmp.path();
    let text = shipped("emergency_steer_brake_65kph");
    assert!(text.contains("seed = 2016"));
    for seed in 1..=4 {
        let path = dir.join(format!("seed{seed}.toml"));
        std::fs::write(
            &path,
            text.replace("seed = 2016", &format!("seed = {seed}")),
        )
        .unwrap();
        let s = run_scenario(&path, &dir.join(format!("out{seed}"))).unwrap();
        let rough = s.metrics["braking_distance_m"].as_f64().unwrap();
        let longer = s.metrics["delta_braking_distance_m"].as_f64().unwrap();
        println!("seed {seed}: {rough:.2} m, {longer:+.2} m against the smooth road");
        assert!(longer > 0.0, "seed {seed}: {longer} m");
    }
}

/// A negative or non-finite brake pressure is an error naming its key (the brakes would
/// otherwise clamp it to no braking without a word); so is a negative target speed (the
/// controller would stop the car and hold it).
#[test]
fn a_negative_brake_pressure_is_an_error() {
    let tmp = scratch("negbrake");
    let dir = tmp.path();
    let text = shipped("straight_brake");
    assert!(text.contains("pressure_bar = 150.0"));
    for bad in ["-150.0", "nan"] {
        let msg = error_of(
            dir,
            "neg.toml",
            &text.replace("pressure_bar = 150.0", &format!("pressure_bar = {bad}")),
        );
        assert!(msg.contains("maneuver.brake.pressure_bar"), "{msg}");
    }
    // nor can the speed controller drive backwards: the gearbox has no reverse
    let msg = error_of(
        dir,
        "reverse.toml",
        &text.replace(
            "speed = { kind = \"hold\" }",
            "speed = { kind = \"target\", speed_kmh = -5.0 }",
        ),
    );
    assert!(msg.contains("maneuver.speed.speed_kmh"), "{msg}");
}

/// An unknown key in a table whose fields depend on its `kind` (the road) names that
/// table, not the one before it.
#[test]
fn an_unknown_road_key_names_the_road_table() {
    let text = rig_scenario("").replace("angle_deg = 43.5", "angle_deg = 43.5\nbogus = 1");
    let tmp = scratch("roadkey");
    let msg = error_of(tmp.path(), "rig.toml", &text);
    assert!(msg.contains("in [road]") && msg.contains("bogus"), "{msg}");
}

/// A cleat higher than the .tir's ELLIPS_MAX_STEP (0.025 m) runs, with a warning that the
/// enveloping model is outside its range; the seed's 10 mm cleat gives none.
#[test]
fn a_cleat_above_the_cams_range_warns() {
    let tmp = scratch("highcleat");
    let dir = tmp.path();
    let warned = |height: &str| {
        let path = dir.join("rig.toml");
        let text = rig_scenario("").replace("height_m = 0.010", height);
        std::fs::write(&path, text).unwrap();
        let out = dir.join(format!("out{height}"));
        let summary = run_scenario(&path, &out).unwrap();
        summary
            .warnings
            .iter()
            .any(|w| w.contains("ELLIPS_MAX_STEP = 0.025 m"))
    };
    assert!(warned("height_m = 0.030"));
    assert!(!warned("height_m = 0.010"));
}

/// A run too long to record (1e7 s at 1 kHz: 1e10 samples of every channel) is an error
/// before it starts, not an abort of the allocator.
#[test]
fn a_recording_too_large_to_hold_is_an_error() {
    let text = shipped("straight_brake").replace("duration_s = 8.0", "duration_s = 1e7");
    let tmp = scratch("huge");
    let msg = error_of(tmp.path(), "huge.toml", &text);
    assert!(
        msg.contains("cannot hold the recording") && msg.contains("duration_s"),
        "{msg}"
    );
}

/// Every scenario shipped in `scenarios/` (what `ringtire paper` runs) runs to its end
/// without an error and without a non-finite value; the seed's maneuvers keep the car on
/// the road: the lane change ends within 1 m of the new lane's centre.
#[test]
fn every_shipped_scenario_runs() {
    let tmp = scratch("shipped");
    let dir = tmp.path();
    let mut names: Vec<_> = std::fs::read_dir(root().join("scenarios"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    names.sort();
    assert!(names.len() >= 9, "{names:?}");
    for file in &names {
        let name = file.file_stem().unwrap().to_string_lossy().into_owned();
        let out = dir.join(&name);
        let summary = run_scenario(file, &out).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(summary.simulated_s > 0.0, "{name}");
        if name == "lane_change_80kph" {
            let (col, rows) = timeseries(&out);
            let last = rows.last().unwrap()[col("y[m]")];
            assert!((last - 3.5).abs() < 1.0, "lane change ends at y = {last} m");
        }
    }
}
