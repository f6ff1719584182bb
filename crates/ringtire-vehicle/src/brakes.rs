//! Brakes: line pressure → torque per wheel with a first-order hydraulic lag, and the
//! brake as a friction element that stops the wheel and holds it at rest.
//!
//! The brake torque is set-valued at zero spin (anything up to the capacity). We use the
//! time-stepping (Moreau) rule: the torque that would bring the spin to zero within the
//! horizon `tau` is applied if the capacity allows, else the capacity opposing the
//! motion. With `tau` = the step this stops the wheel exactly and keeps it stopped, with
//! no chatter and no stiff regularisation (Moreau, 1988; Stewart, SIAM Rev. 42, 2000).

/// Brake torque on the wheel [N m] (+ accelerates forward spin).
///
/// `capacity` ≥ 0 is gain × pressure [N m]; `other` is the sum of all other spin torques
/// (tire, drive) [N m]; `omega` the spin [rad/s]; `inertia` the effective spin inertia
/// [kg m²]; `tau` the horizon [s].
pub fn brake_torque(capacity: f64, other: f64, omega: f64, inertia: f64, tau: f64) -> f64 {
    let stick = -other - inertia * omega / tau;
    stick.clamp(-capacity, capacity)
}

/// Gain of the exact update of a first-order lag `x' = (target − x)/tau` over a step `h`:
/// x ← x + gain·(target − x), gain = 1 − e^(−h/tau).
pub fn lag_gain(tau: f64, h: f64) -> f64 {
    -(-h / tau).exp_m1()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_strong_brake_stops_the_wheel_in_one_horizon_and_holds_it() {
        let (inertia, h) = (1.0, 0.002);
        let mut omega = 0.3;
        for _ in 0..100 {
            let other = 400.0; // tire pushing the wheel forward
            let t = brake_torque(1500.0, other, omega, inertia, h);
            omega += h * (other + t) / inertia;
        }
        assert!(omega.abs() < 1e-12, "omega {omega}");
    }

    #[test]
    fn a_weak_brake_only_decelerates() {
        let t = brake_torque(100.0, 400.0, 10.0, 1.0, 0.002);
        assert_eq!(t, -100.0);
        assert_eq!(brake_torque(0.0, 400.0, 10.0, 1.0, 0.002), 0.0);
    }
}
