//! Reading an OpenCRG file into raw channels, following the reading rules of the
//! official C library (`crgLoader.c`, OpenCRG 1.2/2.0): sections start with `$KEYWORD`
//! and end at a line starting with `$`; keys are matched case-insensitively as prefixes;
//! `*` lines are comments, `!` starts an inline comment; text data (LRFI/LDFI) are
//! fixed-width fields (10/20 characters), binary data (KRBI/KDBI) big-endian floats.

use std::path::Path;

use crate::RoadError;

/// Options of `$ROAD_CRG_OPTS` (evaluation behaviour).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Border mode in u (0 none/NaN, 1 zero, 2 keep last, 3 repeat, 4 reflect).
    pub border_mode_u: u8,
    /// Border mode in v.
    pub border_mode_v: u8,
    /// z offset added outside the u range [m].
    pub border_offset_u: Option<f64>,
    /// z offset added outside the v range [m].
    pub border_offset_v: Option<f64>,
    /// Length of the smoothing zone at the start [m].
    pub smooth_u_begin: Option<f64>,
    /// Length of the smoothing zone at the end [m].
    pub smooth_u_end: Option<f64>,
    /// `REFLINE_CONTINUATION = 1`: close the track.
    pub close_track: bool,
}

impl Default for Options {
    /// The C library's defaults (`crgOptionSetDefaultOptions`): keep last value in u and v.
    fn default() -> Self {
        Options {
            border_mode_u: 2,
            border_mode_v: 2,
            border_offset_u: None,
            border_offset_v: None,
            smooth_u_begin: None,
            smooth_u_end: None,
            close_track: false,
        }
    }
}

/// Modifiers of `$ROAD_CRG_MODS`, each `None` when not set.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[allow(missing_docs)]
pub struct Modifiers {
    pub scale_z_grid: Option<f64>,
    pub scale_slope: Option<f64>,
    pub scale_banking: Option<f64>,
    pub scale_length: Option<f64>,
    pub scale_width: Option<f64>,
    pub scale_curvature: Option<f64>,
    pub grid_nan_mode: Option<u8>,
    pub grid_nan_offset: Option<f64>,
    pub refline_rotcenter_x: Option<f64>,
    pub refline_rotcenter_y: Option<f64>,
    pub refline_offset_phi: Option<f64>,
    pub refline_offset_x: Option<f64>,
    pub refline_offset_y: Option<f64>,
    pub refline_offset_z: Option<f64>,
    pub refpoint_u_fraction: Option<f64>,
    pub refpoint_u_offset: Option<f64>,
    pub refpoint_u: Option<f64>,
    pub refpoint_v_fraction: Option<f64>,
    pub refpoint_v_offset: Option<f64>,
    pub refpoint_v: Option<f64>,
    pub refpoint_x: Option<f64>,
    pub refpoint_y: Option<f64>,
    pub refpoint_z: Option<f64>,
    pub refpoint_phi: Option<f64>,
}

impl Modifiers {
    /// The modifiers the C library applies to a file without a `$ROAD_CRG_MODS` section
    /// (`crgOptionSetDefaultModifiers`): NaNs replaced by the last valid value across v,
    /// and the reference line start moved to x = y = z = 0 with heading 0.
    pub fn library_default() -> Self {
        Modifiers {
            grid_nan_mode: Some(2),
            refpoint_x: Some(0.0),
            refpoint_y: Some(0.0),
            refpoint_z: Some(0.0),
            refpoint_phi: Some(0.0),
            ..Modifiers::default()
        }
    }
}

