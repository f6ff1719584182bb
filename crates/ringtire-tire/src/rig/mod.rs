//! The fixed-axle tyre test rig: a wheel on a flat road (or drum) moving under it at a
//! scheduled speed, with scheduled slip angle, camber, brake and drive torque, the axle
//! loaded with a force or held at a height, the wheel free to spin or driven.
//!
//! The rig integrates the tyre's state together with the rim spin Ω, the axle height and
//! the distance travelled, with the classical RK4 at the step the caller chooses
//! (`docs/rigid-ring.md` explains the choice). The effective road plane is an input of
//! every step: held over the step ([`Rig::set_plane`], the level plane z = 0 on a flat
//! road), or, over an uneven road, evaluated by the road contact (enveloping model) at
//! the wheel's positions at the start, middle and end of the step — RK4's stage times —
//! and interpolated between them ([`Rig::step_on`]), so the road input is as accurate
//! as the integrator.
//!
//! The schedules are piecewise linear in time; a step that one of their rows falls
//! inside is split there, so that RK4 never integrates across a jump of a value or of
//! its rate (which would make the error first-order in h).
//!
//! The brake is a friction torque: while the wheel spins it opposes the spin with its
//! capacity; when the spin reaches zero (the crossing located within the step) the rim
//! is locked (exactly Ω = 0) for as long as the torque needed to hold it stays within
//! the capacity. No creep, no chatter.

mod bench;
mod config;

use std::cell::Cell;
use std::f64::consts::TAU;

use ringtire_core::{Channel, EventLog, OdeState, Rk4, Rot3, System, Vec3};
use ringtire_road::Road;

pub(crate) use bench::bench_mf;
pub use bench::{RECOMMENDED_STEP_S, rig_flat_rtf};
pub use config::{AxleSupport, RigConfig, Schedule, Spin, Surface};

use config::Piece;

use crate::TireError;
use crate::envelope::{PlanePath, RoadContact, WheelPose};
use crate::tire::{EffectivePlane, Tire, TireInput, TireOutput};

/// Extra states of the rig after the tyre's: rim spin Ω [rad/s], axle height z [m],
/// axle vertical velocity [m/s], distance travelled x [m].
const RIG_STATES: usize = 4;

/// A schedule row within this fraction of a step of the step's start or end is taken as
/// at the start or end (the time is a sum of steps and carries their rounding).
const ROW_SNAP: f64 = 1e-6;

/// Regula-falsi passes that locate the time the braked spin reaches zero within a step.
const LOCK_SEARCH_PASSES: usize = 2;

/// The rig with its tyre, state and integrator.
#[derive(Debug, Clone)]
pub struct Rig<T: Tire> {
    tire: T,
    config: RigConfig,
    support: AxleSupport,
    /// Total spin inertia: rim + the tyre's rim share [kg m²].
    spin_inertia: f64,
    pressure: f64,
    plane: PlanePath,
    /// Contact half-length and half-width of the last tyre evaluation [m] (the estimate
    /// of the patch at the end of the last step that the road contact is given).
    patch: Cell<(f64, f64)>,
    /// The schedule pieces last asked for, and the times [from, until) they hold over
    /// (until the next schedule row).
    pieces: Cell<(f64, f64, Drive)>,
    /// The end plane of the last [`Rig::step_on`], the start plane of the next one while
    /// nothing else has moved the rig or replaced the plane since.
    carried_plane: Option<EffectivePlane>,
    state: Vec<f64>,
    /// The state at the start of the current interval (for locating a brake lock).
    saved: Vec<f64>,
    time: f64,
    locked: bool,
    integrator: Rk4,
    /// What the tyre evaluations of the current step saw; after each step, whether the
    /// tyre was off the road and the rim bottomed, with the times each began.
    seen: Cell<RoadEvents>,
    lift_offs: EventLog,
    bottomings: EventLog,
    warnings: Vec<String>,
}

/// Whether any tyre evaluation of a step had the tyre off the road (no load), or the rim
/// bottomed (`ContactOutput::bottomed`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct RoadEvents {
    off_road: bool,
    bottomed: bool,
}

