//! The tandem elliptical cam enveloping model against analytic results (super-ellipse
//! geometry, seed Eq. 1–2) and against itself without its cache.

use ringtire_core::{Rot3, Vec3};
use ringtire_road::Road;
use ringtire_road::obstacle::{Edge, Lateral, Obstacle, Section};
use ringtire_tire::envelope::{
    EnvelopeError, EnvelopeParams, Enveloper, FINE_PER_SAMPLE, WheelPose, contour_height,
    contour_reach,
};

/// TNO 205/60R15 at Fz = 4000 N: a = 0.0659 m, b = 0.0705 m (literature.md §2, §5.1).
const A: f64 = 0.0659;
const B: f64 = 0.0705;

struct Plane {
    z0: f64,
    sx: f64,
    sy: f64,
}
impl Road for Plane {
    fn height(&self, x: f64, y: f64) -> f64 {
        self.z0 + self.sx * x + self.sy * y
    }
}

fn pose(x: f64, y: f64, yaw: f64, speed: f64) -> WheelPose {
    WheelPose {
        p_EC_E: Vec3::new(x, y, 0.3),
        v_EC_E: Vec3::new(speed * yaw.cos(), speed * yaw.sin(), 0.0),
        r_EC: Rot3::from_euler_angles(0.0, 0.0, yaw),
    }
}

fn cleat(height: f64, length: f64, x0: f64, angle_deg: f64) -> Obstacle {
    Obstacle::new(
        Section::Bump { length },
        height,
        Edge::Sharp,
        x0,
        0.0,
        angle_deg.to_radians(),
        Lateral::All,
    )
}

fn step(height: f64, x0: f64) -> Obstacle {
    Obstacle::new(
        Section::Step,
        height,
        Edge::Sharp,
        x0,
        0.0,
        0.0,
        Lateral::All,
    )
}

/// Roll straight along +x from `x0` to `x1` in steps of `dx`; returns (x, height,
/// beta_y, beta_x) per position.
fn sweep<R: Road>(env: &mut Enveloper, road: &R, x0: f64, x1: f64, dx: f64) -> Vec<[f64; 4]> {
    let n = ((x1 - x0) / dx).round() as usize;
    (0..=n)
        .map(|i| {
            let x = x0 + i as f64 * dx;
            env.update(road, &pose(x, 0.0, 0.0, 10.0), A, B);
            let e = env.envelope();
            [x, e.height, e.beta_y, e.beta_x]
        })
        .collect()
}

#[test]
fn flat_road_gives_the_level_plane_at_its_height() {
    let road = Plane {
        z0: 0.123,
        sx: 0.0,
        sy: 0.0,
    };
    let mut env = Enveloper::new(EnvelopeParams::tno_205_60r15(), B).unwrap();
    for (i, yaw) in [0.0, 0.7, -2.0, 3.1].into_iter().enumerate() {
        let p = env.update(&road, &pose(5.0 * i as f64, -3.0, yaw, 10.0), A, B);
        assert!((p.p_ER_E.z - 0.123).abs() < 1e-12);
        assert!((p.n_R_E.z - 1.0).abs() < 1e-12);
        let e = env.envelope();
        assert!(e.beta_x.abs() < 1e-12 && e.beta_y.abs() < 1e-12);
        assert!(e.d_beta_y_dt.abs() < 1e-9 && e.curvature.abs() < 1e-9);
    }
}

