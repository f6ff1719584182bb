//! The rigid-ring tyre of the seed paper (sections "Rigid Ring Model", "Contact Model",
//! "Slip Model"): a belt with six degrees of freedom relative to the rim on sidewall
//! springs and dampers, a massless three-degree-of-freedom contact body on residual
//! springs, first-order relaxation of κ', α', α_t', γ' feeding the steady-state Magic
//! Formula. Equations and every departure are in `docs/rigid-ring.md`.
#![allow(non_snake_case)]

mod params;
mod state;
mod vertical;

use std::path::Path;

use ringtire_core::Vec3;
use ringtire_mf::{MagicFormula, MfInput, MfOptions, Trail, VerticalState};

pub use params::{RingInputs, RingOverrides, RingParamError, RingParams, SplitPoint};
pub use state::RingState;
pub use vertical::VerticalCharacteristic;

use crate::TireError;
use crate::geometry::ContactGeometry;
use crate::tire::{ContactOutput, MassProperties, Tire, TireInput, TireOutput};

/// Smallest contact relaxation length [m]: σc = max(a, 0.02 m) as in the public MF 6.x
/// port noted in `literature.md` §3.6.9; a vanishing patch near lift-off would make the
/// slip equations singular (and stiff: rate |Vx|/σc).
const MIN_RELAXATION_LENGTH: f64 = 0.02;

/// Cosine of the largest inclination to the road for which the wheel can touch it.
const MIN_COS_INCLINATION: f64 = 0.2;

/// The rigid-ring tyre: parameters derived from a .tir file (and optional overrides).
#[derive(Debug, Clone)]
pub struct RigidRing {
    mf: MagicFormula,
    params: RingParams,
    vertical: VerticalCharacteristic,
    split: SplitPoint,
    rim_share: MassProperties,
    vxlow: f64,
    inflation: f64,
    limits: SlipLimits,
    /// What the derivation could not honour, one line each.
    warnings: Vec<String>,
}

/// The file's validity ranges, applied to the lagged slips before the MF.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SlipLimits {
    pub kappa: (f64, f64),
    pub alpha: (f64, f64),
    pub gamma: (f64, f64),
    pub fz_max: f64,
}

impl SlipLimits {
    pub(crate) fn of(mf: &MagicFormula) -> Self {
        let c = &mf.params().c;
        Self {
            kappa: (c.long_slip_range.kpumin, c.long_slip_range.kpumax),
            alpha: (c.slip_angle_range.alpmin, c.slip_angle_range.alpmax),
            gamma: (c.inclination_range.cammin, c.inclination_range.cammax),
            fz_max: c.load_range.fzmax,
        }
    }
}

/// The MF evaluated at lagged slips: forces at (κ', α', γ'), aligning moment with the
/// trail and residual moment at α_t' (seed Eq. 10), rolling resistance faded to zero at
/// standstill. Used by the rigid ring and the relaxed single-point model.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct LaggedForces {
    pub fx: f64,
    pub fy: f64,
    pub mx: f64,
    pub my: f64,
    pub mz: f64,
    pub kxk: f64,
    pub kya: f64,
}