impl Modifiers {
    /// The C library's validation of a modifier set (`crgCheckMods`, which pycrg runs
    /// before applying the modifiers): the combinations it refuses are errors here.
    pub fn check(&self) -> Result<(), String> {
        if self.scale_length.is_some_and(|f| f <= 0.0) {
            return Err("modifier SCALE_LENGTH must be > 0".into());
        }
        if self.scale_width.is_some_and(|f| f <= 0.0) {
            return Err("modifier SCALE_WIDTH must be > 0".into());
        }
        if self.grid_nan_offset.is_some() && !matches!(self.grid_nan_mode, Some(1 | 2)) {
            return Err("modifier GRID_NAN_OFFSET needs GRID_NAN_MODE = 1 or 2".into());
        }
        let by_offset = [
            self.refline_offset_x,
            self.refline_offset_y,
            self.refline_offset_z,
            self.refline_offset_phi,
        ];
        let by_refpoint = [
            self.refpoint_u_fraction,
            self.refpoint_u,
            self.refpoint_v_fraction,
            self.refpoint_v,
            self.refpoint_x,
            self.refpoint_y,
            self.refpoint_z,
            self.refpoint_phi,
        ];
        if by_offset.iter().any(Option::is_some) && by_refpoint.iter().any(Option::is_some) {
            return Err(
                "modifiers REFLINE_OFFSET_* and REFPOINT_* exclude each other (one repositioning)"
                    .into(),
            );
        }
        if self.refpoint_u.is_some() && self.refpoint_u_fraction.is_some() {
            return Err("only one of the modifiers REFPOINT_U and REFPOINT_U_FRACTION".into());
        }
        if self.refpoint_v.is_some() && self.refpoint_v_fraction.is_some() {
            return Err("only one of the modifiers REFPOINT_V and REFPOINT_V_FRACTION".into());
        }
        Ok(())
    }
}

/// Everything read from the file, before preparation.
#[derive(Debug, Clone)]
pub struct RawCrg {
    pub(crate) u_first: f64,
    pub(crate) u_last_header: Option<f64>,
    pub(crate) du: f64,
    pub(crate) v_right: Option<f64>,
    pub(crate) v_left: Option<f64>,
    pub(crate) dv: f64,
    pub(crate) x_first: f64,
    pub(crate) y_first: f64,
    pub(crate) x_last: Option<f64>,
    pub(crate) y_last: Option<f64>,
    pub(crate) phi_first: f64,
    pub(crate) phi_last: f64,
    pub(crate) z_first: Option<f64>,
    pub(crate) z_last: Option<f64>,
    pub(crate) slope_first: f64,
    pub(crate) slope_last: Option<f64>,
    pub(crate) bank_first: f64,
    pub(crate) bank_last: Option<f64>,
    /// `true`: long sections given by explicit v positions (variable spacing path).
    pub(crate) v_by_position: bool,
    /// Long-section v positions [m], sorted ascending.
    pub(crate) v: Vec<f64>,
    /// z[iv][iu] in single precision, as the C library stores it.
    pub(crate) z: Vec<Vec<f32>>,
    pub(crate) phi: Option<Vec<f64>>,
    pub(crate) slope: Option<Vec<f64>>,
    pub(crate) bank: Option<Vec<f64>>,
    pub(crate) options: Options,
    pub(crate) modifiers: Modifiers,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Section {
    None,
    Comment,
    Road,
    Options,
    Modifiers,
    File,
    DataDef,
}

const LINE_BUFFER: usize = 1024; // dCrgLoaderBufferLen

/// Next header line as the C loader cuts it: up to and including the run of line-break
/// characters after it, at most `LINE_BUFFER − 1` bytes.
fn next_line(data: &[u8]) -> usize {
    let stop = data.iter().position(|&b| b == 0).unwrap_or(data.len());
    let n = data[..stop].iter().position(|&b| b == b'\n');
    let r = data[..stop].iter().position(|&b| b == b'\r');
    let end = match (n, r) {
        (Some(n), Some(r)) => Some(n.min(r)),
        (Some(n), None) => Some(n),
        // the C code keeps the '\n' position when only '\r' exists below it
        (None, Some(_)) | (None, None) => None,
    };
    let size = match end {
        Some(mut e) => {
            while e < data.len() && (data[e] == b'\n' || data[e] == b'\r') {
                e += 1;
            }
            e
        }
        None => LINE_BUFFER - 1,
    };
    size.min(data.len()).min(LINE_BUFFER - 1)
}

fn starts_with_nocase(s: &str, prefix: &str) -> bool {
    s.len() >= prefix.len() && s.as_bytes()[..prefix.len()].eq_ignore_ascii_case(prefix.as_bytes())
}

/// `findToken`: position just after `token` in `hay` (leading blanks skipped, stops at `!`).
fn find_token<'a>(hay: &'a str, token: &str) -> Option<&'a str> {
    let s = hay.trim_start_matches(' ');
    let stop = s.find('!').unwrap_or(s.len());
    (0..stop)
        .filter(|&i| s.is_char_boundary(i))
        .find(|&i| starts_with_nocase(&s[i..], token))
        .map(|i| &s[i + token.len()..])
}

