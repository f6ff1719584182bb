//! The full vehicle `Vehicle<T: Tire>`: sprung mass with 6 DOF (unit quaternion, no
//! Euler singularity), four unsprung masses on their kinematic paths, four wheel spins,
//! steering with column compliance, brakes with hydraulic lag, FWD driveline, optional
//! drag; any tire model behind the [`Tire`] trait on each wheel, each with its own
//! effective road plane.
//!
//! Equations of motion: Kane's method with generalised speeds u = (v_B, ω_B, ṡ₁…ṡ₄):
//! body-frame velocity and angular velocity of the sprung mass and the four wheel-travel
//! rates (Kane & Levinson, *Dynamics: Theory and Applications*, 1985, ch. 6). The
//! 10 × 10 mass matrix couples body and wheel accelerations exactly; suspension forces
//! are internal and appear only in the travel equations.
//!
//! DEVIATION: the unsprung masses are point masses at the wheel centres (their rotational
//! inertia other than spin, the wheels' gyroscopic moments and the curvature term
//! (∂²r/∂s²)ṡ² of the kinematic path are neglected; all are small for road vehicles).
//!
//! Integration (see `docs/vehicle.md`): one force evaluation per step; with a stateless
//! tire a leapfrog for the body (velocities at half steps, the forces evaluated at
//! velocities predicted to the positions' time) and symplectic Euler for the wheel
//! travels, linearly implicit wheel spin with the forcing's change over the step
//! extrapolated and the Moreau brake rule, exact exponential updates of the first-order
//! lags (the compliances' input varying linearly), and equal sub-steps where the tires'
//! low-speed slip rate needs them. A tire with
//! a state (rigid ring) is advanced with its rim spin and its wheel's travel by RK4 over
//! the step, as on the fixed-axle rig, and the chassis moves under its mean wrench over
//! the step.

#![allow(non_snake_case)]
// frame-explicit names (p_EC_E, q_EB), design.md §3
// Loops over the four wheels index several per-wheel arrays at once.
#![allow(clippy::needless_range_loop)]

use crate::brakes::{brake_torque, lag_gain};
use crate::driveline::{Gearbox, drive_torque};
use crate::error::VehicleError;
use crate::params::{AxleParams, VehicleParams};
use crate::steering::{overall_ratio, road_wheel_angles};
use crate::suspension::{anti_roll_bar, elastic_force, kinematics, spring_preload};
use nalgebra::{SMatrix, SVector, UnitQuaternion};
use ringtire_control::Measurements;
use ringtire_core::{Channel, EventLog, OdeState, Rk4, Rot3, System, Vec3};
use ringtire_road::Road;
use ringtire_tire::envelope::{PlanePath, RoadContact, WheelPose};
use ringtire_tire::{EffectivePlane, Tire, TireInput, TireOutput};
use std::cell::Cell;

/// Gravitational acceleration [m/s²].
pub const GRAVITY: f64 = 9.81;

/// Steps between refreshes of a wheel's spin stiffness while it rolls freely. On the
/// `vehicle_mf_rtf` sine steer at 10 ms, 32 instead of every step changes each channel's
/// RMS error against a 0.3125 ms reference by ≤ 0.04 % of its σ (`docs/performance.md`,
/// "MF vehicle, session 5").
const SPIN_STIFFNESS_REFRESH: u32 = 32;

/// Largest h·λ of one (sub-)step for the tires' explicit low-speed slip rate λ
/// ([`Vehicle::step`]).
const SLIP_RATE_STEP: f64 = 0.2;

/// Most sub-steps of one step.
const MAX_SUBSTEPS: usize = 64;

/// Wheel names in the fixed order FL, FR, RL, RR.
pub const WHEELS: [&str; 4] = ["fl", "fr", "rl", "rr"];

/// Driver and controller commands for one step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Controls {
    /// Steering-wheel angle [rad] (+ = left turn).
    pub steering_wheel_angle: f64,
    /// Throttle pedal in [0, 1].
    pub throttle: f64,
    /// Commanded brake line pressure per wheel FL, FR, RL, RR [Pa] (master-cylinder
    /// pressure on all four without ABS).
    pub brake_pressure: [f64; 4],
}

impl Controls {
    /// The same brake pressure [Pa] on all four wheels.
    pub fn with_brake(mut self, pressure: f64) -> Self {
        self.brake_pressure = [pressure; 4];
        self
    }
}

/// How the run starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialConditions {
    /// Forward speed [m/s] (≥ 0).
    pub speed: f64,
    /// CG position x, y in the earth frame [m].
    pub position: [f64; 2],
    /// Heading [rad].
    pub yaw: f64,
}

impl Default for InitialConditions {
    fn default() -> Self {
        Self {
            speed: 0.0,
            position: [0.0; 2],
            yaw: 0.0,
        }
    }
}

/// Mechanical and actuator state of the vehicle (the tires keep their own).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChassisState {
    /// Sprung CG position in E [m].
    pub p_E: Vec3,
    /// Orientation of the body B in E.
    pub q_EB: UnitQuaternion<f64>,
    /// Sprung CG velocity in B [m/s].
    pub v_B: Vec3,
    /// Body angular velocity in B [rad/s].
    pub w_B: Vec3,
    /// Wheel travel (+ = jounce) FL, FR, RL, RR [m].
    pub travel: [f64; 4],
    /// Wheel travel rate [m/s].
    pub travel_rate: [f64; 4],
    /// Wheel spin rate relative to the carrier [rad/s] (+ rolling forward).
    pub spin: [f64; 4],
    /// Brake line pressure at each wheel after the hydraulic lag [Pa].
    pub brake_pressure: [f64; 4],
    /// Tire forces seen by the compliances after their lag: (Fx, Fy, Mz) [N, N, N m].
    pub compliance_force: [Vec3; 4],
}

/// Per-corner constants derived at construction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Corner {
    pub(crate) design: Vec3,
    pub(crate) mass: f64,
    pub(crate) spin_inertia: f64,
    pub(crate) spring_preload: f64,
    pub(crate) pressure: f64,
}

/// Everything one evaluation yields (kept as the recorded sample).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Evaluation {
    tire: [TireOutput; 4],
    steer: [f64; 4],
    camber_rotation: [f64; 4],
    drive: [f64; 4],
    brake: [f64; 4],
    spin_accel: [f64; 4],
    /// The tires' spin torques on the rims [N m].
    spin_torque: [f64; 4],
    body_accel: Vec3,
    body_ang_accel: Vec3,
    travel_accel: [f64; 4],
    engine_speed: f64,
    rack: f64,
}

/// The full vehicle with tire model `T` on all four wheels (each with its own state).
#[derive(Debug, Clone)]
pub struct Vehicle<T: Tire> {
    params: VehicleParams,
    tire: T,
    corners: [Corner; 4],
    state: ChassisState,
    tire_state: [T::State; 4],
    held: [HeldWheel; 4],
    locked: [bool; 4],
    integrator: Rk4,
    spin_stiffness: [f64; 4],
    spin_stiffness_age: [u32; 4],
    gearbox: Gearbox,
    time: f64,
    steering_wheel: f64,
    steering_rate: f64,
    /// Overall steering ratio on centre of `params` [-].
    steering_ratio: f64,
    controls: Controls,
    sample: Evaluation,
    sample_state: ChassisState,
    sample_time: f64,
    yaw_turns: f64,
    /// Wrapped yaw [rad] of the orientation `yaw_of` (set by `step`, so that
    /// `measurements` at the same state does not compute it again).
    last_yaw: f64,
    yaw_of: Option<UnitQuaternion<f64>>,
    /// Step [s] of the first-order lag gains and the gains (brake, front and rear
    /// compliance).
    lag_gains: (f64, f64, [f64; 2], [f64; 2]),
    /// Half the last step [s] with a stateless tire: the state's velocities are then those
    /// half a step before its positions' time (leapfrog), and the velocities at the
    /// positions' time are predicted with the last evaluation's accelerations.
    half_kick: f64,
    /// The body's acceleration and angular acceleration in B [m/s², rad/s²] of the last
    /// (sub-)step's evaluation, for the velocities' prediction.
    kick_accel: (Vec3, Vec3),
    /// The tires' spin torques [N m] and the spins [rad/s] of the last step's evaluation
    /// and that step [s] (for the forcing's change over a step of the implicit spin).
    spin_history: Option<([f64; 4], [f64; 4], f64)>,
    /// The compliances' input forces (Fx, Fy, Mz) [N, N, N m] of the last step's evaluation
    /// and that step [s] (for the lag's linearly varying input).
    compliance_input: Option<([Vec3; 4], f64)>,
    /// Per wheel: off the ground, and its rim bottomed (`ContactOutput::bottomed`), at the
    /// last step's start, with the times each began.
    lift_offs: [EventLog; 4],
    bottomings: [EventLog; 4],
    /// Whether a step already needed more than [`MAX_SUBSTEPS`] (warned once).
    substeps_capped: bool,
    warnings: Vec<String>,
    scratch: Vec<f64>,
    /// The end planes of the last [`Vehicle::step_on`] (the next one's start planes).
    carried_planes: Option<[EffectivePlane; 4]>,
}

