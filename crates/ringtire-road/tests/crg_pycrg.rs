//! OpenCRG heights against the official C library (PyPI `pycrg` 2.2.0, default options),
//! on every file in `data/crg`: z to 1e-6 m, u and v to 1e-6 m, on points inside, on and
//! near the borders, far outside (border modes) and around curved reference lines.
//! Needs `python3` with `pycrg` (`.ci/requirements.txt`); fails clearly without it.

use std::path::{Path, PathBuf};
use std::process::Command;

use rand::{RngExt, SeedableRng};
use ringtire_road::crg::CrgHistory;
use ringtire_road::{CrgRoad, Road};

const TOL_M: f64 = 1e-6;

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/crg")
}

/// A test point: (kind, a, b) with kind "uv" or "xy".
type Point = (&'static str, f64, f64);
/// A file and the points to evaluate on it.
type Job = (PathBuf, Vec<Point>);

/// Test points: (kind, a, b) with kind "uv" or "xy"; `scale` thins them out.
fn points(road: &CrgRoad, seed: u64, scale: usize) -> Vec<Point> {
    let (u0, u1) = road.u_range();
    let (v0, v1) = road.v_range();
    let (lu, lv) = (u1 - u0, v1 - v0);
    let mut p = Vec::new();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    // a (u, v) lattice from well before to well after the surface, both in (u, v) and,
    // mapped to the world, in (x, y); exact borders included
    let nu = 36 / scale;
    let us: Vec<f64> = (0..=nu)
        .map(|i| u0 - 0.2 * lu + 1.4 * lu * i as f64 / nu as f64)
        .chain([u0, u1])
        .collect();
    let vs: Vec<f64> = (0..=16)
        .map(|i| v0 - 0.5 * lv + 2.0 * lv * i as f64 / 16.0)
        .chain([v0, v1, 0.0])
        .collect();
    for &u in &us {
        for &v in &vs {
            p.push(("uv", u, v));
        }
    }
    // random points over the surface and its surroundings
    for _ in 0..600 / scale {
        let u = u0 - 0.1 * lu + 1.2 * lu * rng.random::<f64>();
        let v = v0 - 0.3 * lv + 1.6 * lv * rng.random::<f64>();
        p.push(("uv", u, v));
        let (x, y) = road.uv_to_xy(u, v);
        p.push(("xy", x, y));
    }
    // a track along the surface, as a wheel would sample it (exercises the history)
    let n_track = 400 / scale;
    for i in 0..n_track {
        let u = u0 - 0.05 * lu + 1.1 * lu * i as f64 / n_track as f64;
        let v = v0 + lv * (0.3 + 0.2 * (i as f64 * 0.05).sin());
        let (x, y) = road.uv_to_xy(u, v);
        p.push(("xy", x, y));
    }
    // a world bounding box around the reference line, with margins
    let mut bb = [
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ];
    for i in 0..=200 {
        let u = u0 + lu * i as f64 / 200.0;
        for v in [v0, v1] {
            let (x, y) = road.uv_to_xy(u, v);
            bb = [bb[0].min(x), bb[1].max(x), bb[2].min(y), bb[3].max(y)];
        }
    }
    let m = 0.2 * (bb[1] - bb[0]).max(bb[3] - bb[2]);
    for _ in 0..400 / scale {
        let x = bb[0] - m + (bb[1] - bb[0] + 2.0 * m) * rng.random::<f64>();
        let y = bb[2] - m + (bb[3] - bb[2] + 2.0 * m) * rng.random::<f64>();
        p.push(("xy", x, y));
    }
    p
}

/// Runs the oracle once for several (file, points) jobs; returns each job's rows, or
/// `None` where pycrg refuses the file.
fn run_oracle(jobs: &[Job], dir: &Path) -> Vec<Option<Vec<Vec<f64>>>> {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/pycrg_oracle.py");
    let mut cmd = Command::new("python3");
    cmd.arg(&script);
    for (k, (crg, pts)) in jobs.iter().enumerate() {
        let input = dir.join(format!("points{k}.csv"));
        let mut text = String::from("kind,a,b\n");
        for (kind, a, b) in pts {
            text.push_str(&format!("{kind},{a:e},{b:e}\n"));
        }
        std::fs::write(&input, text).unwrap();
        cmd.arg(crg)
            .arg(&input)
            .arg(dir.join(format!("oracle{k}.csv")));
    }
    let status = cmd.status().unwrap_or_else(|e| {
        panic!("cannot run python3 ({e}); the OpenCRG oracle needs python3 with pycrg==2.2.0")
    });
    assert!(
        status.success(),
        "the pycrg oracle failed (exit {status}); install it with `pip install pycrg==2.2.0`"
    );
    (0..jobs.len())
        .map(|k| {
            let text = std::fs::read_to_string(dir.join(format!("oracle{k}.csv"))).unwrap();
            if text.starts_with("refused") {
                return None;
            }
            let rows = text
                .lines()
                .skip(1)
                .map(|l| {
                    l.split(',')
                        .skip(1)
                        .map(|s| s.parse::<f64>().unwrap())
                        .collect()
                })
                .collect();
            Some(rows)
        })
        .collect()
}

fn close(a: f64, b: f64) -> bool {
    (a.is_nan() && b.is_nan()) || (a - b).abs() <= TOL_M
}

/// Compares files with the oracle (`(file, seed)`, points thinned by `scale`); returns
/// the mismatches.
fn compare_all(files: &[(PathBuf, u64)], scale: usize, dir: &Path) -> Vec<String> {
    let roads: Vec<CrgRoad> = files
        .iter()
        .map(|(f, _)| CrgRoad::from_file(f).unwrap_or_else(|e| panic!("{e}")))
        .collect();
    let jobs: Vec<Job> = files
        .iter()
        .zip(&roads)
        .map(|((f, seed), road)| (f.clone(), points(road, *seed, scale)))
        .collect();
    let references = run_oracle(&jobs, dir);
    let mut failures = Vec::new();
    for ((road, (file, pts)), reference) in roads.iter().zip(&jobs).zip(&references) {
        match reference {
            Some(rows) => failures.extend(compare(road, file, pts, rows)),
            None => failures.push(format!("pycrg refuses {}, we read it", file.display())),
        }
    }
    failures
}

/// Compares one road with the oracle's rows; returns the mismatches.
fn compare(
    road: &CrgRoad,
    file: &Path,
    pts: &[(&str, f64, f64)],
    reference: &[Vec<f64>],
) -> Vec<String> {
    let name = file.file_name().unwrap().to_string_lossy().to_string();
    let mut history = CrgHistory::default();
    let mut worst = [0.0f64; 3];
    let mut failures = Vec::new();
    for (&(kind, a, b), r) in pts.iter().zip(reference) {
        let (ours, theirs): (Vec<f64>, Vec<f64>) = if kind == "uv" {
            let (x, y) = road.uv_to_xy(a, b);
            (vec![road.uv_to_z(a, b), x, y], r[..3].to_vec())
        } else {
            let (u, v) = road.xy_to_uv(a, b);
            let (us, vs) = road.xy_to_uv_tracked(a, b, &mut history);
            let z = road.uv_to_z(u, v);
            let h = road.height(a, b);
            assert!(h.is_finite() && close(h, if z.is_nan() { 0.0 } else { z }));
            (vec![u, v, z, us, vs, road.uv_to_z(us, vs)], r.clone())
        };
        for (i, (o, t)) in ours.iter().zip(&theirs).enumerate() {
            if !close(*o, *t) {
                failures.push(format!(
                    "{name} {kind}({a}, {b}) value {i}: ours {o}, pycrg {t}"
                ));
            } else if o.is_finite() {
                worst[i % 3] = worst[i % 3].max((o - t).abs());
            }
        }
    }
    // the batch path searches with one history, like the oracle's sequential contact point
    let (xy, seq): (Vec<(f64, f64)>, Vec<f64>) = pts
        .iter()
        .zip(reference)
        .filter(|(p, _)| p.0 == "xy")
        .map(|(p, r)| ((p.1, p.2), if r[5].is_nan() { 0.0 } else { r[5] }))
        .unzip();
    let mut z = vec![0.0; xy.len()];
    road.heights(&xy, &mut z);
    for ((p, zb), zs) in xy.iter().zip(&z).zip(&seq) {
        if !close(*zb, *zs) {
            failures.push(format!(
                "{name} heights batch at {p:?}: ours {zb}, pycrg sequential {zs}"
            ));
        }
    }
    eprintln!(
        "{name}: {} points, max |Δ| = {:.1e} {:.1e} {:.1e}",
        pts.len(),
        worst[0],
        worst[1],
        worst[2]
    );
    failures
}

fn report(mut failures: Vec<String>) {
    let n = failures.len();
    failures.truncate(3000);
    assert!(
        n == 0,
        "{n} mismatches, first ones:\n{}",
        failures.join("\n")
    );
}

/// A fresh, empty folder `ringtire-crg-<tag>-<random>` under the system's temporary folder,
/// removed with everything in it when the returned guard is dropped (also when the test
/// panics). A test holds it for its whole body: pycrg reads and writes files in it.
fn temp_dir(tag: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("ringtire-crg-{tag}-"))
        .tempdir()
        .unwrap()
}

