//! The super-ellipse cam: its lower contour and its horizontal reach
//! (seed "Enveloping Model", Eq. 2; Schmeitz 2004 ch. 3).

/// Height of the cam's lower contour above its lowest point at horizontal distance `x`
/// from it [m] (seed Eq. 2 solved for z, measured from the bottom of the cam):
/// `z_low(x) = b_e·[1 − (1 − |x/a_e|^c_e)^(1/c_e)]` for |x| ≤ a_e, and b_e beyond.
///
/// `a_e`, `b_e` [m] are the semi-axes, `c_e` [-] the super-ellipse order.
pub fn contour_height(x: f64, a_e: f64, b_e: f64, c_e: f64) -> f64 {
    let u = (x.abs() / a_e).min(1.0);
    b_e * (1.0 - (1.0 - u.powf(c_e)).powf(1.0 / c_e)) // seed Eq. (2)
}

/// Horizontal distance from the cam's lowest point at which its contour has risen by
/// `height` [m]: the inverse of [`contour_height`],
/// `x_c(H) = a_e·[1 − (1 − H/b_e)^c_e]^(1/c_e)` (a_e when H ≥ b_e).
///
/// A cam starts to climb a sharp step of height H at x_c(H) before its edge; with
/// H = ELLIPS_MAX_STEP it is the cam's reach, the half-width of the road window it
/// searches (literature.md §5.2).
pub fn contour_reach(height: f64, a_e: f64, b_e: f64, c_e: f64) -> f64 {
    let v = (height / b_e).clamp(0.0, 1.0);
    a_e * (1.0 - (1.0 - v).powf(c_e)).powf(1.0 / c_e)
}

#[cfg(test)]
mod tests {
    use super::*;

    // TNO_car205_60R15.tir: R0 0.3135, ELLIPS_LENGTH 1.4634, ELLIPS_HEIGHT 0.9551,
    // ELLIPS_ORDER 1.5257 (literature.md §5.1).
    const A: f64 = 1.4634 * 0.3135;
    const B: f64 = 0.9551 * 0.3135;
    const C: f64 = 1.5257;

    #[test]
    fn contour_lies_on_the_super_ellipse() {
        // (x/a)^c + (z/b)^c = 1 with z measured from the centre: z = b − z_low.
        for i in 0..=20 {
            let x = A * i as f64 / 20.0;
            let zc = B - contour_height(x, A, B, C);
            let lhs = (x / A).powf(C) + (zc / B).powf(C);
            assert!((lhs - 1.0).abs() < 1e-12, "x = {x}: {lhs}");
        }
    }

    #[test]
    fn reach_inverts_the_contour() {
        for h in [0.001, 0.005, 0.01, 0.025, 0.1] {
            let x = contour_reach(h, A, B, C);
            assert!((contour_height(x, A, B, C) - h).abs() < 1e-12);
        }
    }

    #[test]
    fn reach_matches_the_literature_table() {
        // literature.md §5.2: x_c = 0.041, 0.065, 0.084, 0.102, 0.117 m for 5..25 mm.
        for (h, x) in [
            (0.005, 0.041),
            (0.01, 0.065),
            (0.015, 0.084),
            (0.02, 0.102),
            (0.025, 0.117),
        ] {
            assert!((contour_reach(h, A, B, C) - x).abs() < 0.0006, "H = {h}");
        }
    }
}