/// The rig's right-hand side over one interval (plane path, lock flag and schedule
/// pieces frozen).
struct RigSystem<'a, T: Tire> {
    rig: &'a Rig<T>,
    drive: &'a Drive,
    /// Sign of the spin the brake opposes over the interval (its direction is held so
    /// that the brake torque is smooth within a step; a reversal ends the interval).
    slip: f64,
}

/// The rig's schedules over an interval that none of their rows cuts, each a linear
/// function of time (so the inputs are smooth within an RK4 step).
#[derive(Debug, Clone, Copy)]
struct Drive {
    speed_kmh: Piece,
    slip_angle_deg: Piece,
    camber_deg: Piece,
    /// The carrier orientation while slip angle and camber are constant.
    orientation: Option<Rot3>,
    brake_nm: Piece,
    drive_nm: Piece,
    wheel_rpm: Option<Piece>,
    /// Prescribed load [N] or axle height [m].
    support: Piece,
}

impl Drive {
    /// The pieces of `config`'s schedules that hold from `t` on.
    fn from(config: &RigConfig, support: &AxleSupport, t: f64) -> Self {
        let (slip_angle_deg, camber_deg) =
            (config.slip_angle_deg.piece(t), config.camber_deg.piece(t));
        let constant = slip_angle_deg.rate == 0.0 && camber_deg.rate == 0.0;
        Self {
            speed_kmh: config.speed_kmh.piece(t),
            slip_angle_deg,
            camber_deg,
            orientation: constant.then(|| carrier(slip_angle_deg.at(t), camber_deg.at(t))),
            brake_nm: config.brake_torque_nm.piece(t),
            drive_nm: config.drive_torque_nm.piece(t),
            wheel_rpm: config.wheel_speed_rpm.as_ref().map(|w| w.piece(t)),
            support: match support {
                AxleSupport::Load(s) | AxleSupport::Height(s) => s.piece(t),
            },
        }
    }

    /// Road speed [m/s].
    fn speed(&self, t: f64) -> f64 {
        self.speed_kmh.at(t) / 3.6
    }

    fn orientation(&self, t: f64) -> Rot3 {
        self.orientation
            .unwrap_or_else(|| carrier(self.slip_angle_deg.at(t), self.camber_deg.at(t)))
    }

    /// Driven rim speed [rad/s] (0 when the spin is free).
    fn wheel_speed(&self, t: f64) -> f64 {
        self.wheel_rpm.map_or(0.0, |w| w.at(t) * TAU / 60.0)
    }
}

/// The carrier at slip angle `alpha_deg` and camber `gamma_deg`: heading yawed by −α
/// from the travel direction (E x), then inclined by γ about the wheel's forward axis.
fn carrier(alpha_deg: f64, gamma_deg: f64) -> Rot3 {
    Rot3::from_axis_angle(&Vec3::z_axis(), -alpha_deg.to_radians())
        * Rot3::from_axis_angle(&Vec3::x_axis(), gamma_deg.to_radians())
}

impl<T: Tire> Rig<T> {
    /// A rig running `tire` as `config` says, on `plane` at the start.
    ///
    /// Under a prescribed load the axle starts at the height where the tyre at rest
    /// carries it; the rim starts at the free-rolling spin V/Re.
    pub fn new(tire: T, config: RigConfig, plane: EffectivePlane) -> Result<Self, TireError> {
        let support = config.validate()?;
        let spin_inertia = config.rim_inertia_kgm2 + tire.rim_share().i_polar;
        let pressure = config
            .pressure_bar
            .map(ringtire_core::units::pascal_from_bar)
            .unwrap_or(0.0);
        let n = T::State::LEN + RIG_STATES;
        let pieces = Cell::new((0.0, f64::NEG_INFINITY, Drive::from(&config, &support, 0.0)));
        let mut rig = Self {
            tire,
            config,
            support,
            spin_inertia,
            pressure,
            plane: PlanePath::held(plane),
            patch: Cell::new((0.0, 0.0)),
            pieces,
            carried_plane: None,
            state: vec![0.0; n],
            saved: vec![0.0; n],
            time: 0.0,
            locked: false,
            integrator: Rk4::new(n),
            seen: Cell::new(RoadEvents::default()),
            lift_offs: EventLog::default(),
            bottomings: EventLog::default(),
            warnings: Vec::new(),
        };
        rig.initialise()?;
        Ok(rig)
    }

