//! Sign conventions (ISO-W, MF-Tyre/MFeval: κ = −Vsx/|Vx|, tan α = Vsy/|Vx|), symmetry,
//! slip stiffnesses as derivatives, combined ≤ pure, limits, robustness and the
//! constructive relations. References: the definitions in Pacejka 2012 §4.3.2 and the
//! MFeval outputs in `data/reference/mfeval/`.

use std::path::Path;

use ringtire_mf::{LimitFlags, MagicFormula, MfInput, MfOptions, VerticalState};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

fn tyre(name: &str) -> MagicFormula {
    MagicFormula::from_file(Path::new(&format!("{ROOT}/data/tir/{name}"))).unwrap()
}

fn all() -> Vec<MagicFormula> {
    [
        "TNO_car205_60R15.tir",
        "MagicFormula61_Paramerters.tir",
        "MagicFormula62_Paramerters.tir",
    ]
    .map(tyre)
    .to_vec()
}

/// A copy of `t` with the lateral and longitudinal shifts and the asymmetric curvature
/// terms switched off, so the pure-slip curves are odd functions of the slip.
fn without_shifts(t: &MagicFormula) -> MagicFormula {
    let mut p = t.params().clone();
    p.c.scaling.lhy = 0.0;
    p.c.scaling.lvy = 0.0;
    p.c.scaling.lhx = 0.0;
    p.c.scaling.lvx = 0.0;
    p.c.lateral.pey3 = 0.0;
    p.c.longitudinal.pex4 = 0.0;
    MagicFormula::from_params(p, Vec::new(), "without shifts")
}

fn at(fz: f64, kappa: f64, alpha: f64, gamma: f64) -> MfInput {
    MfInput::new(fz, 16.7)
        .with_slip(kappa, alpha)
        .with_camber(gamma)
}

#[test]
fn positive_slip_angle_gives_negative_fy() {
    for t in all() {
        for fz in [1000.0, 4000.0, 8000.0] {
            assert!(t.forces(&at(fz, 0.0, 0.05, 0.0)).fy < 0.0);
            assert!(t.forces(&at(fz, 0.0, -0.05, 0.0)).fy > 0.0);
        }
    }
}

#[test]
fn positive_slip_ratio_gives_positive_fx() {
    for t in all() {
        assert!(t.forces(&at(4000.0, 0.1, 0.0, 0.0)).fx > 0.0, "driving");
        assert!(t.forces(&at(4000.0, -0.1, 0.0, 0.0)).fx < 0.0, "braking");
    }
}

#[test]
fn positive_slip_angle_gives_positive_aligning_moment() {
    for t in all() {
        let f = t.forces(&at(4000.0, 0.0, 0.03, 0.0));
        assert!(f.mz > 0.0 && f.t > 0.0, "Mz {} t {}", f.mz, f.t);
    }
}

#[test]
fn rolling_resistance_opposes_rolling() {
    for t in all() {
        assert!(
            t.forces(&at(4000.0, 0.0, 0.0, 0.0)).my < 0.0,
            "forward: My < 0"
        );
        let back = MfInput {
            vx: -10.0,
            ..at(4000.0, 0.0, 0.0, 0.0)
        };
        assert!(t.forces(&back).my > 0.0, "reverse: My > 0");
    }
}

#[test]
fn reverse_rolling_flips_fx() {
    for t in all() {
        let fwd = t.forces(&MfInput {
            vx: 10.0,
            ..at(4000.0, 0.1, 0.0, 0.0)
        });
        let rev = t.forces(&MfInput {
            vx: -10.0,
            ..at(4000.0, 0.1, 0.0, 0.0)
        });
        assert!(
            (fwd.fx + rev.fx).abs() < 1e-9 * fwd.fx.abs(),
            "MFeval: Fx0 changes sign with Vx"
        );
    }
}

#[test]
fn positive_inclination_gives_negative_camber_thrust() {
    // All three files have PKY6 < 0: camber thrust is negative for γ > 0 (ISO-W).
    for t in all() {
        let f0 = t.forces(&at(4000.0, 0.0, 0.0, 0.0)).fy;
        assert!(t.forces(&at(4000.0, 0.0, 0.0, 0.05)).fy < f0);
    }
}

