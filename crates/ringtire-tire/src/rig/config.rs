//! The `[rig]` table of a scenario: the fixed-axle tyre test rig (flat road or drum,
//! prescribed load or axle height, speed, slip angle, camber, brake and drive torque,
//! wheel spin free or driven). Units are in the keys; unknown keys are errors.

use serde::Deserialize;

use crate::TireError;

/// A value over time: a constant, or a table of `[time_s, value]` rows interpolated
/// linearly and held beyond its ends. Two rows at the same time make a step.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Schedule {
    /// The same value at all times.
    Constant(f64),
    /// `[[t0, v0], [t1, v1], ...]` with non-decreasing times [s].
    Table(Vec<[f64; 2]>),
}

impl Default for Schedule {
    fn default() -> Self {
        Schedule::Constant(0.0)
    }
}

/// A schedule over an interval that none of its rows cuts: a linear function of time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Piece {
    /// Time the value refers to [s].
    t0: f64,
    /// Value at `t0`.
    v0: f64,
    /// Rate of change [unit/s] (0 on constants, steps and outside the table).
    pub rate: f64,
}

impl Piece {
    /// The value at time `t` [s].
    pub fn at(&self, t: f64) -> f64 {
        self.v0 + self.rate * (t - self.t0)
    }
}

impl Schedule {
    /// The value at time `t` [s].
    pub fn at(&self, t: f64) -> f64 {
        self.piece(t).at(t)
    }

    /// Rate of change at `t` [unit/s] (0 on constants, steps and outside the table).
    pub fn rate(&self, t: f64) -> f64 {
        self.piece(t).rate
    }

    /// The linear piece that holds from `t` on: the segment from the last row with time
    /// ≤ `t` (on a step, two rows at one time, the later value wins), held beyond the
    /// table's ends.
    pub(crate) fn piece(&self, t: f64) -> Piece {
        let hold = |v: f64| Piece {
            t0: t,
            v0: v,
            rate: 0.0,
        };
        match self {
            Schedule::Constant(v) => hold(*v),
            Schedule::Table(rows) => {
                let (first, last) = (rows[0], rows[rows.len() - 1]);
                if t < first[0] {
                    return hold(first[1]);
                }
                if t >= last[0] {
                    return hold(last[1]);
                }
                let i = rows.partition_point(|r| r[0] <= t) - 1;
                let (a, b) = (rows[i], rows[i + 1]);
                // b[0] > t ≥ a[0]: the segment has a positive span.
                Piece {
                    t0: a[0],
                    v0: a[1],
                    rate: (b[1] - a[1]) / (b[0] - a[0]),
                }
            }
        }
    }

    /// The earliest row time strictly after `t` [s], where the value or its rate may
    /// jump.
    pub(crate) fn next_row(&self, t: f64) -> Option<f64> {
        match self {
            Schedule::Constant(_) => None,
            Schedule::Table(rows) => rows.get(rows.partition_point(|r| r[0] <= t)).map(|r| r[0]),
        }
    }

    /// Check finiteness and non-decreasing times; `key` names the value in errors.
    pub fn validate(&self, key: &str) -> Result<(), TireError> {
        let bad = |message: &str| {
            Err(TireError::Config {
                key: key.to_string(),
                message: message.to_string(),
            })
        };
        match self {
            Schedule::Constant(v) if !v.is_finite() => bad("must be a finite number"),
            Schedule::Constant(_) => Ok(()),
            Schedule::Table(rows) if rows.is_empty() => {
                bad("table must have at least one [time_s, value] row")
            }
            Schedule::Table(rows) => {
                if rows.iter().any(|r| !r[0].is_finite() || !r[1].is_finite()) {
                    return bad("table entries must be finite numbers");
                }
                if rows.windows(2).any(|w| w[1][0] < w[0][0]) {
                    return bad("table times must not decrease");
                }
                Ok(())
            }
        }
    }

    fn any(&self, pred: impl Fn(f64) -> bool) -> bool {
        match self {
            Schedule::Constant(v) => pred(*v),
            Schedule::Table(rows) => rows.iter().any(|r| pred(r[1])),
        }
    }
}

/// How the wheel spins.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Spin {
    /// The rim turns under the tyre's torque, the drive torque and the brake.
    #[default]
    Free,
    /// The rim turns at `wheel_speed_rpm`.
    Driven,
}

