//! The contact frame W of a wheel on an effective road plane: forward and lateral axes
//! in the plane, the road normal, the radial direction to the contact point and the
//! inclination (ISO 8855 / ISO-W; Pacejka 2012 §2.2).

use ringtire_core::Vec3;

/// Geometry of the contact with the effective plane (frame W of the carrier).
pub(crate) struct ContactGeometry {
    /// Forward unit vector of W (in the plane, in the wheel plane), in E.
    pub x_w: Vec3,
    /// Lateral unit vector of W (in the plane, to the left), in E.
    pub y_w: Vec3,
    /// Upward plane normal (W z), in E.
    pub n: Vec3,
    /// Radial unit vector in the wheel plane from the centre towards the road.
    pub r_dir: Vec3,
    /// Inclination γ of the wheel to the plane (ISO-W) [rad].
    pub gamma: f64,
    /// cos γ.
    pub cos_gamma: f64,
}

impl ContactGeometry {
    /// The frame of a wheel with spin axis `e_yc` (in E) on a plane with upward normal `n`.
    #[inline]
    pub fn new(e_yc: &Vec3, n: &Vec3) -> Self {
        let sin_g = e_yc.dot(n).clamp(-1.0, 1.0);
        let cos_g = (1.0 - sin_g * sin_g).sqrt();
        let x_raw = e_yc.cross(n);
        let x_w = if cos_g > 1e-9 {
            x_raw / cos_g
        } else {
            Vec3::x()
        };
        let y_w = n.cross(&x_w);
        let r_dir = if cos_g > 1e-9 {
            (e_yc * sin_g - n) / cos_g
        } else {
            -n
        };
        Self {
            x_w,
            y_w,
            n: *n,
            r_dir,
            gamma: sin_g.asin(),
            cos_gamma: cos_g,
        }
    }
}