    /// The schedule pieces that hold from `t` on.
    fn drive(&self, t: f64) -> Drive {
        self.pieces_from(t).0
    }

    /// The schedule pieces that hold from `t` on and the time of the next schedule row
    /// after `t` (∞ if none), where they end.
    fn pieces_from(&self, t: f64) -> (Drive, f64) {
        let (from, until, pieces) = self.pieces.get();
        if from <= t && t < until {
            return (pieces, until);
        }
        let pieces = Drive::from(&self.config, &self.support, t);
        let until = self
            .config
            .schedules()
            .filter_map(|s| s.next_row(t))
            .fold(f64::INFINITY, f64::min);
        self.pieces.set((t, until, pieces));
        (pieces, until)
    }

    fn input_at(&self, t: f64, omega: f64, z: f64, vz: f64, x: f64) -> TireInput {
        self.input_with(&self.drive(t), t, omega, z, vz, x)
    }

    fn input_with(&self, d: &Drive, t: f64, omega: f64, z: f64, vz: f64, x: f64) -> TireInput {
        TireInput {
            p_EC_E: Vec3::new(x, 0.0, z),
            v_EC_E: Vec3::new(d.speed(t), 0.0, vz),
            r_EC: d.orientation(t),
            w_EC_E: Vec3::zeros(),
            omega_rim: omega,
            plane: self.plane.at(t),
            pressure: self.pressure,
        }
    }

    /// Static hub load at axle height `z` with the tyre at rest under that input.
    fn static_load(&self, z: f64, omega: f64) -> f64 {
        let input = self.input_at(0.0, omega, z, 0.0, 0.0);
        let s = self.tire.initial_state(&input);
        self.tire.evaluate(&s, &input).1.f_hub_E.z
    }

    fn initialise(&mut self) -> Result<(), TireError> {
        let n = T::State::LEN;
        let speed = self.drive(0.0).speed(0.0);
        let ground = self.plane.at(self.time).p_ER_E.z;
        // Spin from the rolling radius at the initial load (two fixed-point passes).
        let mut omega = 0.0;
        let mut z = match &self.support {
            AxleSupport::Height(h) => h.at(0.0),
            AxleSupport::Load(_) => ground + 0.3,
        };
        for _ in 0..3 {
            if let AxleSupport::Load(fz) = &self.support {
                z = self.height_for_load(fz.at(0.0), omega)?;
            }
            let input = self.input_at(0.0, omega, z, 0.0, 0.0);
            let s = self.tire.initial_state(&input);
            let re = self.tire.evaluate(&s, &input).1.contact.re;
            omega = match self.config.spin {
                Spin::Driven => self.drive(0.0).wheel_speed(0.0),
                Spin::Free if re > 0.0 => speed / re,
                Spin::Free => 0.0,
            };
        }
        let input = self.input_at(0.0, omega, z, 0.0, 0.0);
        let start = self.tire.initial_state(&input);
        let c = self.tire.evaluate(&start, &input).1.contact;
        self.patch.set((c.a, c.b));
        start.pack(&mut self.state[..n]);
        self.state[n] = omega;
        self.state[n + 1] = z;
        self.state[n + 2] = 0.0;
        self.state[n + 3] = 0.0;
        Ok(())
    }

    /// The axle height at which the tyre at rest carries `fz` [N] at spin `omega`.
    fn height_for_load(&self, fz: f64, omega: f64) -> Result<f64, TireError> {
        const TOP: f64 = 2.0;
        let ground = self.plane.at(self.time).p_ER_E.z;
        let err = |message: String| TireError::Config {
            key: "rig.fz_n".into(),
            message,
        };
        if self.static_load(ground + TOP, omega) > fz {
            return Err(err(
                "the tire carries more than this load even 2 m above the road".into(),
            ));
        }
        crate::rest_height(|h| self.static_load(ground + h, omega), fz, TOP)
            .map(|h| ground + h)
            .ok_or_else(|| err(format!("the tire cannot carry {fz} N")))
    }

