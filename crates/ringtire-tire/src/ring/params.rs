//! Rigid-ring parameters: their derivation from the .tir (MF-Swift sections) and their
//! overrides from TOML (`docs/rigid-ring.md` derives every value).
//!
//! - Sidewall stiffnesses from the FREQ_* keys read as the undamped frequencies of the
//!   belt alone with the rim held and the tyre off the ground, not spinning
//!   (`literature.md` §3.6.1): c = m·(2π f)².
//! - Sidewall dampers from the DAMP_* damping ratios of those same modes: k = 2ζ·√(c·m).
//! - Residual (contact-zone) springs from the overall static stiffnesses of the loaded
//!   tyre, in series with the sidewall and the tread brush (the consistent split of
//!   `literature.md` §3.6.4), residual dampers DAMP_RESIDUAL·c.

use serde::Deserialize;

/// The MF quantities at the load where the residual springs are split off: the overall
/// static stiffnesses and the contact-patch properties (all from the MF constructive
/// relations at that load).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SplitPoint {
    /// Load of the split [N].
    pub fz: f64,
    /// Overall longitudinal stiffness Cx at `fz` [N/m] [B2010 (17)].
    pub cx: f64,
    /// Overall lateral stiffness Cy at `fz` [N/m] [B2010 (18)].
    pub cy: f64,
    /// Overall yaw stiffness Cψ [N m/rad].
    pub cpsi: f64,
    /// Contact-patch half length a at `fz` [m].
    pub a: f64,
    /// Longitudinal slip stiffness Kxκ at `fz` [N].
    pub kxk: f64,
    /// Cornering stiffness |Kyα| at `fz` [N/rad].
    pub kya: f64,
    /// Effective rolling radius at `fz` [m].
    pub re: f64,
    /// Loaded radius (wheel centre to road) at `fz` [m].
    pub rl: f64,
}

/// The parameters of the rigid ring, the residual springs and the slip model, in SI.
///
/// Frames: sidewall quantities act between rim and belt along the wheel-carrier axes C
/// (x forward, y along the spin axis, z up); residual quantities act between the belt's
/// contact point and the contact body in the contact frame W.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RingParams {
    /// Belt (ring) mass m_b [kg].
    pub belt_mass: f64,
    /// Belt diametral moment of inertia I_bx = I_bz [kg m²].
    pub belt_ixx: f64,
    /// Belt polar moment of inertia I_by [kg m²].
    pub belt_iyy: f64,
    /// Gravity on the belt along the earth z axis [m/s²] (negative: down).
    pub gravity: f64,
    /// Sidewall stiffness along C x, c_bx [N/m].
    pub c_bx: f64,
    /// Sidewall stiffness along C y, c_by [N/m].
    pub c_by: f64,
    /// Sidewall stiffness along C z, c_bz [N/m].
    pub c_bz: f64,
    /// Sidewall camber stiffness about C x, c_bγ [N m/rad].
    pub c_bgamma: f64,
    /// Sidewall wind-up stiffness about C y, c_bθ [N m/rad].
    pub c_btheta: f64,
    /// Sidewall yaw stiffness about C z, c_bψ [N m/rad].
    pub c_bpsi: f64,
    /// Sidewall damper along C x [N s/m].
    pub k_bx: f64,
    /// Sidewall damper along C y [N s/m].
    pub k_by: f64,
    /// Sidewall damper along C z [N s/m].
    pub k_bz: f64,
    /// Sidewall camber damper [N m s/rad].
    pub k_bgamma: f64,
    /// Sidewall wind-up damper [N m s/rad].
    pub k_btheta: f64,
    /// Sidewall yaw damper [N m s/rad].
    pub k_bpsi: f64,
    /// Residual longitudinal stiffness c_rx (contact body to belt, W x) [N/m].
    pub c_rx: f64,
    /// Residual lateral stiffness c_ry (W y) [N/m].
    pub c_ry: f64,
    /// Residual yaw stiffness c_rψ (about W z) [N m/rad].
    pub c_rpsi: f64,
    /// Residual longitudinal damper [N s/m].
    pub k_rx: f64,
    /// Residual lateral damper [N s/m].
    pub k_ry: f64,
    /// Residual yaw damper [N m s/rad].
    pub k_rpsi: f64,
    /// Damper on the belt's velocity along the road normal [N s/m].
    pub vertical_damping: f64,
    /// Low-speed damping time constant, multiplying the brush stiffness K/σc [s].
    pub damp_vlow: f64,
    /// Contact-patch relaxation length σc [m]; `None`: the half contact length a(Fz).
    pub contact_relaxation_length: Option<f64>,
    /// Trail-slip relaxation length σ2 [m]; `None`: a(Fz) (seed Eq. 9).
    pub trail_relaxation_length: Option<f64>,
    /// Camber relaxation length σ3 [m]; `None`: a(Fz) (seed Eq. 9).
    pub camber_relaxation_length: Option<f64>,
}

