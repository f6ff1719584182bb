//! ISO 4138 constant-radius steady-state circle: understeer and roll gradients of the
//! nonlinear vehicle against the linear theory of the same parameters (within 10 % below
//! 0.3 g), and the lateral-acceleration limit against the tire's friction.
mod common;
use common::*;
use ringtire_tire::Tire;
use ringtire_vehicle::linear::{driver_model, steady_state_gradients};
use ringtire_vehicle::steering::overall_ratio;
use ringtire_vehicle::{GRAVITY, Maneuver, ManeuverConfig, Vehicle};

pub struct CircleRun {
    pub ay: Vec<f64>,
    pub steer: Vec<f64>,
    pub roll: Vec<f64>,
    pub radius_error: f64,
}

/// Drive the 40 m circle with slowly increasing speed (0.1 m/s²) from 20 km/h at steps of
/// `h` [s] (a divisor of the controllers' 10 ms), sampled every 0.1 s.
pub fn run_circle<T: Tire>(mut v: Vehicle<T>, duration: f64, h: f64) -> CircleRun {
    let cfg = ManeuverConfig::from_toml_str(
        r#"
        steering = { kind = "circle", radius_m = 40.0, preview_s = 0.6 }
        brake = { kind = "none" }
        speed = { kind = "ramp", accel_mps2 = 0.1, max_speed_kmh = 90.0 }
        controller_period_s = 0.01
        stop_when_stopped = false
        "#,
        "test",
    )
    .unwrap();
    let mut driver = Maneuver::new(&cfg, &driver_model(&v, &flat()), &v.measurements()).unwrap();
    let ratio = overall_ratio(&v.params().steering);
    let (i_sw, i_roll) = (channel(&v, "steering_wheel_angle"), channel(&v, "roll"));
    let mut s = vec![0.0; v.channels().len()];
    let mut run = CircleRun {
        ay: vec![],
        steer: vec![],
        roll: vec![],
        radius_error: 0.0,
    };
    let steps = (duration / h).round() as usize;
    let every = (0.1 / h).round() as usize;
    let centre = [0.0, 40.0];
    let mut reached = false;
    for k in 0..steps {
        let m = v.measurements();
        let c = driver.controls(&m);
        v.step(h, &c, &flat()).unwrap();
        if k.is_multiple_of(every) && v.time() > 5.0 {
            v.sample(&mut s);
            let m = v.measurements();
            run.ay.push(m.lateral_acceleration);
            run.steer.push(s[i_sw] / ratio);
            run.roll.push(s[i_roll]);
            let r = (m.position[0] - centre[0]).hypot(m.position[1] - centre[1]);
            reached |= m.lateral_acceleration > 0.6 * GRAVITY;
            if !reached {
                run.radius_error = run.radius_error.max((r - 40.0).abs());
            }
        }
    }
    run
}

/// Least-squares quadratic y = c0 + c1 x + c2 x² over the points with x in [lo, hi].
pub fn quadratic_slope_at_zero(x: &[f64], y: &[f64], lo: f64, hi: f64) -> f64 {
    let mut a = nalgebra::Matrix3::<f64>::zeros();
    let mut b = nalgebra::Vector3::<f64>::zeros();
    for (&xi, &yi) in x.iter().zip(y) {
        if xi >= lo && xi <= hi {
            let phi = nalgebra::Vector3::new(1.0, xi, xi * xi);
            a += phi * phi.transpose();
            b += phi * yi;
        }
    }
    a.lu().solve(&b).unwrap()[1]
}

/// Run the circle with `v` and check its understeer and roll gradients against linear
/// theory within 10 % (issue 5), the path term L/R and the radius held, at steps of `h`
/// [s]; returns the peak lateral acceleration [g].
/// Returns the largest lateral acceleration [g] and the understeer gradient's ratio to
/// the linear theory's.
fn check_circle<T: Tire>(name: &str, v: Vehicle<T>, h: f64) -> (f64, f64) {
    let lin = steady_state_gradients(&v, &flat());
    let run = run_circle(v, 140.0, h);
    // Remove the path term L/R: δ − L/R is what the gradient acts on.
    let k_sim = quadratic_slope_at_zero(&run.ay, &run.steer, 0.02 * GRAVITY, 0.3 * GRAVITY);
    let roll_sim = quadratic_slope_at_zero(&run.ay, &run.roll, 0.02 * GRAVITY, 0.3 * GRAVITY);
    let per_g = GRAVITY.to_degrees();
    let ay_max = run.ay.iter().cloned().fold(0.0, f64::max) / GRAVITY;
    println!(
        "{name}: understeer sim {:.3} linear {:.3} (tire only {:.3}) deg/g; roll sim {:.3} linear {:.3} deg/g; path term {:.3} m; radius error {:.3} m; ay max {ay_max:.3} g",
        k_sim * per_g,
        lin.understeer * per_g,
        lin.tire_only * per_g,
        roll_sim * per_g,
        lin.roll * per_g,
        lin.path_term,
        run.radius_error
    );
    assert!(
        (k_sim / lin.understeer - 1.0).abs() < 0.10,
        "understeer gradient"
    );
    assert!((roll_sim / lin.roll - 1.0).abs() < 0.10, "roll gradient");
    assert!(
        (lin.path_term / 2.6 - 1.0).abs() < 0.02,
        "path term ≈ wheelbase"
    );
    assert!(
        run.radius_error < 0.5,
        "radius held within 0.5 m up to 0.6 g"
    );
    (ay_max, k_sim / lin.understeer)
}

