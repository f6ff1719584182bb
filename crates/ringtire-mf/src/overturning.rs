//! Overturning moment Mx: the TNO equation-manual form with QSX1–QSX14 and PPMX1, equal
//! to eq. (49) of the Besselink 2010 draft paper, which MFeval found to match TNO
//! (the book's 4.E69 lacks QSX12–QSX14).
#![allow(non_snake_case)]

use crate::params::Coefficients;
use crate::scaled::Scaled;

/// The load as Mx uses it [N], and the arguments of its two load-only arc tangents.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Overturning {
    fz: f64,
    inv_fnomin: f64,
    /// (QSX6·Fz/Fz0)² and QSX11·Fz/Fz0.
    pub atan_args: [f64; 2],
}

impl Overturning {
    /// At load `fz` [N].
    pub fn new(c: &Coefficients, f: &Scaled, fz: f64) -> Self {
        let q = &c.overturning;
        let fzmin = c.load_range.fzmin;
        // MFeval, "empirically discovered": below FZMIN the load enters as Fz·(Fz/FZMIN)².
        let fz = if fz < fzmin {
            fz * (fz / fzmin).powi(2)
        } else {
            fz
        };
        let fzn = fz * f.inv_fnomin;
        Overturning {
            fz,
            inv_fnomin: f.inv_fnomin,
            atan_args: [(q.qsx6 * fzn).powi(2), q.qsx11 * fzn],
        }
    }

    /// Mx [N m] at inclination `gamma`, pressure change `dpi` and combined `fy`, given
    /// `cos5` = cos(QSX5·atan(`atan_args[0]`)) and `atan11` = atan(`atan_args[1]`).
    pub fn mx(
        &self,
        c: &Coefficients,
        gamma: f64,
        dpi: f64,
        fy: f64,
        cos5: f64,
        atan11: f64,
    ) -> f64 {
        let (q, s) = (&c.overturning, &c.scaling);
        let R0 = c.dimension.unloaded_radius;
        let fz = self.fz;
        let fyn = fy * self.inv_fnomin;
        let lateral = (q.qsx7 * gamma + q.qsx8 * (q.qsx9 * fyn).atan()).sin();
        R0 * fz
            * s.lmx
            * (q.qsx1 * s.lvmx - q.qsx2 * gamma * (1.0 + q.ppmx1 * dpi)
                + q.qsx3 * fyn
                + q.qsx4 * cos5 * lateral
                + q.qsx10 * atan11 * gamma)
            + R0 * s.lmx
                * (fy * (q.qsx13 + q.qsx14 * gamma.abs()) - fz * q.qsx12 * gamma * gamma.abs())
    }
}
