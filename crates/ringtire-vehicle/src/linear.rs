//! Linear steady-state theory of the same vehicle, as an independent check of the
//! nonlinear model: understeer gradient and roll gradient from the parameters and the
//! tire's small-slip coefficients at the static wheel loads.
//!
//! Roll: each axle's roll stiffness is the suspension (wheel rate k_w·t²/2 plus the
//! anti-roll bar) in series with the tires (k_t·t²/2); the sprung mass rolls about the
//! axis through the kinematic roll centres h_rc = (t/2)·∂y_cp/∂s (Gillespie 1992,
//! ch. 7; `vehicle.md` §1.4–1.5): dφ/da_y = (m_s h′ + Σ m_u (h_w − h_rc)) /
//! (K_φf + K_φr − m_s g h′). The second term of the roll moment is the unsprung masses':
//! a wheel carrier's only freedom is its travel, so it hands its lateral inertia m_u·a_y
//! to the body at the wheel centre h_w, above the roll centre (the classical formula,
//! with the sprung mass alone, leaves it out; with it the circle's roll moves from
//! 2–7 % above the theory to within ±3.3 %, and the probe of 1 kg unsprung masses moves
//! the theory by 3.4 % where the simulation moves by 3.7 %).
//!
//! Understeer: single-track balance per axle with cornering stiffness, camber thrust
//! and aligning stiffness of the tire, roll steer and roll camber from the K&C slopes,
//! lateral-force compliance steer and camber, and the column compliance loaded by the
//! front kingpin moment (aligning moment plus mechanical trail). The steer angle is
//! δ = A/R + K·a_y; K is solved for directly from the linear equations.
//! First-order effects only: load-transfer changes of cornering stiffness are
//! second order in a_y and are left out, as in the classical theory. The lateral load
//! transfer does act at first order through each tire's straight-running force and moment,
//! which static toe and camber (and the tire's own offsets) make non-zero: their load
//! sensitivities ∂Fy/∂Fz, ∂Mz/∂Fz times the transfer (elastic through the roll stiffness,
//! geometric through the roll centres and the unsprung masses) are in the balance. With
//! the default car and the TNO tire they add 0.09 deg/g to K (2.85 → 2.93 deg/g) and
//! bring the circle's simulated gradient from 6 % to 3 % of K (2 % with the unsprung
//! masses' roll moment above).

// The per-wheel loop indexes several per-wheel arrays at once.
#![allow(clippy::needless_range_loop)]

use crate::params::VehicleParams;
use crate::steering::overall_ratio;
use crate::vehicle::{GRAVITY, Vehicle};
use nalgebra::{Matrix3, Vector3};
use ringtire_control::SingleTrack;
use ringtire_core::{Rot3, Vec3};
use ringtire_tire::{EffectivePlane, Tire, TireInput};

/// Linear steady-state gradients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearGradients {
    /// Understeer gradient: mean road-wheel steer (steering-wheel angle / overall
    /// ratio) per lateral acceleration [rad/(m/s²)].
    pub understeer: f64,
    /// Coefficient A of δ = A/R + K a_y (≈ the wheelbase) [m].
    pub path_term: f64,
    /// Body roll per lateral acceleration [rad/(m/s²)] (+ = roll out of the turn).
    pub roll: f64,
    /// Tire-only understeer (m_f g/C_f − m_r g/C_r) [rad/(m/s²)], for the breakdown.
    pub tire_only: f64,
    /// Cornering stiffness of the front and rear axle's tires (both wheels, ∂Fy/∂δ at the
    /// static loads) [N/rad].
    pub axle_cornering: [f64; 2],
}

/// Small-slip coefficients of one tire at its static state.
#[derive(Debug, Clone, Copy)]
struct TireCoefficients {
    /// ∂Fy/∂δ [N/rad], ∂Fy/∂θx [N/rad], ∂Mz/∂δ, ∂Mz/∂θx [N m/rad], ∂Fz/∂(−z) [N/m],
    /// and the load sensitivities of the straight-running force and moment ∂Fy/∂Fz [-],
    /// ∂Mz/∂Fz [m].
    c_steer: f64,
    c_roll: f64,
    n_steer: f64,
    n_roll: f64,
    k_vertical: f64,
    fy_load: f64,
    mz_load: f64,
}

