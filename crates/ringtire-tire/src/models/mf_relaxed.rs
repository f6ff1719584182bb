//! The Magic Formula with first-order relaxation of the slips at a single contact point
//! (the MF-Tyre "transient" tyre without a belt): σx·dκ'/dt + |Vx|·κ' = −Vsx and
//! σy·dα'/dt + |Vx|·α' = Vsy [P2012 (7.9)–(7.10), §7.2], with σx = Kxκ/Cx and
//! σy = Kyα/Cy at the current load [B2010 (19)].

use ringtire_core::{Channel, OdeState};
use ringtire_mf::{MagicFormula, MfOptions};

use super::point_contact::PointContact;
use crate::ring::{SlipLimits, lagged_forces, low_speed_blend};
use crate::tire::{MassProperties, Tire, TireInput, TireOutput};

/// State of the relaxed MF tyre: the lagged slips.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RelaxedState {
    /// Lagged slip ratio κ' [-].
    pub kappa: f64,
    /// Lagged slip angle α' [rad].
    pub alpha: f64,
}

impl OdeState for RelaxedState {
    const LEN: usize = 2;
    fn layout(prefix: &str, out: &mut Vec<Channel>) {
        out.push(Channel::new(format!("{prefix}slip.kappa"), "-"));
        out.push(Channel::new(format!("{prefix}slip.alpha"), "rad"));
    }
    fn pack(&self, out: &mut [f64]) {
        out[0] = self.kappa;
        out[1] = self.alpha;
    }
    fn unpack(src: &[f64]) -> Self {
        Self {
            kappa: src[0],
            alpha: src[1],
        }
    }
}

/// MF tyre with first-order slip relaxation.
#[derive(Debug, Clone)]
pub struct MfRelaxed {
    mf: MagicFormula,
    limits: SlipLimits,
    vxlow: f64,
    damp_vlow: f64,
}

impl MfRelaxed {
    /// The tyre of `mf`'s property file.
    pub fn new(mf: MagicFormula) -> Self {
        let options = MfOptions {
            limits: false,
            ..mf.options()
        };
        let mf = mf.with_options(options);
        let limits = SlipLimits::of(&mf);
        let c = &mf.params().c;
        let vxlow = c.model.vxlow.max(1e-3);
        let damp_vlow = c.structural.damp_vlow;
        Self {
            mf,
            limits,
            vxlow,
            damp_vlow,
        }
    }
}

impl Tire for MfRelaxed {
    type State = RelaxedState;

    fn initial_state(&self, _input: &TireInput) -> RelaxedState {
        RelaxedState::default()
    }

    fn evaluate(&self, s: &RelaxedState, input: &TireInput) -> (RelaxedState, TireOutput) {
        let inflation = self.mf.params().c.operating_conditions.inflpres;
        let pc = PointContact::new(&self.mf, input, inflation);
        let speed = pc.vcx.abs();
        if pc.fz <= 0.0 {
            let rate = speed.max(self.vxlow) / 0.1;
            let ds = RelaxedState {
                kappa: -rate * s.kappa,
                alpha: -rate * s.alpha,
            };
            return (
                ds,
                pc.output(&self.mf, 0.0, 0.0, 0.0, 0.0, 0.0, s.kappa, s.alpha),
            );
        }
        let (sigma_x, sigma_y) = self.mf.relaxation_lengths(pc.fz, pc.geo.gamma, pc.pressure);
        let (sigma_x, sigma_y) = (sigma_x.max(0.005), sigma_y.max(0.005));
        let f = lagged_forces(
            &self.mf,
            &self.limits,
            self.vxlow,
            pc.fz,
            s.kappa,
            s.alpha,
            s.alpha,
            pc.geo.gamma,
            pc.vcx,
            input.omega_rim,
            pc.pressure,
        );
        // DAMP_VLOW: extra damping on the slip velocity below VXLOW, proportional to the
        // standstill stiffness K/σ (.tir comment "proportional to stiffness").
        let blend = low_speed_blend(pc.vcx, self.vxlow);
        let fx = f.fx - self.damp_vlow * blend * f.kxk.abs() / sigma_x * pc.vsx;
        let fy = f.fy - self.damp_vlow * blend * f.kya.abs() / sigma_y * pc.vcy;
        let ds = RelaxedState {
            kappa: (-pc.vsx - speed * s.kappa) / sigma_x,
            alpha: (pc.vcy - speed * s.alpha) / sigma_y,
        };
        let mu = input.plane.friction.max(0.0);
        let out = pc.output(
            &self.mf,
            fx * mu,
            fy * mu,
            f.mx * mu,
            f.my * mu,
            f.mz * mu,
            s.kappa,
            s.alpha,
        );
        (ds, out)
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
