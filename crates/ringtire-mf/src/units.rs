//! The `[UNITS]` block of a property file: the unit of every dimensional value, and the
//! factor that brings each kind of quantity to SI (`ecosystem.md` §1.3).

/// The physical kind of a property-file value, which decides its conversion to SI.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dim {
    /// Dimensionless (all Magic Formula shape coefficients and scaling factors).
    None,
    /// Length L.
    Length,
    /// Time T.
    Time,
    /// Speed L/T.
    Speed,
    /// Pressure F/L².
    Pressure,
    /// Mass M.
    Mass,
    /// Moment of inertia M·L².
    Inertia,
    /// Acceleration L/T².
    Acceleration,
    /// Force F.
    Force,
    /// Translational stiffness F/L.
    Stiffness,
    /// Translational damping F·T/L.
    Damping,
    /// Moment F·L (per radian for rotational stiffnesses).
    Moment,
    /// Frequency 1/T.
    Frequency,
    /// Angle.
    Angle,
    /// Inverse length 1/L.
    PerLength,
    /// Inverse area 1/L².
    PerLengthSquared,
}

/// Factors from the file's units to SI: `si = file_value · factor`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitSystem {
    /// Metres per file length unit.
    pub length: f64,
    /// Newtons per file force unit.
    pub force: f64,
    /// Radians per file angle unit.
    pub angle: f64,
    /// Kilograms per file mass unit.
    pub mass: f64,
    /// Seconds per file time unit.
    pub time: f64,
}

impl Default for UnitSystem {
    fn default() -> Self {
        Self::SI
    }
}

impl UnitSystem {
    /// Metre, newton, radian, kilogram, second.
    pub const SI: UnitSystem = UnitSystem {
        length: 1.0,
        force: 1.0,
        angle: 1.0,
        mass: 1.0,
        time: 1.0,
    };

    /// The factor that converts a value of kind `dim` from file units to SI.
    pub fn factor(&self, dim: Dim) -> f64 {
        let (l, f, t, m) = (self.length, self.force, self.time, self.mass);
        match dim {
            Dim::None => 1.0,
            Dim::Length => l,
            Dim::Time => t,
            Dim::Speed => l / t,
            Dim::Pressure => f / (l * l),
            Dim::Mass => m,
            Dim::Inertia => m * l * l,
            Dim::Acceleration => l / (t * t),
            Dim::Force => f,
            Dim::Stiffness => f / l,
            Dim::Damping => f * t / l,
            Dim::Moment => f * l,
            Dim::Frequency => 1.0 / t,
            Dim::Angle => self.angle,
            Dim::PerLength => 1.0 / l,
            Dim::PerLengthSquared => 1.0 / (l * l),
        }
    }

    /// Sets one base unit from its `[UNITS]` key (`LENGTH`, `FORCE`, `ANGLE`, `MASS`,
    /// `TIME`) and name (case-insensitive: `'meter'`, `'mm'`, `'kN'`, `'deg'`, ...).
    /// Returns `false` if the name is not a unit of that key.
    pub fn set(&mut self, key: &str, name: &str) -> bool {
        let n = name.trim().to_ascii_lowercase();
        let factor = match key {
            "LENGTH" => match n.as_str() {
                "meter" | "meters" | "metre" | "metres" | "m" => 1.0,
                "mm" | "millimeter" | "millimeters" | "millimetre" => 1e-3,
                "cm" | "centimeter" | "centimeters" | "centimetre" => 1e-2,
                "km" | "kilometer" | "kilometers" | "kilometre" => 1e3,
                "in" | "inch" | "inches" => 0.0254,
                "ft" | "foot" | "feet" => 0.3048,
                "mile" | "miles" => 1609.344,
                _ => return false,
            },
            "FORCE" => match n.as_str() {
                "newton" | "newtons" | "n" => 1.0,
                "kn" | "kilonewton" | "kilonewtons" => 1e3,
                "kgf" | "kilogram_force" => 9.80665,
                "lbf" | "pound_force" => 4.448_221_615_260_5,
                "dyne" => 1e-5,
                _ => return false,
            },
            "ANGLE" => match n.as_str() {
                "radian" | "radians" | "rad" => 1.0,
                "degree" | "degrees" | "deg" => std::f64::consts::PI / 180.0,
                _ => return false,
            },
            "MASS" => match n.as_str() {
                "kg" | "kilogram" | "kilograms" => 1.0,
                "g" | "gram" | "grams" => 1e-3,
                "ton" | "tonne" | "tonnes" | "t" => 1e3,
                "lbm" | "pound_mass" => 0.453_592_37,
                "slug" => 14.593_902_937,
                _ => return false,
            },
            "TIME" => match n.as_str() {
                "second" | "seconds" | "sec" | "s" => 1.0,
                "ms" | "millisecond" | "milliseconds" => 1e-3,
                "min" | "minute" | "minutes" => 60.0,
                "hour" | "hours" | "h" => 3600.0,
                _ => return false,
            },
            _ => return false,
        };
        match key {
            "LENGTH" => self.length = factor,
            "FORCE" => self.force = factor,
            "ANGLE" => self.angle = factor,
            "MASS" => self.mass = factor,
            _ => self.time = factor,
        }
        true
    }
}