/// Optional TOML overrides of the rigid-ring parameters, units in the keys.
///
/// Keys of the first group replace the .tir inputs before the derivation; keys of the
/// second group replace derived values after it. A key left out keeps its value.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RingOverrides {
    /// BELT_MASS [kg].
    pub belt_mass_kg: Option<f64>,
    /// BELT_IXX [kg m²].
    pub belt_ixx_kgm2: Option<f64>,
    /// BELT_IYY [kg m²].
    pub belt_iyy_kgm2: Option<f64>,
    /// FREQ_LONG (fore/aft and vertical) [Hz].
    pub freq_long_hz: Option<f64>,
    /// FREQ_LAT [Hz].
    pub freq_lat_hz: Option<f64>,
    /// FREQ_YAW (yaw and camber) [Hz].
    pub freq_yaw_hz: Option<f64>,
    /// FREQ_WINDUP [Hz].
    pub freq_windup_hz: Option<f64>,
    /// DAMP_LONG [-].
    pub damp_long_ratio: Option<f64>,
    /// DAMP_LAT [-].
    pub damp_lat_ratio: Option<f64>,
    /// DAMP_YAW [-].
    pub damp_yaw_ratio: Option<f64>,
    /// DAMP_WINDUP [-].
    pub damp_windup_ratio: Option<f64>,
    /// DAMP_RESIDUAL [s].
    pub damp_residual_s: Option<f64>,
    /// DAMP_VLOW [s].
    pub damp_vlow_s: Option<f64>,
    /// Overall longitudinal stiffness target of the split [N/m].
    pub longitudinal_stiffness_npm: Option<f64>,
    /// Overall lateral stiffness target of the split [N/m].
    pub lateral_stiffness_npm: Option<f64>,
    /// Overall yaw stiffness target of the split [N m/rad].
    pub yaw_stiffness_nmprad: Option<f64>,
    /// Load at which the residual springs are split off [N] (default FNOMIN).
    pub split_load_n: Option<f64>,
    /// Largest residual stiffness as a multiple of the sidewall stiffness of the same
    /// direction, used where the series split leaves no compliance [-] (default 10).
    pub max_residual_ratio: Option<f64>,
    /// c_bx [N/m].
    pub c_bx_npm: Option<f64>,
    /// c_by [N/m].
    pub c_by_npm: Option<f64>,
    /// c_bz [N/m].
    pub c_bz_npm: Option<f64>,
    /// c_bγ [N m/rad].
    pub c_bgamma_nmprad: Option<f64>,
    /// c_bθ [N m/rad].
    pub c_btheta_nmprad: Option<f64>,
    /// c_bψ [N m/rad].
    pub c_bpsi_nmprad: Option<f64>,
    /// k_bx [N s/m].
    pub k_bx_nspm: Option<f64>,
    /// k_by [N s/m].
    pub k_by_nspm: Option<f64>,
    /// k_bz [N s/m].
    pub k_bz_nspm: Option<f64>,
    /// k_bγ [N m s/rad].
    pub k_bgamma_nmsprad: Option<f64>,
    /// k_bθ [N m s/rad].
    pub k_btheta_nmsprad: Option<f64>,
    /// k_bψ [N m s/rad].
    pub k_bpsi_nmsprad: Option<f64>,
    /// c_rx [N/m].
    pub c_rx_npm: Option<f64>,
    /// c_ry [N/m].
    pub c_ry_npm: Option<f64>,
    /// c_rψ [N m/rad].
    pub c_rpsi_nmprad: Option<f64>,
    /// k_rx [N s/m].
    pub k_rx_nspm: Option<f64>,
    /// k_ry [N s/m].
    pub k_ry_nspm: Option<f64>,
    /// k_rψ [N m s/rad].
    pub k_rpsi_nmsprad: Option<f64>,
    /// Damper on the belt's normal velocity [N s/m] (default VERTICAL_DAMPING).
    pub vertical_damping_nspm: Option<f64>,
    /// Contact-patch relaxation length σc [m] (default a(Fz)).
    pub contact_relaxation_length_m: Option<f64>,
    /// Trail-slip relaxation length σ2 [m] (default a(Fz)).
    pub trail_relaxation_length_m: Option<f64>,
    /// Camber relaxation length σ3 [m] (default a(Fz)).
    pub camber_relaxation_length_m: Option<f64>,
}

