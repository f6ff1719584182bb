//! Rolling-resistance moment My [B2010 (A48)] (MFeval: the book's 4.E70 has the wrong
//! sign and uses Fz for Fz0), the MF 5.2 form, and MFeval's low-speed and reverse rules.
#![allow(non_snake_case)]

use std::f64::consts::FRAC_PI_2;

use crate::conditions::Conditions;
use crate::params::{Coefficients, MfVersion};
use crate::scaled::Scaled;

/// My [N m]: negative when rolling forward (ISO-W).
/// Load, slip and speed enter unlimited; inclination and pressure limited (MFeval).
pub(crate) fn my(c: &Coefficients, f: &Scaled, version: MfVersion, s: &Conditions, fx: f64) -> f64 {
    let (fz_u, kappa_u, vx, gamma, p) = (s.fz_u, s.kappa_u, s.vx, s.gamma, s.p);
    let r = &c.rolling;
    let R0 = c.dimension.unloaded_radius;
    let Fz0 = c.vertical.fnomin;
    let vxlow = c.model.vxlow;
    let fzmin = c.load_range.fzmin;
    if vx == 0.0 {
        return 0.0; // MFeval: zero speed check
    }
    // MFeval, "empirically discovered": below FZMIN the load enters as Fz·(Fz/FZMIN).
    let fz = if fz_u < fzmin {
        fz_u * (fz_u / fzmin)
    } else {
        fz_u
    };
    let vn = vx * f.inv_longvl;
    let fzn = fz * f.inv_fnomin;
    let base = r.qsy1 + r.qsy2 * (fx * f.inv_fnomin) + r.qsy3 * vn.abs() + r.qsy4 * vn.powi(4);
    let mut my = if version == MfVersion::Mf52 {
        -R0 * fz * c.scaling.lmy * base // MF-Tyre 5.2 manual (via MFeval)
    } else {
        -R0 * Fz0
            * c.scaling.lmy
            * (base + (r.qsy5 + r.qsy6 * fzn) * gamma * gamma)
            * (pow_exp_ln(fzn, r.qsy7) * pow_unless_one(p * f.inv_nompres, r.qsy8)) // (A48)
    };
    if vx < 0.0 {
        my = -my;
    }
    // MFeval low-speed rule: near κ = −1 (wheel spinning backwards relative to Vx) My
    // fades with sin of a linear ramp and changes sign beyond it.
    let high = vxlow / vx.abs() - 1.0;
    let low = -1.0 - vxlow - high;
    if kappa_u >= low && kappa_u <= high {
        my *= (FRAC_PI_2 * (kappa_u + 1.0) / (high + 1.0)).sin();
    } else if kappa_u < low {
        my = -my;
    }
    my
}

/// x^y for x ≥ 0 as e^(y·ln x), with x^0 = 1 as `powf`: 21 instructions fewer than glibc's
/// `powf` (+0.5–1.7 % evaluations/s), within (1 + 2|y·ln x|) ulp instead of 0.5: 15 ulp at
/// worst for loads from 10⁻³ to 10 times FNOMIN with |QSY7| ≤ 1.
#[inline]
fn pow_exp_ln(x: f64, y: f64) -> f64 {
    if y == 0.0 { 1.0 } else { (y * x.ln()).exp() }
}

/// x^y, with the common x = 1 (nominal pressure) answered without `powf`.
#[inline]
fn pow_unless_one(x: f64, y: f64) -> f64 {
    if x == 1.0 { 1.0 } else { x.powf(y) }
}
