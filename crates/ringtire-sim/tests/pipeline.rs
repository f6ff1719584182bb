//! The whole pipeline (runner, recording, baseline deltas, Welch PSD and peaks, writers,
//! plots, report, atomic output) on the analytic damped-oscillator fixture.

mod common;

use std::path::Path;

use common::oscillator::{Mode, Oscillators, builder};
use common::{python, scratch};
use ringtire_sim::{Scenario, SimError, pipeline, runner};

/// Two modes like the rigid ring's in-phase rotation and vertical modes.
const MODES: [Mode; 2] = [
    Mode {
        f0_hz: 35.0,
        zeta: 0.03,
    },
    Mode {
        f0_hz: 78.0,
        zeta: 0.05,
    },
];
/// Impact velocity [m/s].
const V0: f64 = 0.05;

fn scenario(extra: &str, dir: &Path) -> Scenario {
    let text = format!(
        r#"
[scenario]
name = "oscillators"
kind = "rig"
description = "Two damped oscillators hit at t = 0."
duration_s = 4.0
step_s = 0.0002
output_rate_hz = 1000.0

[analysis]
psd_channels = ["delta.x", "x"]
psd_segment_s = 1.0
psd_band_hz = [10.0, 200.0]
baseline = "smooth"
delta_channels = ["x"]
{extra}
"#
    );
    Scenario::parse(&text, &dir.join("oscillators.toml")).unwrap()
}

#[test]
fn the_runner_records_the_closed_form_solution_at_the_output_rate() {
    let mut exp = Oscillators::new(&MODES, V0);
    let out = runner::run(&mut exp, 5000, 5, 0.0002).unwrap();
    let rec = &out.recording;
    assert_eq!(rec.len(), 1001);
    assert_eq!(out.steps, 5000);
    assert!((rec.time[1000] - 1.0).abs() < 1e-12);
    let (x, unit) = rec.get("x").unwrap();
    assert_eq!(unit, "m");
    // RK4 at h = 0.2 ms on a 78 Hz mode: global error ~ (ωh)^4 ~ 1e-5 of the amplitude.
    let amplitude = V0 / MODES[0].omega_d();
    for (k, t) in rec.time.iter().enumerate() {
        let exact: f64 = MODES.iter().map(|m| m.x(V0, *t)).sum();
        assert!(
            (x[k] - exact).abs() < 1e-5 * amplitude,
            "t = {t}: {} vs {exact}",
            x[k]
        );
    }
    assert_eq!(out.warnings, vec!["fixture: linear model"]);
}

#[test]
fn a_nan_in_the_state_names_the_entry_and_time_and_writes_nothing() {
    let tmp = scratch("nan");
    let dir = tmp.path();
    let s = scenario("", dir);
    let out = dir.join("out");
    let mut build = move |road| {
        let mut setup = builder(MODES.to_vec(), V0)(road)?;
        let mut exp = Oscillators::new(&MODES, V0);
        exp.nan_at_s = Some(0.5);
        setup.experiment = Box::new(exp);
        Ok(setup)
    };
    let err = pipeline::execute(&s, &mut build, &out).unwrap_err();
    match &err {
        SimError::NonFinite { channel, t_s } => {
            assert_eq!(channel, "mode1.x");
            assert!((t_s - 0.5).abs() < 1e-9, "{t_s}");
        }
        other => panic!("expected NonFinite, got {other}"),
    }
    assert_eq!(err.to_string(), "`mode1.x` is not finite at t = 0.500000 s");
    // Neither the result folder nor a staging folder is left behind.
    assert_eq!(std::fs::read_dir(dir).unwrap().count(), 0);
}