    /// The tyre input and the rig's prescribed quantities at the current state.
    pub fn input(&self) -> TireInput {
        self.input_of(self.time, &self.state)
    }

    fn input_of(&self, t: f64, y: &[f64]) -> TireInput {
        self.input_during(&self.drive(t), t, y)
    }

    /// The tyre input at time `t` and packed state `y` with the schedule pieces `d`.
    fn input_during(&self, d: &Drive, t: f64, y: &[f64]) -> TireInput {
        let n = T::State::LEN;
        let omega = match self.config.spin {
            Spin::Driven => d.wheel_speed(t),
            Spin::Free if self.locked => 0.0,
            Spin::Free => y[n],
        };
        let (z, vz) = match &self.support {
            AxleSupport::Height(_) => (d.support.at(t), d.support.rate),
            AxleSupport::Load(_) => (y[n + 1], y[n + 2]),
        };
        self.input_with(d, t, omega, z, vz, y[n + 3])
    }

    /// Spin torque on the rim from the tyre and the drive (brake excluded) [N m].
    fn spin_torque(d: &Drive, t: f64, input: &TireInput, out: &TireOutput) -> f64 {
        out.m_hub_E.dot(&(input.r_EC * Vec3::y())) + d.drive_nm.at(t)
    }

    /// Advance by `h` [s] over `road`, seen through `contact`: the effective plane is
    /// evaluated at the wheel's positions at the start, middle and end of the step (the
    /// times at which RK4 evaluates the tyre) with the contact patch of the last tyre
    /// evaluation, and interpolated in between. The end plane is the next step's start
    /// plane. A held plane (one update per step) lags the road by half a step and makes
    /// the road input first-order in h (`docs/enveloping.md`). False when the state became
    /// non-finite (the integration diverged) and was reset to rest, with a warning.
    pub fn step_on<R: Road + ?Sized>(
        &mut self,
        contact: &mut RoadContact,
        road: &R,
        h: f64,
    ) -> bool {
        let t0 = self.time;
        let (a, b) = self.patch.get();
        let poses = [
            self.stage_pose(0.0),
            self.stage_pose(0.5 * h),
            self.stage_pose(h),
        ];
        // The previous step_on's end plane, unless something moved the rig or replaced the
        // plane since (then it is computed afresh at the current pose).
        let start = self.carried_plane.take();
        self.plane = PlanePath::staged(contact, road, t0, h, &poses, a, b, start);
        let end = *self.plane.end();
        let finite = self.advance(h);
        if finite {
            self.carried_plane = Some(end);
        }
        finite
    }

    /// The wheel's pose `tau` [s] after the current time, predicted from the schedules
    /// (the travel by the trapezoidal rule, exact for a piecewise-linear speed within a
    /// segment; the axle height at its current rate).
    fn stage_pose(&self, tau: f64) -> WheelPose {
        let n = T::State::LEN;
        let (t, y) = (self.time, &self.state);
        let now = self.input_of(t, y);
        let t1 = t + tau;
        let d = self.drive(t1);
        let speed = d.speed(t1);
        WheelPose {
            p_EC_E: now.p_EC_E + Vec3::new(0.5 * (now.v_EC_E.x + speed) * tau, 0.0, y[n + 2] * tau),
            v_EC_E: Vec3::new(speed, 0.0, now.v_EC_E.z),
            r_EC: d.orientation(t1),
        }
    }

    /// Advance by `h` [s] with the current plane (or the plane path of [`Self::step_on`]).
    pub fn step(&mut self, h: f64) {
        self.carried_plane = None;
        self.advance(h);
    }

