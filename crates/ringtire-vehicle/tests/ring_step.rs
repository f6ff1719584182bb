//! The vehicle on four rigid-ring tires at its 2 ms step (`docs/vehicle.md`, integration):
//! halving the step changes the response by < 1 % RMS, a locked wheel stays locked, and a
//! rough-road run with the 3D enveloping model (road planes at RK4's stage positions)
//! stays finite, the bench's rough-road run follows a 0.25 ms reference, and a step too
//! long for the tires is an error.

mod common;

use common::{channel, default_file, flat, ring_tire, tir};
use ringtire_tire::RigidRing;
use ringtire_tire::envelope::{EnvelopeParams, RoadContact};
use ringtire_vehicle::bench::{RingRun, column_error};
use ringtire_vehicle::{Controls, InitialConditions, Vehicle};

/// The vehicle step for rigid-ring tires [s] (`docs/vehicle.md`, integration).
const STEP_S: f64 = 2e-3;

/// The enveloping cams of the TNO .tir.
fn cams() -> EnvelopeParams {
    EnvelopeParams::from_tir(tir("TNO_car205_60R15").params()).expect("cams")
}

fn ring_vehicle(speed: f64) -> Vehicle<RigidRing> {
    let params = default_file().to_params().unwrap();
    let init = InitialConditions {
        speed,
        ..Default::default()
    };
    Vehicle::new(params, ring_tire(), init, &flat()).unwrap()
}

/// Channels `names` sampled at every step of a `duration` run at step `h` with the
/// controls `controls(t)`, decimated to one sample per `every` steps.
fn run(
    h: f64,
    every: usize,
    duration: f64,
    names: &[&str],
    controls: impl Fn(f64) -> Controls,
) -> Vec<Vec<f64>> {
    let mut v = ring_vehicle(80.0 / 3.6);
    let idx: Vec<usize> = names.iter().map(|n| channel(&v, n)).collect();
    let mut buf = vec![0.0; v.channels().len()];
    let mut out = vec![Vec::new(); names.len()];
    let steps = (duration / h).round() as usize;
    for k in 0..steps {
        let c = controls(v.time());
        v.step(h, &c, &flat()).expect("finite run");
        if k.is_multiple_of(every) {
            v.sample(&mut buf);
            for (o, &j) in out.iter_mut().zip(&idx) {
                o.push(buf[j]);
            }
        }
    }
    out
}

/// RMS of the difference of `a` and `b` relative to the RMS of `b`.
fn relative_rms(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len()) as f64;
    let diff: f64 = a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / n;
    let norm: f64 = b.iter().map(|y| y * y).sum::<f64>() / n;
    (diff / norm).sqrt()
}

/// Step steer: 40° at the steering wheel in 0.15 s from 0.5 s, 80 km/h coasting; the
/// lateral acceleration goes to ≈ 4 m/s² through the yaw and roll transient.
fn step_steer(t: f64) -> Controls {
    let ramp = ((t - 0.5) / 0.15).clamp(0.0, 1.0);
    Controls {
        steering_wheel_angle: 40f64.to_radians() * ramp,
        ..Default::default()
    }
}

const RESPONSE: [&str; 5] = ["ay", "fz_fl", "fz_fr", "fz_rl", "fz_rr"];

#[test]
fn halving_the_step_changes_a_step_steer_by_less_than_one_percent_rms() {
    let coarse = run(STEP_S, 1, 2.5, &RESPONSE, step_steer);
    let fine = run(0.5 * STEP_S, 2, 2.5, &RESPONSE, step_steer);
    let ay_peak = coarse[0].iter().fold(0.0f64, |m, a| m.max(a.abs()));
    assert!(
        ay_peak > 3.0,
        "the maneuver is a real step steer: ay {ay_peak}"
    );
    for (name, (c, f)) in RESPONSE.iter().zip(coarse.iter().zip(&fine)) {
        let e = relative_rms(c, f);
        eprintln!("{name}: {:.3e} RMS", e);
        assert!(
            e < 0.01,
            "{name}: halving the step changes it by {e:.4} RMS"
        );
    }
}

/// Straight braking from 80 km/h with 150 bar in 0.15 s from 0.3 s (all four wheels lock).
fn hard_brake(t: f64) -> Controls {
    Controls::default().with_brake(150e5 * ((t - 0.3) / 0.15).clamp(0.0, 1.0))
}

#[test]
fn halving_the_step_changes_hard_braking_by_less_than_one_percent_rms() {
    let names = ["ax", "fz_fl", "fz_fr", "fz_rl", "fz_rr"];
    let coarse = run(STEP_S, 1, 1.5, &names, hard_brake);
    let fine = run(0.5 * STEP_S, 2, 1.5, &names, hard_brake);
    for (name, (c, f)) in names.iter().zip(coarse.iter().zip(&fine)) {
        let e = relative_rms(c, f);
        eprintln!("{name}: {:.3e} RMS", e);
        assert!(
            e < 0.01,
            "{name}: halving the step changes it by {e:.4} RMS"
        );
    }
}

