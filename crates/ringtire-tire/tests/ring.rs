//! Validation of the rigid-ring tyre on the fixed-axle rig against the .tir's own
//! figures, the steady-state Magic Formula and the seed paper's modes
//! (`docs/validation/rigid-ring.md` lists every check with its source and tolerance).

use ringtire_core::{OdeState, Rk4, Rot3, System, Vec3};
use ringtire_mf::{MagicFormula, MfInput};
use ringtire_tire::modes::{Mode, held_rim_modes, rolling_modes};
use ringtire_tire::ring::RingState;
use ringtire_tire::{EffectivePlane, Rig, RigConfig, RigidRing, RingOverrides, Tire, TireInput};

const TIR: &str = "../../data/tir/TNO_car205_60R15.tir";

fn mf() -> MagicFormula {
    MagicFormula::from_file(TIR.as_ref()).expect("TNO tir parses")
}

fn ring() -> RigidRing {
    RigidRing::new(mf(), &RingOverrides::default()).expect("ring parameters")
}

fn rig(toml_text: &str) -> Rig<RigidRing> {
    let cfg: RigConfig = toml::from_str(toml_text).expect("rig toml");
    Rig::new(ring(), cfg, EffectivePlane::level(0.0)).expect("rig")
}

/// Channel index by name.
fn idx(rig: &Rig<RigidRing>, name: &str) -> usize {
    rig.channels()
        .iter()
        .position(|c| c.name == name)
        .expect(name)
}

/// Run `rig` for `duration` at step `h`, sampling every step.
fn run(rig: &mut Rig<RigidRing>, duration: f64, h: f64) -> Vec<Vec<f64>> {
    let n = rig.channels().len();
    let steps = (duration / h).round() as usize;
    let mut rows = Vec::with_capacity(steps);
    for _ in 0..steps {
        rig.step(h);
        let mut row = vec![0.0; n];
        rig.sample(&mut row);
        rows.push(row);
    }
    rows
}

fn first<'a>(modes: &'a [Mode], name: &str) -> &'a Mode {
    modes
        .iter()
        .find(|m| m.name == name)
        .unwrap_or_else(|| panic!("no {name} mode in {modes:?}"))
}

#[test]
fn held_rim_belt_modes_are_the_tir_frequencies() {
    // .tir [STRUCTURAL]: FREQ_LONG 76.63 (fore/aft and vertical), FREQ_LAT 41.47,
    // FREQ_YAW 53.46 (yaw and camber), FREQ_WINDUP 67.73 Hz, with DAMP_* ratios.
    let modes = held_rim_modes(&ring(), 0.0).unwrap();
    let natural = |m: &Mode| m.frequency_hz / (1.0 - m.damping_ratio.powi(2)).sqrt();
    for (name, f, zeta) in [
        ("longitudinal", 76.63, 0.04881),
        ("vertical", 76.63, 0.04881),
        ("lateral", 41.47, 0.005),
        ("camber", 53.46, 0.1),
        ("yaw", 53.46, 0.1),
        ("anti_phase_rotation", 67.73, 0.05157),
    ] {
        let m = first(&modes, name);
        assert!((natural(m) / f - 1.0).abs() < 1e-3, "{name}: {m:?}");
        assert!((m.damping_ratio - zeta).abs() < 1e-4, "{name}: {m:?}");
    }
}

#[test]
fn rolling_modes_match_the_seed_paper_within_ten_percent() {
    // Seed paper, section "Tire Model Validation": 205/60R15 at Fz 4000 N, 39 km/h.
    let modes = rolling_modes(ring(), 4000.0, 39.0).unwrap();
    for (name, f) in [
        ("in_phase_rotation", 35.0),
        ("camber", 43.0),
        ("yaw", 51.0),
        ("vertical", 78.0),
        ("anti_phase_rotation", 86.0),
    ] {
        let m = first(&modes, name);
        println!(
            "mode {name}: {:.2} Hz, zeta {:.3} (paper {f} Hz)",
            m.frequency_hz, m.damping_ratio
        );
        assert!(
            (m.frequency_hz / f - 1.0).abs() < 0.10,
            "{name}: {m:?} vs {f} Hz"
        );
        assert!(
            m.damping_ratio > 0.0 && m.damping_ratio < 1.0,
            "{name}: {m:?}"
        );
    }
}

