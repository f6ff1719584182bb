//! Operating conditions: the user's input, the file's validity limits (clamped, with a
//! flag, as MF-Tyre and MFeval do), and the low-speed reduction below VXLOW
//! (MFeval `Solver.parseInputs`).

use crate::params::{Coefficients, MfParams};

/// One operating point, in ISO-W at the contact point with MF-Tyre / MFeval sign
/// conventions (`design.md` §1): κ = −Vsx/|Vx|, tan α = Vsy/|Vx|.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MfInput {
    /// Vertical load Fz [N] (negative is taken as 0: wheel off the ground).
    pub fz: f64,
    /// Longitudinal slip κ [-] (−1 = locked wheel).
    pub kappa: f64,
    /// Slip angle α [rad].
    pub alpha: f64,
    /// Inclination (camber) angle γ [rad].
    pub gamma: f64,
    /// Turn slip φt [1/m] (used only with [`crate::MfOptions::turn_slip`]).
    pub phit: f64,
    /// Longitudinal speed of the wheel centre Vx [m/s] (negative = rolling backwards).
    pub vx: f64,
    /// Inflation pressure [Pa]; `None` (or 0) takes the file's INFLPRES.
    pub p: Option<f64>,
    /// Wheel spin rate Ω [rad/s]; `None` (or 0) estimates it from Vx, κ and Re as MFeval does.
    pub omega: Option<f64>,
}

impl MfInput {
    /// Free rolling at `fz` [N] and `vx` [m/s], no slip, no camber.
    pub fn new(fz: f64, vx: f64) -> Self {
        Self {
            fz,
            kappa: 0.0,
            alpha: 0.0,
            gamma: 0.0,
            phit: 0.0,
            vx,
            p: None,
            omega: None,
        }
    }

    /// The same point with slip `kappa` [-] and slip angle `alpha` [rad].
    pub fn with_slip(self, kappa: f64, alpha: f64) -> Self {
        Self {
            kappa,
            alpha,
            ..self
        }
    }

    /// The same point with inclination `gamma` [rad].
    pub fn with_camber(self, gamma: f64) -> Self {
        Self { gamma, ..self }
    }

    /// The same point at pressure `p` [Pa].
    pub fn with_pressure(self, p: f64) -> Self {
        Self { p: Some(p), ..self }
    }
}

/// Which validity limits of the file an evaluation hit (the value was clamped), and
/// whether the low-speed model was active. A plain bit set: no allocation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LimitFlags(pub u16);

impl LimitFlags {
    /// α < ALPMIN, clamped.
    pub const ALPHA_LOW: u16 = 1 << 0;
    /// α > ALPMAX, clamped.
    pub const ALPHA_HIGH: u16 = 1 << 1;
    /// γ < CAMMIN, clamped.
    pub const GAMMA_LOW: u16 = 1 << 2;
    /// γ > CAMMAX, clamped.
    pub const GAMMA_HIGH: u16 = 1 << 3;
    /// Fz < FZMIN (moments use FZMIN).
    pub const FZ_LOW: u16 = 1 << 4;
    /// Fz > FZMAX, clamped.
    pub const FZ_HIGH: u16 = 1 << 5;
    /// p < PRESMIN, clamped.
    pub const P_LOW: u16 = 1 << 6;
    /// p > PRESMAX, clamped.
    pub const P_HIGH: u16 = 1 << 7;
    /// κ < KPUMIN, clamped.
    pub const KAPPA_LOW: u16 = 1 << 8;
    /// κ > KPUMAX, clamped.
    pub const KAPPA_HIGH: u16 = 1 << 9;
    /// |Vx| ≤ VXLOW: low-speed reduction active.
    pub const LOW_SPEED: u16 = 1 << 10;

    const NAMES: [&'static str; 11] = [
        "slip angle below ALPMIN (clamped)",
        "slip angle above ALPMAX (clamped)",
        "inclination below CAMMIN (clamped)",
        "inclination above CAMMAX (clamped)",
        "vertical load below FZMIN (moments use FZMIN)",
        "vertical load above FZMAX (clamped)",
        "pressure below PRESMIN (clamped)",
        "pressure above PRESMAX (clamped)",
        "slip ratio below KPUMIN (clamped)",
        "slip ratio above KPUMAX (clamped)",
        "speed below VXLOW (low-speed model active)",
    ];

    /// True if no flag is set.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// True if `flag` (one of the constants) is set.
    pub fn contains(self, flag: u16) -> bool {
        self.0 & flag != 0
    }

    /// The union of two flag sets.
    pub fn union(self, other: LimitFlags) -> LimitFlags {
        LimitFlags(self.0 | other.0)
    }

    /// A description of each set flag.
    pub fn descriptions(self) -> impl Iterator<Item = &'static str> {
        Self::NAMES
            .iter()
            .enumerate()
            .filter(move |(i, _)| self.0 & (1 << i) != 0)
            .map(|(_, n)| *n)
    }
}

