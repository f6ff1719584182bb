//! Overturning moment Mx: the TNO equation-manual form with QSX1–QSX14 and PPMX1, equal
//! to eq. (49) of the Besselink 2010 draft paper, which MFeval found to match TNO
//! (the book's 4.E69 lacks QSX12–QSX14).
#![allow(non_snake_case)]

use crate::params::Coefficients;

/// Mx [N m] at load `fz`, inclination `gamma`, pressure change `dpi` and combined `fy`.
pub(crate) fn mx(c: &Coefficients, fz: f64, gamma: f64, dpi: f64, fy: f64) -> f64 {
    let (q, s) = (&c.overturning, &c.scaling);
    let R0 = c.dimension.unloaded_radius;
    let Fz0 = c.vertical.fnomin;
    let fzmin = c.load_range.fzmin;
    // MFeval, "empirically discovered": below FZMIN the load enters as Fz·(Fz/FZMIN)².
    let fz = if fz < fzmin {
        fz * (fz / fzmin).powi(2)
    } else {
        fz
    };
    let fzn = fz / Fz0;
    let fyn = fy / Fz0;
    R0 * fz
        * s.lmx
        * (q.qsx1 * s.lvmx - q.qsx2 * gamma * (1.0 + q.ppmx1 * dpi)
            + q.qsx3 * fyn
            + q.qsx4
                * (q.qsx5 * (q.qsx6 * fzn).powi(2).atan()).cos()
                * (q.qsx7 * gamma + q.qsx8 * (q.qsx9 * fyn).atan()).sin()
            + q.qsx10 * (q.qsx11 * fzn).atan() * gamma)
        + R0 * s.lmx * (fy * (q.qsx13 + q.qsx14 * gamma.abs()) - fz * q.qsx12 * gamma * gamma.abs())
}
