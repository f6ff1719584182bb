//! Lateral force: pure slip Fy0 [P2012 (4.E19)–(4.E30)] with turn slip
//! [P2012 (4.80)–(4.89)], and the combined-slip weighting Gyκ with the κ-induced side
//! force SVyκ [P2012 (4.E58)–(4.E67)], as in MFeval `calculateFy0`/`calculateFy`.
#![allow(non_snake_case)]

use crate::common::{Common, Curve, EPS, Zeta, cos_atan, sign, sign_nz};
use crate::params::{Coefficients, MfVersion};

/// Pure lateral slip: the coefficients of Fy0 and its curve, awaiting its value.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PureFy {
    pub curve: Curve,
    pub Dy: f64,
    pub muy: f64,
    /// 1/Kyα' with Kyα' = Kyα + ε·sgn Kyα [P2012 (4.E39)].
    pub inv_Kya_p: f64,
    pub SHy: f64,
    pub SVy: f64,
    pub By: f64,
    pub Cy: f64,
    reverse: bool,
}

impl PureFy {
    /// Fy0 from the curve's value `y` [P2012 (4.E19)].
    pub fn fy0(&self, y: f64) -> f64 {
        let fy0 = self.Dy * y + self.SVy; // (4.E19)
        if self.reverse { -fy0 } else { fy0 }
    }
}

/// The argument of the arc tangent in Kyα at inclination `gamma_s` [P2012 (4.E25)] (γ* or,
/// for `None`, 0: there the inclination terms are left out, not multiplied by zero).
#[inline]
pub(crate) fn kya_arg(c: &Coefficients, k: &Common, gamma_s: Option<f64>) -> f64 {
    let y = &c.lateral;
    let g = gamma_s.map_or(y.pky2, |g| y.pky2 + y.pky5 * g * g);
    (k.fz * k.f.inv_fz0p) / (g * (1.0 + y.ppy2 * k.dpi))
}

/// Cornering stiffness Kyα at inclination `gamma_s` [P2012 (4.E25)], given
/// `sine` = sin(PKY4·atan(`kya_arg`)).
#[inline]
pub(crate) fn kya_with(
    c: &Coefficients,
    k: &Common,
    z3: f64,
    gamma_s: Option<f64>,
    sine: f64,
) -> f64 {
    let y = &c.lateral;
    let peak = k.f.kya_peak * (1.0 + y.ppy1 * k.dpi);
    gamma_s.map_or(peak, |g| peak * (1.0 - y.pky3 * g.abs())) * z3 * sine
}

/// Kyα at inclination `gamma_s` on its own (outside the batched evaluation).
pub(crate) fn kya(c: &Coefficients, k: &Common, z3: f64, gamma_s: Option<f64>) -> f64 {
    let angle = c.lateral.pky4 * kya_arg(c, k, gamma_s).atan();
    kya_with(c, k, z3, gamma_s, angle.sin())
}

/// The factors of Fy0 that do not depend on the inclination, shared by Fy0 at γ* and at 0.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PureBase {
    /// SVyγ/γ* [P2012 (4.E28)], Kyγ0 [P2012 (4.E30)], SVy at γ = 0 [P2012 (4.E29)].
    svyg: f64,
    Kyg0: f64,
    SVy0: f64,
    /// The load and pressure factors of SHy [P2012 (4.E27)], μy [P2012 (4.E23)] and Ey
    /// [P2012 (4.E24)].
    SHy0: f64,
    muy0: f64,
    Ey0: f64,
}

impl PureBase {
    pub fn new(c: &Coefficients, k: &Common, z: &Zeta) -> Self {
        let (y, s) = (&c.lateral, &c.scaling);
        let (dfz, dpi, fz) = (k.dfz, k.dpi, k.fz);
        PureBase {
            svyg: fz * (y.pvy3 + y.pvy4 * dfz) * s.lkyc * k.f.lmuy_p * z.z2, // (4.E28)
            Kyg0: fz * (y.pky6 + y.pky7 * dfz) * (1.0 + y.ppy5 * dpi) * s.lkyc, // (4.E30)
            SVy0: fz * (y.pvy1 + y.pvy2 * dfz) * s.lvy * k.f.lmuy_p * z.z2,  // (4.E29)
            SHy0: (y.phy1 + y.phy2 * dfz) * s.lhy,                           // (4.E27)
            muy0: (y.pdy1 + y.pdy2 * dfz) * (1.0 + y.ppy3 * dpi + y.ppy4 * dpi * dpi) * k.f.lmuy_s, // (4.E23)
            Ey0: (y.pey1 + y.pey2 * dfz) * s.ley, // (4.E24)
        }
    }
}

