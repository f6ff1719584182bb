//! Roads: the [`Road`] trait and the surfaces users drive on (flat; cleats, steps and
//! potholes at any angle; 2D track profiles; ISO 8608 random roads; ASAM OpenCRG).
//!
//! Roads are described in TOML ([`RoadConfig`], `kind = "..."`) and built into an
//! [`AnyRoad`], which implements [`Road`] by dispatching on its variant. Each concrete
//! road type also implements [`Road`] directly for generic hot paths.
#![warn(missing_docs)]

pub mod bench;
pub mod config;
pub mod crg;
pub mod error;
pub mod flat;
pub mod iso8608;
pub mod layers;
pub mod obstacle;
pub mod profile;
pub mod table;

pub use config::{ObstacleConfig, RoadConfig};
pub use crg::CrgRoad;
pub use error::RoadError;
pub use flat::Flat;
pub use iso8608::Iso8608;
pub use layers::Layers;
pub use obstacle::Obstacle;
pub use profile::TrackProfile;

/// A road surface: height and friction at a world point (x, y) in the earth frame
/// (ISO 8855: x forward, y left, z up) [m].
///
/// Implementations are immutable during a run and safe to share between threads.
pub trait Road: Send + Sync {
    /// Surface height z at (x, y) [m]. Always finite: outside the described area a
    /// road follows its documented border rule.
    fn height(&self, x: f64, y: f64) -> f64;

    /// Friction scale at (x, y) [-], multiplying the tire's friction (1 = as measured).
    fn friction(&self, _x: f64, _y: f64) -> f64 {
        1.0
    }

    /// Heights at many points: `z[i] = height(xy[i].0, xy[i].1)`.
    /// Roads with expensive lookups (CRG) may override this with a faster batch path.
    fn heights(&self, xy: &[(f64, f64)], z: &mut [f64]) {
        for (zi, &(x, y)) in z.iter_mut().zip(xy) {
            *zi = self.height(x, y);
        }
    }
}

/// Any road built from a [`RoadConfig`] (the configuration boundary).
#[derive(Debug, Clone)]
pub enum AnyRoad {
    /// A flat road.
    Flat(Flat),
    /// A cleat, pothole or step.
    Obstacle(Obstacle),
    /// Two wheel-track profiles.
    Profile(TrackProfile),
    /// An OpenCRG surface.
    Crg(Box<CrgRoad>),
    /// A sum of roads.
    Layers(Layers),
}

impl Road for AnyRoad {
    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        match self {
            AnyRoad::Flat(r) => r.height(x, y),
            AnyRoad::Obstacle(r) => r.height(x, y),
            AnyRoad::Profile(r) => r.height(x, y),
            AnyRoad::Crg(r) => r.height(x, y),
            AnyRoad::Layers(r) => r.height(x, y),
        }
    }

    #[inline]
    fn friction(&self, x: f64, y: f64) -> f64 {
        match self {
            AnyRoad::Flat(r) => r.friction(x, y),
            AnyRoad::Obstacle(r) => r.friction(x, y),
            AnyRoad::Profile(r) => r.friction(x, y),
            AnyRoad::Crg(r) => r.friction(x, y),
            AnyRoad::Layers(r) => r.friction(x, y),
        }
    }

    fn heights(&self, xy: &[(f64, f64)], z: &mut [f64]) {
        match self {
            AnyRoad::Flat(r) => r.heights(xy, z),
            AnyRoad::Obstacle(r) => r.heights(xy, z),
            AnyRoad::Profile(r) => r.heights(xy, z),
            AnyRoad::Crg(r) => r.heights(xy, z),
            AnyRoad::Layers(r) => r.heights(xy, z),
        }
    }
}

impl AnyRoad {
    /// The largest height (or depth) of a cleat, pothole or step in the road, its layers
    /// included [m]; `None` without one.
    pub fn largest_obstacle(&self) -> Option<f64> {
        match self {
            AnyRoad::Obstacle(o) => Some(o.height.abs()),
            AnyRoad::Layers(l) => l
                .layers
                .iter()
                .filter_map(AnyRoad::largest_obstacle)
                .reduce(f64::max),
            AnyRoad::Flat(_) | AnyRoad::Profile(_) | AnyRoad::Crg(_) => None,
        }
    }
}
