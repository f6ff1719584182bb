//! Speed of `Road::height` for each kind of road (single-threaded wall-clock timing, the
//! fastest of repeated sweeps: `ringtire_core::fastest_rate`; called by `ringtire bench`
//! and the `road_costs` example, never by tests).

use std::hint::black_box;
use std::path::Path;

use ringtire_core::fastest_rate;

use crate::crg::parse;
use crate::iso8608::Iso8608;
use crate::obstacle::{Edge, Lateral, Obstacle, Section};
use crate::{AnyRoad, CrgRoad, Flat, Layers, Road};

/// Cost of one `height` call [ns] over a wheel-like sweep of points, in the fastest of the
/// sweeps repeated for about `seconds`.
pub fn height_ns<R: Road + ?Sized>(road: &R, x0: f64, seconds: f64) -> f64 {
    // 10 000 points: a 0.2 m × 0.2 m patch moving 5 mm per batch (as the cams sample it)
    let patch: Vec<(f64, f64)> = (0..10_000)
        .map(|i| (0.002 * (i % 100) as f64, 0.002 * (i / 100) as f64 - 0.1))
        .collect();
    let (mut sum, mut step) = (0.0, 0usize);
    let calls_per_s = fastest_rate(seconds, || {
        let dx = x0 + 0.005 * (step % 1000) as f64;
        for &(x, y) in &patch {
            sum += road.height(black_box(x + dx), black_box(y));
        }
        step += 1;
        patch.len() as f64
    });
    black_box(sum);
    1e9 / calls_per_s
}

/// A curved 10 m × 3.4 m LRFI surface on a 1 cm × 1 cm grid (1001 × 341, the size of the
/// OpenCRG Belgian block), generated in memory.
pub fn synthetic_crg() -> CrgRoad {
    let (nu, nv) = (1001, 341);
    let mut text = String::from(
        "$CT\nsynthetic\n$\n$ROAD_CRG\nREFERENCE_LINE_START_U = 0.0\nREFERENCE_LINE_END_U = 10.0\n\
         REFERENCE_LINE_INCREMENT = 0.01\nLONG_SECTION_V_RIGHT = -1.7\nLONG_SECTION_V_LEFT = 1.7\n\
         LONG_SECTION_V_INCREMENT = 0.01\n$\n$KD_DEFINITION\n#:LRFI\nD:reference line phi,rad\n",
    );
    for k in 1..=nv {
        text.push_str(&format!("D:long section {k},m\n"));
    }
    text.push_str("$\n$$$$$$$$$$\n");
    for i in 0..nu {
        let mut fields = vec![format!("{:>10.6}", 0.03 * (i as f64 * 0.01)) as String];
        for j in 0..nv {
            fields.push(format!("{:>10.6}", 0.004 * ((i * 7 + j * 13) % 11) as f64));
        }
        for chunk in fields.chunks(8) {
            text.push_str(&chunk.concat());
            text.push('\n');
        }
    }
    let raw =
        parse::parse(text.as_bytes(), Path::new("synthetic.crg")).expect("valid synthetic CRG");
    crate::crg::from_raw(raw).expect("finite synthetic CRG")
}

/// Cost per point of `heights` batches of 100 points along a wheel-like path [ns], in the
/// fastest of the runs of 100 batches repeated for about `seconds`.
pub fn batch_ns<R: Road + ?Sized>(road: &R, x0: f64, seconds: f64) -> f64 {
    let patch: Vec<(f64, f64)> = (0..100)
        .map(|i| (0.002 * (i % 10) as f64, 0.002 * (i / 10) as f64))
        .collect();
    let mut pts = patch.clone();
    let mut z = vec![0.0; patch.len()];
    let (mut sum, mut step) = (0.0, 0usize);
    let calls_per_s = fastest_rate(seconds, || {
        for _ in 0..100 {
            let dx = x0 + 0.005 * (step % 1000) as f64;
            for (p, q) in pts.iter_mut().zip(&patch) {
                *p = (q.0 + dx, q.1);
            }
            road.heights(black_box(&pts), &mut z);
            sum += z[0];
            step += 1;
        }
        100.0 * patch.len() as f64
    });
    black_box(sum);
    1e9 / calls_per_s
}

/// Cost of one height call for each kind, measured for about `seconds` each.
pub fn height_costs(seconds: f64) -> Vec<(&'static str, f64)> {
    let cleat = Obstacle::new(
        Section::Bump { length: 0.02 },
        0.01,
        Edge::Rounded { radius: 0.002 },
        0.1,
        0.0,
        43.5f64.to_radians(),
        Lateral::All,
    );
    let iso = Iso8608 {
        length: 200.0,
        ..Iso8608::bad_asphalt(1)
    }
    .generate();
    let layers = Layers {
        layers: vec![AnyRoad::Profile(iso.clone()), AnyRoad::Obstacle(cleat)],
    };
    let crg_curved = synthetic_crg();
    let mut crg_straight = crg_curved.clone();
    crg_straight.straighten_for_bench();
    vec![
        ("flat", height_ns(&Flat::default(), 0.0, seconds)),
        ("cleat_oblique_rounded", height_ns(&cleat, 0.0, seconds)),
        ("iso8608", height_ns(&iso, 1.0, seconds)),
        (
            "layers_iso8608_plus_cleat",
            height_ns(&layers, 1.0, seconds),
        ),
        ("crg_straight_1cm", height_ns(&crg_straight, 3.0, seconds)),
        ("crg_curved_1cm", height_ns(&crg_curved, 3.0, seconds)),
        ("crg_curved_1cm_batch", batch_ns(&crg_curved, 3.0, seconds)),
        (
            "any_road_crg_curved",
            height_ns(&AnyRoad::Crg(Box::new(crg_curved)), 3.0, seconds),
        ),
    ]
}

/// `ringtire bench` figure: cost of a height call on a curved 1 cm CRG surface [ns].
pub fn crg_height_ns() -> f64 {
    height_ns(&synthetic_crg(), 3.0, 1.5)
}