/// Evaluate the MF (built with limits off) at lagged slips. `vx` is the contact
/// point's forward speed. The MF always sees a forward speed of at least VXLOW: its
/// low-speed reductions are meant for steady-state slip (undefined at rest; here the
/// relaxation equations keep the slips finite), and its backward-speed sign flips
/// (MFeval) would switch the forces discontinuously at Vx = 0. The lagged slips are
/// defined with |Vx| (κ' → −Vsx/|Vx|, α' → Vsy/|Vx|), so Fx and Fy oppose the slip in
/// either direction as they are; what does depend on the direction of travel, the
/// pneumatic trail and the rolling resistance, is scaled by s = clamp(Vx/VXLOW, −1, 1):
/// the trail moment −t·Fy and My reverse with the travel and vanish at rest.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn lagged_forces(
    mf: &MagicFormula,
    lim: &SlipLimits,
    vxlow: f64,
    fz: f64,
    kappa: f64,
    alpha: f64,
    alpha_trail: f64,
    gamma: f64,
    vx: f64,
    omega: f64,
    pressure: f64,
) -> LaggedForces {
    if fz <= 0.0 {
        return LaggedForces::default();
    }
    let input = MfInput {
        fz: fz.min(lim.fz_max),
        kappa: kappa.clamp(lim.kappa.0, lim.kappa.1),
        alpha: alpha.clamp(lim.alpha.0, lim.alpha.1),
        gamma: gamma.clamp(lim.gamma.0, lim.gamma.1),
        phit: 0.0,
        vx: vx.abs().max(vxlow),
        p: Some(pressure),
        omega: Some(omega.abs()),
    };
    // seed Eq. (10): the trail and residual moment use the trail slip α_t'.
    let trail_alpha = alpha_trail.clamp(lim.alpha.0, lim.alpha.1);
    // Within 1e-9 rad of α' (steady rolling) the trail is taken at α' itself, which the MF
    // answers without a second trail.
    let trail_alpha = if (trail_alpha - input.alpha).abs() > 1e-9 {
        trail_alpha
    } else {
        input.alpha
    };
    let (f, Trail { t, mzr }) = mf.forces_with_trail(&input, trail_alpha);
    // Mz = −t·Fy + Mzr + s·Fx [P2012 (4.E71)]: the MF's value with t and Mzr swapped for
    // their trail-slip values and the trail term scaled by the direction of travel.
    // DEVIATION: direction scaling and rolling-resistance fade (see above).
    let direction = (vx / vxlow).clamp(-1.0, 1.0);
    let mz = f.mz + f.t * f.fy - direction * t * f.fy + (mzr - f.mzr);
    LaggedForces {
        fx: f.fx,
        fy: f.fy,
        mx: f.mx,
        my: f.my * direction,
        mz,
        kxk: f.kxk,
        kya: f.kya,
    }
}

/// The pressure of an input, or the file's inflation pressure when not given.
pub(crate) fn pressure_or(p: f64, inflation: f64) -> f64 {
    if p.is_finite() && p > 0.0 {
        p
    } else {
        inflation
    }
}

/// Low-speed blending factor of DAMP_VLOW: 1 at rest, 0 from VXLOW on (half cosine).
pub(crate) fn low_speed_blend(vx: f64, vxlow: f64) -> f64 {
    let r = vx.abs() / vxlow;
    if r >= 1.0 {
        0.0
    } else {
        0.5 * (1.0 + (std::f64::consts::PI * r).cos())
    }
}

/// A line for each overall static stiffness of the .tir (or its override) that the ring
/// does not reach: where the sidewall, belt and tread in series are already softer than
/// it, the split leaves no compliance for the residual spring, which is then capped
/// (`RingParams::derive`), and the ring is softer than the file says.
fn unreached_stiffnesses(
    params: &RingParams,
    split: &SplitPoint,
    overrides: &RingOverrides,
) -> Vec<String> {
    let names = [
        (
            "longitudinal",
            "LONGITUDINAL_STIFFNESS",
            "N/m",
            "FREQ_LONG, FREQ_WINDUP",
        ),
        ("lateral", "LATERAL_STIFFNESS", "N/m", "FREQ_LAT, FREQ_YAW"),
        ("yaw", "YAW_STIFFNESS", "N m/rad", "FREQ_YAW"),
    ];
    names
        .iter()
        .zip(overrides.overall_stiffness(split))
        .zip(params.overall_stiffness(split))
        .filter(|((_, target), got)| (got / target - 1.0).abs() > 1e-6)
        .map(|((&(what, key, unit, freqs), target), got)| {
            format!(
                "the rigid ring's static {what} stiffness is about {got:.0} {unit}, {:+.1} % \
                 from the {target:.0} {unit} of {key} at {:.0} N: the sidewall ({freqs} with \
                 the belt's mass and inertias) and the tread in series are already softer, \
                 so the residual spring is capped at max_residual_ratio times the sidewall's",
                100.0 * (got / target - 1.0),
                split.fz
            )
        })
        .collect()
}