#[test]
fn heights_match_pycrg_on_every_file() {
    let tmp = temp_dir("files");
    let dir = tmp.path();
    let mut files: Vec<PathBuf> = std::fs::read_dir(data_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "crg"))
        .collect();
    files.sort();
    assert!(files.len() >= 9, "expected the OpenCRG samples in data/crg");
    let jobs: Vec<(PathBuf, u64)> = files.into_iter().zip(0..).collect();
    report(compare_all(&jobs, 1, dir));
}

/// Option and modifier blocks inserted into copies of the samples: every border mode,
/// offsets, smoothing zones, closed-track continuation, raw data (empty MODS, NaNs kept),
/// scaling, NaN treatment, and repositioning by reference point and by offsets.
const VARIANTS: [&str; 15] = [
    "$ROAD_CRG_OPTS\nBORDER_MODE_U = 0\nBORDER_MODE_V = 0\n$\n",
    "$ROAD_CRG_OPTS\nBORDER_MODE_U = 1\nBORDER_MODE_V = 1\nBORDER_OFFSET_U = 0.05\nBORDER_OFFSET_V = -0.02\n$\n",
    "$ROAD_CRG_OPTS\nBORDER_MODE_U = 2\nBORDER_MODE_V = 2\nBORDER_OFFSET_U = 0.05\nBORDER_OFFSET_V = -0.02\n$\n",
    "$ROAD_CRG_OPTS\nBORDER_MODE_U = 3\nBORDER_MODE_V = 3\n$\n",
    "$ROAD_CRG_OPTS\nBORDER_MODE_U = 4\nBORDER_MODE_V = 4\n$\n",
    "$ROAD_CRG_OPTS\nBORDER_SMOOTH_UBEG = 2.5\nBORDER_SMOOTH_UEND = 1.5\n$\n",
    "$ROAD_CRG_OPTS\nREFLINE_CONTINUATION = 1\n$\n",
    "$ROAD_CRG_MODS\n$\n",
    "$ROAD_CRG_MODS\nSCALE_Z_GRID = 2.0\nSCALE_SLOPE = 0.5\nSCALE_BANKING = 2.0\nSCALE_WIDTH = 1.5\nSCALE_LENGTH = 1.2\nSCALE_CURVATURE = 0.8\n$\n",
    "$ROAD_CRG_MODS\nREFPOINT_U_FRACTION = 0.5\nREFPOINT_U_OFFSET = 0.3\nREFPOINT_V = 0.3\nREFPOINT_X = 100.0\nREFPOINT_Y = -50.0\nREFPOINT_Z = 2.0\nREFPOINT_PHI = 1.0\n$\n",
    "$ROAD_CRG_MODS\nREFLINE_OFFSET_X = 5.0\nREFLINE_OFFSET_Y = -3.0\nREFLINE_OFFSET_Z = 0.4\nREFLINE_OFFSET_PHI = 0.3\nREFLINE_ROTCENTER_X = 2.0\nREFLINE_ROTCENTER_Y = 1.0\n$\n",
    "$ROAD_CRG_MODS\nGRID_NAN_MODE = 1\nGRID_NAN_OFFSET = 0.1\n$\n",
    "$ROAD_CRG_MODS\nREFPOINT_U_FRACTION = 0.0\nREFPOINT_U_OFFSET = 0.02\nREFPOINT_V_FRACTION = 0.25\nREFPOINT_PHI = -0.5\n$\n",
    "$ROAD_CRG_MODS\nREFPOINT_U_FRACTION = 1.0\nREFPOINT_U_OFFSET = -0.01\nREFPOINT_X = 1.0\n$\n",
    "$ROAD_CRG_MODS\nSCALE_BANKING = 3.0\nGRID_NAN_MODE = 2\nGRID_NAN_OFFSET = 0.05\n$\n",
];