#[test]
fn mirrored_slip_angle_mirrors_fy_mz_without_shifts() {
    for t in all().iter().map(without_shifts) {
        for fz in [1000.0, 4000.0, 8000.0] {
            for a in [0.01, 0.05, 0.1, 0.25] {
                let (p, m) = (
                    t.forces(&at(fz, 0.0, a, 0.0)),
                    t.forces(&at(fz, 0.0, -a, 0.0)),
                );
                assert!(
                    (p.fy + m.fy).abs() <= 1e-9 * p.fy.abs(),
                    "Fy({a}) {} Fy(-{a}) {}",
                    p.fy,
                    m.fy
                );
            }
        }
    }
}

#[test]
fn mirrored_slip_ratio_mirrors_fx_without_shifts() {
    for t in all().iter().map(without_shifts) {
        for k in [0.01, 0.05, 0.2, 0.5] {
            let (p, m) = (
                t.forces(&at(4000.0, k, 0.0, 0.0)),
                t.forces(&at(4000.0, -k, 0.0, 0.0)),
            );
            assert!((p.fx + m.fx).abs() <= 1e-9 * p.fx.abs());
        }
    }
}

#[test]
fn cornering_stiffness_is_the_slope_at_zero_slip_angle() {
    for t in all().iter().map(without_shifts) {
        for (fz, p) in [(2000.0, None), (4000.0, None), (7000.0, Some(1.15))] {
            let p0 = t.params().c.operating_conditions.nompres;
            let input = |a: f64| MfInput {
                p: p.map(|f| f * p0),
                ..at(fz, 0.0, a, 0.0)
            };
            let h = 1e-6;
            let slope = (t.forces(&input(h)).fy - t.forces(&input(-h)).fy) / (2.0 * h);
            let kya = t.forces(&input(0.0)).kya;
            assert!(
                ((slope - kya) / kya).abs() < 1e-6,
                "Fz {fz}: dFy/dα {slope} vs Kyα {kya}"
            );
            let (_, kya2) = t.slip_stiffness(fz, 0.0, p.map_or(p0, |f| f * p0));
            assert!(((kya2 - kya) / kya).abs() < 1e-12);
        }
    }
}

#[test]
fn slip_stiffness_is_the_slope_at_zero_slip() {
    for t in all().iter().map(without_shifts) {
        for fz in [2000.0, 4000.0, 7000.0] {
            let h = 1e-7;
            let slope = (t.forces(&at(fz, h, 0.0, 0.0)).fx - t.forces(&at(fz, -h, 0.0, 0.0)).fx)
                / (2.0 * h);
            let kxk = t.forces(&at(fz, 0.0, 0.0, 0.0)).kxk;
            assert!(
                ((slope - kxk) / kxk).abs() < 1e-6,
                "dFx/dκ {slope} vs Kxκ {kxk}"
            );
        }
    }
}

#[test]
fn combined_slip_does_not_exceed_pure_slip() {
    for t in all() {
        for fz in [1000.0, 4000.0, 8000.0] {
            for i in 0..=20 {
                let k = -0.5 + 0.05 * i as f64;
                for j in 0..=20 {
                    let a = (-15.0 + 1.5 * j as f64).to_radians();
                    if k.abs() < 0.02 || a.abs() < 0.02 {
                        continue; // the small combined-slip shifts RHX1, RHY1 act here
                    }
                    let c = t.forces(&at(fz, k, a, 0.0));
                    let fx0 = t.forces(&at(fz, k, 0.0, 0.0)).fx;
                    assert!(
                        c.fx.abs() <= fx0.abs() * (1.0 + 1e-12),
                        "Fx {} > Fx0 {fx0} at κ {k} α {a}",
                        c.fx
                    );
                    let mut p = t.params().clone();
                    p.c.scaling.lvyka = 0.0; // without the κ-induced side force SVyκ
                    let u = MagicFormula::from_params(p, Vec::new(), "no SVyk");
                    let fy = u.forces(&at(fz, k, a, 0.0)).fy;
                    let fy0 = u.forces(&at(fz, 0.0, a, 0.0)).fy;
                    assert!(
                        fy.abs() <= fy0.abs() * (1.0 + 1e-12),
                        "Fy {fy} > Fy0 {fy0} at κ {k} α {a}"
                    );
                }
            }
        }
    }
}

