//! Slip-threshold anti-lock braking (ABS), one rule-based controller per wheel.
//!
//! The seed paper brakes with "an in-house build-rule based slip threshold ABS model"
//! (Siramdasu & Taheri 2016, "Vehicle Modeling"; Sivaramakrishnan et al. and Ding et al.
//! give its details). This is that kind of controller, with our own rules: the slip of
//! each wheel, s = (V − ω·R)/V (> 0 braking), is compared with two thresholds, and the
//! wheel's brake pressure is modulated in three modes, as a valve block does:
//!
//! | mode | pressure | leaves when |
//! |---|---|---|
//! | open, apply | the driver's demand; rises toward it at `apply_rate` | s > `dump_slip` → dump; wheel deceleration above `hold_decel` → hold |
//! | dump | falls at `dump_rate` | after `dump_pulse_s`, or once the slip stops growing → hold |
//! | hold | held | s < `release_slip` and the wheel no longer decelerating beyond `hold_decel` → apply; after `dump_pulse_s` with s > `dump_slip` and not falling → dump |
//!
//! The wheel deceleration rule (the "−a" threshold of rule-based ABS) stops the pressure
//! rising before the slip runs away: a wheel decelerating faster than the car can is
//! about to lock.
//!
//! Short dump pulses keep the pressure near the level the tyre can take: the brake's
//! hydraulic lag delays the wheel's answer, and a dump until the wheel recovers would
//! empty the brake meanwhile. The thresholds bracket the peak of Fx(κ) of car tyres on dry
//! asphalt (κ ≈ 0.1–0.15; the 205/60R15 of this project peaks at κ = 0.12–0.13, where Fx
//! at 0.1 and 0.2 is still within 4 % of the peak).
//!
//! V is the measured forward speed of the body (an exact vehicle-speed estimate, as in
//! simulation studies of ABS logic); R is each wheel's rolling radius learnt while it rolls
//! freely (V/ω before the first brake application). ω is the wheel's spin at the sample
//! (`wheel_speed = "sampled"`, an ideal sensor) or its mean over the ABS period since the
//! last sample (`"period_mean"`: the rotation over the period divided by it, what a
//! controller counting a tone wheel's teeth over its period measures; the belt's 35–90 Hz
//! rotation modes, which a 200 Hz sample aliases, are averaged out). Below `min_speed` the
//! ABS hands the driver's pressure through, so the car can stop and stand. Sampled with its
//! own period and held in between, like the other controllers.

use serde::Deserialize;

use crate::{Measurements, Sampler};

/// Bar to pascal.
const BAR: f64 = 1e5;

/// ABS settings (`[maneuver] abs = { ... }`; every key optional).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AbsConfig {
    /// Slip above which the pressure is dumped [-].
    pub dump_slip: f64,
    /// Slip below which a held wheel is re-applied [-].
    pub release_slip: f64,
    /// Longest single dump, and shortest hold between dumps [s].
    pub dump_pulse_s: f64,
    /// Wheel circumferential deceleration above which the pressure is held [m/s²].
    pub hold_decel_mps2: f64,
    /// Pressure rise rate while applying [bar/s].
    pub apply_rate_bar_per_s: f64,
    /// Pressure fall rate while dumping [bar/s].
    pub dump_rate_bar_per_s: f64,
    /// Speed below which the ABS is off [km/h].
    pub min_speed_kmh: f64,
    /// Sample period [s].
    pub period_s: f64,
    /// What the controller takes for a wheel's spin at a sample.
    pub wheel_speed: WheelSpeedSignal,
}

/// What the ABS takes for a wheel's spin at a sample (`wheel_speed = "…"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WheelSpeedSignal {
    /// The spin at the sample instant.
    #[default]
    Sampled,
    /// The mean spin since the previous sample: the rotation over the period (the
    /// trapezoidal integral of the spin given at each update) divided by its duration.
    PeriodMean,
}

