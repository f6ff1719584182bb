//! Test support: a simple point-contact tire with saturating linear slip forces, written
//! here so the vehicle can be tested on its own (its friction is exactly `mu`).
#![allow(dead_code, non_snake_case)]

use ringtire_core::Vec3;
use ringtire_tire::{ContactOutput, EffectivePlane, MassProperties, Tire, TireInput, TireOutput};
use ringtire_vehicle::{InitialConditions, Vehicle, VehicleFile};

/// Point-contact tire: linear vertical spring, slip forces C·κ and C·tanα saturated
/// smoothly at μ·Fz (tanh of the combined magnitude), pneumatic trail, rolling resistance.
#[derive(Debug, Clone)]
pub struct SimpleTire {
    pub r0: f64,
    pub kz: f64,
    pub cz: f64,
    pub mu: f64,
    pub kx_per_fz: f64,
    pub ky_per_fz: f64,
    pub trail: f64,
    pub rolling_resistance: f64,
}

impl Default for SimpleTire {
    fn default() -> Self {
        Self {
            r0: 0.3135,
            kz: 209_650.0,
            cz: 300.0,
            mu: 0.9,
            kx_per_fz: 21.0,
            ky_per_fz: 14.0,
            trail: 0.025,
            rolling_resistance: 0.007,
        }
    }
}

impl Tire for SimpleTire {
    type State = ();

    fn initial_state(&self, _input: &TireInput) -> Self::State {}

    fn evaluate(&self, _state: &(), input: &TireInput) -> ((), TireOutput) {
        let n = input.plane.n_R_E.into_inner();
        let x_c = input.r_EC * Vec3::x();
        let x_w = (x_c - n * x_c.dot(&n)).normalize();
        let y_w = n.cross(&x_w);
        let d = (input.p_EC_E - input.plane.p_ER_E).dot(&n);
        let cp = input.p_EC_E - n * d;
        let v_c = input.v_EC_E + input.w_EC_E.cross(&(cp - input.p_EC_E));
        let fz = (self.kz * (self.r0 - d) - self.cz * input.v_EC_E.dot(&n)).max(0.0);
        let re = self.r0 - (self.r0 - d).max(0.0) / 3.0;
        let (vx, vy) = (v_c.dot(&x_w), v_c.dot(&y_w));
        let vref = vx.abs().max(1.0);
        let kappa = -(vx - input.omega_rim * re) / vref;
        let tan_alpha = vy / vref;
        let mu = self.mu * input.plane.friction;
        let (fx0, fy0) = (
            self.kx_per_fz * fz * kappa,
            -self.ky_per_fz * fz * tan_alpha,
        );
        let f0 = fx0.hypot(fy0);
        let scale = if f0 > 1e-9 && fz > 0.0 {
            mu * fz * (f0 / (mu * fz)).tanh() / f0
        } else {
            1.0
        };
        let (fx, fy) = (fx0 * scale, fy0 * scale);
        let mz = -self.trail * fy;
        let my = -self.rolling_resistance * fz * re * (vx / 0.5).tanh();
        let f = x_w * fx + y_w * fy + n * fz;
        let m = (cp - input.p_EC_E).cross(&f) + n * mz + y_w * my;
        let out = TireOutput {
            f_hub_E: f,
            m_hub_E: m,
            contact: ContactOutput {
                fx,
                fy,
                fz,
                mx: 0.0,
                my,
                mz,
                kappa,
                alpha: tan_alpha.atan(),
                gamma: 0.0,
                vx,
                a: 0.08,
                b: 0.08,
                re,
                rl: d,
                bottomed: false,
            },
            ..Default::default()
        };
        ((), out)
    }

    fn rim_share(&self) -> MassProperties {
        MassProperties {
            mass: 9.3,
            i_diametral: 0.4,
            i_polar: 0.736,
        }
    }
}

pub fn default_file() -> VehicleFile {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/vehicles/b_class_hatchback.toml"
    );
    VehicleFile::read(std::path::Path::new(path)).expect("default vehicle file")
}

pub fn flat() -> [EffectivePlane; 4] {
    [EffectivePlane::level(0.0); 4]
}

pub fn vehicle_at<T: Tire>(tire: T, speed: f64) -> Vehicle<T> {
    let params = default_file().to_params().unwrap();
    Vehicle::new(
        params,
        tire,
        InitialConditions {
            speed,
            ..Default::default()
        },
        &flat(),
    )
    .unwrap()
}

/// Index of a channel by name.
pub fn channel<T: Tire>(v: &Vehicle<T>, name: &str) -> usize {
    v.channels()
        .iter()
        .position(|c| c.name == name)
        .unwrap_or_else(|| panic!("no channel {name}"))
}

/// The property file `data/tir/<name>.tir`.
pub fn tir(name: &str) -> ringtire_mf::MagicFormula {
    let path = format!("{}/../../data/tir/{name}.tir", env!("CARGO_MANIFEST_DIR"));
    ringtire_mf::MagicFormula::from_file(std::path::Path::new(&path))
        .unwrap_or_else(|e| panic!("{name}.tir: {e}"))
}

/// The steady-state Magic Formula tire of the TNO 205/60R15 property file.
pub fn mf_tire() -> ringtire_tire::MfSteady {
    ringtire_tire::MfSteady::new(tir("TNO_car205_60R15"))
}

/// The rigid-ring tire of the TNO 205/60R15 property file, without overrides.
pub fn ring_tire() -> ringtire_tire::RigidRing {
    ringtire_tire::RigidRing::new(
        tir("TNO_car205_60R15"),
        &ringtire_tire::RingOverrides::default(),
    )
    .expect("ring parameters of the TNO .tir")
}