/// A copy of `file` with `block` inserted before its `$KD_Definition` line.
fn variant(file: &Path, block: &str, out: &Path) {
    let bytes = std::fs::read(file).unwrap();
    let needle = b"$KD_DEFINITION";
    let at = (0..bytes.len() - needle.len())
        .find(|&i| {
            (i == 0 || bytes[i - 1] == b'\n')
                && bytes[i..i + needle.len()].eq_ignore_ascii_case(needle)
        })
        .expect("a $KD_Definition line");
    let mut v = bytes[..at].to_vec();
    v.extend_from_slice(block.as_bytes());
    v.extend_from_slice(&bytes[at..]);
    std::fs::write(out, v).unwrap();
}

#[test]
fn options_and_modifiers_match_pycrg() {
    let tmp = temp_dir("variants");
    let dir = tmp.path();
    let mut jobs = Vec::new();
    let files = [
        "handmade_straight.crg",
        "handmade_curved_banked_sloped.crg",
        "handmade_circle.crg",
        "belgian_block.crg",
        "handmade_arc.crg",
    ];
    for (i, name) in files.iter().enumerate() {
        for (j, block) in VARIANTS.iter().enumerate() {
            let out = dir.join(format!("v{j}_{name}"));
            variant(&data_dir().join(name), block, &out);
            jobs.push((out, (100 * i + j) as u64));
        }
    }
    report(compare_all(&jobs, 4, dir));
}

