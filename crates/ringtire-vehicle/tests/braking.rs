//! Straight-line braking: the deceleration never exceeds the friction limit, a locked
//! wheel stops and stays at rest with no chatter, the locked-wheel stopping distance
//! matches v²/(2 μ g) within 3 % (μ: the tire's own sliding friction, κ = −1, at the
//! loads of the stop), and the slip-threshold ABS keeps the wheels turning and stops between
//! the peak-friction bound and the locked-wheel distance.
mod common;
use common::*;
use ringtire_control::{AbsConfig, SlipThresholdAbs};
use ringtire_tire::{Tire, TireInput};
use ringtire_vehicle::{Controls, GRAVITY, Vehicle};

struct Stop {
    lock_speed: f64,
    lock_to_rest: f64,
    max_decel_total: f64,
    /// Largest −ΣFx/ΣFz over the stop: the friction actually used.
    max_friction_used: f64,
}

impl Stop {
    /// The distance from lock to rest matches v_lock²/(2 μ g) within 3 % (issue 5).
    fn check_distance(&self, name: &str, mu: f64) {
        let theory = self.lock_speed * self.lock_speed / (2.0 * mu * GRAVITY);
        println!(
            "{name}: {:.3} m vs {:.3} m, max decel {:.3} g, max friction used {:.4}",
            self.lock_to_rest,
            theory,
            self.max_decel_total / GRAVITY,
            self.max_friction_used
        );
        assert!((self.lock_to_rest / theory - 1.0).abs() < 0.03);
    }
}

/// Brake from `speed` with a 150 bar step (wheels lock) at steps of `h` [s] and return the
/// distance from the instant all four wheels are locked to rest.
fn brake_to_rest<T: Tire>(mut v: Vehicle<T>, h: f64) -> Stop {
    let c = Controls::default().with_brake(15e6);
    let mut lock: Option<(f64, f64)> = None;
    let mut max_decel: f64 = 0.0;
    let mut max_used: f64 = 0.0;
    let m = v.total_mass();
    for _ in 0..(20.0 / h) as usize {
        v.step(h, &c, &flat()).unwrap();
        let fx: f64 = v.tire_outputs().iter().map(|o| o.f_hub_E.x).sum();
        let fz: f64 = v.tire_outputs().iter().map(|o| o.contact.fz).sum();
        max_decel = max_decel.max(-fx / m);
        max_used = max_used.max(-fx / fz);
        let meas = v.measurements();
        if lock.is_none() && meas.wheel_spin.iter().all(|w| w.abs() < 1e-9) {
            lock = Some((meas.position[0], meas.speed));
        }
        if meas.speed < 0.02 {
            let (x0, v0) = lock.expect("wheels locked");
            return Stop {
                lock_speed: v0,
                lock_to_rest: meas.position[0] - x0,
                max_decel_total: max_decel,
                max_friction_used: max_used,
            };
        }
    }
    panic!("did not stop");
}

/// Sliding friction −ΣFx/ΣFz of the four tires locked at the loads of a steady locked
/// stop: the static loads with the longitudinal load transfer m·μ·g·h/l of its
/// deceleration (front up, rear down; h the total CG height), iterated from the static
/// loads. A load-sensitive tire's Fx = μ(Fz)·Fz is not linear in Fz and the front and rear
/// loads differ, so the transfer changes the sum at first order.
fn locked_mu<T: Tire>(v: &Vehicle<T>) -> f64 {
    let p = v.params();
    let m = v.total_mass();
    let l = p.mass.wheelbase;
    let rim = v.tire().rim_share().mass;
    let unsprung: f64 = (0..4)
        .map(|i| (p.axle(i).unsprung_mass + rim) * p.axle(i).wheel_centre_height)
        .sum();
    let cg_height = (p.mass.mass * p.mass.cg_height + unsprung) / m;
    let inputs = v.tire_inputs(&flat());
    let locked_at = |i: usize, height: Option<f64>| {
        let mut input = TireInput {
            omega_rim: 0.0,
            ..inputs[i]
        };
        if let Some(h) = height {
            input.p_EC_E.z = h;
        }
        v.tire()
            .evaluate(&v.tire().initial_state(&input), &input)
            .1
            .contact
    };
    let static_fz: [f64; 4] = std::array::from_fn(|i| locked_at(i, None).fz);
    let mut mu = 0.0;
    for _ in 0..4 {
        let transfer = m * mu * GRAVITY * cg_height / l;
        let (mut fx, mut fz) = (0.0, 0.0);
        for (i, &fz_static) in static_fz.iter().enumerate() {
            let load = fz_static + if i < 2 { 0.5 } else { -0.5 } * transfer;
            let h = ringtire_tire::rest_height(|h| locked_at(i, Some(h)).fz, load, 1.5)
                .expect("a height carries the load");
            let c = locked_at(i, Some(h));
            fx += c.fx;
            fz += c.fz;
        }
        mu = -fx / fz;
    }
    mu
}