/// C `atof`: the longest numeric prefix after leading whitespace, 0 if none.
pub(crate) fn atof(s: &str) -> f64 {
    let s = s.trim_start_matches([' ', '\t', '\n', '\r']);
    let b = s.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let digits_start = i;
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
    }
    if i < b.len() && b[i] == b'.' {
        i += 1;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
    }
    if i == digits_start || (i == digits_start + 1 && b[digits_start] == b'.') {
        return 0.0;
    }
    let mantissa_end = i;
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        let exp_digits = j;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        if j > exp_digits {
            i = j;
        }
    }
    let end = if i > mantissa_end { i } else { mantissa_end };
    s[..end].parse().unwrap_or(0.0)
}

/// C `atoi` on the text after `=`.
fn atoi(s: &str) -> i64 {
    atof(s.split(['.', 'e', 'E']).next().unwrap_or("")) as i64
}

fn value_after_eq(line: &str) -> Option<&str> {
    line.find('=').map(|i| &line[i + 1..])
}

/// Reads and parses a CRG file.
pub fn read(path: &Path) -> Result<RawCrg, RoadError> {
    let bytes = std::fs::read(path).map_err(|source| RoadError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse(&bytes, path)
}

struct Header {
    raw: RawCrg,
    format_text: bool,
    format_double: bool,
    /// `L` formats: each record padded to whole 80-byte lines.
    format_long: bool,
    /// A `#:` format line was read.
    format_given: bool,
    channels: usize,
    phi_index: Option<usize>,
    slope_index: Option<usize>,
    bank_index: Option<usize>,
    /// (v position or section number, column index), in file order.
    sections: Vec<(f64, usize)>,
    by_index: bool,
}

/// Parses CRG bytes (`path` only names the file in errors).
pub fn parse(bytes: &[u8], path: &Path) -> Result<RawCrg, RoadError> {
    let err = |line: usize, message: String| RoadError::Data {
        path: path.to_path_buf(),
        line,
        message,
    };
    let mut h = Header {
        raw: RawCrg {
            u_first: 0.0,
            u_last_header: None,
            du: 0.01,
            v_right: None,
            v_left: None,
            dv: 0.01,
            x_first: 0.0,
            y_first: 0.0,
            x_last: None,
            y_last: None,
            phi_first: 0.0,
            phi_last: 0.0,
            z_first: None,
            z_last: None,
            slope_first: 0.0,
            slope_last: None,
            bank_first: 0.0,
            bank_last: None,
            v_by_position: false,
            v: Vec::new(),
            z: Vec::new(),
            phi: None,
            slope: None,
            bank: None,
            options: Options::default(),
            modifiers: Modifiers::library_default(),
        },
        format_text: false,
        format_double: false,
        format_long: false,
        format_given: false,
        channels: 0,
        phi_index: None,
        slope_index: None,
        bank_index: None,
        sections: Vec::new(),
        by_index: false,
    };
    let mut by_position = false;
    let mut section = Section::None;
    let mut pos = 0usize;
    let mut line_no = 0usize;
    let mut data_start = None;
    // first line where a `$…` tag ended an unterminated section instead of starting one
    let mut swallowed_tag: Option<usize> = None;
    while pos < bytes.len() {
        let n = next_line(&bytes[pos..]);
        let raw_line = &bytes[pos..pos + n];
        pos += n;
        line_no += 1;
        let text: String = raw_line.iter().map(|&b| b as char).collect(); // ISO 8859-1
        let line = text.trim_end_matches(['\n', '\r']);
        let is_comment = line.is_empty() || line.trim_start_matches(' ').starts_with('*');
        match section {
            Section::Comment => {
                if line.starts_with('$') {
                    section = Section::None;
                }
                continue;
            }
            Section::File => {
                return Err(err(
                    line_no,
                    "$ROAD_CRG_FILE (included files) is not supported".into(),
                ));
            }
            _ => {}
        }
        if is_comment {
            continue;
        }
        let l = line.trim_start_matches(' ');
        match section {
            Section::None => {
                let new = [
                    ("$ROAD_CRG_MODS", Some(Section::Modifiers)),
                    ("$ROAD_CRG_OPTS", Some(Section::Options)),
                    ("$ROAD_CRG_FILE", Some(Section::File)),
                    ("$ROAD_CRG", Some(Section::Road)),
                    ("$CT", Some(Section::Comment)),
                    ("$KD_DEFINITION", Some(Section::DataDef)),
                    ("$$$$", None),
                    ("$", Some(Section::None)),
                ]
                .into_iter()
                .find(|(tag, _)| starts_with_nocase(l, tag));
                match new {
                    Some((_, None)) => {
                        data_start = Some(pos);
                        break;
                    }
                    Some((_, Some(s))) => {
                        match s {
                            // an OPTS section starts from the defaults; a MODS section from none
                            Section::Options => h.raw.options = Options::default(),
                            Section::Modifiers => h.raw.modifiers = Modifiers::default(),
                            _ => {}
                        }
                        section = s;
                    }
                    None => {}
                }
            }
            _ if l.starts_with('$') => {
                // a section tag here only ends the open section, as in OpenCRG
                if l.len() > 1 && !l.starts_with("$!") && swallowed_tag.is_none() {
                    swallowed_tag = Some(line_no);
                }
                section = Section::None;
            }
            Section::Road => road_key(&mut h.raw, l),
            Section::Options => option_key(&mut h.raw.options, l),
            Section::Modifiers => modifier_key(&mut h.raw.modifiers, l),
            Section::DataDef => {
                if starts_with_nocase(l, "#:") {
                    let f = &l[2..l.len().min(6)];
                    h.format_text = f.contains('F');
                    h.format_double = f.contains('D');
                    h.format_long = f.contains('L');
                    h.format_given = true;
                } else if starts_with_nocase(l, "D:") {
                    define_channel(&mut h, l, &mut by_position).map_err(|m| err(line_no, m))?;
                }
            }
            Section::Comment | Section::File => unreachable!(),
        }
    }
    let Some(start) = data_start else {
        return Err(err(
            0,
            format!(
                "no data section (a line of `$$$$` after the header){}",
                unterminated_hint(swallowed_tag)
            ),
        ));
    };
    if !h.format_given {
        // the C default (dDataFormatUndefined): compact binary single precision fields,
        // read record by record as text is (see `read_records`)
        h.format_text = false;
        h.format_double = false;
        h.format_long = false;
    }
    if h.sections.len() < 2 {
        return Err(err(
            0,
            format!(
                "needs at least two long sections (`D:long section ...`){}",
                unterminated_hint(swallowed_tag)
            ),
        ));
    }
    if by_position && h.by_index {
        return Err(err(
            0,
            "long sections mix `at v =` and numbered definitions".into(),
        ));
    }
    h.raw.v_by_position = by_position;
    let records = read_records(&h, &bytes[start..]).map_err(|m| err(0, m))?;
    let raw = finish(h, records).map_err(|m| err(0, m))?;
    raw.modifiers.check().map_err(|m| err(0, m))?;
    Ok(raw)
}

/// The hint for an error that follows a section tag read as the end of the section
/// before it (a missing `$` line).
fn unterminated_hint(swallowed_tag: Option<usize>) -> String {
    swallowed_tag.map_or(String::new(), |line| {
        format!(
            "; the `$` tag at line {line} only ends the section before it (OpenCRG needs a \
             `$` line to end a section before the next one starts)"
        )
    })
}

fn road_key(raw: &mut RawCrg, l: &str) {
    let keys: [&str; 22] = [
        "reference_line_start_u",
        "reference_line_start_x",
        "reference_line_start_y",
        "reference_line_start_z",
        "reference_line_start_phi",
        "reference_line_start_b",
        "reference_line_start_s",
        "reference_line_end_u",
        "reference_line_end_x",
        "reference_line_end_y",
        "reference_line_end_z",
        "reference_line_end_phi",
        "reference_line_end_b",
        "reference_line_end_s",
        "reference_line_increment",
        "long_section_v_right",
        "long_section_v_left",
        "long_section_v_increment",
        "reference_line_offset_x",
        "reference_line_offset_y",
        "reference_line_offset_z",
        "reference_line_offset_phi",
    ];
    let Some(k) = keys.iter().position(|k| starts_with_nocase(l, k)) else {
        return;
    };
    let Some(v) = value_after_eq(l).map(atof) else {
        return;
    };
    match k {
        0 => raw.u_first = v,
        1 => raw.x_first = v,
        2 => raw.y_first = v,
        3 => raw.z_first = Some(v),
        4 => raw.phi_first = v,
        5 => raw.bank_first = v,
        6 => raw.slope_first = v,
        7 => raw.u_last_header = Some(v),
        8 => raw.x_last = Some(v),
        9 => raw.y_last = Some(v),
        10 => raw.z_last = Some(v),
        11 => raw.phi_last = v,
        12 => raw.bank_last = Some(v),
        13 => raw.slope_last = Some(v),
        14 => raw.du = v,
        15 => raw.v_right = Some(v),
        16 => raw.v_left = Some(v),
        17 => raw.dv = v,
        _ => {} // the offsets are informative only in the C library
    }
}

fn option_key(o: &mut Options, l: &str) {
    let Some(text) = value_after_eq(l) else {
        return;
    };
    let key = |k: &str| starts_with_nocase(l, k);
    if key("border_mode_u") || key("border_mode_v") {
        let m = atoi(text);
        if (0..=4).contains(&m) {
            if key("border_mode_u") {
                o.border_mode_u = m as u8;
            } else {
                o.border_mode_v = m as u8;
            }
        }
    } else if key("border_offset_u") {
        o.border_offset_u = Some(atof(text));
    } else if key("border_offset_v") {
        o.border_offset_v = Some(atof(text));
    } else if key("border_smooth_ubeg") {
        o.smooth_u_begin = smoothing_zone(atof(text)).or(o.smooth_u_begin);
    } else if key("border_smooth_uend") {
        o.smooth_u_end = smoothing_zone(atof(text)).or(o.smooth_u_end);
    } else if key("refline_continuation") {
        match atoi(text) {
            0 => o.close_track = false,
            1 => o.close_track = true,
            _ => {}
        }
    }
}

/// A smoothing zone length; the C library ignores a length that is not > 0 ("must be
/// greater than zero. Ignoring.").
fn smoothing_zone(length: f64) -> Option<f64> {
    (length > 0.0).then_some(length)
}

fn modifier_key(m: &mut Modifiers, l: &str) {
    let Some(text) = value_after_eq(l) else {
        return;
    };
    let v = atof(text);
    let fields: [(&str, &mut Option<f64>); 23] = [
        ("scale_z_grid", &mut m.scale_z_grid),
        ("scale_slope", &mut m.scale_slope),
        ("scale_banking", &mut m.scale_banking),
        ("scale_length", &mut m.scale_length),
        ("scale_width", &mut m.scale_width),
        ("scale_curvature", &mut m.scale_curvature),
        ("grid_nan_offset", &mut m.grid_nan_offset),
        ("refline_rotcenter_x", &mut m.refline_rotcenter_x),
        ("refline_rotcenter_y", &mut m.refline_rotcenter_y),
        ("refline_offset_phi", &mut m.refline_offset_phi),
        ("refline_offset_x", &mut m.refline_offset_x),
        ("refline_offset_y", &mut m.refline_offset_y),
        ("refline_offset_z", &mut m.refline_offset_z),
        ("refpoint_u_fraction", &mut m.refpoint_u_fraction),
        ("refpoint_u_offset", &mut m.refpoint_u_offset),
        ("refpoint_u", &mut m.refpoint_u),
        ("refpoint_v_fraction", &mut m.refpoint_v_fraction),
        ("refpoint_v_offset", &mut m.refpoint_v_offset),
        ("refpoint_v", &mut m.refpoint_v),
        ("refpoint_x", &mut m.refpoint_x),
        ("refpoint_y", &mut m.refpoint_y),
        ("refpoint_z", &mut m.refpoint_z),
        ("refpoint_phi", &mut m.refpoint_phi),
    ];
    if starts_with_nocase(l, "grid_nan_mode") {
        let mode = atoi(text);
        if (0..=2).contains(&mode) {
            m.grid_nan_mode = Some(mode as u8);
        }
        return;
    }
    for (k, slot) in fields {
        if starts_with_nocase(l, k) {
            *slot = Some(v);
            return;
        }
    }
}

/// Registers a `D:` channel definition (one data column). A definition OpenCRG's loader
/// cannot parse (a long section with `at v` but no `=`, or without the unit `m`; a
/// reference line phi, banking or slope channel without its unit `rad` or `m/m`; an
/// unknown reference line channel) is skipped as the loader skips it: it takes no column,
/// so the columns after it shift.
fn define_channel(h: &mut Header, l: &str, by_position: &mut bool) -> Result<(), String> {
    let index = h.channels;
    if let Some(rest) = find_token(l, "long section") {
        let at = find_token(rest, "at v ");
        if at.is_some() {
            *by_position = true;
        } else {
            h.by_index = true;
        }
        let Some(pos_text) = at.map_or(Some(rest), |at| find_token(at, "=")) else {
            return Ok(());
        };
        if !find_token(pos_text, ",").is_some_and(|unit| unit.starts_with('m')) {
            return Ok(());
        }
        h.sections.push((atof(pos_text), index));
    } else if let Some(rest) = find_token(l, "reference line") {
        if ["x", "y", "u"]
            .iter()
            .any(|c| find_token(rest, c).is_some())
        {
            return Err(format!(
                "`{l}`: reference line x, y or u channels are not supported (phi, slope \
                 and banking are)"
            ));
        }
        let channels = [
            ("phi", "rad", &mut h.phi_index),
            ("banking", "m/m", &mut h.bank_index),
            ("slope", "m/m", &mut h.slope_index),
        ];
        let found = channels
            .into_iter()
            .find_map(|(name, unit, slot)| find_token(rest, name).map(|after| (slot, after, unit)));
        let Some((slot, after, unit)) = found else {
            return Ok(());
        };
        let unit_given = find_token(after, ",").is_some_and(|u| find_token(u, unit).is_some());
        if !unit_given {
            return Ok(());
        }
        *slot = Some(index);
    }
    h.channels += 1;
    Ok(())
}

/// Decodes the data records into per-channel columns.
fn read_records(h: &Header, data: &[u8]) -> Result<Vec<Vec<f64>>, String> {
    let nc = h.channels;
    let width = match (h.format_text, h.format_double) {
        (true, false) => 10,
        (true, true) => 20,
        (false, false) => 4,
        (false, true) => 8,
    };
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); nc];
    if h.format_text || !h.format_given {
        // Without a format line the C loader takes neither its text nor its binary path
        // fully: records of float32 fields, each record after any line-break bytes, as
        // many as the data hold (not the header's count).
        let record = record_size(h, width);
        let mut pos = 0usize;
        while let Some((start, end)) = next_text_record(data, pos, record, h.format_long) {
            let rec = &data[start..end];
            let values = if h.format_text {
                text_fields(rec, nc, width)
            } else {
                Some(binary_fields(rec, nc, h.format_double))
            };
            let Some(values) = values else {
                break;
            };
            for (c, v) in cols.iter_mut().zip(values) {
                c.push(v);
            }
            pos = end;
        }
    } else {
        let record = record_size(h, width);
        let u_last = h
            .raw
            .u_last_header
            .ok_or("binary data need REFERENCE_LINE_END_U")?;
        let n_expected = ((u_last - h.raw.u_first) / h.raw.du + 0.5).max(0.0) as usize + 1;
        let available = data.len() / record;
        // OpenCRG's loader refuses such a file too ("this file's data section does not
        // contain enough records"); records beyond the header's count are ignored.
        if available < n_expected {
            return Err(format!(
                "the data section has {available} records, the header's reference line \
                 (REFERENCE_LINE_START_U to END_U by INCREMENT) needs {n_expected}"
            ));
        }
        for r in 0..n_expected {
            let values = binary_fields(&data[r * record..], nc, h.format_double);
            for (c, v) in cols.iter_mut().zip(values) {
                c.push(v);
            }
        }
    }
    if cols.first().is_none_or(|c| c.len() < 2) {
        return Err("needs at least two data records (cross sections)".into());
    }
    Ok(cols)
}