/// The running surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Surface {
    /// A flat road (or flat belt) moving under the fixed axle.
    #[default]
    Flat,
    /// A drum of `drum_radius_m`.
    Drum,
}

fn default_rim_inertia() -> f64 {
    0.2
}

fn default_axle_mass() -> f64 {
    30.0
}

fn default_axle_damping() -> f64 {
    1000.0
}

fn default_friction() -> f64 {
    1.0
}

/// The `[rig]` table.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RigConfig {
    /// Road (belt or drum surface) speed [km/h]; negative runs in reverse.
    pub speed_kmh: Schedule,
    /// Prescribed vertical hub load [N] (the axle is free vertically). Exactly one of
    /// `fz_n` and `axle_height_m` is given.
    pub fz_n: Option<Schedule>,
    /// Prescribed wheel-centre height above the undisturbed road z = 0 [m] (the axle is
    /// fixed; obstacles raise the effective plane, not the axle).
    pub axle_height_m: Option<Schedule>,
    /// Slip angle of the wheel to the direction of travel [deg] (> 0 gives Fy < 0).
    #[serde(default)]
    pub slip_angle_deg: Schedule,
    /// Inclination of the wheel (rotation about the forward axis, ISO) [deg].
    #[serde(default)]
    pub camber_deg: Schedule,
    /// Brake torque capacity [N m] (≥ 0): opposes the spin, holds the wheel at rest.
    #[serde(default)]
    pub brake_torque_nm: Schedule,
    /// Drive torque on the rim [N m] (positive drives forward).
    #[serde(default)]
    pub drive_torque_nm: Schedule,
    /// `"free"` (default) or `"driven"`.
    #[serde(default)]
    pub spin: Spin,
    /// Rim speed when `spin = "driven"` [rpm].
    pub wheel_speed_rpm: Option<Schedule>,
    /// `"flat"` (default) or `"drum"`.
    #[serde(default)]
    pub surface: Surface,
    /// Drum radius when `surface = "drum"` [m].
    pub drum_radius_m: Option<f64>,
    /// Spin inertia of the rim and hub without the tyre [kg m²] (default 0.2).
    #[serde(default = "default_rim_inertia")]
    pub rim_inertia_kgm2: f64,
    /// Mass moving vertically with the axle under a prescribed load [kg] (default 30).
    #[serde(default = "default_axle_mass")]
    pub axle_mass_kg: f64,
    /// Damper between the axle and the rig frame under a prescribed load [N s/m]
    /// (default 1000: the load actuator's damping; without it the axle mass bounces on
    /// the tyre at about 12 Hz with ζ < 0.01).
    #[serde(default = "default_axle_damping")]
    pub axle_damping_nspm: f64,
    /// Inflation pressure [bar] (default: the file's INFLPRES).
    pub pressure_bar: Option<f64>,
    /// Friction scale of the surface [-] (default 1).
    #[serde(default = "default_friction")]
    pub friction: f64,
}

/// How the axle is held vertically.
#[derive(Debug, Clone, PartialEq)]
pub enum AxleSupport {
    /// Hub load [N] over time; the axle is free vertically.
    Load(Schedule),
    /// Wheel-centre height [m] over time.
    Height(Schedule),
}

impl RigConfig {
    /// The table `speed_kmh = <speed_kmh>` with every other key at its default (no
    /// vertical support yet: set `fz_n` or `axle_height_m`).
    pub(crate) fn at_speed(speed_kmh: f64) -> Self {
        Self {
            speed_kmh: Schedule::Constant(speed_kmh),
            fz_n: None,
            axle_height_m: None,
            slip_angle_deg: Schedule::default(),
            camber_deg: Schedule::default(),
            brake_torque_nm: Schedule::default(),
            drive_torque_nm: Schedule::default(),
            spin: Spin::default(),
            wheel_speed_rpm: None,
            surface: Surface::default(),
            drum_radius_m: None,
            rim_inertia_kgm2: default_rim_inertia(),
            axle_mass_kg: default_axle_mass(),
            axle_damping_nspm: default_axle_damping(),
            pressure_bar: None,
            friction: default_friction(),
        }
    }

