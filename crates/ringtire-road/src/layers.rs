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

    /// Each layer's batch path (CRG layers keep their search history), in chunks on the
    /// stack: no allocation.
    fn heights(&self, xy: &[(f64, f64)], z: &mut [f64]) {
        const CHUNK: usize = 128;
        let mut part = [0.0; CHUNK];
        for (pts, out) in xy.chunks(CHUNK).zip(z.chunks_mut(CHUNK)) {
            out.fill(0.0);
            for layer in &self.layers {
                let part = &mut part[..pts.len()];
                layer.heights(pts, part);
                out.iter_mut().zip(part.iter()).for_each(|(o, p)| *o += p);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Flat;
    use crate::obstacle::{Edge, Lateral, Obstacle, Section};

    #[test]
    fn batch_equals_pointwise() {
        let cleat = Obstacle::new(
            Section::Bump { length: 0.05 },
            0.01,
            Edge::Sharp,
            1.0,
            0.0,
            0.3,
            Lateral::All,
        );
        let road = Layers {
            layers: vec![
                AnyRoad::Flat(Flat {
                    height: 0.2,
                    friction: 0.9,
                }),
                AnyRoad::Obstacle(cleat),
            ],
        };
        let xy: Vec<(f64, f64)> = (0..300)
            .map(|i| (0.9 + 0.001 * i as f64, -0.2 + 0.001 * i as f64))
            .collect();
        let mut z = vec![0.0; xy.len()];
        road.heights(&xy, &mut z);
        for (p, zi) in xy.iter().zip(&z) {
            assert_eq!(*zi, road.height(p.0, p.1));
        }
        assert!(z.iter().any(|&v| v > 0.2) && (road.friction(0.0, 0.0) - 0.9).abs() < 1e-15);
    }
}