/// Bytes per record: the channels' fields, in `L` formats rounded up to whole 80-byte
/// lines (`calcRecordSize`). Without a format line the C loader sizes the record for
/// 8-byte fields but reads 4-byte ones, so half of each record is skipped.
fn record_size(h: &Header, width: usize) -> usize {
    let field = if h.format_given { width } else { 8 };
    let r = field * h.channels;
    if h.format_long {
        r.div_ceil(80) * 80
    } else {
        r
    }
}

fn is_line_break(b: u8) -> bool {
    b == b'\n' || b == b'\r'
}

/// The next text record from `pos` as (start, end), after the line breaks before it: in
/// `L` formats `record / 80` lines, each ended by a line break (a last line without one
/// is no record); in compact (`K`) formats the next `record` bytes, across lines.
fn next_text_record(
    data: &[u8],
    mut pos: usize,
    record: usize,
    long: bool,
) -> Option<(usize, usize)> {
    while pos < data.len() && is_line_break(data[pos]) {
        pos += 1;
    }
    if pos >= data.len() {
        return None;
    }
    if !long {
        return (data.len() - pos >= record).then_some((pos, pos + record));
    }
    let mut end = pos;
    for _ in 0..record / 80 {
        end = line_end(data, end, record)?;
    }
    Some((pos, end))
}

