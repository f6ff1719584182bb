//! Path followers: the constant-radius circle of ISO 4138 and the single lane change of
//! the seed paper's lane-change maneuver (its "preview based closed loop driver", preview
//! time 0.5 s).
//!
//! The circle follower steers by pure pursuit (Coulter, CMU-RI-TR-92-01, 1992): the
//! previewed point lies on the path a preview distance L_p ahead; the curvature that
//! reaches it is κ = 2 sin(η)/L_p, where η is the angle to that point from the heading. A
//! kinematic feed-forward (wheelbase · κ · ratio) plus an integral of the curvature error
//! (κ_cmd − r/V) supplies the steer the understeer needs, so the path holds at any
//! lateral acceleration the tires allow.
//!
//! The lane-change driver is the single-point case of MacAdam's optimal preview control
//! (MacAdam, IEEE Trans. SMC-11(6), 393–399, 1981), the driver model CarSim's derives
//! from: at each sample it predicts the car's lateral position one preview time ahead with
//! a linear single-track model ([`SingleTrack`]) and chooses the steer, held over the
//! preview, that puts it on the path there.

use crate::{Measurements, Sampler};

/// Steering-wheel controller that keeps the CG on a circle (left turn for radius > 0):
/// the pure-pursuit law with its feed-forward and integral, sampled and held.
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
    /// A follower for a circle through the vehicle's start point, tangent to its heading
    /// (`start` = (x, y), `yaw` the heading [rad]), for a car of `wheelbase` [m] and
    /// overall `steering_ratio`, sampled every `period` [s], with a preview time of 0.6 s
    /// and an integral gain of 40 rad/s per 1/m.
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

    /// The steering-wheel angle [rad] toward the previewed point on the circle at a
    /// sample instant, else the held angle.
    pub fn update(&mut self, m: &Measurements) -> f64 {
        if !self.sampler.due(m.time) {
            return self.held;
        }
        let speed = m.speed.max(1.0);
        let (centre, r, dir) = (self.centre, self.radius.abs(), self.radius.signum());
        // at least 2 m, at most 1.5 r (the bound that wins on circles below 1.33 m)
        let preview = (speed * self.preview_time).max(2.0).min(1.5 * r);
        // Angle of the vehicle about the centre, then the previewed point on the circle.
        let (dx, dy) = (m.position[0] - centre[0], m.position[1] - centre[1]);
        let theta = dy.atan2(dx) + dir * preview / r;
        let target = [centre[0] + r * theta.cos(), centre[1] + r * theta.sin()];
        let bearing = (target[1] - m.position[1]).atan2(target[0] - m.position[0]);
        let eta = wrap(bearing - m.yaw);
        let curvature = 2.0 * eta.sin() / preview;
        let measured = m.yaw_rate / speed;
        self.integral += self.integral_gain * (curvature - measured) * self.sampler.period();
        self.held = self.steering_ratio * self.wheelbase * curvature + self.integral;
        self.held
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

/// The linear single-track (bicycle) model of the car that the lane-change driver
/// predicts with (Genta, *Motor Vehicle Dynamics*, 1997, §6.2; small angles, constant
/// speed): states lateral position y and heading ψ against the path direction, lateral
/// speed v and yaw rate r; input the road-wheel steer δ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingleTrack {
    /// Total mass [kg].
    pub mass: f64,
    /// Yaw inertia about the CG [kg m²].
    pub yaw_inertia: f64,
    /// CG to front axle [m].
    pub cg_to_front: f64,
    /// CG to rear axle [m].
    pub cg_to_rear: f64,
    /// Front axle's effective cornering stiffness (both tires, with the steering and
    /// suspension compliances that reduce it) [N/rad].
    pub front_cornering: f64,
    /// Rear axle's cornering stiffness (both tires) [N/rad].
    pub rear_cornering: f64,
    /// Overall steering ratio: steering-wheel angle per road-wheel steer [-].
    pub steering_ratio: f64,
}

/// Largest RK4 substep of the prediction [s]: the model's fastest pole at road speeds is
/// ≈ −20 1/s (h·|λ| ≤ 0.5, RK4's error ≈ (hλ)⁵/120 per step).
const PREDICTION_STEP: f64 = 0.025;

impl SingleTrack {
    /// Wheelbase [m].
    pub fn wheelbase(&self) -> f64 {
        self.cg_to_front + self.cg_to_rear
    }