#[test]
fn spinning_free_belt_splits_into_the_gyroscopic_whirl_pair() {
    // Axisymmetric rotor on isotropic tilt springs: ω² − (I_by·Ω/I_bx)·ω − c_bγ/I_bx = 0
    // (literature.md §3.6.2 item 1), BELT_IXX 0.3519, BELT_IYY 0.4889, FREQ_YAW 53.46 Hz.
    let tire = ring();
    let p = *tire.params();
    let omega = 35.6;
    let b = p.belt_iyy * omega / p.belt_ixx;
    let w0 = (p.c_bgamma / p.belt_ixx).sqrt();
    let (lo, hi) = (
        (-b + (b * b + 4.0 * w0 * w0).sqrt()) / 2.0,
        (b + (b * b + 4.0 * w0 * w0).sqrt()) / 2.0,
    );
    let modes = held_rim_modes(&tire, omega).unwrap();
    let tilt: Vec<&Mode> = modes
        .iter()
        .filter(|m| m.name == "camber" || m.name == "yaw")
        .collect();
    assert_eq!(tilt.len(), 2, "{modes:?}");
    let natural =
        |m: &Mode| m.frequency_hz / (1.0 - m.damping_ratio.powi(2)).sqrt() * std::f64::consts::TAU;
    assert!(
        (natural(tilt[0]) / lo - 1.0).abs() < 0.01,
        "{:?} vs {lo}",
        tilt[0]
    );
    assert!(
        (natural(tilt[1]) / hi - 1.0).abs() < 0.01,
        "{:?} vs {hi}",
        tilt[1]
    );
}

#[test]
fn camber_yaw_split_grows_with_speed() {
    // Seed paper: "the split in yaw and camber occurs with the increase in velocity due
    // to gyroscopic coupling".
    let split = |v: f64| {
        let modes = rolling_modes(ring(), 4000.0, v).unwrap();
        first(&modes, "yaw").frequency_hz - first(&modes, "camber").frequency_hz
    };
    // From the paper's 39 km/h up; below it the split stays near its standstill value
    // (docs/validation/rigid-ring.md).
    let s: Vec<f64> = [39.0, 70.0, 100.0, 140.0]
        .iter()
        .map(|&v| split(v))
        .collect();
    println!(
        "camber-yaw split at 39/70/100/140 km/h: {s:?} Hz; at 5 km/h {} Hz",
        split(5.0)
    );
    assert!(s.windows(2).all(|w| w[1] > w[0]), "split {s:?} Hz");
}

/// The tyre alone at standstill, rim locked, wheel centre held at `p` with orientation
/// `r`: integrate to rest and return the hub force and moment (E).
fn static_wrench(tire: &RigidRing, start: &RingState, p: Vec3, r: Rot3) -> (Vec3, Vec3, RingState) {
    let input = TireInput {
        p_EC_E: p,
        v_EC_E: Vec3::zeros(),
        r_EC: r,
        w_EC_E: Vec3::zeros(),
        omega_rim: 0.0,
        plane: EffectivePlane::level(0.0),
        pressure: 0.0,
    };
    struct Sys<'a>(&'a RigidRing, TireInput);
    impl System for Sys<'_> {
        fn len(&self) -> usize {
            RingState::LEN
        }
        fn derivative(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
            self.0.evaluate(&RingState::unpack(x), &self.1).0.pack(dx);
        }
    }
    let sys = Sys(tire, input);
    let mut x = vec![0.0; RingState::LEN];
    start.pack(&mut x);
    let mut rk = Rk4::new(RingState::LEN);
    let h = 2e-4;
    for i in 0..10_000 {
        rk.step(&sys, i as f64 * h, h, &mut x);
    }
    let s = RingState::unpack(&x);
    let out = tire.evaluate(&s, &input).1;
    (out.f_hub_E, out.m_hub_E, s)
}

