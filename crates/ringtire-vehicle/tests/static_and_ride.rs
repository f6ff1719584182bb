//! Static equilibrium (wheel loads sum to the weight and split by the CG within 0.5 %)
//! and the ride modes of the linearised model against the 2-DOF bounce/pitch and
//! quarter-car wheel-hop formulas of the same parameters.
mod common;
use common::*;
use ringtire_tire::{Tire, TireInput};
use ringtire_vehicle::modes::ride_modes;
use ringtire_vehicle::{Controls, GRAVITY, Vehicle};

fn loads_after_settling<T: Tire>(mut v: Vehicle<T>) -> ([f64; 4], f64, f64) {
    for _ in 0..1000 {
        v.step(0.002, &Controls::default(), &flat()).unwrap();
    }
    let fz: [f64; 4] = std::array::from_fn(|i| v.tire_outputs()[i].contact.fz);
    let fy: Vec<f64> = v.tire_outputs().iter().map(|o| o.contact.fy).collect();
    println!("lateral forces at rest {fy:.1?} N");
    (
        fz,
        v.total_mass() * GRAVITY,
        1.0 - v.total_cg_to_front_axle() / v.params().mass.wheelbase,
    )
}

#[test]
fn static_wheel_loads_sum_to_the_weight_and_split_by_the_cg() {
    for (name, (fz, weight, front_share)) in [
        (
            "simple",
            loads_after_settling(vehicle_at(SimpleTire::default(), 0.0)),
        ),
        ("mf", loads_after_settling(vehicle_at(mf_tire(), 0.0))),
    ] {
        let total: f64 = fz.iter().sum();
        let front = (fz[0] + fz[1]) / total;
        println!(
            "{name}: loads {fz:.1?} N, sum {total:.1} N vs weight {weight:.1} N; front {front:.5} vs {front_share:.5}"
        );
        assert!((total / weight - 1.0).abs() < 0.005, "{name}: sum of loads");
        assert!(
            (front / front_share - 1.0).abs() < 0.005,
            "{name}: front share"
        );
        if name == "simple" {
            // A symmetric tire gives symmetric loads. (The MF's overturning-moment offset
            // QSX1·R0·Fz acts on all four wheels alike and rolls the body slightly.)
            assert!(
                (fz[0] / fz[1] - 1.0).abs() < 1e-6 && (fz[2] / fz[3] - 1.0).abs() < 1e-6,
                "{name}: left/right"
            );
        }
    }
}

/// A tire of another size than the vehicle file's design wheel is a warning naming the
/// key: MFeval's MF 6.1 sample (R0 0.394 m) stands 8–9 cm higher than the file's 0.296 m
/// wheel-centre height (the loaded radius of the TNO 205/60R15 it was made for), which
/// gives none.
#[test]
fn a_tire_of_another_size_than_the_design_wheel_is_a_warning() {
    let mf61 = ringtire_tire::MfSteady::new(tir("MagicFormula61_Paramerters"));
    let warned = |w: &[String]| {
        w.iter()
            .filter(|w| w.contains("wheel_centre_height_m"))
            .count()
    };
    let other = vehicle_at(mf61, 0.0);
    println!("{:?}", other.warnings());
    assert_eq!(warned(&other.warnings()), 2, "front and rear");
    assert_eq!(warned(&vehicle_at(mf_tire(), 0.0).warnings()), 0);
}

/// Undamped bounce and pitch frequencies of the 2-DOF sprung mass on the ride rates
/// (wheel rate in series with the tire), and the quarter-car wheel-hop frequencies.
fn analytic(v: &Vehicle<ringtire_tire::MfSteady>) -> ([f64; 2], [f64; 2]) {
    let p = v.params();
    let inputs = v.tire_inputs(&flat());
    let kt = |i: usize| {
        let dz = 1e-4;
        let e = |inp: TireInput| v.tire().evaluate(&(), &inp).1.contact.fz;
        let shift = |d: f64| TireInput {
            p_EC_E: inputs[i].p_EC_E + ringtire_core::Vec3::z() * d,
            ..inputs[i]
        };
        (e(shift(-dz)) - e(shift(dz))) / (2.0 * dz)
    };
    let preload = |i: usize, load: f64| {
        ringtire_vehicle::suspension::spring_preload(p.axle(i), load).unwrap()
    };
    let ms = p.mass.mass;
    let a = p.mass.cg_to_front_axle;
    let b = p.mass.wheelbase - a;
    let corner = [
        0.5 * ms * GRAVITY * b / p.mass.wheelbase,
        0.5 * ms * GRAVITY * a / p.mass.wheelbase,
    ];
    let wheel_rate = |i: usize, load: f64| {
        let ax = p.axle(i);
        ax.spring_ratio * ax.spring_ratio * ax.spring.eval(preload(i, load)).1
    };
    let (kwf, kwr) = (wheel_rate(0, corner[0]), wheel_rate(2, corner[1]));
    let (ktf, ktr) = (kt(0), kt(2));
    let kf = 2.0 * kwf * ktf / (kwf + ktf);
    let kr = 2.0 * kwr * ktr / (kwr + ktr);
    // [m 0; 0 Iyy] q'' + [kf+kr, kr b − kf a; ., kf a² + kr b²] q = 0
    let k11 = (kf + kr) / ms;
    let k22 = (kf * a * a + kr * b * b) / p.mass.iyy;
    let k12 = (kr * b - kf * a) / ms;
    let k21 = (kr * b - kf * a) / p.mass.iyy;
    let tr = k11 + k22;
    let det = k11 * k22 - k12 * k21;
    let disc = (tr * tr / 4.0 - det).sqrt();
    let hz = |w2: f64| w2.sqrt() / std::f64::consts::TAU;
    let rim = v.tire().rim_share().mass;
    let mf = p.front.unsprung_mass + rim;
    let mr = p.rear.unsprung_mass + rim;
    (
        [hz(tr / 2.0 - disc), hz(tr / 2.0 + disc)],
        [hz((ktf + kwf) / mf), hz((ktr + kwr) / mr)],
    )
}

#[test]
fn ride_modes_match_the_two_dof_and_quarter_car_frequencies() {
    let v = vehicle_at(mf_tire(), 0.0);
    let (body, hop) = analytic(&v);
    let modes = ride_modes(&v, &flat());
    println!("modes {modes:?}; analytic body {body:.3?} Hz, hop {hop:.3?} Hz");
    let find = |name: &str| {
        modes
            .iter()
            .find(|m| m.name == name)
            .unwrap_or_else(|| panic!("no {name} mode"))
            .frequency_hz
    };
    let (bounce, pitch) = (find("bounce"), find("pitch"));
    let (lo, hi) = (bounce.min(pitch), bounce.max(pitch));
    // The 2-DOF model neglects the unsprung masses' share of the motion: 3 %.
    assert!(
        (lo / body[0] - 1.0).abs() < 0.03 && (hi / body[1] - 1.0).abs() < 0.03,
        "body modes"
    );
    assert!(
        (find("front_wheel_hop") / hop[0] - 1.0).abs() < 0.03,
        "front hop"
    );
    assert!(
        (find("rear_wheel_hop") / hop[1] - 1.0).abs() < 0.03,
        "rear hop"
    );
    // Design targets of the parameter set (vehicle.md §5): 1-1.5 Hz body, 10-15 Hz hop.
    assert!(lo > 1.0 && lo < 1.5, "bounce band");
    assert!(
        find("front_wheel_hop") > 10.0 && find("rear_wheel_hop") < 16.0,
        "hop band"
    );
}
