//! One-dimensional lookup tables with monotone piecewise-cubic (PCHIP) interpolation.
//!
//! Springs, dampers, bump stops, K&C curves and the steering rack map are tables. PCHIP
//! (Fritsch & Carlson, SIAM J. Numer. Anal. 17(2), 1980) keeps the curve C¹ and never
//! overshoots the data, so a damper table gives a smooth force through zero velocity and
//! a monotone spring table stays monotone. Outside the table the end slope continues
//! linearly (documented border rule, no clamping surprises).

use crate::error::VehicleError;

/// A table y(x) with strictly increasing x, PCHIP between the points, linear outside.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    x: Vec<f64>,
    /// Per interval i, [x_i, y_i, c₁, c₂, c₃] of the cubic y = y_i + d (c₁ + d (c₂ + d c₃))
    /// in d = x − x_i: the Hermite form expanded once at construction, with its node, so
    /// that a lookup reads one record.
    piece: Vec<[f64; 5]>,
    /// [x, y, dy/dx] at the first and the last point (the linear continuations).
    ends: [[f64; 3]; 2],
    /// 1 / spacing when the points are equally spaced (O(1) interval index), else 0.
    inv_spacing: f64,
}
impl Table {
    /// Build a table; `name` is the file key reported when the data are wrong.
    pub fn new(name: &str, x: Vec<f64>, y: Vec<f64>) -> Result<Self, VehicleError> {
        Self::build(name, x, y, false)
    }

    /// A table with straight lines between the points (time schedules of inputs),
    /// held constant outside.
    pub fn new_linear(name: &str, x: Vec<f64>, y: Vec<f64>) -> Result<Self, VehicleError> {
        Self::build(name, x, y, true)
    }

    /// Check the data and build the PCHIP table, or the `linear` one (held constant
    /// outside: zero end slopes).
    fn build(name: &str, x: Vec<f64>, y: Vec<f64>, linear: bool) -> Result<Self, VehicleError> {
        let bad = |reason: &str| VehicleError::BadTable {
            key: name.to_string(),
            reason: reason.to_string(),
        };
        if x.len() != y.len() {
            return Err(bad("x and y have different lengths"));
        }
        if x.len() < 2 {
            return Err(bad("needs at least two points"));
        }
        if x.iter().chain(&y).any(|v| !v.is_finite()) {
            return Err(bad("contains a non-finite value"));
        }
        if x.windows(2).any(|w| w[1] <= w[0]) {
            return Err(bad("x must be strictly increasing"));
        }
        let slope = node_slopes(&x, &y, linear);
        let n = x.len();
        let piece = (0..n - 1)
            .map(|i| {
                let (xi, yi) = (x[i], y[i]);
                let h = x[i + 1] - xi;
                let secant = (y[i + 1] - yi) / h;
                if linear {
                    return [xi, yi, secant, 0.0, 0.0];
                }
                // Cubic Hermite on [x_i, x_i + h] with end slopes m₀, m₁ in powers of d.
                let (m0, m1) = (slope[i], slope[i + 1]);
                [
                    xi,
                    yi,
                    m0,
                    (3.0 * secant - 2.0 * m0 - m1) / h,
                    (m0 + m1 - 2.0 * secant) / (h * h),
                ]
            })
            .collect();
        let ends = [[x[0], y[0], slope[0]], [x[n - 1], y[n - 1], slope[n - 1]]];
        let spacing = (x[n - 1] - x[0]) / (n - 1) as f64;
        let uniform = x
            .windows(2)
            .all(|w| ((w[1] - w[0]) - spacing).abs() <= 1e-9 * spacing);
        Ok(Self {
            x,
            piece,
            ends,
            inv_spacing: if uniform { 1.0 / spacing } else { 0.0 },
        })
    }

    /// The interval i with x_i ≤ x < x_{i+1}, for x strictly inside the table.
    fn interval(&self, x: f64) -> usize {
        let last = self.piece.len() - 1;
        if self.inv_spacing > 0.0 {
            // Equal spacing: the index from the position, corrected by one for rounding.
            let mut i = (((x - self.ends[0][0]) * self.inv_spacing) as usize).min(last);
            if x < self.piece[i][0] {
                i -= 1;
            } else if i < last && x >= self.piece[i + 1][0] {
                i += 1;
            }
            i
        } else {
            self.x.partition_point(|v| *v <= x) - 1
        }
    }

    /// A table scaled in x and y (unit conversion at the file boundary).
    pub fn scaled(
        name: &str,
        x: &[f64],
        x_scale: f64,
        y: &[f64],
        y_scale: f64,
    ) -> Result<Self, VehicleError> {
        Self::new(
            name,
            x.iter().map(|v| v * x_scale).collect(),
            y.iter().map(|v| v * y_scale).collect(),
        )
    }

