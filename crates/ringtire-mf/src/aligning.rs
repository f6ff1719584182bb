//! Self-aligning moment Mz: pneumatic trail t, residual moment Mzr and the Fx arm s
//! [P2012 (4.E31)–(4.E49), (4.E71)–(4.E78)] with the corrections MFeval adopted to match
//! TNO MF-Tyre: Bt by [B2010 (A58)], Dt by [B2010 (A60)] (γ not absolute), αt,eq and
//! αr,eq by [B2010 (A54), (A55)], s by [B2010 (A56)] (Fz0, not Fz0'), t multiplied by
//! LFZO, and Mzr without the cos α' factor in combined slip. Turn slip [P2012 (4.91)–(4.103)].
#![allow(non_snake_case)]

use std::f64::consts::{FRAC_2_PI, PI};

use crate::common::{Common, Curve, Zeta, sign};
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
    /// Combined Fx, Fy [N].
    pub fx: f64,
    pub fy_c: f64,
    /// SVyκ [N].
    pub SVyk: f64,
}

/// The trail's coefficients, which do not depend on the slip angle; the evaluation takes
/// them through the trail slip's stages at one or two slip angles.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Aligning {
    Dt: f64,
    Bt: f64,
    Ct: f64,
    /// Et without its slip-angle factor, and that factor's slope.
    Et0: f64,
    Et_a: f64,
    SHt: f64,
}

/// The slip angles of the trail and the residual moment at one slip angle, and the κ term
/// of their equivalents [B2010 (A54), (A55)].
#[derive(Debug, Clone, Copy)]
pub(crate) struct Slips {
    /// αr, αt [P2012 (4.E37), (4.E34)] [rad].
    pub alpha_r: f64,
    pub alpha_t: f64,
    /// (Kxκ/Kyα')²·κ².
    pub rk: f64,
}

impl Aligning {
    pub fn new(c: &Coefficients, k: &Common, fz_m: f64, z: &Zeta) -> Self {
        let a = &c.aligning;
        let (dfz, dpi, g, gs) = (k.dfz, k.dpi, k.gamma, k.gamma_s);
        let SHt = a.qhz1 + a.qhz2 * dfz + (a.qhz3 + a.qhz4 * dfz) * gs; // (4.E35)
        let Dt = (a.qdz1 + a.qdz2 * dfz)
            * (1.0 - a.ppz1 * dpi)
            * (1.0 + a.qdz3 * g + a.qdz4 * g * g)
            * fz_m
            * k.f.dt_scale
            * z.z5; // (A60)
        let Bt = (a.qbz1 + a.qbz2 * dfz + a.qbz3 * dfz * dfz)
            * (1.0 + a.qbz4 * g + a.qbz5 * g.abs())
            * k.f.lky_lmuy; // (A58)
        Aligning {
            Dt,
            Bt,
            Ct: a.qcz1, // (4.E41)
            Et0: a.qez1 + a.qez2 * dfz + a.qez3 * dfz * dfz,
            Et_a: (a.qez4 + a.qez5 * gs) * FRAC_2_PI,
            SHt,
        }
    }

    /// The argument Bt·Ct·αt of Et's arc tangent at the slip angle of `ka` [P2012 (4.E44)].
    pub fn et_arg(&self, ka: &Common) -> f64 {
        self.Bt * self.Ct * (ka.alpha_s + self.SHt) // (4.E34)
    }

    /// The slip angles at `ka` from the pure lateral slip `fy` and Kxκ.
    pub fn slips(&self, ka: &Common, fy: &PureFy, Kxk: f64) -> Slips {
        let SHf = fy.SHy + fy.SVy * fy.inv_Kya_p; // (4.E38)
        let ratio = Kxk * fy.inv_Kya_p;
        Slips {
            alpha_r: ka.alpha_s + SHf,      // (4.E37)
            alpha_t: ka.alpha_s + self.SHt, // (4.E34)
            rk: ratio * ratio * ka.kappa * ka.kappa,
        }
    }

    /// The equivalent residual-moment slip angle αr,eq and the trail's cosine curve at αt,eq
    /// [B2010 (A54), (A55)], [P2012 (4.E44), (4.E73)], given `eq` = atan(√(tan² α + rk)) of
    /// the two slips and `atan_et` = atan([`Self::et_arg`]), at the slip angle of `ka`.
    pub fn equivalent(&self, ka: &Common, sl: &Slips, eq: [f64; 2], atan_et: f64) -> (f64, Curve) {
        let (alpha_r_eq, alpha_t_eq) = (eq[0] * sign(sl.alpha_r), eq[1] * sign(sl.alpha_t)); // (A54), (A55)
        let mut Et = self.Et0 * (1.0 + self.Et_a * atan_et); // (4.E44)
        if ka.limits && Et > 1.0 {
            Et = 1.0;
        }
        (alpha_r_eq, Curve::weight(self.Bt, self.Ct, Et, alpha_t_eq))
    }