/// On a planar road every cam rises by the same lift L(m) = max_d (m·d − z_low(d))
/// over the fine grid of road points (spacing ROAD_INCREMENT/FINE_PER_SAMPLE), so the
/// slopes are exact and the height is the road's plus L.
#[test]
fn inclined_plane_is_reproduced_with_the_analytic_cam_lift() {
    let p = EnvelopeParams::tno_205_60r15();
    // steep enough for a lift on the 5 mm grid along both headings (m = 0.080, 0.062)
    let (sx, sy) = (0.08, -0.03);
    let road = Plane { z0: 0.2, sx, sy };
    for yaw in [0.0f64, 0.4] {
        let mut env = Enveloper::new(p, B).unwrap();
        let (x, y) = (1.3, 0.4);
        let plane = env.update(&road, &pose(x, y, yaw, 10.0), A, B);
        let e = *env.envelope();
        // slope along the heading and across it
        let m = sx * yaw.cos() + sy * yaw.sin();
        let q = -sx * yaw.sin() + sy * yaw.cos();
        assert!(
            (e.beta_y.tan() - m).abs() < 1e-9,
            "{} vs {m}",
            e.beta_y.tan()
        );
        assert!(
            (e.beta_x.tan() - q).abs() < 1e-9,
            "{} vs {q}",
            e.beta_x.tan()
        );
        let h = p.road_increment / FINE_PER_SAMPLE as f64;
        let reach = contour_reach(p.max_step, p.a_e, p.b_e, p.c_e);
        let lift = (0..=(reach / h) as i64)
            .map(|d| {
                let d = d as f64 * h;
                (m.abs() * d - contour_height(d, p.a_e, p.b_e, p.c_e)).max(0.0)
            })
            .fold(0.0, f64::max);
        // a lift, and a small one (0.11 and 0.23 mm for these slopes)
        assert!(lift > 0.0 && lift < 5e-4, "lift {lift}");
        assert!((e.height - (road.height(x, y) + lift)).abs() < 1e-12);
        // the normal is that of the plane z = z0 + sx·x + sy·y
        let n = Vec3::new(-sx, -sy, 1.0).normalize();
        assert!((plane.n_R_E.into_inner() - n).norm() < 1e-9);
        // the continuous optimum lies within one fine step of the sampled one
        let cont = (0..=100_000)
            .map(|i| {
                let d = reach * i as f64 / 100_000.0;
                m.abs() * d - contour_height(d, p.a_e, p.b_e, p.c_e)
            })
            .fold(0.0, f64::max);
        // bound: z_low''·h²/8 with z_low'' ≤ 7.5 m⁻¹ from 3.5 mm on, where both optima lie
        // (z_low' = m at 8.5 and 5.2 mm): 2.3e-5 m at 5 mm
        assert!(cont - lift < 7.5 * h * h / 8.0, "{cont} vs {lift}");
    }
}

/// seed Eq. (1) for 2 × 2 cams, from the four cam heights.
#[test]
fn two_by_two_cams_reduce_to_seed_equation_1() {
    let p = EnvelopeParams {
        n_width: 2,
        n_length: 2,
        ..EnvelopeParams::tno_205_60r15()
    };
    let road = cleat(0.01, 0.02, 1.0, 30.0);
    let mut env = Enveloper::new(p, B).unwrap();
    let ls = p.p_ls * 2.0 * A;
    let mut seen = 0;
    for i in 0..200 {
        let x = 0.8 + i as f64 * 0.002;
        env.update(&road, &pose(x, 0.0, 0.0, 10.0), A, B);
        let mut z = [0.0; 4]; // [right rear, right front, left rear, left front]
        env.cam_heights_into(&mut z);
        assert_eq!(env.rows_y(), &[-B, B]);
        let (zrr, zfr, zrl, zfl) = (z[0], z[1], z[2], z[3]);
        let e = env.envelope();
        assert!((e.height - (zfl + zrl + zfr + zrr) / 4.0).abs() < 1e-14);
        assert!((e.beta_y.tan() - (zfl - zrl + zfr - zrr) / (2.0 * ls)).abs() < 1e-12);
        assert!((e.beta_x.tan() - (zfl - zfr + zrl - zrr) / (2.0 * 2.0 * B)).abs() < 1e-12);
        if e.beta_x.abs() > 1e-3 {
            seen += 1;
        }
    }
    assert!(seen > 10);
}

