//! Constant-radius path follower for the ISO 4138 steady-state circle.
//!
//! Pure-pursuit steering on a circle (Coulter, CMU-RI-TR-92-01, 1992): the previewed
//! point lies on the circle a preview distance ahead; the curvature that reaches it is
//! κ = 2 sin(η)/L_p, where η is the angle to that point from the heading. A kinematic
//! feed-forward (wheelbase · κ · ratio) plus an integral of the curvature error
//! (κ_cmd − r/V) supplies the steer the understeer needs, so the radius holds at any
//! lateral acceleration the tires allow.

use crate::{Measurements, Sampler};

/// Steering-wheel controller that keeps the CG on a circle (left turn for radius > 0).
#[derive(Debug, Clone, PartialEq)]
pub struct CircleFollower {
    /// Circle centre in the earth frame [m].
    pub centre: [f64; 2],
    /// Radius [m]; positive = counter-clockwise (left turn).
    pub radius: f64,
    /// Preview time [s].
    pub preview_time: f64,
    /// Wheelbase used for the feed-forward [m].
    pub wheelbase: f64,
    /// Overall steering ratio used for the feed-forward [-].
    pub steering_ratio: f64,
    /// Integral gain: steering-wheel rate per curvature error [rad/s per 1/m].
    pub integral_gain: f64,
    sampler: Sampler,
    integral: f64,
    held: f64,
}

impl CircleFollower {
    /// A follower for a circle through the vehicle's start point, tangent to its heading:
    /// `start` = (x, y), `yaw` the heading [rad].
    pub fn through(
        start: [f64; 2],
        yaw: f64,
        radius: f64,
        wheelbase: f64,
        steering_ratio: f64,
        period: f64,
    ) -> Self {
        let centre = [start[0] - radius * yaw.sin(), start[1] + radius * yaw.cos()];
        Self {
            centre,
            radius,
            preview_time: 0.6,
            wheelbase,
            steering_ratio,
            integral_gain: 40.0,
            sampler: Sampler::new(period),
            integral: 0.0,
            held: 0.0,
        }
    }

    /// The steering-wheel angle [rad].
    pub fn update(&mut self, m: &Measurements) -> f64 {
        if !self.sampler.due(m.time) {
            return self.held;
        }
        let r = self.radius.abs();
        let dir = self.radius.signum();
        let speed = m.speed.max(1.0);
        let preview = (speed * self.preview_time).clamp(2.0, 1.5 * r);
        // Angle of the vehicle about the centre, then the previewed point on the circle.
        let (dx, dy) = (
            m.position[0] - self.centre[0],
            m.position[1] - self.centre[1],
        );
        let theta = dy.atan2(dx) + dir * preview / r;
        let target = [
            self.centre[0] + r * theta.cos(),
            self.centre[1] + r * theta.sin(),
        ];
        let bearing = (target[1] - m.position[1]).atan2(target[0] - m.position[0]);
        let eta = wrap(bearing - m.yaw);
        let curvature = 2.0 * eta.sin() / preview;
        let measured = m.yaw_rate / speed;
        self.integral += self.integral_gain * (curvature - measured) * self.sampler.period();
        self.held = self.steering_ratio * self.wheelbase * curvature + self.integral;
        self.held
    }
}

fn wrap(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    a - two_pi * ((a + std::f64::consts::PI) / two_pi).floor()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A kinematic car (bicycle, no slip) with 2 deg/g of extra understeer stays on a
    /// 40 m circle.
    #[test]
    fn keeps_a_kinematic_understeering_car_on_the_circle() {
        let (l, ratio, h, v) = (2.6, 17.0, 0.002, 15.0);
        let mut c = CircleFollower::through([0.0, 0.0], 0.0, 40.0, l, ratio, 0.01);
        let (mut x, mut y, mut yaw) = (0.0f64, 0.0f64, 0.0f64);
        let k_us = 2.0f64.to_radians() / 9.81;
        let (mut max_err, mut yaw_rate): (f64, f64) = (0.0, 0.0);
        for k in 0..20000 {
            let m = Measurements {
                time: k as f64 * h,
                position: [x, y],
                yaw,
                speed: v,
                yaw_rate,
                ..Default::default()
            };
            let sw = c.update(&m);
            let delta = sw / ratio;
            // Steady-state understeer: δ = L κ + K_us · V² κ.
            let kappa = delta / (l + k_us * v * v);
            yaw_rate = v * kappa;
            yaw += h * yaw_rate;
            x += h * v * yaw.cos();
            y += h * v * yaw.sin();
            let err = ((x - c.centre[0]).hypot(y - c.centre[1]) - 40.0).abs();
            if k > 10000 {
                max_err = max_err.max(err);
            }
        }
        assert!(max_err < 0.1, "radius error {max_err} m");
    }
}
