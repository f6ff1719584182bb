//! [`MagicFormula`]: a property file ready to evaluate, and the evaluation pipeline in
//! MFeval's order (`Solver.fullSteadyState`).

use std::path::Path;

use crate::aligning::{self, Aligning, MzInputs};
use crate::carcass::{self, CarcassStiffness};
use crate::common::{Common, Zeta, curve_values};
use crate::conditions::{Conditions, LimitFlags, MfInput, limited_alpha};
use crate::error::{TirError, TirWarning};
use crate::overturning::Overturning;
use crate::params::{MfParams, MfVersion};
use crate::scaled::Scaled;
use crate::vertical::{self, VerticalState};
use crate::{lanes, lateral, longitudinal, patch, radii, rolling, tir, turn_slip};

/// Evaluation switches, the digits of MFeval's `useMode`. The default is MFeval 111:
/// combined slip, no α* = tan α, limits on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MfOptions {
    /// Evaluate turn slip φt (useMode units digit 2).
    pub turn_slip: bool,
    /// Use α* = tan α·sgn Vx and γ* = sin γ as the book does (tens digit 2); TNO does not.
    pub alpha_star: bool,
    /// Apply the file's validity limits and the low-speed model (hundreds digit 1).
    pub limits: bool,
}

impl Default for MfOptions {
    fn default() -> Self {
        Self {
            turn_slip: false,
            alpha_star: false,
            limits: true,
        }
    }
}

impl MfOptions {
    /// From an MFeval `useMode` such as 111, 121, 212.
    pub fn from_use_mode(use_mode: u32) -> Option<Self> {
        let (h, t, u) = (use_mode / 100, (use_mode / 10) % 10, use_mode % 10);
        if !(1..=2).contains(&h) || !(1..=2).contains(&t) || !(1..=2).contains(&u) || use_mode > 999
        {
            return None;
        }
        Some(Self {
            turn_slip: u == 2,
            alpha_star: t == 2,
            limits: h == 1,
        })
    }
}

/// Forces and moments at the contact point (ISO-W, MF-Tyre sign conventions) with the
/// intermediate quantities the dynamics need. This is the hot path: no iteration.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MfForces {
    /// Longitudinal force Fx [N].
    pub fx: f64,
    /// Lateral force Fy [N].
    pub fy: f64,
    /// Vertical load used (after limits) [N].
    pub fz: f64,
    /// Overturning moment Mx [N m].
    pub mx: f64,
    /// Rolling-resistance moment My [N m].
    pub my: f64,
    /// Self-aligning moment Mz [N m].
    pub mz: f64,
    /// Pneumatic trail t [m].
    pub t: f64,
    /// Residual aligning moment Mzr [N m].
    pub mzr: f64,
    /// Longitudinal slip stiffness Kxκ = ∂Fx0/∂κ at κx = 0 [N].
    pub kxk: f64,
    /// Cornering stiffness Kyα = ∂Fy0/∂α at αy = 0 [N/rad] (negative in ISO-W for the usual files).
    pub kya: f64,
    /// Longitudinal friction coefficient μx [-].
    pub mux: f64,
    /// Lateral friction coefficient μy [-] (made positive when limits are on, as MFeval).
    pub muy: f64,
    /// κ used by the equations (after low-speed reduction and limits) [-].
    pub kappa: f64,
    /// α used by the equations [rad].
    pub alpha: f64,
    /// γ used by the equations [rad].
    pub gamma: f64,
    /// Pressure used [Pa].
    pub p: f64,
    /// Limits hit.
    pub limits: LimitFlags,
}

/// Pneumatic trail and residual moment at a second slip angle ([`MagicFormula::forces_with_trail`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Trail {
    /// Pneumatic trail t [m].
    pub t: f64,
    /// Residual aligning moment Mzr [N m].
    pub mzr: f64,
}

