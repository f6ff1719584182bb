//! Speed figure for `ringtire bench`: the rigid-ring tyre on the rig on a flat road.

use std::time::Instant;

use ringtire_mf::MagicFormula;

use super::{Rig, RigConfig, Schedule};
use crate::ring::{RigidRing, RingOverrides};
use crate::tire::EffectivePlane;

/// The TNO 205/60R15 of the seed's validation, embedded so the benchmark needs no file.
const BENCH_TIR: &str = include_str!("../../../../data/tir/TNO_car205_60R15.tir");

/// The integrator step the rig is timed at (and recommended at): RK4, 1 ms [s].
pub const RECOMMENDED_STEP_S: f64 = 1e-3;

/// CPU time of the calling thread [s] (`/proc/thread-self/schedstat`, Linux), so that
/// time-slicing with other processes does not lower the figure; `None` elsewhere.
fn thread_cpu_seconds() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// Real-time factor (simulated time / time spent) of the rigid-ring tyre on the rig, flat
/// road, 39 km/h, 4000 N, 1° slip angle, wheel spinning freely, RK4 at 1 ms, measured
/// single-threaded for about 1.5 s of wall time. Time spent is the thread's CPU time
/// where the OS reports it (Linux), else wall time.
pub fn rig_flat_rtf() -> f64 {
    let mf = MagicFormula::from_tir_str(BENCH_TIR, "TNO_car205_60R15.tir")
        .expect("embedded file parses");
    let ring = RigidRing::new(mf, &RingOverrides::default()).expect("ring parameters");
    let config = RigConfig {
        fz_n: Some(Schedule::Constant(4000.0)),
        slip_angle_deg: Schedule::Constant(1.0),
        ..crate::modes::rig_config(39.0)
    };
    let mut rig = Rig::new(ring, config, EffectivePlane::level(0.0)).expect("rig");
    let start = Instant::now();
    let cpu_start = thread_cpu_seconds();
    let mut steps = 0u64;
    while start.elapsed().as_secs_f64() < 1.5 {
        for _ in 0..1000 {
            rig.step(RECOMMENDED_STEP_S);
        }
        steps += 1000;
    }
    let wall = start.elapsed().as_secs_f64();
    let spent = match (cpu_start, thread_cpu_seconds()) {
        (Some(a), Some(b)) if b > a => b - a,
        _ => wall,
    };
    std::hint::black_box(rig.output());
    steps as f64 * RECOMMENDED_STEP_S / spent
}
