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
    /// True for a system without state.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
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
        debug_assert_eq!(x.len(), self.k1.len());
        system.derivative(t, x, &mut self.k1);
        combine(&mut self.stage, x, 0.5 * h, &self.k1);
        system.derivative(t + 0.5 * h, &self.stage, &mut self.k2);
        combine(&mut self.stage, x, 0.5 * h, &self.k2);
        system.derivative(t + 0.5 * h, &self.stage, &mut self.k3);
        combine(&mut self.stage, x, h, &self.k3);
        system.derivative(t + h, &self.stage, &mut self.k4);
        let parts = self.k1.iter().zip(&self.k2).zip(&self.k3).zip(&self.k4);
        for (xi, (((k1, k2), k3), k4)) in x.iter_mut().zip(parts) {
            *xi += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
    }
}

/// `out = x + c·k`, element-wise (the three of one length: one loop without bounds checks).
#[inline]
fn combine(out: &mut [f64], x: &[f64], c: f64, k: &[f64]) {
    let n = out.len();
    let (x, k) = (&x[..n], &k[..n]);
    for i in 0..n {
        out[i] = x[i] + c * k[i];
    }
}

/// Dormand–Prince 5(4) with embedded error control and step-size adaptation
/// (Dormand & Prince, *J. Comput. Appl. Math.* 6(1), 1980; coefficients as tabulated
/// in Hairer, Nørsett & Wanner, *Solving ODEs I*, 1993, Table II.5.2). It is the
/// reference integrator of the tests: slow but accurate to a stated tolerance.
#[derive(Debug, Clone)]
pub struct DormandPrince45 {
    /// Relative tolerance per component [-].
    pub rtol: f64,
    /// Absolute tolerance per component (state units).
    pub atol: f64,
    /// Largest step the controller may take [s].
    pub h_max: f64,
    k: [Vec<f64>; 7],
    stage: Vec<f64>,
    x5: Vec<f64>,
    h: f64,
}

/// Reasons an adaptive integration stops short.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum AdaptiveError {
    /// The controller needed a step below `1e-14 · |t|` (a discontinuity or stiffness).
    #[error("step size underflow at t = {t} s")]
    StepUnderflow {
        /// Time reached [s].
        t: f64,
    },
    /// The state or its rate became NaN or infinite.
    #[error("non-finite state at t = {t} s")]
    NonFinite {
        /// Time reached [s].
        t: f64,
    },
}

const DP_C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const DP_A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Fifth-order weights (equal to the last row of `DP_A`: first-same-as-last).
const DP_B5: [f64; 7] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
    0.0,
];
/// Embedded fourth-order weights.
const DP_B4: [f64; 7] = [
    5179.0 / 57600.0,
    0.0,
    7571.0 / 16695.0,
    393.0 / 640.0,
    -92097.0 / 339200.0,
    187.0 / 2100.0,
    1.0 / 40.0,
];

impl DormandPrince45 {
    /// Integrator for states of `len` scalars with the given tolerances.
    pub fn new(len: usize, rtol: f64, atol: f64) -> Self {
        Self {
            rtol,
            atol,
            h_max: f64::INFINITY,
            k: std::array::from_fn(|_| vec![0.0; len]),
            stage: vec![0.0; len],
            x5: vec![0.0; len],
            h: 0.0,
        }
    }

    /// Integrate `x` from `t0` to `t1` in place, adapting the step so that the local
    /// error estimate stays below `atol + rtol·|x|` in the RMS norm
    /// (Hairer, Nørsett & Wanner 1993, Eq. II.4.11). Returns the number of accepted steps.
    pub fn integrate<S: System + ?Sized>(
        &mut self,
        system: &S,
        t0: f64,
        t1: f64,
        x: &mut [f64],
    ) -> Result<usize, AdaptiveError> {
        let n = x.len();
        let span = t1 - t0;
        if span <= 0.0 {
            return Ok(0);
        }
        if self.h <= 0.0 || !self.h.is_finite() {
            self.h = (span * 1e-3).min(self.h_max);
        }
        let mut t = t0;
        let mut accepted = 0;
        system.derivative(t, x, &mut self.k[0]);
        while t < t1 {
            let h = self.h.min(t1 - t).min(self.h_max);
            if h < 1e-14 * t.abs().max(1.0) {
                return Err(AdaptiveError::StepUnderflow { t });
            }
            for s in 1..7 {
                for (i, (stage, xi)) in self.stage.iter_mut().zip(x.iter()).enumerate() {
                    let mut acc = 0.0;
                    for (j, a) in DP_A[s][..s].iter().enumerate() {
                        acc += a * self.k[j][i];
                    }
                    *stage = xi + h * acc;
                }
                system.derivative(t + DP_C[s] * h, &self.stage, &mut self.k[s]);
            }
            let mut err2 = 0.0;
            for (i, (x5_out, xi)) in self.x5.iter_mut().zip(x.iter()).enumerate() {
                let mut x5 = *xi;
                let mut e = 0.0;
                for (s, k) in self.k.iter().enumerate() {
                    x5 += h * DP_B5[s] * k[i];
                    e += h * (DP_B5[s] - DP_B4[s]) * k[i];
                }
                *x5_out = x5;
                let scale = self.atol + self.rtol * xi.abs().max(x5.abs());
                err2 += (e / scale).powi(2);
            }
            let err = (err2 / n.max(1) as f64).sqrt();
            if !err.is_finite() {
                if h <= 1e-12 {
                    return Err(AdaptiveError::NonFinite { t });
                }
                self.h = 0.1 * h;
                continue;
            }
            // Step-size controller with safety factor 0.9 and growth in [0.2, 5].
            let factor = (0.9 * err.powf(-0.2)).clamp(0.2, 5.0);
            if err <= 1.0 {
                t += h;
                x.copy_from_slice(&self.x5);
                self.k.swap(0, 6);
                accepted += 1;
                self.h = h * factor;
            } else {
                self.h = h * factor.min(1.0);
            }
        }
        Ok(accepted)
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
    #[test]
    fn dormand_prince_meets_its_tolerance_on_the_oscillator() {
        let sys = Oscillator { omega: 2.0 };
        let mut dp = DormandPrince45::new(2, 1e-10, 1e-12);
        let mut x = [1.0, 0.0];
        let steps = dp.integrate(&sys, 0.0, 5.0, &mut x).unwrap();
        assert!(steps > 10);
        // Global error a few orders above the local tolerance at most (analytic cos).
        assert!((x[0] - (10.0f64).cos()).abs() < 1e-7, "x = {}", x[0]);
        assert!((x[1] + 2.0 * (10.0f64).sin()).abs() < 1e-7, "v = {}", x[1]);
    }
}
