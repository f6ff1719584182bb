//! Overall carcass stiffnesses and relaxation lengths: Cx, Cy [B2010 eqs. (17), (18)],
//! Cψ = YAW_STIFFNESS·(1 + PCMZ1·dpi) (MF-Swift 6.2 parameter list; `literature.md` §2.4),
//! σx = Kxκ/Cx, σy = Kyα/Cy [B2010 (19)]; MF 5.2: PTX1–3, PTY1–2 (MF-Tyre 5.2 manual,
//! via MFeval `calculateRelax`).
#![allow(non_snake_case)]

use crate::params::{Coefficients, MfVersion};

/// Overall (static) stiffnesses of the tyre at a load and pressure.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CarcassStiffness {
    /// Longitudinal Cx [N/m] (contact point against rim, ISO-W x).
    pub cx: f64,
    /// Lateral Cy [N/m] (ISO-W y).
    pub cy: f64,
    /// Yaw Cψ [N m/rad] (about ISO-W z).
    pub cpsi: f64,
    /// Vertical Cz = VERTICAL_STIFFNESS·(1 + PFZ1·dpi) [N/m] (tangent at nominal load).
    pub cz: f64,
}

/// Cx, Cy, Cψ, Cz at `dfz`, `dpi`.
pub(crate) fn stiffness(c: &Coefficients, dfz: f64, dpi: f64) -> CarcassStiffness {
    let s = &c.structural;
    CarcassStiffness {
        cx: s.longitudinal_stiffness
            * (1.0 + s.pcfx1 * dfz + s.pcfx2 * dfz * dfz)
            * (1.0 + s.pcfx3 * dpi), // (17)
        cy: s.lateral_stiffness
            * (1.0 + s.pcfy1 * dfz + s.pcfy2 * dfz * dfz)
            * (1.0 + s.pcfy3 * dpi), // (18)
        cpsi: s.yaw_stiffness * (1.0 + s.pcmz1 * dpi),
        cz: crate::radii::cz_pressure(c, dpi),
    }
}

/// (σx, σy) [m] from the slip stiffnesses (6.1/6.2) or the PTX/PTY law (5.2).
pub(crate) fn relaxation(
    c: &Coefficients,
    version: MfVersion,
    fz: f64,
    gamma: f64,
    k: &CarcassStiffness,
    Kxk: f64,
    Kya: f64,
) -> (f64, f64) {
    match version {
        MfVersion::Mf52 => {
            let (lo, la, s) = (&c.longitudinal, &c.lateral, &c.scaling);
            let (R0, Fz0) = (c.dimension.unloaded_radius, c.vertical.fnomin);
            let fz0p = s.lfzo * Fz0;
            let dfz = (fz - fz0p) / fz0p;
            let sx = (lo.ptx1 + lo.ptx2 * dfz) * (-lo.ptx3 * dfz).exp() * s.lsgkp * R0 * fz / Fz0;
            let sy = la.pty1
                * (2.0 * (fz / (la.pty2 * fz0p)).atan()).sin()
                * (1.0 - la.pky3 * gamma.abs())
                * R0
                * s.lfzo
                * s.lsgal;
            (sx, sy)
        }
        _ => ((Kxk / k.cx).abs(), (Kya / k.cy).abs()), // (19)
    }
}