fn coefficients<T: Tire>(tire: &T, input: &TireInput) -> TireCoefficients {
    let eval = |inp: &TireInput| {
        let state = tire.initial_state(inp);
        tire.evaluate(&state, inp).1.contact
    };
    let eps = 1e-4;
    let rotated = |axis: Vec3, angle: f64| {
        let r = Rot3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle);
        TireInput {
            r_EC: r * input.r_EC,
            ..*input
        }
    };
    let heading = input.r_EC * Vec3::x();
    let (sp, sm) = (
        eval(&rotated(Vec3::z(), eps)),
        eval(&rotated(Vec3::z(), -eps)),
    );
    let (rp, rm) = (eval(&rotated(heading, eps)), eval(&rotated(heading, -eps)));
    let dz = 1e-4;
    let down = TireInput {
        p_EC_E: input.p_EC_E - Vec3::z() * dz,
        ..*input
    };
    let up = TireInput {
        p_EC_E: input.p_EC_E + Vec3::z() * dz,
        ..*input
    };
    let (d, u) = (eval(&down), eval(&up));
    TireCoefficients {
        c_steer: (sp.fy - sm.fy) / (2.0 * eps),
        c_roll: (rp.fy - rm.fy) / (2.0 * eps),
        n_steer: (sp.mz - sm.mz) / (2.0 * eps),
        n_roll: (rp.mz - rm.mz) / (2.0 * eps),
        k_vertical: (d.fz - u.fz) / (2.0 * dz),
        fy_load: (d.fy - u.fy) / (d.fz - u.fz),
        mz_load: (d.mz - u.mz) / (d.fz - u.fz),
    }
}

/// Linear gradients of `vehicle` at its current (static, straight-running) state on `planes`.
pub fn steady_state_gradients<T: Tire>(
    vehicle: &Vehicle<T>,
    planes: &[EffectivePlane; 4],
) -> LinearGradients {
    let p: &VehicleParams = vehicle.params();
    let inputs = vehicle.tire_inputs(planes);
    let coef: [TireCoefficients; 4] =
        std::array::from_fn(|i| coefficients(vehicle.tire(), &inputs[i]));
    let ms = p.mass.mass;
    let m = vehicle.total_mass();
    let l = p.mass.wheelbase;
    let a_t = vehicle.total_cg_to_front_axle();
    let b_t = l - a_t;
    // Roll stiffness and roll axis.
    let axle_roll = |i: usize| {
        let axle = p.axle(i);
        let c = vehicle.corner(i);
        let spring_rate = axle.spring.eval(c.spring_preload).1;
        let wheel_rate = axle.spring_ratio * axle.spring_ratio * spring_rate;
        let t = axle.track;
        let k_susp = wheel_rate * t * t / 2.0 + axle.anti_roll_bar;
        let k_tire = coef[i].k_vertical * t * t / 2.0;
        let rc = 0.5 * t * axle.kinematics.eval(0.0).contact_lateral.1;
        (k_susp * k_tire / (k_susp + k_tire), k_susp, rc)
    };
    let (kf, kf_susp, rcf) = axle_roll(0);
    let (kr, kr_susp, rcr) = axle_roll(2);
    let a_s = p.mass.cg_to_front_axle;
    let h_axis = rcf + (rcr - rcf) * a_s / l;
    let h_arm = p.mass.cg_height - h_axis;
    // The unsprung masses' lateral inertia, handed to the body at the wheel centres.
    let unsprung_moment: f64 = [(0, rcf), (2, rcr)]
        .iter()
        .map(|&(i, rc)| 2.0 * vehicle.corner(i).mass * (p.axle(i).wheel_centre_height - rc))
        .sum();
    let roll = (ms * h_arm + unsprung_moment) / (kf + kr - ms * GRAVITY * h_arm);
    // Lateral load transfer per unit a_y at each axle (to the outer, right wheels for
    // a_y > 0): the elastic part K_φ·dφ/da_y, the sprung mass's share through the roll
    // centre and the unsprung masses at their wheel centres, over the track.
    let transfer = |i: usize| {
        let axle = p.axle(i);
        let (k_eff, rc, share) = if i < 2 {
            (kf, rcf, (l - a_s) / l)
        } else {
            (kr, rcr, a_s / l)
        };
        let unsprung = 2.0 * vehicle.corner(i).mass * axle.wheel_centre_height;
        let side = if i.is_multiple_of(2) { -1.0 } else { 1.0 };
        side * (k_eff * roll + ms * share * rc + unsprung) / axle.track
    };
    // Per-wheel linear force model, solved for (δ_kin, β, δ_col) at (a_y, 1/R).
    let ratio = overall_ratio(&p.steering);
    let col = 1.0 / (ratio * ratio * p.steering.column_stiffness);
    let trail = p.steering.mechanical_trail;
    let solve = |ay: f64, curvature: f64| -> f64 {
        // Unknowns u = (δ_kin, β, δ_col). Each wheel: Fy = g0 + g·u, Mz = n0 + n·u.
        let mut rows = Matrix3::<f64>::zeros();
        let mut rhs = Vector3::<f64>::zeros();
        let mut f_lat = (Vector3::zeros(), 0.0);
        let mut yaw = (Vector3::zeros(), 0.0);
        let mut kingpin = (Vector3::zeros(), 0.0);
        for i in 0..4 {
            let axle = p.axle(i);
            let cf = &coef[i];
            let t = axle.track;
            let (k_eff, k_susp) = if i < 2 { (kf, kf_susp) } else { (kr, kr_susp) };
            let phi = roll * ay;
            let phi_susp = phi * k_eff / k_susp;
            let k = axle.kinematics.eval(0.0);
            let roll_steer = k.toe_in.1 * 0.5 * t * phi_susp;
            let roll_camber = phi + k.camber.1 * 0.5 * t * phi_susp;
            let x = if i < 2 { a_t } else { -b_t };
            let c = &axle.compliance;
            let denom = 1.0 - cf.c_steer * c.steer_per_lateral - cf.c_roll * c.camber_per_lateral;
            // ψ = δ_kin·[front] + δ_col·[front] + roll_steer − β − x·curvature + c_s·Fy
            let front = if i < 2 { 1.0 } else { 0.0 };
            let g = Vector3::new(cf.c_steer * front, -cf.c_steer, cf.c_steer * front) / denom;
            let load = transfer(i) * ay;
            let g0 = (cf.c_steer * (roll_steer - x * curvature)
                + cf.c_roll * roll_camber
                + cf.fy_load * load)
                / denom;
            // Mz = N·ψ + Nθ·θ with ψ = (Fy − Kθ θ)/C, θ = roll_camber + c_γ Fy.
            let psi_of = |fy0: f64, fyv: Vector3<f64>| {
                let theta = (
                    roll_camber + c.camber_per_lateral * fy0,
                    c.camber_per_lateral * fyv,
                );
                let psi0 = (fy0 - cf.c_roll * theta.0 - cf.fy_load * load) / cf.c_steer;
                let psiv = (fyv - cf.c_roll * theta.1) / cf.c_steer;
                (
                    cf.n_steer * psi0 + cf.n_roll * theta.0 + cf.mz_load * load,
                    cf.n_steer * psiv + cf.n_roll * theta.1,
                )
            };
            let (n0, nv) = psi_of(g0, g);
            f_lat = (f_lat.0 + g, f_lat.1 + g0);
            yaw = (yaw.0 + x * g + nv, yaw.1 + x * g0 + n0);
            if i < 2 {
                kingpin = (kingpin.0 + nv - trail * g, kingpin.1 + n0 - trail * g0);
            }
        }
        rows.set_row(0, &f_lat.0.transpose());
        rhs[0] = m * ay - f_lat.1;
        rows.set_row(1, &yaw.0.transpose());
        rhs[1] = -yaw.1;
        // δ_col = col · M_kp
        let row2 = Vector3::new(0.0, 0.0, 1.0) - col * kingpin.0;
        rows.set_row(2, &row2.transpose());
        rhs[2] = col * kingpin.1;
        rows.lu().solve(&rhs).map(|u| u[0]).unwrap_or(f64::NAN)
    };
    let understeer = solve(1.0, 0.0);
    let path_term = solve(0.0, 1.0);
    let axle_cornering = [
        coef[0].c_steer + coef[1].c_steer,
        coef[2].c_steer + coef[3].c_steer,
    ];
    let tire_only = m * b_t / l / axle_cornering[0] - m * a_t / l / axle_cornering[1];
    LinearGradients {
        understeer,
        path_term,
        roll,
        tire_only,
        axle_cornering,
    }
}

