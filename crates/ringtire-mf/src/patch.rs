//! Contact-patch half-length a and half-width b: MF 6.1/6.2 [B2010 eqs. (9), (10)];
//! MF 5.2 from Q_A1, Q_A2 (MF-Tyre 5.2 manual) with MFeval's regression defaults;
//! the load is capped where the approximate loaded radius reaches the bottoming point
//! (MFeval `calculateContactPatch`).
#![allow(non_snake_case)]

use crate::params::{Coefficients, MfVersion};
use crate::radii::cz_pressure;

/// (a, b) [m] at load `fz` [N] and pressure change `dpi`.
pub(crate) fn half_length_width(
    c: &Coefficients,
    version: MfVersion,
    fz: f64,
    dpi: f64,
) -> (f64, f64) {
    let (d, v, p) = (&c.dimension, &c.vertical, &c.contact_patch);
    let (R0, w, Fz0) = (d.unloaded_radius, d.width, v.fnomin);
    let ncz = cz_pressure(c, dpi);
    let bottom = d.rim_radius + v.bottom_offst;
    let fz = if R0 - fz / ncz < bottom {
        (R0 - bottom) * ncz
    } else {
        fz.max(0.0)
    };
    match version {
        MfVersion::Mf52 => {
            let (mut qa1, mut qa2) = (v.q_a1, v.q_a2);
            if qa1 == 0.0 && qa2 == 0.0 {
                let y = (R0 * v.vertical_stiffness / Fz0).log10();
                qa1 = -0.0388 * y.powi(3) + 0.2509 * y * y - 0.6283 * y + 0.6279;
                qa2 = 1.693 * qa1 * qa1;
            }
            (R0 * (qa2 * fz / Fz0 + qa1 * (fz / Fz0).sqrt()), w / 2.0)
        }
        _ => {
            let n = fz / (ncz * R0);
            (
                R0 * (p.q_ra2 * n + p.q_ra1 * n.sqrt()),
                w * (p.q_rb2 * n + p.q_rb1 * n.cbrt()),
            )
        }
    }
}