/// One cam over a sharp step of height H follows the mirrored contour
/// `z(X) = H − z_low(x_e − X)` for x_e − x_c(H) ≤ X ≤ x_e, and the tandem gives
/// w(X) = ½[z(X + l_s/2) + z(X − l_s/2)]: an effective step longer and smoother than
/// the step. With a 0.5 mm road increment the sampled wall lies within 0.5 mm of the
/// edge, which bounds the error by 0.5 mm × the contour slope at H (< 0.3).
#[test]
fn step_effective_height_is_the_mirrored_contour_of_both_cams() {
    let p = EnvelopeParams {
        road_increment: 0.0005,
        ..EnvelopeParams::tno_205_60r15()
    };
    let (h, xe) = (0.01, 1.0);
    let road = step(h, xe);
    let mut env = Enveloper::new(p, B).unwrap();
    let ls = p.p_ls * 2.0 * A;
    let cam = |x: f64| {
        if x >= xe {
            h
        } else {
            (h - contour_height(xe - x, p.a_e, p.b_e, p.c_e)).max(0.0)
        }
    };
    let mut worst: f64 = 0.0;
    for row in sweep(&mut env, &road, 0.7, 1.3, 0.001) {
        let expect = 0.5 * (cam(row[0] + 0.5 * ls) + cam(row[0] - 0.5 * ls));
        worst = worst.max((row[1] - expect).abs());
        assert!(row[3].abs() < 1e-12, "2D step gives no road camber");
    }
    assert!(worst < 1.5e-4, "worst error {worst} m");
}

/// With the .tir's 10 mm road increment: monotone, continuous, and spread over
/// l_s + x_c(H) instead of a jump. The edge sits between two road samples (1.00, 1.01 m),
/// so the sampled wall is a ramp whose top corner is the sample at 1.01 m: the front cam
/// starts to climb at x_c(H) before it, the rear cam reaches the top l_s/2 after it.
#[test]
fn step_effective_height_is_smooth_and_longer_than_the_step() {
    let p = EnvelopeParams::tno_205_60r15();
    let (h, xe) = (0.01, 1.005);
    let corner = 1.01;
    let road = step(h, xe);
    let mut env = Enveloper::new(p, B).unwrap();
    let ls = p.p_ls * 2.0 * A;
    let xc = contour_reach(h, p.a_e, p.b_e, p.c_e);
    let rows = sweep(&mut env, &road, 0.6, 1.4, 0.0005);
    let mut prev = rows[0][1];
    let mut max_rate: f64 = 0.0;
    for r in &rows {
        assert!(r[1] >= prev - 1e-12, "monotone at x = {}", r[0]);
        max_rate = max_rate.max((r[1] - prev) / 0.0005);
        prev = r[1];
    }
    // slope of w bounded by the steepest part of the contour (≈0.4 at 10 mm, Eq. 2):
    // the obstacle's vertical wall is gone
    assert!(max_rate < 0.5, "max dw/dx {max_rate}");
    let first = rows.iter().find(|r| r[1] > 1e-6).unwrap()[0];
    let full = rows.iter().find(|r| r[1] > h - 1e-9).unwrap()[0];
    assert!(
        (first - (corner - ls / 2.0 - xc)).abs() < 1e-3,
        "starts at {first}"
    );
    assert!(
        (full - (corner + ls / 2.0)).abs() < 1e-3,
        "complete at {full}"
    );
}

/// A 2D cleat: βx = 0 exactly; w is one smooth hump spanning L' + l_s + 2·x_c(H), far
/// longer than the cleat, and (for L < l_s) lower than it. The cleat (1.005–1.025 m)
/// is sampled at 1.01 and 1.02 m, so its sampled top is L' = L − Δ = 10 mm long.
#[test]
fn cleat_2d_has_no_camber_and_a_long_low_hump() {
    let p = EnvelopeParams::tno_205_60r15();
    let (h, len, x0) = (0.01, 0.02, 1.005);
    let road = cleat(h, len, x0, 0.0);
    let mut env = Enveloper::new(p, B).unwrap();
    let ls = p.p_ls * 2.0 * A;
    let xc = contour_reach(h, p.a_e, p.b_e, p.c_e);
    let rows = sweep(&mut env, &road, 0.6, 1.4, 0.0005);
    for r in &rows {
        assert!(r[3].abs() < 1e-12);
    }
    let on: Vec<_> = rows.iter().filter(|r| r[1] > 1e-6).collect();
    let span = on.last().unwrap()[0] - on[0][0];
    let expect = len - p.road_increment + ls + 2.0 * xc;
    assert!((span - expect).abs() < 1e-3, "span {span} vs {expect}");
    let peak = rows.iter().map(|r| r[1]).fold(0.0, f64::max);
    // one cam on top and the other (l_s behind) still low: at least h/2, never h
    assert!(peak < 0.8 * h && peak >= 0.5 * h - 1e-12, "peak {peak}");
    // βy is antisymmetric about the cleat centre: up, then down
    let bmax = rows.iter().map(|r| r[2]).fold(f64::MIN, f64::max);
    let bmin = rows.iter().map(|r| r[2]).fold(f64::MAX, f64::min);
    assert!(
        bmax > 0.01 && (bmax + bmin).abs() < 0.1 * bmax,
        "{bmax} {bmin}"
    );
}

