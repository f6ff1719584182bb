//! Self-aligning moment Mz: pneumatic trail t, residual moment Mzr and the Fx arm s
//! [P2012 (4.E31)–(4.E49), (4.E71)–(4.E78)] with the corrections MFeval adopted to match
//! TNO MF-Tyre: Bt by [B2010 (A58)], Dt by [B2010 (A60)] (γ not absolute), αt,eq and
//! αr,eq by [B2010 (A54), (A55)], s by [B2010 (A56)] (Fz0, not Fz0'), t multiplied by
//! LFZO, and Mzr without the cos α' factor in combined slip. Turn slip [P2012 (4.91)–(4.103)].
#![allow(non_snake_case)]

use std::f64::consts::{FRAC_2_PI, PI};

use crate::common::{Common, EPS, Zeta, sign, sign_nz};
use crate::lateral::PureFy;
use crate::params::{Coefficients, MfVersion};

/// What Mz needs from the force evaluation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct MzInputs {
    /// Load for the moment equations (FZMIN-limited) [N].
    pub fz_m: f64,
    /// Turn slip φt as modified by the limits [1/m].
    pub phit: f64,
    /// Pure lateral results at the actual γ.
    pub fy: PureFy,
    /// Fy0 at γ = 0 [N].
    pub fy0_g0: f64,
    /// Gyκ.
    pub Gyk: f64,
    /// Kxκ [N].
    pub Kxk: f64,
    /// Combined Fx, Fy [N].
    pub fx: f64,
    pub fy_c: f64,
    /// SVyκ [N].
    pub SVyk: f64,
}

/// Mz with its trail and residual moment.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Mz {
    pub mz: f64,
    pub t: f64,
    pub mzr: f64,
}

/// Mz [P2012 (4.E71)].
pub(crate) fn mz(c: &Coefficients, version: MfVersion, k: &Common, z: &Zeta, m: &MzInputs) -> Mz {
    let (a, s) = (&c.aligning, &c.scaling);
    let R0 = c.dimension.unloaded_radius;
    let (dfz, dpi, g, gs) = (k.dfz, k.dpi, k.gamma, k.gamma_s);
    let fz = m.fz_m;
    let SHt = a.qhz1 + a.qhz2 * dfz + (a.qhz3 + a.qhz4 * dfz) * gs; // (4.E35)
    let Kya_p = m.fy.Kya + EPS * sign_nz(m.fy.Kya); // (4.E39)
    let SHf = m.fy.SHy + m.fy.SVy / Kya_p; // (4.E38)
    let alpha_r = k.alpha_s + SHf; // (4.E37)
    let alpha_t = k.alpha_s + SHt; // (4.E34)
    let Dt = (a.qdz1 + a.qdz2 * dfz)
        * (1.0 - a.ppz1 * dpi)
        * (1.0 + a.qdz3 * g + a.qdz4 * g * g)
        * fz
        * (R0 / k.fz0p)
        * s.ltr
        * z.z5; // (A60)
    let Bt = (a.qbz1 + a.qbz2 * dfz + a.qbz3 * dfz * dfz)
        * (1.0 + a.qbz4 * g + a.qbz5 * g.abs())
        * s.lky
        / k.lmuy_s; // (A58)
    let Ct = a.qcz1; // (4.E41)
    let mut Et = (a.qez1 + a.qez2 * dfz + a.qez3 * dfz * dfz)
        * (1.0 + (a.qez4 + a.qez5 * gs) * FRAC_2_PI * (Bt * Ct * alpha_t).atan()); // (4.E44)
    if k.limits && Et > 1.0 {
        Et = 1.0;
    }
    let (zeta0, zeta7, zeta8_m1) = if z.on {
        turn_slip_moment(c, k, z, m)
    } else {
        (1.0, Zeta7::Real(1.0), 0.0)
    };
    let Dr = fz
        * R0
        * ((a.qdz6 + a.qdz7 * dfz) * s.lres * z.z2
            + ((a.qdz8 + a.qdz9 * dfz) * (1.0 + a.ppz2 * dpi)
                + (a.qdz10 + a.qdz11 * dfz) * gs.abs())
                * gs
                * s.lkzc
                * zeta0)
        * k.lmuy_s
        * sign(k.vx)
        * if k.alpha_star {
            k.alpha_s.cos()
        } else {
            k.cos_alpha
        }
        + zeta8_m1; // (4.E47)
    let Br = (a.qbz9 * s.lky / k.lmuy_s + a.qbz10 * m.fy.By * m.fy.Cy) * z.z6; // (4.E45)
    let ratio = m.Kxk / Kya_p;
    let rk = ratio * ratio * k.kappa * k.kappa;
    let alpha_r_eq = (alpha_r.tan().powi(2) + rk).sqrt().atan() * sign(alpha_r); // (A54)
    let alpha_t_eq = (alpha_t.tan().powi(2) + rk).sqrt().atan() * sign(alpha_t); // (A55)
    let s_arm =
        R0 * (a.ssz1 + a.ssz2 * (m.fy_c / c.vertical.fnomin) + (a.ssz3 + a.ssz4 * dfz) * g) * s.ls; // (A56)
    let x = Br * alpha_r_eq;
    let mut mzr = Dr
        * match zeta7 {
            Zeta7::Real(cr) => {
                if cr == 1.0 {
                    1.0 / (1.0 + x * x).sqrt()
                } else {
                    (cr * x.atan()).cos()
                }
            }
            Zeta7::Imaginary(ci) => (ci * x.atan()).cosh(),
        }; // (4.E75)
    let bt = Bt * alpha_t_eq;
    let mut t = Dt * (Ct * (bt - Et * (bt - bt.atan())).atan()).cos() * k.cos_alpha_p; // (4.E73)
    t *= s.lfzo; // MFeval: TNO multiplies the trail by LFZO
    if k.low_speed {
        t *= k.smooth;
        mzr *= k.smooth;
    }
    let mz = if version == MfVersion::Mf52 {
        -t * (m.fy_c - m.SVyk) + mzr + s_arm * m.fx // MF-Tyre 5.2 manual (via MFeval)
    } else {
        -t * (m.Gyk * m.fy0_g0) + mzr + s_arm * m.fx // (4.E74), (4.E72), (4.E71)
    };
    Mz { mz, t, mzr }
}