/// What one wheel's tire, spin and travel integration holds over a vehicle step: the tire
/// input at the start of the step (the body moves on with its velocity within the step),
/// the drive torque and the brake capacity [N m], and the wheel's travel coordinate.
#[derive(Debug, Clone, Copy, PartialEq)]
struct HeldWheel {
    input: TireInput,
    drive: f64,
    capacity: f64,
    travel: HeldTravel,
}

/// The travel equation of one wheel held over a vehicle step: m|∂r/∂s|² s̈ = Q, with Q the
/// hub wrench's virtual work on the path, the suspension forces at the integrated travel,
/// and the terms of gravity, the body's motion and its acceleration (estimated by the
/// previous step's) held at the start of the step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct HeldTravel {
    /// ∂r/∂s of the wheel centre and ∂θ/∂s of the carrier, in E [-, rad/m].
    path_E: Vec3,
    turn_E: Vec3,
    /// Travel [m] and travel rate [m/s] at the start of the step.
    travel: f64,
    rate: f64,
    /// Travel [m] and rate [m/s] of the other wheel of the axle (for the anti-roll bar; it
    /// moves on at its rate within the step).
    other: f64,
    other_rate: f64,
    /// Generalised force of gravity and of the body's motion and acceleration [N].
    held_force: f64,
    /// Generalised mass m|∂r/∂s|² [kg].
    mass: f64,
}

/// One wheel's tire state, rim spin ω, travel s and travel rate (packed last, in that
/// order) as an ODE over a vehicle step, the way the fixed-axle rig integrates the tire:
/// the body moves at its start-of-step velocity and the wheel centre on its travel path
/// (orientation held, the road plane along the step's `PlanePath`), the wind-up spring and
/// the road act on the rim
/// through the tire's spin moment, the brake is a friction torque opposing the spin, and a
/// locked rim stays at ω = 0. The unsprung mass is integrated with its tire: its
/// anti-phase mode against the belt (≈ 90 Hz) is unstable with a 2 ms explicit coupling.
struct WheelSystem<'a, T: Tire> {
    tire: &'a T,
    held: &'a HeldWheel,
    inertia: f64,
    locked: bool,
    axle: &'a AxleParams,
    spring_preload: f64,
    left: bool,
    /// The road plane over the step, which starts at `t0` [s].
    path: &'a PlanePath,
    t0: f64,
    /// Stage counter and RK4-weighted sums of the hub force, moment (E), the tire's spin
    /// torque and the suspension's travel force over the stages of one step.
    stage: Cell<usize>,
    mean: Cell<(Vec3, Vec3, f64, f64)>,
    /// The sample's tire output, which the first stage (the start of the step) sets.
    start: &'a Cell<TireOutput>,
}

/// Where [`Vehicle::evaluate`] takes the hub wrenches from.
#[derive(Debug, Clone, Copy)]
enum Hub<'a> {
    /// Evaluate the tires at the current state.
    Evaluate,
    /// Only set up the wheels' held inputs (the tires are evaluated in `advance_wheel`);
    /// the chassis is not solved, the evaluation's accelerations are left at zero. With
    /// the corner kinematics and carriers at the state when the caller has them.
    Deferred(Option<&'a Carriers>),
    /// The wheels' mean wrenches over the step (outputs from the last sample), at the
    /// chassis state of the set-up (only the spins have moved) and with its kinematics.
    Mean(&'a [HubWrench; 4], &'a SetUp),
}

/// The corner kinematics of the four wheels at their travels.
type Kinematics = [crate::suspension::CornerKinematics; 4];

/// The corner kinematics at a state's travels and the wheel carriers' rotations in the
/// body at its wheel angles (steer, camber rotation).
#[derive(Debug, Clone, Copy)]
struct Carriers {
    kins: Kinematics,
    steer: [f64; 4],
    camber: [f64; 4],
    r_BC: [Rot3; 4],
}

impl Carriers {
    /// Wheel `i`'s carrier rotation at `steer` and `camber` [rad]: the one held when the
    /// angles are the same numbers.
    fn rotation(&self, i: usize, steer: f64, camber: f64) -> Rot3 {
        if steer.to_bits() == self.steer[i].to_bits()
            && camber.to_bits() == self.camber[i].to_bits()
        {
            self.r_BC[i]
        } else {
            carrier_in_body(steer, camber)
        }
    }
}

/// The carrier's rotation in the body: steer δ about z, then camber γ about x, Rz(δ)·Rx(γ).
fn carrier_in_body(steer: f64, camber: f64) -> Rot3 {
    let (sd, cd) = steer.sin_cos();
    let (sg, cg) = camber.sin_cos();
    Rot3::from_matrix_unchecked(nalgebra::Matrix3::new(
        cd,
        -sd * cg,
        sd * sg,
        sd,
        cd * cg,
        -cd * sg,
        0.0,
        sg,
        cg,
    ))
}

/// The corner kinematics at the travels and the wheel angles (steer, camber rotation,
/// rack travel, steer rates) of one chassis state.
type SetUp = (Kinematics, ([f64; 4], [f64; 4], f64, [f64; 2]));

/// Largest difference between a tire's static loaded radius and the vehicle file's
/// wheel-centre height [m] before the vehicle warns that the tire is not its design wheel.
const WHEEL_SIZE_TOLERANCE: f64 = 0.01;

/// RK4 stage weights (Hairer, Nørsett & Wanner 1993, Table II.1.2).
const RK4_WEIGHTS: [f64; 4] = [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0];

/// The mean wrench of one wheel over a step, as the chassis sees it: hub force and
/// moment in E [N, N m], total spin torque on the rim (tire + drive + brake) [N m], the
/// mean brake torque [N m], the suspension's mean travel force [N], and the travel [m]
/// and rate [m/s] at the end of the step.
#[derive(Debug, Clone, Copy, PartialEq)]
struct HubWrench {
    force: Vec3,
    moment: Vec3,
    spin: f64,
    brake: f64,
    suspension: f64,
    travel: f64,
    travel_rate: f64,
}

impl<T: Tire> WheelSystem<'_, T> {
    /// The tire input `tau` after the start of the step at rim spin `omega`, travel `s`
    /// and travel rate `ds`.
    fn input_at(&self, tau: f64, omega: f64, s: f64, ds: f64) -> TireInput {
        let input = self.held.input;
        let t = &self.held.travel;
        let off = s - t.travel - tau * t.rate;
        let d_rate = ds - t.rate;
        TireInput {
            p_EC_E: input.p_EC_E + tau * input.v_EC_E + t.path_E * off,
            v_EC_E: input.v_EC_E + t.path_E * d_rate,
            w_EC_E: input.w_EC_E + t.turn_E * d_rate,
            omega_rim: if self.locked { 0.0 } else { omega },
            plane: self.path.at(self.t0 + tau),
            ..input
        }
    }

    /// Suspension force (spring, damper, stops, anti-roll bar) on the travel `s` [m] at
    /// rate `ds` [m/s], `tau` after the start of the step [N].
    fn suspension(&self, tau: f64, s: f64, ds: f64) -> f64 {
        let t = &self.held.travel;
        let other = t.other + tau * t.other_rate;
        let arb = if self.left {
            anti_roll_bar(self.axle, s, other).0
        } else {
            anti_roll_bar(self.axle, other, s).1
        };
        elastic_force(self.axle, self.spring_preload, s, ds) + arb
    }

    /// Spin torque on the rim from the tire and the drive (brake excluded) [N m].
    fn spin_torque(&self, state: &T::State, input: &TireInput) -> f64 {
        let out = self.tire.evaluate(state, input).1;
        out.m_hub_E.dot(&(input.r_EC * Vec3::y())) + self.held.drive
    }
}