impl Default for AbsConfig {
    /// Typical values for a passenger car on dry asphalt: the slip band 0.10–0.20 around
    /// the peak of Fx(κ), 10 ms dump pulses of 15 bar, hold above 1.5 g of wheel
    /// deceleration (beyond what the tyres can give the car), re-application at 500 bar/s,
    /// a 5 ms loop and cut-out at walking pace.
    fn default() -> Self {
        Self {
            dump_slip: 0.20,
            release_slip: 0.10,
            dump_pulse_s: 0.01,
            hold_decel_mps2: 1.5 * 9.81,
            apply_rate_bar_per_s: 500.0,
            dump_rate_bar_per_s: 1500.0,
            min_speed_kmh: 5.0,
            period_s: 0.005,
            wheel_speed: WheelSpeedSignal::Sampled,
        }
    }
}

impl AbsConfig {
    /// The first setting that is not finite or out of its range: (key, value, what is
    /// expected); None when all are valid.
    pub fn invalid(&self) -> Option<(&'static str, f64, &'static str)> {
        [
            (
                "dump_slip",
                self.dump_slip,
                self.dump_slip > 0.0 && self.dump_slip < 1.0,
                "0 < dump_slip < 1",
            ),
            (
                "release_slip",
                self.release_slip,
                self.release_slip >= 0.0 && self.release_slip < self.dump_slip,
                "0 ≤ release_slip < dump_slip",
            ),
            (
                "dump_pulse_s",
                self.dump_pulse_s,
                self.dump_pulse_s > 0.0,
                "> 0",
            ),
            (
                "hold_decel_mps2",
                self.hold_decel_mps2,
                self.hold_decel_mps2 > 0.0,
                "> 0",
            ),
            (
                "apply_rate_bar_per_s",
                self.apply_rate_bar_per_s,
                self.apply_rate_bar_per_s > 0.0,
                "> 0",
            ),
            (
                "dump_rate_bar_per_s",
                self.dump_rate_bar_per_s,
                self.dump_rate_bar_per_s > 0.0,
                "> 0",
            ),
            (
                "min_speed_kmh",
                self.min_speed_kmh,
                self.min_speed_kmh >= 0.0,
                "≥ 0",
            ),
            ("period_s", self.period_s, self.period_s > 0.0, "> 0"),
        ]
        .into_iter()
        .find(|(_, value, ok, _)| !(value.is_finite() && *ok))
        .map(|(key, value, _, expected)| (key, value, expected))
    }
}

/// What a wheel's valves do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AbsMode {
    /// The driver's pressure passes (the ABS is not regulating this wheel).
    Open,
    /// Pressure rising toward the driver's demand.
    Apply,
    /// Pressure held.
    Hold,
    /// Pressure falling.
    Dump,
}

/// The slip-threshold ABS of four wheels FL, FR, RL, RR.
#[derive(Debug, Clone, PartialEq)]
pub struct SlipThresholdAbs {
    config: AbsConfig,
    sampler: Sampler,
    /// Rolling radius per wheel [m], learnt while rolling freely.
    radius: [f64; 4],
    mode: [AbsMode; 4],
    /// Slip of each wheel at the previous sample [-].
    last_slip: [f64; 4],
    /// Spin of each wheel at the previous sample [rad/s].
    last_spin: [f64; 4],
    /// Time each wheel entered its mode [s].
    since: [f64; 4],
    /// Pressure command per wheel [Pa], held between samples.
    pressure: [f64; 4],
    /// Each wheel's rotation [rad] and the time [s] since the last sample, and the time and
    /// spins of the last update (for `WheelSpeedSignal::PeriodMean`).
    rotation: ([f64; 4], f64),
    last_update: Option<(f64, [f64; 4])>,
}

