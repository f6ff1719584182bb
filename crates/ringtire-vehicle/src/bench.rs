//! Speed figures for `ringtire bench`.

use crate::{InitialConditions, Maneuver, ManeuverConfig, Vehicle, VehicleFile};
use ringtire_core::Stopwatch;
use ringtire_tire::{EffectivePlane, MfSteady};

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
    let clock = Stopwatch::start();
    let mut simulated = 0.0;
    while clock.wall() < 1.5 {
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
    simulated / clock.spent()
}

/// Step of the rigid-ring benchmark [s]: the fixed-axle rig's RK4 step
/// (`docs/rigid-ring.md` §5); the vehicle integrates each tire's state and rim spin with RK4
/// over its step, and halving it changes a step steer and hard braking by < 0.2 % RMS
/// (`tests/ring_step.rs`).
const RING_STEP_S: f64 = 1e-3;

/// Real-time factor of the default vehicle on four rigid-ring tires (TNO 205/60R15) with
/// the 3D tandem-cam enveloping model on every wheel, on the ISO 8608 "bad asphalt" road
/// (class C), 80 km/h held, light steer, step 1 ms, 1 s runs repeated for about 1.5 s;
/// simulated s per CPU s of the measuring thread (else per wall s).
pub fn vehicle_ring_rtf() -> f64 {
    use ringtire_road::iso8608::Iso8608;
    use ringtire_tire::envelope::{EnvelopeParams, RoadContact, WheelPose};
    let params = VehicleFile::from_toml_str(VEHICLE, "b_class_hatchback.toml")
        .and_then(|f| f.to_params())
        .expect("embedded vehicle parses");
    let mf = ringtire_mf::MagicFormula::from_tir_str(TIR, "TNO_car205_60R15.tir")
        .expect("embedded .tir parses");
    let cams = EnvelopeParams::from_tir(mf.params()).expect("embedded .tir cams are valid");
    let tire = ringtire_tire::RigidRing::new(mf, &ringtire_tire::RingOverrides::default())
        .expect("ring tire builds");
    let road = Iso8608::bad_asphalt(1).generate();
    let flat = [EffectivePlane::level(0.0); 4];
    let init = InitialConditions {
        speed: 80.0 / 3.6,
        ..Default::default()
    };
    let controls = crate::Controls {
        steering_wheel_angle: 0.1,
        throttle: 0.15,
        ..Default::default()
    };
    let clock = Stopwatch::start();
    let mut simulated = 0.0;
    while clock.wall() < 1.5 {
        let mut v =
            Vehicle::new(params.clone(), tire.clone(), init, &flat).expect("vehicle builds");
        let mut contacts: Vec<RoadContact> = v
            .tire_outputs()
            .iter()
            .map(|o| RoadContact::enveloping(cams, o.contact.b).expect("enveloper builds"))
            .collect();
        let mut planes = flat;
        for _ in 0..(1.0 / RING_STEP_S) as usize {
            let inputs = v.tire_inputs(&planes);
            let outputs = v.tire_outputs();
            for i in 0..4 {
                let pose = WheelPose::of(&inputs[i]);
                planes[i] =
                    contacts[i].plane(&road, &pose, outputs[i].contact.a, outputs[i].contact.b);
            }
            if v.step(RING_STEP_S, &controls, &planes).is_err() {
                break;
            }
        }
        simulated += v.time();
    }
    simulated / clock.spent()
}
