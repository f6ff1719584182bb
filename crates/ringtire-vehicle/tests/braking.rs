//! Straight-line braking: the deceleration never exceeds the friction limit, a locked
//! wheel stops and stays at rest with no chatter, and the locked-wheel stopping distance
//! matches v²/(2 μ g) within 3 % (μ: the tire's own sliding friction at the static
//! loads, κ = −1).
mod common;
use common::*;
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

/// Brake from `speed` with a 150 bar step (wheels lock) and return the distance from the
/// instant all four wheels are locked to rest.
fn brake_to_rest<T: Tire>(mut v: Vehicle<T>) -> Stop {
    let c = Controls::default().with_brake(15e6);
    let mut lock: Option<(f64, f64)> = None;
    let mut max_decel: f64 = 0.0;
    let mut max_used: f64 = 0.0;
    let m = v.total_mass();
    for _ in 0..10_000 {
        v.step(0.002, &c, &flat()).unwrap();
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

/// Sliding friction Σ|Fx| / ΣFz of the four tires locked at their static state.
fn locked_mu<T: Tire>(v: &Vehicle<T>) -> f64 {
    let (mut fx, mut fz) = (0.0, 0.0);
    for input in v.tire_inputs(&flat()) {
        let locked = TireInput {
            omega_rim: 0.0,
            ..input
        };
        let out = v
            .tire()
            .evaluate(&v.tire().initial_state(&locked), &locked)
            .1
            .contact;
        fx += out.fx;
        fz += out.fz;
    }
    -fx / fz
}

#[test]
fn locked_wheel_stopping_distance_matches_v2_over_2_mu_g_with_the_simple_tire() {
    let tire = SimpleTire::default();
    let mu = tire.mu;
    let s = brake_to_rest(vehicle_at(tire, 100.0 / 3.6));
    s.check_distance("simple tire", mu);
    // The tire's friction is exactly mu: the braking force never exceeds mu times the
    // instantaneous load (the load itself overshoots the weight while the body dives).
    assert!(
        s.max_friction_used <= mu * (1.0 + 1e-9),
        "friction used {}",
        s.max_friction_used
    );
}

#[test]
fn locked_wheel_stopping_distance_matches_v2_over_2_mu_g_with_the_mf_tire() {
    let v = vehicle_at(mf_tire(), 100.0 / 3.6);
    let mu = locked_mu(&v);
    // Peak friction of this tire at the lightest load met in braking (μ falls with load).
    let peak = {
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
    };
    let s = brake_to_rest(v);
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
    let mut v = vehicle_at(SimpleTire::default(), 30.0 / 3.6);
    let c = Controls::default().with_brake(15e6);
    let mut stopped_at = None;
    let mut rest_x = None;
    for k in 0..5000 {
        v.step(0.002, &c, &flat()).unwrap();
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
            if k == k0 + 1000 {
                rest_x = Some(m.position[0]);
            }
        }
    }
    let m = v.measurements();
    let x0 = rest_x.expect("stopped early enough");
    assert!(
        (m.position[0] - x0).abs() < 1e-3,
        "creep {} m in 6 s",
        m.position[0] - x0
    );
    assert!(m.speed.abs() < 1e-4, "residual speed {}", m.speed);
}