#[test]
fn all_four_formats_match_pycrg() {
    let tmp = temp_dir("formats");
    let dir = tmp.path();
    write_synthetic(dir);
    let mut jobs = Vec::new();
    for (k, stem) in ["synthetic", "explicit_v"].iter().enumerate() {
        for (j, fmt) in ["KRBI", "KDBI", "LRFI", "LDFI"].iter().enumerate() {
            jobs.push((
                dir.join(format!("{stem}_{fmt}.crg")),
                (1000 + 10 * k + j) as u64,
            ));
        }
    }
    report(compare_all(&jobs, 2, dir));
}

/// A copy of the sample `name` with each `(from, to)` text replaced (once each).
fn edited(name: &str, edits: &[(&str, &str)], out: &Path) -> PathBuf {
    let mut text = std::fs::read_to_string(data_dir().join(name)).unwrap();
    for (from, to) in edits {
        assert!(text.contains(from), "{name} has no `{from}`");
        text = text.replacen(from, to, 1);
    }
    std::fs::write(out, text).unwrap();
    out.to_path_buf()
}

/// Header variants both libraries read: long sections numbered out of order,
/// LONG_SECTION_V_RIGHT > LONG_SECTION_V_LEFT with explicit positions and banking,
/// smoothing zones that are not > 0 (ignored), a missing LONG_SECTION_V_RIGHT or _V_LEFT
/// (the core area's bound is then 0, not the outermost long section; also in repeat
/// mode, where the zero-width core area divides by 0), and channel
/// definitions with a wrong unit (skipped: the columns after them shift).
#[test]
fn header_edge_cases_match_pycrg() {
    let tmp = temp_dir("edges");
    let dir = tmp.path();
    let straight = "handmade_straight.crg";
    let banked = "handmade_curved_banked_sloped.crg";
    let smooth =
        "$ROAD_CRG_OPTS\nBORDER_SMOOTH_UBEG = 0.0\nBORDER_SMOOTH_UEND = -1.0\n$\n$KD_Definition";
    let cases: [(&str, Vec<(&str, &str)>); 10] = [
        (
            straight,
            vec![(
                "D:long section 1,m                        ! 1.5m right of reference line\nD:long section 2,m",
                "D:long section 2,m\nD:long section 1,m",
            )],
        ),
        (
            banked,
            vec![
                (
                    "LONG_SECTION_V_RIGHT     =-1.50",
                    "LONG_SECTION_V_RIGHT     = 1.50",
                ),
                (
                    "LONG_SECTION_V_LEFT      = 1.50",
                    "LONG_SECTION_V_LEFT      =-1.50",
                ),
            ],
        ),
        (straight, vec![("$KD_Definition", smooth)]),
        (banked, vec![("$KD_Definition", smooth)]),
        (banked, vec![("LONG_SECTION_V_RIGHT     =-1.50", "")]),
        (banked, vec![("LONG_SECTION_V_LEFT      = 1.50", "")]),
        (
            banked,
            vec![("D:reference line phi,rad", "D:reference line phi,deg")],
        ),
        (
            banked,
            vec![(
                "D:long section at v =  1.000,m",
                "D:long section at v =  1.000,cm",
            )],
        ),
        (
            "handmade_straight_minimalist.crg",
            vec![(
                "$KD_Definition",
                "$ROAD_CRG_OPTS\nBORDER_MODE_V = 0\n$\n$KD_Definition",
            )],
        ),
        (
            "handmade_straight_minimalist.crg",
            vec![(
                "$KD_Definition",
                "$ROAD_CRG_OPTS\nBORDER_MODE_V = 3\n$\n$KD_Definition",
            )],
        ),
    ];
    let jobs: Vec<(PathBuf, u64)> = cases
        .iter()
        .enumerate()
        .map(|(k, (name, edits))| {
            let out = dir.join(format!("edge{k}_{name}"));
            (edited(name, edits, &out), 2000 + k as u64)
        })
        .collect();
    report(compare_all(&jobs, 2, dir));
}