impl RigidRing {
    /// The rigid ring of `mf`'s property file, with `overrides` applied.
    pub fn new(mf: MagicFormula, overrides: &RingOverrides) -> Result<Self, TireError> {
        let options = MfOptions {
            limits: false,
            ..mf.options()
        };
        let mf = mf.with_options(options);
        let c = &mf.params().c;
        let inflation = c.operating_conditions.inflpres;
        let split_fz = overrides.split_load_n.unwrap_or(c.vertical.fnomin);
        if !(split_fz.is_finite() && split_fz > 0.0) {
            return Err(RingParamError::NotPositive {
                name: "split_load_n",
                value: split_fz,
            }
            .into());
        }
        let stiff = mf.carcass_stiffness(split_fz, inflation);
        let (kxk, kya) = mf.slip_stiffness(split_fz, 0.0, inflation);
        let (a, _) = mf.contact_patch(split_fz, inflation);
        let split = SplitPoint {
            fz: split_fz,
            cx: stiff.cx,
            cy: stiff.cy,
            cpsi: stiff.cpsi,
            a,
            kxk: kxk.abs(),
            kya: kya.abs(),
            re: mf.effective_rolling_radius(split_fz, 0.0, inflation),
            rl: mf.loaded_radius(split_fz, &VerticalState::at_rest(inflation)),
        };
        let inputs = RingInputs {
            belt_mass: c.inertia.belt_mass,
            belt_ixx: c.inertia.belt_ixx,
            belt_iyy: c.inertia.belt_iyy,
            gravity: c.inertia.gravity,
            freq_long: c.structural.freq_long,
            freq_lat: c.structural.freq_lat,
            freq_yaw: c.structural.freq_yaw,
            freq_windup: c.structural.freq_windup,
            damp_long: c.structural.damp_long,
            damp_lat: c.structural.damp_lat,
            damp_yaw: c.structural.damp_yaw,
            damp_windup: c.structural.damp_windup,
            damp_residual: c.structural.damp_residual,
            damp_vlow: c.structural.damp_vlow,
            vertical_damping: c.vertical.vertical_damping,
        };
        let params = RingParams::derive(&inputs, &split, overrides)?;
        let (r0, fz0) = (c.dimension.unloaded_radius, c.vertical.fnomin);
        let vertical = VerticalCharacteristic {
            r0,
            fz0,
            // [B2010 (4)]: derived from VERTICAL_STIFFNESS, as ringtire-mf and MFeval do.
            q_fz1: VerticalCharacteristic::q_fz1_from_stiffness(
                c.vertical.vertical_stiffness,
                r0,
                fz0,
                c.vertical.q_fz2,
            ),
            q_fz2: c.vertical.q_fz2,
            q_v2: c.vertical.q_v2,
            q_v1: c.vertical.q_v1,
            q_re0: c.vertical.q_re0,
            v0: c.model.longvl,
            pfz1: c.vertical.pfz1,
            nompres: c.operating_conditions.nompres,
            c_bz: params.c_bz,
            bottom_radius: c.bottom_radius(),
            bottom_stiff: c.vertical.bottom_stiff,
        };
        let tangent = fz0 * vertical.q_fz1 / r0;
        if tangent >= params.c_bz {
            return Err(RingParamError::NotPositive {
                name: "vertical residual compliance (c_bz must exceed Q_FZ1·Fz0/R0)",
                value: params.c_bz - tangent,
            }
            .into());
        }
        let rim_share = MassProperties {
            mass: (c.inertia.mass - params.belt_mass).max(0.0),
            i_diametral: (c.inertia.ixx - params.belt_ixx).max(0.0),
            i_polar: (c.inertia.iyy - params.belt_iyy).max(0.0),
        };
        let vxlow = c.model.vxlow.max(1e-3);
        let limits = SlipLimits::of(&mf);
        let warnings = unreached_stiffnesses(&params, &split, overrides);
        Ok(Self {
            mf,
            params,
            vertical,
            split,
            rim_share,
            vxlow,
            inflation,
            limits,
            warnings,
        })
    }