impl SlipThresholdAbs {
    /// An ABS with `config`; `radius` [m] is the rolling radius used until a free-rolling
    /// sample teaches each wheel its own.
    pub fn new(config: AbsConfig, radius: f64) -> Self {
        Self {
            config,
            sampler: Sampler::new(config.period_s),
            radius: [radius; 4],
            mode: [AbsMode::Open; 4],
            last_slip: [0.0; 4],
            last_spin: [0.0; 4],
            since: [0.0; 4],
            pressure: [0.0; 4],
            rotation: ([0.0; 4], 0.0),
            last_update: None,
        }
    }

    /// Each wheel's mode.
    pub fn modes(&self) -> [AbsMode; 4] {
        self.mode
    }

    /// The slip s = (V − ω·R)/V of each wheel at body speed `speed` [m/s] and spins `spin`
    /// [rad/s] (0 below 0.1 m/s).
    pub fn slips(&self, speed: f64, spin: &[f64; 4]) -> [f64; 4] {
        std::array::from_fn(|i| {
            if speed > 0.1 {
                (speed - spin[i] * self.radius[i]) / speed
            } else {
                0.0
            }
        })
    }

    /// Add the rotation since the last update to each wheel's, and return the spins the
    /// controller sees if a sample is due now (`WheelSpeedSignal`). The sampled signal
    /// needs no rotation.
    fn wheel_speed(&mut self, m: &Measurements) -> [f64; 4] {
        if self.config.wheel_speed == WheelSpeedSignal::Sampled {
            return m.wheel_spin;
        }
        if let Some((t, spin)) = self.last_update
            && m.time > t
        {
            let dt = m.time - t;
            for ((angle, before), now) in self.rotation.0.iter_mut().zip(spin).zip(m.wheel_spin) {
                *angle += 0.5 * (before + now) * dt;
            }
            self.rotation.1 += dt;
        }
        self.last_update = Some((m.time, m.wheel_spin));
        let (angle, elapsed) = self.rotation;
        if elapsed > 0.0 {
            angle.map(|a| a / elapsed)
        } else {
            m.wheel_spin
        }
    }

    /// Brake pressure per wheel [Pa] for the driver's `demand` [Pa] at `m`.
    pub fn update(&mut self, m: &Measurements, demand: [f64; 4]) -> [f64; 4] {
        let spin = self.wheel_speed(m);
        if !self.sampler.due(m.time) {
            return std::array::from_fn(|i| self.pressure[i].min(demand[i]));
        }
        self.rotation = ([0.0; 4], 0.0);
        let c = self.config;
        let dt = self.sampler.period();
        let slips = self.slips(m.speed, &spin);
        for i in 0..4 {
            let braking = demand[i] > 0.0;
            if !braking && m.speed > 1.0 && spin[i] > 0.0 {
                self.radius[i] = m.speed / spin[i];
            }
            if !braking || m.speed < c.min_speed_kmh / 3.6 {
                self.enter(i, AbsMode::Open, m.time);
                self.pressure[i] = demand[i];
                self.last_slip[i] = slips[i];
                continue;
            }
            let s = slips[i];
            let growing = s > self.last_slip[i];
            let recovering = s < self.last_slip[i];
            let decel = (self.last_spin[i] - spin[i]) * self.radius[i] / dt;
            let locking = decel > c.hold_decel_mps2;
            let pulse_over = m.time - self.since[i] >= c.dump_pulse_s - 1e-9;
            let next = match self.mode[i] {
                AbsMode::Open | AbsMode::Apply if s > c.dump_slip => AbsMode::Dump,
                AbsMode::Open | AbsMode::Apply if locking => AbsMode::Hold,
                AbsMode::Dump if !growing || pulse_over => AbsMode::Hold,
                AbsMode::Hold if pulse_over && s > c.dump_slip && !recovering => AbsMode::Dump,
                AbsMode::Hold if s < c.release_slip && !locking => AbsMode::Apply,
                mode => mode,
            };
            self.enter(i, next, m.time);
            self.pressure[i] = match self.mode[i] {
                AbsMode::Open => demand[i],
                AbsMode::Apply => {
                    let p = self.pressure[i] + c.apply_rate_bar_per_s * BAR * dt;
                    if p >= demand[i] {
                        self.enter(i, AbsMode::Open, m.time);
                        demand[i]
                    } else {
                        p
                    }
                }
                AbsMode::Hold => self.pressure[i].min(demand[i]),
                AbsMode::Dump => {
                    (self.pressure[i].min(demand[i]) - c.dump_rate_bar_per_s * BAR * dt).max(0.0)
                }
            };
        }
        self.last_slip = slips;
        self.last_spin = spin;
        self.pressure
    }

