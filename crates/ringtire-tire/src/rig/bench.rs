//! Speed figure for `ringtire bench`: the rigid-ring tyre on the rig on a flat road.

use ringtire_core::fastest_rate;
use ringtire_mf::MagicFormula;

use super::{Rig, RigConfig, Schedule};
use crate::ring::{RigidRing, RingOverrides};
use crate::tire::EffectivePlane;

/// The TNO 205/60R15 of the seed's validation, embedded so the benchmark needs no file.
const BENCH_TIR: &str = include_str!("../../../../data/tir/TNO_car205_60R15.tir");

/// The Magic Formula of the embedded TNO 205/60R15 (the tyre of every speed figure).
pub(crate) fn bench_mf() -> MagicFormula {
    MagicFormula::from_tir_str(BENCH_TIR, "TNO_car205_60R15.tir").expect("embedded file parses")
}

/// The integrator step the flat rig is timed at (and recommended at): RK4, 1.9 ms [s].
/// Halving it changes the forces after a brake-torque step by 0.43 % RMS (limit 0.5 %);
/// stable while the stiffest eigenvalue (slip lags and residual relaxation, growing with
/// |Vx|/σc) stays within 2.78/h: to about 140 km/h at 1000 N, beyond 200 km/h at 4000 N
/// (`docs/rigid-ring.md` §5). Uneven roads: `envelope::bench::STEP_S`.
pub const RECOMMENDED_STEP_S: f64 = 1.9e-3;

/// Real-time factor (simulated time / time spent) of the rigid-ring tyre on the rig, flat
/// road, 39 km/h, 4000 N, 1° slip angle, wheel spinning freely, RK4 at
/// [`RECOMMENDED_STEP_S`], measured single-threaded for about 1.5 s of wall time in runs
/// of 1000 steps: the fastest run ([`fastest_rate`]).
pub fn rig_flat_rtf() -> f64 {
    let ring = RigidRing::new(bench_mf(), &RingOverrides::default()).expect("ring parameters");
    let config = RigConfig {
        fz_n: Some(Schedule::Constant(4000.0)),
        slip_angle_deg: Schedule::Constant(1.0),
        ..RigConfig::at_speed(39.0)
    };
    let mut rig = Rig::new(ring, config, EffectivePlane::level(0.0)).expect("rig");
    let rtf = fastest_rate(1.5, || {
        for _ in 0..1000 {
            rig.step(RECOMMENDED_STEP_S);
        }
        1000.0 * RECOMMENDED_STEP_S
    });
    std::hint::black_box(rig.output());
    rtf
}