impl<T: Tire> System for WheelSystem<'_, T> {
    fn len(&self) -> usize {
        <T::State as OdeState>::LEN + 3
    }

    fn derivative(&self, tau: f64, y: &[f64], dy: &mut [f64]) {
        let n = <T::State as OdeState>::LEN;
        let (s, ds) = (y[n + 1], y[n + 2]);
        let input = self.input_at(tau, y[n], s, ds);
        let state = T::State::unpack(&y[..n]);
        let (rate, out) = self.tire.evaluate(&state, &input);
        rate.pack(&mut dy[..n]);
        let axis = input.r_EC * Vec3::y();
        let t_tire = out.m_hub_E.dot(&axis);
        let spin = if self.locked {
            0.0
        } else {
            t_tire + self.held.drive + friction_brake(self.held.capacity, input.omega_rim)
        };
        let susp = self.suspension(tau, s, ds);
        let k = self.stage.get();
        if k == 0 {
            self.start.set(out);
        }
        let w = RK4_WEIGHTS[k % 4];
        let (f, m, t, q) = self.mean.get();
        self.mean.set((
            f + w * out.f_hub_E,
            m + w * out.m_hub_E,
            t + w * t_tire,
            q + w * susp,
        ));
        self.stage.set(k + 1);
        dy[n] = spin / self.inertia;
        // Travel equation: the carrier takes the hub moment less the rim's spin torque.
        let t = &self.held.travel;
        let q_hub = out.f_hub_E.dot(&t.path_E) + (out.m_hub_E - spin * axis).dot(&t.turn_E);
        dy[n + 1] = ds;
        dy[n + 2] = (q_hub + susp + t.held_force) / t.mass;
    }
}

/// Brake torque of a wheel whose spin is integrated with its tire (the rig's rule): the
/// torque holding a locked rim (within the capacity), else the capacity opposing the spin.
fn ring_brake_torque(locked: bool, capacity: f64, other: f64, omega: f64) -> f64 {
    if locked {
        (-other).clamp(-capacity, capacity)
    } else {
        friction_brake(capacity, omega)
    }
}

/// Brake friction torque on a spinning rim: the capacity [N m] opposing the spin ω, none
/// at ω = 0.
fn friction_brake(capacity: f64, omega: f64) -> f64 {
    -capacity * omega.signum() * f64::from(omega != 0.0)
}

fn skew(r: &Vec3) -> SMatrix<f64, 3, 3> {
    SMatrix::<f64, 3, 3>::new(0.0, -r.z, r.y, r.z, 0.0, -r.x, -r.y, r.x, 0.0)
}

impl<T: Tire> Vehicle<T> {
    /// Build the vehicle at static equilibrium on `planes` (one per wheel), rolling
    /// freely at `init.speed`.
    pub fn new(
        params: VehicleParams,
        tire: T,
        init: InitialConditions,
        planes: &[EffectivePlane; 4],
    ) -> Result<Self, VehicleError> {
        if !(init.speed.is_finite() && init.speed >= 0.0) {
            return Err(VehicleError::BadParameter {
                key: "speed".into(),
                value: init.speed,
                expected: "a finite speed >= 0".into(),
            });
        }
        let m = &params.mass;
        let rim = tire.rim_share();
        let b_s = m.wheelbase - m.cg_to_front_axle;
        let mut corners = [Corner {
            design: Vec3::zeros(),
            mass: 0.0,
            spin_inertia: 0.0,
            spring_preload: 0.0,
            pressure: 0.0,
        }; 4];
        let mut wheel_load = [0.0; 4];
        for (i, c) in corners.iter_mut().enumerate() {
            let axle = params.axle(i);
            let side = VehicleParams::side(i);
            let (x, sprung_share) = if i < 2 {
                (m.cg_to_front_axle, b_s / m.wheelbase)
            } else {
                (-b_s, m.cg_to_front_axle / m.wheelbase)
            };
            let sprung_load = 0.5 * m.mass * GRAVITY * sprung_share;
            let preload =
                spring_preload(axle, sprung_load).ok_or_else(|| VehicleError::BadParameter {
                    key: format!("{}.spring_force_n", if i < 2 { "front" } else { "rear" }),
                    value: sprung_load,
                    expected: "a spring table that reaches the static corner load".into(),
                })?;
            *c = Corner {
                design: Vec3::new(
                    x,
                    side * 0.5 * axle.track,
                    axle.wheel_centre_height - m.cg_height,
                ),
                mass: axle.unsprung_mass + rim.mass,
                spin_inertia: axle.spin_inertia + rim.i_polar,
                spring_preload: preload,
                pressure: axle.tire_pressure,
            };
            wheel_load[i] = sprung_load + c.mass * GRAVITY;
        }
        let n_tire = <T::State as OdeState>::LEN;
        let state = ChassisState {
            p_E: Vec3::new(init.position[0], init.position[1], 0.0),
            q_EB: UnitQuaternion::from_euler_angles(0.0, 0.0, init.yaw),
            v_B: Vec3::new(init.speed, 0.0, 0.0),
            w_B: Vec3::zeros(),
            travel: [0.0; 4],
            travel_rate: [0.0; 4],
            spin: [0.0; 4],
            brake_pressure: [0.0; 4],
            compliance_force: [Vec3::zeros(); 4],
        };
        let steering_ratio = overall_ratio(&params.steering);
        let mut v = Self {
            params,
            tire,
            corners,
            state,
            tire_state: [T::State::default(); 4],
            held: [HeldWheel {
                input: TireInput::at_rest(Vec3::zeros()),
                drive: 0.0,
                capacity: 0.0,
                travel: HeldTravel::default(),
            }; 4],
            locked: [false; 4],
            integrator: Rk4::new(n_tire + 3),
            spin_stiffness: [0.0; 4],
            spin_stiffness_age: [u32::MAX; 4],
            gearbox: Gearbox {
                gear: 0,
                last_shift: f64::NEG_INFINITY,
            },
            time: 0.0,
            steering_wheel: 0.0,
            steering_rate: 0.0,
            steering_ratio,
            controls: Controls::default(),
            sample: Evaluation::default(),
            sample_state: state,
            sample_time: 0.0,
            yaw_turns: 0.0,
            last_yaw: init.yaw,
            yaw_of: None,
            lag_gains: (f64::NAN, 0.0, [0.0; 2], [0.0; 2]),
            half_kick: 0.0,
            kick_accel: (Vec3::zeros(), Vec3::zeros()),
            spin_history: None,
            compliance_input: None,
            lift_offs: [EventLog::default(); 4],
            bottomings: [EventLog::default(); 4],
            substeps_capped: false,
            warnings: Vec::new(),
            scratch: vec![0.0; n_tire + 3],
            carried_planes: None,
        };
        v.gearbox = Gearbox::for_speed(&v.params.driveline, init.speed, 0.2);
        v.settle(init, planes, &wheel_load)?;
        v.sample = v.evaluate(planes, 1e-3, Hub::Evaluate).0;
        v.sample_state = v.state;
        Ok(v)
    }

    /// Place the body so every tire carries its static load with zero travel, and spin
    /// each wheel at its free-rolling speed.
    fn settle(
        &mut self,
        init: InitialConditions,
        planes: &[EffectivePlane; 4],
        wheel_load: &[f64; 4],
    ) -> Result<(), VehicleError> {
        let heading = Vec3::new(init.yaw.cos(), init.yaw.sin(), 0.0);
        let r_yaw = Rot3::from_euler_angles(0.0, 0.0, init.yaw);
        let mut height = [0.0; 4];
        for i in 0..4 {
            let plane = planes[i];
            let r_EC = r_yaw * Rot3::from_euler_angles(self.kin(i, 0.0).camber_rotation, 0.0, 0.0);
            let input_at = |h: f64, omega: f64| TireInput {
                p_EC_E: plane.p_ER_E + plane.n_R_E.into_inner() * h,
                v_EC_E: heading * init.speed,
                r_EC,
                w_EC_E: Vec3::zeros(),
                omega_rim: omega,
                plane,
                pressure: self.corners[i].pressure,
            };
            let mut omega = 0.0;
            let mut h = 0.0;
            for _ in 0..4 {
                let fz = |h: f64| {
                    let input = input_at(h, omega);
                    let state = self.tire.initial_state(&input);
                    self.tire.evaluate(&state, &input).1.contact.fz
                };
                h = ringtire_tire::rest_height(fz, wheel_load[i], 1.5).ok_or_else(|| {
                    VehicleError::NoEquilibrium(format!(
                        "tire {} cannot carry {:.0} N",
                        WHEELS[i], wheel_load[i]
                    ))
                })?;
                let input = input_at(h, omega);
                let out = self
                    .tire
                    .evaluate(&self.tire.initial_state(&input), &input)
                    .1;
                omega = if out.contact.re > 0.0 {
                    init.speed / out.contact.re
                } else {
                    init.speed / h
                };
            }
            height[i] = plane.p_ER_E.z + h;
            self.state.spin[i] = omega;
            let design = self.params.axle(i).wheel_centre_height;
            if i % 2 == 0 && (h - design).abs() > WHEEL_SIZE_TOLERANCE {
                let axle = if i < 2 { "front" } else { "rear" };
                self.warnings.push(format!(
                    "the tire's loaded radius at the {axle} static load is {h:.3} m, {:+.3} m \
                     from {axle}.wheel_centre_height_m = {design:.3} m: the car stands that much \
                     off its design height, with the vehicle file's heights and kinematics still \
                     those of its design wheel (adjust them for this tire)",
                    h - design
                ));
            }
        }
        let m = &self.params.mass;
        let (zf, zr) = (self.corners[0].design.z, self.corners[2].design.z);
        let hf = 0.5 * (height[0] + height[1]);
        let hr = 0.5 * (height[2] + height[3]);
        let pitch = ((hr - hf - (zr - zf)) / m.wheelbase).asin();
        let z = hf + m.cg_to_front_axle * pitch.sin() - zf * pitch.cos();
        self.state.q_EB = UnitQuaternion::from_euler_angles(0.0, pitch, init.yaw);
        self.state.p_E.z = z;
        self.state.v_B = self
            .state
            .q_EB
            .inverse_transform_vector(&(heading * init.speed));
        let inputs = self.tire_inputs(planes);
        for i in 0..4 {
            self.tire_state[i] = self.tire.initial_state(&inputs[i]);
        }
        Ok(())
    }

