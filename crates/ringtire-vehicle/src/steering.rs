//! Steering system: steering-wheel angle → column compliance → rack → per-side
//! rack-to-wheel tables (Ackermann) (seed "Vehicle Modeling", Fig. 5; `vehicle.md` §1.6).
//!
//! The column (torsion bar with power assist, lumped) is a torsional spring between the
//! steering wheel and the pinion. The torque it carries is the summed front kingpin
//! moment reflected through the overall ratio, so the pinion lags the steering wheel by
//! M_kp / (i · K_col); with the default data this is 0.0025 deg of road-wheel steer per
//! N m of kingpin moment (the seed's "front linear compliance").

use crate::params::SteeringParams;

/// Road-wheel steer angles [rad] (left, right; + = left), their rates per steering-wheel
/// rate [-] and the rack travel [m], from the steering-wheel angle `sw` [rad] and the summed
/// front kingpin moment `m_kingpin` (+ steers left) [N m]; `ratio` is [`overall_ratio`].
pub fn road_wheel_angles(
    p: &SteeringParams,
    ratio: f64,
    sw: f64,
    m_kingpin: f64,
) -> ([f64; 2], [f64; 2], f64) {
    let pinion = sw + m_kingpin / (ratio * p.column_stiffness);
    let rack = (p.rack_gain * pinion).clamp(-p.rack_travel, p.rack_travel);
    let (inner, outer) = (p.inner.eval(rack.abs()), p.outer.eval(rack.abs()));
    let g = p.rack_gain;
    if rack >= 0.0 {
        ([inner.0, outer.0], [g * inner.1, g * outer.1], rack)
    } else {
        ([-outer.0, -inner.0], [g * outer.1, g * inner.1], rack)
    }
}

/// Overall steering ratio on centre: steering-wheel angle / mean road-wheel angle [-].
pub fn overall_ratio(p: &SteeringParams) -> f64 {
    let mean_slope = 0.5 * (p.inner.eval(0.0).1 + p.outer.eval(0.0).1);
    1.0 / (p.rack_gain * mean_slope)
}