    /// Value and slope (y, dy/dx) at `x`.
    #[inline(always)]
    pub fn eval(&self, x: f64) -> (f64, f64) {
        let [lo, hi] = self.ends;
        // below the data, or NaN (which stays NaN in the value)
        if x <= lo[0] || x.is_nan() {
            return (lo[1] + lo[2] * (x - lo[0]), lo[2]);
        }
        if x >= hi[0] {
            return (hi[1] + hi[2] * (x - hi[0]), hi[2]);
        }
        self.cubic(self.interval(x), x)
    }

    /// Value and slope at `x` of interval `i`'s cubic.
    #[inline]
    fn cubic(&self, i: usize, x: f64) -> (f64, f64) {
        let [xi, yi, c1, c2, c3] = self.piece[i];
        let d = x - xi;
        (
            yi + d * (c1 + d * (c2 + d * c3)),
            c1 + d * (2.0 * c2 + 3.0 * d * c3),
        )
    }

    /// True when `other` has the same points x.
    pub(crate) fn same_points(&self, other: &Table) -> bool {
        self.x == other.x
    }

    /// Value and slope at `x` of each of `tables`, which must have the same points
    /// ([`Self::same_points`]): the interval is found once, the numbers are those of
    /// [`Self::eval`].
    pub(crate) fn eval_shared<const N: usize>(tables: &[Table; N], x: f64) -> [(f64, f64); N] {
        let first = &tables[0];
        let [lo, hi] = first.ends;
        if !(x > lo[0] && x < hi[0]) {
            return std::array::from_fn(|k| tables[k].eval(x));
        }
        let i = first.interval(x);
        std::array::from_fn(|k| tables[k].cubic(i, x))
    }

    /// Value at `x`.
    #[inline]
    pub fn value(&self, x: f64) -> f64 {
        self.eval(x).0
    }

    /// The x range covered by the data.
    pub fn domain(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }
}

