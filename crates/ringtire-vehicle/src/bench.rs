//! Speed figures for `ringtire bench`.

use crate::{InitialConditions, Maneuver, ManeuverConfig, Vehicle, VehicleFile, VehicleParams};
use ringtire_control::SingleTrack;
use ringtire_mf::MagicFormula;
use ringtire_tire::{EffectivePlane, MfSteady};

/// The default vehicle and tire, embedded so the benchmark needs no files.
const VEHICLE: &str = include_str!("../../../data/vehicles/b_class_hatchback.toml");
const TIR: &str = include_str!("../../../data/tir/TNO_car205_60R15.tir");

/// The benchmark maneuver: 80 km/h, speed held, 30 deg steering-wheel sine at 0.5 Hz.
const MANEUVER: &str = r#"
steering = { kind = "sine", start_s = 0.5, amplitude_deg = 30.0, frequency_hz = 0.5, cycles = 100.0 }
brake = { kind = "none" }
speed = { kind = "hold" }
controller_period_s = 0.01
stop_when_stopped = false
"#;

/// Integration step of the benchmark [s] (as `scenarios/steady_state_circle.toml`; the
/// validation tests pass unchanged at this step, `docs/validation/vehicle.md`; every
/// channel's error against a 0.3125 ms reference is below that of the session-4 scheme at
/// 5 ms, `docs/performance.md`, "MF vehicle, session 5").
const STEP_S: f64 = 0.01;

/// The embedded default vehicle, its TNO 205/60R15 Magic Formula and the start at 80 km/h.
fn default_setup() -> (VehicleParams, MagicFormula, InitialConditions) {
    let params = VehicleFile::from_toml_str(VEHICLE, "b_class_hatchback.toml")
        .and_then(|f| f.to_params())
        .expect("embedded vehicle parses");
    let mf = MagicFormula::from_tir_str(TIR, "TNO_car205_60R15.tir").expect("embedded .tir parses");
    let init = InitialConditions {
        speed: 80.0 / 3.6,
        ..Default::default()
    };
    (params, mf, init)
}

/// Simulated time per wall-clock second of the fastest of `run`s (each returns the
/// simulated time [s]) repeated for about 1.5 s ([`ringtire_core::fastest_rate`]).
fn real_time_factor(run: impl FnMut() -> f64) -> f64 {
    ringtire_core::fastest_rate(1.5, run)
}

/// The `vehicle_mf_rtf` run: the default vehicle on four steady-state MF tires (TNO
/// 205/60R15), built at static equilibrium once, and the 10 s sine-steer maneuver at 80 km/h
/// on a flat road with a 10 ms step.
pub struct MfRun {
    start: Vehicle<MfSteady>,
    config: ManeuverConfig,
    model: SingleTrack,
    planes: [EffectivePlane; 4],
}

impl MfRun {
    /// Build the vehicle (the equilibrium search runs here, outside any clock).
    pub fn new() -> Self {
        let (params, mf, init) = default_setup();
        let config =
            ManeuverConfig::from_toml_str(MANEUVER, "bench").expect("bench maneuver parses");
        let planes = [EffectivePlane::level(0.0); 4];
        let start = Vehicle::new(params, MfSteady::new(mf), init, &planes).expect("vehicle builds");
        Self {
            model: crate::linear::driver_model(&start, &planes),
            start,
            config,
            planes,
        }
    }

    /// One 10 s run from a copy of the built vehicle, calling `each` after every step;
    /// returns the simulated time [s].
    pub fn run(&self, each: impl FnMut(&Vehicle<MfSteady>)) -> f64 {
        self.run_with_step(STEP_S, each)
    }

    /// [`Self::run`] with the step `h` [s] (a divisor of the controllers' 10 ms period).
    pub fn run_with_step(&self, h: f64, mut each: impl FnMut(&Vehicle<MfSteady>)) -> f64 {
        let mut v = self.start.clone();
        let mut driver =
            Maneuver::new(&self.config, &self.model, &v.measurements()).expect("maneuver builds");
        for _ in 0..(RUN_S / h).round() as usize {
            let c = driver.controls(&v.measurements());
            v.step(h, &c, &self.planes).expect("finite run");
            each(&v);
        }
        v.time()
    }