    /// Advance by `h` [s], in one RK4 step per interval between the schedules' rows
    /// that fall inside the step. False when the state became non-finite and was reset.
    fn advance(&mut self, h: f64) -> bool {
        let (start, end) = (self.time, self.time + h);
        let snap = ROW_SNAP * h;
        self.seen.take();
        let finite = loop {
            // the next schedule row after the start (rows within `snap` of it count as at
            // it), from the pieces' cache
            let until = self.pieces_from(self.time + snap).1;
            let row = until < end - snap;
            if !self.interval(if row { until } else { end }) {
                break false;
            }
            if !row {
                break true;
            }
        };
        self.note_road_events(start);
        finite
    }

    /// Note whether the step from `t` [s] had the tyre off the road or the rim bottomed.
    fn note_road_events(&mut self, t: f64) {
        let seen = self.seen.take();
        self.lift_offs.note(seen.off_road, t);
        self.bottomings.note(seen.bottomed, t);
    }

    /// Integrate from the current time to `to` with no schedule row inside: one RK4 step,
    /// or, when the braked spin reaches zero within it, up to that instant, the lock
    /// decision there, and the rest. False when the state became non-finite.
    fn interval(&mut self, to: f64) -> bool {
        let n = T::State::LEN;
        let t0 = self.time;
        let drive = self.drive(0.5 * (t0 + to));
        let mut slip = 0.0;
        if self.config.spin == Spin::Free {
            slip = self.hold_or_release(&drive, t0);
        }
        let watch = slip != 0.0 && !self.locked && drive.brake_nm.at(t0) > 0.0;
        if watch {
            self.saved.copy_from_slice(&self.state);
        }
        self.rk4(&drive, slip, t0, to);
        if !self.finite_or_reset() {
            return false;
        }
        if watch && self.state[n] * slip <= 0.0 {
            // The brake stopped the rim within the interval: lock it there (or, released
            // from rest, where it came back to rest: at the interval's end).
            let at = if self.saved[n] == 0.0 {
                to
            } else {
                self.locate_stop(&drive, slip, t0, to)
            };
            self.state[n] = 0.0;
            let slip = self.hold_or_release(&drive, at);
            if to > at {
                self.rk4(&drive, slip, at, to);
                if !self.finite_or_reset() {
                    return false;
                }
            }
        }
        self.time = to;
        true
    }

    /// One RK4 step from `t0` to `t1` with the schedule pieces `drive`, the brake opposing
    /// a spin of sign `slip`.
    fn rk4(&mut self, drive: &Drive, slip: f64, t0: f64, t1: f64) {
        let mut y = std::mem::take(&mut self.state);
        let mut integrator = std::mem::replace(&mut self.integrator, Rk4::new(0));
        let system = RigSystem {
            rig: self,
            drive,
            slip,
        };
        integrator.step(&system, t0, t1 - t0, &mut y);
        self.integrator = integrator;
        self.state = y;
    }

    /// The spin reached zero between `t0` (state in `saved`) and `t1`: find when by regula
    /// falsi on Ω (each pass one RK4 step from the bracket's start; the brake keeps its
    /// direction, so Ω is smooth through zero), leave the state at that instant and
    /// return it.
    fn locate_stop(&mut self, drive: &Drive, slip: f64, t0: f64, t1: f64) -> f64 {
        let n = T::State::LEN;
        let (mut lo, mut hi) = (t0, t1);
        let (mut w_lo, mut w_hi) = (self.saved[n], self.state[n]);
        let mut at = t1;
        for _ in 0..LOCK_SEARCH_PASSES {
            at = lo + (hi - lo) * w_lo / (w_lo - w_hi);
            self.state.copy_from_slice(&self.saved);
            self.rk4(drive, slip, lo, at);
            let w = self.state[n];
            if w * slip > 0.0 {
                // Not yet at rest: the stop is later; continue from here.
                (lo, w_lo) = (at, w);
                self.saved.copy_from_slice(&self.state);
            } else {
                (hi, w_hi) = (at, w);
            }
        }
        at
    }

