//! Vehicle parameters in SI units (immutable during a run). Built from the vehicle file
//! by [`crate::config::VehicleFile::to_params`].
//!
//! Frames: body frame B at the sprung-mass CG, ISO 8855 (x forward, y left, z up).
//! Wheel order FL, FR, RL, RR. Axle data describe the left corner; the right corner is
//! its mirror image.

use crate::error::VehicleError;
use crate::table::Table;

/// Sprung mass, its inertia about its own CG (body axes) and the CG position.
#[derive(Debug, Clone, PartialEq)]
pub struct MassParams {
    /// Sprung mass [kg].
    pub mass: f64,
    /// Roll inertia about the sprung CG [kg m²].
    pub ixx: f64,
    /// Pitch inertia about the sprung CG [kg m²].
    pub iyy: f64,
    /// Yaw inertia about the sprung CG [kg m²].
    pub izz: f64,
    /// Product of inertia Ixz (= −∫xz dm convention: the inertia tensor holds −Ixz off-diagonal) [kg m²].
    pub ixz: f64,
    /// Horizontal distance from the front axle back to the sprung CG [m].
    pub cg_to_front_axle: f64,
    /// Sprung CG height above the ground at design ride height [m].
    pub cg_height: f64,
    /// Wheelbase [m].
    pub wheelbase: f64,
}

/// Kinematic curves of one (left) corner against wheel travel s (+ = jounce) [m], on one
/// set of travel points (so that a lookup finds the interval once).
#[derive(Debug, Clone, PartialEq)]
pub struct Kinematics {
    /// Camber change, toe change, lateral and longitudinal contact-point motion, in the
    /// order of [`KinematicsAt`].
    curves: [Table; 4],
}

/// The kinematic curves' (value, slope d/ds) at one wheel travel s [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KinematicsAt {
    /// Camber change (+ = top outward) [rad] and its slope [rad/m].
    pub camber: (f64, f64),
    /// Toe change (+ = toe-in) [rad] and its slope [rad/m].
    pub toe_in: (f64, f64),
    /// Lateral contact-point motion (+ = outward) [m] and its slope [-].
    pub contact_lateral: (f64, f64),
    /// Longitudinal contact-point motion (+ = forward) [m] and its slope [-].
    pub contact_longitudinal: (f64, f64),
}

impl Kinematics {
    /// The curves of camber [rad], toe-in [rad], lateral and longitudinal contact motion [m]
    /// against travel [m]; they must share their travel points (`key` names them in the
    /// error).
    pub fn new(
        key: &str,
        camber: Table,
        toe_in: Table,
        contact_lateral: Table,
        contact_longitudinal: Table,
    ) -> Result<Self, VehicleError> {
        let curves = [camber, toe_in, contact_lateral, contact_longitudinal];
        if curves[1..].iter().any(|t| !t.same_points(&curves[0])) {
            return Err(VehicleError::BadTable {
                key: key.to_string(),
                reason: "the four kinematic curves must share their travel points".into(),
            });
        }
        Ok(Self { curves })
    }

    /// The curves at travel `s` [m] (each as the table's `eval`).
    pub fn eval(&self, s: f64) -> KinematicsAt {
        let [camber, toe_in, contact_lateral, contact_longitudinal] =
            Table::eval_shared(&self.curves, s);
        KinematicsAt {
            camber,
            toe_in,
            contact_lateral,
            contact_longitudinal,
        }
    }
}

/// Linear compliances of one corner.
#[derive(Debug, Clone, PartialEq)]
pub struct Compliance {
    /// Steer per own lateral tire force (+ = steers with Fy) [rad/N].
    pub steer_per_lateral: f64,
    /// Camber per lateral force (+ = top leans away from Fy) [rad/N].
    pub camber_per_lateral: f64,
    /// Toe-in per braking force (−Fx) [rad/N].
    pub toe_in_per_braking: f64,
    /// First-order lag that breaks the force → compliance → force loop [s].
    pub lag: f64,
}

/// One axle: both corners share these values, mirrored left to right.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleParams {
    /// Track width between contact centres [m].
    pub track: f64,
    /// Unsprung mass per corner without the tire [kg] (the tire adds its rim share).
    pub unsprung_mass: f64,
    /// Wheel spin inertia per corner without the tire [kg m²].
    pub spin_inertia: f64,
    /// Wheel-centre height at design ride height [m].
    pub wheel_centre_height: f64,
    /// Tire inflation pressure [Pa].
    pub tire_pressure: f64,
    /// Spring motion ratio d(spring)/d(wheel travel) [-].
    pub spring_ratio: f64,
    /// Spring force [N] vs spring compression from free length [m].
    pub spring: Table,
    /// Damper motion ratio [-].
    pub damper_ratio: f64,
    /// Damper force [N] (+ resists compression) vs damper velocity [m/s] (+ = compression).
    pub damper: Table,
    /// Jounce travel before the bump stop touches [m].
    pub bump_clearance: f64,
    /// Bump-stop force [N] vs its compression [m].
    pub bump_stop: Table,
    /// Rebound travel before the rebound stop engages [m].
    pub rebound_clearance: f64,
    /// Rebound-stop stiffness [N/m].
    pub rebound_stiffness: f64,
    /// Anti-roll bar stiffness at the wheels, per radian of axle roll (s_L − s_R)/track [N m/rad].
    pub anti_roll_bar: f64,
    /// Static camber (+ = top outward) [rad].
    pub static_camber: f64,
    /// Static toe per wheel (+ = toe-in) [rad].
    pub static_toe_in: f64,
    /// K&C curves.
    pub kinematics: Kinematics,
    /// Linear compliances.
    pub compliance: Compliance,
}