#[test]
fn the_pipeline_writes_every_output_with_the_analytic_peaks() {
    let tmp = scratch("pipeline");
    let dir = tmp.path();
    let s = scenario("[output]\nmat = true\n", dir);
    let out = dir.join("out");
    let summary = pipeline::execute(&s, &mut builder(MODES.to_vec(), V0), &out).unwrap();

    // summary.json: the contract keys.
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for key in [
        "scenario",
        "simulated_s",
        "wall_s",
        "real_time_factor",
        "steps",
        "warnings",
        "metrics",
    ] {
        assert!(json.get(key).is_some(), "summary.json lacks `{key}`");
    }
    assert_eq!(json["scenario"], "oscillators");
    assert_eq!(json["steps"], 20_000);
    assert_eq!(json["simulated_s"], 4.0);
    assert!(summary.real_time_factor > 0.0 && summary.wall_s > 0.0);
    assert_eq!(json["warnings"][0], "fixture: linear model");
    assert_eq!(json["warnings"][1], "baseline: fixture: linear model");

    // The smooth run has no hit: delta.x is the pure transient, peaks at the two modes.
    // Resolution 1 Hz; the interpolated peak lies within 0.3 Hz of the |H|² maximum.
    let peaks: Vec<f64> = json["metrics"]["psd_peaks_hz"]["delta.x"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(peaks.len(), 2, "{peaks:?}");
    for (p, m) in peaks.iter().zip(&MODES) {
        assert!(
            (p - m.peak_hz()).abs() < 0.3,
            "peak {p} Hz vs {} Hz",
            m.peak_hz()
        );
    }
    // The static offset is removed by detrending: x has the same peaks.
    assert_eq!(
        json["metrics"]["psd_peaks_hz"]["x"],
        json["metrics"]["psd_peaks_hz"]["delta.x"]
    );
    // Metric deltas against the baseline: max|x| grows by the hit.
    let d = json["metrics"]["delta_max_abs_x_m"].as_f64().unwrap();
    assert!(d > 0.0 && d < 2.0 * V0 / MODES[0].omega_d(), "{d}");

    // timeseries.csv: header with units, one row per sample, delta = run − baseline.
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time[s],x[m],v[m/s],x1[m],x2[m],delta.x[m]"
    );
    assert_eq!(csv.lines().count(), 4002);
    let row: Vec<f64> = csv
        .lines()
        .nth(101)
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let exact_delta: f64 = MODES
        .iter()
        .map(|m| m.x(V0, row[0]) - m.x(0.0, row[0]))
        .sum();
    assert!(
        (row[5] - exact_delta).abs() < 1e-7,
        "{} vs {exact_delta}",
        row[5]
    );

    // Plots and the self-contained report.
    for f in ["time_1.svg", "psd_1.svg", "loop_x_v.svg"] {
        let svg = std::fs::read_to_string(out.join("plots").join(f)).unwrap();
        assert!(svg.contains("<svg") && svg.contains("</svg>"), "{f}");
    }
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert_eq!(html.matches("<svg").count(), 3);
    assert!(html.contains("real-time factor") && html.contains("Spectral peaks"));
    assert!(
        !html.contains("src=\"") && !html.contains("<script"),
        "self-contained"
    );

    // timeseries.mat reads in scipy with the same values as the CSV.
    let check = python(
        "mat_check.py",
        &[
            out.join("timeseries.mat").to_str().unwrap(),
            out.join("timeseries.csv").to_str().unwrap(),
        ],
        "",
    );
    assert_eq!(check.trim(), "ok 5 columns 4001 rows", "{check}");

    // Keep a copy to look at, when asked.
    if let Ok(keep) = std::env::var("RINGTIRE_KEEP_TEST_OUTPUT") {
        let _ = std::fs::remove_dir_all(&keep);
        std::fs::rename(&out, &keep).unwrap();
        pipeline::execute(&s, &mut builder(MODES.to_vec(), V0), &out).unwrap();
    }

    // A second run replaces the first completely.
    let s2 = scenario("[output]\nplots = false\n", dir);
    pipeline::execute(&s2, &mut builder(MODES.to_vec(), V0), &out).unwrap();
    assert!(!out.join("plots").exists() && !out.join("timeseries.mat").exists());
    assert_eq!(std::fs::read_dir(dir).unwrap().count(), 1);
}

#[test]
fn every_named_channel_is_checked_before_the_run() {
    let tmp = scratch("names");
    let dir = tmp.path();
    let head = r#"
[scenario]
name = "o"
kind = "rig"
duration_s = 1.0
step_s = 0.001
output_rate_hz = 1000.0
"#;
    let cases = [
        (
            "[analysis]\npsd_channels = [\"fz\"]",
            "o.toml: key `analysis.psd_channels`: `fz` is not a recorded channel (recorded: x, \
             v, x1, x2)",
        ),
        (
            "[analysis]\npsd_channels = [\"delta.x\"]",
            "key `analysis.psd_channels`: `delta.x` is not a recorded channel (a `delta.` \
             channel needs [analysis] baseline = \"smooth\")",
        ),
        (
            "[analysis]\nbaseline = \"smooth\"\ndelta_channels = [\"x\", \"y\"]",
            "key `analysis.delta_channels`: `y` is not a recorded channel",
        ),
        (
            "[analysis]\nbaseline = \"smooth\"\ndelta_channels = [\"x\"]\npsd_channels = [\"delta.v\"]",
            "key `analysis.psd_channels`: `delta.v` is not a recorded channel",
        ),
        (
            "[output]\ntime_channels = [\"x\", \"w\"]",
            "key `output.time_channels`: `w` is not a recorded channel",
        ),
        (
            "[output]\nloops = [[\"x\", \"v\"], [\"x\", \"q\"]]",
            "key `output.loops`: `q` is not a recorded channel",
        ),
    ];
    for (table, expected) in cases {
        let s = Scenario::parse(&format!("{head}{table}\n"), &dir.join("o.toml")).unwrap();
        // a builder whose experiment would fail at its first step: the check comes first
        let err = pipeline::execute(&s, &mut builder(MODES.to_vec(), f64::NAN), &dir.join("out"))
            .unwrap_err()
            .to_string();
        assert!(err.contains(expected), "{table}: {err}");
        assert_eq!(std::fs::read_dir(dir).unwrap().count(), 0);
    }
}
