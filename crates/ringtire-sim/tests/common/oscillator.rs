//! An analytic test fixture for the whole pipeline: independent linear oscillators
//! `x_i'' + 2 ζ_i ω_i x_i' + ω_i² x_i = g` (g = 9.81 m/s²), started at their static
//! equilibrium `g/ω_i²` with an initial velocity `v0` ("a cleat hit"), or with none on the
//! smooth road. Closed form: `x_i(t) = g/ω_i² + v0/ω_d e^{−ζ ω t} sin(ω_d t)`,
//! `ω_d = ω √(1 − ζ²)`; the energy spectrum of the transient peaks at `ω √(1 − 2ζ²)`.
//! Stepped with the workspace's RK4 like the real models.

use ringtire_core::{Channel, Rk4, System};
use ringtire_sim::analysis::metrics::max_abs;
use ringtire_sim::pipeline::{KindMetrics, RoadChoice, Setup};
use ringtire_sim::{Experiment, ModelError};
use serde_json::json;

/// Gravity [m/s²].
pub const G: f64 = 9.81;

/// One mode: natural frequency [Hz] and damping ratio [-].
#[derive(Debug, Clone, Copy)]
pub struct Mode {
    pub f0_hz: f64,
    pub zeta: f64,
}

impl Mode {
    pub fn omega(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.f0_hz
    }
    pub fn omega_d(&self) -> f64 {
        self.omega() * (1.0 - self.zeta * self.zeta).sqrt()
    }
    /// Frequency of the maximum of |H(f)|² [Hz].
    pub fn peak_hz(&self) -> f64 {
        self.f0_hz * (1.0 - 2.0 * self.zeta * self.zeta).sqrt()
    }
    /// Closed-form displacement at `t`.
    pub fn x(&self, v0: f64, t: f64) -> f64 {
        let w = self.omega();
        G / (w * w) + v0 / self.omega_d() * (-self.zeta * w * t).exp() * (self.omega_d() * t).sin()
    }
}

struct Dynamics {
    modes: Vec<Mode>,
}

impl System for Dynamics {
    fn len(&self) -> usize {
        2 * self.modes.len()
    }
    fn derivative(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        for (i, m) in self.modes.iter().enumerate() {
            let w = m.omega();
            dxdt[2 * i] = x[2 * i + 1];
            dxdt[2 * i + 1] = G - 2.0 * m.zeta * w * x[2 * i + 1] - w * w * x[2 * i];
        }
    }
}

/// The oscillators as an [`Experiment`]. Channels: `x` (sum, m), `v` (sum, m/s), then
/// `x1`, `x2`, … per mode.
pub struct Oscillators {
    dynamics: Dynamics,
    rk: Rk4,
    state: Vec<f64>,
    t: f64,
    /// Poison the state with NaN once t reaches this time (to test the finiteness check).
    pub nan_at_s: Option<f64>,
}

impl Oscillators {
    pub fn new(modes: &[Mode], v0: f64) -> Self {
        let mut state = Vec::new();
        for m in modes {
            state.push(G / m.omega().powi(2));
            state.push(v0);
        }
        Self {
            rk: Rk4::new(state.len()),
            dynamics: Dynamics {
                modes: modes.to_vec(),
            },
            state,
            t: 0.0,
            nan_at_s: None,
        }
    }
}

impl Experiment for Oscillators {
    fn channels(&self) -> Vec<Channel> {
        let mut c = vec![Channel::new("x", "m"), Channel::new("v", "m/s")];
        c.extend((1..=self.dynamics.modes.len()).map(|i| Channel::new(format!("x{i}"), "m")));
        c
    }
    fn time(&self) -> f64 {
        self.t
    }
    fn step(&mut self, h: f64) -> Result<(), ModelError> {
        self.rk.step(&self.dynamics, self.t, h, &mut self.state);
        self.t += h;
        if self.nan_at_s.is_some_and(|t| self.t >= t - 1e-12) {
            self.state[0] = f64::NAN;
        }
        Ok(())
    }
    fn sample(&mut self, out: &mut [f64]) {
        let n = self.dynamics.modes.len();
        out[0] = (0..n).map(|i| self.state[2 * i]).sum();
        out[1] = (0..n).map(|i| self.state[2 * i + 1]).sum();
        for i in 0..n {
            out[2 + i] = self.state[2 * i];
        }
    }
    fn non_finite_state(&self) -> Option<String> {
        self.state
            .iter()
            .position(|v| !v.is_finite())
            .map(|i| format!("mode{}.{}", i / 2 + 1, if i % 2 == 0 { "x" } else { "v" }))
    }
    fn warnings(&self) -> Vec<String> {
        vec!["fixture: linear model".to_string()]
    }
}

/// A pipeline builder: the hit (v0) on the scenario's road, none on the smooth road.
pub fn builder(
    modes: Vec<Mode>,
    v0: f64,
) -> impl FnMut(RoadChoice) -> Result<Setup, ringtire_sim::SimError> {
    move |road| {
        let v = if road == RoadChoice::AsWritten {
            v0
        } else {
            0.0
        };
        let metrics: KindMetrics = Box::new(|rec, first| {
            let (x, _) = rec.get("x").unwrap();
            let mut m = serde_json::Map::new();
            m.insert("max_abs_x_m".into(), json!(max_abs(&x[first..])));
            m
        });
        Ok(Setup {
            experiment: Box::new(Oscillators::new(&modes, v)),
            time_channels: vec!["x".into(), "v".into()],
            loops: vec![["x".into(), "v".into()]],
            metrics,
        })
    }
}
