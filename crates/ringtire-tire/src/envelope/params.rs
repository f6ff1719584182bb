//! Parameters of the tandem elliptical cam model (.tir `[CONTACT_PATCH]` section).

use ringtire_mf::MfParams;
use thiserror::Error;

/// Why a set of enveloping parameters was rejected.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum EnvelopeError {
    /// A length, order or factor that must be positive and finite is not.
    #[error("enveloping parameter {key} = {value} must be positive and finite")]
    NotPositive {
        /// The .tir key (or field) at fault.
        key: &'static str,
        /// The value found.
        value: f64,
    },
    /// The longest front–rear cam spacing is shorter than the node spacing.
    #[error(
        "ELLIPS_SHIFT·2·ELLIPS_LENGTH·R0 = {spacing} m, the longest cam spacing, must be at \
         least the node spacing ROAD_INCREMENT/{per_sample} = {node} m"
    )]
    SpacingBelowNodes {
        /// The longest cam spacing [m].
        spacing: f64,
        /// The node spacing [m].
        node: f64,
        /// Nodes per road sample.
        per_sample: usize,
    },
    /// A cam count outside its allowed range.
    #[error("enveloping parameter {key} = {value} must be an integer in {min}..={max}")]
    BadCount {
        /// The .tir key (or field) at fault.
        key: &'static str,
        /// The value found.
        value: f64,
        /// Smallest allowed count.
        min: usize,
        /// Largest allowed count.
        max: usize,
    },
}

/// Largest number of cams in either direction (keeps the per-step work bounded).
pub const MAX_CAMS: usize = 64;

/// The enveloping model's parameters, all in SI units.
///
/// From a .tir file (MF-Swift naming): `a_e = ELLIPS_LENGTH·R0`, `b_e = ELLIPS_HEIGHT·R0`,
/// `c_e = ELLIPS_ORDER`, `p_ls = ELLIPS_SHIFT`, `max_step = ELLIPS_MAX_STEP`,
/// `road_increment = ROAD_INCREMENT`, `n_width = ELLIPS_NWIDTH`,
/// `n_length = ELLIPS_NLENGTH` (literature.md §1.1, §5.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvelopeParams {
    /// Cam half-length a_e [m].
    pub a_e: f64,
    /// Cam half-height b_e [m].
    pub b_e: f64,
    /// Super-ellipse order c_e [-].
    pub c_e: f64,
    /// Front–rear cam spacing factor p_ls [-]: l_s = p_ls·2a(Fz) (seed, after Eq. 1).
    pub p_ls: f64,
    /// Largest step a cam can climb, which sets its road search window [m].
    pub max_step: f64,
    /// Road sampling step along each cam row [m].
    pub road_increment: f64,
    /// Number of cam rows across the contact width (lateral positions) [-].
    pub n_width: usize,
    /// Number of cams along the contact length in each row, front and rear included [-].
    pub n_length: usize,
}

impl EnvelopeParams {
    /// The parameters of `TNO_car205_60R15.tir` (R0 = 0.3135 m; literature.md §1.1).
    pub fn tno_205_60r15() -> Self {
        let r0 = 0.3135;
        Self {
            a_e: 1.4634 * r0,
            b_e: 0.9551 * r0,
            c_e: 1.5257,
            p_ls: 0.8328,
            max_step: 0.025,
            road_increment: 0.01,
            n_width: 10,
            n_length: 10,
        }
    }

    /// The MF-Swift defaults used by MFeval and Adams when a .tir omits the keys
    /// (ELLIPS_LENGTH = ELLIPS_HEIGHT = 1, ORDER 1.8, SHIFT 0.8, MAX_STEP 0.025 m,
    /// ROAD_INCREMENT 0.01 m, 10 × 10 cams; literature.md §1.1), for a tire of
    /// unloaded radius `r0` [m].
    pub fn swift_defaults(r0: f64) -> Self {
        Self {
            a_e: r0,
            b_e: r0,
            c_e: 1.8,
            p_ls: 0.8,
            max_step: 0.025,
            road_increment: 0.01,
            n_width: 10,
            n_length: 10,
        }
    }

    /// The parameters of a .tir file (`[CONTACT_PATCH]` ELLIPS_*, `[MODEL]`
    /// ROAD_INCREMENT, scaled by `[DIMENSION]` UNLOADED_RADIUS), validated. Missing keys
    /// take the reader's MF-Swift defaults.
    pub fn from_tir(tir: &MfParams) -> Result<Self, EnvelopeError> {
        let c = &tir.c;
        let r0 = c.dimension.unloaded_radius;
        let cp = &c.contact_patch;
        let count = |key: &'static str, v: f64, min: usize| -> Result<usize, EnvelopeError> {
            if v.fract() == 0.0 && v >= min as f64 && v <= MAX_CAMS as f64 {
                Ok(v as usize)
            } else {
                Err(EnvelopeError::BadCount {
                    key,
                    value: v,
                    min,
                    max: MAX_CAMS,
                })
            }
        };
        let p = Self {
            a_e: cp.ellips_length * r0,
            b_e: cp.ellips_height * r0,
            c_e: cp.ellips_order,
            p_ls: cp.ellips_shift,
            max_step: cp.ellips_max_step,
            road_increment: c.model.road_increment,
            n_width: count("ELLIPS_NWIDTH", cp.ellips_nwidth, 1)?,
            n_length: count("ELLIPS_NLENGTH", cp.ellips_nlength, 2)?,
        };
        p.validate()?;
        Ok(p)
    }

    /// Check every value; the model runs only on validated parameters.
    pub fn validate(&self) -> Result<(), EnvelopeError> {
        for (key, value) in [
            ("ELLIPS_LENGTH", self.a_e),
            ("ELLIPS_HEIGHT", self.b_e),
            ("ELLIPS_ORDER", self.c_e),
            ("ELLIPS_SHIFT", self.p_ls),
            ("ELLIPS_MAX_STEP", self.max_step),
            ("ROAD_INCREMENT", self.road_increment),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(EnvelopeError::NotPositive { key, value });
            }
        }
        let (spacing, node) = (
            self.p_ls * 2.0 * self.a_e,
            self.road_increment / super::FINE_PER_SAMPLE as f64,
        );
        if spacing < node {
            return Err(EnvelopeError::SpacingBelowNodes {
                spacing,
                node,
                per_sample: super::FINE_PER_SAMPLE,
            });
        }
        for (key, value, min) in [
            ("ELLIPS_NWIDTH", self.n_width, 1),
            ("ELLIPS_NLENGTH", self.n_length, 2),
        ] {
            if !(min..=MAX_CAMS).contains(&value) {
                return Err(EnvelopeError::BadCount {
                    key,
                    value: value as f64,
                    min,
                    max: MAX_CAMS,
                });
            }
        }
        Ok(())
    }
}