    fn enter(&mut self, i: usize, mode: AbsMode, time: f64) {
        if self.mode[i] != mode {
            self.mode[i] = mode;
            self.since[i] = time;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn measurements(time: f64, speed: f64, spin: [f64; 4]) -> Measurements {
        Measurements {
            time,
            speed,
            wheel_spin: spin,
            ..Measurements::default()
        }
    }

    #[test]
    fn rules_dump_hold_apply_and_hand_over_below_the_cut_out_speed() {
        // The slip rules alone first: the wheel-deceleration rule off.
        let c = AbsConfig {
            hold_decel_mps2: 1e9,
            ..AbsConfig::default()
        };
        let mut abs = SlipThresholdAbs::new(c, 0.3);
        let demand = [100.0 * BAR; 4];
        let r = 0.31;
        let at =
            |slip: [f64; 4]| -> [f64; 4] { std::array::from_fn(|i| 20.0 * (1.0 - slip[i]) / r) };
        // Free rolling teaches the radius 0.31 m.
        abs.update(&measurements(0.0, 20.0, [20.0 / r; 4]), [0.0; 4]);
        // Slip 0.1 on every wheel: the driver's pressure passes.
        let p = abs.update(&measurements(0.005, 20.0, at([0.1; 4])), demand);
        assert_eq!(p, demand);
        assert_eq!(abs.modes(), [AbsMode::Open; 4]);
        // Slip 0.3 on FL only: FL dumps at the dump rate, the others keep the demand.
        let p = abs.update(&measurements(0.010, 20.0, at([0.3, 0.1, 0.1, 0.1])), demand);
        assert_eq!(abs.modes()[0], AbsMode::Dump);
        assert!((p[0] - (100.0 - 1500.0 * 0.005) * BAR).abs() < 1e-6);
        assert_eq!(p[1], demand[1]);
        // Still growing: dump on; the slip falls again (0.25): hold, above the release slip.
        let p = abs.update(
            &measurements(0.015, 20.0, at([0.35, 0.1, 0.1, 0.1])),
            demand,
        );
        assert_eq!(abs.modes()[0], AbsMode::Dump);
        let dumped = p[0];
        let p = abs.update(
            &measurements(0.020, 20.0, at([0.25, 0.1, 0.1, 0.1])),
            demand,
        );
        assert_eq!((abs.modes()[0], p[0]), (AbsMode::Hold, dumped));
        // Recovered below 5 %: apply at the apply rate.
        let p = abs.update(
            &measurements(0.025, 20.0, at([0.02, 0.1, 0.1, 0.1])),
            demand,
        );
        assert_eq!(abs.modes()[0], AbsMode::Apply);
        assert!((p[0] - dumped - 500.0 * BAR * 0.005).abs() < 1e-6);
        // Below 5 km/h the driver's pressure passes whatever the slip.
        let p = abs.update(&measurements(0.030, 1.0, [0.0; 4]), demand);
        assert_eq!(p, demand);
        // Between samples the held command is returned, never above the demand.
        let p = abs.update(&measurements(0.031, 20.0, [0.0; 4]), [50.0 * BAR; 4]);
        assert_eq!(p, [50.0 * BAR; 4]);
    }

    /// A wheel whose spin oscillates at 200 Hz, once per 5 ms ABS period, and is at its
    /// lowest at every sample: the sampled signal sees a steady slip of 0.25 and dumps; the
    /// period mean sees the mean slip 0.10 (the trapezoidal sum of a cosine over one whole
    /// period in five steps is zero) and lets the driver's pressure through.
    #[test]
    fn the_period_mean_averages_out_what_the_sample_aliases() {
        let (v, r) = (20.0, 0.3);
        let free = v / r;
        let spin = |t: f64| {
            if t < 0.0095 {
                free
            } else {
                free * (0.9 - 0.15 * (2.0 * std::f64::consts::PI * 200.0 * t).cos())
            }
        };
        let run = |wheel_speed| {
            let c = AbsConfig {
                hold_decel_mps2: 1e9,
                wheel_speed,
                ..AbsConfig::default()
            };
            let mut abs = SlipThresholdAbs::new(c, 0.31);
            let mut p = [0.0; 4];
            for k in 0..=15 {
                let t = k as f64 * 1e-3;
                let demand = if t < 0.0095 { 0.0 } else { 100.0 * BAR };
                p = abs.update(&measurements(t, v, [spin(t); 4]), [demand; 4]);
            }
            (abs.modes()[0], p[0])
        };
        let (mode, p) = run(WheelSpeedSignal::Sampled);
        assert!(mode != AbsMode::Open && p < 100.0 * BAR, "{mode:?} {p}");
        assert_eq!(
            run(WheelSpeedSignal::PeriodMean),
            (AbsMode::Open, 100.0 * BAR)
        );
    }

    #[test]
    fn every_setting_out_of_range_is_named() {
        assert_eq!(AbsConfig::default().invalid(), None);
        let d = AbsConfig::default();
        for (bad, key) in [
            (
                AbsConfig {
                    dump_slip: 1.0,
                    ..d
                },
                "dump_slip",
            ),
            (
                AbsConfig {
                    release_slip: 0.3,
                    ..d
                },
                "release_slip",
            ),
            (
                AbsConfig {
                    dump_pulse_s: 0.0,
                    ..d
                },
                "dump_pulse_s",
            ),
            (
                AbsConfig {
                    hold_decel_mps2: f64::NAN,
                    ..d
                },
                "hold_decel_mps2",
            ),
            (
                AbsConfig {
                    apply_rate_bar_per_s: -1.0,
                    ..d
                },
                "apply_rate_bar_per_s",
            ),
            (
                AbsConfig {
                    dump_rate_bar_per_s: 0.0,
                    ..d
                },
                "dump_rate_bar_per_s",
            ),
            (
                AbsConfig {
                    min_speed_kmh: f64::INFINITY,
                    ..d
                },
                "min_speed_kmh",
            ),
            (AbsConfig { period_s: 0.0, ..d }, "period_s"),
        ] {
            assert_eq!(bad.invalid().map(|v| v.0), Some(key));
        }
    }

    #[test]
    fn a_wheel_decelerating_faster_than_the_car_can_is_held_before_it_slips() {
        let mut abs = SlipThresholdAbs::new(AbsConfig::default(), 0.3);
        let (v, r) = (20.0, 0.3);
        abs.update(&measurements(0.0, v, [v / r; 4]), [0.0; 4]);
        // 60 bar demanded, the wheels still rolling freely.
        let p = abs.update(&measurements(0.005, v, [v / r; 4]), [60.0 * BAR; 4]);
        assert_eq!(abs.modes(), [AbsMode::Open; 4]);
        // FL's rim slows by 0.08 m/s in 5 ms (1.6 g; its slip only 0.4 %): held at 60 bar
        // although 100 bar are demanded; the others (0.6 g) follow the demand.
        let spin = [
            0.996 * v / r,
            0.9985 * v / r,
            0.9985 * v / r,
            0.9985 * v / r,
        ];
        let q = abs.update(&measurements(0.010, v, spin), [100.0 * BAR; 4]);
        assert_eq!(abs.modes()[0], AbsMode::Hold);
        assert_eq!(q[0], p[0]);
        assert_eq!(q[1], 100.0 * BAR);
    }
}