    /// True when every parameter is finite and positive (a car whose understeer is so
    /// negative that no front stiffness reproduces it has none).
    pub fn is_physical(&self) -> bool {
        [
            self.mass,
            self.yaw_inertia,
            self.cg_to_front,
            self.cg_to_rear,
            self.front_cornering,
            self.rear_cornering,
            self.steering_ratio,
        ]
        .iter()
        .all(|v| v.is_finite() && *v > 0.0)
    }

    /// d/dt of x = (y, ψ, v, r) at forward speed `speed` [m/s] and road-wheel steer
    /// `steer` [rad]; axle slip angles α = (v ± l·r)/V − δ, lateral forces −C·α.
    fn rate(&self, x: [f64; 4], speed: f64, steer: f64) -> [f64; 4] {
        let [_, psi, v, r] = x;
        let (a, b) = (self.cg_to_front, self.cg_to_rear);
        let fy_front = -self.front_cornering * ((v + a * r) / speed - steer);
        let fy_rear = -self.rear_cornering * (v - b * r) / speed;
        [
            speed * psi + v,
            r,
            (fy_front + fy_rear) / self.mass - speed * r,
            (a * fy_front - b * fy_rear) / self.yaw_inertia,
        ]
    }

    /// Lateral position [m] after `horizon` [s] from `x` with `steer` held (RK4).
    pub fn lateral_position_after(&self, x: [f64; 4], speed: f64, steer: f64, horizon: f64) -> f64 {
        let n = (horizon / PREDICTION_STEP).ceil().max(1.0);
        let h = horizon / n;
        let mut x = x;
        for _ in 0..n as usize {
            let at = |x: [f64; 4], k: [f64; 4], c: f64| std::array::from_fn(|i| x[i] + c * k[i]);
            let k1 = self.rate(x, speed, steer);
            let k2 = self.rate(at(x, k1, 0.5 * h), speed, steer);
            let k3 = self.rate(at(x, k2, 0.5 * h), speed, steer);
            let k4 = self.rate(at(x, k3, h), speed, steer);
            x = std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]));
        }
        x[0]
    }
}

/// Steering-wheel controller that follows a [`LaneChange`]: a previewing driver with an
/// internal model of the car (MacAdam 1981, single preview point).
#[derive(Debug, Clone, PartialEq)]
pub struct LaneChangeFollower {
    /// The path.
    pub path: LaneChange,
    /// Preview time [s] (the seed's driver: 0.5 s).
    pub preview_time: f64,
    /// The driver's model of the car.
    pub model: SingleTrack,
    sampler: Sampler,
    held: f64,
}

impl LaneChangeFollower {
    /// A driver for `path` with `preview_time` [s] and the car's `model`, sampled every
    /// `period` [s].
    pub fn new(path: LaneChange, preview_time: f64, model: SingleTrack, period: f64) -> Self {
        Self {
            path,
            preview_time,
            model,
            sampler: Sampler::new(period),
            held: 0.0,
        }
    }