/// One past the break that ends the text line at `pos`, as `getNextRecord` finds it: the
/// later of the first `\n` and the first `\r` within the next two records' bytes (a NUL
/// byte ends the search). So `\r\n` ends a line after its `\n`, and where a line ending
/// in `\n` is followed by one ending in `\r\n`, the two read as one line.
fn line_end(data: &[u8], pos: usize, record: usize) -> Option<usize> {
    let window = &data[pos..data.len().min(pos + 2 * record)];
    let window = &window[..window.iter().position(|&b| b == 0).unwrap_or(window.len())];
    let lf = window.iter().position(|&b| b == b'\n');
    let cr = window.iter().position(|&b| b == b'\r');
    let k = match (lf, cr) {
        (Some(lf), Some(cr)) => lf.max(cr),
        (lf, cr) => lf.or(cr)?,
    };
    Some(pos + k + 1)
}

/// The `nc` fields of a text record, each after any line breaks; `None` when the record
/// ends before the last field (OpenCRG then stops reading: the data end there).
fn text_fields(rec: &[u8], nc: usize, width: usize) -> Option<Vec<f64>> {
    let mut p = 0usize;
    let mut values = Vec::with_capacity(nc);
    for _ in 0..nc {
        while p < rec.len() && is_line_break(rec[p]) {
            p += 1;
        }
        if rec.len() - p < width {
            return None;
        }
        let field: String = rec[p..p + width].iter().map(|&b| b as char).collect();
        values.push(text_value(&field));
        p += width;
    }
    Some(values)
}

