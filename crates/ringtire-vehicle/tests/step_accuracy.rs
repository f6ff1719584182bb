//! The `vehicle_mf_rtf` maneuver (80 km/h, 30° steering-wheel sine at 0.5 Hz, 10 s) at the
//! bench's 10 ms step against a 0.3125 ms run of the same integration: every channel's RMS
//! error, relative to the reference's standard deviation, is within the error that the
//! session-4 scheme (symplectic Euler, held spin forcing and compliance input) had at 5 ms
//! against its own 0.3125 ms run (`docs/performance.md`, "MF vehicle, session 5"). The 10 ms
//! step is justified by this test.
use ringtire_vehicle::bench::{ACCURACY_CHANNELS, MfRun, step_error};

/// RMS error / σ [%] of the session-4 scheme at 5 ms, per channel (measured 2026-12-13 with
/// `vehicle_bench mf-accuracy` on the binary of commit 3558022).
const SESSION4_5MS: [(&str, f64); 28] = [
    ("ay", 0.440),
    ("yaw_rate", 0.355),
    ("roll", 0.373),
    ("vx", 5.597),
    ("fx_fl", 8.184),
    ("fx_fr", 8.160),
    ("fx_rl", 60.716),
    ("fx_rr", 63.370),
    ("fy_fl", 0.114),
    ("fy_fr", 0.168),
    ("fy_rl", 0.840),
    ("fy_rr", 0.940),
    ("fz_fl", 0.357),
    ("fz_fr", 0.352),
    ("fz_rl", 0.561),
    ("fz_rr", 0.572),
    ("slip_ratio_fl", 7.401),
    ("slip_ratio_fr", 7.337),
    ("slip_ratio_rl", 57.074),
    ("slip_ratio_rr", 60.074),
    ("slip_angle_fl", 0.170),
    ("slip_angle_fr", 0.165),
    ("slip_angle_rl", 0.880),
    ("slip_angle_rr", 0.881),
    ("wheel_speed_fl", 4.679),
    ("wheel_speed_fr", 4.314),
    ("wheel_speed_rl", 4.849),
    ("wheel_speed_rr", 4.411),
];

#[test]
fn the_10_ms_bench_step_is_more_accurate_than_the_old_5_ms_on_every_channel() {
    let bench = MfRun::new();
    let reference = bench.trace(0.3125e-3);
    let errors = step_error(&bench.trace(0.01), &reference);
    assert_eq!(errors.len(), ACCURACY_CHANNELS.len());
    for (e, (name, limit)) in errors.iter().zip(SESSION4_5MS) {
        assert_eq!(e.name, name);
        let rel = 100.0 * e.rms_error / e.sigma;
        println!("{name}: {rel:.3} % of sigma (session 4 at 5 ms: {limit} %)");
        assert!(rel < limit, "{name}: {rel} % of sigma against {limit} %");
    }
}