/// Files pycrg refuses are errors here too, each naming what is wrong.
#[test]
fn malformed_files_are_refused_like_pycrg() {
    let tmp = temp_dir("refused");
    let dir = tmp.path();
    let mods = |m: &str| format!("$ROAD_CRG_MODS\n{m}\n$\n$KD_Definition");
    let cases = [
        (mods("SCALE_LENGTH = 0.0"), "SCALE_LENGTH"),
        (mods("SCALE_LENGTH = -1.0"), "SCALE_LENGTH"),
        (mods("SCALE_WIDTH = -2.0"), "SCALE_WIDTH"),
        (mods("GRID_NAN_OFFSET = 0.1"), "GRID_NAN_OFFSET"),
        (
            mods("GRID_NAN_MODE = 0\nGRID_NAN_OFFSET = 0.1"),
            "GRID_NAN_OFFSET",
        ),
        (mods("REFPOINT_X = 1.0\nREFLINE_OFFSET_X = 2.0"), "exclude"),
        (
            mods("REFPOINT_U = 3.0\nREFPOINT_U_FRACTION = 0.5"),
            "REFPOINT_U",
        ),
        (
            mods("REFPOINT_V = 0.3\nREFPOINT_V_FRACTION = 0.5"),
            "REFPOINT_V",
        ),
    ];
    let mut files = Vec::new();
    for (k, (block, _)) in cases.iter().enumerate() {
        let out = dir.join(format!("refused{k}.crg"));
        files.push(edited(
            "handmade_straight.crg",
            &[("$KD_Definition", block)],
            &out,
        ));
    }
    let jobs: Vec<Job> = files.iter().map(|f| (f.clone(), Vec::new())).collect();
    let references = run_oracle(&jobs, dir);
    for ((file, (_, expected)), reference) in files.iter().zip(&cases).zip(&references) {
        assert!(reference.is_none(), "pycrg reads {}", file.display());
        let err = CrgRoad::from_file(file)
            .err()
            .unwrap_or_else(|| panic!("we read {}", file.display()))
            .to_string();
        assert!(err.contains(expected), "{err}");
    }
}