/// The coefficients of Fy0 at inclination `gamma_s` (γ*, or 0 for `None`: the inclination
/// terms left out) with its cornering stiffness
/// `Kya` [P2012 (4.E20)–(4.E30)]; `Kya0` (at γ = 0) enters with turn slip, which `z` carries.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn pure(
    c: &Coefficients,
    version: MfVersion,
    k: &Common,
    z: &Zeta,
    b: &PureBase,
    gamma_s: Option<f64>,
    Kya: f64,
    Kya0: f64,
) -> PureFy {
    let (y, s) = (&c.lateral, &c.scaling);
    let fz = k.fz;
    let SVyg = gamma_s.map_or(0.0, |g| b.svyg * g); // (4.E28)
    let inv_Kya_p = 1.0 / (Kya + EPS * sign_nz(Kya)); // (4.E39)
    let mut SHy = if version == MfVersion::Mf52 {
        // MF-Tyre 5.2 manual (via MFeval); the turn-slip shift is not part of MF 5.2.
        gamma_s.map_or(b.SHy0, |g| b.SHy0 + y.phy3 * g * s.lkyc)
    } else {
        let (zeta0, zeta4) = if z.on {
            turn_slip_shift(c, k, z, b.Kyg0, SVyg, Kya, Kya0)
        } else {
            (1.0, 1.0)
        };
        gamma_s.map_or(b.SHy0, |g| b.SHy0 + (b.Kyg0 * g - SVyg) * inv_Kya_p * zeta0) + zeta4 - 1.0 // (4.E27)
    };
    let mut SVy = gamma_s.map_or(b.SVy0, |_| b.SVy0 + SVyg); // (4.E29)
    if k.low_speed {
        SVy *= k.smooth;
        SHy *= k.smooth;
    }
    let alpha_y = k.alpha_s + SHy; // (4.E20)
    let Cy = k.f.cy; // (4.E21)
    let mut muy = gamma_s.map_or(b.muy0, |g| b.muy0 * (1.0 - y.pdy3 * g * g)); // (4.E23)
    let Dy = muy * fz * z.z2; // (4.E22)
    let sign_alpha = sign_nz(alpha_y);
    let mut Ey = b.Ey0
        * gamma_s.map_or(1.0 - y.pey3 * sign_alpha, |g| {
            1.0 + y.pey5 * g * g - (y.pey3 + y.pey4 * g) * sign_alpha
        }); // (4.E24)
    if k.limits && Ey > 1.0 {
        Ey = 1.0;
    }
    let By = Kya / (Cy * Dy + EPS * sign_nz(Dy)); // (4.E26)
    if fz == 0.0 {
        muy = 0.0;
    }
    PureFy {
        curve: Curve::force(By, Cy, Ey, alpha_y),
        Dy,
        muy,
        inv_Kya_p,
        SHy,
        SVy,
        By,
        Cy,
        reverse: k.alpha_star && k.vx < 0.0,
    }
}

/// ζ0 and ζ4 of the turn-slip horizontal shift [P2012 (4.80)–(4.89)].
fn turn_slip_shift(
    c: &Coefficients,
    k: &Common,
    z: &Zeta,
    Kyg0: f64,
    SVyg: f64,
    Kya: f64,
    Kya0: f64,
) -> (f64, f64) {
    let t = &c.turn_slip;
    let R0 = c.dimension.unloaded_radius;
    let Kya_p = Kya + EPS * sign_nz(Kya); // (4.E39)
    let Kya0_p = Kya0 + EPS * sign_nz(Kya0);
    let CHyp = t.phyp1; // (4.85)
    let DHyp = (t.phyp2 + t.phyp3 * k.dfz) * sign(k.vx); // (4.86)
    let EHyp = if k.limits { t.phyp4.min(1.0) } else { t.phyp4 }; // (4.87)
    let KyRp0 = Kyg0 / (1.0 - z.eps_gamma); // (4.89)
    let SHyp = if DHyp == 0.0 {
        0.0 // DEVIATION: MFeval divides by DHyp = 0 at Vx = 0 (NaN); the shift vanishes there.
    } else {
        let BHyp = KyRp0 / (CHyp * DHyp * Kya0_p); // (4.88)
        DHyp * Curve::force(BHyp, CHyp, EHyp, R0 * z.phi).value() * sign(k.vx) // (4.80)
    };
    (0.0, 1.0 + SHyp - SVyg / Kya_p) // (4.83), (4.84)
}

/// Combined-slip weighting Gyκ = cos(…κ…)/cos(…SHyκ…) [P2012 (4.E59)]: its two curves.
pub(crate) fn g_yk(c: &Coefficients, k: &Common) -> [Curve; 2] {
    let y = &c.lateral;
    let mut Eyk = y.rey1 + y.rey2 * k.dfz; // (4.E64)
    if k.limits && Eyk > 1.0 {
        Eyk = 1.0;
    }
    let Cyk = y.rcy1; // (4.E63)
    let Byk = (y.rby1 + y.rby4 * k.gamma_s * k.gamma_s)
        * cos_atan(y.rby2 * (k.alpha_s - y.rby3))
        * c.scaling.lyka; // (4.E62)
    let SHyk = y.rhy1 + y.rhy2 * k.dfz; // (4.E65)
    let kappa_s = k.kappa + SHyk; // (4.E61)
    // (4.E59), over Gyκ0 (4.E60), which is 1 where SHyκ = 0.
    [
        Curve::weight(Byk, Cyk, Eyk, kappa_s),
        Curve::weight(Byk, Cyk, Eyk, SHyk),
    ]
}

/// The argument RVY6·κ of the arc tangent in SVyκ [P2012 (4.E66)].
pub(crate) fn sv_yk_arg(c: &Coefficients, k: &Common) -> f64 {
    c.lateral.rvy6 * k.kappa
}

/// κ-induced side force SVyκ [P2012 (4.E66), (4.E67)], low-speed reduced, given
/// `sine` = sin(RVY5·atan(`sv_yk_arg`)).
pub(crate) fn sv_yk(c: &Coefficients, k: &Common, z: &Zeta, muy: f64, sine: f64) -> f64 {
    let y = &c.lateral;
    let DVyk = muy
        * k.fz
        * (y.rvy1 + y.rvy2 * k.dfz + y.rvy3 * k.gamma_s)
        * cos_atan(y.rvy4 * k.alpha_s)
        * z.z2; // (4.E67)
    let mut SVyk = DVyk * sine * c.scaling.lvyka; // (4.E66)
    if k.low_speed {
        SVyk *= k.smooth;
    }
    SVyk
}