/// The .tir values the derivation reads (SI), gathered so overrides can replace them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RingInputs {
    /// BELT_MASS [kg].
    pub belt_mass: f64,
    /// BELT_IXX [kg m²].
    pub belt_ixx: f64,
    /// BELT_IYY [kg m²].
    pub belt_iyy: f64,
    /// GRAVITY [m/s²].
    pub gravity: f64,
    /// FREQ_LONG [Hz].
    pub freq_long: f64,
    /// FREQ_LAT [Hz].
    pub freq_lat: f64,
    /// FREQ_YAW [Hz].
    pub freq_yaw: f64,
    /// FREQ_WINDUP [Hz].
    pub freq_windup: f64,
    /// DAMP_LONG [-].
    pub damp_long: f64,
    /// DAMP_LAT [-].
    pub damp_lat: f64,
    /// DAMP_YAW [-].
    pub damp_yaw: f64,
    /// DAMP_WINDUP [-].
    pub damp_windup: f64,
    /// DAMP_RESIDUAL [s].
    pub damp_residual: f64,
    /// DAMP_VLOW [s].
    pub damp_vlow: f64,
    /// VERTICAL_DAMPING [N s/m].
    pub vertical_damping: f64,
}

/// Why a parameter set cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RingParamError {
    /// A parameter that must be positive and finite is not.
    #[error("rigid-ring parameter `{name}` must be positive and finite, got {value}")]
    NotPositive {
        /// Parameter (TOML key or .tir key).
        name: &'static str,
        /// Offending value.
        value: f64,
    },
    /// A parameter that must be finite and ≥ 0 is not.
    #[error("rigid-ring parameter `{name}` must be finite and not negative, got {value}")]
    Negative {
        /// Parameter (TOML key or .tir key).
        name: &'static str,
        /// Offending value.
        value: f64,
    },
}

fn positive(name: &'static str, value: f64) -> Result<f64, RingParamError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(RingParamError::NotPositive { name, value })
    }
}

fn non_negative(name: &'static str, value: f64) -> Result<f64, RingParamError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(RingParamError::Negative { name, value })
    }
}

/// Stiffness of a one-degree-of-freedom mode of frequency `f` [Hz] on mass `m`.
fn modal_stiffness(m: f64, f: f64) -> f64 {
    let w = 2.0 * std::f64::consts::PI * f;
    m * w * w // c = m ω² [literature §3.6.1]
}

/// Damper of a one-degree-of-freedom mode with damping ratio `zeta`.
fn modal_damper(m: f64, c: f64, zeta: f64) -> f64 {
    2.0 * zeta * (c * m).sqrt() // k = 2ζ√(cm) [literature §3.6.1]
}

/// Residual stiffness that leaves the series compliance `residual_compliance`, capped at
/// `cap` where the split leaves nothing (or less than nothing) for the contact zone.
fn residual(residual_compliance: f64, cap: f64) -> f64 {
    if residual_compliance * cap > 1.0 {
        1.0 / residual_compliance
    } else {
        // DEVIATION: the consistent split of literature §3.6.4 goes negative at some
        // loads; the residual spring is then capped (documented in docs/rigid-ring.md).
        cap
    }
}