    /// Pneumatic trail t from the trail curve's value `y` at the slip angle of `ka`
    /// [P2012 (4.E73)].
    pub fn trail(&self, c: &Coefficients, ka: &Common, y: f64) -> f64 {
        let mut t = self.Dt * y * ka.cos_alpha_p; // (4.E73)
        t *= c.scaling.lfzo; // MFeval: TNO multiplies the trail by LFZO
        if ka.low_speed {
            t *= ka.smooth;
        }
        t
    }
}

/// The residual moment's factors that do not depend on the slip angle [P2012 (4.E45),
/// (4.E47)]: Dr without its cos α factor, Br, Cr = ζ7 and ζ8 − 1.
pub(crate) struct Residual {
    Dr_a: f64,
    Br: f64,
    zeta7: Zeta7,
    zeta8_m1: f64,
}

impl Residual {
    #[inline(always)]
    pub fn new(c: &Coefficients, k: &Common, z: &Zeta, m: &MzInputs) -> Self {
        let (a, s) = (&c.aligning, &c.scaling);
        let R0 = c.dimension.unloaded_radius;
        let (dfz, dpi, gs) = (k.dfz, k.dpi, k.gamma_s);
        let (zeta0, zeta7, zeta8_m1) = if z.on {
            turn_slip_moment(c, k, z, m)
        } else {
            (1.0, Zeta7::Real(1.0), 0.0)
        };
        let Dr_a = m.fz_m
            * R0
            * ((a.qdz6 + a.qdz7 * dfz) * s.lres * z.z2
                + ((a.qdz8 + a.qdz9 * dfz) * (1.0 + a.ppz2 * dpi)
                    + (a.qdz10 + a.qdz11 * dfz) * gs.abs())
                    * gs
                    * s.lkzc
                    * zeta0)
            * k.f.lmuy_s
            * sign(k.vx); // (4.E47) without cos α
        let Br = (a.qbz9 * k.f.lky_lmuy + a.qbz10 * m.fy.By * m.fy.Cy) * z.z6; // (4.E45)
        Residual {
            Dr_a,
            Br,
            zeta7,
            zeta8_m1,
        }
    }

    /// Residual moment Mzr at the slip angle of `ka` and its equivalent αr,eq [P2012 (4.E75)].
    pub fn at(&self, ka: &Common, alpha_r_eq: f64) -> f64 {
        let Dr = self.Dr_a * ka.cos_alpha_s + self.zeta8_m1; // (4.E47)
        let x = self.Br * alpha_r_eq;
        let mzr = Dr
            * match self.zeta7 {
                Zeta7::Real(cr) => {
                    if cr == 1.0 {
                        1.0 / (1.0 + x * x).sqrt()
                    } else {
                        (cr * x.atan()).cos()
                    }
                }
                Zeta7::Imaginary(ci) => (ci * x.atan()).cosh(),
            }; // (4.E75)
        if ka.low_speed { mzr * ka.smooth } else { mzr }
    }
}

/// Mz [P2012 (4.E71)] from the trail `t` and residual moment `mzr`.
pub(crate) fn mz(
    c: &Coefficients,
    version: MfVersion,
    k: &Common,
    m: &MzInputs,
    t: f64,
    mzr: f64,
) -> f64 {
    let (a, s) = (&c.aligning, &c.scaling);
    let R0 = c.dimension.unloaded_radius;
    let s_arm = R0
        * (a.ssz1 + a.ssz2 * (m.fy_c * k.f.inv_fnomin) + (a.ssz3 + a.ssz4 * k.dfz) * k.gamma)
        * s.ls; // (A56)
    if version == MfVersion::Mf52 {
        -t * (m.fy_c - m.SVyk) + mzr + s_arm * m.fx // MF-Tyre 5.2 manual (via MFeval)
    } else {
        -t * (m.Gyk * m.fy0_g0) + mzr + s_arm * m.fx // (4.E74), (4.E72), (4.E71)
    }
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
    let mut Mzp_inf =
        t.qcrp1 * m.fy.muy.abs() * R0 * fz * (fz * k.f.inv_fz0p).sqrt() * c.scaling.lmp; // (4.95)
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