/// The inputs as the equations use them.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Conditions {
    /// Fz ≥ 0, clamped to FZMAX when limits are on [N].
    pub fz: f64,
    /// Fz raised to FZMIN when limits are on (0 if Fz ≤ 0), for Mz and the 6.1 radius [N].
    pub fz_low: f64,
    /// Fz ≥ 0 without limits [N].
    pub fz_u: f64,
    /// κ after low-speed reduction and clamping [-].
    pub kappa: f64,
    /// κ as given [-].
    pub kappa_u: f64,
    /// α after low-speed reduction and clamping [rad].
    pub alpha: f64,
    /// γ after clamping [rad].
    pub gamma: f64,
    /// φt after the cos α factor, low-speed reduction and the sign of Vx [1/m].
    pub phit: f64,
    /// Vx as given [m/s].
    pub vx: f64,
    /// Pressure after clamping [Pa].
    pub p: f64,
    /// Smooth low-speed factor on the shifts, trail and residual moment (1 above VXLOW).
    pub smooth: f64,
    /// Limits hit.
    pub flags: LimitFlags,
}

impl Conditions {
    /// MFeval `parseInputs` (steady state, called from MATLAB: userDynamics = 0).
    #[inline(always)]
    pub fn new(params: &MfParams, input: &MfInput, limits: bool) -> Self {
        let c = &params.c;
        let fz_u = input.fz.max(0.0);
        let p = match input.p {
            Some(p) if p != 0.0 => p,
            _ => c.operating_conditions.inflpres,
        };
        let mut s = Conditions {
            fz: fz_u,
            fz_low: fz_u,
            fz_u,
            kappa: input.kappa,
            kappa_u: input.kappa,
            alpha: input.alpha,
            gamma: input.gamma,
            phit: input.phit,
            vx: input.vx,
            p,
            smooth: 1.0,
            flags: LimitFlags::default(),
        };
        if !limits {
            return s;
        }
        let mut flags = 0u16;
        let vx = input.vx;
        let vxlow = c.model.vxlow;
        if s.phit != 0.0 {
            s.phit *= input.alpha.cos(); // MFeval: "empirically discovered"
        }
        if vx.abs() <= vxlow {
            flags |= LimitFlags::LOW_SPEED;
            let linear = (vx / vxlow).abs();
            s.smooth = 1.0 - 0.5 * (1.0 + (std::f64::consts::PI * vx / vxlow).cos());
            s.phit *= linear;
            s.kappa *= linear;
        }
        if vx < 0.0 {
            s.phit = -s.phit;
        }
        let mut limit = |(limited, flag): (f64, u16)| {
            flags |= flag;
            limited
        };
        s.alpha = limit(limited_alpha(c, input.alpha, vx));
        let (incl, pres, slip) = (&c.inclination_range, &c.pressure_range, &c.long_slip_range);
        s.gamma = limit(clamped(
            s.gamma,
            (incl.cammin, incl.cammax),
            (LimitFlags::GAMMA_LOW, LimitFlags::GAMMA_HIGH),
        ));
        s.p = limit(clamped(
            s.p,
            (pres.presmin, pres.presmax),
            (LimitFlags::P_LOW, LimitFlags::P_HIGH),
        ));
        s.kappa = limit(clamped(
            s.kappa,
            (slip.kpumin, slip.kpumax),
            (LimitFlags::KAPPA_LOW, LimitFlags::KAPPA_HIGH),
        ));
        if s.fz > c.load_range.fzmax {
            s.fz = c.load_range.fzmax;
            flags |= LimitFlags::FZ_HIGH;
        }
        s.fz_low = s.fz;
        if s.fz < c.load_range.fzmin {
            s.fz_low = c.load_range.fzmin;
            flags |= LimitFlags::FZ_LOW;
        }
        s.flags = LimitFlags(flags);
        s
    }
}

/// `v` clamped to `[lo, hi]`, with the flag of the bound it was clamped to (0 within;
/// NaN stays NaN): `flags` are the (below, above) pair.
#[inline(always)]
fn clamped(v: f64, (lo, hi): (f64, f64), flags: (u16, u16)) -> (f64, u16) {
    if v < lo {
        (lo, flags.0)
    } else if v > hi {
        (hi, flags.1)
    } else {
        (v, 0)
    }
}

/// α reduced below VXLOW with the slip speed, then clamped to [ALPMIN, ALPMAX] (MFeval
/// `parseInputs`), with the flag of the clamp.
#[inline(always)]
pub(crate) fn limited_alpha(c: &Coefficients, alpha: f64, vx: f64) -> (f64, u16) {
    let vxlow = c.model.vxlow;
    let mut limited = alpha;
    if vx.abs() < vxlow {
        let speed_sum = vx.abs() + (alpha.tan() * vx).abs();
        if speed_sum < vxlow {
            limited *= speed_sum / vxlow;
        }
    }
    let range = &c.slip_angle_range;
    clamped(
        limited,
        (range.alpmin, range.alpmax),
        (LimitFlags::ALPHA_LOW, LimitFlags::ALPHA_HIGH),
    )
}