/// The step of `vehicle_mf_rtf` and `scenarios/steady_state_circle.toml` [s].
const BENCH_STEP_S: f64 = 0.01;

#[test]
fn locked_wheel_stopping_distance_matches_v2_over_2_mu_g_with_the_simple_tire() {
    simple_tire_stop(0.002);
}

#[test]
fn locked_wheel_stopping_distance_matches_v2_over_2_mu_g_at_the_bench_step() {
    simple_tire_stop(BENCH_STEP_S);
    mf_tire_stop(BENCH_STEP_S);
}

fn simple_tire_stop(h: f64) {
    let tire = SimpleTire::default();
    let mu = tire.mu;
    let s = brake_to_rest(vehicle_at(tire, 100.0 / 3.6), h);
    s.check_distance("simple tire", mu);
    // The tire's friction is exactly mu: the braking force never exceeds mu times the
    // instantaneous load (the load itself overshoots the weight while the body dives).
    assert!(
        s.max_friction_used <= mu * (1.0 + 1e-9),
        "friction used {}",
        s.max_friction_used
    );
}

/// Peak braking friction −Fx/Fz of the tire over κ ∈ (0, 1) at the lightest load met in
/// braking (a rear wheel lifted 4 mm; μ falls with load).
fn peak_mu<T: Tire>(v: &Vehicle<T>) -> f64 {
    let input = v.tire_inputs(&flat())[2];
    let mut best: f64 = 0.0;
    for k in 1..200 {
        let omega = input.omega_rim * (1.0 - k as f64 * 0.005);
        let inp = TireInput {
            omega_rim: omega,
            p_EC_E: input.p_EC_E + ringtire_core::Vec3::z() * 0.004,
            ..input
        };
        let c = v
            .tire()
            .evaluate(&v.tire().initial_state(&inp), &inp)
            .1
            .contact;
        best = best.max(-c.fx / c.fz);
    }
    best
}

#[test]
fn locked_wheel_stopping_distance_matches_v2_over_2_mu_g_with_the_mf_tire() {
    mf_tire_stop(0.002);
}

/// The locked-wheel stop on four rigid-ring tires (1 ms, the shipped maneuvers' step)
/// against v²/(2 μ g) with the MF's μ: the ring slides as its MF does (measured 46.67 m
/// against 46.50 m, +0.4 %, as the MF vehicle's +0.4 %).
#[test]
fn locked_wheel_stopping_distance_matches_v2_over_2_mu_g_with_the_rigid_ring() {
    let mu = locked_mu(&vehicle_at(mf_tire(), 100.0 / 3.6));
    brake_to_rest(vehicle_at(ring_tire(), 100.0 / 3.6), 0.001).check_distance("rigid ring", mu);
}

fn mf_tire_stop(h: f64) {
    let v = vehicle_at(mf_tire(), 100.0 / 3.6);
    let mu = locked_mu(&v);
    let peak = peak_mu(&v);
    let s = brake_to_rest(v, h);
    println!("MF tire: mu_lock {mu:.4}, peak {peak:.3}");
    s.check_distance("MF tire", mu);
    assert!(
        s.max_friction_used <= peak,
        "friction used {} above the peak {peak}",
        s.max_friction_used
    );
}

#[test]
fn a_braked_wheel_stops_and_stays_at_rest_without_chatter() {
    stops_and_stays(vehicle_at(SimpleTire::default(), 30.0 / 3.6), 0.002);
}

#[test]
fn a_braked_wheel_stops_and_stays_at_rest_at_the_bench_step() {
    stops_and_stays(vehicle_at(SimpleTire::default(), 30.0 / 3.6), BENCH_STEP_S);
}

