//! Speed figures for `ringtire bench`.

use crate::{InitialConditions, Maneuver, ManeuverConfig, Vehicle, VehicleFile};
use ringtire_tire::{EffectivePlane, MfSteady};
use std::time::Instant;

/// The default vehicle and tire, embedded so the benchmark needs no files.
const VEHICLE: &str = include_str!("../../../data/vehicles/b_class_hatchback.toml");
const TIR: &str = include_str!("../../../data/tir/TNO_car205_60R15.tir");

/// The benchmark maneuver: 80 km/h, speed held, 30 deg steering-wheel sine at 0.5 Hz.
const MANEUVER: &str = r#"
steering = { kind = "sine", start_s = 0.5, amplitude_deg = 30.0, frequency_hz = 0.5, cycles = 100.0 }
brake = { kind = "none" }
speed = { kind = "hold" }
controller_period_s = 0.01
stop_when_stopped = false
"#;

/// Integration step of the benchmark [s] (as `scenarios/steady_state_circle.toml`; the
/// validation tests pass unchanged at this step, `docs/validation/vehicle.md`).
const STEP_S: f64 = 0.005;

/// CPU time of the calling thread [s] where Linux reports it.
fn thread_cpu_s() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// Real-time factor (simulated s per CPU s of the measuring thread, else per wall s) of the
/// default vehicle on four steady-state MF tires (TNO 205/60R15) on a flat road, one core,
/// step 5 ms, over a 10 s sine-steer maneuver repeated for about 1.5 s.
pub fn vehicle_mf_rtf() -> f64 {
    let params = VehicleFile::from_toml_str(VEHICLE, "b_class_hatchback.toml")
        .and_then(|f| f.to_params())
        .expect("embedded vehicle parses");
    let mf = ringtire_mf::MagicFormula::from_tir_str(TIR, "TNO_car205_60R15.tir")
        .expect("embedded .tir parses");
    let tire = MfSteady::new(mf);
    let config = ManeuverConfig::from_toml_str(MANEUVER, "bench").expect("bench maneuver parses");
    let planes = [EffectivePlane::level(0.0); 4];
    let init = InitialConditions {
        speed: 80.0 / 3.6,
        ..Default::default()
    };
    let start = Instant::now();
    let cpu0 = thread_cpu_s();
    let mut simulated = 0.0;
    while start.elapsed().as_secs_f64() < 1.5 {
        let mut v =
            Vehicle::new(params.clone(), tire.clone(), init, &planes).expect("vehicle builds");
        let mut driver =
            Maneuver::new(&config, v.params(), &v.measurements()).expect("maneuver builds");
        for _ in 0..(10.0 / STEP_S) as usize {
            let c = driver.controls(&v.measurements());
            v.step(STEP_S, &c, &planes).expect("finite run");
        }
        simulated += v.time();
    }
    let wall = start.elapsed().as_secs_f64();
    let seconds = match (cpu0, thread_cpu_s()) {
        (Some(a), Some(b)) if b > a => b - a,
        _ => wall,
    };
    simulated / seconds
}