/// The static stiffnesses (Cx, Cy, Cψ, Cz) of `tire` (unloaded radius `r0` [m]) standing
/// on a flat road at load `fz` [N]: the rim moved, the belt held where it is in space, so the sidewall, the residual
/// springs and the tread (through the slip states) all take up the displacement.
fn static_stiffnesses(tire: &RigidRing, r0: f64, fz: f64) -> [f64; 4] {
    // Height that carries fz at rest.
    let at = |z: f64| {
        let input = TireInput::at_rest(Vec3::new(0.0, 0.0, z));
        let s = tire.initial_state(&input);
        (tire.evaluate(&s, &input).1.f_hub_E.z, s)
    };
    let (mut lo, mut hi) = (0.6 * r0, r0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if at(mid).0 > fz { lo = mid } else { hi = mid }
    }
    let z0 = 0.5 * (lo + hi);
    let s0 = at(z0).1;
    let base = Vec3::new(0.0, 0.0, z0);
    let (f0, m0, s_eq) = static_wrench(tire, &s0, base, Rot3::identity());
    let moved = |dp: Vec3, dpsi: f64| {
        let mut s = s_eq;
        s.belt_offset -= dp;
        s.belt_rotation.z -= dpsi;
        static_wrench(
            tire,
            &s,
            base + dp,
            Rot3::from_axis_angle(&Vec3::z_axis(), dpsi),
        )
    };
    let d = 1e-4;
    let (fx, _, _) = moved(Vec3::new(d, 0.0, 0.0), 0.0);
    let (fy, _, _) = moved(Vec3::new(0.0, d, 0.0), 0.0);
    let (_, mz, _) = moved(Vec3::zeros(), 1e-3);
    let (fzp, _, _) = moved(Vec3::new(0.0, 0.0, -d), 0.0);
    let (fzm, _, _) = moved(Vec3::new(0.0, 0.0, d), 0.0);
    // The tyre's force on the rim opposes the displacement.
    [
        -(fx.x - f0.x) / d,
        -(fy.y - f0.y) / d,
        -(mz.z - m0.z) / 1e-3,
        (fzp.z - fzm.z) / (2.0 * d),
    ]
}

#[test]
fn static_stiffnesses_equal_the_tir_values() {
    // .tir: LONGITUDINAL_STIFFNESS 381913.4 N/m, LATERAL_STIFFNESS 157632.5 N/m,
    // YAW_STIFFNESS 5000 N m/rad, VERTICAL_STIFFNESS 209651.5 N/m, all at FNOMIN 4000 N.
    let tire = ring();
    assert!(tire.warnings().is_empty(), "{:?}", tire.warnings());
    let got = static_stiffnesses(&tire, 0.3135, 4000.0);
    for (name, got, want) in [
        ("Cx", got[0], 381_913.4),
        ("Cy", got[1], 157_632.5),
        ("Cpsi", got[2], 5000.0),
        ("Cz", got[3], 209_651.5),
    ] {
        println!("static {name}: {got:.1} vs .tir {want}");
        assert!((got / want - 1.0).abs() < 0.02, "{name}: {got} vs {want}");
    }
}

/// MFeval's MF 6.1 sample file: its belt (FREQ_LAT 40 Hz, FREQ_YAW 50 Hz, BELT_MASS 7 kg,
/// BELT_IXX 0.34 kg m²) is laterally softer, sidewall and camber in series, than its
/// LATERAL_STIFFNESS of 235337 N/m, so no residual spring can reach it: the ring is
/// built with the residual capped, says so in its warnings, and meets the file's other
/// three stiffnesses (measured: Cx +0.08 %, Cψ 0.00 %, Cz +0.17 %, Cy −38.5 %).
#[test]
fn a_lateral_stiffness_the_belt_cannot_reach_is_a_warning() {
    let mf = MagicFormula::from_file("../../data/tir/MagicFormula61_Paramerters.tir".as_ref())
        .expect("MF 6.1 sample tir parses");
    let r0 = mf.params().c.dimension.unloaded_radius;
    let tire = RigidRing::new(mf, &RingOverrides::default()).unwrap();
    let warnings = tire.warnings();
    assert!(
        warnings.len() == 1 && warnings[0].contains("LATERAL_STIFFNESS"),
        "{warnings:?}"
    );
    let got = static_stiffnesses(&tire, r0, 6752.0);
    println!("MF 6.1 sample static {got:.1?}; {}", warnings[0]);
    // .tir: LONGITUDINAL_STIFFNESS 407611.8 N/m, YAW_STIFFNESS 5000 N m/rad,
    // VERTICAL_STIFFNESS 322913 N/m at FNOMIN 6752 N.
    for (got, want) in [(got[0], 407_611.8), (got[2], 5000.0), (got[3], 322_913.0)] {
        assert!((got / want - 1.0).abs() < 0.02, "{got} vs {want}");
    }
    assert!(got[1] < 0.7 * 235_336.8, "Cy {}", got[1]);
}