    fn kin(&self, i: usize, s: f64) -> crate::suspension::CornerKinematics {
        kinematics(
            self.params.axle(i),
            VehicleParams::side(i),
            self.corners[i].design,
            s,
        )
    }

    /// Steer angle (about body z) and camber rotation (about body x) of every wheel,
    /// the rack travel and the steer rates, from the state and the steering wheel.
    fn wheel_angles_with(
        &self,
        st: &ChassisState,
        kins: &[crate::suspension::CornerKinematics; 4],
    ) -> ([f64; 4], [f64; 4], f64, [f64; 2]) {
        let p = &self.params;
        let trail = p.steering.mechanical_trail;
        let m_kingpin: f64 = (0..2)
            .map(|i| st.compliance_force[i].z - trail * st.compliance_force[i].y)
            .sum();
        let (front, gain, rack) = road_wheel_angles(
            &p.steering,
            self.steering_ratio,
            self.steering_wheel,
            m_kingpin,
        );
        let mut steer = [0.0; 4];
        let mut camber = [0.0; 4];
        for i in 0..4 {
            let c = &p.axle(i).compliance;
            let kin = &kins[i];
            let f = st.compliance_force[i];
            let side = VehicleParams::side(i);
            let rack_steer = if i < 2 { front[i] } else { 0.0 };
            steer[i] = rack_steer
                + kin.toe_steer
                + c.steer_per_lateral * f.y
                + side * c.toe_in_per_braking * f.x;
            camber[i] = kin.camber_rotation + c.camber_per_lateral * f.y;
        }
        (
            steer,
            camber,
            rack,
            [gain[0] * self.steering_rate, gain[1] * self.steering_rate],
        )
    }

    /// The tire input of wheel `i` at `st` (body orientation `r_EB`) on `plane`, its carrier
    /// at `r_BC` in the body, with the front wheels' steer rates `steer_rate` [rad/s].
    #[allow(clippy::too_many_arguments)]
    fn tire_input_with(
        &self,
        i: usize,
        st: &ChassisState,
        r_EB: &Rot3,
        plane: EffectivePlane,
        steer_rate: [f64; 2],
        r_BC: &Rot3,
        kin: &crate::suspension::CornerKinematics,
    ) -> TireInput {
        let v_B = st.v_B + st.w_B.cross(&kin.r) + kin.dr_ds * st.travel_rate[i];
        let dsteer = if i < 2 { steer_rate[i] } else { 0.0 };
        let w_B = st.w_B + kin.drot_ds * st.travel_rate[i] + Vec3::z() * dsteer;
        TireInput {
            p_EC_E: st.p_E + r_EB * kin.r,
            v_EC_E: r_EB * v_B,
            r_EC: r_EB * r_BC,
            w_EC_E: r_EB * w_B,
            omega_rim: st.spin[i],
            plane,
            pressure: self.corners[i].pressure,
        }
    }

