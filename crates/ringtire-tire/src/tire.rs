//! The interface every tire model implements, and its plain-data inputs and outputs
//! (seed section "Inputs and Outputs").
//!
//! Frames: `E` earth (ISO 8855, z up), `C` the wheel carrier at the wheel centre (ISO-C:
//! x forward in the wheel plane, y along the spin axis to the left, z up when upright;
//! it steers and cambers with the knuckle but does not spin), `P` the contact point
//! (ISO-W). A vector `v_EC_E` is the velocity of C in E, expressed in E.
// Frame-tagged names (`p_EC_E`: point C in E, expressed in E) carry the frames.
#![allow(non_snake_case)]

use nalgebra::Unit;
use ringtire_core::{OdeState, Rot3, Vec3};

/// The effective road plane under one wheel, produced by the enveloping model (or
/// trivially by a flat road): seed Eq. (1), effective height w, slope βy, camber βx.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EffectivePlane {
    /// A point of the effective plane below the wheel centre, in E [m].
    pub p_ER_E: Vec3,
    /// Upward unit normal of the effective plane, in E.
    pub n_R_E: Unit<Vec3>,
    /// Rate of change of the effective plane's longitudinal slope βy [rad/s]; it shifts
    /// the effective rolling radius when rolling over obstacles (0 on an even road).
    pub d_beta_y_dt: f64,
    /// Friction scale of the surface [-] (1 = the tire's measured friction).
    pub friction: f64,
}

impl EffectivePlane {
    /// The level plane z = `height` with friction scale 1.
    pub fn level(height: f64) -> Self {
        Self {
            p_ER_E: Vec3::new(0.0, 0.0, height),
            n_R_E: Unit::new_unchecked(Vec3::z()),
            d_beta_y_dt: 0.0,
            friction: 1.0,
        }
    }
}

/// What a tire needs each evaluation: the axle (wheel-centre) motion, the rim spin, the
/// effective road plane and the inflation pressure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TireInput {
    /// Wheel-centre position in E [m].
    pub p_EC_E: Vec3,
    /// Wheel-centre velocity in E [m/s].
    pub v_EC_E: Vec3,
    /// Orientation of the wheel carrier C in E (includes steer, camber, body motion;
    /// excludes the spin of the rim).
    pub r_EC: Rot3,
    /// Angular velocity of the carrier C in E, expressed in E (excludes the spin) [rad/s].
    pub w_EC_E: Vec3,
    /// Spin rate of the rim relative to C about C's y axis [rad/s]; positive when
    /// rolling forward.
    pub omega_rim: f64,
    /// Effective road plane under the wheel.
    pub plane: EffectivePlane,
    /// Inflation pressure [Pa]; 0 (or not finite) takes the file's INFLPRES.
    pub pressure: f64,
}

impl TireInput {
    /// A wheel at rest with its centre at `p_EC_E` [m] in E: upright, unsteered, not
    /// spinning, over the level road z = 0, at the file's inflation pressure.
    pub fn at_rest(p_EC_E: Vec3) -> Self {
        Self {
            p_EC_E,
            v_EC_E: Vec3::zeros(),
            r_EC: Rot3::identity(),
            w_EC_E: Vec3::zeros(),
            omega_rim: 0.0,
            plane: EffectivePlane::level(0.0),
            pressure: 0.0,
        }
    }
}

/// Contact-point quantities in ISO-W with MF-Tyre sign conventions
/// (κ = −Vsx/Vx, tan α = Vsy/|Vx|, α > 0 gives Fy < 0).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactOutput {
    /// Longitudinal force Fx [N].
    pub fx: f64,
    /// Lateral force Fy [N].
    pub fy: f64,
    /// Vertical load Fz [N], ≥ 0 (0 when the wheel is off the ground).
    pub fz: f64,
    /// Overturning moment Mx [N m].
    pub mx: f64,
    /// Rolling-resistance moment My [N m].
    pub my: f64,
    /// Self-aligning moment Mz [N m].
    pub mz: f64,
    /// Slip ratio κ used by the force model [-].
    pub kappa: f64,
    /// Slip angle α used by the force model [rad].
    pub alpha: f64,
    /// Inclination angle γ of the wheel to the effective plane [rad].
    pub gamma: f64,
    /// Forward speed of the wheel centre along the contact x axis Vx [m/s].
    pub vx: f64,
    /// Contact-patch half-length a [m].
    pub a: f64,
    /// Contact-patch half-width b [m].
    pub b: f64,
    /// Effective rolling radius Re [m].
    pub re: f64,
    /// Loaded radius (wheel centre to effective plane) [m].
    pub rl: f64,
    /// The loaded radius is below RIM_RADIUS + BOTTOM_OFFST of the .tir: the bottoming
    /// spring (BOTTOM_STIFF) carries load, the rim is about to strike the road.
    pub bottomed: bool,
}

/// Everything a tire gives back: the wrench on the rim and the contact diagnostics.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TireOutput {
    /// Force of the tire on the rim at the wheel centre, in E [N].
    pub f_hub_E: Vec3,
    /// Moment of the tire on the rim about the wheel centre, in E [N m]; its component
    /// along the spin axis drives the rim spin, the rest acts on the knuckle.
    pub m_hub_E: Vec3,
    /// Contact-point quantities (ISO-W).
    pub contact: ContactOutput,
    /// Belt deflection relative to the rim in the carrier frame C: x, y, z [m], then
    /// camber, wind-up, yaw [rad] (zero for models without a belt).
    pub belt_deflection: [f64; 6],
    /// Contact-body deflection relative to the belt's contact point: x, y [m], ψ [rad].
    pub contact_deflection: [f64; 3],
}

/// Mass and inertia of the part of the tire that moves rigidly with the rim (the vehicle
/// adds it to the wheel): the whole tire for models without a belt, MASS − BELT_MASS
/// for the rigid ring.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MassProperties {
    /// Mass [kg].
    pub mass: f64,
    /// Diametral moment of inertia [kg m²].
    pub i_diametral: f64,
    /// Polar (spin) moment of inertia [kg m²].
    pub i_polar: f64,
}

/// A tire model: a pure function of (parameters, state, input) → (state rate, output).
///
/// The same code runs on the fixed-axle rig and in the vehicle. `evaluate` never
/// allocates, never fails and never returns NaN for finite inputs: a wheel off the
/// ground gives zero forces, standstill and reverse are regular operating points.
pub trait Tire {
    /// The model's dynamic state (`()` for the steady-state Magic Formula).
    type State: OdeState;

    /// A state at rest under `input` (static deflections, zero slip), to start a run.
    fn initial_state(&self, input: &TireInput) -> Self::State;

    /// Time derivative of the state, and the outputs, at `state` under `input`.
    fn evaluate(&self, state: &Self::State, input: &TireInput) -> (Self::State, TireOutput);

    /// The part of the tire's mass that moves with the rim.
    fn rim_share(&self) -> MassProperties;
}