/// [`MfForces`] plus the geometry and stiffness diagnostics of MFeval's output.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MfOutput {
    /// Forces, moments and slip quantities.
    pub forces: MfForces,
    /// Wheel spin Ω, given or estimated [rad/s].
    pub omega: f64,
    /// Effective rolling radius Re [m].
    pub re: f64,
    /// Free radius at this spin R_Ω [m].
    pub r_omega: f64,
    /// Loaded radius Rl [m].
    pub rl: f64,
    /// Vertical deflection ρ [m].
    pub rho: f64,
    /// Contact half-length a [m].
    pub a: f64,
    /// Contact half-width b [m].
    pub b: f64,
    /// Carcass stiffnesses (Cz here is the tangent Cz of the file at this pressure).
    pub stiffness: CarcassStiffness,
    /// Secant vertical stiffness Fz/ρ [N/m] (MFeval's Cz output).
    pub cz_secant: f64,
    /// Longitudinal relaxation length σx [m].
    pub sigma_x: f64,
    /// Lateral relaxation length σy [m].
    pub sigma_y: f64,
}

/// A Magic Formula tyre: the property file in SI plus evaluation options.
#[derive(Debug, Clone)]
pub struct MagicFormula {
    params: MfParams,
    scaled: Scaled,
    warnings: Vec<TirWarning>,
    options: MfOptions,
    origin: String,
}

