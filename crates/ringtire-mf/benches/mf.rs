//! Criterion benches of the Magic Formula: one combined-slip force evaluation, the full
//! evaluation with radii and patch, pure slip, and the constructive relations.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use ringtire_mf::{MagicFormula, MfInput, MfOptions, VerticalState};

fn tyre(name: &str) -> MagicFormula {
    MagicFormula::from_file(Path::new(&format!(
        "{}/../../data/tir/{name}",
        env!("CARGO_MANIFEST_DIR")
    )))
    .unwrap()
}

fn benches(c: &mut Criterion) {
    let combined = MfInput::new(4500.0, 16.7)
        .with_slip(-0.08, 0.05)
        .with_camber(0.03);
    for name in ["MagicFormula62_Paramerters.tir", "TNO_car205_60R15.tir"] {
        let t = tyre(name);
        c.bench_function(&format!("forces combined {name}"), |b| {
            b.iter(|| t.forces(black_box(&combined)))
        });
        let pure = MfInput::new(4500.0, 16.7).with_slip(0.0, 0.05);
        c.bench_function(&format!("forces pure lateral {name}"), |b| {
            b.iter(|| t.forces(black_box(&pure)))
        });
        c.bench_function(&format!("evaluate full {name}"), |b| {
            b.iter(|| t.evaluate(black_box(&combined)))
        });
        let ts = t.clone().with_options(MfOptions {
            turn_slip: true,
            ..MfOptions::default()
        });
        let turn = MfInput {
            phit: 0.05,
            ..combined
        };
        c.bench_function(&format!("forces turn slip {name}"), |b| {
            b.iter(|| ts.forces(black_box(&turn)))
        });
        let st = VerticalState {
            gamma: 0.03,
            omega: 50.0,
            p: 2.4e5,
            fx: 800.0,
            fy: -1500.0,
        };
        c.bench_function(&format!("vertical_load {name}"), |b| {
            b.iter(|| t.vertical_load(black_box(0.02), &st))
        });
        c.bench_function(&format!("deflection {name}"), |b| {
            b.iter(|| t.deflection(black_box(4500.0), &st))
        });
        c.bench_function(&format!("relaxation_lengths {name}"), |b| {
            b.iter(|| t.relaxation_lengths(black_box(4500.0), 0.03, 2.4e5))
        });
    }
}

criterion_group!(mf, benches);
criterion_main!(mf);
