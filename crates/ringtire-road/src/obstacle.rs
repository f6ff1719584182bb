//! Discrete obstacles on a level road: cleats, potholes and steps, at any angle to the
//! axle, on one or both wheel tracks.
//!
//! Geometry. An obstacle is a cross-section `z = f(s)` extruded along its edge line. The
//! coordinate `s` is measured along the obstacle's normal `n = (cos θ, sin θ)` from the
//! point `(x0, y0)` where its leading edge crosses the reference line:
//! `s = (x − x0)·cos θ + (y − y0)·sin θ`. θ is the angle between the edge and the axle
//! (the y axis): θ = 0 is a 2D obstacle perpendicular to travel, θ > 0 turns the edge
//! counterclockwise seen from above, so that a vehicle driving in +x meets its left end
//! (y > 0) first. Lengths are measured along `n`, i.e. across the obstacle.

use crate::Road;

/// Shape of the obstacle's edges (its convex corners).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Edge {
    /// Vertical walls and sharp corners.
    Sharp,
    /// Convex corners rounded with this radius [m] (top corners of a cleat or step up,
    /// rim of a pothole or step down); the rest of the wall is vertical.
    Rounded {
        /// Corner radius [m].
        radius: f64,
    },
    /// Straight ramps of this horizontal length [m] (a trapezoid cross-section).
    Ramped {
        /// Ramp length along the obstacle normal [m].
        length: f64,
    },
}

/// Cross-section kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Section {
    /// A cleat (height > 0) or pothole (height < 0) of this length along the normal [m].
    Bump {
        /// Length across the obstacle, along its normal [m].
        length: f64,
    },
    /// A step: the surface changes by `height` at the edge and stays there.
    Step,
}

/// Lateral extent: where across the road (y, earth frame) the obstacle exists.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Lateral {
    /// The whole road width.
    All,
    /// One band `[y_min, y_max]` [m].
    Band(f64, f64),
    /// Two bands `[y_min, y_max]` [m] (both wheel tracks).
    Bands([(f64, f64); 2]),
}

impl Lateral {
    #[inline]
    fn contains(&self, y: f64) -> bool {
        match *self {
            Lateral::All => true,
            Lateral::Band(lo, hi) => (lo..=hi).contains(&y),
            Lateral::Bands([(a, b), (c, d)]) => (a..=b).contains(&y) || (c..=d).contains(&y),
        }
    }
}

/// A cleat, pothole or step on a level road at z = 0 (add a base road with
/// [`crate::Layers`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Obstacle {
    /// Cross-section kind.
    pub section: Section,
    /// Height of the obstacle [m]: > 0 up (cleat, step up), < 0 down (pothole, step down).
    pub height: f64,
    /// Edge shape.
    pub edge: Edge,
    /// Leading edge position on the reference line [m] (earth x).
    pub x0: f64,
    /// Lateral position of the reference point [m] (earth y).
    pub y0: f64,
    /// Angle between the edge and the axle [rad].
    pub angle: f64,
    /// Where across the road the obstacle exists.
    pub lateral: Lateral,
    cos: f64,
    sin: f64,
}

impl Obstacle {
    /// An obstacle; callers validate the values (see [`crate::RoadConfig`]).
    pub fn new(
        section: Section,
        height: f64,
        edge: Edge,
        x0: f64,
        y0: f64,
        angle: f64,
        lateral: Lateral,
    ) -> Self {
        Obstacle {
            section,
            height,
            edge,
            x0,
            y0,
            angle,
            lateral,
            cos: angle.cos(),
            sin: angle.sin(),
        }
    }

    /// Height of the cross-section at distance `d` ≥ 0 inside its nearest edge.
    #[inline]
    fn edge_profile(&self, d: f64) -> f64 {
        let h = self.height;
        match self.edge {
            Edge::Sharp => h,
            Edge::Ramped { length } => h * (d / length).min(1.0),
            Edge::Rounded { radius: r } => {
                if d >= r {
                    h
                } else if h > 0.0 {
                    // top corner: quarter circle centred at (r, h − r)
                    h - r + (r * r - (r - d) * (r - d)).sqrt()
                } else {
                    // rim corner: quarter circle centred at (0, −r), then the wall at d = r
                    (r * r - d * d).sqrt() - r
                }
            }
        }
    }
}

