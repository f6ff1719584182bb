//! Kinematics and the vertical load of a single contact point below the wheel centre,
//! shared by the MF tyres without a belt.

use ringtire_core::Vec3;
use ringtire_mf::{MagicFormula, VerticalState};

use crate::geometry::ContactGeometry;
use crate::tire::{ContactOutput, TireInput, TireOutput};

/// The contact point of a wheel without a belt: geometry, load and slip velocities.
pub(crate) struct PointContact {
    pub geo: ContactGeometry,
    /// Wheel centre to contact point, in E [m].
    pub lever: Vec3,
    /// Normal load Fz [N] (0 off the ground).
    pub fz: f64,
    /// Loaded radius (wheel centre to plane along the wheel plane) [m].
    pub rl: f64,
    /// Forward speed of the contact point Vcx [m/s].
    pub vcx: f64,
    /// Lateral velocity of the contact point Vcy (= Vsy) [m/s].
    pub vcy: f64,
    /// Longitudinal slip velocity Vsx = Vcx − Re·Ω [m/s].
    pub vsx: f64,
    /// Effective rolling radius [m].
    pub re: f64,
    /// Pressure used [Pa].
    pub pressure: f64,
}

impl PointContact {
    /// Geometry, MF vertical load (with VERTICAL_DAMPING on the deflection rate) and
    /// slip velocities at `input` [P2012 §2.2, (2.5)].
    #[inline]
    pub fn new(mf: &MagicFormula, input: &TireInput, inflation: f64) -> Self {
        let r = input.r_EC;
        let e_yc = r * Vec3::y();
        let geo = ContactGeometry::new(&e_yc, input.plane.n_R_E.as_ref());
        let pressure = crate::ring::pressure_or(input.pressure, inflation);
        let h = (input.p_EC_E - input.plane.p_ER_E).dot(&geo.n);
        let touching = geo.cos_gamma > 0.2;
        let rl = if touching {
            h / geo.cos_gamma
        } else {
            f64::INFINITY
        };
        let st = VerticalState {
            gamma: geo.gamma,
            omega: input.omega_rim,
            p: pressure,
            fx: 0.0,
            fy: 0.0,
        };
        // R_Ω once for the load and the rolling radius. The load at rl itself, not at
        // R_Ω − (R_Ω − rl): the same number wherever rl ≥ R_Ω/2 (Sterbenz: both
        // differences exact).
        let r_omega = mf.free_radius(input.omega_rim);
        let fz_el = if touching && rl < r_omega {
            mf.vertical_load_at_radius(rl, r_omega, &st)
        } else {
            0.0
        };
        let damping = mf.params().c.vertical.vertical_damping;
        let fz = if fz_el > 0.0 {
            (fz_el - damping * input.v_EC_E.dot(&geo.n)).max(0.0)
        } else {
            0.0
        };
        let lever = if touching {
            geo.r_dir * rl
        } else {
            Vec3::zeros()
        };
        let v_p = input.v_EC_E + input.w_EC_E.cross(&lever);
        let vcx = v_p.dot(&geo.x_w);
        let vcy = v_p.dot(&geo.y_w);
        let re = mf.effective_rolling_radius_from(fz, r_omega, pressure);
        Self {
            geo,
            lever,
            fz,
            rl,
            vcx,
            vcy,
            vsx: vcx - re * input.omega_rim,
            re,
            pressure,
        }
    }

    /// The hub wrench and diagnostics of contact forces (fx, fy, mx, my, mz) in W.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn output(
        &self,
        mf: &MagicFormula,
        fx: f64,
        fy: f64,
        mx: f64,
        my: f64,
        mz: f64,
        kappa: f64,
        alpha: f64,
    ) -> TireOutput {
        let g = &self.geo;
        let f = g.x_w * fx + g.y_w * fy + g.n * self.fz;
        let m = g.x_w * mx + g.y_w * my + g.n * mz + self.lever.cross(&f);
        let (a, b) = if self.fz > 0.0 {
            mf.contact_patch(self.fz, self.pressure)
        } else {
            (0.0, 0.0)
        };
        TireOutput {
            f_hub_E: f,
            m_hub_E: m,
            contact: ContactOutput {
                fx,
                fy,
                fz: self.fz,
                mx,
                my,
                mz,
                kappa,
                alpha,
                gamma: g.gamma,
                vx: self.vcx,
                a,
                b,
                re: self.re,
                rl: if self.rl.is_finite() { self.rl } else { 0.0 },
                // where `vertical_load_at_radius` adds the bottoming spring
                bottomed: self.rl < mf.params().c.bottom_radius(),
            },
            belt_deflection: [0.0; 6],
            contact_deflection: [0.0; 3],
        }
    }
}
