//! Quantities every force and moment uses: normalised load and pressure, the starred
//! slip variables, the friction scalings and the low-speed factor (Pacejka 2012
//! §4.3.2, eqs. 4.E1–4.E8, as in MFeval `calculateBasic`).
#![allow(non_snake_case)]

use crate::conditions::Conditions;
use crate::lanes;
use crate::params::Coefficients;
use crate::scaled::Scaled;

/// Small value against singularities [P2012 (4.E6a)].
pub(crate) const EPS: f64 = 1e-6;

/// MATLAB `sign`: −1, 0 or 1 (MFeval relies on sign(0) = 0 where it does not guard); 0
/// for NaN. Without branches: the signs of slips are random, their branches mispredicted.
#[inline]
pub(crate) fn sign(x: f64) -> f64 {
    (if x > 0.0 { 1.0 } else { 0.0 }) - (if x < 0.0 { 1.0 } else { 0.0 })
}

/// MFeval's guarded sign: sign(0) := 1.
#[inline]
pub(crate) fn sign_nz(x: f64) -> f64 {
    if x < 0.0 { -1.0 } else { 1.0 }
}

/// One Magic Formula curve `sin(C atan(B x − E (B x − atan(B x))) + q·π/2)` awaiting
/// evaluation [P2012 (4.E9), (4.E51)]: the force shape without D (q = 0) or the
/// combined-slip weighting's cosine (q = 1). The evaluation gathers its curves and computes
/// them together ([`curve_values`]).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Curve {
    /// B·x.
    pub bx: f64,
    /// Shape factor C.
    pub c: f64,
    /// Curvature factor E.
    pub e: f64,
    /// 0: sine; 1: cosine.
    pub q: u64,
}

impl Curve {
    /// The force shape D⁻¹·F at x [P2012 (4.E9)].
    pub fn force(B: f64, C: f64, E: f64, x: f64) -> Self {
        Curve {
            bx: B * x,
            c: C,
            e: E,
            q: 0,
        }
    }

    /// The weighting cosine at x [P2012 (4.E51)].
    pub fn weight(B: f64, C: f64, E: f64, x: f64) -> Self {
        Curve {
            q: 1,
            ..Curve::force(B, C, E, x)
        }
    }

    /// This one curve's value (for the rare scalar uses, e.g. turn slip).
    pub fn value(self) -> f64 {
        curve_values([self])[0]
    }
}

/// The values of `N` curves, evaluated together.
#[inline(always)]
pub(crate) fn curve_values<const N: usize>(c: [Curve; N]) -> [f64; N] {
    lanes::curves(
        c.map(|v| v.bx),
        c.map(|v| v.c),
        c.map(|v| v.e),
        c.map(|v| v.q),
    )
}

/// cos(atan(x)) without trigonometry.
#[inline]
pub(crate) fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

/// Turn-slip reduction factors ζ0…ζ8 [P2012 §4.3.3]; all 1 (ζ0 = 1) without turn slip.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Zeta {
    pub z1: f64,
    pub z2: f64,
    pub z3: f64,
    pub z5: f64,
    pub z6: f64,
    /// Spin φ [1/m] ([P2012 (4.76)] as modified by MFeval).
    pub phi: f64,
    /// Camber reduction factor εγ [P2012 (4.90)].
    pub eps_gamma: f64,
    /// True when turn slip is evaluated.
    pub on: bool,
}

impl Zeta {
    pub const NONE: Zeta = Zeta {
        z1: 1.0,
        z2: 1.0,
        z3: 1.0,
        z5: 1.0,
        z6: 1.0,
        phi: 0.0,
        eps_gamma: 0.0,
        on: false,
    };
}

/// Per-evaluation basic quantities.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Common<'a> {
    /// The tyre's folded constants.
    pub f: &'a Scaled,
    pub fz: f64,
    pub kappa: f64,
    pub gamma: f64,
    pub vx: f64,
    /// dfz [P2012 (4.E2a)].
    pub dfz: f64,
    /// dpi [P2012 (4.E2b)].
    pub dpi: f64,
    /// α* (= α unless the tan α option is on) [P2012 (4.E3)].
    pub alpha_s: f64,
    /// γ* (= γ unless the tan α option is on; then sin γ) [P2012 (4.E4)].
    pub gamma_s: f64,
    /// cos α' = Vcx/Vc' [P2012 (4.E6)].
    pub cos_alpha_p: f64,
    /// cos α* (limited α) of the residual moment's Dr [P2012 (4.E47)].
    pub cos_alpha_s: f64,
    /// Low-speed smooth factor.
    pub smooth: f64,
    pub low_speed: bool,
    pub alpha_star: bool,
    pub limits: bool,
}

impl<'a> Common<'a> {
    pub fn new(
        c: &Coefficients,
        f: &'a Scaled,
        s: &Conditions,
        alpha_star: bool,
        limits: bool,
    ) -> Self {
        let dfz = (s.fz - f.fz0p) * f.inv_fz0p; // (4.E2a)
        let dpi = (s.p - c.operating_conditions.nompres) * f.inv_nompres; // (4.E2b)
        let gamma_s = if alpha_star { s.gamma.sin() } else { s.gamma }; // (4.E4)
        Common {
            f,
            fz: s.fz,
            kappa: s.kappa,
            gamma: s.gamma,
            vx: s.vx,
            dfz,
            dpi,
            alpha_s: 0.0,
            gamma_s,
            cos_alpha_p: 0.0,
            cos_alpha_s: 1.0,
            smooth: s.smooth,
            low_speed: s.flags.contains(crate::conditions::LimitFlags::LOW_SPEED),
            alpha_star,
            limits,
        }
        .at_alpha(s.alpha)
    }

    /// The same quantities at another (limited) slip angle `alpha` [rad]: α*, cos α*, cos α'.
    pub fn at_alpha(self, alpha: f64) -> Self {
        // Vc = |Vx|·sqrt(1 + tan²α) = |Vx|/|cos α| with Vsy = tan α·|Vx| [P2012 (2.12)].
        let cos_alpha = alpha.cos();
        let (alpha_s, cos_alpha_s) = if self.alpha_star {
            let alpha_s = alpha.tan() * sign(self.vx); // (4.E3)
            (alpha_s, alpha_s.cos())
        } else {
            (alpha, cos_alpha)
        };
        let vc = self.vx.abs() / cos_alpha.abs();
        let vc_p = vc + EPS * sign_nz(vc); // (4.E6a)
        Common {
            alpha_s,
            cos_alpha_s,
            cos_alpha_p: self.vx / vc_p, // (4.E6)
            ..self
        }
    }
}