impl Road for Obstacle {
    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        if !self.lateral.contains(y) {
            return 0.0;
        }
        let s = (x - self.x0) * self.cos + (y - self.y0) * self.sin;
        if s <= 0.0 {
            return 0.0;
        }
        match self.section {
            Section::Step => self.edge_profile(s),
            Section::Bump { length } => {
                if s >= length {
                    0.0
                } else {
                    self.edge_profile(s.min(length - s))
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn cleat(edge: Edge, angle_deg: f64) -> Obstacle {
        Obstacle::new(
            Section::Bump { length: 0.02 },
            0.01,
            edge,
            1.0,
            0.0,
            angle_deg.to_radians(),
            Lateral::All,
        )
    }

    #[test]
    fn sharp_cleat_is_a_rectangle() {
        let c = cleat(Edge::Sharp, 0.0);
        assert_eq!(c.height(0.999, 0.3), 0.0);
        assert_eq!(c.height(1.001, 0.3), 0.01);
        assert_eq!(c.height(1.019, -0.3), 0.01);
        assert_eq!(c.height(1.021, 0.0), 0.0);
    }

    #[test]
    fn oblique_cleat_meets_left_end_first() {
        // 43.5° (seed Figs. 7–8): at y = +0.1 the edge is at x = 1 − 0.1·tan 43.5°.
        let c = cleat(Edge::Sharp, 43.5);
        let t = 43.5f64.to_radians().tan();
        let x_edge_left = 1.0 - 0.1 * t;
        assert_eq!(c.height(x_edge_left - 1e-4, 0.1), 0.0);
        assert_eq!(c.height(x_edge_left + 1e-4, 0.1), 0.01);
        assert_eq!(c.height(1.0 + 0.1 * t + 1e-4, -0.1), 0.01);
        // length along x at fixed y is length / cos θ
        let lx = 0.02 / 43.5f64.to_radians().cos();
        assert_eq!(c.height(1.0 + lx - 1e-4, 0.0), 0.01);
        assert_eq!(c.height(1.0 + lx + 1e-4, 0.0), 0.0);
    }

    #[test]
    fn rounded_corner_is_a_circle() {
        let r = 0.004;
        let c = cleat(Edge::Rounded { radius: r }, 0.0);
        // at the edge the wall height is h − r; at d = r the full height
        assert_relative_eq!(c.height(1.0 + 1e-12, 0.0), 0.01 - r, epsilon = 1e-6);
        assert_relative_eq!(c.height(1.0 + r, 0.0), 0.01, epsilon = 1e-12);
        let d = 0.001;
        let expected = 0.01 - r + (r * r - (r - d) * (r - d)).sqrt();
        assert_relative_eq!(c.height(1.0 + d, 0.0), expected, epsilon = 1e-15);
        // symmetric about the middle
        assert_relative_eq!(c.height(1.02 - d, 0.0), expected, epsilon = 1e-12);
    }

    #[test]
    fn ramped_pothole_is_a_trapezoid() {
        let p = Obstacle::new(
            Section::Bump { length: 0.5 },
            -0.05,
            Edge::Ramped { length: 0.1 },
            0.0,
            0.0,
            0.0,
            Lateral::Band(-1.0, 0.0),
        );
        assert_relative_eq!(p.height(0.05, -0.5), -0.025, epsilon = 1e-15);
        assert_relative_eq!(p.height(0.25, -0.5), -0.05, epsilon = 1e-15);
        assert_relative_eq!(p.height(0.45, -0.5), -0.025, epsilon = 1e-12);
        // not on the left track
        assert_eq!(p.height(0.25, 0.5), 0.0);
    }

    #[test]
    fn rounded_step_down_rounds_its_rim() {
        let s = Obstacle::new(
            Section::Step,
            -0.03,
            Edge::Rounded { radius: 0.01 },
            0.0,
            0.0,
            0.0,
            Lateral::All,
        );
        assert_relative_eq!(s.height(1e-9, 0.0), 0.0, epsilon = 1e-9);
        assert_relative_eq!(
            s.height(0.005, 0.0),
            (1e-4f64 - 0.25e-4).sqrt() - 0.01,
            epsilon = 1e-15
        );
        assert_eq!(s.height(10.0, 0.0), -0.03);
    }
}