/// Steering system: steering wheel → column compliance → rack → per-side wheel tables.
#[derive(Debug, Clone, PartialEq)]
pub struct SteeringParams {
    /// Rack travel per steering-wheel angle [m/rad] (sets the overall 17:1 ratio).
    pub rack_gain: f64,
    /// Lumped column (torsion bar + assist) stiffness at the steering wheel [N m/rad].
    pub column_stiffness: f64,
    /// Mechanical (caster) trail [m].
    pub mechanical_trail: f64,
    /// Rack travel limit, each way [m].
    pub rack_travel: f64,
    /// Inner-wheel steer angle [rad] vs rack travel toward that turn [m].
    pub inner: Table,
    /// Outer-wheel steer angle [rad] vs rack travel [m].
    pub outer: Table,
}

/// Brakes: line pressure → torque, hydraulic lag.
#[derive(Debug, Clone, PartialEq)]
pub struct BrakeParams {
    /// Front brake torque per pressure [N m/Pa].
    pub front_gain: f64,
    /// Rear brake torque per pressure [N m/Pa].
    pub rear_gain: f64,
    /// First-order hydraulic lag [s].
    pub lag: f64,
    /// Pressure limit [Pa].
    pub max_pressure: f64,
}

/// Engine map, gearbox, shift schedule, final drive (FWD, open differential).
#[derive(Debug, Clone, PartialEq)]
pub struct DrivelineParams {
    /// Full-throttle engine torque [N m] vs engine speed [rad/s].
    pub full_throttle: Table,
    /// Closed-throttle (drag) torque [N m] vs engine speed [rad/s].
    pub closed_throttle: Table,
    /// Idle speed [rad/s].
    pub idle_speed: f64,
    /// Speed limiter [rad/s].
    pub max_speed: f64,
    /// Gear ratios, first gear first [-].
    pub gear_ratios: Vec<f64>,
    /// Final-drive ratio [-].
    pub final_drive: f64,
    /// Overall mechanical efficiency [-].
    pub efficiency: f64,
    /// Upshift vehicle speed [m/s] vs pedal [-], one table per upshift (1→2 first).
    pub upshift: Vec<Table>,
    /// Downshift speed below the upshift speed [m/s] vs pedal [-].
    pub downshift_offset: Table,
    /// Minimum time between two shifts [s].
    pub min_time_between_shifts: f64,
}

/// Aerodynamic drag (off by default).
#[derive(Debug, Clone, PartialEq)]
pub struct AeroParams {
    /// Whether drag acts.
    pub enabled: bool,
    /// Drag area Cd·A [m²].
    pub drag_area: f64,
    /// Air density [kg/m³].
    pub air_density: f64,
}

/// A complete vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleParams {
    /// Name of the data set.
    pub name: String,
    /// Sprung mass.
    pub mass: MassParams,
    /// Front axle.
    pub front: AxleParams,
    /// Rear axle.
    pub rear: AxleParams,
    /// Steering.
    pub steering: SteeringParams,
    /// Brakes.
    pub brakes: BrakeParams,
    /// Driveline.
    pub driveline: DrivelineParams,
    /// Aerodynamics.
    pub aero: AeroParams,
}

impl VehicleParams {
    /// The axle of wheel `i` (FL, FR, RL, RR).
    pub fn axle(&self, i: usize) -> &AxleParams {
        if i < 2 { &self.front } else { &self.rear }
    }

    /// +1 for a left wheel, −1 for a right wheel.
    pub fn side(i: usize) -> f64 {
        if i.is_multiple_of(2) { 1.0 } else { -1.0 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinematic_curves_on_different_travel_points_are_rejected() {
        let t = |x: Vec<f64>| Table::new("k", x, vec![0.0, 1.0, 3.0]).unwrap();
        let (a, b) = (t(vec![-0.1, 0.0, 0.1]), t(vec![-0.1, 0.0, 0.12]));
        let e = Kinematics::new(
            "front.kinematics.travel_mm",
            a.clone(),
            a.clone(),
            b,
            a.clone(),
        )
        .unwrap_err();
        assert!(e.to_string().contains("front.kinematics.travel_mm"), "{e}");
        let k = Kinematics::new("k", a.clone(), a.clone(), a.clone(), a.clone()).unwrap();
        assert_eq!(k.eval(0.05).toe_in, a.eval(0.05));
    }
}