/// With the simple tire, whose lateral force is linear in load as well as in slip below
/// its limit, load transfer leaves the axle forces unchanged at second order, so the
/// linear theory is exact to first order and what separates it from the simulated slope
/// is the K&C tables' curvature: within 1.5 % (measured −1.0 %; +2.1 % without the
/// theory's load transfer on the straight-running forces).
#[test]
fn understeer_and_roll_gradients_match_linear_theory_and_ay_saturates_near_mu() {
    let tire = SimpleTire::default();
    let mu = tire.mu;
    let (ay_max, understeer) = check_circle("simple", vehicle_at(tire, 20.0 / 3.6), 0.002);
    assert!(
        (understeer - 1.0).abs() < 0.015,
        "simple tire: {understeer}"
    );
    println!("max ay {ay_max:.3} g, mu {mu}");
    assert!(
        ay_max > 0.85 * mu && ay_max < 1.01 * mu,
        "lateral limit {ay_max} g vs mu {mu}"
    );
}

/// Peak lateral friction Fy/Fz of the tire at each static wheel load (slip-angle sweep),
/// weighted by the loads.
fn lateral_mu<T: Tire>(v: &Vehicle<T>) -> f64 {
    let (mut fy, mut fz) = (0.0, 0.0);
    for input in v.tire_inputs(&flat()) {
        let mut best: (f64, f64) = (0.0, 0.0);
        for k in 1..150 {
            let a = (k as f64 * 0.1).to_radians();
            let r = ringtire_core::Rot3::from_axis_angle(&ringtire_core::Vec3::z_axis(), a);
            let inp = ringtire_tire::TireInput {
                r_EC: r * input.r_EC,
                ..input
            };
            let c = v
                .tire()
                .evaluate(&v.tire().initial_state(&inp), &inp)
                .1
                .contact;
            if c.fy.abs() > best.0 {
                best = (c.fy.abs(), c.fz);
            }
        }
        fy += best.0;
        fz += best.1;
    }
    fy / fz
}

#[test]
fn mf_vehicle_understeer_and_roll_gradients_match_linear_theory_and_ay_saturates_near_mu() {
    mf_circle(0.002);
}

/// At the step of `vehicle_mf_rtf` and `scenarios/steady_state_circle.toml`.
#[test]
fn mf_vehicle_circle_at_the_bench_step() {
    mf_circle(0.01);
}

/// Other cars than the default one, on MF tires at the bench step: the centre of gravity
/// 0.25 m further back or 0.15 m higher, and the roll stiffness moved to the rear (front
/// anti-roll bar ×0.3, rear ×3). Measured: understeer +1.7, +4.4 and +4.4 % from the
/// linear theory (5.8, 9.3 and 9.9 % before its load-transfer and unsprung roll terms),
/// roll −2.0, +3.3 and −2.0 % (+3.1, +7.2 and +3.0 % before).
#[test]
fn other_cars_match_linear_theory_too() {
    let base = default_file().to_params().unwrap();
    let mut back = base.clone();
    back.mass.cg_to_front_axle += 0.25;
    let mut high = base.clone();
    high.mass.cg_height += 0.15;
    let mut rear_bar = base.clone();
    rear_bar.front.anti_roll_bar *= 0.3;
    rear_bar.rear.anti_roll_bar *= 3.0;
    for (name, params) in [("CG back", back), ("CG high", high), ("rear bar", rear_bar)] {
        let init = ringtire_vehicle::InitialConditions {
            speed: 20.0 / 3.6,
            ..Default::default()
        };
        let v = Vehicle::new(params, mf_tire(), init, &flat()).unwrap();
        check_circle(name, v, 0.01);
    }
}

/// The same circle on four rigid-ring tires (1 ms, the shipped maneuvers' step) against the
/// steady-state MF vehicle (2 ms): the ring's steady state is the MF's (forces within
/// 0.5 % on the rig, `ringtire-tire/tests/ring.rs`), so the gradients agree within 1 %
/// (measured: understeer 3.013 against 3.015 deg/g, roll 5.983 against 5.986 deg/g).
#[test]
fn the_rigid_ring_vehicle_has_the_mf_vehicles_gradients() {
    let gradients = |run: CircleRun| {
        let fit = |y: &[f64]| quadratic_slope_at_zero(&run.ay, y, 0.02 * GRAVITY, 0.3 * GRAVITY);
        (fit(&run.steer), fit(&run.roll))
    };
    let (k_mf, roll_mf) = gradients(run_circle(vehicle_at(mf_tire(), 20.0 / 3.6), 140.0, 0.002));
    let (k_ring, roll_ring) = gradients(run_circle(
        vehicle_at(ring_tire(), 20.0 / 3.6),
        140.0,
        0.001,
    ));
    let per_g = GRAVITY.to_degrees();
    println!(
        "ring: understeer {:.3} deg/g (MF {:.3}), roll {:.3} deg/g (MF {:.3})",
        k_ring * per_g,
        k_mf * per_g,
        roll_ring * per_g,
        roll_mf * per_g
    );
    assert!((k_ring / k_mf - 1.0).abs() < 0.01, "understeer");
    assert!((roll_ring / roll_mf - 1.0).abs() < 0.01, "roll");
}

fn mf_circle(h: f64) {
    let v = vehicle_at(mf_tire(), 20.0 / 3.6);
    let mu = lateral_mu(&v);
    let (ay_max, _) = check_circle("MF", v, h);
    println!("MF: mu_y {mu:.3}");
    assert!(
        ay_max > 0.85 * mu && ay_max < 1.01 * mu,
        "lateral limit {ay_max} g vs mu {mu}"
    );
}