#[test]
fn inputs_beyond_the_file_limits_are_clamped_and_flagged() {
    let t = tyre("MagicFormula62_Paramerters.tir"); // ALPMAX 0.96, CAMMAX 0.105, KPUMIN −1, FZMAX 18000
    let f = t.forces(&at(4000.0, 0.0, 1.2, 0.0));
    assert!(f.limits.contains(LimitFlags::ALPHA_HIGH));
    assert_eq!(f.fy, t.forces(&at(4000.0, 0.0, 0.96, 0.0)).fy);
    let f = t.forces(&at(4000.0, -1.4, 0.0, 0.2));
    assert!(f.limits.contains(LimitFlags::KAPPA_LOW) && f.limits.contains(LimitFlags::GAMMA_HIGH));
    assert_eq!(f.kappa, -1.0);
    assert_eq!(f.gamma, 0.105);
    let f = t.forces(&at(25000.0, 0.0, 0.0, 0.0));
    assert!(f.limits.contains(LimitFlags::FZ_HIGH) && f.fz == 18000.0);
    let off = t.clone().with_options(MfOptions {
        limits: false,
        ..MfOptions::default()
    });
    assert!(off.forces(&at(4000.0, 0.0, 1.2, 0.0)).limits.is_empty());
    assert!(
        t.forces(&MfInput::new(4000.0, 0.5))
            .limits
            .contains(LimitFlags::LOW_SPEED)
    );
}

#[test]
fn degenerate_conditions_give_finite_results() {
    for t in all() {
        for opts in [
            MfOptions::default(),
            MfOptions {
                turn_slip: true,
                ..MfOptions::default()
            },
        ] {
            let t = t.clone().with_options(opts);
            for (fz, vx, k, a) in [
                (0.0, 10.0, 0.1, 0.1),
                (-100.0, 10.0, 0.0, 0.0),
                (4000.0, 0.0, 0.3, 0.2),
                (4000.0, -20.0, -0.3, -0.2),
                (4000.0, 10.0, -1.0, 0.0),
                (50.0, 0.3, 5.0, 1.5),
            ] {
                let o = t.evaluate(&MfInput {
                    phit: 0.05,
                    ..MfInput::new(fz, vx).with_slip(k, a)
                });
                let f = &o.forces;
                for v in [
                    f.fx, f.fy, f.mx, f.my, f.mz, f.t, f.mzr, o.re, o.rl, o.rho, o.a, o.b,
                    o.sigma_x, o.sigma_y,
                ] {
                    assert!(v.is_finite(), "Fz {fz} Vx {vx} κ {k} α {a}: {o:?}");
                }
            }
            let f = t.forces(&MfInput::new(0.0, 10.0).with_slip(0.1, 0.1));
            assert!(
                f.fx == 0.0 && f.fy == 0.0 && f.mz == 0.0,
                "no load, no force"
            );
        }
    }
}

#[test]
fn load_and_deflection_are_inverse() {
    for t in all() {
        for gamma in [0.0, 0.05] {
            for (fx, fy) in [(0.0, 0.0), (1500.0, -2000.0)] {
                let st = VerticalState {
                    gamma,
                    omega: 50.0,
                    p: t.params().c.operating_conditions.nompres,
                    fx,
                    fy,
                };
                let mut last = 0.0;
                for fz in [500.0, 2000.0, 4000.0, 8000.0] {
                    let rho = t.deflection(fz, &st);
                    assert!(rho > last, "deflection grows with load");
                    last = rho;
                    let back = t.vertical_load(rho, &st);
                    assert!(
                        (back - fz).abs() < 1e-3 * fz,
                        "Fz {fz} -> ρ {rho} -> {back}"
                    );
                }
            }
        }
    }
}

