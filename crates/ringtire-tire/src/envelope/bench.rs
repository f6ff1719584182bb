//! Speed figure for `ringtire bench`: `rig_oblique_cleat_rtf`, the fixed-axle rig with
//! the rigid-ring tire rolling over the seed's oblique cleat through the 3D enveloping
//! model (seed Figs. 7–8: 10 mm cleat at 43.5°, 39 km/h, Fz 4000 N, TNO 205/60R15).

use super::{EnvelopeParams, RoadContact};
use crate::rig::{Rig, RigConfig, Schedule, bench_mf};
use crate::{EffectivePlane, RigidRing, RingOverrides};
use ringtire_core::fastest_rate;
use ringtire_road::obstacle::{Edge, Lateral, Obstacle, Section};

/// Integration step [s], as in `scenarios/oblique_cleat_39kph.toml`: with the road
/// input at RK4's stage positions ([`Rig::step_on`]) 1.5 ms changes every peak-to-peak
/// value by ≈ 0.5 % against 0.25 ms, inside the 1 % limit of the test
/// `oblique_cleat_rig_converges_at_the_bench_step`.
pub const STEP_S: f64 = 1.5e-3;

/// Simulated time of one run [s]: settle, cross the cleat at 1 m, ring out.
const RUN_S: f64 = 0.6;

/// The seed's oblique cleat: 10 mm high, 20 mm long (length assumed, the seed gives
/// only the height), at 43.5° to the axle, leading edge at x = 1 m.
pub fn seed_oblique_cleat() -> Obstacle {
    Obstacle::new(
        Section::Bump { length: 0.02 },
        0.01,
        Edge::Sharp,
        1.0,
        0.0,
        43.5f64.to_radians(),
        Lateral::All,
    )
}

/// Real-time factor (simulated s per wall-clock s, the fastest run: [`fastest_rate`]) of
/// the rig with the rigid-ring TNO 205/60R15 over the oblique cleat with 10 × 10 cams,
/// step [`STEP_S`], axle held at the height of 4000 N hub load, repeated for about 1.5 s.
pub fn rig_oblique_cleat_rtf() -> f64 {
    let mf = bench_mf();
    let params = EnvelopeParams::from_tir(mf.params()).expect("embedded .tir cams are valid");
    let tire = RigidRing::new(mf, &RingOverrides::default()).expect("ring tire builds");
    let road = seed_oblique_cleat();
    // the axle height that carries 4000 N at 39 km/h on the flat road
    let loaded = RigConfig {
        fz_n: Some(Schedule::Constant(4000.0)),
        ..RigConfig::at_speed(39.0)
    };
    let mut settle = Rig::new(tire.clone(), loaded, EffectivePlane::level(0.0)).expect("rig");
    for _ in 0..(0.5 / STEP_S) as usize {
        settle.step(STEP_S);
    }
    let height = settle.wheel_centre().z;
    let fixed = RigConfig {
        axle_height_m: Some(Schedule::Constant(height)),
        ..RigConfig::at_speed(39.0)
    };
    let steps = (RUN_S / STEP_S) as usize;

    fastest_rate(1.5, || {
        let mut rig =
            Rig::new(tire.clone(), fixed.clone(), EffectivePlane::level(0.0)).expect("rig");
        let mut contact =
            RoadContact::enveloping(params, settle.output().contact.b).expect("enveloper builds");
        for _ in 0..steps {
            rig.step_on(&mut contact, &road, STEP_S);
        }
        rig.time()
    })
}
