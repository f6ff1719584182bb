//! Suspension of one corner: kinematic path from the K&C tables, and the forces of the
//! spring, damper, bump and rebound stops (contact-point K&C formulation,
//! `reference/vehicle.md` §2.3 route 1).
//!
//! The wheel centre moves in the body frame along a path r(s) parameterised by the
//! wheel travel s (+ = jounce). The tables give the contact-point motion; the wheel
//! centre follows from it and the camber change (the contact point sits a kinematic
//! radius below the centre). Tire forces enter the travel equation through the
//! virtual work of the hub wrench on ∂r/∂s and on the carrier rotation ∂θ/∂s, so the
//! jacking (anti-roll, anti-dive) forces and the roll and pitch centres come out of the
//! tables; no roll-centre height is entered anywhere.

use crate::params::{AxleParams, KinematicsAt};
use ringtire_core::Vec3;

/// Kinematic state of one corner at travel s, in the body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerKinematics {
    /// Wheel-centre position relative to the sprung CG [m].
    pub r: Vec3,
    /// ∂r/∂s [-].
    pub dr_ds: Vec3,
    /// Carrier rotation about the body x axis from camber (static + kinematic) [rad].
    pub camber_rotation: f64,
    /// Carrier steer about the body z axis from toe (static + kinematic) [rad].
    pub toe_steer: f64,
    /// ∂(rotation vector of the carrier)/∂s, body frame [rad/m].
    pub drot_ds: Vec3,
}

/// Kinematics of corner `side` (+1 left, −1 right) at travel `s` [m]; `design` is the
/// wheel-centre design position relative to the sprung CG (body frame).
pub fn kinematics(axle: &AxleParams, side: f64, design: Vec3, s: f64) -> CornerKinematics {
    let KinematicsAt {
        camber: (camber, dcamber),
        toe_in: (toe, dtoe),
        contact_lateral: (lat, dlat),
        contact_longitudinal: (lon, dlon),
    } = axle.kinematics.eval(s);
    let radius = axle.wheel_centre_height;
    // Contact point = wheel centre + rotation × (0, 0, −radius): a camber rotation θx
    // moves it by radius·θx in y. Outward wheel-centre motion = outward contact motion
    // + radius·Δcamber (camber + = top outward).
    let r = design + Vec3::new(lon, side * (lat + radius * camber), s);
    let dr_ds = Vec3::new(dlon, side * (dlat + radius * dcamber), 1.0);
    // Top outward is a rotation −side·γ about body x; toe-in is a steer −side·toe.
    CornerKinematics {
        r,
        dr_ds,
        camber_rotation: -side * (axle.static_camber + camber),
        toe_steer: -side * (axle.static_toe_in + toe),
        drot_ds: Vec3::new(-side * dcamber, 0.0, -side * dtoe),
    }
}

/// Generalised force of spring, damper and stops on the travel coordinate [N]
/// (+ pushes the wheel into jounce). `spring_preload` is the spring compression at
/// s = 0 [m]; `s`, `ds` are the travel [m] and its rate [m/s].
pub fn elastic_force(axle: &AxleParams, spring_preload: f64, s: f64, ds: f64) -> f64 {
    let spring = axle.spring_ratio * axle.spring.value(spring_preload + axle.spring_ratio * s);
    let damper = axle.damper_ratio * axle.damper.value(axle.damper_ratio * ds);
    let bump = if s > axle.bump_clearance {
        axle.bump_stop.value(s - axle.bump_clearance).max(0.0)
    } else {
        0.0
    };
    let rebound = if s < -axle.rebound_clearance {
        axle.rebound_stiffness * (-axle.rebound_clearance - s)
    } else {
        0.0
    };
    -spring - damper - bump + rebound
}

/// Anti-roll bar forces on the left and right travel coordinates [N].
pub fn anti_roll_bar(axle: &AxleParams, s_left: f64, s_right: f64) -> (f64, f64) {
    let f = axle.anti_roll_bar * (s_left - s_right) / (axle.track * axle.track);
    (-f, f)
}

/// The spring compression at s = 0 that carries `load` at the wheel [N] (the spring
/// seat is set so the car sits at its design height, as on a K&C set-up).
pub fn spring_preload(axle: &AxleParams, load: f64) -> Option<f64> {
    let target = load / axle.spring_ratio;
    let (lo, hi) = axle.spring.domain();
    let (mut a, mut b) = (lo, hi + (hi - lo));
    let f = |c: f64| axle.spring.value(c) - target;
    if f(a) > 0.0 || f(b) < 0.0 {
        return None;
    }
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        if f(m) > 0.0 { b = m } else { a = m }
    }
    Some(0.5 * (a + b))
}
