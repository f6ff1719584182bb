//! The vertical model: load from deflection and deflection (loaded radius) from load.
//! MF 5.2/6.1: [P2012 (A3.3)] with [B2010 (4)]; explicit in the deflection.
//! MF 6.2: the TNO MF-Tyre/MF-Swift 6.2 equation manual form with camber deflection
//! (Q_CAM1–3), the camber–Fy term (Q_FYS1–3, Q_FCY2), as MFeval `calculateFz62`; solved
//! for the loaded radius by the secant method. Bottoming (BOTTOM_OFFST, BOTTOM_STIFF)
//! adds a linear spring once the loaded radius reaches RIM_RADIUS + BOTTOM_OFFST.
#![allow(non_snake_case)]

use crate::params::{Coefficients, MfVersion};
use crate::scaled::Scaled;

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

/// Speed, force and pressure factor of MF 5.2/6.1 [P2012 (A3.3)].
fn factor61(c: &Coefficients, k: &Scaled, st: &VerticalState, dpi: f64) -> f64 {
    let v = &c.vertical;
    let Fz0 = v.fnomin;
    (1.0 + k.q_v2_r0_v0 * st.omega.abs()
        - (v.q_fcx * st.fx / Fz0).powi(2)
        - (v.q_fcy * st.fy / Fz0).powi(2))
        * (1.0 + v.pfz1 * dpi)
}

/// MF 6.2 load at loaded radius `rl` and free radius `r_omega`; returns (Fz, ρz) without bottoming.
fn fz62(
    c: &Coefficients,
    k: &Scaled,
    st: &VerticalState,
    dpi: f64,
    rl: f64,
    r_omega: f64,
) -> (f64, f64) {
    let (R0, v) = (c.dimension.unloaded_radius, &c.vertical);
    let Fz0 = v.fnomin;
    let g = st.gamma;
    let q = rl / r_omega;
    let Sfyg = (v.q_fys1 + v.q_fys2 * q + v.q_fys3 * q * q) * g;
    let rho_zfr = (r_omega - rl).max(0.0);
    // Upright, the camber deflection is MFeval's 0/0 → 0 for every rl and R_Ω: no tan.
    let rho_zg = if g == 0.0 {
        0.0
    } else {
        let num = (v.q_cam1 * rl + v.q_cam2 * rl * rl) * g;
        let den = (v.q_cam1 * r_omega + v.q_cam2 * r_omega * r_omega) * g;
        let rho_zg =
            (num * num) * k.rtw_8 * g.tan().abs() / (den * den) - v.q_cam3 * rho_zfr * g.abs();
        if rho_zg.is_nan() { 0.0 } else { rho_zg }
    };
    let rho_z = (rho_zfr + rho_zg).max(1e-12);
    // The lateral term is an exact 0 when Q_FCY or Fy − SFyγ is: its power is then skipped
    // (DEVIATION from the literal product only where (ρz/R0)^Q_FCY2 overflows: 0, not NaN).
    let lateral = if v.q_fcy == 0.0 || st.fy - Sfyg == 0.0 {
        0.0
    } else {
        ((rho_z / R0).powf(v.q_fcy2) * v.q_fcy * (st.fy - Sfyg) / Fz0).powi(2)
    };
    let fcorr = (1.0 + k.q_v2_r0_v0 * st.omega.abs() - (v.q_fcx * st.fx / Fz0).powi(2) - lateral)
        * (1.0 + v.pfz1 * dpi);
    let x = rho_z / R0;
    (fcorr * (k.q_fz1 * x + v.q_fz2 * x * x) * Fz0, rho_z)
}

/// Deflection ρ = R_Ω − Rl at which the 5.2/6.1 law gives `fz` (no bottoming).
fn deflection61(c: &Coefficients, k: &Scaled, st: &VerticalState, dpi: f64, fz: f64) -> f64 {
    let (R0, v) = (c.dimension.unloaded_radius, &c.vertical);
    let ext = factor61(c, k, st, dpi) * v.fnomin;
    let (A, B) = (v.q_fz2, k.q_fz1);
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
    let pen = c.bottom_radius() - rl;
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
    k: &Scaled,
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
                fz62(c, k, st, dpi, rl, r_omega).0
            }
        }
        _ => {
            let x = ((r_omega - rl) / c.dimension.unloaded_radius).max(0.0);
            factor61(c, k, st, dpi) * (k.q_fz1 * x + c.vertical.q_fz2 * x * x) * c.vertical.fnomin
        }
    };
    fz.max(0.0) + bottoming(c, rl)
}