/// Cr = ζ7, which MATLAB's acos makes imaginary when its argument exceeds 1.
enum Zeta7 {
    Real(f64),
    /// Cr = i·value: cos(i·v·x) = cosh(v·x).
    Imaginary(f64),
}

/// ζ0 = 0, ζ7 and ζ8 − 1 of the turn-slip residual moment [P2012 (4.93)–(4.103)].
fn turn_slip_moment(c: &Coefficients, k: &Common, z: &Zeta, m: &MzInputs) -> (f64, Zeta7, f64) {
    let (t, a) = (&c.turn_slip, &c.aligning);
    let R0 = c.dimension.unloaded_radius;
    let fz = m.fz_m;
    if fz <= 0.0 {
        // DEVIATION: MFeval evaluates 0/0 here (NaN); with no load there is no moment.
        return (0.0, Zeta7::Real(1.0), 0.0);
    }
    let mut Mzp_inf = t.qcrp1 * m.fy.muy.abs() * R0 * fz * (fz / k.fz0p).sqrt() * c.scaling.lmp; // (4.95)
    if Mzp_inf < 0.0 {
        Mzp_inf = 1e-6;
    }
    let CDrp = t.qdrp1; // (4.96)
    let DDrp = Mzp_inf / (0.5 * PI * CDrp).sin(); // (4.94)
    // MFeval keeps the product QDZ8·QDZ9 here as printed in its source.
    let Kzgr0 = fz
        * R0
        * (a.qdz8 * a.qdz9 * k.dfz + (a.qdz10 + a.qdz11 * k.dfz * k.gamma.abs()))
        * c.scaling.lkzc; // (4.99)
    let BDrp = Kzgr0 / (CDrp * DDrp * (1.0 - z.eps_gamma)); // equation manual
    let Drp = DDrp * (CDrp * (BDrp * R0 * m.phit).atan()).sin(); // equation manual
    let ratio = if m.phit == 0.0 {
        // DEVIATION: MFeval evaluates 0/0 here (NaN); use the limit φt → 0 of Mzp90/|Drp|.
        Mzp_inf * FRAC_2_PI * t.qcrp2 * m.Gyk / (DDrp * CDrp * BDrp).abs()
    } else {
        let Mzp90 = Mzp_inf * FRAC_2_PI * (t.qcrp2 * R0 * m.phit.abs()).atan() * m.Gyk; // (4.103)
        Mzp90 / Drp.abs()
    };
    let zeta7 = if !ratio.is_finite() {
        // DEVIATION: no turn-slip moment peak (Drφ = 0 or Kzγr0 = 0): MFeval gets NaN;
        // leave the residual-moment shape unchanged.
        Zeta7::Real(1.0)
    } else if ratio <= 1.0 {
        Zeta7::Real(FRAC_2_PI * ratio.max(-1.0).acos())
    } else {
        Zeta7::Imaginary(FRAC_2_PI * ratio.acosh())
    };
    (0.0, zeta7, Drp)
}
