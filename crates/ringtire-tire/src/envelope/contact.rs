//! How a wheel sees the road: through the tandem cam enveloping model, or at a single
//! point (the road's own height and normal below the wheel centre).

use super::{EnvelopeParams, Enveloper, WheelPose};
use crate::EffectivePlane;
use nalgebra::Unit;
use ringtire_core::Vec3;
use ringtire_road::Road;

/// Half-distance of the central differences that give the single-point road normal [m].
const POINT_NORMAL_HALF_SPAN: f64 = 0.005;

/// The road-to-plane method of one wheel, updated once per integrator step.
#[derive(Debug, Clone)]
pub enum RoadContact {
    /// 3D tandem elliptical cams (seed "Enveloping Model").
    Enveloping(Box<Enveloper>),
    /// The road's height and normal at the point below the wheel centre, no filtering
    /// (what a tire "sees" without enveloping; it follows every sharp edge).
    SinglePoint,
}

impl RoadContact {
    /// The enveloping model with `params` and cam rows over the half-width `half_width`
    /// [m] (the contact half-width at the expected load).
    pub fn enveloping(
        params: EnvelopeParams,
        half_width: f64,
    ) -> Result<Self, super::EnvelopeError> {
        Ok(Self::Enveloping(Box::new(Enveloper::new(
            params, half_width,
        )?)))
    }

    /// The effective plane under the wheel at `pose`, with contact half-length `a` and
    /// half-width `b` [m] at the current load.
    pub fn plane<R: Road + ?Sized>(
        &mut self,
        road: &R,
        pose: &WheelPose,
        a: f64,
        b: f64,
    ) -> EffectivePlane {
        match self {
            Self::Enveloping(env) => env.update(road, pose, a, b),
            Self::SinglePoint => point_plane(road, pose),
        }
    }

    /// The enveloper, when enveloping.
    pub fn enveloper(&self) -> Option<&Enveloper> {
        match self {
            Self::Enveloping(env) => Some(env),
            Self::SinglePoint => None,
        }
    }
}

/// The road plane at the point below the wheel centre: height there, normal from
/// central differences over ±5 mm in x and y. A non-finite pose or road gives the level
/// plane at z = 0.
fn point_plane<R: Road + ?Sized>(road: &R, pose: &WheelPose) -> EffectivePlane {
    let (x, y) = (pose.p_EC_E.x, pose.p_EC_E.y);
    let d = POINT_NORMAL_HALF_SPAN;
    let z = road.height(x, y);
    let dzdx = (road.height(x + d, y) - road.height(x - d, y)) / (2.0 * d);
    let dzdy = (road.height(x, y + d) - road.height(x, y - d)) / (2.0 * d);
    if !(z.is_finite() && dzdx.is_finite() && dzdy.is_finite()) {
        return EffectivePlane::level(0.0);
    }
    EffectivePlane {
        p_ER_E: Vec3::new(x, y, z),
        n_R_E: Unit::new_normalize(Vec3::new(-dzdx, -dzdy, 1.0)),
        d_beta_y_dt: 0.0,
        friction: road.friction(x, y),
    }
}
