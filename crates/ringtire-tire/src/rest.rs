//! The wheel-centre height at which a tire at rest carries a given load.

/// Step of the downward search [m], small against any tire's deflection under load.
const SEARCH_STEP: f64 = 0.005;

/// Halvings of the bracket: the step to below 1e-18 m.
const BISECTIONS: usize = 60;

/// The largest wheel-centre height h in [0, `top`] [m] above the road at which
/// `load_at(h)` [N] reaches `load`: stepped down from `top` in 5 mm steps to the first
/// height that carries it, then bisected. The search comes from above because that first
/// height is the tire's equilibrium; far below it, with the rim through the road, a
/// tire's static state need not mean anything (nor its load rise). `None` when no height
/// down to 0 carries the load.
pub fn rest_height(load_at: impl Fn(f64) -> f64, load: f64, top: f64) -> Option<f64> {
    let mut hi = top;
    let mut lo = loop {
        let h = (hi - SEARCH_STEP).max(0.0);
        if load_at(h) >= load {
            break h;
        }
        if h == 0.0 {
            return None;
        }
        hi = h;
    };
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (lo + hi);
        if load_at(mid) >= load {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A load that rises below 0.3 m and collapses below 0.1 m (as a static state with the
    /// rim through the road may): the equilibrium above the collapse is found.
    #[test]
    fn the_equilibrium_above_a_collapse_is_found() {
        let load = |h: f64| {
            if h < 0.1 {
                0.0
            } else {
                (0.3 - h).max(0.0) * 2e5
            }
        };
        let h = rest_height(load, 4000.0, 2.0).unwrap();
        assert!((h - 0.28).abs() < 1e-12, "{h}");
        assert_eq!(rest_height(load, 1e6, 2.0), None);
    }
}