    /// Every schedule of the table (those given), in the order of [`Self::frozen_at`].
    pub(crate) fn schedules(&self) -> impl Iterator<Item = &Schedule> {
        // Every field named (no `..`): a new one does not compile until it is listed here
        // or marked as not a schedule.
        let RigConfig {
            speed_kmh,
            fz_n,
            axle_height_m,
            slip_angle_deg,
            camber_deg,
            brake_torque_nm,
            drive_torque_nm,
            wheel_speed_rpm,
            spin: _,
            surface: _,
            drum_radius_m: _,
            rim_inertia_kgm2: _,
            axle_mass_kg: _,
            axle_damping_nspm: _,
            pressure_bar: _,
            friction: _,
        } = self;
        [
            Some(speed_kmh),
            fz_n.as_ref(),
            axle_height_m.as_ref(),
            Some(slip_angle_deg),
            Some(camber_deg),
            Some(brake_torque_nm),
            Some(drive_torque_nm),
            wheel_speed_rpm.as_ref(),
        ]
        .into_iter()
        .flatten()
    }

    /// The same rig with every schedule held at its value at time `t` [s].
    pub fn frozen_at(&self, t: f64) -> Self {
        let hold = |s: &Schedule| Schedule::Constant(s.at(t));
        Self {
            speed_kmh: hold(&self.speed_kmh),
            fz_n: self.fz_n.as_ref().map(hold),
            axle_height_m: self.axle_height_m.as_ref().map(hold),
            slip_angle_deg: hold(&self.slip_angle_deg),
            camber_deg: hold(&self.camber_deg),
            brake_torque_nm: hold(&self.brake_torque_nm),
            drive_torque_nm: hold(&self.drive_torque_nm),
            wheel_speed_rpm: self.wheel_speed_rpm.as_ref().map(hold),
            ..self.clone()
        }
    }

    /// Check the table: exactly one vertical support, finite values, spin and surface
    /// keys consistent. Errors name the key and what was expected.
    pub fn validate(&self) -> Result<AxleSupport, TireError> {
        let err = |key: &str, message: &str| TireError::Config {
            key: format!("rig.{key}"),
            message: message.to_string(),
        };
        self.speed_kmh.validate("rig.speed_kmh")?;
        self.slip_angle_deg.validate("rig.slip_angle_deg")?;
        self.camber_deg.validate("rig.camber_deg")?;
        self.brake_torque_nm.validate("rig.brake_torque_nm")?;
        self.drive_torque_nm.validate("rig.drive_torque_nm")?;
        if self.brake_torque_nm.any(|v| v < 0.0) {
            return Err(err("brake_torque_nm", "brake torque capacity must be ≥ 0"));
        }
        if self.slip_angle_deg.any(|v| v.abs() >= 89.0) {
            return Err(err(
                "slip_angle_deg",
                "slip angle must be below 89° in size",
            ));
        }
        if self.camber_deg.any(|v| v.abs() >= 60.0) {
            return Err(err("camber_deg", "camber must be below 60° in size"));
        }
        let support = match (&self.fz_n, &self.axle_height_m) {
            (Some(fz), None) => {
                fz.validate("rig.fz_n")?;
                if fz.any(|v| v < 0.0) {
                    return Err(err("fz_n", "load must be ≥ 0 N"));
                }
                AxleSupport::Load(fz.clone())
            }
            (None, Some(h)) => {
                h.validate("rig.axle_height_m")?;
                if h.any(|v| v <= 0.0) {
                    return Err(err("axle_height_m", "axle height must be > 0 m"));
                }
                AxleSupport::Height(h.clone())
            }
            _ => {
                return Err(err(
                    "fz_n",
                    "give exactly one of `fz_n` and `axle_height_m`",
                ));
            }
        };
        match (self.spin, &self.wheel_speed_rpm) {
            (Spin::Driven, Some(w)) => w.validate("rig.wheel_speed_rpm")?,
            (Spin::Driven, None) => {
                return Err(err("wheel_speed_rpm", "required when spin = \"driven\""));
            }
            (Spin::Free, Some(_)) => {
                return Err(err("wheel_speed_rpm", "only used with spin = \"driven\""));
            }
            (Spin::Free, None) => {}
        }
        match (self.surface, self.drum_radius_m) {
            (Surface::Drum, Some(r)) if r.is_finite() && r > 0.0 => {}
            (Surface::Drum, _) => {
                return Err(err(
                    "drum_radius_m",
                    "a positive drum radius is required when surface = \"drum\"",
                ));
            }
            (Surface::Flat, Some(_)) => {
                return Err(err("drum_radius_m", "only used with surface = \"drum\""));
            }
            (Surface::Flat, None) => {}
        }
        for (key, v) in [
            ("rim_inertia_kgm2", self.rim_inertia_kgm2),
            ("axle_mass_kg", self.axle_mass_kg),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(err(key, "must be positive"));
            }
        }
        if !(self.axle_damping_nspm.is_finite() && self.axle_damping_nspm >= 0.0) {
            return Err(err("axle_damping_nspm", "must be ≥ 0"));
        }
        if let Some(p) = self.pressure_bar
            && !(p.is_finite() && p > 0.0)
        {
            return Err(err("pressure_bar", "must be positive"));
        }
        if !(self.friction.is_finite() && self.friction >= 0.0) {
            return Err(err("friction", "must be ≥ 0"));
        }
        Ok(support)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedule_interpolates_holds_and_steps() {
        let s: Schedule =
            toml::from_str::<toml::Table>("s = [[0.0, 0.0], [1.0, 2.0], [1.0, 5.0], [2.0, 5.0]]")
                .unwrap()["s"]
                .clone()
                .try_into()
                .unwrap();
        assert_eq!(s.at(-1.0), 0.0);
        assert_eq!(s.at(0.5), 1.0);
        assert_eq!(s.at(1.0), 5.0);
        assert_eq!(s.at(3.0), 5.0);
        assert_eq!(s.rate(0.5), 2.0);
        // The piece that holds after the step at 1 s, and the rows inside an interval.
        assert_eq!(s.piece(1.0).at(1.5), 5.0);
        assert_eq!(s.piece(0.5).at(1.0), 2.0);
        assert_eq!(s.next_row(0.5), Some(1.0));
        assert_eq!(s.next_row(1.0), Some(2.0));
        assert_eq!(s.next_row(2.0), None);
    }