/// Brake `v` at 150 bar with steps of `h` [s] for 10 s: from the stop on the spins stay
/// exactly zero, and from 2 s after it the car neither creeps nor moves.
fn stops_and_stays<T: Tire>(mut v: Vehicle<T>, h: f64) {
    let c = Controls::default().with_brake(15e6);
    let mut stopped_at = None;
    let mut rest_x = None;
    let settle = (2.0 / h).round() as usize;
    for k in 0..(10.0 / h).round() as usize {
        v.step(h, &c, &flat()).unwrap();
        let m = v.measurements();
        if stopped_at.is_none() && m.speed.abs() < 1e-3 {
            stopped_at = Some(k);
        }
        if let Some(k0) = stopped_at {
            // Spin exactly held from the stop on; the body may pitch back once (its CG
            // swings over the wheels) but the car does not creep.
            assert!(
                m.wheel_spin.iter().all(|w| w.abs() < 1e-9),
                "spin {:?}",
                m.wheel_spin
            );
            if k == k0 + settle {
                rest_x = Some(m.position[0]);
            }
        }
    }
    let m = v.measurements();
    let x0 = rest_x.expect("stopped early enough");
    assert!(
        (m.position[0] - x0).abs() < 1e-3,
        "creep {} m in the last seconds",
        m.position[0] - x0
    );
    assert!(m.speed.abs() < 1e-4, "residual speed {}", m.speed);
}

/// Distance from the brake onset to rest with a 150 bar demand reached in 0.15 s (a fast
/// pedal, as in `scenarios/straight_brake*.toml`) at 1 ms steps, with or without the
/// ABS, and the highest speed at which any wheel was locked (slip > 0.6).
fn abs_stop<T: Tire>(mut v: Vehicle<T>, abs: Option<SlipThresholdAbs>) -> (f64, f64) {
    let mut abs = abs;
    let x0 = v.measurements().position[0];
    let mut lock_speed: f64 = 0.0;
    for _ in 0..20_000 {
        let m = v.measurements();
        let demand = [15e6 * (m.time / 0.15).min(1.0); 4];
        let pressure = match &mut abs {
            Some(a) => a.update(&m, demand),
            None => demand,
        };
        let c = Controls {
            brake_pressure: pressure,
            ..Controls::default()
        };
        v.step(0.001, &c, &flat()).unwrap();
        let m = v.measurements();
        let slips: Vec<f64> = v.tire_outputs().iter().map(|o| o.contact.kappa).collect();
        if slips.iter().any(|k| *k < -0.6) {
            lock_speed = lock_speed.max(m.speed);
        }
        if m.speed < 0.02 {
            return (m.position[0] - x0, lock_speed);
        }
    }
    panic!("did not stop");
}

/// The slip-threshold ABS (defaults) from 100 km/h with the MF tire: no wheel locks above
/// 30 km/h; the stop is longer than the bound v²/(2 μ_peak g) of the tire's highest peak
/// friction (no brake can beat it) and at least 10 % shorter than with locked wheels
/// (this tire's peak friction is 1.4 times its sliding friction, and an ABS that keeps the
/// slip around the peak must use much of it).
#[test]
fn the_abs_keeps_the_wheels_turning_and_stops_between_peak_and_locked_friction() {
    let v0 = 100.0 / 3.6;
    let v = vehicle_at(mf_tire(), v0);
    let peak = peak_mu(&v);
    let radius = v0 / v.measurements().wheel_spin[0];
    let (locked, _) = abs_stop(vehicle_at(mf_tire(), v0), None);
    let abs = SlipThresholdAbs::new(AbsConfig::default(), radius);
    let (with_abs, lock_speed) = abs_stop(v, Some(abs));
    let bound = v0 * v0 / (2.0 * peak * GRAVITY);
    println!(
        "ABS stop {with_abs:.2} m, locked {locked:.2} m, peak-friction bound {bound:.2} m \
         (μ_peak {peak:.3}), wheels locked up to {:.1} km/h",
        lock_speed * 3.6
    );
    assert!(
        lock_speed < 30.0 / 3.6,
        "a wheel locked at {} km/h",
        lock_speed * 3.6
    );
    assert!(
        with_abs > bound,
        "{with_abs} m beats the friction bound {bound} m"
    );
    assert!(
        with_abs < 0.9 * locked,
        "ABS {with_abs} m against locked {locked} m"
    );
}
