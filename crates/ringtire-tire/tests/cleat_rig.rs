//! The fixed-axle rig over the seed's oblique cleat (10 mm × 20 mm at 43.5°, 39 km/h, TNO
//! 205/60R15, 10 × 10 cams): the road input at RK4's stage positions (`Rig::step_on`)
//! makes the response converge with the step like the integrator, so the scenario and the
//! `rig_oblique_cleat_rtf` bench can run at 1.5 ms.

use ringtire_road::Road;
use ringtire_road::flat::Flat;
use ringtire_tire::envelope::bench::{STEP_S, seed_oblique_cleat};
use ringtire_tire::envelope::{EnvelopeParams, RoadContact, WheelPose};
use ringtire_tire::{EffectivePlane, Rig, RigConfig, RigidRing, RingOverrides};

/// Wheel-centre height that carries 4000 N at 39 km/h (`scenarios/oblique_cleat_39kph.toml`).
const AXLE_HEIGHT_M: f64 = 0.292748;

/// Simulated time [s]: the cleat at x = 1 m is met at ≈ 0.08 s, the response rings out.
const DURATION_S: f64 = 0.6;

/// Recording interval [s], a multiple of every step compared (the bench step and the
/// 0.25 ms reference).
const SAMPLE_S: f64 = STEP_S;

/// Channels compared: hub fx, fy, fz, mx, mz (ISO-C) and the rim spin.
const CHANNELS: [&str; 6] = ["fx", "fy", "fz", "mx", "mz", "omega"];

/// The rig channels of `CHANNELS`, every `SAMPLE_S`, over `road` at step `h`; with
/// `staged` the plane comes from `step_on`, else it is computed at the start of each step
/// and held over it.
fn run<R: Road>(road: &R, h: f64, staged: bool) -> Vec<[f64; 6]> {
    let tir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/tir/TNO_car205_60R15.tir"
    );
    let mf = ringtire_mf::MagicFormula::from_file(std::path::Path::new(tir)).expect("tir");
    let params = EnvelopeParams::from_tir(mf.params()).expect("cams");
    let tire = RigidRing::new(mf, &RingOverrides::default()).expect("ring");
    let config: RigConfig = toml::from_str(&format!(
        "speed_kmh = 39.0\naxle_height_m = {AXLE_HEIGHT_M}"
    ))
    .expect("rig table");
    let mut rig = Rig::new(tire, config, EffectivePlane::level(0.0)).expect("rig");
    let names = rig.channels();
    let cols: Vec<usize> = CHANNELS
        .iter()
        .map(|c| names.iter().position(|n| n.name == *c).expect("channel"))
        .collect();
    let mut contact = RoadContact::enveloping(params, rig.output().contact.b).expect("cams");
    let every = (SAMPLE_S / h).round() as usize;
    let mut row = vec![0.0; names.len()];
    let mut out = Vec::new();
    for i in 1..=(DURATION_S / h).round() as usize {
        if staged {
            rig.step_on(&mut contact, road, h);
        } else {
            let c = rig.output().contact;
            let pose = WheelPose::of(&rig.input());
            rig.set_plane(contact.plane(road, &pose, c.a, c.b));
            rig.step(h);
        }
        if i % every == 0 {
            rig.sample(&mut row);
            out.push(std::array::from_fn(|k| row[cols[k]]));
        }
    }
    out
}

/// Cleat run minus flat-road run (the scenario's `baseline = "smooth"` deltas).
fn delta(h: f64, staged: bool) -> Vec<[f64; 6]> {
    let cleat = run(&seed_oblique_cleat(), h, staged);
    let flat = run(&Flat::default(), h, staged);
    cleat
        .iter()
        .zip(&flat)
        .map(|(c, f)| std::array::from_fn(|k| c[k] - f[k]))
        .collect()
}

fn peak_to_peak(rows: &[[f64; 6]], k: usize) -> f64 {
    let v = rows.iter().map(|r| r[k]);
    v.clone().fold(f64::MIN, f64::max) - v.fold(f64::MAX, f64::min)
}

/// Largest relative change of a channel's peak-to-peak value against `reference`.
fn worst_change(rows: &[[f64; 6]], reference: &[[f64; 6]]) -> (f64, &'static str) {
    (0..CHANNELS.len())
        .map(|k| {
            let e = (peak_to_peak(rows, k) / peak_to_peak(reference, k) - 1.0).abs();
            (e, CHANNELS[k])
        })
        .fold((0.0, ""), |a, b| if b.0 > a.0 { b } else { a })
}

#[test]
fn oblique_cleat_rig_converges_at_the_bench_step() {
    // Reference: 0.25 ms. Tolerance 1 % of every Δ channel's peak-to-peak value (the
    // seed's comparison is of these amplitudes, ΔFx ≈ 4·ΔFy). The plane held over a step
    // (one enveloper update per step) is first-order in the step: it fails the same check
    // at the same step, which shows the test can fail.
    let reference = delta(2.5e-4, true);
    let (e, ch) = worst_change(&delta(STEP_S, true), &reference);
    println!(
        "step_on at {STEP_S} s: worst peak-to-peak change {:.3} % ({ch})",
        100.0 * e
    );
    assert!(e < 0.01, "{ch} peak-to-peak changes by {:.2} %", 100.0 * e);
    let (held, ch) = worst_change(&delta(STEP_S, false), &reference);
    println!("held plane at {STEP_S} s: {:.3} % ({ch})", 100.0 * held);
    assert!(held > 0.02, "held plane unexpectedly accurate: {held}");
}
