//! A flat, level road.

use crate::Road;

/// A flat road at constant height with constant friction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flat {
    /// Surface height z [m] (earth frame).
    pub height: f64,
    /// Friction scale [-].
    pub friction: f64,
}

impl Default for Flat {
    fn default() -> Self {
        Flat {
            height: 0.0,
            friction: 1.0,
        }
    }
}

impl Road for Flat {
    #[inline]
    fn height(&self, _x: f64, _y: f64) -> f64 {
        self.height
    }

    #[inline]
    fn friction(&self, _x: f64, _y: f64) -> f64 {
        self.friction
    }
}