impl RingParams {
    /// Derive the parameters from the .tir inputs and the MF quantities at the split
    /// load, then apply `ov`. Every stiffness, inertia and relaxation length must come
    /// out positive and finite, every damper finite and ≥ 0.
    pub fn derive(
        inputs: &RingInputs,
        split: &SplitPoint,
        ov: &RingOverrides,
    ) -> Result<Self, RingParamError> {
        let i = RingInputs {
            belt_mass: ov.belt_mass_kg.unwrap_or(inputs.belt_mass),
            belt_ixx: ov.belt_ixx_kgm2.unwrap_or(inputs.belt_ixx),
            belt_iyy: ov.belt_iyy_kgm2.unwrap_or(inputs.belt_iyy),
            freq_long: ov.freq_long_hz.unwrap_or(inputs.freq_long),
            freq_lat: ov.freq_lat_hz.unwrap_or(inputs.freq_lat),
            freq_yaw: ov.freq_yaw_hz.unwrap_or(inputs.freq_yaw),
            freq_windup: ov.freq_windup_hz.unwrap_or(inputs.freq_windup),
            damp_long: ov.damp_long_ratio.unwrap_or(inputs.damp_long),
            damp_lat: ov.damp_lat_ratio.unwrap_or(inputs.damp_lat),
            damp_yaw: ov.damp_yaw_ratio.unwrap_or(inputs.damp_yaw),
            damp_windup: ov.damp_windup_ratio.unwrap_or(inputs.damp_windup),
            damp_residual: ov.damp_residual_s.unwrap_or(inputs.damp_residual),
            damp_vlow: ov.damp_vlow_s.unwrap_or(inputs.damp_vlow),
            vertical_damping: ov.vertical_damping_nspm.unwrap_or(inputs.vertical_damping),
            ..*inputs
        };
        let m = positive("belt_mass_kg", i.belt_mass)?;
        let ix = positive("belt_ixx_kgm2", i.belt_ixx)?;
        let iy = positive("belt_iyy_kgm2", i.belt_iyy)?;
        positive("freq_long_hz", i.freq_long)?;
        positive("freq_lat_hz", i.freq_lat)?;
        positive("freq_yaw_hz", i.freq_yaw)?;
        positive("freq_windup_hz", i.freq_windup)?;
        for (name, v) in [
            ("damp_long_ratio", i.damp_long),
            ("damp_lat_ratio", i.damp_lat),
            ("damp_yaw_ratio", i.damp_yaw),
            ("damp_windup_ratio", i.damp_windup),
            ("damp_residual_s", i.damp_residual),
            ("damp_vlow_s", i.damp_vlow),
            ("vertical_damping_nspm", i.vertical_damping),
        ] {
            non_negative(name, v)?;
        }

        // Sidewall springs and dampers [literature §3.6.3].
        let c_bx = ov.c_bx_npm.unwrap_or(modal_stiffness(m, i.freq_long));
        let c_bz = ov.c_bz_npm.unwrap_or(modal_stiffness(m, i.freq_long));
        let c_by = ov.c_by_npm.unwrap_or(modal_stiffness(m, i.freq_lat));
        let c_bgamma = ov
            .c_bgamma_nmprad
            .unwrap_or(modal_stiffness(ix, i.freq_yaw));
        let c_bpsi = ov.c_bpsi_nmprad.unwrap_or(modal_stiffness(ix, i.freq_yaw));
        let c_btheta = ov
            .c_btheta_nmprad
            .unwrap_or(modal_stiffness(iy, i.freq_windup));
        let c_bx = positive("c_bx_npm", c_bx)?;
        let c_by = positive("c_by_npm", c_by)?;
        let c_bz = positive("c_bz_npm", c_bz)?;
        let c_bgamma = positive("c_bgamma_nmprad", c_bgamma)?;
        let c_btheta = positive("c_btheta_nmprad", c_btheta)?;
        let c_bpsi = positive("c_bpsi_nmprad", c_bpsi)?;

        // Residual springs: the consistent split [literature §3.6.4]. The belt's
        // wind-up moves the contact point by re·θ and Fx acts on it with lever re, so
        // the wind-up compliance in series is re²/c_bθ.
        let cap = ov.max_residual_ratio.unwrap_or(10.0);
        positive("max_residual_ratio", cap)?;
        let [cx, cy, cpsi] = ov.overall_stiffness(split);
        let cx = positive("longitudinal_stiffness_npm", cx)?;
        let cy = positive("lateral_stiffness_npm", cy)?;
        let cpsi = positive("yaw_stiffness_nmprad", cpsi)?;
        let a = positive("contact half length a", split.a)?;
        let kxk = positive("slip stiffness Kxk", split.kxk)?;
        let kya = positive("cornering stiffness Kya", split.kya)?;
        let rl = positive("loaded radius", split.rl)?;
        let re = positive("effective rolling radius", split.re)?;
        // The lateral force acts on the belt at the belt centre's height above the road,
        // rl plus the sidewall's vertical deflection.
        let rl_b = rl + split.fz / c_bz;
        let sigma_c = ov.contact_relaxation_length_m.unwrap_or(a);
        positive("contact_relaxation_length_m", sigma_c)?;
        let c_rx_default = residual(
            1.0 / cx - sigma_c / kxk - 1.0 / c_bx - re * re / c_btheta,
            cap * c_bx,
        );
        let c_ry_default = residual(
            1.0 / cy - sigma_c / kya - 1.0 / c_by - rl_b * rl_b / c_bgamma,
            cap * c_by,
        );
        let c_rpsi_default = residual(1.0 / cpsi - 1.0 / c_bpsi, cap * c_bpsi);
        let c_rx = positive("c_rx_npm", ov.c_rx_npm.unwrap_or(c_rx_default))?;
        let c_ry = positive("c_ry_npm", ov.c_ry_npm.unwrap_or(c_ry_default))?;
        let c_rpsi = positive("c_rpsi_nmprad", ov.c_rpsi_nmprad.unwrap_or(c_rpsi_default))?;

        let p = RingParams {
            belt_mass: m,
            belt_ixx: ix,
            belt_iyy: iy,
            gravity: i.gravity,
            c_bx,
            c_by,
            c_bz,
            c_bgamma,
            c_btheta,
            c_bpsi,
            k_bx: ov.k_bx_nspm.unwrap_or(modal_damper(m, c_bx, i.damp_long)),
            k_by: ov.k_by_nspm.unwrap_or(modal_damper(m, c_by, i.damp_lat)),
            k_bz: ov.k_bz_nspm.unwrap_or(modal_damper(m, c_bz, i.damp_long)),
            k_bgamma: ov
                .k_bgamma_nmsprad
                .unwrap_or(modal_damper(ix, c_bgamma, i.damp_yaw)),
            k_btheta: ov
                .k_btheta_nmsprad
                .unwrap_or(modal_damper(iy, c_btheta, i.damp_windup)),
            k_bpsi: ov
                .k_bpsi_nmsprad
                .unwrap_or(modal_damper(ix, c_bpsi, i.damp_yaw)),
            c_rx,
            c_ry,
            c_rpsi,
            // Residual dampers proportional to stiffness (DAMP_RESIDUAL, .tir comment).
            k_rx: ov.k_rx_nspm.unwrap_or(i.damp_residual * c_rx),
            k_ry: ov.k_ry_nspm.unwrap_or(i.damp_residual * c_ry),
            k_rpsi: ov.k_rpsi_nmsprad.unwrap_or(i.damp_residual * c_rpsi),
            vertical_damping: i.vertical_damping,
            damp_vlow: i.damp_vlow,
            contact_relaxation_length: ov.contact_relaxation_length_m,
            trail_relaxation_length: ov.trail_relaxation_length_m,
            camber_relaxation_length: ov.camber_relaxation_length_m,
        };
        for (name, v) in [
            ("k_bx_nspm", p.k_bx),
            ("k_by_nspm", p.k_by),
            ("k_bz_nspm", p.k_bz),
            ("k_bgamma_nmsprad", p.k_bgamma),
            ("k_btheta_nmsprad", p.k_btheta),
            ("k_bpsi_nmsprad", p.k_bpsi),
        ] {
            non_negative(name, v)?;
        }
        // The massless contact body needs a positive residual damper (its deflection
        // rate is (F_slip − c·u)/k).
        positive("k_rx_nspm", p.k_rx)?;
        positive("k_ry_nspm", p.k_ry)?;
        positive("k_rpsi_nmsprad", p.k_rpsi)?;
        if let Some(s) = p.trail_relaxation_length {
            positive("trail_relaxation_length_m", s)?;
        }
        if let Some(s) = p.camber_relaxation_length {
            positive("camber_relaxation_length_m", s)?;
        }
        Ok(p)
    }
}