    /// What the derivation could not honour (recorded with a run's results).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// Read the .tir at `tir` and the optional override TOML at `ring`.
    pub fn from_files(tir: &Path, ring: Option<&Path>) -> Result<Self, TireError> {
        let mf = MagicFormula::from_file(tir)?;
        let overrides = match ring {
            Some(path) => RingOverrides::from_file(path)?,
            None => RingOverrides::default(),
        };
        Self::new(mf, &overrides)
    }

    /// The derived parameters.
    pub fn params(&self) -> &RingParams {
        &self.params
    }

    /// The MF quantities the residual springs were split at.
    pub fn split_point(&self) -> &SplitPoint {
        &self.split
    }

    /// The vertical characteristic of the ring.
    pub fn vertical(&self) -> &VerticalCharacteristic {
        &self.vertical
    }

    /// The Magic Formula underneath (limits off; see [`lagged_forces`]).
    pub fn magic_formula(&self) -> &MagicFormula {
        &self.mf
    }
}

impl RingOverrides {
    /// Read overrides from a TOML file; unknown keys are errors.
    pub fn from_file(path: &Path) -> Result<Self, TireError> {
        let text = std::fs::read_to_string(path).map_err(|e| TireError::Io {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        toml::from_str(&text).map_err(|e| {
            let line = e
                .span()
                .map_or(1, |s| text[..s.start].matches('\n').count() + 1);
            TireError::Toml {
                path: path.to_path_buf(),
                message: format!("line {line}: {}", e.message()),
            }
        })
    }
}

impl Tire for RigidRing {
    type State = RingState;

    fn initial_state(&self, input: &TireInput) -> RingState {
        let p = &self.params;
        let r = input.r_EC;
        let pressure = pressure_or(input.pressure, self.inflation);
        let geo = ContactGeometry::new(&(r * Vec3::y()), input.plane.n_R_E.as_ref());
        let gravity = Vec3::new(0.0, 0.0, p.gravity * p.belt_mass);
        let stiff = Vec3::new(p.c_bx, p.c_by, p.c_bz);
        // Static belt offset: sidewall force balances the residual normal force and the
        // belt's weight (fixed point, contraction ≈ c_r/c_bz).
        let mut d = Vec3::zeros();
        for _ in 0..60 {
            let p_b = input.p_EC_E + r * d;
            let h_b = (p_b - input.plane.p_ER_E).dot(&geo.n);
            let rl = h_b / geo.cos_gamma.max(MIN_COS_INCLINATION);
            let rho = self.vertical.free_radius(input.omega_rim) - rl;
            let (fz, _) = self.vertical.residual_force(rho, input.omega_rim, pressure);
            let f_c = r.inverse() * (geo.n * fz + gravity);
            let next = f_c.component_div(&stiff);
            if (next - d).norm() < 1e-13 {
                d = next;
                break;
            }
            d = next;
        }
        let d_E = r * d;
        let e_yc = r * Vec3::y();
        RingState {
            belt_offset: d,
            belt_velocity: input.v_EC_E + input.w_EC_E.cross(&d_E),
            belt_rotation: Vec3::zeros(),
            belt_rate: input.w_EC_E + e_yc * input.omega_rim,
            contact: Vec3::zeros(),
            kappa: 0.0,
            alpha: 0.0,
            alpha_trail: 0.0,
            gamma: geo.gamma,
        }
    }

    #[inline(always)]
    fn evaluate(&self, s: &RingState, input: &TireInput) -> (RingState, TireOutput) {
        let p = &self.params;
        let r = input.r_EC;
        let rt = r.inverse();
        let pressure = pressure_or(input.pressure, self.inflation);
        let e_yc = r * Vec3::y();
        let plane = &input.plane;

        // Belt pose and its motion relative to the rim (seed Eq. 3 in vector form).
        let d_E = r * s.belt_offset;
        let p_b = input.p_EC_E + d_E;
        let phi = s.belt_rotation;
        let e_yb_c = Vec3::new(-phi.z, 1.0, phi.x).normalize();
        let e_yb = r * e_yb_c;
        let d_rate = rt * (s.belt_velocity - input.v_EC_E - input.w_EC_E.cross(&d_E));
        // The rim spins about C y, the belt about its own (tilted) axis: the relative
        // small-angle rates take the rim's spin off along the belt's unit axis ∝ (−ψ, 1, γ).
        let phi_rate = rt * (s.belt_rate - input.w_EC_E) - e_yb_c * input.omega_rim;
        // Sidewall springs and dampers, force and moment on the belt, frame C.
        let f_sw = -(Vec3::new(p.c_bx, p.c_by, p.c_bz).component_mul(&s.belt_offset)
            + Vec3::new(p.k_bx, p.k_by, p.k_bz).component_mul(&d_rate));
        let m_sw = -(Vec3::new(p.c_bgamma, p.c_btheta, p.c_bpsi).component_mul(&phi)
            + Vec3::new(p.k_bgamma, p.k_btheta, p.k_bpsi).component_mul(&phi_rate));
        let f_sw_E = r * f_sw;
        let m_sw_E = r * m_sw;

        // Contact geometry on the effective plane (frame W of the carrier).
        let geo = ContactGeometry::new(&e_yc, plane.n_R_E.as_ref());
        let n = geo.n;
        let h_b = (p_b - plane.p_ER_E).dot(&n);
        let h_c = (input.p_EC_E - plane.p_ER_E).dot(&n);
        let cos_g = geo.cos_gamma.max(MIN_COS_INCLINATION);
        let inv_cos = 1.0 / cos_g;
        let rl_b = h_b * inv_cos;
        let omega_b = s.belt_rate.dot(&e_yb);
        let r_free = self.vertical.free_radius(omega_b);
        let rho = r_free - rl_b;
        let touching = geo.cos_gamma >= MIN_COS_INCLINATION;
        let (fz_el, _) = if touching {
            self.vertical.residual_force(rho, omega_b, pressure)
        } else {
            (0.0, 0.0)
        };
        let fz = if fz_el > 0.0 {
            (fz_el - p.vertical_damping * s.belt_velocity.dot(&n)).max(0.0)
        } else {
            0.0
        };
        let in_contact = fz > 0.0;
        let lever = geo.r_dir * rl_b.max(0.0);

        // Belt contact-point velocities (seed Eq. 8) and slip of the belt (seed Eq. 7).
        let w_tilt = s.belt_rate - e_yb * omega_b;
        let v_p = s.belt_velocity + w_tilt.cross(&lever);
        let vcx = v_p.dot(&geo.x_w);
        let vcy = v_p.dot(&geo.y_w);
        let (a, b) = if in_contact {
            self.mf.contact_patch(fz, pressure)
        } else {
            (0.0, 0.0)
        };
        // R_Ω of the ring's characteristic is the MF's [B2010 (1)].
        let re = self.mf.effective_rolling_radius_from(fz, r_free, pressure);
        let sigma_c = p
            .contact_relaxation_length
            .unwrap_or(a)
            .max(MIN_RELAXATION_LENGTH);
        let sigma_t = p
            .trail_relaxation_length
            .unwrap_or(sigma_c)
            .max(MIN_RELAXATION_LENGTH);
        let sigma_g = p
            .camber_relaxation_length
            .unwrap_or(sigma_c)
            .max(MIN_RELAXATION_LENGTH);
        let q_z = rho.max(0.0);
        let v_bsx = vcx - re * omega_b + q_z * plane.d_beta_y_dt; // seed Eq. (7)
        let psi_patch = phi.z + s.contact.z; // ψ_rb + ψ_rc

        // Steady-state MF on the lagged slips (seed Eq. 10), friction-scaled.
        let mu = plane.friction.max(0.0);
        let mfo = lagged_forces(
            &self.mf,
            &self.limits,
            self.vxlow,
            fz,
            s.kappa,
            s.alpha,
            s.alpha_trail,
            s.gamma,
            vcx,
            omega_b,
            pressure,
        );
        let (fx_mf, fy_mf) = (mfo.fx * mu, mfo.fy * mu);

        // Massless contact body: residual spring and damper carry the slip force
        // (seed Eq. 5–6 with m_c → 0), with the DAMP_VLOW damping on the patch slip.
        let blend = low_speed_blend(vcx, self.vxlow);
        let inv_sigma_c = 1.0 / sigma_c;
        let cv_x = p.damp_vlow * blend * mfo.kxk.abs() * inv_sigma_c;
        let cv_y = p.damp_vlow * blend * mfo.kya.abs() * inv_sigma_c;
        let u = s.contact;
        let slip_x0 = v_bsx + psi_patch * vcy; // patch slip without the deflection rate
        let slip_y0 = vcy - psi_patch * vcx;
        let fsx = (fx_mf - cv_x * (slip_x0 - p.c_rx * u.x / p.k_rx)) / (1.0 + cv_x / p.k_rx);
        let fsy = (fy_mf - cv_y * (slip_y0 - p.c_ry * u.y / p.k_ry)) / (1.0 + cv_y / p.k_ry);
        let du_x = (fsx - p.c_rx * u.x) / p.k_rx;
        let du_y = (fsy - p.c_ry * u.y) / p.k_ry;
        let v_csx = slip_x0 + du_x; // seed Eq. (7)
        let v_csy = slip_y0 + du_y;

        // Moments at the patch (seed Eq. 10–11): the MF moments refer to the wheel-centre
        // projection; the force point here is shifted by the sidewall's lateral
        // deflection y_rst = Fy/c_by (the residual and camber compliances do not move it).
        let y_rst = fsy / p.c_by;
        // DEVIATION: likewise the longitudinal sidewall deflection x_rst = Fx/c_bx moves
        // it forward, so Fy's moment about that point is taken off Mz.
        let x_rst = fsx / p.c_bx;
        let msz = mfo.mz * mu + y_rst * fsx - x_rst * fsy;
        let msx = mfo.mx * mu - y_rst * fz;
        let msy = mfo.my * mu;

        // Patch yaw: adheres to the road at rest, relaxes to the static yaw deflection
        // Msz/c_rψ over σc when rolling. DEVIATION (seed: yaw inertia I_c).
        let heading_rate = w_tilt.dot(&n);
        let dpsi_rc = if in_contact {
            -heading_rate + vcx.abs() * inv_sigma_c * (msz / p.c_rpsi - u.z)
        } else {
            -p.c_rpsi / p.k_rpsi * u.z
        };
        let m_cz = p.c_rpsi * u.z + p.k_rpsi * dpsi_rc;

        // Relaxation of the slips (seed Eq. 9), static yaw deflection ψ_st (seed Eq. 9).
        let speed = vcx.abs();
        let (dkappa, dalpha, dalpha_t, dgamma) = if in_contact {
            let psi_st = msz * (1.0 / p.c_bpsi + 1.0 / p.c_rpsi);
            // DEVIATION: the static yaw deflection also turns the patch's x axis, which
            // adds ψ_st·Vcy to its longitudinal slip; it is inside the measured MF as
            // well, so it is taken off here as seed Eq. (9) does for α'.
            (
                (-(v_csx - psi_st * vcy) - speed * s.kappa) * inv_sigma_c,
                (v_csy + vcx * psi_st - speed * s.alpha) * inv_sigma_c,
                speed * (s.alpha - s.alpha_trail) / sigma_t,
                speed * (geo.gamma - s.gamma) / sigma_g,
            )
        } else {
            // Off the ground the lags decay as if rolling at VXLOW at least.
            let rate = speed.max(self.vxlow) * inv_sigma_c;
            (
                -rate * s.kappa,
                -rate * s.alpha,
                -rate * s.alpha_trail,
                rate * (geo.gamma - s.gamma),
            )
        };

        // Contact wrench on the belt (seed Eq. 12 in vector form). The longitudinal
        // force acts on the belt's spin with the effective rolling radius, the lever
        // that is work-conjugate to the slip velocity of seed Eq. (7).
        let f_c = geo.x_w * fsx + geo.y_w * fsy + n * fz;
        let m_c = geo.x_w * msx
            + geo.y_w * msy
            + n * m_cz
            + lever.cross(&(geo.y_w * fsy + n * fz))
            + (geo.r_dir * re).cross(&(geo.x_w * fsx));

        // Belt translation and Euler equations of the axisymmetric belt (seed Eq. 3):
        // I_x ω̇⊥ = M⊥ − (I_y − I_x)(ω·e)(ω × e), I_y ω̇∥ = M·e.
        let gravity = Vec3::new(0.0, 0.0, p.gravity * p.belt_mass);
        let dv_b = (f_sw_E + f_c + gravity) / p.belt_mass;
        let m_b = m_sw_E + m_c;
        let gyro = (p.belt_iyy - p.belt_ixx) * omega_b * s.belt_rate.cross(&e_yb);
        let m_par = m_b.dot(&e_yb);
        let m_perp = m_b - gyro - e_yb * (m_b - gyro).dot(&e_yb);
        let dw_b = m_perp / p.belt_ixx + e_yb * (m_par / p.belt_iyy);

        // Hub wrench: the sidewall reaction (acting at the belt centre) and bottoming.
        let f_bottom = if touching {
            self.vertical.bottoming_force(h_c * inv_cos)
        } else {
            0.0
        };
        let f_hub = -f_sw_E + n * f_bottom;
        let m_hub =
            -m_sw_E + d_E.cross(&(-f_sw_E)) + (geo.r_dir * (h_c * inv_cos)).cross(&(n * f_bottom));

        let rate = RingState {
            belt_offset: d_rate,
            belt_velocity: dv_b,
            belt_rotation: phi_rate,
            belt_rate: dw_b,
            contact: Vec3::new(du_x, du_y, dpsi_rc),
            kappa: dkappa,
            alpha: dalpha,
            alpha_trail: dalpha_t,
            gamma: dgamma,
        };
        let out = TireOutput {
            f_hub_E: f_hub,
            m_hub_E: m_hub,
            contact: ContactOutput {
                fx: fsx,
                fy: fsy,
                fz: fz + f_bottom,
                mx: mfo.mx * mu,
                my: msy,
                mz: mfo.mz * mu,
                kappa: s.kappa,
                alpha: s.alpha,
                gamma: geo.gamma,
                vx: vcx,
                a,
                b,
                re,
                rl: h_c * inv_cos,
                bottomed: f_bottom > 0.0,
            },
            belt_deflection: [
                s.belt_offset.x,
                s.belt_offset.y,
                s.belt_offset.z,
                phi.x,
                phi.y,
                phi.z,
            ],
            contact_deflection: [u.x, u.y, u.z],
        };
        (rate, out)
    }

    fn rim_share(&self) -> MassProperties {
        self.rim_share
    }
}