/// An oblique cleat (43.5°, left end first): a βx pulse, positive then negative, zero
/// before and after; mirroring the cleat mirrors the pulse exactly.
#[test]
fn oblique_cleat_gives_a_road_camber_pulse_that_mirrors() {
    let p = EnvelopeParams::tno_205_60r15();
    let left = cleat(0.01, 0.02, 1.0, 43.5);
    let right = cleat(0.01, 0.02, 1.0, -43.5);
    let a = sweep(&mut Enveloper::new(p, B).unwrap(), &left, 0.5, 1.5, 0.001);
    let b = sweep(&mut Enveloper::new(p, B).unwrap(), &right, 0.5, 1.5, 0.001);
    for (ra, rb) in a.iter().zip(&b) {
        assert!((ra[3] + rb[3]).abs() < 1e-12);
        assert!((ra[1] - rb[1]).abs() < 1e-12);
    }
    let (imax, bmax) = a
        .iter()
        .enumerate()
        .fold((0, 0.0), |m, (i, r)| if r[3] > m.1 { (i, r[3]) } else { m });
    let (imin, bmin) = a
        .iter()
        .enumerate()
        .fold((0, 0.0), |m, (i, r)| if r[3] < m.1 { (i, r[3]) } else { m });
    assert!(bmax > 0.01 && bmin < -0.01, "βx pulse {bmax} {bmin}");
    assert!(imax < imin, "left side rises first");
    assert!(a[0][3] == 0.0 && a.last().unwrap()[3] == 0.0);
}

/// The incremental cache gives the same result as a fresh enveloper at every pose,
/// driving forwards, backwards, standing still and jumping.
#[test]
fn cache_matches_a_fresh_computation() {
    let p = EnvelopeParams::tno_205_60r15();
    let road = cleat(0.012, 0.03, 1.0, 25.0);
    let mut env = Enveloper::new(p, B).unwrap();
    let mut x = 0.7;
    let moves = [
        0.0021, 0.0021, 0.0, -0.004, 0.013, 0.0007, -0.02, 0.3, 0.0021,
    ];
    for i in 0..600 {
        x += moves[i % moves.len()] * if i > 300 { -1.0 } else { 1.0 };
        let ps = pose(x, 0.02, 0.0, 10.0);
        let inc = env.update(&road, &ps, A, B);
        let e = *env.envelope();
        let mut fresh = Enveloper::new(p, B).unwrap();
        let f = fresh.update(&road, &ps, A, B);
        let g = *fresh.envelope();
        assert!((e.height - g.height).abs() < 1e-9, "step {i} at x = {x}");
        assert!((e.beta_x - g.beta_x).abs() < 1e-7 && (e.beta_y - g.beta_y).abs() < 1e-7);
        assert!((inc.n_R_E.into_inner() - f.n_R_E.into_inner()).norm() < 1e-7);
    }
}

