//! The .tir reader: `[UNITS]` (a file in mm/kN/deg equals its SI twin), PAC2002 files
//! without FITTYP, table sections, scoping and warnings, and every error kind with the
//! file, line and key it names.

use std::path::Path;

use ringtire_mf::{MagicFormula, MfInput, MfOptions, MfVersion, TirError};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

fn load(path: &str) -> MagicFormula {
    MagicFormula::from_file(Path::new(&format!("{ROOT}/{path}"))).unwrap()
}

/// The sample grid both twins are evaluated on.
fn grid() -> Vec<MfInput> {
    let mut v = Vec::new();
    for fz in [1000.0, 4000.0, 8000.0] {
        for k in [-0.5, -0.05, 0.0, 0.1, 0.5] {
            for a in [-15.0f64, -2.0, 0.0, 4.0, 15.0] {
                for g in [-4.0f64, 0.0, 4.0] {
                    for (vx, p) in [(16.7, None), (5.0, Some(3.1e5)), (0.6, None)] {
                        v.push(MfInput {
                            p,
                            ..MfInput::new(fz, vx)
                                .with_slip(k, a.to_radians())
                                .with_camber(g.to_radians())
                        });
                    }
                }
            }
        }
    }
    v
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

#[test]
fn a_file_in_mm_kn_deg_equals_its_si_twin() {
    let si = load("data/tir/MagicFormula62_Paramerters.tir");
    let mm = load("crates/ringtire-mf/tests/fixtures/mf62_mm_kN_deg.tir");
    assert_eq!(mm.params().units.length, 1e-3);
    assert_eq!(mm.params().units.force, 1e3);
    for opts in [
        MfOptions::default(),
        MfOptions {
            turn_slip: true,
            ..MfOptions::default()
        },
    ] {
        let (si, mm) = (si.clone().with_options(opts), mm.clone().with_options(opts));
        for input in grid() {
            let (a, b) = (
                si.evaluate(&MfInput {
                    phit: 0.02,
                    ..input
                }),
                mm.evaluate(&MfInput {
                    phit: 0.02,
                    ..input
                }),
            );
            let (fa, fb) = (&a.forces, &b.forces);
            for (x, y) in [
                (fa.fx, fb.fx),
                (fa.fy, fb.fy),
                (fa.mx, fb.mx),
                (fa.my, fb.my),
                (fa.mz, fb.mz),
                (a.rl, b.rl),
                (a.re, b.re),
                (a.a, b.a),
                (a.b, b.b),
                (a.sigma_x, b.sigma_x),
                (a.sigma_y, b.sigma_y),
            ] {
                assert!(close(x, y), "{input:?}: SI {x} vs mm/kN/deg {y}");
            }
            assert_eq!(fa.limits, fb.limits);
        }
    }
    let (p, q) = (&si.params().c, &mm.params().c);
    assert!(close(
        p.vertical.vertical_stiffness,
        q.vertical.vertical_stiffness
    ));
    assert!(close(
        p.operating_conditions.nompres,
        q.operating_conditions.nompres
    ));
    assert!(close(p.slip_angle_range.alpmax, q.slip_angle_range.alpmax));
    assert!(close(p.inertia.belt_ixx, q.inertia.belt_ixx));
    assert!(close(p.vertical.q_cam2, q.vertical.q_cam2));
}

#[test]
fn pac2002_file_without_fittyp_reads_as_mf52() {
    let a = load("crates/ringtire-mf/tests/fixtures/mf52_sample.tir");
    let b = load("crates/ringtire-mf/tests/fixtures/pac2002_nofittyp.tir");
    assert_eq!(a.version(), MfVersion::Mf52);
    assert_eq!(b.version(), MfVersion::Mf52);
    assert!(b.warnings().iter().any(|w| w.message.contains("no FITTYP")));
    assert!(
        b.warnings()
            .iter()
            .any(|w| w.message.contains("[GOODYEAR]"))
    );
    assert!(b.params().extra.iter().any(|e| e.key == "VENDOR_KEY"));
    let curve = b
        .params()
        .tables
        .iter()
        .find(|t| t.section == "DEFLECTION_LOAD_CURVE")
        .unwrap();
    assert_eq!(curve.columns, ["pen", "fz"]);
    assert_eq!(curve.rows.len(), 4);
    assert_eq!(curve.rows[2], vec![0.010, 2900.0]);
    assert_eq!(
        a.params()
            .tables
            .iter()
            .find(|t| t.section == "SHAPE")
            .unwrap()
            .rows
            .len(),
        4
    );
    for input in grid() {
        assert_eq!(a.evaluate(&input), b.evaluate(&input));
    }
}

#[test]
fn every_section_of_the_tno_file_is_read() {
    let t = load("data/tir/TNO_car205_60R15.tir");
    let c = &t.params().c;
    assert_eq!(t.version(), MfVersion::Mf62);
    assert_eq!(t.params().header.tyreside, "Left");
    assert_eq!(
        t.params().header.function_name,
        "TNO_DelftTyre_Adams_interface::TYR815"
    );
    assert_eq!(c.inertia.mass, 9.3);
    assert_eq!(c.inertia.belt_mass, 7.698);
    assert_eq!(c.inertia.belt_iyy, 0.4889);
    assert_eq!(c.structural.freq_windup, 67.73);
    assert_eq!(c.structural.damp_lat, 0.005);
    assert_eq!(c.structural.pcfy3, 0.24993);
    assert_eq!(c.contact_patch.ellips_order, 1.5257);
    assert_eq!(c.contact_patch.ellips_nwidth, 10.0);
    assert_eq!(c.model.road_increment, 0.01);
    assert_eq!(c.turn_slip.qdrp1, 1.0);
    assert_eq!(c.get("VERTICAL", "Q_FYS3"), Some(88211.7));
    assert!(t.warnings().is_empty(), "{:?}", t.warnings());
}

fn err(text: &str) -> TirError {
    MagicFormula::from_tir_str(text, "bad.tir").unwrap_err()
}

const HEAD: &str = "[MODEL]\nFITTYP = 61\n";

#[test]
fn every_parser_error_names_file_line_and_key() {
    let cases: [(&str, &[&str]); 14] = [
        ("[MODEL\nFITTYP = 61\n", &["bad.tir:1", "]"]),
        ("[MODEL] junk\n", &["bad.tir:1", "junk"]),
        ("[]\n", &["bad.tir:1", "empty section"]),
        (
            "FITTYP = 61\n",
            &["bad.tir:1", "FITTYP", "before the first"],
        ),
        (
            "[MODEL]\nthis is not a key value line\n",
            &["bad.tir:2", "KEY = value"],
        ),
        ("[MODEL]\nFIT TYP = 61\n", &["bad.tir:2", "invalid key"]),
        (
            "[MODEL]\nFITTYP =\n",
            &["bad.tir:2", "FITTYP", "missing value"],
        ),
        (
            "[MODEL]\nFITTYP = 61\nTYRESIDE = 'LEFT\n",
            &["bad.tir:3", "TYRESIDE", "unterminated"],
        ),
        (
            "[MODEL]\nTYRESIDE = 'LEFT' trailing\n",
            &["bad.tir:2", "TYRESIDE"],
        ),
        (
            "[MODEL]\nFITTYP = 61\n[VERTICAL]\nFNOMIN = 4OOO $ letter O\n",
            &["bad.tir:4:", "FNOMIN", "4OOO"],
        ),
        (
            "[UNITS]\nLENGTH = 'furlong'\n[MODEL]\nFITTYP = 61\n",
            &["bad.tir:2", "LENGTH", "furlong"],
        ),
        (
            "[MODEL]\nFITTYP = 61\n[SHAPE]\n{radial width}\n1.0 x\n",
            &["bad.tir:5", "SHAPE", "x"],
        ),
        (
            "[MODEL]\nFITTYP = 61\n[SHAPE]\n{radial width}\n1.0 0.5 0.7\n",
            &["bad.tir:5", "3 values"],
        ),
        (
            "[MODEL]\nFITTYP = 61\n[VERTICAL]\nFNOMIN = 1e999\n",
            &["bad.tir:4", "FNOMIN"],
        ),
    ];
    for (text, needles) in cases {
        let e = err(text).to_string();
        for n in needles {
            assert!(
                e.contains(n),
                "error for {text:?} is `{e}`, expected it to contain `{n}`"
            );
        }
    }
    assert!(matches!(
        err("[MODEL]\nFITTYP = 52\n"),
        TirError::UnsupportedVersion { .. }
    ));
    assert!(err("[MODEL]\nFITTYP = 52\n").to_string().contains("FITTYP"));
    assert!(matches!(
        err("[MODEL]\nLONGVL = 10\n"),
        TirError::UnsupportedVersion { .. }
    ));
    assert!(matches!(
        err("[MODEL]\nFITTYP = 61.5\n"),
        TirError::UnsupportedVersion { .. }
    ));
    let e = err(&format!("{HEAD}[DIMENSION]\nUNLOADED_RADIUS = 0\n"));
    assert!(
        matches!(e, TirError::InvalidValue { .. }) && e.to_string().contains("UNLOADED_RADIUS")
    );
    let e = err(&format!("{HEAD}[VERTICAL]\nQ_FZ2 = 1e9\n"));
    assert!(e.to_string().contains("Q_FZ2"));
    // an empty validity range (the inputs are clamped to it)
    let e = err(&format!(
        "{HEAD}[LONG_SLIP_RANGE]\nKPUMIN = 1.5\nKPUMAX = -1.5\n"
    ));
    assert!(
        e.to_string().contains("KPUMIN") && e.to_string().contains("KPUMAX"),
        "{e}"
    );
    let e = MagicFormula::from_file(Path::new("/nonexistent/x.tir")).unwrap_err();
    assert!(matches!(e, TirError::Io { .. }) && e.to_string().contains("/nonexistent/x.tir"));
}

#[test]
fn unknown_misplaced_and_duplicate_keys_are_warnings() {
    let text = "[MODEL]\r\nFITTYP = 61   $ version\r\nMYSTERY = 3\r\n[VERTICAL]\r\nFNOMIN = 4000\r\nFNOMIN = 4500\r\n\
                [LATERAL_COEFFICIENTS]\r\nPCX1 = 1.7\r\n[VENDOR]\r\nX = 1\r\n";
    let t = MagicFormula::from_tir_str(text, "w.tir").unwrap();
    let w: Vec<String> = t.warnings().iter().map(ToString::to_string).collect();
    assert!(
        w.iter()
            .any(|m| m.contains("line 3") && m.contains("MYSTERY")),
        "{w:?}"
    );
    assert!(
        w.iter()
            .any(|m| m.contains("line 6") && m.contains("duplicate")),
        "{w:?}"
    );
    assert!(
        w.iter()
            .any(|m| m.contains("line 8") && m.contains("PCX1") && m.contains("LONGITUDINAL")),
        "{w:?}"
    );
    assert!(w.iter().any(|m| m.contains("[VENDOR]")), "{w:?}");
    assert_eq!(
        t.params().c.vertical.fnomin,
        4500.0,
        "the last value wins (as MFeval)"
    );
    assert_eq!(t.params().c.longitudinal.pcx1, 1.7);
    assert_eq!(
        t.params().c.lateral.pky1,
        -20.0,
        "missing keys take MFeval's defaults"
    );
}

#[test]
fn lines_may_end_with_lf_crlf_or_cr_alone() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/tir/TNO_car205_60R15.tir");
    let lf = std::fs::read_to_string(&path)
        .unwrap()
        .replace("\r\n", "\n");
    let input = MfInput::new(4000.0, 16.7)
        .with_slip(0.05, 0.02)
        .with_camber(0.01);
    let reference = MagicFormula::from_tir_str(&lf, "lf.tir").unwrap();
    for (ending, name) in [("\r\n", "crlf.tir"), ("\r", "cr.tir")] {
        let t = MagicFormula::from_tir_str(&lf.replace('\n', ending), name).unwrap();
        assert_eq!(t.params(), reference.params(), "{name}");
        assert_eq!(t.forces(&input), reference.forces(&input), "{name}");
    }
    // an error in a CR-only file names its line like any other
    let bad = lf
        .replacen("FNOMIN", "FNOMIN = = 4000\nX", 1)
        .replace('\n', "\r");
    let e = MagicFormula::from_tir_str(&bad, "cr.tir")
        .unwrap_err()
        .to_string();
    let line = lf.lines().position(|l| l.starts_with("FNOMIN")).unwrap() + 1;
    assert!(e.contains(&format!("cr.tir:{line}:")), "{e}");
}

#[test]
fn numbers_strings_and_comments_in_all_spellings() {
    let text = "\u{feff}$ header\n! bang comment\n[MODEL]\n  FITTYP                   = 62                $v\nTYRESIDE ='RIGHT'\n\
                PROPERTY_FILE_FORMAT= \"USER\" ! x\n[VERTICAL]\nFNOMIN\t=\t4.5D+03\nVERTICAL_STIFFNESS = .2e6\nQ_V1 = -.5E-3\nQ_FZ2 = 1.\n";
    let t = MagicFormula::from_tir_str(text, "s.tir").unwrap();
    let c = &t.params().c;
    assert_eq!(c.vertical.fnomin, 4500.0);
    assert_eq!(c.vertical.vertical_stiffness, 2e5);
    assert_eq!(c.vertical.q_v1, -5e-4);
    assert_eq!(c.vertical.q_fz2, 1.0);
    assert_eq!(t.params().header.tyreside, "RIGHT");
    assert_eq!(t.params().header.property_file_format, "USER");
}