    /// One evaluation of all forces and accelerations at the current state, and the corner
    /// kinematics and wheel angles it used (the set-up a [`Hub::Mean`] pass takes).
    fn evaluate(
        &mut self,
        planes: &[EffectivePlane; 4],
        h: f64,
        hub: Hub<'_>,
    ) -> (Evaluation, SetUp) {
        let st = self.state;
        let p = &self.params;
        let set_up = match hub {
            Hub::Mean(_, set_up) => *set_up,
            _ => {
                let kins = match hub {
                    Hub::Deferred(Some(carriers)) => carriers.kins,
                    _ => self.corner_kinematics(&st),
                };
                (kins, self.wheel_angles_with(&st, &kins))
            }
        };
        let (kins, (steer, camber, rack, steer_rate)) = set_up;
        let r_EB = st.q_EB.to_rotation_matrix();
        let r_BE = r_EB.inverse();
        let g_B = r_BE * Vec3::new(0.0, 0.0, -GRAVITY);
        let braking = self.controls.brake_pressure.iter().any(|&b| b > 1e4);
        let (engine_speed, t_drive) = drive_torque(
            &p.driveline,
            self.gearbox.gear,
            self.controls.throttle,
            braking,
            0.5 * (st.spin[0] + st.spin[1]),
        );
        let mut ev = Evaluation {
            steer,
            camber_rotation: camber,
            engine_speed,
            rack,
            ..Default::default()
        };
        // The travel block of the 10 × 10 mass matrix is diagonal (each unsprung mass moves
        // on its own path), so the body block is solved through its Schur complement:
        // [A B; Bᵀ D] with B's column i = mᵢ uᵢ, uᵢ = (eᵢ, rᵢ × eᵢ), D = diag(mᵢ eᵢ·eᵢ).
        let mut path = [SVector::<f64, 6>::zeros(); 4];
        let mut path_norm = [0.0; 4];
        let mut q_travel = [0.0; 4];
        let ms = p.mass.mass;
        let inertia = SMatrix::<f64, 3, 3>::new(
            p.mass.ixx,
            0.0,
            -p.mass.ixz,
            0.0,
            p.mass.iyy,
            0.0,
            -p.mass.ixz,
            0.0,
            p.mass.izz,
        );
        let wv = st.w_B.cross(&st.v_B);
        let mut force = ms * g_B;
        let mut moment = -st.w_B.cross(&(inertia * st.w_B));
        if p.aero.enabled {
            force.x -= 0.5 * p.aero.air_density * p.aero.drag_area * st.v_B.x.abs() * st.v_B.x;
        }
        let mut m_total = ms;
        let mut rot = inertia;
        let mut coupling = SMatrix::<f64, 3, 3>::zeros();
        let (arb_f, arb_r) = (
            anti_roll_bar(&p.front, st.travel[0], st.travel[1]),
            anti_roll_bar(&p.rear, st.travel[2], st.travel[3]),
        );
        let arb = [arb_f.0, arb_f.1, arb_r.0, arb_r.1];
        let stateful = <T::State as OdeState>::LEN > 0;
        // The wheels' held inputs are set up for their RK4 by the evaluation at the start of
        // a step; the mean-wrench pass at the same state would only write them again.
        let sets_up = stateful && !matches!(hub, Hub::Mean(..));
        for i in 0..4 {
            let c = self.corners[i];
            let kin = kins[i];
            // The mean-wrench pass reads only the carrier's orientation, which the set-up
            // held for the wheel's RK4.
            let input = match hub {
                Hub::Mean(..) if stateful => self.held[i].input,
                _ => {
                    let r_BC = match hub {
                        Hub::Deferred(Some(carriers)) => carriers.rotation(i, steer[i], camber[i]),
                        _ => carrier_in_body(steer[i], camber[i]),
                    };
                    self.tire_input_with(i, &st, &r_EB, planes[i], steer_rate, &r_BC, &kin)
                }
            };
            let out = match hub {
                Hub::Evaluate => self.tire.evaluate(&self.tire_state[i], &input).1,
                Hub::Deferred(_) => TireOutput::default(),
                Hub::Mean(..) => self.sample.tire[i],
            };
            let spin_axis = input.r_EC * Vec3::y();
            let t_tire = out.m_hub_E.dot(&spin_axis);
            let t_d = if i < 2 { t_drive } else { 0.0 };
            let gain = if i < 2 {
                p.brakes.front_gain
            } else {
                p.brakes.rear_gain
            };
            let capacity = gain * st.brake_pressure[i];
            let (t_b, i_eff, drift) = if stateful {
                // The spin is integrated with the tire state in `step` (RK4); the brake is
                // the rig's friction rule with the lock decided after each step.
                if sets_up {
                    self.held[i] = HeldWheel {
                        input,
                        drive: t_d,
                        capacity,
                        travel: HeldTravel::default(),
                    };
                }
                let t_b = ring_brake_torque(self.locked[i], capacity, t_tire + t_d, st.spin[i]);
                (t_b, c.spin_inertia, 0.0)
            } else {
                // Spin stiffness ∂T/∂ω by a one-sided difference (for the implicit spin
                // update), refreshed every step while the tire is braked or slips
                // (|κ| > 2 %), else every SPIN_STIFFNESS_REFRESH steps (it then changes
                // only with speed and load).
                let nonlinear = out.contact.kappa.abs() > 0.02 || st.brake_pressure[i] > 1e4;
                if nonlinear || self.spin_stiffness_age[i] >= SPIN_STIFFNESS_REFRESH {
                    let d_omega = 1e-3 * st.spin[i].abs().max(1.0);
                    let perturbed = TireInput {
                        omega_rim: st.spin[i] + d_omega,
                        ..input
                    };
                    let t_perturbed = self
                        .tire
                        .evaluate(&self.tire_state[i], &perturbed)
                        .1
                        .m_hub_E
                        .dot(&spin_axis);
                    self.spin_stiffness[i] = ((t_perturbed - t_tire) / d_omega).min(0.0);
                    self.spin_stiffness_age[i] = 0;
                } else {
                    self.spin_stiffness_age[i] += 1;
                }
                let i_eff = c.spin_inertia - h * self.spin_stiffness[i];
                // The tire torque's change over the step from everything but the spin,
                // extrapolated from the last step's (the spin's own change is implicit):
                // the update is implicit Euler with the forcing at the end of the step,
                // which removes the lag of h that a held forcing gives the spin.
                // Not across a lift-off or touchdown (the torque jumps there).
                let touch_changed = (out.contact.fz <= 0.0) != self.lift_offs[i].holds();
                let drift = match self.spin_history {
                    Some((torque, spin, h_last)) if !touch_changed => {
                        (t_tire - torque[i] - self.spin_stiffness[i] * (st.spin[i] - spin[i]))
                            * (h / h_last)
                    }
                    _ => 0.0,
                };
                (
                    brake_torque(capacity, t_tire + t_d + drift, st.spin[i], i_eff, h),
                    i_eff,
                    drift,
                )
            };
            ev.spin_accel[i] = (t_tire + t_d + t_b + drift) / i_eff;
            ev.spin_torque[i] = t_tire;
            ev.drive[i] = t_d;
            ev.brake[i] = t_b;
            ev.tire[i] = out;
            // Kane's equations: hub wrench on the unsprung point mass and the carrier.
            let (f_hub, m_carrier) = match hub {
                Hub::Mean(w, _) => {
                    ev.brake[i] = w[i].brake;
                    (w[i].force, w[i].moment - w[i].spin * spin_axis)
                }
                _ => (out.f_hub_E, out.m_hub_E - (t_tire + t_b + t_d) * spin_axis),
            };
            let f_B = r_BE * f_hub;
            let m_B = r_BE * m_carrier;
            let (r, e) = (kin.r, kin.dr_ds);
            let ci = st.w_B.cross(&st.w_B.cross(&r)) + 2.0 * st.w_B.cross(&(e * st.travel_rate[i]));
            let mi = c.mass;
            m_total += mi;
            coupling += mi * skew(&r);
            rot -= mi * skew(&r) * skew(&r);
            force += f_B + mi * g_B - mi * ci;
            moment += r.cross(&(f_B + mi * g_B)) + m_B - mi * r.cross(&(wv + ci));
            let re = r.cross(&e);
            path[i] = SVector::<f64, 6>::new(e.x, e.y, e.z, re.x, re.y, re.z);
            path_norm[i] = e.dot(&e);
            let axle = p.axle(i);
            let q_susp = match hub {
                Hub::Mean(w, _) => w[i].suspension,
                _ => {
                    elastic_force(axle, c.spring_preload, st.travel[i], st.travel_rate[i]) + arb[i]
                }
            };
            let q_held = mi * (g_B.dot(&e) - e.dot(&(wv + ci)));
            q_travel[i] = f_B.dot(&e) + m_B.dot(&kin.drot_ds) + q_susp + q_held;
            if sets_up {
                // The body's acceleration over the step, estimated by the last step's.
                let a_body = &self.sample;
                let u_a = e.dot(&a_body.body_accel) + re.dot(&a_body.body_ang_accel);
                let other = i ^ 1;
                self.held[i].travel = HeldTravel {
                    path_E: r_EB * e,
                    turn_E: r_EB * kin.drot_ds,
                    travel: st.travel[i],
                    rate: st.travel_rate[i],
                    other: st.travel[other],
                    other_rate: st.travel_rate[other],
                    held_force: q_held - mi * u_a,
                    mass: mi * path_norm[i],
                };
            }
        }
        if matches!(hub, Hub::Deferred(_)) {
            // Only the set-up: the chassis is solved with the wheels' mean wrenches.
            return (ev, set_up);
        }
        force -= m_total * wv;
        let mut schur = SMatrix::<f64, 6, 6>::zeros();
        for r in 0..3 {
            for k in 0..3 {
                schur[(r, k)] = if r == k { m_total } else { 0.0 };
                schur[(r, 3 + k)] = -coupling[(r, k)];
                schur[(3 + r, k)] = coupling[(r, k)];
                schur[(3 + r, 3 + k)] = rot[(r, k)];
            }
        }
        let mut rhs =
            SVector::<f64, 6>::new(force.x, force.y, force.z, moment.x, moment.y, moment.z);
        // S = A − B D⁻¹ Bᵀ, right-hand side f − B D⁻¹ g.
        for i in 0..4 {
            let (u, n) = (&path[i], path_norm[i]);
            // Only the lower triangle: the Cholesky factorisation reads no other element.
            let su = (self.corners[i].mass / n) * u;
            for k in 0..6 {
                for r in k..6 {
                    schur[(r, k)] -= su[r] * u[k];
                }
            }
            rhs -= (q_travel[i] / n) * u;
        }
        let accel = match schur.cholesky() {
            Some(ch) => ch.solve(&rhs),
            None => SVector::<f64, 6>::from_element(f64::NAN),
        };
        for i in 0..4 {
            let mi = self.corners[i].mass;
            ev.travel_accel[i] = (q_travel[i] - mi * path[i].dot(&accel)) / (mi * path_norm[i]);
        }
        ev.body_accel = Vec3::new(accel[0], accel[1], accel[2]);
        ev.body_ang_accel = Vec3::new(accel[3], accel[4], accel[5]);
        (ev, set_up)
    }

    /// Advance by `h` [s] with `controls` held, each wheel on its effective plane
    /// `planes` (FL, FR, RL, RR; e.g. from the enveloping model at [`Self::wheel_centres`]).
    ///
    /// After the step, [`Self::sample`] reports the evaluation made at the start of the
    /// step, at [`Self::sample_time`] (outputs y_n = g(x_n, u_n)); with a tire that has a
    /// state (rigid ring) its accelerations are those applied over the step, from the
    /// wheels' mean wrench (`docs/vehicle.md`, integration). With a stateless tire the
    /// sample's body velocities are those predicted to the start of the step (the state
    /// holds the leapfrog's half-step velocities; [`Self::measurements`] reports the
    /// predicted ones too), and a step whose h times the tires' slip rate exceeds
    /// `SLIP_RATE_STEP` (0.2) is split into equal sub-steps (the sample is the first one's).
    pub fn step(
        &mut self,
        h: f64,
        controls: &Controls,
        planes: &[EffectivePlane; 4],
    ) -> Result<(), VehicleError> {
        self.carried_planes = None;
        let paths = planes.map(PlanePath::held);
        self.set_controls(h, controls)?;
        let k = self.substeps(h);
        if k == 1 {
            return self.advance(h, &paths, None);
        }
        // Equal sub-steps, the controls held; the sample stays the first one's (the
        // start of the step).
        let t_end = self.time + h;
        let h_sub = h / k as f64;
        self.advance(h_sub, &paths, None)?;
        let first = (self.sample, self.sample_state, self.sample_time);
        for _ in 1..k {
            self.advance(h_sub, &paths, None)?;
        }
        (self.sample, self.sample_state, self.sample_time) = first;
        self.time = t_end;
        Ok(())
    }