/// Loaded radius and deflection (Rl, ρ) [m] at load `fz` (MFeval `calculateRhoRl`).
/// MF 6.2 solves the load law by MFeval's secant iteration.
pub(crate) fn loaded_radius(
    c: &Coefficients,
    k: &Scaled,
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
            let f = |rl: f64| fz62(c, k, st, dpi, rl, r_omega).0 - fz;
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
            if !converged || !x.is_finite() || x <= 0.0 || x < c.bottom_radius() {
                // DEVIATION: where MFeval's secant fails (it returns ±Inf, e.g. at loads far
                // below FZMIN) or the tyre bottoms, bisect the physical law with bottoming.
                let rl = bisect_load(c, k, version, st, dpi, fz, r_omega);
                return (rl, (r_omega - rl).max(1e-12));
            }
            (x, fz62(c, k, st, dpi, x, r_omega).1)
        }
        _ => {
            let rho = deflection61(c, k, st, dpi, fz);
            let rl = (r_omega - rho).max(0.0);
            if rl < c.bottom_radius() {
                let rl = bisect_load(c, k, version, st, dpi, fz, r_omega);
                return (rl, r_omega - rl);
            }
            (rl, rho)
        }
    }
}

/// The loaded radius where [`load`] (with bottoming) equals `fz`, by bisection on [0, R_Ω].
fn bisect_load(
    c: &Coefficients,
    k: &Scaled,
    version: MfVersion,
    st: &VerticalState,
    dpi: f64,
    fz: f64,
    r_omega: f64,
) -> f64 {
    let (mut lo, mut hi) = (0.0, r_omega);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if load(c, k, version, st, dpi, mid, r_omega) > fz {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use crate::{MagicFormula, VerticalState};

    fn tyre() -> MagicFormula {
        let text = include_str!("../../../data/tir/TNO_car205_60R15.tir");
        MagicFormula::from_tir_str(text, "TNO_car205_60R15.tir").unwrap()
    }

    /// The upright shortcut (no camber deflection at γ = 0) is the limit of the law as
    /// γ → 0, and the skipped lateral term is the limit as Fy → SFyγ (MF 6.2 file).
    #[test]
    fn exact_zero_shortcuts_are_limits() {
        let t = tyre();
        for rho in [0.002, 0.01, 0.02, 0.04] {
            let st = |gamma: f64, fy: f64| VerticalState {
                gamma,
                omega: 60.0,
                p: 2.0e5,
                fx: 300.0,
                fy,
            };
            let upright = t.vertical_load(rho, &st(0.0, 500.0));
            let near = t.vertical_load(rho, &st(1e-9, 500.0));
            assert!(upright > 0.0);
            assert!(
                (near - upright).abs() <= 1e-6 * upright,
                "ρ {rho}: {near} vs {upright}"
            );
            // Fy = 0 at γ = 0: SFyγ = 0 and the term vanishes; Fy = ±1e-9 N approaches it.
            let zero = t.vertical_load(rho, &st(0.0, 0.0));
            for fy in [1e-9, -1e-9] {
                let near = t.vertical_load(rho, &st(0.0, fy));
                assert!(
                    (near - zero).abs() <= 1e-12 * zero,
                    "ρ {rho}: {near} vs {zero}"
                );
            }
        }
    }

    /// The load at a loaded radius with the caller's R_Ω is the load at the deflection
    /// R_Ω − Rl, bit for bit where Rl ≥ R_Ω/2 (Sterbenz).
    #[test]
    fn caller_free_radius_is_the_same_number() {
        let t = tyre();
        let st = VerticalState {
            gamma: -0.02,
            omega: 70.0,
            p: 2.2e5,
            fx: 0.0,
            fy: 0.0,
        };
        let r_omega = t.free_radius(st.omega);
        for i in 0..=1000 {
            let rl = r_omega * (0.5 + 0.5 * i as f64 / 1000.0);
            let a = t.vertical_load_at_radius(rl, r_omega, &st);
            let b = t.vertical_load(r_omega - rl, &st);
            assert_eq!(a.to_bits(), b.to_bits(), "rl {rl}");
        }
    }
}
