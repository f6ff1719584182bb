//! Lateral force: pure slip Fy0 [P2012 (4.E19)–(4.E30)] with turn slip
//! [P2012 (4.80)–(4.89)], and the combined-slip weighting Gyκ with the κ-induced side
//! force SVyκ [P2012 (4.E58)–(4.E67)], as in MFeval `calculateFy0`/`calculateFy`.
#![allow(non_snake_case)]

use crate::common::{Common, EPS, Zeta, cos_atan, mf_cos, mf_sin, sign, sign_nz};
use crate::params::{Coefficients, MfVersion};

/// Pure lateral slip results.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PureFy {
    pub fy0: f64,
    pub muy: f64,
    pub Kya: f64,
    pub SHy: f64,
    pub SVy: f64,
    pub By: f64,
    pub Cy: f64,
}

/// Cornering stiffness Kyα at inclination `gamma_s` [P2012 (4.E25)].
#[inline]
pub(crate) fn kya(c: &Coefficients, k: &Common, z3: f64, gamma_s: f64) -> f64 {
    let (y, s) = (&c.lateral, &c.scaling);
    y.pky1
        * k.fz0p
        * (1.0 + y.ppy1 * k.dpi)
        * (1.0 - y.pky3 * gamma_s.abs())
        * (y.pky4
            * ((k.fz / k.fz0p) / ((y.pky2 + y.pky5 * gamma_s * gamma_s) * (1.0 + y.ppy2 * k.dpi)))
                .atan())
        .sin()
        * z3
        * s.lky
}

/// Fy0 at inclination `gamma_s` (γ*) [P2012 (4.E19)]. `z` carries turn slip.
pub(crate) fn pure(
    c: &Coefficients,
    version: MfVersion,
    k: &Common,
    z: &Zeta,
    gamma_s: f64,
) -> PureFy {
    let (y, s) = (&c.lateral, &c.scaling);
    let (dfz, dpi, fz) = (k.dfz, k.dpi, k.fz);
    let Kya = kya(c, k, z.z3, gamma_s);
    let SVyg = fz * (y.pvy3 + y.pvy4 * dfz) * gamma_s * s.lkyc * k.lmuy_p * z.z2; // (4.E28)
    let signKya = sign_nz(Kya);
    let mut SHy = if version == MfVersion::Mf52 {
        // MF-Tyre 5.2 manual (via MFeval); the turn-slip shift is not part of MF 5.2.
        (y.phy1 + y.phy2 * dfz) * s.lhy + y.phy3 * gamma_s * s.lkyc
    } else {
        let Kyg0 = fz * (y.pky6 + y.pky7 * dfz) * (1.0 + y.ppy5 * dpi) * s.lkyc; // (4.E30)
        let (zeta0, zeta4) = if z.on {
            turn_slip_shift(c, k, z, Kyg0, SVyg, Kya)
        } else {
            (1.0, 1.0)
        };
        (y.phy1 + y.phy2 * dfz) * s.lhy
            + (Kyg0 * gamma_s - SVyg) / (Kya + EPS * signKya) * zeta0
            + zeta4
            - 1.0 // (4.E27)
    };
    let mut SVy = fz * (y.pvy1 + y.pvy2 * dfz) * s.lvy * k.lmuy_p * z.z2 + SVyg; // (4.E29)
    if k.low_speed {
        SVy *= k.smooth;
        SHy *= k.smooth;
    }
    let alpha_y = k.alpha_s + SHy; // (4.E20)
    let Cy = y.pcy1 * s.lcy; // (4.E21)
    let mut muy = (y.pdy1 + y.pdy2 * dfz)
        * (1.0 + y.ppy3 * dpi + y.ppy4 * dpi * dpi)
        * (1.0 - y.pdy3 * gamma_s * gamma_s)
        * k.lmuy_s; // (4.E23)
    let Dy = muy * fz * z.z2; // (4.E22)
    let mut Ey = (y.pey1 + y.pey2 * dfz)
        * (1.0 + y.pey5 * gamma_s * gamma_s - (y.pey3 + y.pey4 * gamma_s) * sign_nz(alpha_y))
        * s.ley; // (4.E24)
    if k.limits && Ey > 1.0 {
        Ey = 1.0;
    }
    let By = Kya / (Cy * Dy + EPS * sign_nz(Dy)); // (4.E26)
    let mut fy0 = Dy * mf_sin(By, Cy, Ey, alpha_y) + SVy; // (4.E19)
    if k.alpha_star && k.vx < 0.0 {
        fy0 = -fy0;
    }
    if fz == 0.0 {
        muy = 0.0;
    }
    PureFy {
        fy0,
        muy,
        Kya,
        SHy,
        SVy,
        By,
        Cy,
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
) -> (f64, f64) {
    let t = &c.turn_slip;
    let R0 = c.dimension.unloaded_radius;
    let Kya0 = kya(c, k, z.z3, 0.0);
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
        DHyp * mf_sin(BHyp, CHyp, EHyp, R0 * z.phi) * sign(k.vx) // (4.80)
    };
    (0.0, 1.0 + SHyp - SVyg / Kya_p) // (4.83), (4.84)
}

/// Combined-slip weighting Gyκ [P2012 (4.E59)].
pub(crate) fn g_yk(c: &Coefficients, k: &Common) -> f64 {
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
    let Gyk0 = if SHyk == 0.0 {
        1.0
    } else {
        mf_cos(Byk, Cyk, Eyk, SHyk)
    }; // (4.E60)
    mf_cos(Byk, Cyk, Eyk, kappa_s) / Gyk0 // (4.E59)
}

/// κ-induced side force SVyκ [P2012 (4.E66), (4.E67)], low-speed reduced.
pub(crate) fn sv_yk(c: &Coefficients, k: &Common, z: &Zeta, muy: f64) -> f64 {
    let y = &c.lateral;
    let DVyk = muy
        * k.fz
        * (y.rvy1 + y.rvy2 * k.dfz + y.rvy3 * k.gamma_s)
        * cos_atan(y.rvy4 * k.alpha_s)
        * z.z2; // (4.E67)
    let mut SVyk = DVyk * (y.rvy5 * (y.rvy6 * k.kappa).atan()).sin() * c.scaling.lvyka; // (4.E66)
    if k.low_speed {
        SVyk *= k.smooth;
    }
    SVyk
}
