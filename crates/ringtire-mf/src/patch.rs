//! Contact-patch half-length a and half-width b: MF 6.1/6.2 [B2010 eqs. (9), (10)];
//! MF 5.2 from Q_A1, Q_A2 (MF-Tyre 5.2 manual) with MFeval's regression defaults;
//! the load is capped where the approximate loaded radius reaches the bottoming point
//! (MFeval `calculateContactPatch`).
#![allow(non_snake_case)]

use crate::params::{Coefficients, MfVersion};
use crate::radii::cz_pressure;

/// (a, b) [m] at load `fz` [N] and pressure change `dpi`.
#[inline]
pub(crate) fn half_length_width(
    c: &Coefficients,
    version: MfVersion,
    fz: f64,
    dpi: f64,
) -> (f64, f64) {
    let (d, v, p) = (&c.dimension, &c.vertical, &c.contact_patch);
    let (R0, w, Fz0) = (d.unloaded_radius, d.width, v.fnomin);
    let ncz = cz_pressure(c, dpi);
    let bottom = c.bottom_radius();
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
                w * (p.q_rb2 * n + p.q_rb1 * cube_root(n)),
            )
        }
    }
}

/// Bit pattern added to a third of x's to guess ∛x within 3.2 % (the exponent divided by
/// three, the mantissa's error balanced).
const CBRT_GUESS: u64 = 0x2A9F_7893_782D_A1CE;

/// ∛x: the guess from x's bits, two steps of Halley's iteration y·(y³ + 2x)/(2y³ + x)
/// (error 3.2 % → 2.1e-5 → 6.2e-15) and one of Newton's, about 25 instructions with three
/// divisions where `f64::cbrt` takes some 150: within 0.73 ulp of ∛x (1 ulp of `f64::cbrt`,
/// tested). Outside [1e-300, 1e300] (0, subnormal, ∞, NaN, where y³ could overflow)
/// `f64::cbrt`.
#[inline]
fn cube_root(x: f64) -> f64 {
    if !(1e-300..=1e300).contains(&x) {
        return x.cbrt();
    }
    let mut y = f64::from_bits(x.to_bits() / 3 + CBRT_GUESS);
    for _ in 0..2 {
        let y3 = y * y * y;
        y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
    }
    y - (y - x / (y * y)) * (1.0 / 3.0)
}

#[cfg(test)]
mod tests {
    use super::cube_root;

    /// Within 1 ulp of `f64::cbrt` from 1e-300 to 1e300 and on the contact patch's range
    /// (Fz/(Cz·R0) up to 1), equal to it outside.
    #[test]
    fn cube_root_matches_std() {
        let mut x = 1e-300;
        let mut xs = Vec::new();
        while x < 1e300 {
            xs.push(x);
            x *= 1.0007;
        }
        xs.extend((1..=100_000).map(|i| i as f64 * 1e-5));
        for x in xs {
            let (a, b) = (cube_root(x), x.cbrt());
            let ulp = f64::from_bits(b.to_bits() + 1) - b;
            assert!((a - b).abs() <= ulp, "∛{x:e}: {a:e}, not {b:e}");
        }
        for x in [0.0, -0.0, 5e-324, 1e-310, f64::INFINITY, 1e301, -8.0] {
            assert_eq!(cube_root(x).to_bits(), x.cbrt().to_bits(), "∛{x:e}");
        }
        assert!(cube_root(f64::NAN).is_nan());
    }
}