#[test]
fn steady_rolling_converges_to_the_mf_steady_state() {
    let mf = mf();
    // Cornering at 3° and braking at about 4 % slip (driven rim), 4000 N, 39 km/h.
    for (toml_text, label) in [
        (
            "speed_kmh = 39.0\nfz_n = 4000.0\nslip_angle_deg = 3.0",
            "cornering",
        ),
        (
            "speed_kmh = 39.0\nfz_n = 4000.0\nslip_angle_deg = 1.0\nspin = \"driven\"\nwheel_speed_rpm = 326.0",
            "braking",
        ),
    ] {
        let mut r = rig(toml_text);
        let rows = run(&mut r, 1.5, 5e-4);
        let last = rows.last().unwrap();
        let (fz, vx, re, om) = (
            last[idx(&r, "contact.fz")],
            last[idx(&r, "vx")],
            last[idx(&r, "re")],
            last[idx(&r, "omega")],
        );
        let kappa = -(vx - re * om) / vx; // κ = −Vsx/|Vx|
        let alpha_wheel = if label == "cornering" {
            3f64.to_radians()
        } else {
            1f64.to_radians()
        };
        let o = mf
            .evaluate(&MfInput::new(fz, vx).with_slip(kappa, alpha_wheel))
            .forces;
        for (name, got, want) in [
            ("fx", last[idx(&r, "contact.fx")], o.fx),
            ("fy", last[idx(&r, "contact.fy")], o.fy),
            ("mz", last[idx(&r, "contact.mz")], o.mz),
            ("hub mz", last[idx(&r, "mz")], o.mz),
            ("hub fx", last[idx(&r, "fx")], o.fx),
            ("hub fy", last[idx(&r, "fy")], o.fy),
        ] {
            let scale = want.abs().max(0.01 * fz);
            println!("steady {label} {name}: ring {got:.3} MF {want:.3}");
            assert!(
                (got - want).abs() < 0.005 * scale,
                "{label} {name}: {got} vs MF {want} (kappa {kappa} state {}, alpha state {}, yaw {} {} mz {})",
                last[idx(&r, "kappa")],
                last[idx(&r, "alpha")],
                last[idx(&r, "deflection.belt.yaw")],
                last[idx(&r, "deflection.contact.yaw")],
                last[idx(&r, "contact.mz")]
            );
        }
    }
}

/// Distance travelled until `signal` first reaches 63.2 % of its change from `start` to
/// its final value [m].
fn relaxation_distance(signal: &[f64], times: &[f64], t_step: f64, speed: f64) -> f64 {
    let i0 = times.iter().position(|&t| t >= t_step).unwrap();
    let before = signal[i0.saturating_sub(1)];
    let after = signal[signal.len() - 1];
    let target = before + 0.632 * (after - before);
    let k = (i0..signal.len())
        .find(|&i| (signal[i] - target) * (after - before).signum() >= 0.0)
        .unwrap();
    // Linear interpolation between the samples around the crossing.
    let (s0, s1) = (signal[k - 1], signal[k]);
    let t_cross = times[k - 1] + (target - s0) / (s1 - s0) * (times[k] - times[k - 1]);
    (t_cross - t_step) * speed
}

