//! Ride modes of the vehicle from a linearisation of the full nonlinear model.
//!
//! The symmetric ride subsystem (body heave z, body pitch θ, front and rear wheel travel,
//! both sides together) is linearised at the current state by central differences of the
//! model's own accelerations, with the horizontal and roll motions held. The undamped
//! natural frequencies are √(−λ) of the stiffness part ∂q̈/∂q; each mode is named by its
//! dominant coordinate (heave vs pitch·wheelbase/2, front vs rear travel).

use crate::vehicle::Vehicle;
use nalgebra::{Matrix4, UnitQuaternion, Vector3};
use ringtire_tire::{EffectivePlane, Tire};

/// One ride mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RideMode {
    /// `bounce`, `pitch`, `front_wheel_hop` or `rear_wheel_hop`.
    pub name: &'static str,
    /// Undamped natural frequency [Hz].
    pub frequency_hz: f64,
}

/// The four symmetric ride modes of `vehicle` at its current state on `planes`,
/// lowest frequency first.
pub fn ride_modes<T: Tire + Clone>(
    vehicle: &Vehicle<T>,
    planes: &[EffectivePlane; 4],
) -> Vec<RideMode> {
    let base = vehicle.clone();
    let accel = |q: &[f64; 4]| -> [f64; 4] {
        let mut v = base.clone();
        v.perturb_ride(q);
        let (zdd, thdd, sdd) = v.ride_accelerations(planes);
        [zdd, thdd, 0.5 * (sdd[0] + sdd[1]), 0.5 * (sdd[2] + sdd[3])]
    };
    let mut k = Matrix4::<f64>::zeros();
    let steps = [1e-4, 1e-5, 1e-4, 1e-4];
    for j in 0..4 {
        let mut qp = [0.0; 4];
        let mut qm = [0.0; 4];
        qp[j] = steps[j];
        qm[j] = -steps[j];
        let (ap, am) = (accel(&qp), accel(&qm));
        for i in 0..4 {
            k[(i, j)] = (ap[i] - am[i]) / (2.0 * steps[j]);
        }
    }
    let half_base = 0.5 * vehicle.params().mass.wheelbase;
    let mut modes: Vec<RideMode> = k
        .complex_eigenvalues()
        .iter()
        .map(|lambda| {
            let l = lambda.re;
            // Null vector of (K − λ I) by SVD: the mode shape.
            let svd = (k - Matrix4::identity() * l).svd(false, true);
            let v_t = svd.v_t.expect("requested V^T");
            let (imin, _) = svd.singular_values.argmin();
            let shape = v_t.row(imin);
            let (a, b) = (
                vehicle.params().mass.cg_to_front_axle,
                2.0 * half_base - vehicle.params().mass.cg_to_front_axle,
            );
            // Body motion at the axles vs absolute wheel motion (pitch + = nose down).
            let (body_f, body_r) = (shape[0] - a * shape[1], shape[0] + b * shape[1]);
            let (wheel_f, wheel_r) = (body_f + shape[2], body_r + shape[3]);
            let name = if body_f.abs().max(body_r.abs()) > wheel_f.abs().max(wheel_r.abs()) {
                if shape[0].abs() > shape[1].abs() * half_base {
                    "bounce"
                } else {
                    "pitch"
                }
            } else if wheel_f.abs() > wheel_r.abs() {
                "front_wheel_hop"
            } else {
                "rear_wheel_hop"
            };
            RideMode {
                name,
                frequency_hz: (-l).max(0.0).sqrt() / std::f64::consts::TAU,
            }
        })
        .collect();
    modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    modes
}

impl<T: Tire> Vehicle<T> {
    /// Shift the state by (heave [m], pitch [rad], front travel [m], rear travel [m]).
    fn perturb_ride(&mut self, q: &[f64; 4]) {
        let st = self.state_mut();
        st.p_E.z += q[0];
        st.q_EB *= UnitQuaternion::from_scaled_axis(Vector3::new(0.0, q[1], 0.0));
        st.travel[0] += q[2];
        st.travel[1] += q[2];
        st.travel[2] += q[3];
        st.travel[3] += q[3];
    }
}