/// Node slopes dy/dx: the Fritsch–Carlson rule (PCHIP), or for a `linear` table the
/// same inside with zero end slopes (held constant outside).
fn node_slopes(x: &[f64], y: &[f64], linear: bool) -> Vec<f64> {
    let n = x.len();
    let secant: Vec<f64> = (0..n - 1)
        .map(|i| (y[i + 1] - y[i]) / (x[i + 1] - x[i]))
        .collect();
    let mut slope = vec![0.0; n];
    slope[0] = secant[0];
    slope[n - 1] = secant[n - 2];
    for i in 1..n - 1 {
        let (d0, d1) = (secant[i - 1], secant[i]);
        slope[i] = if d0 * d1 <= 0.0 {
            0.0
        } else {
            // Weighted harmonic mean [Fritsch & Carlson 1980; Fritsch & Butland 1984].
            let (h0, h1) = (x[i] - x[i - 1], x[i + 1] - x[i]);
            let (w0, w1) = (2.0 * h1 + h0, h1 + 2.0 * h0);
            (w0 + w1) / (w0 / d0 + w1 / d1)
        };
    }
    if linear {
        slope[0] = 0.0;
        slope[n - 1] = 0.0;
    }
    slope
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_straight_line_exactly_and_extrapolates_linearly() {
        let t = Table::new("line", vec![-1.0, 0.0, 2.0, 3.0], vec![-2.0, 0.0, 4.0, 6.0]).unwrap();
        for x in [-3.0, -0.5, 0.0, 1.3, 2.9, 5.0] {
            let (y, dy) = t.eval(x);
            assert!(
                (y - 2.0 * x).abs() < 1e-12 && (dy - 2.0).abs() < 1e-12,
                "x {x}"
            );
        }
    }

    #[test]
    fn nan_gives_a_nan_value_not_a_panic() {
        // equally spaced (the indexed lookup) and unequally spaced (the search)
        for x in [vec![0.0, 1.0, 2.0, 3.0], vec![0.0, 0.5, 2.0, 3.0]] {
            let t = Table::new("t", x, vec![0.0, 1.0, 4.0, 9.0]).unwrap();
            assert!(t.value(f64::NAN).is_nan());
            let [(y, _)] = Table::eval_shared(&[t], f64::NAN);
            assert!(y.is_nan());
        }
    }

    #[test]
    fn monotone_data_give_a_monotone_c1_curve() {
        let t = Table::new(
            "d",
            vec![-1.0, -0.1, 0.0, 0.1, 1.0],
            vec![-1300.0, -260.0, 0.0, 130.0, 600.0],
        )
        .unwrap();
        let mut prev = t.value(-1.0);
        for k in 1..=2000 {
            let x = -1.0 + k as f64 * 1e-3;
            let y = t.value(x);
            assert!(y >= prev - 1e-9, "not monotone at {x}");
            prev = y;
        }
        // Slope continuity at a node.
        let (_, l) = t.eval(-1e-9);
        let (_, r) = t.eval(1e-9);
        assert!((l - r).abs() < 1e-3 * l.abs());
    }

    /// Independent reference: the cubic Hermite basis in s = (x − x_i)/h on interval i of
    /// the data (xs, ys) with the PCHIP node slopes.
    fn hermite(xs: &[f64], ys: &[f64], x: f64) -> (f64, f64) {
        let slope = node_slopes(xs, ys, false);
        let i = (0..xs.len() - 1)
            .find(|&i| x < xs[i + 1])
            .unwrap_or(xs.len() - 2);
        let h = xs[i + 1] - xs[i];
        let s = (x - xs[i]) / h;
        let (y0, y1, m0, m1) = (ys[i], ys[i + 1], slope[i] * h, slope[i + 1] * h);
        let (s2, s3) = (s * s, s * s * s);
        let v = (2.0 * s3 - 3.0 * s2 + 1.0) * y0
            + (s3 - 2.0 * s2 + s) * m0
            + (-2.0 * s3 + 3.0 * s2) * y1
            + (s3 - s2) * m1;
        let dv = ((6.0 * s2 - 6.0 * s) * y0
            + (3.0 * s2 - 4.0 * s + 1.0) * m0
            + (-6.0 * s2 + 6.0 * s) * y1
            + (3.0 * s2 - 2.0 * s) * m1)
            / h;
        (v, dv)
    }

    #[test]
    fn expanded_cubics_match_the_hermite_basis_on_equal_and_unequal_spacing() {
        let camber = [0.94, 0.76, 0.54, 0.28, 0.0, -0.32, -0.66, -1.04, -1.46];
        let travel: Vec<f64> = (0..9).map(|k| -0.08 + 0.02 * k as f64).collect();
        let damper_x = vec![
            -1.0, -0.52, -0.3, -0.2, -0.1, -0.05, 0.0, 0.05, 0.1, 0.2, 0.3,
        ];
        let damper_y = vec![
            -1300.0, -850.0, -600.0, -450.0, -260.0, -150.0, 0.0, 75.0, 130.0, 220.0, 290.0,
        ];
        let uniform = Table::new("camber", travel.clone(), camber.to_vec()).unwrap();
        let unequal = Table::new("damper", damper_x.clone(), damper_y.clone()).unwrap();
        assert!(uniform.inv_spacing > 0.0 && unequal.inv_spacing == 0.0);
        for (t, xs, ys) in [
            (&uniform, &travel, &camber.to_vec()),
            (&unequal, &damper_x, &damper_y),
        ] {
            let (lo, hi) = t.domain();
            for k in 0..=4000 {
                let x = lo + (hi - lo) * k as f64 / 4000.0;
                let (y, dy) = t.eval(x);
                let (yr, dyr) = hermite(xs, ys, x);
                let scale = ys.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                assert!((y - yr).abs() <= 1e-12 * scale, "value at {x}: {y} vs {yr}");
                assert!((dy - dyr).abs() <= 1e-9 * scale / (hi - lo), "slope at {x}");
            }
            for (&x, &y) in xs.iter().zip(ys) {
                assert!(
                    (t.value(x) - y).abs() <= 1e-12 * y.abs().max(1.0),
                    "node {x}"
                );
            }
        }
    }

    #[test]
    fn shared_lookups_give_each_tables_own_numbers() {
        let travel: Vec<f64> = (0..9).map(|k| -0.08 + 0.02 * k as f64).collect();
        let curve = |f: fn(f64) -> f64| {
            Table::new("k", travel.clone(), travel.iter().map(|&s| f(s)).collect()).unwrap()
        };
        let tables = [
            curve(|s| -12.0 * s),
            curve(|s| 0.3 * s * s),
            curve(|s| s.sin()),
            curve(|s| (3.0 * s).exp()),
        ];
        for k in -150..=150 {
            let x = 0.11 * k as f64 / 150.0;
            let shared = Table::eval_shared(&tables, x);
            for (t, v) in tables.iter().zip(shared) {
                assert_eq!(t.eval(x), v, "x {x}");
            }
        }
        assert!(
            Table::eval_shared(&tables, f64::NAN)
                .iter()
                .all(|v| v.0.is_nan())
        );
    }

    #[test]
    fn linear_tables_are_straight_between_points_and_held_outside() {
        let t = Table::new_linear("s", vec![0.0, 1.0, 3.0], vec![0.0, 2.0, 0.0]).unwrap();
        assert!((t.value(0.5) - 1.0).abs() < 1e-12);
        assert!((t.value(2.0) - 1.0).abs() < 1e-12);
        assert_eq!(t.value(-1.0), 0.0);
        assert_eq!(t.value(5.0), 0.0);
    }

    #[test]
    fn rejects_bad_tables_naming_the_key() {
        let e = Table::new("spring", vec![0.0, 0.0], vec![1.0, 2.0]).unwrap_err();
        assert!(e.to_string().contains("spring"));
        assert!(Table::new("k", vec![0.0], vec![1.0]).is_err());
        assert!(Table::new("k", vec![0.0, f64::NAN], vec![1.0, 2.0]).is_err());
    }
}
