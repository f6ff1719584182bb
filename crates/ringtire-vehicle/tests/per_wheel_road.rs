//! Each wheel has its own road contact: a 1 cm step under the right wheels only loads the
//! right wheels and rolls the body, while the left wheels see a flat road.
mod common;
use common::*;
use ringtire_tire::EffectivePlane;
use ringtire_vehicle::Controls;

#[test]
fn a_step_under_the_right_wheels_only_loads_the_right_wheels() {
    let mut v = vehicle_at(SimpleTire::default(), 45.0 / 3.6);
    let step_x = 10.0;
    let (mut max_right, mut max_left, mut max_roll): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let static_fz: Vec<f64> = v.tire_outputs().iter().map(|o| o.contact.fz).collect();
    for _ in 0..1000 {
        let centres = v.wheel_centres();
        // Right wheels (FR, RR): road 1 cm higher beyond x = 10 m; left wheels: flat.
        let planes: [EffectivePlane; 4] = std::array::from_fn(|i| {
            let right = i % 2 == 1;
            EffectivePlane::level(if right && centres[i].x > step_x {
                0.01
            } else {
                0.0
            })
        });
        v.step(0.002, &Controls::default(), &planes).unwrap();
        let out = v.tire_outputs();
        max_right = max_right.max(out[1].contact.fz - static_fz[1]);
        max_left = max_left.max((out[0].contact.fz - static_fz[0]).abs());
        let mut s = vec![0.0; v.channels().len()];
        v.sample(&mut s);
        max_roll = max_roll.max(s[channel(&v, "roll")].abs());
    }
    println!(
        "ΔFz right {max_right:.0} N, |ΔFz| left {max_left:.0} N, max roll {:.3} deg",
        max_roll.to_degrees()
    );
    assert!(max_right > 1000.0, "the step loads the right front wheel");
    assert!(
        max_left < 0.5 * max_right,
        "the left front wheel sees much less"
    );
    assert!(max_roll > 0.05f64.to_radians(), "the body rolls");
}

/// `steps` 2 ms steps of the MF-tired car from 30 km/h, the road under wheel i at
/// `height(i, x)` [m] where its centre is at x; the warnings of the run, and those that
/// contain `about`.
fn warnings_on(
    steps: usize,
    height: impl Fn(usize, f64) -> f64,
    about: &str,
) -> (Vec<String>, Vec<String>) {
    let mut v = vehicle_at(mf_tire(), 30.0 / 3.6);
    for _ in 0..steps {
        let centres = v.wheel_centres();
        let planes: [EffectivePlane; 4] =
            std::array::from_fn(|i| EffectivePlane::level(height(i, centres[i].x)));
        v.step(0.002, &Controls::default(), &planes).unwrap();
    }
    let all = v.warnings();
    let some = all.iter().filter(|w| w.contains(about)).cloned().collect();
    (all, some)
}

/// A 10 cm kerb under the front right wheel alone, taken at 30 km/h on MF tires: the
/// loaded radius drops below RIM_RADIUS + BOTTOM_OFFST (0.2005 m, the static one is
/// ≈ 0.29 m), and the vehicle warns that fr bottomed, and no other wheel.
#[test]
fn a_kerb_under_one_wheel_bottoms_it_with_a_warning() {
    let kerb = |i: usize, x: f64| if i == 1 && x > 5.0 { 0.10 } else { 0.0 };
    let (all, bottomed) = warnings_on(500, kerb, "bottomed");
    assert!(
        bottomed.len() == 1
            && bottomed[0].starts_with(
                "wheel fr bottomed (loaded radius below RIM_RADIUS + BOTTOM_OFFST) at t = "
            ),
        "{all:?}"
    );
}

/// A wheel that leaves the ground again and again (a 5 cm washboard under FR at 30 km/h)
/// is told in one warning: how often, first and last.
#[test]
fn repeated_lift_offs_are_one_warning() {
    let washboard = |i: usize, x: f64| {
        if i == 1 && x > 5.0 && (x * 4.0).fract() < 0.5 {
            0.05
        } else {
            0.0
        }
    };
    let (all, lift) = warnings_on(1000, washboard, "left the ground");
    assert!(
        lift.len() == 1
            && lift[0].starts_with("wheel fr left the ground ")
            && lift[0].contains(" times, first at t = "),
        "{all:?}"
    );
}
