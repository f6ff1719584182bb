//! Turn slip: spin φ and the reduction factors ζ [P2012 §4.3.3, eqs. 4.75–4.106], as
//! MFeval evaluates them (useMode units digit 2).
#![allow(non_snake_case)]

use crate::common::{Common, Zeta, sign_nz};
use crate::conditions::Conditions;
use crate::params::Coefficients;

/// Spin φ and the ζ factors that do not depend on the force results.
pub(crate) fn zeta(c: &Coefficients, s: &Conditions, k: &Common, omega: f64) -> Zeta {
    let t = &c.turn_slip;
    let R0 = c.dimension.unloaded_radius;
    let eps_gamma = t.pecp1 * (1.0 + t.pecp2 * k.dfz); // (4.90)
    let vsy = -s.alpha.tan() * s.vx.abs();
    let mut vc = (s.vx * s.vx + vsy * vsy).sqrt(); // MFeval: V (equation manual), not Vcx
    if s.vx.abs() < c.model.vxlow {
        vc = c.model.vxlow * sign_nz(s.vx); // singularity protection, P2012 p. 184
    }
    let psi_dot = -s.phit * vc; // (4.75)
    // (4.76) without the book's sign flip of the spin term (MFeval: z up road axes).
    let phi = (psi_dot - (1.0 - eps_gamma) * omega * s.gamma.sin()) / vc;
    let Bxp = t.pdxp1 * (1.0 + t.pdxp2 * k.dfz) * (t.pdxp3 * s.kappa).atan().cos(); // (4.106)
    let z1 = (Bxp * R0 * phi).atan().cos(); // (4.105)
    let Byp = t.pdyp1 * (1.0 + t.pdyp2 * k.dfz) * (t.pdyp3 * s.alpha.tan()).atan().cos(); // (4.78)
    let rphi = R0 * phi.abs();
    let z2 = (Byp * (rphi + t.pdyp4 * rphi.sqrt())).atan().cos(); // (4.77)
    let z3 = (t.pkyp1 * R0 * R0 * phi * phi).atan().cos(); // (4.79)
    let z5 = (t.qdtp1 * R0 * phi).atan().cos(); // (4.91)
    let z6 = (t.qbrp1 * R0 * phi).atan().cos(); // (4.102)
    Zeta {
        z1,
        z2,
        z3,
        z5,
        z6,
        phi,
        eps_gamma,
        on: true,
    }
}