    /// Sub-steps for a step of `h` [s] with a stateless tire: the tires' slip forces act on
    /// the body through the slip stiffness over the regularised speed max(|V|, VXLOW),
    /// explicitly, at a rate λ ≈ Σ (∂Fx/∂Vsx) / m with ∂Fx/∂Vsx = −(∂T/∂ω)/Re² from the
    /// spin stiffness; the step is split so that each part has h·λ ≤
    /// [`SLIP_RATE_STEP`] (one part at road speeds, several near standstill).
    fn substeps(&mut self, h: f64) -> usize {
        if <T::State as OdeState>::LEN > 0 {
            return 1;
        }
        let damping: f64 = (0..4)
            .map(|i| {
                let re = self.sample.tire[i].contact.re;
                if re > 0.0 {
                    -self.spin_stiffness[i] / (re * re)
                } else {
                    0.0
                }
            })
            .sum();
        let parts = (h * damping / self.total_mass() / SLIP_RATE_STEP).ceil();
        if parts > MAX_SUBSTEPS as f64 && !self.substeps_capped {
            self.substeps_capped = true;
            self.warnings.push(format!(
                "step {h} s needs {parts} sub-steps for the tires' low-speed slip rate at \
                 t = {:.3} s; capped at {MAX_SUBSTEPS} (h·λ = {:.2} > {SLIP_RATE_STEP}): use a \
                 shorter step",
                self.time,
                parts * SLIP_RATE_STEP / MAX_SUBSTEPS as f64
            ));
        }
        if parts > 1.0 {
            (parts as usize).min(MAX_SUBSTEPS)
        } else {
            1
        }
    }

    /// Advance by `h` [s] with `controls` held over `road`, each wheel seeing it through
    /// its `contacts` entry (FL, FR, RL, RR): the effective plane is evaluated at the
    /// wheel's poses at the start, middle and end of the step (RK4's stage times; the
    /// body moving on at its velocity) with the contact patch of the last tire outputs,
    /// and interpolated in between, as on the fixed-axle rig (`Rig::step_on`). The end
    /// planes are the next step's start planes, so each step updates every enveloper
    /// twice. A tire without a state is evaluated once per step: it gets the plane under
    /// the wheel now ([`Self::update_planes`] and [`Self::step`]).
    pub fn step_on<R: Road + ?Sized>(
        &mut self,
        h: f64,
        controls: &Controls,
        road: &R,
        contacts: &mut [RoadContact; 4],
    ) -> Result<(), VehicleError> {
        if <T::State as OdeState>::LEN == 0 {
            let mut planes = [EffectivePlane::level(0.0); 4];
            self.update_planes(road, contacts, &mut planes);
            return self.step(h, controls, &planes);
        }
        let st = &self.current_state();
        let carriers = self.carriers(st);
        let now = self.tire_inputs_of(st, &carriers, &[EffectivePlane::level(0.0); 4]);
        let carried = self.carried_planes.take();
        let paths: [PlanePath; 4] = std::array::from_fn(|i| {
            let pose = |tau: f64| WheelPose {
                p_EC_E: now[i].p_EC_E + tau * now[i].v_EC_E,
                v_EC_E: now[i].v_EC_E,
                r_EC: Rot3::from_scaled_axis(tau * now[i].w_EC_E) * now[i].r_EC,
            };
            let c = self.sample.tire[i].contact;
            let poses = [pose(0.0), pose(0.5 * h), pose(h)];
            let start = carried.map(|p| p[i]);
            PlanePath::staged(
                &mut contacts[i],
                road,
                self.time,
                h,
                &poses,
                c.a,
                c.b,
                start,
            )
        });
        self.step_along(h, controls, &paths, &carriers)?;
        self.carried_planes = Some(paths.map(|p| *p.end()));
        Ok(())
    }

    /// [`Self::step`] with each wheel's plane over the step from `paths`, `carriers` the
    /// corner kinematics and carriers at the state.
    fn step_along(
        &mut self,
        h: f64,
        controls: &Controls,
        paths: &[PlanePath; 4],
        carriers: &Carriers,
    ) -> Result<(), VehicleError> {
        self.set_controls(h, controls)?;
        self.advance(h, paths, Some(carriers))
    }