impl RingOverrides {
    /// The overall static stiffnesses (Cx [N/m], Cy [N/m], Cψ [N m/rad]) the residual
    /// springs are split for: the overrides where given, else the MF's at `split`.
    pub fn overall_stiffness(&self, split: &SplitPoint) -> [f64; 3] {
        [
            self.longitudinal_stiffness_npm.unwrap_or(split.cx),
            self.lateral_stiffness_npm.unwrap_or(split.cy),
            self.yaw_stiffness_nmprad.unwrap_or(split.cpsi),
        ]
    }
}

impl RingParams {
    /// The overall static stiffnesses (Cx [N/m], Cy [N/m], Cψ [N m/rad]) of the ring
    /// standing at `split`: for x the sidewall, the belt's wind-up (lever Re), the
    /// residual spring and the tread's brush term σc/Kxκ in series; for y likewise with
    /// the belt's camber (lever r_b) and σc/Kyα; for ψ the sidewall and the residual. The
    /// forward model of the consistent split in [`RingParams::derive`].
    pub fn overall_stiffness(&self, split: &SplitPoint) -> [f64; 3] {
        let sigma_c = self.contact_relaxation_length.unwrap_or(split.a);
        let rl_b = split.rl + split.fz / self.c_bz;
        [
            1.0 / (1.0 / self.c_bx
                + split.re * split.re / self.c_btheta
                + 1.0 / self.c_rx
                + sigma_c / split.kxk),
            1.0 / (1.0 / self.c_by
                + rl_b * rl_b / self.c_bgamma
                + 1.0 / self.c_ry
                + sigma_c / split.kya),
            1.0 / (1.0 / self.c_bpsi + 1.0 / self.c_rpsi),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The TNO 205/60R15 .tir values (data/tir/TNO_car205_60R15.tir, [STRUCTURAL], [INERTIA]).
    fn tno_inputs() -> RingInputs {
        RingInputs {
            belt_mass: 7.698,
            belt_ixx: 0.3519,
            belt_iyy: 0.4889,
            gravity: -9.81,
            freq_long: 76.63,
            freq_lat: 41.47,
            freq_yaw: 53.46,
            freq_windup: 67.73,
            damp_long: 0.04881,
            damp_lat: 0.005,
            damp_yaw: 0.1,
            damp_windup: 0.05157,
            damp_residual: 0.002,
            damp_vlow: 0.001,
            vertical_damping: 50.0,
        }
    }

    /// literature.md §2.3–2.4 values at 4000 N.
    fn tno_split() -> SplitPoint {
        SplitPoint {
            fz: 4000.0,
            cx: 381_913.4,
            cy: 157_632.5,
            cpsi: 5000.0,
            a: 0.0659,
            kxk: 86_800.0,
            kya: 53_300.0,
            re: 0.3041,
            rl: 0.2924,
        }
    }

    #[test]
    fn sidewall_springs_reproduce_the_held_rim_frequencies() {
        let p = RingParams::derive(&tno_inputs(), &tno_split(), &RingOverrides::default()).unwrap();
        // literature.md §3.3 (independent hand computation): 1.785e6, 5.226e5, 3.970e4, 8.854e4.
        assert!((p.c_bx / 1.785e6 - 1.0).abs() < 1e-3, "{}", p.c_bx);
        assert!((p.c_by / 5.226e5 - 1.0).abs() < 1e-3, "{}", p.c_by);
        assert!((p.c_bgamma / 3.970e4 - 1.0).abs() < 1e-3, "{}", p.c_bgamma);
        assert!((p.c_btheta / 8.854e4 - 1.0).abs() < 1e-3, "{}", p.c_btheta);
        assert!((p.k_bx / 361.8 - 1.0).abs() < 2e-3, "{}", p.k_bx);
        // 1/c_rψ = 1/Cψ − 1/c_bψ: 5.72e3 N m/rad (literature.md §3.6.4).
        assert!((p.c_rpsi / 5.72e3 - 1.0).abs() < 2e-3, "{}", p.c_rpsi);
    }

    #[test]
    fn series_of_all_compliances_returns_the_overall_stiffness() {
        let s = tno_split();
        let p = RingParams::derive(&tno_inputs(), &s, &RingOverrides::default()).unwrap();
        let [cx, cy, cpsi] = p.overall_stiffness(&s);
        assert!((cx / s.cx - 1.0).abs() < 1e-9);
        assert!((cy / s.cy - 1.0).abs() < 1e-9);
        assert!((cpsi / s.cpsi - 1.0).abs() < 1e-9);
    }

    #[test]
    fn overrides_replace_inputs_and_derived_values() {
        let ov: RingOverrides = toml::from_str("freq_lat_hz = 50.0\nc_rx_npm = 2.0e6\n").unwrap();
        let p = RingParams::derive(&tno_inputs(), &tno_split(), &ov).unwrap();
        assert!((p.c_by - modal_stiffness(7.698, 50.0)).abs() < 1e-6);
        assert_eq!(p.c_rx, 2.0e6);
        assert!(toml::from_str::<RingOverrides>("freq_lat = 50.0").is_err());
        let bad: RingOverrides = toml::from_str("belt_mass_kg = -1.0").unwrap();
        assert!(matches!(
            RingParams::derive(&tno_inputs(), &tno_split(), &bad),
            Err(RingParamError::NotPositive {
                name: "belt_mass_kg",
                ..
            })
        ));
    }
}