    /// The sign of the spin that the brake opposes from time `t` on. A spinning rim
    /// slips in its own direction. A rim at rest or locked is locked while the torque that
    /// holds it at rest is within the brake's capacity, and otherwise released to turn
    /// the way that torque drives it (0 without a brake: no brake torque).
    fn hold_or_release(&mut self, drive: &Drive, t: f64) -> f64 {
        let n = T::State::LEN;
        if !(self.locked || self.state[n] == 0.0) {
            return self.state[n].signum();
        }
        let capacity = drive.brake_nm.at(t);
        if capacity <= 0.0 {
            self.locked = false;
            return 0.0;
        }
        self.state[n] = 0.0;
        self.locked = true;
        let input = self.input_during(drive, t, &self.state);
        let out = self
            .tire
            .evaluate(&T::State::unpack(&self.state[..n]), &input)
            .1;
        let holding = Self::spin_torque(drive, t, &input, &out);
        self.locked = holding.abs() <= capacity;
        if self.locked { 0.0 } else { holding.signum() }
    }

    /// False (after resetting to rest, with a warning) when the state is not finite.
    fn finite_or_reset(&mut self) -> bool {
        if self.state.iter().all(|v| v.is_finite()) {
            return true;
        }
        const NON_FINITE: &str = "rig state became non-finite";
        if !self.warnings.iter().any(|w| w.starts_with(NON_FINITE)) {
            self.warnings.push(format!(
                "{NON_FINITE} near t = {:.6} s; state reset to rest",
                self.time
            ));
        }
        self.locked = false;
        self.initialise().ok();
        false
    }

    /// Replace the effective road plane, held from the next step on.
    pub fn set_plane(&mut self, plane: EffectivePlane) {
        self.carried_plane = None;
        self.plane = PlanePath::held(plane);
    }

    /// The effective road plane at the current time.
    pub fn plane(&self) -> EffectivePlane {
        self.plane.at(self.time)
    }

    /// Simulated time [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The tyre model.
    pub fn tire(&self) -> &T {
        &self.tire
    }

    /// The tyre's state now.
    pub fn tire_state(&self) -> T::State {
        T::State::unpack(&self.state[..T::State::LEN])
    }

    /// Rim spin rate Ω [rad/s].
    pub fn omega(&self) -> f64 {
        self.input().omega_rim
    }

    /// Spin inertia of the rim with the tyre's rim share [kg m²].
    pub fn spin_inertia(&self) -> f64 {
        self.spin_inertia
    }

    /// True while the brake holds the rim at rest.
    pub fn is_locked(&self) -> bool {
        self.locked
    }

    /// Wheel-centre position in E [m] (x is the distance travelled over the road).
    pub fn wheel_centre(&self) -> Vec3 {
        self.input().p_EC_E
    }

    /// Tyre output at the current state.
    pub fn output(&self) -> TireOutput {
        let input = self.input();
        self.tire.evaluate(&self.tire_state(), &input).1
    }

    /// Warnings so far (recorded in the results, never printed): those collected as they
    /// arose, then the lift-offs and bottomings (each kind one line: first, last, how often).
    pub fn warnings(&self) -> Vec<String> {
        let events = [
            self.lift_offs
                .message("the tire lost contact with the road"),
            self.bottomings
                .message("the rim bottomed (loaded radius below RIM_RADIUS + BOTTOM_OFFST)"),
        ];
        self.warnings
            .iter()
            .cloned()
            .chain(events.into_iter().flatten())
            .collect()
    }

    /// The packed state and its derivative function, for linearisation: the tyre's state
    /// then Ω, z, vz, x. Schedules and plane are taken at the current time.
    pub fn packed_state(&self) -> &[f64] {
        &self.state
    }

    /// Time derivative of a packed state at the current time and plane.
    pub fn derivative_of(&self, y: &[f64], dy: &mut [f64]) {
        let drive = self.drive(self.time);
        let n = T::State::LEN;
        RigSystem {
            rig: self,
            drive: &drive,
            slip: y[n].signum() * f64::from(y[n] != 0.0),
        }
        .derivative(self.time, y, dy);
    }

    /// Overwrite the packed state (same layout as [`Self::packed_state`]).
    pub fn set_packed_state(&mut self, y: &[f64]) {
        self.carried_plane = None;
        self.state.copy_from_slice(y);
    }

