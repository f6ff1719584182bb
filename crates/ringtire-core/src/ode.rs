//! State packing at the integrator boundary, and the integrators.
//!
//! Models keep their state in typed `Copy` structs with named fields ([`OdeState`]);
//! the integrators see only flat `[f64]` slices. A [`System`] maps a flat state to its
//! flat time derivative; it holds no mutable state, so one step never allocates.

use crate::Channel;

/// A typed state that packs to and from a flat slice of `LEN` scalars.
///
/// The time derivative of a state is represented by the same type (each field holds
/// the rate of the corresponding state field).
pub trait OdeState: Copy + Default {
    /// Number of scalars in the packed form.
    const LEN: usize;
    /// Append this state's entries (name under `prefix`, unit) in packing order.
    fn layout(prefix: &str, out: &mut Vec<Channel>);
    /// Write the state into `out[..LEN]`.
    fn pack(&self, out: &mut [f64]);
    /// Read a state from `src[..LEN]`.
    fn unpack(src: &[f64]) -> Self;
}

/// The empty state, for models without dynamics (the steady-state Magic Formula tire).
impl OdeState for () {
    const LEN: usize = 0;
    fn layout(_prefix: &str, _out: &mut Vec<Channel>) {}
    fn pack(&self, _out: &mut [f64]) {}
    fn unpack(_src: &[f64]) -> Self {}
}

/// A first-order ODE `dx/dt = f(t, x)` over a flat state.
pub trait System {
    /// Number of scalars in the state.
    fn len(&self) -> usize;
    /// Write `f(t, x)` into `dxdt`.
    fn derivative(&self, t: f64, x: &[f64], dxdt: &mut [f64]);
}

/// Classical fourth-order Runge-Kutta with a fixed step (Hairer, Nørsett & Wanner,
/// *Solving ODEs I*, 1993, Table II.1.2). The scratch buffers are sized once, at
/// construction, so a step never allocates.
#[derive(Debug, Clone)]
pub struct Rk4 {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    stage: Vec<f64>,
}

impl Rk4 {
    /// Integrator for states of `len` scalars.
    pub fn new(len: usize) -> Self {
        Self {
            k1: vec![0.0; len],
            k2: vec![0.0; len],
            k3: vec![0.0; len],
            k4: vec![0.0; len],
            stage: vec![0.0; len],
        }
    }

    /// Advance `x` from `t` to `t + h` in place.
    pub fn step<S: System + ?Sized>(&mut self, system: &S, t: f64, h: f64, x: &mut [f64]) {
        let n = x.len();
        debug_assert_eq!(n, self.k1.len());
        system.derivative(t, x, &mut self.k1);
        for i in 0..n {
            self.stage[i] = x[i] + 0.5 * h * self.k1[i];
        }
        system.derivative(t + 0.5 * h, &self.stage, &mut self.k2);
        for i in 0..n {
            self.stage[i] = x[i] + 0.5 * h * self.k2[i];
        }
        system.derivative(t + 0.5 * h, &self.stage, &mut self.k3);
        for i in 0..n {
            self.stage[i] = x[i] + h * self.k3[i];
        }
        system.derivative(t + h, &self.stage, &mut self.k4);
        for i in 0..n {
            x[i] += h / 6.0 * (self.k1[i] + 2.0 * self.k2[i] + 2.0 * self.k3[i] + self.k4[i]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Undamped oscillator x'' = -w^2 x as a first-order system.
    struct Oscillator {
        omega: f64,
    }

    impl System for Oscillator {
        fn len(&self) -> usize {
            2
        }
        fn derivative(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
            dxdt[0] = x[1];
            dxdt[1] = -self.omega * self.omega * x[0];
        }
    }

    #[test]
    fn rk4_matches_the_analytic_oscillator_to_fourth_order() {
        let sys = Oscillator { omega: 2.0 };
        let error_at = |h: f64| {
            let mut rk = Rk4::new(2);
            let mut x = [1.0, 0.0];
            let steps = (1.0 / h).round() as usize;
            for i in 0..steps {
                rk.step(&sys, i as f64 * h, h, &mut x);
            }
            (x[0] - (2.0f64).cos()).abs()
        };
        let (e1, e2) = (error_at(0.01), error_at(0.005));
        assert!(e1 < 1e-8, "error {e1}");
        // Halving the step divides the error by 2^4 = 16 (within 20 %).
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.3, "observed order {order}");
    }
}
