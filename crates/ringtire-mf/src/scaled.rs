//! The parts of the equations that do not depend on the operating point, computed once per
//! tyre: products of parameters and scaling factors, and reciprocals of the normalising
//! constants (each folded value carries the tag of its equation).

use crate::params::Coefficients;

/// Folded constants of one tyre.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Scaled {
    /// Fz0' = LFZO·FNOMIN [P2012 (4.E1)] [N], and its reciprocal.
    pub fz0p: f64,
    pub inv_fz0p: f64,
    /// 1/NOMPRES (dpi [P2012 (4.E2b)]) [1/Pa].
    pub inv_nompres: f64,
    /// 1/FNOMIN [1/N], 1/LONGVL [s/m].
    pub inv_fnomin: f64,
    pub inv_longvl: f64,
    /// λ*μx, λ*μy [P2012 (4.E7)] (LMUV = 0 as in MFeval).
    pub lmux_s: f64,
    pub lmuy_s: f64,
    /// λ'μx, λ'μy [P2012 (4.E8)] with Aμ = 1 (MFeval: matches TNO).
    pub lmux_p: f64,
    pub lmuy_p: f64,
    /// Cx = PCX1·λCx [P2012 (4.E11)], Cy = PCY1·λCy [P2012 (4.E21)].
    pub cx: f64,
    pub cy: f64,
    /// PKY1·Fz0'·λKyα of Kyα [P2012 (4.E25)] [N/rad].
    pub kya_peak: f64,
    /// λKyα/λ*μy of Bt [B2010 (A58)] and Br [P2012 (4.E45)].
    pub lky_lmuy: f64,
    /// R0/Fz0'·λt of Dt [B2010 (A60)] [m/N].
    pub dt_scale: f64,
    /// Q_FZ1 from the vertical stiffness at nominal load [B2010 (4)] (MFeval always derives it).
    pub q_fz1: f64,
    /// Q_V2·R0/LONGVL of the vertical stiffness's speed factor [P2012 (A3.3)] [s].
    pub q_v2_r0_v0: f64,
    /// Reference tread width (1.075 − 0.5·ASPECT_RATIO)·WIDTH over 8, of MF 6.2's camber
    /// deflection ρzγ (MFeval `calculateFz62`) [m].
    pub rtw_8: f64,
}

impl Scaled {
    pub fn new(c: &Coefficients) -> Self {
        let s = &c.scaling;
        let (v, d) = (&c.vertical, &c.dimension);
        let r0 = d.unloaded_radius;
        let fz0p = s.lfzo * c.vertical.fnomin; // (4.E1)
        // Aμ = 1 and LMUV = 0: λ*μ = λ'μ = λμ (4.E7), (4.E8).
        let (lmux, lmuy) = (s.lmux, s.lmuy);
        Scaled {
            fz0p,
            inv_fz0p: 1.0 / fz0p,
            inv_nompres: 1.0 / c.operating_conditions.nompres,
            inv_fnomin: 1.0 / c.vertical.fnomin,
            inv_longvl: 1.0 / c.model.longvl,
            lmux_s: lmux,
            lmuy_s: lmuy,
            lmux_p: lmux,
            lmuy_p: lmuy,
            cx: c.longitudinal.pcx1 * s.lcx,         // (4.E11)
            cy: c.lateral.pcy1 * s.lcy,              // (4.E21)
            kya_peak: c.lateral.pky1 * fz0p * s.lky, // (4.E25)
            lky_lmuy: s.lky / lmuy,                  // (A58), (4.E45)
            dt_scale: c.dimension.unloaded_radius / fz0p * s.ltr, // (A60)
            q_fz1: ((v.vertical_stiffness * r0 / v.fnomin).powi(2) - 4.0 * v.q_fz2).sqrt(), // (4)
            q_v2_r0_v0: v.q_v2 * (r0 / c.model.longvl), // (A3.3)
            rtw_8: (1.075 - 0.5 * d.aspect_ratio) * d.width / 8.0,
        }
    }
}
