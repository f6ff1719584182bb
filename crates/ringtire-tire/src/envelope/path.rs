//! The effective plane over one integrator step, evaluated at the wheel's poses at RK4's
//! stage times (start, middle, end) and piecewise-linear in between. A plane held over
//! the step lags the road by half a step and makes the road input first-order in h
//! (`docs/enveloping.md`).

use super::{RoadContact, WheelPose};
use crate::EffectivePlane;
use nalgebra::Unit;
use ringtire_core::Vec3;
use ringtire_road::Road;

/// The effective road plane over one step [t0, t0 + h]: its values at the start, the
/// middle and the end, piecewise-linear in between (exact at RK4's stage times).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanePath {
    t0: f64,
    h: f64,
    start: EffectivePlane,
    mid: EffectivePlane,
    end: EffectivePlane,
}

impl PlanePath {
    /// The same plane over every step.
    pub fn held(plane: EffectivePlane) -> Self {
        Self {
            t0: 0.0,
            h: 0.0,
            start: plane,
            mid: plane,
            end: plane,
        }
    }

    /// The planes of `contact` over `road` at the wheel's `poses` at t0, t0 + h/2 and
    /// t0 + h [s], with contact half-length `a` and half-width `b` [m]; `start`, when
    /// given, is the previous step's end plane (the enveloper is then updated twice). With
    /// the enveloping model, dβy/dt is the derivative of the parabola through the three
    /// values of tan βy (its Simpson integral over the step is exactly the change of
    /// tan βy), divided by 1 + tan² βy, instead of the enveloper's slope of its
    /// piecewise-linear node grid, which RK4 would sample at three points.
    #[allow(clippy::too_many_arguments)]
    pub fn staged<R: Road + ?Sized>(
        contact: &mut RoadContact,
        road: &R,
        t0: f64,
        h: f64,
        poses: &[WheelPose; 3],
        a: f64,
        b: f64,
        start: Option<EffectivePlane>,
    ) -> Self {
        let mut start = start.unwrap_or_else(|| contact.plane(road, &poses[0], a, b));
        let mut mid = contact.plane(road, &poses[1], a, b);
        let mut end = contact.plane(road, &poses[2], a, b);
        if contact.enveloper().is_some() && h > 0.0 {
            let t0 = forward_slope(&start, &poses[0]);
            let tm = forward_slope(&mid, &poses[1]);
            let te = forward_slope(&end, &poses[2]);
            start.d_beta_y_dt = (-3.0 * t0 + 4.0 * tm - te) / h / (1.0 + t0 * t0);
            mid.d_beta_y_dt = (te - t0) / h / (1.0 + tm * tm);
            end.d_beta_y_dt = (t0 - 4.0 * tm + 3.0 * te) / h / (1.0 + te * te);
        }
        Self {
            t0,
            h,
            start,
            mid,
            end,
        }
    }

    /// The plane at the start of the step.
    pub fn start(&self) -> &EffectivePlane {
        &self.start
    }

    /// The plane at the end of the step.
    pub fn end(&self) -> &EffectivePlane {
        &self.end
    }

    /// The plane at time `t` [s].
    pub fn at(&self, t: f64) -> EffectivePlane {
        // Stage times are t0, t0 + h/2 (twice), t0 + h; rounding of (t − t0)/h is snapped.
        const SNAP: f64 = 1e-9;
        let s = if self.h > 0.0 {
            2.0 * ((t - self.t0) / self.h).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (a, b, w) = if s <= 1.0 {
            (&self.start, &self.mid, s)
        } else {
            (&self.mid, &self.end, s - 1.0)
        };
        if w < SNAP {
            *a
        } else if w > 1.0 - SNAP {
            *b
        } else {
            EffectivePlane {
                p_ER_E: a.p_ER_E.lerp(&b.p_ER_E, w),
                n_R_E: Unit::new_normalize(a.n_R_E.lerp(&b.n_R_E, w)),
                d_beta_y_dt: a.d_beta_y_dt + w * (b.d_beta_y_dt - a.d_beta_y_dt),
                friction: a.friction + w * (b.friction - a.friction),
            }
        }
    }
}

/// Forward slope tan βy of `plane` along the heading of `pose` (positive rising).
fn forward_slope(plane: &EffectivePlane, pose: &WheelPose) -> f64 {
    let x = pose.r_EC * Vec3::x();
    let (hx, hy) = (x.x, x.y);
    let n = plane.n_R_E;
    -(n.x * hx + n.y * hy) / (n.z * (hx * hx + hy * hy).sqrt())
}
