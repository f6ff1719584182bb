//! Speed of the enveloping model: one update per integrator step while rolling over
//! the seed's oblique cleat (10 mm, 43.5°) at 39 km/h with a 0.2 ms step.

use criterion::{Criterion, criterion_group, criterion_main};
use ringtire_core::{Rot3, Vec3};
use ringtire_tire::envelope::bench::seed_oblique_cleat;
use ringtire_tire::envelope::{EnvelopeParams, Enveloper, WheelPose};
use std::hint::black_box;

fn oblique_cleat(c: &mut Criterion) {
    let road = seed_oblique_cleat();
    let speed = 39.0 / 3.6;
    let dt = 2e-4;
    let steps = 1000; // 2.17 m of travel across the cleat
    for (nw, nl) in [(10, 10), (20, 20)] {
        let params = EnvelopeParams {
            n_width: nw,
            n_length: nl,
            ..EnvelopeParams::tno_205_60r15()
        };
        c.bench_function(
            &format!("envelope_oblique_cleat_{nw}x{nl}_1000_steps"),
            |bch| {
                bch.iter(|| {
                    let mut env = Enveloper::new(params, 0.0705).unwrap();
                    let mut acc = 0.0;
                    for i in 0..steps {
                        let pose = WheelPose {
                            p_EC_E: Vec3::new(i as f64 * speed * dt, 0.0, 0.3),
                            v_EC_E: Vec3::new(speed, 0.0, 0.0),
                            r_EC: Rot3::identity(),
                        };
                        acc += env.update(&road, &pose, 0.0659, 0.0705).p_ER_E.z;
                    }
                    black_box(acc)
                })
            },
        );
    }
}

criterion_group!(benches, oblique_cleat);
criterion_main!(benches);