    /// Take `controls` for a step of `h` [s] (the steering rate over the step).
    fn set_controls(&mut self, h: f64, controls: &Controls) -> Result<(), VehicleError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(VehicleError::BadParameter {
                key: "step_s".into(),
                value: h,
                expected: "a finite step > 0".into(),
            });
        }
        let sw = controls.steering_wheel_angle;
        self.steering_rate = if self.time > 0.0 {
            (sw - self.steering_wheel) / h
        } else {
            0.0
        };
        self.steering_wheel = if sw.is_finite() { sw } else { 0.0 };
        self.controls = *controls;
        self.controls.throttle = if controls.throttle.is_finite() {
            controls.throttle.clamp(0.0, 1.0)
        } else {
            0.0
        };
        Ok(())
    }

    /// Advance by `h` [s] under the controls taken, each wheel's plane from `paths`
    /// (`carriers`: the corner kinematics and carriers at the state, if the caller has them).
    fn advance(
        &mut self,
        h: f64,
        paths: &[PlanePath; 4],
        carriers: Option<&Carriers>,
    ) -> Result<(), VehicleError> {
        let planes = &paths.map(|p| *p.start());
        let controls = self.controls;
        let n = <T::State as OdeState>::LEN;
        let held = (self.state.v_B, self.state.w_B);
        if n == 0 {
            (self.state.v_B, self.state.w_B) = self.predicted_velocities();
        }
        let hub = if n > 0 {
            Hub::Deferred(carriers)
        } else {
            Hub::Evaluate
        };
        let (mut ev, set_up) = self.evaluate(planes, h, hub);
        self.sample = ev;
        self.sample_state = self.state;
        self.sample_time = self.time;
        // Leapfrog kick of the body: its velocities move from half a step before t to
        // half a step after it with the accelerations at t (a full step with a tire that
        // has a state, whose wheel RK4 starts from the body's velocity at t).
        let kick = if n == 0 {
            self.spin_history = Some((ev.spin_torque, self.state.spin, h));
            self.kick_accel = (ev.body_accel, ev.body_ang_accel);
            (self.state.v_B, self.state.w_B) = held;
            let kick = self.half_kick + 0.5 * h;
            self.half_kick = 0.5 * h;
            kick
        } else {
            h
        };
        let mut hub = None;
        if n > 0 {
            // Tire states with the rim spins and wheel travels: RK4 over the step, one
            // wheel at a time (its first stage gives the start-of-step outputs); the
            // chassis then moves under the wheels' mean wrench over the step.
            let wrench: [HubWrench; 4] =
                std::array::from_fn(|i| self.advance_wheel(i, h, &paths[i]));
            ev = self.evaluate(planes, h, Hub::Mean(&wrench, &set_up)).0;
            self.sample = ev;
            hub = Some(wrench);
        }
        let st = &mut self.state;
        // Velocities first (the kick), positions with the new velocities.
        st.v_B += kick * ev.body_accel;
        st.w_B += kick * ev.body_ang_accel;
        for i in 0..4 {
            st.travel_rate[i] += h * ev.travel_accel[i];
            st.travel[i] += h * st.travel_rate[i];
        }
        if let Some(hub) = &hub {
            // The travel as integrated with the tire, corrected for the difference of the
            // body's acceleration from its estimate (constant over the step: the rate
            // changes by h·Δa, the travel by h²/2·Δa).
            for i in 0..4 {
                st.travel[i] = hub[i].travel + 0.5 * h * (st.travel_rate[i] - hub[i].travel_rate);
            }
        }
        if n == 0 {
            for i in 0..4 {
                st.spin[i] += h * ev.spin_accel[i];
            }
        }
        if n == 0 {
            // Leapfrog: the half-step velocity carried at the half-step orientation.
            let turn = UnitQuaternion::from_scaled_axis(0.5 * h * st.w_B);
            let q_half = st.q_EB * turn;
            st.p_E += h * (q_half * st.v_B);
            st.q_EB = UnitQuaternion::new_normalize((q_half * turn).into_inner());
        } else {
            st.p_E += h * (st.q_EB * st.v_B);
            st.q_EB = UnitQuaternion::new_normalize(
                (st.q_EB * UnitQuaternion::from_scaled_axis(h * st.w_B)).into_inner(),
            );
        }
        let p = &self.params;
        if self.lag_gains.0 != h {
            let compliance = [p.front.compliance.lag, p.rear.compliance.lag];
            let gains = compliance.map(|tau| lag_gain(tau, h));
            self.lag_gains = (
                h,
                lag_gain(p.brakes.lag, h),
                gains,
                // x(h) − x(0) per unit input rate of a lag whose input varies linearly:
                // h − τ(1 − e^(−h/τ)).
                [0, 1].map(|k| h - compliance[k] * gains[k]),
            );
        }
        let (_, brake_gain, compliance_gain, compliance_ramp) = self.lag_gains;
        let compliance_input = ev
            .tire
            .map(|t| Vec3::new(t.contact.fx, t.contact.fy, t.contact.mz));
        let input_rate = match self.compliance_input {
            Some((last, h_last)) if n == 0 => std::array::from_fn(|i| {
                // held across a lift-off or touchdown (the forces jump there)
                if (ev.tire[i].contact.fz <= 0.0) == self.lift_offs[i].holds() {
                    (compliance_input[i] - last[i]) / h_last
                } else {
                    Vec3::zeros()
                }
            }),
            _ => [Vec3::zeros(); 4],
        };
        if n == 0 {
            self.compliance_input = Some((compliance_input, h));
        }
        for i in 0..4 {
            let target = if controls.brake_pressure[i].is_finite() {
                controls.brake_pressure[i].clamp(0.0, p.brakes.max_pressure)
            } else {
                0.0
            };
            st.brake_pressure[i] += brake_gain * (target - st.brake_pressure[i]);
            st.compliance_force[i] += compliance_gain[i / 2]
                * (compliance_input[i] - st.compliance_force[i])
                + compliance_ramp[i / 2] * input_rate[i];
        }
        self.time += h;
        // Forward speed in the heading frame (as `measurements().speed`): the body x axis
        // projected on the ground gives the heading.
        let st = &self.state;
        let x_E = st.q_EB * Vec3::x();
        let v_E = st.q_EB * self.predicted_velocities().0;
        let speed = (x_E.x * v_E.x + x_E.y * v_E.y) / x_E.xy().norm();
        let braking = controls.brake_pressure.iter().any(|&b| b > 1e4);
        self.gearbox.update(
            &self.params.driveline,
            self.time,
            speed,
            self.controls.throttle,
            braking,
        );
        for i in 0..4 {
            let off = ev.tire[i].contact.fz <= 0.0;
            self.lift_offs[i].note(off, self.sample_time);
            self.bottomings[i].note(ev.tire[i].contact.bottomed, self.sample_time);
        }
        let yaw = self.state.q_EB.euler_angles().2;
        let jump = yaw - self.last_yaw;
        if jump > std::f64::consts::PI {
            self.yaw_turns -= 1.0;
        } else if jump < -std::f64::consts::PI {
            self.yaw_turns += 1.0;
        }
        self.last_yaw = yaw;
        self.yaw_of = Some(self.state.q_EB);
        self.check_finite(h)
    }

    /// Advance wheel `i`'s tire state, rim spin and travel over `h` (RK4 on
    /// [`WheelSystem`]), then
    /// lock or release the brake as the fixed-axle rig does: a rim whose spin crosses zero
    /// (or would within a step of full brake deceleration) is held at exactly ω = 0 while
    /// the torque needed to hold it stays within the brake's capacity.
    fn advance_wheel(&mut self, i: usize, h: f64, path: &PlanePath) -> HubWrench {
        let n = <T::State as OdeState>::LEN;
        let mut wheel = WheelSystem {
            tire: &self.tire,
            held: &self.held[i],
            inertia: self.corners[i].spin_inertia,
            locked: self.locked[i],
            axle: self.params.axle(i),
            spring_preload: self.corners[i].spring_preload,
            left: VehicleParams::side(i) > 0.0,
            path,
            t0: self.time,
            stage: Cell::new(0),
            mean: Cell::new((Vec3::zeros(), Vec3::zeros(), 0.0, 0.0)),
            start: Cell::from_mut(&mut self.sample.tire[i]),
        };
        let before = if wheel.locked {
            0.0
        } else {
            self.state.spin[i]
        };
        let y = &mut self.scratch;
        self.tire_state[i].pack(&mut y[..n]);
        y[n] = before;
        y[n + 1] = self.state.travel[i];
        y[n + 2] = self.state.travel_rate[i];
        self.integrator.step(&wheel, 0.0, h, y);
        let state = T::State::unpack(&y[..n]);
        let (travel, travel_rate) = (y[n + 1], y[n + 2]);
        let capacity = wheel.held.capacity;
        let mut omega = if wheel.locked { 0.0 } else { y[n] };
        let holding = |w: &WheelSystem<'_, T>| {
            let input = w.input_at(h, 0.0, travel, travel_rate);
            w.spin_torque(&state, &input).abs() <= capacity
        };
        if wheel.locked {
            wheel.locked = capacity > 0.0 && holding(&wheel);
        } else if capacity > 0.0
            && (omega * before <= 0.0 || omega.abs() < capacity * h / wheel.inertia)
        {
            wheel.locked = true;
            if holding(&wheel) {
                omega = 0.0;
            } else {
                wheel.locked = false;
            }
        }
        self.locked[i] = wheel.locked;
        self.tire_state[i] = state;
        self.state.spin[i] = omega;
        // The rim's angular impulse over the step fixes the mean brake torque (the lock
        // included); the tire's wrench is the RK4-weighted mean of its stages.
        let (force, moment, t_tire, suspension) = wheel.mean.get();
        let spin = wheel.inertia * (omega - before) / h;
        HubWrench {
            force,
            moment,
            spin,
            brake: spin - t_tire - wheel.held.drive,
            suspension,
            travel,
            travel_rate,
        }
    }

    /// The body's velocity and angular velocity in B [m/s, rad/s] at the time of the
    /// state's positions: the leapfrog's half-step velocities moved on by half a step with
    /// the last evaluation's accelerations (the state's own with a tire that has a state).
    fn predicted_velocities(&self) -> (Vec3, Vec3) {
        let (k, (a, alpha)) = (self.half_kick, self.kick_accel);
        (self.state.v_B + k * a, self.state.w_B + k * alpha)
    }

    /// The state with the body velocities at its positions' time (the leapfrog's
    /// half-step velocities predicted on; the state itself with a tire that has a state).
    fn current_state(&self) -> ChassisState {
        let (v_B, w_B) = self.predicted_velocities();
        ChassisState {
            v_B,
            w_B,
            ..self.state
        }
    }

    /// An error when the state after a step of `h` [s] is not finite.
    fn check_finite(&self, h: f64) -> Result<(), VehicleError> {
        let st = &self.state;
        let ok = st
            .p_E
            .iter()
            .chain(st.v_B.iter())
            .chain(st.w_B.iter())
            .all(|v| v.is_finite())
            && st.q_EB.coords.iter().all(|v| v.is_finite())
            && st
                .travel
                .iter()
                .chain(&st.travel_rate)
                .chain(&st.spin)
                .all(|v| v.is_finite());
        if ok {
            Ok(())
        } else {
            Err(VehicleError::NonFinite {
                time_s: self.time,
                step_s: h,
            })
        }
    }

    /// The tire inputs of the current state on `planes` (FL, FR, RL, RR).
    pub fn tire_inputs(&self, planes: &[EffectivePlane; 4]) -> [TireInput; 4] {
        let st = &self.current_state();
        self.tire_inputs_of(st, &self.carriers(st), planes)
    }

    /// The corner kinematics at the travels of `st`.
    fn corner_kinematics(&self, st: &ChassisState) -> Kinematics {
        std::array::from_fn(|i| self.kin(i, st.travel[i]))
    }

    /// The corner kinematics and the wheel carriers at `st` (the steering wheel's angle
    /// as taken).
    fn carriers(&self, st: &ChassisState) -> Carriers {
        let kins = self.corner_kinematics(st);
        let (steer, camber, _, _) = self.wheel_angles_with(st, &kins);
        Carriers {
            kins,
            steer,
            camber,
            r_BC: std::array::from_fn(|i| carrier_in_body(steer[i], camber[i])),
        }
    }

    /// The tire inputs of `st` with its corner kinematics and carriers on `planes`, the
    /// steer rates left out.
    fn tire_inputs_of(
        &self,
        st: &ChassisState,
        carriers: &Carriers,
        planes: &[EffectivePlane; 4],
    ) -> [TireInput; 4] {
        let r_EB = st.q_EB.to_rotation_matrix();
        std::array::from_fn(|i| {
            self.tire_input_with(
                i,
                st,
                &r_EB,
                planes[i],
                [0.0; 2],
                &carriers.r_BC[i],
                &carriers.kins[i],
            )
        })
    }

    /// Update `planes` (FL, FR, RL, RR) to the effective road planes under the wheels at
    /// the current state: each wheel's `contacts` entry (enveloping model or single point)
    /// at the wheel's pose, with the contact-patch size of the last tire outputs. Call it
    /// before each [`Self::step`]; the plane is then held over the step (first order in
    /// h; [`Self::step_on`] evaluates it at RK4's stage positions instead).
    pub fn update_planes<R: Road + ?Sized>(
        &self,
        road: &R,
        contacts: &mut [RoadContact; 4],
        planes: &mut [EffectivePlane; 4],
    ) {
        let inputs = self.tire_inputs(planes);
        for i in 0..4 {
            let c = self.sample.tire[i].contact;
            planes[i] = contacts[i].plane(road, &WheelPose::of(&inputs[i]), c.a, c.b);
        }
    }

    pub(crate) fn state_mut(&mut self) -> &mut ChassisState {
        &mut self.state
    }

    /// Vertical acceleration in E [m/s²], pitch acceleration [rad/s²] and travel
    /// accelerations [m/s²] at the current state (for the ride linearisation).
    pub(crate) fn ride_accelerations(
        &mut self,
        planes: &[EffectivePlane; 4],
    ) -> (f64, f64, [f64; 4]) {
        let ev = self.evaluate(planes, 1e-3, Hub::Evaluate).0;
        let a_E = self.state.q_EB * (ev.body_accel + self.state.w_B.cross(&self.state.v_B));
        (a_E.z, ev.body_ang_accel.y, ev.travel_accel)
    }

    pub(crate) fn corner(&self, i: usize) -> &Corner {
        &self.corners[i]
    }

    /// Simulated time of the state [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Time of the values [`Self::sample`] reports [s].
    pub fn sample_time(&self) -> f64 {
        self.sample_time
    }

    /// The chassis state (with a stateless tire its body velocities are the leapfrog's,
    /// half a step before the positions' time; [`Self::measurements`] has them at it).
    pub fn state(&self) -> &ChassisState {
        &self.state
    }

    /// The parameters.
    pub fn params(&self) -> &VehicleParams {
        &self.params
    }

    /// The tire model.
    pub fn tire(&self) -> &T {
        &self.tire
    }

    /// Tire outputs of the last evaluation, FL, FR, RL, RR.
    pub fn tire_outputs(&self) -> [TireOutput; 4] {
        self.sample.tire
    }

    /// Engaged gear (1 = first).
    pub fn gear(&self) -> usize {
        self.gearbox.gear + 1
    }

    /// Warnings of the run: those collected as they arose, then per wheel its lift-offs and
    /// bottomings (each kind one line: when first and last, how often).
    pub fn warnings(&self) -> Vec<String> {
        let events = (0..4).flat_map(|i| {
            [
                self.lift_offs[i].message(&format!("wheel {} left the ground", WHEELS[i])),
                self.bottomings[i].message(&format!(
                    "wheel {} bottomed (loaded radius below RIM_RADIUS + BOTTOM_OFFST)",
                    WHEELS[i]
                )),
            ]
        });
        self.warnings
            .iter()
            .cloned()
            .chain(events.flatten())
            .collect()
    }

    /// Wheel-centre positions in E [m], FL, FR, RL, RR (where the road planes are needed).
    pub fn wheel_centres(&self) -> [Vec3; 4] {
        let st = &self.state;
        let r = st.q_EB.to_rotation_matrix();
        std::array::from_fn(|i| st.p_E + r * self.kin(i, st.travel[i]).r)
    }

    /// Total vehicle mass including the tires' rim share [kg].
    pub fn total_mass(&self) -> f64 {
        self.params.mass.mass + self.corners.iter().map(|c| c.mass).sum::<f64>()
    }

    /// Horizontal distance from the front axle to the whole-vehicle CG [m].
    pub fn total_cg_to_front_axle(&self) -> f64 {
        let m = &self.params.mass;
        let front: f64 = self.corners[..2].iter().map(|c| c.mass).sum();
        let rear: f64 = self.corners[2..].iter().map(|c| c.mass).sum();
        (m.mass * m.cg_to_front_axle + rear * m.wheelbase) / (m.mass + front + rear)
    }

    /// Measurements for drivers and controllers (current state).
    pub fn measurements(&self) -> Measurements {
        let st = &self.current_state();
        let yaw_wrapped = match self.yaw_of {
            Some(q) if q.coords == st.q_EB.coords => self.last_yaw,
            _ => st.q_EB.euler_angles().2,
        };
        let v_E = st.q_EB * st.v_B;
        let a_E = st.q_EB
            * (self.sample.body_accel + self.sample_state.w_B.cross(&self.sample_state.v_B));
        let (c, s) = (yaw_wrapped.cos(), yaw_wrapped.sin());
        Measurements {
            time: self.time,
            position: [st.p_E.x, st.p_E.y],
            yaw: yaw_wrapped + std::f64::consts::TAU * self.yaw_turns,
            speed: c * v_E.x + s * v_E.y,
            lateral_speed: -s * v_E.x + c * v_E.y,
            yaw_rate: (st.q_EB * st.w_B).z,
            longitudinal_acceleration: c * a_E.x + s * a_E.y,
            lateral_acceleration: -s * a_E.x + c * a_E.y,
            wheel_spin: st.spin,
        }
    }

    /// Recorded channels (name, unit), in the order of [`Self::sample`].
    pub fn channels(&self) -> Vec<Channel> {
        let mut ch: Vec<Channel> = [
            ("x", "m"),
            ("y", "m"),
            ("z", "m"),
            ("vx", "m/s"),
            ("vy", "m/s"),
            ("vz", "m/s"),
            ("ax", "m/s^2"),
            ("ay", "m/s^2"),
            ("az", "m/s^2"),
            ("roll", "rad"),
            ("pitch", "rad"),
            ("yaw", "rad"),
            ("roll_rate", "rad/s"),
            ("pitch_rate", "rad/s"),
            ("yaw_rate", "rad/s"),
            ("steering_wheel_angle", "rad"),
            ("rack_travel", "m"),
            ("throttle", "-"),
            ("gear", "-"),
            ("engine_speed", "rad/s"),
        ]
        .iter()
        .map(|&(n, u)| Channel::new(n, u))
        .collect();
        let per_wheel: [(&str, &'static str); 14] = [
            ("road_wheel_angle", "rad"),
            ("camber_rotation", "rad"),
            ("fx", "N"),
            ("fy", "N"),
            ("fz", "N"),
            ("mx", "N m"),
            ("my", "N m"),
            ("mz", "N m"),
            ("slip_ratio", "-"),
            ("slip_angle", "rad"),
            ("wheel_speed", "rad/s"),
            ("brake_pressure", "Pa"),
            ("brake_torque", "N m"),
            ("travel", "m"),
        ];
        for (name, unit) in per_wheel {
            for w in WHEELS {
                ch.push(Channel::new(format!("{name}_{w}"), unit));
            }
        }
        ch
    }

    /// Write the channel values at [`Self::sample_time`] into `out` (same order as
    /// [`Self::channels`]; `out` must be at least that long).
    pub fn sample(&self, out: &mut [f64]) {
        let st = &self.sample_state;
        let ev = &self.sample;
        let (roll, pitch, yaw) = st.q_EB.euler_angles();
        let v_E = st.q_EB * st.v_B;
        let a_E = st.q_EB * (ev.body_accel + st.w_B.cross(&st.v_B));
        let (c, s) = (yaw.cos(), yaw.sin());
        let head = |v: &Vec3| [c * v.x + s * v.y, -s * v.x + c * v.y, v.z];
        let (vh, ah) = (head(&v_E), head(&a_E));
        let mut k = 0;
        let mut put = |v: f64| {
            out[k] = v;
            k += 1;
        };
        for v in [
            st.p_E.x, st.p_E.y, st.p_E.z, vh[0], vh[1], vh[2], ah[0], ah[1], ah[2], roll, pitch,
        ] {
            put(v);
        }
        put(yaw + std::f64::consts::TAU * self.yaw_turns);
        for v in [
            st.w_B.x,
            st.w_B.y,
            st.w_B.z,
            self.steering_wheel,
            ev.rack,
            self.controls.throttle,
            (self.gearbox.gear + 1) as f64,
            ev.engine_speed,
        ] {
            put(v);
        }
        let per_wheel: [&dyn Fn(usize) -> f64; 14] = [
            &|i| ev.steer[i],
            &|i| ev.camber_rotation[i],
            &|i| ev.tire[i].contact.fx,
            &|i| ev.tire[i].contact.fy,
            &|i| ev.tire[i].contact.fz,
            &|i| ev.tire[i].contact.mx,
            &|i| ev.tire[i].contact.my,
            &|i| ev.tire[i].contact.mz,
            &|i| ev.tire[i].contact.kappa,
            &|i| ev.tire[i].contact.alpha,
            &|i| st.spin[i],
            &|i| st.brake_pressure[i],
            &|i| ev.brake[i],
            &|i| st.travel[i],
        ];
        for f in per_wheel {
            for i in 0..4 {
                put(f(i));
            }
        }
    }
}
