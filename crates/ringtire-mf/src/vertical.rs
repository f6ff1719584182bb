//! The vertical model: load from deflection and deflection (loaded radius) from load.
//! MF 5.2/6.1: [P2012 (A3.3)] with [B2010 (4)]; explicit in the deflection.
//! MF 6.2: the TNO MF-Tyre/MF-Swift 6.2 equation manual form with camber deflection
//! (Q_CAM1–3), the camber–Fy term (Q_FYS1–3, Q_FCY2), as MFeval `calculateFz62`; solved
//! for the loaded radius by the secant method. Bottoming (BOTTOM_OFFST, BOTTOM_STIFF)
//! adds a linear spring once the loaded radius reaches RIM_RADIUS + BOTTOM_OFFST.
#![allow(non_snake_case)]

use crate::params::{Coefficients, MfVersion};

/// Conditions of the vertical model besides the load or deflection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VerticalState {
    /// Inclination γ [rad].
    pub gamma: f64,
    /// Wheel spin Ω [rad/s] (speed stiffening, centrifugal growth).
    pub omega: f64,
    /// Inflation pressure [Pa].
    pub p: f64,
    /// Longitudinal force Fx [N] (ISO-W).
    pub fx: f64,
    /// Lateral force Fy [N] (ISO-W).
    pub fy: f64,
}

impl VerticalState {
    /// Upright, not spinning, no horizontal force, at pressure `p` [Pa].
    pub fn at_rest(p: f64) -> Self {
        Self {
            gamma: 0.0,
            omega: 0.0,
            p,
            fx: 0.0,
            fy: 0.0,
        }
    }
}

/// Q_FZ1 from the vertical stiffness at nominal load [B2010 (4)] (MFeval always derives it).
#[inline]
pub(crate) fn q_fz1(c: &Coefficients) -> f64 {
    let (R0, v) = (c.dimension.unloaded_radius, &c.vertical);
    ((v.vertical_stiffness * R0 / v.fnomin).powi(2) - 4.0 * v.q_fz2).sqrt()
}

/// Speed, force and pressure factor of MF 5.2/6.1 [P2012 (A3.3)].
fn factor61(c: &Coefficients, st: &VerticalState, dpi: f64) -> f64 {
    let (R0, v) = (c.dimension.unloaded_radius, &c.vertical);
    let Fz0 = v.fnomin;
    (1.0 + v.q_v2 * (R0 / c.model.longvl) * st.omega.abs()
        - (v.q_fcx * st.fx / Fz0).powi(2)
        - (v.q_fcy * st.fy / Fz0).powi(2))
        * (1.0 + v.pfz1 * dpi)
}

/// MF 6.2 load at loaded radius `rl` and free radius `r_omega`; returns (Fz, ρz) without bottoming.
fn fz62(c: &Coefficients, st: &VerticalState, dpi: f64, rl: f64, r_omega: f64) -> (f64, f64) {
    let (R0, v, d) = (c.dimension.unloaded_radius, &c.vertical, &c.dimension);
    let Fz0 = v.fnomin;
    let g = st.gamma;
    let q = rl / r_omega;
    let Sfyg = (v.q_fys1 + v.q_fys2 * q + v.q_fys3 * q * q) * g;
    let rho_zfr = (r_omega - rl).max(0.0);
    let rtw = (1.075 - 0.5 * d.aspect_ratio) * d.width; // reference tread width
    let num = (v.q_cam1 * rl + v.q_cam2 * rl * rl) * g;
    let den = (v.q_cam1 * r_omega + v.q_cam2 * r_omega * r_omega) * g;
    let mut rho_zg =
        (num * num) * (rtw / 8.0) * g.tan().abs() / (den * den) - v.q_cam3 * rho_zfr * g.abs();
    if rho_zg.is_nan() {
        rho_zg = 0.0; // MFeval: 0/0 at γ = 0
    }
    let rho_z = (rho_zfr + rho_zg).max(1e-12);
    let fcorr = (1.0 + v.q_v2 * (R0 / c.model.longvl) * st.omega.abs()
        - (v.q_fcx * st.fx / Fz0).powi(2)
        - ((rho_z / R0).powf(v.q_fcy2) * v.q_fcy * (st.fy - Sfyg) / Fz0).powi(2))
        * (1.0 + v.pfz1 * dpi);
    let x = rho_z / R0;
    (fcorr * (q_fz1(c) * x + v.q_fz2 * x * x) * Fz0, rho_z)
}