#[test]
fn slip_angle_step_gives_the_mf_relaxation_length() {
    // σy = Kyα/Cy of the MF at 4000 N [B2010 (19)] (0.338 m, literature.md §2.4).
    let (_, sigma_y) = mf().relaxation_lengths(4000.0, 0.0, 220_000.0);
    let mut r = rig(
        "speed_kmh = 39.0\nfz_n = 4000.0\nslip_angle_deg = [[0.0, 0.0], [0.3, 0.0], [0.3, 1.0]]",
    );
    let h = 2.5e-4;
    let rows = run(&mut r, 1.5, h);
    let times: Vec<f64> = (1..=rows.len()).map(|i| i as f64 * h).collect();
    let fy: Vec<f64> = rows.iter().map(|row| row[idx(&r, "fy")]).collect();
    let sigma = relaxation_distance(&fy, &times, 0.3, 39.0 / 3.6);
    println!("relaxation: step {sigma:.4} m, MF sigma_y {sigma_y:.4} m");
    assert!(
        (sigma / sigma_y - 1.0).abs() < 0.10,
        "σ from the step {sigma} m vs MF σy {sigma_y} m"
    );
}

/// RMS of the difference of two equally sampled signals relative to the RMS of `b`.
fn relative_rms(a: &[f64], b: &[f64]) -> f64 {
    let d: f64 = a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum();
    let s: f64 = b.iter().map(|y| y * y).sum();
    (d / s).sqrt()
}

#[test]
fn halving_the_step_changes_the_forces_by_less_than_half_a_percent() {
    // The rig's recommended step (RK4) against half of it after a brake-torque step and a
    // slip-angle step; sampled at the same instants.
    for (toml_text, channels) in [
        (
            "speed_kmh = 39.0\nfz_n = 4000.0\nbrake_torque_nm = [[0.0, 0.0], [0.2, 0.0], [0.2, 600.0]]",
            ["fx", "fz", "omega"],
        ),
        (
            "speed_kmh = 39.0\nfz_n = 4000.0\nslip_angle_deg = [[0.0, 0.0], [0.2, 0.0], [0.2, 2.0]]",
            ["fy", "fz", "mz"],
        ),
    ] {
        let h = ringtire_tire::rig::RECOMMENDED_STEP_S;
        let coarse = {
            let mut r = rig(toml_text);
            run(&mut r, 0.8, h)
        };
        let fine = {
            let mut r = rig(toml_text);
            run(&mut r, 0.8, h / 2.0)
                .into_iter()
                .skip(1)
                .step_by(2)
                .collect::<Vec<_>>()
        };
        let skip = (0.2 / h).round() as usize;
        let r = rig(toml_text);
        for ch in channels {
            let i = idx(&r, ch);
            let a: Vec<f64> = coarse[skip..].iter().map(|row| row[i]).collect();
            let b: Vec<f64> = fine[skip..].iter().map(|row| row[i]).collect();
            let e = relative_rms(&a, &b);
            println!("halving {ch}: {:.4} % RMS", 100.0 * e);
            assert!(
                e < 0.005,
                "{toml_text}: {ch} changes by {:.3} % RMS",
                100.0 * e
            );
        }
    }
}

#[test]
fn free_vibration_decays() {
    // Axle held, wheel rolling freely at 39 km/h and at rest: a kick to the belt dies out.
    for speed in [39.0, 0.0] {
        let mut r = rig(&format!("speed_kmh = {speed}\naxle_height_m = 0.2927"));
        run(&mut r, 0.2, 5e-4);
        let mut y = r.packed_state().to_vec();
        y[0] += 1e-3; // belt x
        y[1] += 1e-3; // belt y
        y[2] += 1e-3; // belt z
        y[8] += 5e-3; // belt yaw
        r.set_packed_state(&y);
        let rows = run(&mut r, 1.5, 5e-4);
        let swing = |rows: &[Vec<f64>], ch: &str| {
            let i = idx(&r, ch);
            let v: Vec<f64> = rows.iter().map(|row| row[i]).collect();
            v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
        };
        for ch in ["fx", "fy", "fz", "mz"] {
            let (early, late) = (
                swing(&rows[..200], ch),
                swing(&rows[rows.len() - 200..], ch),
            );
            assert!(
                late < 0.01 * early,
                "{speed} km/h {ch}: swing {early} → {late}"
            );
        }
    }
}