impl MagicFormula {
    /// Reads a .tir property file.
    pub fn from_file(path: &Path) -> Result<Self, TirError> {
        let bytes = std::fs::read(path).map_err(|source| TirError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let text = String::from_utf8_lossy(&bytes);
        Self::from_tir_str(&text, &path.display().to_string())
    }

    /// Reads property-file text; `origin` names it in errors.
    pub fn from_tir_str(text: &str, origin: &str) -> Result<Self, TirError> {
        let doc = tir::parse(text, origin)?;
        let (params, warnings) = MfParams::from_document(&doc, origin)?;
        Ok(Self::from_params(params, warnings, origin))
    }

    /// A model from parameters built or edited in code.
    pub fn from_params(params: MfParams, warnings: Vec<TirWarning>, origin: &str) -> Self {
        Self {
            scaled: Scaled::new(&params.c),
            params,
            warnings,
            options: MfOptions::default(),
            origin: origin.to_string(),
        }
    }

    /// The same tyre with other options.
    pub fn with_options(mut self, options: MfOptions) -> Self {
        self.options = options;
        self
    }

    /// The evaluation options.
    pub fn options(&self) -> MfOptions {
        self.options
    }

    /// Findings of the reader (unknown keys, inferred version, ...).
    pub fn warnings(&self) -> &[TirWarning] {
        &self.warnings
    }

    /// Every value of the file in SI, by section.
    pub fn params(&self) -> &MfParams {
        &self.params
    }

    /// Where the file came from.
    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// The formula generation.
    pub fn version(&self) -> MfVersion {
        self.params.version
    }

    /// Relative pressure change dpi [P2012 (4.E2b)] at `p` [Pa].
    #[inline]
    pub fn dpi(&self, p: f64) -> f64 {
        let p0 = self.params.c.operating_conditions.nompres;
        (p - p0) / p0
    }

    /// Relative load change dfz [P2012 (4.E2a)] at `fz` [N].
    #[inline]
    pub fn dfz(&self, fz: f64) -> f64 {
        let fz0p = self.params.c.scaling.lfzo * self.params.c.vertical.fnomin;
        (fz - fz0p) / fz0p
    }

    /// Steady-state forces and moments (the hot path: no allocation, no iteration unless
    /// turn slip needs the spin estimate).
    pub fn forces(&self, input: &MfInput) -> MfForces {
        let s = Conditions::new(&self.params, input, self.options.limits);
        let omega = if self.options.turn_slip {
            self.spin(input, &s).0
        } else {
            0.0
        };
        self.forces_at(&s, omega, None).0
    }

    /// [`Self::forces`] plus the pneumatic trail and residual moment at a second slip angle
    /// `alpha_trail` [rad] (limited as α is): the rigid ring's trail slip α_t' (seed Eq. 10),
    /// for a fraction of a second evaluation.
    pub fn forces_with_trail(&self, input: &MfInput, alpha_trail: f64) -> (MfForces, Trail) {
        if self.options.turn_slip {
            // The turn-slip factors ζ depend on α: a second evaluation, not a second trail.
            let g = self.forces(&MfInput {
                alpha: alpha_trail,
                ..*input
            });
            return (self.forces(input), Trail { t: g.t, mzr: g.mzr });
        }
        let s = Conditions::new(&self.params, input, self.options.limits);
        let alpha_t = if self.options.limits {
            limited_alpha(&self.params.c, alpha_trail, input.vx).0
        } else {
            alpha_trail
        };
        self.forces_at(&s, 0.0, Some(alpha_t))
    }

    /// Full evaluation: forces plus radii, contact patch, stiffnesses and relaxation lengths.
    pub fn evaluate(&self, input: &MfInput) -> MfOutput {
        let s = Conditions::new(&self.params, input, self.options.limits);
        let (omega, re) = self.spin(input, &s);
        let forces = self.forces_at(&s, omega, None).0;
        let c = &self.params.c;
        let version = self.params.version;
        let dpi = self.dpi(s.p);
        let r_omega = radii::free_radius(c, omega);
        let st = VerticalState {
            gamma: s.gamma,
            omega,
            p: s.p,
            fx: forces.fx,
            fy: forces.fy,
        };
        let fz_rl = if version == MfVersion::Mf62 {
            s.fz_u
        } else {
            s.fz_low
        };
        let (rl, mut rho) =
            vertical::loaded_radius(c, &self.scaled, version, &st, dpi, fz_rl, r_omega);
        // MFeval's vertical stiffness output is Fz/ρ with the load its radius used
        // (6.1/5.2: max(Fz, FZMIN) with limits on; 6.2: the limited Fz), ρ := 1e-6 at zero load.
        let fz_cz = if version == MfVersion::Mf62 {
            forces.fz
        } else {
            fz_rl
        };
        if fz_cz == 0.0 {
            rho = 1e-6;
        }
        let (a, b) = patch::half_length_width(c, version, s.fz_u, dpi);
        let stiffness = carcass::stiffness(c, self.dfz(s.fz), dpi);
        let (sigma_x, sigma_y) = carcass::relaxation(
            c, version, s.fz, s.gamma, &stiffness, forces.kxk, forces.kya,
        );
        MfOutput {
            forces,
            omega,
            re,
            r_omega,
            rl,
            rho,
            a,
            b,
            stiffness,
            cz_secant: fz_cz / rho,
            sigma_x,
            sigma_y,
        }
    }

    /// (Ω, Re): the given spin, or MFeval's estimate from Vx and κ.
    fn spin(&self, input: &MfInput, s: &Conditions) -> (f64, f64) {
        let c = &self.params.c;
        let dpi = self.dpi(s.p);
        match input.omega {
            Some(w) if w != 0.0 => (
                w,
                radii::effective_radius(c, s.fz_u, radii::free_radius(c, w), dpi),
            ),
            _ => radii::omega_estimate(c, s.fz_u, s.kappa_u, s.vx, dpi),
        }
    }

    /// The evaluation in stages: each stage gathers the elementary functions of every
    /// independent chain (Fx0, Fy0 at γ and at 0, the weights Gxα and Gyκ, the trail and
    /// residual moment at α and at the trail slip angle, Mx) and computes them together
    /// (`lanes`). `alpha_trail` is the (limited) slip angle of a second trail (the trail
    /// returned is at α without it).
    #[allow(non_snake_case)]
    #[inline(always)]
    fn forces_at(&self, s: &Conditions, omega: f64, alpha_trail: Option<f64>) -> (MfForces, Trail) {
        let c = &self.params.c;
        let version = self.params.version;
        let o = self.options;
        let k = Common::new(c, &self.scaled, s, o.alpha_star, o.limits);
        let kt = alpha_trail.map(|a| k.at_alpha(a));
        let z = if o.turn_slip {
            turn_slip::zeta(c, s, &k, omega)
        } else {
            Zeta::NONE
        };
        let fz_m = if o.limits {
            if s.fz <= 0.0 { 0.0 } else { s.fz_low }
        } else {
            s.fz
        };
        let ov = Overturning::new(c, &self.scaled, s.fz);
        let al = Aligning::new(c, &k, fz_m, &z);

        // Stage 1: the slopes Kyα (at γ* and 0), SVyκ's shape, Mx's load terms and Et's
        // arc tangent.
        let y = &c.lateral;
        let a1 = lanes::atan([
            lateral::kya_arg(c, &k, Some(k.gamma_s)),
            lateral::kya_arg(c, &k, None),
            lateral::sv_yk_arg(c, &k),
            ov.atan_args[0],
            ov.atan_args[1],
            al.et_arg(&k),
        ]);
        let h1 = lanes::harmonic(
            [
                y.pky4 * a1[0],
                y.pky4 * a1[1],
                y.rvy5 * a1[2],
                c.overturning.qsx5 * a1[3],
            ],
            [0, 0, 0, 1],
        );
        let Kya = lateral::kya_with(c, &k, z.z3, Some(k.gamma_s), h1[0]);
        let Kya0 = lateral::kya_with(c, &k, z.z3, None, h1[1]);
        let fx0 = longitudinal::pure(c, &k, &z);
        let base = lateral::PureBase::new(c, &k, &z);
        let fy0 = lateral::pure(c, version, &k, &z, &base, Some(k.gamma_s), Kya, Kya0);
        let fy0_g0 = lateral::pure(c, version, &k, &z, &base, None, Kya0, Kya0);

        // Stage 2: the equivalent slip angles of the trail and residual moment.
        let sl = al.slips(&k, &fy0, fx0.Kxk);
        let eq = lanes::atan_hypot_tan([sl.alpha_r, sl.alpha_t], [sl.rk, sl.rk]);
        let (alpha_r_eq, trail_curve) = al.equivalent(&k, &sl, eq, a1[5]);
        let second = kt.map(|kt| {
            let sl = al.slips(&kt, &fy0, fx0.Kxk);
            let eq = lanes::atan_hypot_tan([sl.alpha_r, sl.alpha_t], [sl.rk, sl.rk]);
            let atan_et = lanes::atan([al.et_arg(&kt)])[0];
            (kt, al.equivalent(&kt, &sl, eq, atan_et))
        });

        // Stage 3: every Magic Formula curve.
        let [gxa, gxa0] = longitudinal::g_xa(c, &k);
        let [gyk, gyk0] = lateral::g_yk(c, &k);
        let v = curve_values([
            fx0.curve,
            fy0.curve,
            fy0_g0.curve,
            gxa,
            gxa0,
            gyk,
            gyk0,
            trail_curve,
        ]);
        let second = second.map(|(kt, (eq, curve))| (kt, eq, curve_values([curve])[0]));

        let fx = v[3] / v[4] * fx0.fx0(v[0]); // (4.E50), (4.E51)
        let Gyk = v[5] / v[6]; // (4.E59)
        let fy0_value = fy0.fy0(v[1]);
        let SVyk = lateral::sv_yk(c, &k, &z, fy0.muy, h1[2]);
        let fy = Gyk * fy0_value + SVyk; // (4.E58)
        let mx = ov.mx(c, s.gamma, k.dpi, fy, h1[3], a1[4]);
        let my = rolling::my(c, &self.scaled, version, s, fx);
        let m = MzInputs {
            fz_m,
            phit: s.phit,
            fy: fy0,
            fy0_g0: fy0_g0.fy0(v[2]),
            Gyk,
            fx,
            fy_c: fy,
            SVyk,
        };
        let t = al.trail(c, &k, v[7]);
        let residual = aligning::Residual::new(c, &k, &z, &m);
        let mzr = residual.at(&k, alpha_r_eq);
        let trail = second.map_or(Trail { t, mzr }, |(kt, eq, y)| Trail {
            t: al.trail(c, &kt, y),
            mzr: residual.at(&kt, eq),
        });
        let muy = if o.limits { fy0.muy.abs() } else { fy0.muy };
        let forces = MfForces {
            fx,
            fy,
            fz: s.fz,
            mx,
            my,
            mz: aligning::mz(c, version, &k, &m, t, mzr),
            t,
            mzr,
            kxk: fx0.Kxk,
            kya: Kya,
            mux: fx0.mux,
            muy,
            kappa: s.kappa,
            alpha: s.alpha,
            gamma: s.gamma,
            p: s.p,
            limits: s.flags,
        };
        (forces, trail)
    }

    // ---- Constructive relations (cheap; for the rigid ring and the vehicle) ----

    /// Free radius of the spinning tyre R_Ω [m] at spin `omega` [rad/s].
    #[inline]
    pub fn free_radius(&self, omega: f64) -> f64 {
        radii::free_radius(&self.params.c, omega)
    }

    /// Effective rolling radius Re [m] at load `fz` [N], spin `omega` [rad/s], pressure `p` [Pa].
    pub fn effective_rolling_radius(&self, fz: f64, omega: f64, p: f64) -> f64 {
        self.effective_rolling_radius_from(fz, self.free_radius(omega), p)
    }

    /// [`Self::effective_rolling_radius`] of the tyre whose free radius at its spin,
    /// [`Self::free_radius`], is `r_omega` [m] (for a caller that has it already).
    #[inline]
    pub fn effective_rolling_radius_from(&self, fz: f64, r_omega: f64, p: f64) -> f64 {
        radii::effective_radius(&self.params.c, fz.max(0.0), r_omega, self.dpi(p))
    }

    /// Vertical load [N] at deflection `rho` = R_Ω − Rl [m] (MF 5.2/6.1 explicit; MF 6.2
    /// with camber, Fx/Fy terms; bottoming included). Returns 0 for `rho` ≤ 0.
    pub fn vertical_load(&self, rho: f64, st: &VerticalState) -> f64 {
        let r_omega = self.free_radius(st.omega);
        self.vertical_load_at_radius(r_omega - rho, r_omega, st)
    }

    /// [`Self::vertical_load`] at loaded radius `rl` [m] (wheel centre to the effective road
    /// plane) of the tyre whose free radius at spin `st.omega`, [`Self::free_radius`], is
    /// `r_omega` [m] (for a caller that has it already). Returns 0 for `rl` ≥ `r_omega`.
    #[inline]
    pub fn vertical_load_at_radius(&self, rl: f64, r_omega: f64, st: &VerticalState) -> f64 {
        vertical::load(
            &self.params.c,
            &self.scaled,
            self.params.version,
            st,
            self.dpi(st.p),
            rl,
            r_omega,
        )
    }

    /// Deflection ρ = R_Ω − Rl [m] at load `fz` [N] (inverse of [`Self::vertical_load`]).
    pub fn deflection(&self, fz: f64, st: &VerticalState) -> f64 {
        let c = &self.params.c;
        let r_omega = radii::free_radius(c, st.omega);
        let (rl, _) = vertical::loaded_radius(
            c,
            &self.scaled,
            self.params.version,
            st,
            self.dpi(st.p),
            fz.max(0.0),
            r_omega,
        );
        r_omega - rl
    }

    /// Loaded radius Rl [m] at load `fz` [N].
    pub fn loaded_radius(&self, fz: f64, st: &VerticalState) -> f64 {
        self.free_radius(st.omega) - self.deflection(fz, st)
    }

    /// Contact half-length a and half-width b [m] at load `fz` [N], pressure `p` [Pa].
    #[inline]
    pub fn contact_patch(&self, fz: f64, p: f64) -> (f64, f64) {
        patch::half_length_width(&self.params.c, self.params.version, fz, self.dpi(p))
    }

    /// Carcass stiffnesses Cx, Cy, Cψ, Cz at load `fz` [N], pressure `p` [Pa].
    pub fn carcass_stiffness(&self, fz: f64, p: f64) -> CarcassStiffness {
        carcass::stiffness(&self.params.c, self.dfz(fz), self.dpi(p))
    }

    /// Slip stiffnesses (Kxκ [N], Kyα [N/rad]) at load `fz`, inclination `gamma`, pressure `p`
    /// (pure slip, no turn slip, no limits).
    pub fn slip_stiffness(&self, fz: f64, gamma: f64, p: f64) -> (f64, f64) {
        let c = &self.params.c;
        let input = MfInput {
            fz,
            kappa: 0.0,
            alpha: 0.0,
            gamma,
            phit: 0.0,
            vx: c.model.longvl,
            p: Some(p),
            omega: None,
        };
        let s = Conditions::new(&self.params, &input, false);
        let k = Common::new(c, &self.scaled, &s, self.options.alpha_star, false);
        let kxk = longitudinal::pure(c, &k, &Zeta::NONE).Kxk;
        (kxk, lateral::kya(c, &k, 1.0, Some(k.gamma_s)))
    }

    /// Relaxation lengths (σx, σy) [m] at load `fz`, inclination `gamma`, pressure `p`.
    pub fn relaxation_lengths(&self, fz: f64, gamma: f64, p: f64) -> (f64, f64) {
        let (kxk, kya) = self.slip_stiffness(fz, gamma, p);
        let stiffness = self.carcass_stiffness(fz, p);
        carcass::relaxation(
            &self.params.c,
            self.params.version,
            fz,
            gamma,
            &stiffness,
            kxk,
            kya,
        )
    }
}