/// Deflection ρ = R_Ω − Rl at which the 5.2/6.1 law gives `fz` (no bottoming).
fn deflection61(c: &Coefficients, st: &VerticalState, dpi: f64, fz: f64) -> f64 {
    let (R0, v) = (c.dimension.unloaded_radius, &c.vertical);
    let ext = factor61(c, st, dpi) * v.fnomin;
    let (A, B) = (v.q_fz2, q_fz1(c));
    let x = if A == 0.0 {
        fz / (ext * B)
    } else {
        (-B + (B * B + 4.0 * A * fz / ext).sqrt()) / (2.0 * A)
    };
    (x * R0).max(0.0)
}

/// Bottoming spring force at loaded radius `rl` [N].
#[inline]
fn bottoming(c: &Coefficients, rl: f64) -> f64 {
    let pen = c.dimension.rim_radius + c.vertical.bottom_offst - rl;
    if pen > 0.0 {
        c.vertical.bottom_stiff * pen
    } else {
        0.0
    }
}

/// Vertical load [N] at loaded radius `rl` [m] (distance from wheel centre to the
/// effective road plane), free radius `r_omega`, including bottoming.
pub(crate) fn load(
    c: &Coefficients,
    version: MfVersion,
    st: &VerticalState,
    dpi: f64,
    rl: f64,
    r_omega: f64,
) -> f64 {
    let fz = match version {
        MfVersion::Mf62 => {
            if rl >= r_omega {
                0.0
            } else {
                fz62(c, st, dpi, rl, r_omega).0
            }
        }
        _ => {
            let x = ((r_omega - rl) / c.dimension.unloaded_radius).max(0.0);
            factor61(c, st, dpi) * (q_fz1(c) * x + c.vertical.q_fz2 * x * x) * c.vertical.fnomin
        }
    };
    fz.max(0.0) + bottoming(c, rl)
}

/// Loaded radius and deflection (Rl, ρ) [m] at load `fz` (MFeval `calculateRhoRl`).
/// MF 6.2 solves the load law by MFeval's secant iteration.
pub(crate) fn loaded_radius(
    c: &Coefficients,
    version: MfVersion,
    st: &VerticalState,
    dpi: f64,
    fz: f64,
    r_omega: f64,
) -> (f64, f64) {
    match version {
        MfVersion::Mf62 => {
            // MFeval's secant variant (`solve_secant`) on the 6.2 law without bottoming:
            // start at 0.95 R0 and R0, keep the better of the last two points, stop at
            // |ΔFz| ≤ 1e-6·FNOMIN or after 18 steps. The law can have several roots at large
            // |Fx|, |Fy| (Q_FCY2 < 0); this picks MFeval's.
            let R0 = c.dimension.unloaded_radius;
            let tol = c.vertical.fnomin * 1e-6;
            let f = |rl: f64| fz62(c, st, dpi, rl, r_omega).0 - fz;
            let (mut x0, mut x1) = (0.95 * R0, R0);
            let (mut y0, mut y1) = (f(x0), f(x1));
            let mut x = x1;
            let mut converged = false;
            for _ in 3..=20 {
                x = x1 - (x1 - x0) / (y1 - y0) * y1;
                let y = f(x);
                if y.abs() <= tol {
                    converged = true;
                    break;
                }
                if y1.abs() < y0.abs() {
                    x0 = x1;
                    y0 = y1;
                }
                x1 = x;
                y1 = y;
            }
            if !converged
                || !x.is_finite()
                || x <= 0.0
                || x < c.dimension.rim_radius + c.vertical.bottom_offst
            {
                // DEVIATION: where MFeval's secant fails (it returns ±Inf, e.g. at loads far
                // below FZMIN) or the tyre bottoms, bisect the physical law with bottoming.
                let rl = bisect_load(c, version, st, dpi, fz, r_omega);
                return (rl, (r_omega - rl).max(1e-12));
            }
            (x, fz62(c, st, dpi, x, r_omega).1)
        }
        _ => {
            let rho = deflection61(c, st, dpi, fz);
            let rl = (r_omega - rho).max(0.0);
            if rl < c.dimension.rim_radius + c.vertical.bottom_offst {
                let rl = bisect_load(c, version, st, dpi, fz, r_omega);
                return (rl, r_omega - rl);
            }
            (rl, rho)
        }
    }
}

/// The loaded radius where [`load`] (with bottoming) equals `fz`, by bisection on [0, R_Ω].
fn bisect_load(
    c: &Coefficients,
    version: MfVersion,
    st: &VerticalState,
    dpi: f64,
    fz: f64,
    r_omega: f64,
) -> f64 {
    let (mut lo, mut hi) = (0.0, r_omega);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if load(c, version, st, dpi, mid, r_omega) > fz {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}