/// Writes pycrg's synthetic files (all four formats) into `dir`.
fn write_synthetic(dir: &Path) {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/pycrg_write.py");
    let status = Command::new("python3")
        .arg(&script)
        .arg(dir)
        .status()
        .unwrap_or_else(|e| {
            panic!("cannot run python3 ({e}); the OpenCRG oracle needs python3 with pycrg==2.2.0")
        });
    assert!(
        status.success(),
        "the pycrg writer failed; install it with `pip install pycrg==2.2.0 numpy`"
    );
}

/// Header bytes (through the `$$$$` line) and data bytes of a CRG file.
fn split_data(bytes: &[u8]) -> (Vec<u8>, Vec<u8>) {
    let at = (0..bytes.len() - 5)
        .find(|&i| bytes[i] == b'\n' && bytes[i + 1..].starts_with(b"$$$$"))
        .expect("a $$$$ line")
        + 1;
    let end = at + bytes[at..].iter().position(|&b| b == b'\n').unwrap() + 1;
    (bytes[..end].to_vec(), bytes[end..].to_vec())
}

/// Data-section layouts OpenCRG reads in its own way: compact text (`KRFI`, fields run
/// across lines), binary `L` formats (records padded to 80 bytes), a binary file without
/// a `#:` format line, and text with mixed LF and CRLF line ends.
#[test]
fn data_layouts_match_pycrg() {
    let tmp = temp_dir("layouts");
    let dir = tmp.path();
    write_synthetic(dir);
    let mut files = vec![edited(
        "handmade_straight.crg",
        &[("#:LRFI", "#:KRFI")],
        &dir.join("compact_text.crg"),
    )];
    let krbi = std::fs::read(dir.join("synthetic_KRBI.crg")).unwrap();
    let (header, data) = split_data(&krbi);
    let header = String::from_utf8(header).unwrap();
    // 1 phi + 1 slope + 1 banking + 27 long sections: 120-byte records, padded to 160
    let channels = header.matches("\nD:").count();
    let record = 4 * channels;
    let padded: Vec<u8> = data
        .chunks_exact(record)
        .flat_map(|r| {
            let mut r = r.to_vec();
            r.resize(record.div_ceil(80) * 80, 0x7f);
            r
        })
        .collect();
    for (name, head, body) in [
        (
            "long_binary.crg",
            header.replace("#:KRBI", "#:LRBI"),
            padded,
        ),
        ("no_format.crg", header.replace("#:KRBI", "*:KRBI"), data),
    ] {
        let mut bytes = head.into_bytes();
        bytes.extend(body);
        std::fs::write(dir.join(name), bytes).unwrap();
        files.push(dir.join(name));
    }
    let text = std::fs::read_to_string(data_dir().join("handmade_straight.crg")).unwrap();
    let (head, body) = text.split_at(text.find("\n 0.0000000").unwrap() + 1);
    let mixed: String = body
        .split_inclusive('\n')
        .enumerate()
        .map(|(k, l)| {
            if k % 3 == 0 {
                l.replace('\n', "\r\n")
            } else {
                l.to_string()
            }
        })
        .collect();
    std::fs::write(dir.join("mixed_line_ends.crg"), format!("{head}{mixed}")).unwrap();
    files.push(dir.join("mixed_line_ends.crg"));
    let jobs: Vec<(PathBuf, u64)> = files.into_iter().zip(3000..).collect();
    report(compare_all(&jobs, 2, dir));
}