/// The first `nc` big-endian binary fields of a record (float32 or, `double`, float64).
fn binary_fields(rec: &[u8], nc: usize, double: bool) -> Vec<f64> {
    if double {
        rec.chunks_exact(8)
            .take(nc)
            .map(|b| f64::from_be_bytes(b.try_into().expect("8 bytes")))
            .collect()
    } else {
        rec.chunks_exact(4)
            .take(nc)
            .map(|b| f32::from_be_bytes(b.try_into().expect("4 bytes")) as f64)
            .collect()
    }
}

/// One text field: a number, NaN for any field with other characters, 0 for `**unused**`.
fn text_value(field: &str) -> f64 {
    if field.chars().all(|c| "0123456789+-.eEdD ".contains(c)) {
        atof(field)
    } else if field == "**unused**" {
        0.0
    } else {
        f64::NAN
    }
}

fn finish(mut h: Header, mut cols: Vec<Vec<f64>>) -> Result<RawCrg, String> {
    let n = cols[0].len();
    let mut sections = h.sections.clone();
    // the columns may come in any order: by position, or by section number
    sections.sort_by(|a, b| a.0.total_cmp(&b.0));
    if h.raw.v_by_position {
        let dmin = sections
            .windows(2)
            .map(|w| w[1].0 - w[0].0)
            .fold(f64::INFINITY, f64::min);
        if dmin < 1e-6 {
            return Err("long section spacing too small (< 1e-6 m)".into());
        }
        h.raw.v = sections.iter().map(|s| s.0).collect();
    } else {
        for (i, s) in sections.iter().enumerate() {
            if s.0 != (i + 1) as f64 {
                return Err(format!(
                    "inconsistent long section numbers: expected 1 to {} once each",
                    sections.len()
                ));
            }
        }
        let first = h.raw.v_right.unwrap_or(0.0);
        h.raw.v = (0..sections.len())
            .map(|i| first + i as f64 * h.raw.dv)
            .collect();
    }
    h.raw.z = sections
        .iter()
        .map(|&(_, c)| cols[c].iter().map(|&v| v as f32).collect())
        .collect();
    if let Some(i) = h.phi_index {
        let mut phi = std::mem::take(&mut cols[i]);
        phi[0] = h.raw.phi_first; // row 0 of phi is a placeholder
        h.raw.phi = Some(phi);
    }
    if let Some(i) = h.slope_index {
        h.raw.slope = Some(std::mem::take(&mut cols[i]));
    }
    if let Some(i) = h.bank_index {
        h.raw.bank = Some(std::mem::take(&mut cols[i]));
    }
    // The reference line is integrated along u from these channels, so one unreadable
    // value (NaN) would spoil every point beyond it; only the height grid may have holes.
    // The first cross section's heading and slope are placeholders (the OpenCRG writer
    // puts NaN there): the line starts from the header's values.
    let channels = [
        ("reference line heading (phi)", &h.raw.phi, 1),
        ("reference line slope", &h.raw.slope, 1),
        ("reference line banking", &h.raw.bank, 0),
    ];
    for (name, values, first) in channels {
        let mut values = values.iter().flatten().enumerate().skip(first);
        if let Some((k, _)) = values.find(|(_, v)| !v.is_finite()) {
            return Err(format!(
                "{name} is not a number in cross section {} of {n} (only the long \
                 sections may have missing values)",
                k + 1
            ));
        }
    }
    if !(h.raw.du > 0.0 && h.raw.du.is_finite()) {
        return Err("REFERENCE_LINE_INCREMENT must be > 0".into());
    }
    debug_assert!(h.raw.z.iter().all(|c| c.len() == n));
    Ok(h.raw)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atof_reads_like_c() {
        assert_eq!(atof(" 0.0111111"), 0.0111111);
        assert_eq!(atof("-1.5e+2xyz"), -150.0);
        assert_eq!(atof("1.0D+00"), 1.0);
        assert_eq!(atof("   "), 0.0);
        assert_eq!(atof(" 7.3000000000000000e+002"), 730.0);
    }

    #[test]
    fn a_truncated_binary_data_section_is_an_error() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/crg/belgian_block.crg");
        let bytes = std::fs::read(&path).expect("the example file is in data/crg");
        assert!(parse(&bytes, &path).is_ok());
        // u from 730 to 740 m by 0.01 m: 1001 cross sections; the file cut in half
        let err = parse(&bytes[..bytes.len() / 2], &path)
            .unwrap_err()
            .to_string();
        assert!(err.contains("needs 1001"), "{err}");
    }

    #[test]
    fn an_unreadable_reference_line_value_is_an_error() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/crg/handmade_arc.crg");
        let text = std::fs::read_to_string(&path).expect("the sample is in data/crg");
        assert!(parse(text.as_bytes(), &path).is_ok());
        // the heading (first column) of the fourth cross section made unreadable
        let bad = text.replacen(" 0.2500000 ", " 0.25x0000 ", 1);
        assert_ne!(bad, text);
        let err = parse(bad.as_bytes(), &path).unwrap_err().to_string();
        assert!(
            err.contains("reference line heading (phi) is not a number in cross section 4 of 23"),
            "{err}"
        );
    }

    #[test]
    fn a_missing_section_end_is_named() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../data/crg/handmade_straight_minimalist.crg");
        let text = std::fs::read_to_string(&path).expect("the sample is in data/crg");
        for (from, to) in [("$\n$$$$", "$$$$"), ("0.50\n$\n", "0.50\n")] {
            let cut = text.replacen(from, to, 1);
            let err = parse(cut.as_bytes(), &path).unwrap_err().to_string();
            assert!(err.contains("only ends the section before it"), "{err}");
        }
    }

    #[test]
    fn text_fields() {
        assert!(text_value("*missing*").is_nan());
        assert_eq!(text_value("**unused**"), 0.0);
        assert_eq!(text_value(" 0.0111111"), 0.0111111);
    }
}