/// The linear single-track model of `vehicle` at its static, straight-running state on
/// `planes`, for the lane-change driver's prediction: total mass, yaw inertia and CG (the
/// unsprung masses as points at the wheel centres), the rear axle's cornering stiffness
/// from the tire, and the front axle's effective stiffness C_f = m_f/(K + m_r/C_r) that
/// gives the single-track model this vehicle's understeer gradient K (the steering,
/// compliance and roll-steer effects of [`steady_state_gradients`] folded into the front
/// axle; Gillespie 1992, ch. 6). `T` must be a tire without a state (the coefficients are
/// steady-state slopes): build it with the steady-state MF of the run's .tir.
pub fn driver_model<T: Tire>(vehicle: &Vehicle<T>, planes: &[EffectivePlane; 4]) -> SingleTrack {
    let p = vehicle.params();
    let m = vehicle.total_mass();
    let l = p.mass.wheelbase;
    let a = vehicle.total_cg_to_front_axle();
    // Body x of the total CG relative to the sprung CG.
    let x_cg = p.mass.cg_to_front_axle - a;
    let yaw_inertia = p.mass.izz
        + p.mass.mass * x_cg * x_cg
        + (0..4)
            .map(|i| {
                let c = vehicle.corner(i);
                c.mass * ((c.design.x - x_cg).powi(2) + c.design.y.powi(2))
            })
            .sum::<f64>();
    let linear = steady_state_gradients(vehicle, planes);
    let rear_cornering = linear.axle_cornering[1];
    let (m_front, m_rear) = (m * (l - a) / l, m * a / l);
    SingleTrack {
        mass: m,
        yaw_inertia,
        cg_to_front: a,
        cg_to_rear: l - a,
        front_cornering: m_front / (linear.understeer + m_rear / rear_cornering),
        rear_cornering,
        steering_ratio: overall_ratio(&p.steering),
    }
}