    /// The channels of [`ACCURACY_CHANNELS`] sampled every 10 ms (the controllers' period) of
    /// a run at step `h` [s]: one row per sample time 0, 10 ms, …
    pub fn trace(&self, h: f64) -> Trace {
        let names = self.start.channels();
        let columns: Vec<usize> = ACCURACY_CHANNELS
            .iter()
            .map(|c| {
                names
                    .iter()
                    .position(|n| n.name == *c)
                    .expect("accuracy channel is recorded")
            })
            .collect();
        let every = (TRACE_PERIOD_S / h).round() as usize;
        let mut out = vec![0.0; names.len()];
        let mut rows = Vec::new();
        let mut n = 0_usize;
        self.run_with_step(h, |v| {
            if n.is_multiple_of(every) {
                v.sample(&mut out);
                rows.push(columns.iter().map(|&k| out[k]).collect());
            }
            n += 1;
        });
        Trace { rows }
    }
}

/// Length of one benchmark run [s].
const RUN_S: f64 = 10.0;

/// Sample period of [`MfRun::trace`] [s] (the controllers' period, so every step divides it).
const TRACE_PERIOD_S: f64 = 0.01;

/// The channels compared by [`step_error`]: the lateral response, the speed, and each
/// wheel's forces, slips and spin.
pub const ACCURACY_CHANNELS: [&str; 28] = [
    "ay",
    "yaw_rate",
    "roll",
    "vx",
    "fx_fl",
    "fx_fr",
    "fx_rl",
    "fx_rr",
    "fy_fl",
    "fy_fr",
    "fy_rl",
    "fy_rr",
    "fz_fl",
    "fz_fr",
    "fz_rl",
    "fz_rr",
    "slip_ratio_fl",
    "slip_ratio_fr",
    "slip_ratio_rl",
    "slip_ratio_rr",
    "slip_angle_fl",
    "slip_angle_fr",
    "slip_angle_rl",
    "slip_angle_rr",
    "wheel_speed_fl",
    "wheel_speed_fr",
    "wheel_speed_rl",
    "wheel_speed_rr",
];

/// [`ACCURACY_CHANNELS`] of one run, every 10 ms.
#[derive(Debug, Clone)]
pub struct Trace {
    /// One row per sample time, one column per channel.
    pub rows: Vec<Vec<f64>>,
}

/// The error of one channel of a run against a reference run.
#[derive(Debug, Clone, Copy)]
pub struct ChannelError {
    /// Channel name (as [`Vehicle::channels`]).
    pub name: &'static str,
    /// RMS of the difference from the reference over the run [channel unit].
    pub rms_error: f64,
    /// Standard deviation of the reference channel about its mean [channel unit].
    pub sigma: f64,
    /// RMS of the reference channel [channel unit].
    pub rms: f64,
}

/// Per-channel RMS error of `run` against `reference` (both from [`MfRun::trace`]).
pub fn step_error(run: &Trace, reference: &Trace) -> Vec<ChannelError> {
    ACCURACY_CHANNELS
        .iter()
        .enumerate()
        .map(|(j, &name)| {
            let (rms_error, sigma, rms) = column_error(&run.rows, &reference.rows, j);
            ChannelError {
                name,
                rms_error,
                sigma,
                rms,
            }
        })
        .collect()
}

/// Column `j` of `run` against that of `reference`, over the rows both have: the RMS of
/// their difference, the reference's standard deviation about its mean and its RMS.
pub fn column_error(run: &[Vec<f64>], reference: &[Vec<f64>], j: usize) -> (f64, f64, f64) {
    let n = run.len().min(reference.len());
    let pairs = || run.iter().zip(reference).take(n).map(|(a, r)| (a[j], r[j]));
    let mean = pairs().map(|(_, r)| r).sum::<f64>() / n as f64;
    let rms = |f: &dyn Fn((f64, f64)) -> f64| (pairs().map(f).sum::<f64>() / n as f64).sqrt();
    (
        rms(&|(a, r)| (a - r).powi(2)),
        rms(&|(_, r)| (r - mean).powi(2)),
        rms(&|(_, r)| r * r),
    )
}

impl Default for MfRun {
    fn default() -> Self {
        Self::new()
    }
}

/// Real-time factor of [`MfRun`] (10 s runs repeated for about 1.5 s, the fastest), one
/// core.
pub fn vehicle_mf_rtf() -> f64 {
    let bench = MfRun::new();
    real_time_factor(|| bench.run(|_| ()))
}

