//! Free and effective rolling radius [B2010 eqs. (1), (5), (7)] and MFeval's estimate of
//! the spin rate when it is not given (`calculateRe`).
#![allow(non_snake_case)]

use crate::params::Coefficients;

/// Free radius of the spinning tyre R_Ω = R0 (Q_RE0 + Q_V1 (Ω R0 / V0)²) [m] [B2010 (1)].
#[inline]
pub(crate) fn free_radius(c: &Coefficients, omega: f64) -> f64 {
    let R0 = c.dimension.unloaded_radius;
    let w = omega * R0 / c.model.longvl;
    R0 * (c.vertical.q_re0 + c.vertical.q_v1 * w * w)
}

/// Vertical stiffness at pressure change `dpi`: Cz = Cz0 (1 + PFZ1 dpi) [N/m] [B2010 (5)].
#[inline]
pub(crate) fn cz_pressure(c: &Coefficients, dpi: f64) -> f64 {
    c.vertical.vertical_stiffness * (1.0 + c.vertical.pfz1 * dpi)
}

/// Effective rolling radius Re at load `fz` [N] of the tyre with free radius `r_omega`
/// [m] (from the spin, [`free_radius`]) [B2010 (7)].
#[inline]
pub(crate) fn effective_radius(c: &Coefficients, fz: f64, r_omega: f64, dpi: f64) -> f64 {
    let v = &c.vertical;
    let Fz0 = v.fnomin;
    r_omega
        - (Fz0 / cz_pressure(c, dpi)) * (v.dreff * (v.breff * fz / Fz0).atan() + v.freff * fz / Fz0)
}

/// Spin rate and effective radius from Vx and κ when Ω is not measured: the fixed point
/// Ω = Vx (1 + κ)/Re(Ω) [P2012 (2.5)], started at Re = 0.965 R0 as MFeval does.
pub(crate) fn omega_estimate(
    c: &Coefficients,
    fz: f64,
    kappa: f64,
    vx: f64,
    dpi: f64,
) -> (f64, f64) {
    let mut re = 0.965 * c.dimension.unloaded_radius;
    let mut omega = 0.0;
    for _ in 0..100 {
        omega = (kappa * vx + vx) / re;
        let next = effective_radius(c, fz, free_radius(c, omega), dpi);
        let done = (next - re).abs() <= 1e-12;
        re = next;
        if done {
            break;
        }
    }
    (omega, re)
}
