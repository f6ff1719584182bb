//! Path followers: the constant-radius circle of ISO 4138 and the single lane change of
//! the seed paper's lane-change maneuver (its "preview based closed loop driver", preview
//! time 0.5 s).
//!
//! Both steer by pure pursuit (Coulter, CMU-RI-TR-92-01, 1992): the previewed point lies on
//! the path a preview distance L_p ahead; the curvature that reaches it is
//! κ = 2 sin(η)/L_p, where η is the angle to that point from the heading. A kinematic
//! feed-forward (wheelbase · κ · ratio) plus an integral of the curvature error
//! (κ_cmd − r/V) supplies the steer the understeer needs, so the path holds at any
//! lateral acceleration the tires allow.

use crate::{Measurements, Sampler};

/// The pure-pursuit law with its feed-forward and integral, sampled and held: the part
/// the followers share.
#[derive(Debug, Clone, PartialEq)]
pub struct Pursuit {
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

impl Pursuit {
    /// The law for a car of `wheelbase` [m] and overall `steering_ratio`, sampled every
    /// `period` [s], with an integral gain of 40 rad/s per 1/m.
    pub fn new(wheelbase: f64, steering_ratio: f64, period: f64) -> Self {
        Self {
            wheelbase,
            steering_ratio,
            integral_gain: 40.0,
            sampler: Sampler::new(period),
            integral: 0.0,
            held: 0.0,
        }
    }

    /// The steering-wheel angle [rad] toward the point `aim(speed)` = (target, preview
    /// distance) at a sample instant, else the held angle.
    fn steer(&mut self, m: &Measurements, aim: impl FnOnce(f64) -> ([f64; 2], f64)) -> f64 {
        if !self.sampler.due(m.time) {
            return self.held;
        }
        let speed = m.speed.max(1.0);
        let (target, preview) = aim(speed);
        let bearing = (target[1] - m.position[1]).atan2(target[0] - m.position[0]);
        let eta = wrap(bearing - m.yaw);
        let curvature = 2.0 * eta.sin() / preview;
        let measured = m.yaw_rate / speed;
        self.integral += self.integral_gain * (curvature - measured) * self.sampler.period();
        self.held = self.steering_ratio * self.wheelbase * curvature + self.integral;
        self.held
    }
}

/// Steering-wheel controller that keeps the CG on a circle (left turn for radius > 0).
#[derive(Debug, Clone, PartialEq)]
pub struct CircleFollower {
    /// Circle centre in the earth frame [m].
    pub centre: [f64; 2],
    /// Radius [m]; positive = counter-clockwise (left turn).
    pub radius: f64,
    /// Preview time [s].
    pub preview_time: f64,
    /// The steering law.
    pub pursuit: Pursuit,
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
            pursuit: Pursuit::new(wheelbase, steering_ratio, period),
        }
    }

    /// The steering-wheel angle [rad].
    pub fn update(&mut self, m: &Measurements) -> f64 {
        let (centre, r, dir) = (self.centre, self.radius.abs(), self.radius.signum());
        let preview_time = self.preview_time;
        self.pursuit.steer(m, |speed| {
            let preview = (speed * preview_time).clamp(2.0, 1.5 * r);
            // Angle of the vehicle about the centre, then the previewed point on the circle.
            let (dx, dy) = (m.position[0] - centre[0], m.position[1] - centre[1]);
            let theta = dy.atan2(dx) + dir * preview / r;
            let target = [centre[0] + r * theta.cos(), centre[1] + r * theta.sin()];
            (target, preview)
        })
    }
}

/// A single lane change along +x: y = 0 before `start`, then a half-cosine to `offset`
/// over `length`, then `offset` (its lateral acceleration at speed V peaks at
/// V²·(offset/2)·(π/length)²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneChange {
    /// Where the change starts [m] (earth x).
    pub start: f64,
    /// Its length along x [m].
    pub length: f64,
    /// Lateral offset [m]; positive = to the left.
    pub offset: f64,
}

impl LaneChange {
    /// The path's y at earth x [m].
    pub fn y(&self, x: f64) -> f64 {
        let s = ((x - self.start) / self.length).clamp(0.0, 1.0);
        0.5 * self.offset * (1.0 - (std::f64::consts::PI * s).cos())
    }
}

/// Steering-wheel controller that follows a [`LaneChange`] (a previewing driver).
#[derive(Debug, Clone, PartialEq)]
pub struct LaneChangeFollower {
    /// The path.
    pub path: LaneChange,
    /// Preview time [s] (the seed's driver: 0.5 s).
    pub preview_time: f64,
    /// The steering law.
    pub pursuit: Pursuit,
}

