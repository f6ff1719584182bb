//! Several roads composed by adding their heights (e.g. a cleat on an ISO 8608 road).

use crate::{AnyRoad, Road};

/// Sum of several roads: z = Σ zᵢ, friction = Π μᵢ.
#[derive(Debug, Clone)]
pub struct Layers {
    /// The layers; the first is usually the base road.
    pub layers: Vec<AnyRoad>,
}

impl Road for Layers {
    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        self.layers.iter().map(|r| r.height(x, y)).sum()
    }

    #[inline]
    fn friction(&self, x: f64, y: f64) -> f64 {
        self.layers.iter().map(|r| r.friction(x, y)).product()
    }
}
