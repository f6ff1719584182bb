//! The vertical contact of the ring: the residual load–deflection characteristic between
//! the belt and the effective road plane, split off the MF Fz(ρ) so that the sidewall
//! spring c_bz and the residual spring in series reproduce the tyre's characteristic
//! (`literature.md` §3.6.5).
//!
//! The MF characteristic is Fz = f·Fz0·[q1·ρt/R0 + q2·(ρt/R0)²] (MF 6.1
//! [B2010 (4)] / [P2012 (A3.3)], f the speed and pressure factor). With the sidewall
//! deflection Fz/c_bz taken off, the residual deflection is ρr = ρt − Fz/c_bz; given
//! ρr the total ρt solves a quadratic, so the residual force is explicit.
//!
//! DEVIATION: the Fx/Fy (Q_FCX, Q_FCY) and camber (Q_CAM*, Q_FYS*) corrections of the
//! MF 6.2 vertical model are not applied to the ring's vertical spring; at zero
//! horizontal force and camber the characteristic is the MF 6.1/6.2 one.

/// The quadratic vertical characteristic and the bottoming spring, in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VerticalCharacteristic {
    /// Unloaded radius R0 [m].
    pub r0: f64,
    /// Nominal load Fz0 [N].
    pub fz0: f64,
    /// Linear term Q_FZ1 [-] (derived from VERTICAL_STIFFNESS when the file has none).
    pub q_fz1: f64,
    /// Quadratic term Q_FZ2 [-].
    pub q_fz2: f64,
    /// Speed effect Q_V2 [-].
    pub q_v2: f64,
    /// Free-radius growth with speed Q_V1 [-].
    pub q_v1: f64,
    /// Free-radius ratio Q_RE0 [-].
    pub q_re0: f64,
    /// Reference speed LONGVL [m/s].
    pub v0: f64,
    /// Pressure effect PFZ1 [-].
    pub pfz1: f64,
    /// Nominal pressure NOMPRES [Pa].
    pub nompres: f64,
    /// Sidewall vertical stiffness c_bz [N/m].
    pub c_bz: f64,
    /// Rim radius plus BOTTOM_OFFST: the loaded radius where bottoming starts [m].
    pub bottom_radius: f64,
    /// BOTTOM_STIFF [N/m].
    pub bottom_stiff: f64,
}

impl VerticalCharacteristic {
    /// Q_FZ1 that makes the tangent stiffness at Fz0 equal `cz` [literature §2.2]:
    /// Q_FZ1 = √((Cz·R0/Fz0)² − 4·Q_FZ2).
    pub fn q_fz1_from_stiffness(cz: f64, r0: f64, fz0: f64, q_fz2: f64) -> f64 {
        let k = cz * r0 / fz0;
        (k * k - 4.0 * q_fz2).max(0.0).sqrt()
    }

    /// Free radius R_Ω at spin rate `omega` [rad/s] [B2010 (1)]: R0·(Q_RE0 + Q_V1·(ΩR0/V0)²).
    pub fn free_radius(&self, omega: f64) -> f64 {
        let w = omega * self.r0 / self.v0;
        self.r0 * (self.q_re0 + self.q_v1 * w * w)
    }

    /// Speed and pressure factor f of the MF characteristic [B2010 (4)].
    fn factor(&self, omega: f64, pressure: f64) -> f64 {
        let dpi = (pressure - self.nompres) / self.nompres;
        (1.0 + self.q_v2 * self.r0 / self.v0 * omega.abs()) * (1.0 + self.pfz1 * dpi)
    }

    /// Total MF load at total deflection `rho` [m] (rim to road), for checks.
    pub fn total_force(&self, rho: f64, omega: f64, pressure: f64) -> f64 {
        let x = rho.max(0.0) / self.r0;
        self.factor(omega, pressure) * self.fz0 * (self.q_fz1 * x + self.q_fz2 * x * x)
    }