impl LaneChangeFollower {
    /// A driver for `path` with `preview_time` [s], sampled every `period` [s].
    pub fn new(
        path: LaneChange,
        preview_time: f64,
        wheelbase: f64,
        steering_ratio: f64,
        period: f64,
    ) -> Self {
        Self {
            path,
            preview_time,
            pursuit: Pursuit::new(wheelbase, steering_ratio, period),
        }
    }

    /// The steering-wheel angle [rad].
    pub fn update(&mut self, m: &Measurements) -> f64 {
        let (path, preview_time) = (self.path, self.preview_time);
        self.pursuit.steer(m, |speed| {
            let x = m.position[0] + (speed * preview_time).max(2.0);
            let target = [x, path.y(x)];
            let preview = (target[0] - m.position[0]).hypot(target[1] - m.position[1]);
            (target, preview)
        })
    }
}

fn wrap(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    a - two_pi * ((a + std::f64::consts::PI) / two_pi).floor()
}

#[cfg(test)]
mod tests {
    use super::*;

    const WHEELBASE: f64 = 2.6;
    const RATIO: f64 = 17.0;
    const STEP: f64 = 0.002;

    /// A kinematic car (bicycle, no slip) with 2 deg/g of extra understeer at speed `v`,
    /// steered by `steer`, for `steps` steps; `watch(k, x, y)` sees each position.
    fn drive(
        v: f64,
        steps: usize,
        mut steer: impl FnMut(&Measurements) -> f64,
        mut watch: impl FnMut(usize, f64, f64),
    ) {
        let (mut x, mut y, mut yaw, mut yaw_rate) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        let k_us = 2.0f64.to_radians() / 9.81;
        for k in 0..steps {
            let m = Measurements {
                time: k as f64 * STEP,
                position: [x, y],
                yaw,
                speed: v,
                yaw_rate,
                ..Default::default()
            };
            let delta = steer(&m) / RATIO;
            // Steady-state understeer: δ = L κ + K_us · V² κ.
            let kappa = delta / (WHEELBASE + k_us * v * v);
            yaw_rate = v * kappa;
            yaw += STEP * yaw_rate;
            x += STEP * v * yaw.cos();
            y += STEP * v * yaw.sin();
            watch(k, x, y);
        }
    }

    /// The understeering kinematic car stays on a 40 m circle.
    #[test]
    fn keeps_a_kinematic_understeering_car_on_the_circle() {
        let mut c = CircleFollower::through([0.0, 0.0], 0.0, 40.0, WHEELBASE, RATIO, 0.01);
        let centre = c.centre;
        let mut max_err: f64 = 0.0;
        drive(
            15.0,
            20000,
            |m| c.update(m),
            |k, x, y| {
                if k > 10000 {
                    max_err = max_err.max(((x - centre[0]).hypot(y - centre[1]) - 40.0).abs());
                }
            },
        );
        assert!(max_err < 0.1, "radius error {max_err} m");
    }

    /// The same car changes lane by 3.5 m over 35 m at 80 km/h (0.7 g at the path's
    /// steepest) with the seed's 0.5 s preview: it ends in the new lane (within 5 cm), and
    /// neither its overshoot nor its distance from the path on the way reaches 0.5 m (a
    /// 1.7 m wide car in a 3.5 m lane has 0.9 m either side); a previewing driver cuts the
    /// corners, so neither is zero.
    #[test]
    fn changes_lane_with_a_kinematic_understeering_car() {
        let path = LaneChange {
            start: 50.0,
            length: 35.0,
            offset: 3.5,
        };
        let mut c = LaneChangeFollower::new(path, 0.5, WHEELBASE, RATIO, 0.01);
        let (mut max_err, mut max_y, mut last_y): (f64, f64, f64) = (0.0, 0.0, 0.0);
        drive(
            80.0 / 3.6,
            5000,
            |m| c.update(m),
            |_, x, y| {
                max_err = max_err.max((y - path.y(x)).abs());
                max_y = max_y.max(y);
                last_y = y;
            },
        );
        println!(
            "lane change: max path error {max_err:.3} m, max y {max_y:.3} m, end {last_y:.3} m"
        );
        assert!((last_y - 3.5).abs() < 0.05, "ends at y = {last_y}");
        assert!(max_y < 3.5 + 0.5, "overshoot to {max_y}");
        assert!(max_err < 0.5, "path error {max_err} m");
    }
}