/// dβy/dt is the time derivative of βy: compare with a central difference along the
/// travel over a cleat (relative to the peak rate).
#[test]
fn d_beta_y_dt_is_the_rate_of_beta_y() {
    let p = EnvelopeParams::tno_205_60r15();
    let road = cleat(0.01, 0.02, 1.0, 0.0);
    let speed = 10.0;
    let dx = 0.0005;
    let mut env = Enveloper::new(p, B).unwrap();
    let mut rows = Vec::new();
    for i in 0..1600 {
        let x = 0.6 + i as f64 * dx;
        env.update(&road, &pose(x, 0.0, 0.0, speed), A, B);
        rows.push((env.envelope().beta_y, env.envelope().d_beta_y_dt));
    }
    let peak = rows.iter().map(|r| r.1.abs()).fold(0.0, f64::max);
    assert!(peak > 1.0);
    let mut err: f64 = 0.0;
    for i in 4..rows.len() - 4 {
        // average over ±4 samples to cross the node grid (2.5 mm)
        let fd = (rows[i + 4].0 - rows[i - 4].0) / (8.0 * dx) * speed;
        let avg = rows[i - 4..=i + 4].iter().map(|r| r.1).sum::<f64>() / 9.0;
        err = err.max((fd - avg).abs());
    }
    assert!(err < 0.05 * peak, "err {err} of {peak}");
}

#[test]
fn bad_parameters_and_inputs_are_rejected_or_harmless() {
    let p = EnvelopeParams::tno_205_60r15();
    let bad = EnvelopeParams { c_e: f64::NAN, ..p };
    assert!(matches!(
        Enveloper::new(bad, B),
        Err(EnvelopeError::NotPositive {
            key: "ELLIPS_ORDER",
            ..
        })
    ));
    let bad = EnvelopeParams { n_length: 1, ..p };
    assert!(matches!(
        Enveloper::new(bad, B),
        Err(EnvelopeError::BadCount {
            key: "ELLIPS_NLENGTH",
            ..
        })
    ));
    // cams that could never be further apart than the nodes (ELLIPS_SHIFT 0.001)
    let bad = EnvelopeParams { p_ls: 1e-3, ..p };
    assert!(matches!(
        Enveloper::new(bad, B),
        Err(EnvelopeError::SpacingBelowNodes { .. })
    ));
    assert!(Enveloper::new(p, -1.0).is_err());
    let road = cleat(0.01, 0.02, 1.0, 10.0);
    let mut env = Enveloper::new(p, B).unwrap();
    let good = env.update(&road, &pose(0.98, 0.0, 0.0, 10.0), A, B);
    let mut nan = pose(0.99, 0.0, 0.0, 10.0);
    nan.p_EC_E.x = f64::NAN;
    assert_eq!(env.update(&road, &nan, A, B), good);
    // non-finite contact size: the last spacing is kept
    let q = env.update(&road, &pose(0.99, 0.0, 0.0, 10.0), f64::NAN, f64::INFINITY);
    assert!(q.p_ER_E.z.is_finite() && q.n_R_E.z.is_finite());
}

/// The enveloper against the definition, computed by brute force: road samples every
/// ROAD_INCREMENT along each row at the path positions i·ROAD_INCREMENT (the wheel drives
/// along +x, so the path coordinate is the earth x), linear in between on the fine grid
/// of ROAD_INCREMENT/4; the height of a cam resting at fine point n is the maximum over
/// every fine point within the reach of `h − z_low` (seed Eq. 2, no pruning); a cam
/// between fine points is interpolated linearly. Every cam height must agree to 1e-12 m
/// on a rough road (ISO 8608 class C, both tracks across the rows), on the oblique
/// cleat and on the cleat laid on the rough road, driving forwards by the distances
/// between enveloper updates (`step_on` updates at each half step: 39 km/h over half a
/// 1 ms and a 1.5 ms rig step, 5.4 and 4.1 mm; 80 km/h over half a 2 ms and a 1 ms
/// vehicle step, 22 and 11 mm), backwards, standing and jumping; with the .tir's
/// 10 × 10 cams, with 7 × 5 (an odd row count leaves a padding lane in the search's
/// row blocks) and with 23 × 3 (rows in three chunks of 5, 5 and 2 blocks).
/// A road with holes: NaN on stripes across it (30 % of its length) and, beyond x = 1.5 m,
/// on the rows left of y = 0.65 m, else the road it wraps.
struct Holes<'a>(&'a dyn Road);

impl Road for Holes<'_> {
    fn height(&self, x: f64, y: f64) -> f64 {
        if (7.0 * x).sin() > 0.6 || (y > 0.65 && x > 1.5) {
            f64::NAN
        } else {
            self.0.height(x, y)
        }
    }
}