    /// The steering-wheel angle [rad]: the road-wheel steer δ, held over the preview time
    /// T, whose predicted lateral position y(T) = y_free(T) + g(T)·δ meets the path at the
    /// previewed point x + V·T (the response is linear in δ: y_free with δ = 0, g that of
    /// δ = 1 from rest).
    pub fn update(&mut self, m: &Measurements) -> f64 {
        if !self.sampler.due(m.time) {
            return self.held;
        }
        let (model, horizon) = (&self.model, self.preview_time);
        let speed = m.speed.max(1.0);
        let state = [m.position[1], m.yaw, m.lateral_speed, m.yaw_rate];
        let free = model.lateral_position_after(state, speed, 0.0, horizon);
        let gain = model.lateral_position_after([0.0; 4], speed, 1.0, horizon);
        let target = self.path.y(m.position[0] + speed * horizon);
        self.held = model.steering_ratio * (target - free) / gain;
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

    /// On a circle below 1.33 m (the smallest a maneuver takes is 1 m) the preview is
    /// 1.5 r, not the 2 m floor: the follower steers, finitely, without a panic.
    #[test]
    fn a_tiny_circle_is_followed_without_a_panic() {
        let mut c = CircleFollower::through([0.0, 0.0], 0.0, 1.2, WHEELBASE, RATIO, 0.01);
        drive(
            1.0,
            500,
            |m| c.update(m),
            |_, x, y| assert!(x.is_finite() && y.is_finite()),
        );
    }

    /// A B-class car as a linear single-track model (the default vehicle's mass, yaw
    /// inertia, CG and axle cornering stiffnesses, rounded).
    const CAR: SingleTrack = SingleTrack {
        mass: 1260.0,
        yaw_inertia: 1500.0,
        cg_to_front: 1.04,
        cg_to_rear: 1.56,
        front_cornering: 68e3,
        rear_cornering: 88e3,
        steering_ratio: RATIO,
    };

    /// The seed's lane change geometry: 3.5 m over 35 m (0.7 g at its steepest at 80 km/h).
    const PATH: LaneChange = LaneChange {
        start: 50.0,
        length: 35.0,
        offset: 3.5,
    };

    /// `plant` (a single-track car, integrated by explicit Euler at `STEP`) at 80 km/h
    /// driven by a lane-change driver with `model` and the seed's 0.5 s preview, sampled
    /// at 10 ms, for 10 s: (largest distance from the path, largest y, final y) [m].
    fn lane_change_on(plant: SingleTrack, model: SingleTrack) -> (f64, f64, f64) {
        let v = 80.0 / 3.6;
        let mut driver = LaneChangeFollower::new(PATH, 0.5, model, 0.01);
        let (mut x, mut s) = (0.0, [0.0; 4]);
        let (mut max_err, mut max_y): (f64, f64) = (0.0, 0.0);
        for k in 0..5000 {
            let m = Measurements {
                time: k as f64 * STEP,
                position: [x, s[0]],
                yaw: s[1],
                speed: v,
                lateral_speed: s[2],
                yaw_rate: s[3],
                ..Default::default()
            };
            let steer = driver.update(&m) / plant.steering_ratio;
            let rate = plant.rate(s, v, steer);
            s = std::array::from_fn(|i| s[i] + STEP * rate[i]);
            x += STEP * v;
            max_err = max_err.max((s[0] - PATH.y(x)).abs());
            max_y = max_y.max(s[0]);
        }
        (max_err, max_y, s[0])
    }

    /// The prediction is the model's own response: from rest, a held steer δ gives the
    /// steady-state yaw rate V·δ/(L + K·V²) (K = m_f/C_f − m_r/C_r, the understeer
    /// gradient; Genta 1997 §6.3) once the transient has decayed (≈ 0.1 s), so the lateral
    /// position then grows with d²y/dt² = V·r.
    #[test]
    fn the_prediction_matches_the_single_track_steady_state() {
        let (v, delta) = (20.0, 0.01);
        let l = CAR.wheelbase();
        let k = CAR.mass
            * (CAR.cg_to_rear / l / CAR.front_cornering - CAR.cg_to_front / l / CAR.rear_cornering);
        let r_steady = v * delta / (l + k * v * v);
        let y = |t: f64| CAR.lateral_position_after([0.0; 4], v, delta, t);
        let accel = (y(2.1) - 2.0 * y(2.0) + y(1.9)) / (0.1 * 0.1);
        assert!(
            (accel / (v * r_steady) - 1.0).abs() < 1e-4,
            "lateral acceleration {accel} against V r = {}",
            v * r_steady
        );
    }

    /// With the true car as its model the driver changes lane by 3.5 m over 35 m at
    /// 80 km/h and ends in the new lane (within 5 cm); neither its overshoot nor its
    /// distance from the path on the way reaches 0.25 m (a 1.7 m wide car in a 3.5 m
    /// lane has 0.9 m either side; a previewing driver cuts the corners, so neither is
    /// zero).
    #[test]
    fn changes_lane_with_its_own_model() {
        let (err, max_y, last) = lane_change_on(CAR, CAR);
        println!("own model: path error {err:.3} m, max y {max_y:.3} m, end {last:.3} m");
        assert!((last - 3.5).abs() < 0.05, "ends at y = {last}");
        assert!(max_y < 3.5 + 0.25, "overshoot to {max_y}");
        assert!(err < 0.25, "path error {err} m");
    }

    /// A model 30 % off in either axle's cornering stiffness still keeps the car within
    /// the lane margins (error and overshoot < 0.5 m) and ends in the lane.
    #[test]
    fn changes_lane_with_a_wrong_model() {
        for (f, r) in [(1.3, 1.0), (0.7, 1.0), (1.0, 1.3), (1.0, 0.7)] {
            let model = SingleTrack {
                front_cornering: f * CAR.front_cornering,
                rear_cornering: r * CAR.rear_cornering,
                ..CAR
            };
            let (err, max_y, last) = lane_change_on(CAR, model);
            println!(
                "model C_f ×{f}, C_r ×{r}: error {err:.3} m, max y {max_y:.3} m, end {last:.3} m"
            );
            assert!((last - 3.5).abs() < 0.05, "ends at y = {last}");
            assert!(max_y < 3.5 + 0.5, "overshoot to {max_y}");
            assert!(err < 0.5, "path error {err} m");
        }
    }
}