    #[test]
    fn frozen_at_holds_every_schedule_at_its_value() {
        let table = "[[0.0, 1.0], [1.0, 3.0]]";
        let keys = [
            "speed_kmh",
            "fz_n",
            "axle_height_m",
            "slip_angle_deg",
            "camber_deg",
            "brake_torque_nm",
            "drive_torque_nm",
            "wheel_speed_rpm",
        ];
        let text: String = keys.iter().map(|k| format!("{k} = {table}\n")).collect();
        let c: RigConfig = toml::from_str(&text).unwrap();
        assert_eq!(c.schedules().count(), keys.len());
        let frozen = c.frozen_at(0.5);
        assert_eq!(frozen.schedules().count(), keys.len());
        assert!(frozen.schedules().all(|s| *s == Schedule::Constant(2.0)));
    }

    #[test]
    fn at_speed_is_the_table_with_only_the_speed() {
        let parsed: RigConfig = toml::from_str("speed_kmh = 39.0").unwrap();
        assert_eq!(RigConfig::at_speed(39.0), parsed);
    }

    #[test]
    fn unknown_keys_and_missing_support_are_errors() {
        assert!(
            toml::from_str::<RigConfig>("speed_kmh = 39.0\nfz_n = 4000.0\nspeed = 1.0").is_err()
        );
        let c: RigConfig = toml::from_str("speed_kmh = 39.0").unwrap();
        assert!(c.validate().is_err());
        let c: RigConfig = toml::from_str("speed_kmh = 39.0\nfz_n = -5.0").unwrap();
        assert!(c.validate().is_err());
        let c: RigConfig =
            toml::from_str("speed_kmh = 39.0\nfz_n = 4000.0\nsurface = \"drum\"").unwrap();
        assert!(c.validate().is_err());
        let c: RigConfig = toml::from_str(
            "speed_kmh = [[0.0, 39.0], [1.0, 0.0]]\nfz_n = 4000.0\nbrake_torque_nm = 300.0",
        )
        .unwrap();
        assert!(matches!(c.validate(), Ok(AxleSupport::Load(_))));
    }

    #[test]
    fn an_angle_out_of_range_is_an_error_naming_its_key() {
        for (key, value) in [("slip_angle_deg", 89.0), ("camber_deg", -60.0)] {
            let text = format!("speed_kmh = 39.0\nfz_n = 4000.0\n{key} = {value}");
            let c: RigConfig = toml::from_str(&text).unwrap();
            let message = c.validate().unwrap_err().to_string();
            assert!(message.contains(&format!("rig.{key}")), "{message}");
        }
    }
}