/// Step of the rigid-ring benchmark [s]: the vehicle integrates each tire's state, rim
/// spin and wheel travel with RK4 over its step; halving it was measured to change a step
/// steer by 0.078 % RMS and hard braking by 0.23 % RMS (`docs/vehicle.md`; the limit of
/// `tests/ring_step.rs` is 1 %).
const RING_STEP_S: f64 = 2e-3;

/// The `vehicle_ring_rtf` run: the default vehicle on four rigid-ring tires (TNO
/// 205/60R15) with the 3D tandem-cam enveloping model on every wheel, on the ISO 8608 "bad
/// asphalt" road (class C), 80 km/h held, light steer, step 2 ms with the road planes at
/// RK4's stage positions ([`Vehicle::step_on`]); the vehicle and its enveloping contacts
/// are built once, each run starts from copies of them.
pub struct RingRun {
    start: Vehicle<ringtire_tire::RigidRing>,
    contacts: [ringtire_tire::envelope::RoadContact; 4],
    road: ringtire_road::TrackProfile,
    controls: crate::Controls,
}

impl RingRun {
    /// Build the vehicle, its contacts and the road (outside any clock).
    pub fn new() -> Self {
        use ringtire_road::iso8608::Iso8608;
        use ringtire_tire::envelope::{EnvelopeParams, RoadContact};
        let (params, mf, init) = default_setup();
        let cams = EnvelopeParams::from_tir(mf.params()).expect("embedded .tir cams are valid");
        let tire = ringtire_tire::RigidRing::new(mf, &ringtire_tire::RingOverrides::default())
            .expect("ring tire builds");
        let road = Iso8608::bad_asphalt(1).generate();
        let flat = [EffectivePlane::level(0.0); 4];
        let controls = crate::Controls {
            steering_wheel_angle: 0.1,
            throttle: 0.15,
            ..Default::default()
        };
        let start = Vehicle::new(params, tire, init, &flat).expect("vehicle builds");
        let contacts: [RoadContact; 4] = std::array::from_fn(|i| {
            RoadContact::enveloping(cams, start.tire_outputs()[i].contact.b)
                .expect("enveloper builds")
        });
        Self {
            start,
            contacts,
            road,
            controls,
        }
    }

    /// One 1 s run from copies of the built vehicle and contacts, calling `each` after
    /// every step; returns the simulated time [s].
    pub fn run(&self, each: impl FnMut(&Vehicle<ringtire_tire::RigidRing>)) -> f64 {
        self.run_with_step(RING_STEP_S, 1.0, each)
    }

    /// A `duration` [s] run at step `h` [s] from copies of the built vehicle and contacts,
    /// calling `each` after every step; returns the simulated time [s].
    pub fn run_with_step(
        &self,
        h: f64,
        duration: f64,
        mut each: impl FnMut(&Vehicle<ringtire_tire::RigidRing>),
    ) -> f64 {
        let mut v = self.start.clone();
        let mut contacts = self.contacts.clone();
        for _ in 0..(duration / h).round() as usize {
            if v.step_on(h, &self.controls, &self.road, &mut contacts)
                .is_err()
            {
                break;
            }
            each(&v);
        }
        v.time()
    }

    /// Every recorded channel of a `duration` [s] run at step `h` [s], sampled every
    /// `period` [s] (a whole number of steps): the channel names and one row per sample.
    pub fn trace(&self, h: f64, duration: f64, period: f64) -> (Vec<String>, Vec<Vec<f64>>) {
        let every = (period / h).round() as usize;
        let (mut names, mut rows, mut k) = (Vec::new(), Vec::new(), 0_usize);
        self.run_with_step(h, duration, |v| {
            if names.is_empty() {
                names = v.channels().into_iter().map(|c| c.name).collect();
            }
            if k.is_multiple_of(every) {
                let mut row = vec![0.0; names.len()];
                v.sample(&mut row);
                rows.push(row);
            }
            k += 1;
        });
        (names, rows)
    }
}

impl Default for RingRun {
    fn default() -> Self {
        Self::new()
    }
}

/// Real-time factor of [`RingRun`] (1 s runs repeated for about 1.5 s, the fastest), one
/// core.
pub fn vehicle_ring_rtf() -> f64 {
    let bench = RingRun::new();
    real_time_factor(|| bench.run(|_| ()))
}