    /// Residual normal force [N] and its tangent stiffness [N/m] at residual deflection
    /// `rho_r` (belt to road) [m]; zero when the belt is off the road.
    pub fn residual_force(&self, rho_r: f64, omega: f64, pressure: f64) -> (f64, f64) {
        if rho_r <= 0.0 {
            return (0.0, 0.0);
        }
        let f = self.factor(omega, pressure).max(0.0);
        let alpha = f * self.fz0 * self.q_fz1 / self.r0 / self.c_bz;
        let beta = f * self.fz0 * self.q_fz2 / (self.r0 * self.r0) / self.c_bz;
        let one = 1.0 - alpha;
        let disc = (one * one - 4.0 * beta * rho_r).max(0.0);
        // Stable root of β ρt² − (1 − α) ρt + ρr = 0 (the small one).
        let rho_t = 2.0 * rho_r / (one + disc.sqrt());
        let fz = self.c_bz * (rho_t - rho_r);
        // d ρt/d ρr = 1/((1−α) − 2βρt) and dFz/dρr = c_bz (dρt/dρr − 1).
        let slope = (one - 2.0 * beta * rho_t).max(1e-6);
        (fz, self.c_bz * (1.0 / slope - 1.0))
    }

    /// Bottoming force on the rim [N] when the rim centre is `h_rim` [m] above the road.
    pub fn bottoming_force(&self, h_rim: f64) -> f64 {
        (self.bottom_radius - h_rim).max(0.0) * self.bottom_stiff
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The TNO 205/60R15 values (data/tir/TNO_car205_60R15.tir, [VERTICAL]).
    fn tno() -> VerticalCharacteristic {
        let (r0, fz0, q2, cz) = (0.3135, 4000.0, 15.416, 209_651.5);
        VerticalCharacteristic {
            r0,
            fz0,
            q_fz1: VerticalCharacteristic::q_fz1_from_stiffness(cz, r0, fz0, q2),
            q_fz2: q2,
            q_v2: 0.04663,
            q_v1: 7.724e-4,
            q_re0: 0.9974,
            v0: 16.7,
            pfz1: 0.7097,
            nompres: 220_000.0,
            c_bz: 7.698 * (2.0 * std::f64::consts::PI * 76.63f64).powi(2),
            bottom_radius: 0.1905 + 0.01,
            bottom_stiff: 2.0e6,
        }
    }

    #[test]
    fn q_fz1_matches_the_literature_value() {
        // literature.md §2.2: Q_FZ1 = 14.434 for the TNO tyre.
        assert!((tno().q_fz1 - 14.434).abs() < 2e-3, "{}", tno().q_fz1);
    }

    #[test]
    fn residual_and_sidewall_in_series_give_the_mf_characteristic() {
        let v = tno();
        for rho_r in [0.001, 0.01, 0.02, 0.04] {
            let (fz, _) = v.residual_force(rho_r, 0.0, 220_000.0);
            let rho_t = rho_r + fz / v.c_bz;
            let mf = v.total_force(rho_t, 0.0, 220_000.0);
            assert!((fz / mf - 1.0).abs() < 1e-12, "{rho_r}: {fz} vs {mf}");
        }
        assert_eq!(v.residual_force(-0.01, 0.0, 220_000.0).0, 0.0);
    }

    #[test]
    fn series_tangent_stiffness_at_nominal_load_is_cz() {
        // Find ρr at Fz0, then 1/(1/c_r,t + 1/c_bz) must equal VERTICAL_STIFFNESS.
        let v = tno();
        let (mut lo, mut hi) = (0.0, 0.1);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if v.residual_force(mid, 0.0, 220_000.0).0 > 4000.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let (_, kr) = v.residual_force(lo, 0.0, 220_000.0);
        let cz = 1.0 / (1.0 / kr + 1.0 / v.c_bz);
        assert!((cz / 209_651.5 - 1.0).abs() < 1e-6, "{cz}");
    }
}
