//! Roads: the [`Road`] trait and the surfaces users drive on (flat; cleats, steps and
//! potholes at any angle; 2D track profiles; ISO 8608 random roads; ASAM OpenCRG).
#![warn(missing_docs)]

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
