//! Longitudinal force: pure slip Fx0 [P2012 (4.E9)–(4.E18)] and the combined-slip
//! weighting Gxα [P2012 (4.E50)–(4.E57)], as in MFeval `calculateFx0`/`calculateFx`.
#![allow(non_snake_case)]

use crate::common::{Common, Curve, EPS, Zeta, cos_atan, sign, sign_nz};
use crate::params::Coefficients;

/// Pure longitudinal slip: the coefficients of Fx0 and its curve, awaiting its value.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PureFx {
    pub curve: Curve,
    pub Dx: f64,
    pub SVx: f64,
    pub mux: f64,
    pub Kxk: f64,
    reverse: bool,
}

impl PureFx {
    /// Fx0 from the curve's value `y` [P2012 (4.E9)].
    pub fn fx0(&self, y: f64) -> f64 {
        let fx0 = self.Dx * y + self.SVx; // (4.E9)
        if self.reverse { -fx0 } else { fx0 } // MFeval: backward speed check
    }
}

/// The coefficients of Fx0 [P2012 (4.E10)–(4.E18)].
pub(crate) fn pure(c: &Coefficients, k: &Common, z: &Zeta) -> PureFx {
    let (l, s) = (&c.longitudinal, &c.scaling);
    let (dfz, dpi, fz) = (k.dfz, k.dpi, k.fz);
    let Cx = k.f.cx; // (4.E11)
    let mut mux = (l.pdx1 + l.pdx2 * dfz)
        * (1.0 + l.ppx3 * dpi + l.ppx4 * dpi * dpi)
        * (1.0 - l.pdx3 * k.gamma * k.gamma)
        * k.f.lmux_s; // (4.E13)
    if fz == 0.0 {
        mux = 0.0;
    }
    let Dx = mux * fz * z.z1; // (4.E12)
    let Kxk = fz
        * (l.pkx1 + l.pkx2 * dfz)
        * (l.pkx3 * dfz).exp()
        * (1.0 + l.ppx1 * dpi + l.ppx2 * dpi * dpi)
        * s.lkx; // (4.E15)
    let Bx = Kxk / (Cx * Dx + EPS * sign_nz(Dx)); // (4.E16)
    let mut SHx = (l.phx1 + l.phx2 * dfz) * s.lhx; // (4.E17)
    let mut SVx = fz * (l.pvx1 + l.pvx2 * dfz) * s.lvx * k.f.lmux_p * z.z1; // (4.E18)
    if k.low_speed {
        SVx *= k.smooth;
        SHx *= k.smooth;
    }
    let kx = k.kappa + SHx; // (4.E10)
    // DEVIATION from P2012: Ex is not limited to ≤ 1 (MFeval has that check disabled).
    let Ex = (l.pex1 + l.pex2 * dfz + l.pex3 * dfz * dfz) * (1.0 - l.pex4 * sign(kx)) * s.lex; // (4.E14)
    PureFx {
        curve: Curve::force(Bx, Cx, Ex, kx),
        Dx,
        SVx,
        mux,
        Kxk,
        reverse: k.vx < 0.0,
    }
}

/// Combined-slip weighting Gxα = cos(…α…)/cos(…SHxα…) [P2012 (4.E51)]: its two curves.
pub(crate) fn g_xa(c: &Coefficients, k: &Common) -> [Curve; 2] {
    let l = &c.longitudinal;
    let Cxa = l.rcx1; // (4.E55)
    let Exa = l.rex1 + l.rex2 * k.dfz; // (4.E56), not limited (MFeval)
    let SHxa = l.rhx1; // (4.E57)
    let Bxa =
        (l.rbx1 + l.rbx3 * k.gamma_s * k.gamma_s) * cos_atan(l.rbx2 * k.kappa) * c.scaling.lxal; // (4.E54)
    let alpha_s = k.alpha_s + SHxa; // (4.E53)
    // (4.E51), over Gxα0 (4.E52), which is 1 where SHxα = 0.
    [
        Curve::weight(Bxa, Cxa, Exa, alpha_s),
        Curve::weight(Bxa, Cxa, Exa, SHxa),
    ]
}
