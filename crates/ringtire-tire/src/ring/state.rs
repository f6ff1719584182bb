//! The rigid-ring tyre's state: belt pose and velocity, contact-body deflections and the
//! lagged slips, packed for the integrator in the order of [`RingState::layout`].

use ringtire_core::{Channel, OdeState, Vec3};

/// State of the rigid-ring tyre.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RingState {
    /// Belt-centre displacement relative to the rim centre, in the carrier frame C [m].
    pub belt_offset: Vec3,
    /// Belt-centre velocity in the earth frame E [m/s].
    pub belt_velocity: Vec3,
    /// Belt rotation relative to the rim (small angles about C x, y, z: camber γ_b,
    /// wind-up θ_b, yaw ψ_b) [rad].
    pub belt_rotation: Vec3,
    /// Belt angular velocity in E, spin included [rad/s].
    pub belt_rate: Vec3,
    /// Contact-body deflection relative to the belt's contact point: x, y in the contact
    /// frame W [m], yaw ψ_rc [rad] (seed Eq. 6–7).
    pub contact: Vec3,
    /// Lagged slip ratio κ' [-] (seed Eq. 9).
    pub kappa: f64,
    /// Lagged slip angle α' [rad] (seed Eq. 9).
    pub alpha: f64,
    /// Lagged trail slip angle α_t' [rad] (seed Eq. 9).
    pub alpha_trail: f64,
    /// Lagged inclination γ' [rad] (seed Eq. 9).
    pub gamma: f64,
}

const NAMES: [(&str, &str); RingState::LEN] = [
    ("belt.x", "m"),
    ("belt.y", "m"),
    ("belt.z", "m"),
    ("belt.vx", "m/s"),
    ("belt.vy", "m/s"),
    ("belt.vz", "m/s"),
    ("belt.camber", "rad"),
    ("belt.windup", "rad"),
    ("belt.yaw", "rad"),
    ("belt.wx", "rad/s"),
    ("belt.wy", "rad/s"),
    ("belt.wz", "rad/s"),
    ("contact.x", "m"),
    ("contact.y", "m"),
    ("contact.yaw", "rad"),
    ("slip.kappa", "-"),
    ("slip.alpha", "rad"),
    ("slip.alpha_trail", "rad"),
    ("slip.gamma", "rad"),
];

impl OdeState for RingState {
    const LEN: usize = 19;

    fn layout(prefix: &str, out: &mut Vec<Channel>) {
        for (name, unit) in &NAMES {
            out.push(Channel::new(format!("{prefix}{name}"), unit));
        }
    }

    #[inline]
    fn pack(&self, out: &mut [f64]) {
        // One bounds check for the whole state.
        let out: &mut [f64; Self::LEN] =
            (&mut out[..Self::LEN]).try_into().expect("a slice of LEN");
        let v = [
            self.belt_offset,
            self.belt_velocity,
            self.belt_rotation,
            self.belt_rate,
            self.contact,
        ];
        for (i, vec) in v.iter().enumerate() {
            out[3 * i..3 * i + 3].copy_from_slice(vec.as_slice());
        }
        out[15] = self.kappa;
        out[16] = self.alpha;
        out[17] = self.alpha_trail;
        out[18] = self.gamma;
    }

    #[inline]
    fn unpack(src: &[f64]) -> Self {
        let src: &[f64; Self::LEN] = src[..Self::LEN].try_into().expect("a slice of LEN");
        let v = |i: usize| Vec3::new(src[3 * i], src[3 * i + 1], src[3 * i + 2]);
        Self {
            belt_offset: v(0),
            belt_velocity: v(1),
            belt_rotation: v(2),
            belt_rate: v(3),
            contact: v(4),
            kappa: src[15],
            alpha: src[16],
            alpha_trail: src[17],
            gamma: src[18],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pack_unpack_round_trip_and_layout_length() {
        let s = RingState {
            belt_offset: Vec3::new(1.0, 2.0, 3.0),
            belt_velocity: Vec3::new(4.0, 5.0, 6.0),
            belt_rotation: Vec3::new(7.0, 8.0, 9.0),
            belt_rate: Vec3::new(10.0, 11.0, 12.0),
            contact: Vec3::new(13.0, 14.0, 15.0),
            kappa: 16.0,
            alpha: 17.0,
            alpha_trail: 18.0,
            gamma: 19.0,
        };
        let mut buf = [0.0; RingState::LEN];
        s.pack(&mut buf);
        assert_eq!(RingState::unpack(&buf), s);
        let mut layout = Vec::new();
        RingState::layout("tire.", &mut layout);
        assert_eq!(layout.len(), RingState::LEN);
        assert_eq!(layout[15].header(), "tire.slip.kappa[-]");
    }
}