#[test]
fn braked_wheel_locks_and_stays_locked_on_the_moving_road() {
    // 2000 N m exceeds μ·Fz·Re (≈ 1.1·4000·0.30 N m): the wheel locks and slides.
    let mut r = rig(
        "speed_kmh = 39.0\nfz_n = 4000.0\nbrake_torque_nm = [[0.0, 0.0], [0.1, 0.0], [0.1, 2000.0]]",
    );
    let rows = run(&mut r, 1.0, 5e-4);
    let (io, ifx, ilock) = (idx(&r, "omega"), idx(&r, "fx"), idx(&r, "brake_locked"));
    let lock_at = rows
        .iter()
        .position(|row| row[ilock] == 1.0)
        .expect("the brake locks the wheel");
    assert!(
        rows[lock_at..]
            .iter()
            .all(|row| row[io] == 0.0 && row[ilock] == 1.0),
        "wheel stays locked"
    );
    let fx_end = rows[rows.len() - 1][ifx];
    assert!(
        fx_end < -3000.0 && fx_end > -5500.0,
        "sliding force {fx_end} N"
    );
    assert!(rows.iter().flatten().all(|v| v.is_finite()));
}

#[test]
fn braked_wheel_comes_to_rest_and_stays_at_rest() {
    // The road decelerates to standstill under a held brake; then nothing moves.
    let mut r = rig(
        "speed_kmh = [[0.0, 39.0], [0.2, 39.0], [1.7, 0.0]]\nfz_n = 4000.0\nbrake_torque_nm = [[0.0, 0.0], [0.2, 0.0], [0.2, 400.0]]",
    );
    let rows = run(&mut r, 3.0, 5e-4);
    assert!(rows.iter().flatten().all(|v| v.is_finite()));
    let tail = &rows[rows.len() - 2000..]; // last second
    let (io, ifx, iwind, ix) = (
        idx(&r, "omega"),
        idx(&r, "fx"),
        idx(&r, "deflection.belt.windup"),
        idx(&r, "axle.x"),
    );
    assert!(tail.iter().all(|row| row[io] == 0.0), "rim at rest");
    let spread = |i: usize| {
        let v: Vec<f64> = tail.iter().map(|row| row[i]).collect();
        v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
    };
    assert!(spread(ifx) < 1.0, "no chatter: Fx spread {} N", spread(ifx));
    // Creep: the mean wind-up over the first and the last 0.1 s of that second.
    let mean =
        |rows: &[Vec<f64>]| rows.iter().map(|row| row[iwind]).sum::<f64>() / rows.len() as f64;
    let creep = (mean(&tail[tail.len() - 200..]) - mean(&tail[..200])).abs();
    assert!(creep < 1e-7, "no creep: wind-up moved {creep} rad");
    assert!(spread(ix) < 1e-9, "axle at rest");
}

#[test]
fn wheel_lifted_off_the_road_carries_no_contact_force() {
    let mut r = rig(
        "speed_kmh = 39.0\naxle_height_m = [[0.0, 0.2927], [0.1, 0.2927], [0.15, 0.40], [0.4, 0.40], [0.45, 0.2927]]",
    );
    let rows = run(&mut r, 0.8, 5e-4);
    assert!(rows.iter().flatten().all(|v| v.is_finite()));
    let (ifz, ifx, ify, ihub) = (
        idx(&r, "contact.fz"),
        idx(&r, "contact.fx"),
        idx(&r, "contact.fy"),
        idx(&r, "fz"),
    );
    let airborne = &rows[500..800]; // 0.25–0.4 s
    assert!(
        airborne
            .iter()
            .all(|row| row[ifz] == 0.0 && row[ifx] == 0.0 && row[ify] == 0.0)
    );
    // On average the hub carries only the belt's weight (BELT_MASS 7.698 kg).
    let mean = airborne.iter().map(|row| row[ihub]).sum::<f64>() / airborne.len() as f64;
    assert!(
        (mean + 7.698 * 9.81).abs() < 10.0,
        "hub load in the air {mean} N"
    );
    let end = rows[rows.len() - 1][ifz];
    assert!(
        (end / 4000.0 - 1.0).abs() < 0.05,
        "back on the road: {end} N"
    );
    // One warning, at the step where the load first vanished (the axle rises from 0.1 s).
    let lift = rows.iter().position(|row| row[ifz] == 0.0).unwrap() as f64 * 5e-4;
    assert_eq!(r.warnings().len(), 1, "{:?}", r.warnings());
    let w = &r.warnings()[0];
    assert!(
        w.starts_with("the tire lost contact with the road at t = "),
        "{w}"
    );
    let at: f64 = w["the tire lost contact with the road at t = ".len()..][..6]
        .parse()
        .unwrap();
    assert!(
        at > 0.1 && at <= lift,
        "warned at {at} s, load 0 from {lift} s"
    );
}