#[test]
fn a_braked_wheel_stops_and_stays_stopped() {
    let mut v = ring_vehicle(60.0 / 3.6);
    let mut stopped_at = [None; 4];
    for k in 0..(2.0 / STEP_S) as usize {
        let c = hard_brake(v.time());
        v.step(STEP_S, &c, &flat()).expect("finite run");
        for (i, s) in v.measurements().wheel_spin.iter().enumerate() {
            match stopped_at[i] {
                None if *s == 0.0 => stopped_at[i] = Some(k),
                Some(_) => assert_eq!(*s, 0.0, "wheel {i} restarted at step {k}"),
                None => assert!(*s > -1e-9, "wheel {i} spins backward: {s}"),
            }
        }
    }
    for (i, at) in stopped_at.iter().enumerate() {
        let at = at.unwrap_or_else(|| panic!("wheel {i} never locked"));
        // The pressure reaches its peak at 0.45 s; the wheels lock well before 1 s.
        assert!(
            (at as f64) * STEP_S < 1.0,
            "wheel {i} locked late, step {at}"
        );
    }
    // Sliding on locked wheels decelerates the car at about the tire's friction.
    let ax = v.measurements().longitudinal_acceleration;
    assert!(ax < -6.0, "locked-wheel deceleration {ax}");
}

#[test]
fn a_rough_road_run_with_enveloping_stays_finite() {
    use ringtire_road::iso8608::Iso8608;
    let (tire, cams) = (ring_tire(), cams());
    let params = default_file().to_params().unwrap();
    let init = InitialConditions {
        speed: 80.0 / 3.6,
        ..Default::default()
    };
    let mut v = Vehicle::new(params, tire, init, &flat()).unwrap();
    let road = Iso8608::bad_asphalt(1).generate();
    let mut contacts: [RoadContact; 4] = std::array::from_fn(|i| {
        RoadContact::enveloping(cams, v.tire_outputs()[i].contact.b).expect("enveloper")
    });
    let controls = Controls {
        steering_wheel_angle: 0.1,
        throttle: 0.15,
        ..Default::default()
    };
    let static_fz: f64 = v.tire_outputs().iter().map(|o| o.contact.fz).sum::<f64>() / 4.0;
    let mut fz_max = 0.0f64;
    for _ in 0..(3.0 / STEP_S) as usize {
        v.step_on(STEP_S, &controls, &road, &mut contacts)
            .expect("finite run");
        for o in v.tire_outputs() {
            assert!(o.contact.fz.is_finite() && o.contact.fz >= 0.0);
            assert!(o.f_hub_E.iter().all(|f| f.is_finite()));
            fz_max = fz_max.max(o.contact.fz);
        }
    }
    // Class C at 80 km/h excites the wheel loads, but no more than ~3× static.
    assert!(
        fz_max < 3.0 * static_fz,
        "peak load {fz_max} vs static {static_fz}"
    );
    assert!(
        fz_max > 1.05 * static_fz,
        "the road excites the wheels: {fz_max}"
    );
    let speed = v.measurements().speed;
    assert!((speed - 80.0 / 3.6).abs() < 3.0, "speed {speed}");
}

/// Too long a step for the tires diverges into an error that says so, not a panic: at
/// 300 km/h the rigid ring's slip lags outrun RK4 at 2 ms within a tenth of a second (the
/// first NaN used to reach a suspension table's lookup and index out of bounds there);
/// 1 ms runs.
#[test]
fn a_diverging_run_is_an_error_that_names_the_step() {
    let run = |h: f64| {
        let mut v = ring_vehicle(300.0 / 3.6);
        (0..(0.5 / h).round() as usize).try_for_each(|_| v.step(h, &Controls::default(), &flat()))
    };
    let message = run(STEP_S)
        .expect_err("2 ms diverges at 300 km/h")
        .to_string();
    assert!(
        message.contains("non-finite") && message.contains("step shorter than 0.002 s"),
        "{message}"
    );
    run(1e-3).expect("1 ms runs at 300 km/h");
}

/// Sampling period of the rough-road comparison [s] (a whole number of both steps).
const TRACE_PERIOD_S: f64 = 6e-3;

/// The bench's 2 ms step on the class C road against a 0.25 ms reference of the same run:
/// RMS difference over the reference's standard deviation, per wheel. Measured (2 ms, 3 s;
/// `docs/vehicle.md`, integration): Fz ≤ 4.4 %, Fy ≤ 6.7 %, Fx ≤ 36 %, wheel speed ≤ 14.3 %;
/// the limits below leave a margin of 1.25–1.5; this test fails at 3 ms (checked: Fz RL
/// 6.4 %; the light-load slip lags beyond RK4's stability), and the `ring_accuracy`
/// example's 2.5 ms figures (Fy RL 22 %, Fx FL 50 %, sampled every 7.5 ms) exceed them too.
#[test]
fn the_bench_step_follows_a_fine_reference_on_the_rough_road() {
    let bench = RingRun::new();
    let (names, reference) = bench.trace(2.5e-4, 3.0, TRACE_PERIOD_S);
    let (_, coarse) = bench.trace(STEP_S, 3.0, TRACE_PERIOD_S);
    assert_eq!(coarse.len(), reference.len());
    let limits = [
        ("fz", 0.06),
        ("fy", 0.10),
        ("fx", 0.45),
        ("wheel_speed", 0.18),
    ];
    for (quantity, limit) in limits {
        for wheel in ringtire_vehicle::WHEELS {
            let name = format!("{quantity}_{wheel}");
            let j = names.iter().position(|n| *n == name).expect("channel");
            let (rms, sigma, _) = column_error(&coarse, &reference, j);
            eprintln!("{name}: {:.2} % of sigma", 100.0 * rms / sigma);
            assert!(
                rms < limit * sigma,
                "{name}: 2 ms is {:.1} % of sigma from the 0.25 ms run (limit {:.0} %)",
                100.0 * rms / sigma,
                100.0 * limit
            );
        }
    }
}
