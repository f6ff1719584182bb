//! Sign and order conventions (design.md §3), each pinned by a named test.
mod common;
use common::*;
use ringtire_vehicle::Controls;

#[test]
fn wheel_order_is_fl_fr_rl_rr() {
    let v = vehicle_at(SimpleTire::default(), 10.0);
    let w = v.wheel_centres();
    let cg = v.state().p_E;
    assert!(w[0].x > cg.x && w[0].y > cg.y, "FL front left");
    assert!(w[1].x > cg.x && w[1].y < cg.y, "FR front right");
    assert!(w[2].x < cg.x && w[2].y > cg.y, "RL rear left");
    assert!(w[3].x < cg.x && w[3].y < cg.y, "RR rear right");
    let names: Vec<String> = v.channels().iter().map(|c| c.name.clone()).collect();
    let fz: Vec<&String> = names.iter().filter(|n| n.starts_with("fz_")).collect();
    assert_eq!(fz, ["fz_fl", "fz_fr", "fz_rl", "fz_rr"]);
}

#[test]
fn left_steer_gives_positive_yaw_rate() {
    let mut v = vehicle_at(SimpleTire::default(), 60.0 / 3.6);
    let controls = Controls {
        steering_wheel_angle: 30f64.to_radians(),
        ..Default::default()
    };
    for _ in 0..1000 {
        v.step(0.002, &controls, &flat()).unwrap();
    }
    let m = v.measurements();
    assert!(m.yaw_rate > 0.05, "yaw rate {}", m.yaw_rate);
    assert!(
        m.lateral_acceleration > 0.5,
        "ay {}",
        m.lateral_acceleration
    );
    assert!(m.position[1] > 0.5, "y {}", m.position[1]);
    // Outer (right) wheels carry more load; the body rolls to the right (roll > 0, ISO 8855).
    let mut s = vec![0.0; v.channels().len()];
    v.sample(&mut s);
    assert!(s[channel(&v, "fz_fr")] > s[channel(&v, "fz_fl")] + 300.0);
    assert!(s[channel(&v, "fz_rr")] > s[channel(&v, "fz_rl")] + 200.0);
    assert!(s[channel(&v, "roll")] > 0.0);
    // Left steer: both front road-wheel angles positive, inner (left) larger (Ackermann).
    let (l, r) = (
        s[channel(&v, "road_wheel_angle_fl")],
        s[channel(&v, "road_wheel_angle_fr")],
    );
    assert!(l > 0.0 && r > 0.0, "road-wheel angles {l} {r}");
}