/// An axle pushed down to 5 mm below RIM_RADIUS + BOTTOM_OFFST (0.1905 + 0.01 m) bottoms
/// the rim: the bottoming stiffness (BOTTOM_STIFF 2e6 N/m) adds its load and the rig
/// warns once, not while the axle is above that radius.
#[test]
fn a_rim_pushed_onto_the_road_bottoms_with_a_warning() {
    let mut r = rig(
        "speed_kmh = 39.0\naxle_height_m = [[0.0, 0.2927], [0.1, 0.2927], [0.2, 0.1955], [0.3, 0.1955]]",
    );
    let rows = run(&mut r, 0.1, 5e-4);
    assert!(r.warnings().is_empty(), "{:?}", r.warnings());
    let rows_low = run(&mut r, 0.2, 5e-4);
    assert!(
        rows.iter()
            .chain(&rows_low)
            .flatten()
            .all(|v| v.is_finite())
    );
    assert_eq!(r.warnings().len(), 1, "{:?}", r.warnings());
    assert!(
        r.warnings()[0].starts_with(
            "the rim bottomed (loaded radius below RIM_RADIUS + BOTTOM_OFFST) at t = "
        ),
        "{:?}",
        r.warnings()
    );
    let fz = rows_low.last().unwrap()[idx(&r, "contact.fz")];
    assert!(fz > 0.005 * 2e6, "bottomed load {fz} N");
}

#[test]
fn positive_slip_angle_gives_negative_fy_forwards_and_positive_in_reverse() {
    let fy = |speed: f64| {
        let mut r = rig(&format!(
            "speed_kmh = {speed}\nfz_n = 4000.0\nslip_angle_deg = 2.0"
        ));
        let rows = run(&mut r, 1.0, 5e-4);
        assert!(rows.iter().flatten().all(|v| v.is_finite()));
        rows[rows.len() - 1][idx(&r, "fy")]
    };
    let (fwd, rev) = (fy(39.0), fy(-20.0));
    assert!(fwd < -1000.0, "forward {fwd}");
    assert!(rev > 1000.0, "reverse {rev}");
}

#[test]
fn example_override_file_parses_and_builds_a_tyre() {
    let ov = RingOverrides::from_file("../../data/ring/example_overrides.toml".as_ref()).unwrap();
    let tuned = RigidRing::new(mf(), &ov).unwrap();
    let base = ring();
    assert!((tuned.params().c_bx / base.params().c_bx - 1.0).abs() < 1e-12);
    assert!(RingOverrides::from_file("../../data/ring/missing.toml".as_ref()).is_err());
}

/// The rig finds its axle height from above: the MF 6.1 sample tyre of MFeval (R0 0.394 m,
/// rim 0.254 m) carries 4000 N at its equilibrium, though its static state with the wheel
/// centre on the road (where a search from below started) carries nothing.
#[test]
fn the_rig_finds_the_axle_height_of_a_large_tyre() {
    let mf = MagicFormula::from_file("../../data/tir/MagicFormula61_Paramerters.tir".as_ref())
        .expect("MF 6.1 sample tir parses");
    let tire = RigidRing::new(mf, &RingOverrides::default()).expect("ring parameters");
    let cfg: RigConfig = toml::from_str("speed_kmh = 39.0\nfz_n = 4000.0").unwrap();
    let rig = Rig::new(tire, cfg, EffectivePlane::level(0.0)).expect("rig at 4000 N");
    // the hub's load: the contact's less the belt's weight
    let fz = rig.output().f_hub_E.z;
    assert!((fz / 4000.0 - 1.0).abs() < 1e-6, "{fz} N");
    let z = rig.wheel_centre().z;
    assert!(z > 0.254 && z < 0.394, "axle at {z} m");
}
