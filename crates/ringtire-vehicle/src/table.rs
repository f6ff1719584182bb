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
    y: Vec<f64>,
    /// Node slopes dy/dx from the Fritsch–Carlson rule.
    slope: Vec<f64>,
    /// Straight lines between the points instead of PCHIP (input schedules).
    linear: bool,
}

impl Table {
    /// Build a table; `name` is the file key reported when the data are wrong.
    pub fn new(name: &str, x: Vec<f64>, y: Vec<f64>) -> Result<Self, VehicleError> {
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
        Ok(Self {
            x,
            y,
            slope,
            linear: false,
        })
    }

    /// A table with straight lines between the points (time schedules of inputs),
    /// held constant outside.
    pub fn new_linear(name: &str, x: Vec<f64>, y: Vec<f64>) -> Result<Self, VehicleError> {
        let mut t = Self::new(name, x, y)?;
        t.linear = true;
        let n = t.x.len();
        t.slope[0] = 0.0;
        t.slope[n - 1] = 0.0;
        Ok(t)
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
    pub fn eval(&self, x: f64) -> (f64, f64) {
        let n = self.x.len();
        if x <= self.x[0] {
            return (self.y[0] + self.slope[0] * (x - self.x[0]), self.slope[0]);
        }
        if x >= self.x[n - 1] {
            return (
                self.y[n - 1] + self.slope[n - 1] * (x - self.x[n - 1]),
                self.slope[n - 1],
            );
        }
        let i = match self.x.binary_search_by(|v| v.total_cmp(&x)) {
            Ok(i) => return (self.y[i], self.slope[i]),
            Err(i) => i - 1,
        };
        let h = self.x[i + 1] - self.x[i];
        let s = (x - self.x[i]) / h;
        if self.linear {
            let secant = (self.y[i + 1] - self.y[i]) / h;
            return (self.y[i] + secant * (x - self.x[i]), secant);
        }
        let (y0, y1, m0, m1) = (
            self.y[i],
            self.y[i + 1],
            self.slope[i] * h,
            self.slope[i + 1] * h,
        );
        // Cubic Hermite basis.
        let s2 = s * s;
        let s3 = s2 * s;
        let value = (2.0 * s3 - 3.0 * s2 + 1.0) * y0
            + (s3 - 2.0 * s2 + s) * m0
            + (-2.0 * s3 + 3.0 * s2) * y1
            + (s3 - s2) * m1;
        let dvalue = ((6.0 * s2 - 6.0 * s) * y0
            + (3.0 * s2 - 4.0 * s + 1.0) * m0
            + (-6.0 * s2 + 6.0 * s) * y1
            + (3.0 * s2 - 2.0 * s) * m1)
            / h;
        (value, dvalue)
    }

    /// Value at `x`.
    pub fn value(&self, x: f64) -> f64 {
        self.eval(x).0
    }

    /// The x range covered by the data.
    pub fn domain(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }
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
