//! The steady-state Magic Formula behind the [`Tire`] trait: slips from the contact
//! point's velocities at every instant, no state.

use ringtire_mf::{MagicFormula, MfInput};

use super::point_contact::PointContact;
use crate::tire::{MassProperties, Tire, TireInput, TireOutput};

/// Steady-state MF tyre (MFeval conventions, the file's limits and low-speed model on).
#[derive(Debug, Clone)]
pub struct MfSteady {
    mf: MagicFormula,
}

impl MfSteady {
    /// The tyre of `mf`'s property file.
    pub fn new(mf: MagicFormula) -> Self {
        Self { mf }
    }
}

impl Tire for MfSteady {
    type State = ();

    fn initial_state(&self, _input: &TireInput) {}

    fn evaluate(&self, _state: &(), input: &TireInput) -> ((), TireOutput) {
        let inflation = self.mf.params().c.operating_conditions.inflpres;
        let pc = PointContact::new(&self.mf, input, inflation);
        if pc.fz <= 0.0 {
            return ((), pc.output(&self.mf, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0));
        }
        // tan α = Vsy/|Vx| [P2012 (2.12)]; κ = −Vsx/Vx with the signed speed, the
        // convention the MF's backward-speed rule (Fx sign flip for Vx < 0, MFeval) is
        // made for: a locked wheel has κ = −1 in either direction. Below VXLOW the
        // denominator is held at VXLOW (DEVIATION: MFeval divides by Vx and then
        // reduces κ, α).
        let vxlow = self.mf.params().c.model.vxlow.max(1e-3);
        let denom = pc.vcx.abs().max(vxlow);
        let kappa = -pc.vsx / (denom * if pc.vcx < 0.0 { -1.0 } else { 1.0 });
        let alpha = (pc.vcy / denom).atan();
        let f = self.mf.forces(&MfInput {
            fz: pc.fz,
            kappa,
            alpha,
            gamma: pc.geo.gamma,
            phit: 0.0,
            vx: pc.vcx,
            p: Some(pc.pressure),
            omega: Some(input.omega_rim),
        });
        let mu = input.plane.friction.max(0.0);
        let out = pc.output(
            &self.mf,
            f.fx * mu,
            f.fy * mu,
            f.mx * mu,
            f.my * mu,
            f.mz * mu,
            kappa,
            alpha,
        );
        ((), out)
    }

    fn rim_share(&self) -> MassProperties {
        let i = &self.mf.params().c.inertia;
        MassProperties {
            mass: i.mass,
            i_diametral: i.ixx,
            i_polar: i.iyy,
        }
    }
}