#[test]
fn vertical_stiffness_at_nominal_load_is_the_files() {
    for t in all() {
        let c = &t.params().c;
        let st = VerticalState::at_rest(c.operating_conditions.nompres);
        let fz0 = c.vertical.fnomin;
        let h = 1e-5;
        let rho = t.deflection(fz0, &st);
        let cz = (t.vertical_load(rho + h, &st) - t.vertical_load(rho - h, &st)) / (2.0 * h);
        assert!(
            (cz / c.vertical.vertical_stiffness - 1.0).abs() < 1e-6,
            "[B2010 (4)]: Cz {cz}"
        );
    }
}

#[test]
fn bottoming_stiffens_beyond_the_rim() {
    let t = tyre("TNO_car205_60R15.tir");
    let c = &t.params().c;
    let st = VerticalState::at_rest(c.operating_conditions.nompres);
    let free = c.dimension.unloaded_radius * c.vertical.q_re0;
    let rho_b = free - c.dimension.rim_radius - c.vertical.bottom_offst;
    let h = 1e-4;
    let k_before = (t.vertical_load(rho_b - h, &st) - t.vertical_load(rho_b - 2.0 * h, &st)) / h;
    let k_after = (t.vertical_load(rho_b + 2.0 * h, &st) - t.vertical_load(rho_b + h, &st)) / h;
    assert!((k_after - k_before - c.vertical.bottom_stiff).abs() < 0.05 * c.vertical.bottom_stiff);
}

#[test]
fn carcass_and_relaxation_follow_the_file() {
    for t in all() {
        let c = &t.params().c;
        let (fz0, p0) = (c.vertical.fnomin, c.operating_conditions.nompres);
        let k = t.carcass_stiffness(fz0, p0);
        assert_eq!(k.cx, c.structural.longitudinal_stiffness);
        assert_eq!(k.cy, c.structural.lateral_stiffness);
        assert_eq!(k.cpsi, c.structural.yaw_stiffness);
        let (kxk, kya) = t.slip_stiffness(fz0, 0.0, p0);
        let (sx, sy) = t.relaxation_lengths(fz0, 0.0, p0);
        assert!((sx - kxk / k.cx).abs() < 1e-15 && (sy + kya / k.cy).abs() < 1e-15);
        let (a1, b1) = t.contact_patch(0.5 * fz0, p0);
        let (a2, b2) = t.contact_patch(fz0, p0);
        assert!(a2 > a1 && b2 > b1);
        assert!(t.effective_rolling_radius(fz0, 50.0, p0) < t.free_radius(50.0));
        assert!(t.free_radius(100.0) >= t.free_radius(0.0));
    }
}

#[test]
fn use_mode_digits_are_mfevals() {
    assert_eq!(MfOptions::from_use_mode(111), Some(MfOptions::default()));
    assert_eq!(
        MfOptions::from_use_mode(222),
        Some(MfOptions {
            turn_slip: true,
            alpha_star: true,
            limits: false
        })
    );
    assert_eq!(MfOptions::from_use_mode(131), None);
    assert_eq!(MfOptions::from_use_mode(1111), None);
}

/// `forces_with_trail` gives `forces` at α and, as its trail, `forces`' t and Mzr at the
/// second slip angle (limited as α is), for every file and option set.
#[test]
fn second_trail_equals_an_evaluation_at_that_slip_angle() {
    for t in all() {
        for mode in [111, 121, 112, 211] {
            let t = t
                .clone()
                .with_options(MfOptions::from_use_mode(mode).unwrap());
            for (i, alpha_t) in [-0.4, -0.05, 0.0, 0.02, 0.04, 0.3, 1.5]
                .into_iter()
                .enumerate()
            {
                let mut input = at(1500.0 + 1000.0 * i as f64, 0.07, 0.04, 0.03);
                input.phit = if mode % 10 == 2 { 0.1 } else { 0.0 };
                let (f, trail) = t.forces_with_trail(&input, alpha_t);
                assert_eq!(f, t.forces(&input), "mode {mode}: forces at α");
                let g = t.forces(&MfInput {
                    alpha: alpha_t,
                    ..input
                });
                for (name, a, b) in [("t", trail.t, g.t), ("Mzr", trail.mzr, g.mzr)] {
                    assert!(
                        (a - b).abs() <= 1e-12 * b.abs().max(1e-3),
                        "mode {mode}, α_t {alpha_t}: {name} {a} against {b}"
                    );
                }
            }
        }
    }
}