    /// Channels recorded by [`Self::sample`], in order.
    pub fn channels(&self) -> Vec<Channel> {
        let mut c: Vec<Channel> = [
            ("fx", "N"),
            ("fy", "N"),
            ("fz", "N"),
            ("mx", "N m"),
            ("my", "N m"),
            ("mz", "N m"),
            ("omega", "rad/s"),
            ("contact.fx", "N"),
            ("contact.fy", "N"),
            ("contact.fz", "N"),
            ("contact.mx", "N m"),
            ("contact.my", "N m"),
            ("contact.mz", "N m"),
            ("kappa", "-"),
            ("alpha", "rad"),
            ("gamma", "rad"),
            ("vx", "m/s"),
            ("a", "m"),
            ("b", "m"),
            ("re", "m"),
            ("rl", "m"),
            ("axle.x", "m"),
            ("axle.z", "m"),
            ("brake_locked", "-"),
        ]
        .iter()
        .map(|(n, u)| Channel::new(*n, u))
        .collect();
        for (n, u) in [
            ("belt.x", "m"),
            ("belt.y", "m"),
            ("belt.z", "m"),
            ("belt.camber", "rad"),
            ("belt.windup", "rad"),
            ("belt.yaw", "rad"),
            ("contact.x", "m"),
            ("contact.y", "m"),
            ("contact.yaw", "rad"),
        ] {
            c.push(Channel::new(format!("deflection.{n}"), u));
        }
        c
    }

    /// Write the current values of [`Self::channels`] into `out`. Hub forces and moments
    /// are those of the tyre on the rim in the carrier frame C (ISO-C).
    pub fn sample(&self, out: &mut [f64]) {
        let input = self.input();
        let o = self.tire.evaluate(&self.tire_state(), &input).1;
        let rt = input.r_EC.inverse();
        let f = rt * o.f_hub_E;
        let m = rt * o.m_hub_E;
        let k = &o.contact;
        let head = [
            f.x,
            f.y,
            f.z,
            m.x,
            m.y,
            m.z,
            input.omega_rim,
            k.fx,
            k.fy,
            k.fz,
            k.mx,
            k.my,
            k.mz,
            k.kappa,
            k.alpha,
            k.gamma,
            k.vx,
            k.a,
            k.b,
            k.re,
            k.rl,
            input.p_EC_E.x,
            input.p_EC_E.z,
            if self.locked { 1.0 } else { 0.0 },
        ];
        out[..head.len()].copy_from_slice(&head);
        out[head.len()..head.len() + 6].copy_from_slice(&o.belt_deflection);
        out[head.len() + 6..head.len() + 9].copy_from_slice(&o.contact_deflection);
    }
}

impl<T: Tire> System for RigSystem<'_, T> {
    fn len(&self) -> usize {
        T::State::LEN + RIG_STATES
    }

    fn derivative(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        let (rig, d) = (self.rig, self.drive);
        let n = T::State::LEN;
        let input = rig.input_during(d, t, y);
        let (ds, out) = rig.tire.evaluate(&T::State::unpack(&y[..n]), &input);
        rig.patch.set((out.contact.a, out.contact.b));
        let seen = rig.seen.get();
        rig.seen.set(RoadEvents {
            off_road: seen.off_road || out.contact.fz <= 0.0,
            bottomed: seen.bottomed || out.contact.bottomed,
        });
        ds.pack(&mut dy[..n]);
        dy[n] = match rig.config.spin {
            Spin::Driven => 0.0,
            Spin::Free if rig.locked => 0.0,
            Spin::Free => {
                let brake = -d.brake_nm.at(t) * self.slip;
                (Rig::<T>::spin_torque(d, t, &input, &out) + brake) / rig.spin_inertia
            }
        };
        match &rig.support {
            AxleSupport::Load(_) => {
                dy[n + 1] = y[n + 2];
                let damper = rig.config.axle_damping_nspm * y[n + 2];
                dy[n + 2] = (out.f_hub_E.z - d.support.at(t) - damper) / rig.config.axle_mass_kg;
            }
            AxleSupport::Height(_) => {
                dy[n + 1] = 0.0;
                dy[n + 2] = 0.0;
            }
        }
        dy[n + 3] = input.v_EC_E.x;
    }
}