#[test]
fn cam_heights_equal_the_brute_force_maximum() {
    use ringtire_road::iso8608::Iso8608;
    use ringtire_road::{AnyRoad, Layers};
    let p = EnvelopeParams::tno_205_60r15();
    let rough = Iso8608 {
        length: 20.0,
        ..Iso8608::bad_asphalt(3)
    }
    .generate();
    let oblique = cleat(0.01, 0.02, 1.2, 43.5);
    let both = Layers {
        layers: vec![AnyRoad::Profile(rough.clone()), AnyRoad::Obstacle(oblique)],
    };
    let holes = Holes(&rough);
    let roads: [(&str, &dyn Road); 4] = [
        ("rough", &rough),
        ("cleat", &oblique),
        ("both", &both),
        ("holes", &holes),
    ];
    let h = p.road_increment / FINE_PER_SAMPLE as f64;
    let w = (contour_reach(p.max_step, p.a_e, p.b_e, p.c_e) / h).floor() as i64;
    let contour: Vec<f64> = (0..=w)
        .map(|d| contour_height(d as f64 * h, p.a_e, p.b_e, p.c_e))
        .collect();
    let odd = EnvelopeParams {
        n_width: 7,
        n_length: 5,
        ..p
    };
    let wide = EnvelopeParams {
        n_width: 23,
        n_length: 3,
        ..p
    };
    let y0 = 0.6; // between the tracks (±0.75 m): the rows see both
    for (name, road, p) in roads
        .iter()
        .flat_map(|&(name, road)| [p, odd, wide].map(|q| (name, road, q)))
    {
        let (nw, nl) = (p.n_width, p.n_length);
        let mut env = Enveloper::new(p, B).unwrap();
        // a road's NaN is level ground at z = 0 (the enveloper's rule)
        let sample = |i: i64, y: f64| {
            let z = road.height(i as f64 * p.road_increment, y0 + y);
            if z.is_finite() { z } else { 0.0 }
        };
        let fine = |f: i64, y: f64| {
            let m = FINE_PER_SAMPLE as i64;
            let (i, t) = (f.div_euclid(m), f.rem_euclid(m) as f64 / m as f64);
            let (z0, z1) = (sample(i, y), sample(i + 1, y));
            z0 + t * (z1 - z0)
        };
        let node = |n: i64, y: f64| {
            (-w..=w)
                .map(|d| fine(n + d, y) - contour[d.unsigned_abs() as usize])
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let moves = [
            0.0054, 0.0054, 0.022, 0.0, -0.0031, 0.0054, 0.3, 0.022, 0.0011, 0.0041, 0.011,
        ];
        let mut x = 0.55;
        let mut z = vec![0.0; nw * nl];
        let mut worst: f64 = 0.0;
        for i in 0..160 {
            x += moves[i % moves.len()];
            env.update(road, &pose(x, y0, 0.0, 10.0), A, B);
            env.cam_heights_into(&mut z);
            let e = *env.envelope();
            let (mut zf, mut zr, mut moment) = (0.0, 0.0, 0.0);
            for (j, &y) in env.rows_y().iter().enumerate() {
                for k in 0..nl {
                    let u = (x - 0.5 * e.spacing + e.spacing * k as f64 / (nl - 1) as f64) / h;
                    let n = u.floor() as i64;
                    let (a, b) = (node(n, y), node(n + 1, y));
                    let expect = a + (u - n as f64) * (b - a);
                    worst = worst.max((z[j * nl + k] - expect).abs());
                    moment += y * expect;
                    if k == 0 {
                        zr += expect / nw as f64;
                    }
                    if k == nl - 1 {
                        zf += expect / nw as f64;
                    }
                }
            }
            let yy: f64 = env.rows_y().iter().map(|y| y * y).sum();
            assert!(
                (e.height - 0.5 * (zf + zr)).abs() < 1e-12,
                "{name}: w at {x}"
            );
            assert!((e.beta_y.tan() - (zf - zr) / e.spacing).abs() < 1e-10);
            assert!((e.beta_x.tan() - moment / (nl as f64 * yy)).abs() < 1e-10);
        }
        assert!(
            worst < 1e-12,
            "{name} {nw}x{nl}: cam heights differ by {worst} m"
        );
    }
}
