//! Preparing the raw file data for evaluation, as `crgLoaderPrepareData` and
//! `crgDataSetModifiersApply` of the C library do: reference line from the headings,
//! reference-line z from the slopes, NaN treatment, scaling and repositioning.

use super::parse::RawCrg;
use super::{CrgRoad, Options};

const CRG_EPS: f64 = 1.0e-6; // dCrgEps
const PARALLEL_LIMIT: f64 = 1.0e-6; // dCrgParallelLimit

/// Prepares a road: load-time preparation, then the modifiers, then the transformation;
/// an error when the reference line comes out beyond the range of numbers (a header value
/// or modifier near ±1.8e308), where the (x, y) → (u, v) search would find no segment.
pub(super) fn build(mut raw: RawCrg) -> Result<CrgRoad, String> {
    let m = raw.modifiers;
    let nu = raw.z[0].len();
    let mut u_last = raw.u_first + raw.du * (nu - 1) as f64;
    let mut z_last = raw.z_last;
    let (mut x_last_def, mut y_last_def) = (raw.x_last, raw.y_last);
    if let Some(f) = m.scale_z_grid {
        for col in &mut raw.z {
            for z in col.iter_mut().filter(|z| !z.is_nan()) {
                *z *= f as f32;
            }
        }
    }
    if let Some(f) = m.scale_slope {
        if let Some(s) = &mut raw.slope {
            s.iter_mut().filter(|s| !s.is_nan()).for_each(|s| *s *= f);
        }
        raw.slope_first *= f;
        z_last = None;
    }
    if let Some(f) = m.scale_banking {
        if let Some(b) = &mut raw.bank {
            b.iter_mut().filter(|b| !b.is_nan()).for_each(|b| *b *= f);
        }
        raw.bank_first *= f;
    }
    if let Some(f) = m.scale_length {
        u_last = raw.u_first + f * (u_last - raw.u_first);
        raw.du *= f;
        x_last_def = None;
        y_last_def = None;
        z_last = None;
    }
    let (mut v_first, mut v_last, mut dv) = v_extent(&raw);
    if let Some(f) = m.scale_width {
        raw.v.iter_mut().for_each(|v| *v *= f);
        v_first *= f;
        v_last *= f;
        dv *= f;
    }
    let mut phi_last = raw.phi_last;
    if let Some(f) = m.scale_curvature
        && let Some(phi) = &mut raw.phi
    {
        let p0 = raw.phi_first;
        phi.iter_mut().skip(1).for_each(|p| *p = p0 + f * (*p - p0));
        phi_last = *phi.last().unwrap_or(&p0);
        x_last_def = None;
        y_last_def = None;
    }
    if let Some(mode) = m.grid_nan_mode {
        let offset = if mode != 0 {
            m.grid_nan_offset.unwrap_or(0.0)
        } else {
            0.0
        };
        handle_nans(&mut raw.z, mode, offset);
    }
    // The C library prepares once at load and again after the modifiers; its second
    // forward integration starts where the first one put the first point.
    let start = if raw.phi.is_some() && !(raw.x_last.is_some() && raw.y_last.is_some()) {
        (0.0, 0.0)
    } else {
        (raw.x_first, raw.y_first)
    };
    let (x, y, x_last, y_last) = reference_line(&raw, nu, x_last_def, y_last_def, start);
    let (ref_z, ref_z_first, ref_z_last) = reference_z(&raw, nu, z_last);
    let z: Vec<f32> = raw.z.iter().flatten().copied().collect();
    let mut road = CrgRoad {
        u_first: raw.u_first,
        u_last,
        du: raw.du,
        nu,
        v: raw.v,
        v_first,
        v_last,
        dv,
        v_uniform: !raw.v_by_position,
        z,
        z_mean: 0.0,
        ref_z,
        ref_z_first,
        ref_z_last,
        has_bank: raw.bank.is_some()
            || raw.bank_first != 0.0
            || raw.bank_last.is_some_and(|b| b != 0.0),
        bank: raw.bank,
        bank_first: raw.bank_first,
        x,
        y,
        x_first: raw.x_first,
        y_first: raw.y_first,
        x_last,
        y_last,
        phi: raw.phi,
        phi_first: raw.phi_first,
        phi_last,
        closed: None,
        options: raw.options,
        straight: None,
        coarse: super::coarse::CoarseIndex::new(&[0.0], &[0.0]),
        friction: 1.0,
    };
    transform(&mut road, &m, raw.z_first.is_some());
    road.closed = closed_track(&road);
    road.straight = straightness(&road);
    road.coarse = super::coarse::CoarseIndex::new(&road.x, &road.y);
    let line = road
        .x
        .iter()
        .chain(&road.y)
        .chain(road.ref_z.iter().flatten());
    let ends = [road.u_first, road.u_last, road.x_first, road.y_first];
    if !line.chain(&ends).all(|v| v.is_finite()) {
        return Err(
            "the reference line is not finite after the header's values and the \
                    modifiers (REFERENCE_LINE_*, REFPOINT_*, REFLINE_OFFSET_*, SCALE_*)"
                .into(),
        );
    }
    Ok(road)
}

/// The v core area's bounds and the v increment as the C library keeps them: the header's
/// `LONG_SECTION_V_RIGHT` and `…_V_LEFT`, each 0 when absent (not the outermost long
/// sections), except that equidistant explicit positions set the right bound to the
/// first position and the increment to their spacing.
fn v_extent(raw: &RawCrg) -> (f64, f64, f64) {
    let n = raw.v.len();
    let right = raw.v_right.unwrap_or(0.0);
    let left = raw.v_left.unwrap_or(0.0);
    if !raw.v_by_position {
        return (right, left, raw.dv);
    }
    let (dmin, dmax) = raw
        .v
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), d| {
            (a.min(d), b.max(d))
        });
    if (dmax - dmin) / dmin < 1e-3 {
        (raw.v[0], left, (raw.v[n - 1] - raw.v[0]) / (n - 1) as f64)
    } else {
        (right, left, raw.dv)
    }
}

/// `crgLoaderHandleNaNs`: mode 1 sets NaNs to `offset`; mode 2 copies the last valid value
/// across v (first upward from the right, then downward for a NaN run at the right edge).
// the grid is stored by v then u; the loops walk across v at each u, as the C code does
#[allow(clippy::needless_range_loop)]
fn handle_nans(z: &mut [Vec<f32>], mode: u8, offset: f64) {
    let nv = z.len();
    let nu = z[0].len();
    let mut offset_applied = false;
    for i in 0..nu {
        for v in 1..nv {
            if z[v][i].is_nan() {
                match mode {
                    1 => z[v][i] = offset as f32,
                    2 => {
                        z[v][i] = z[v - 1][i];
                        if !z[v][i].is_nan() && !offset_applied {
                            z[v][i] += offset as f32;
                            offset_applied = true;
                        }
                    }
                    _ => {}
                }
            }
        }
        offset_applied = false;
        for v in (1..nv).rev() {
            if z[v - 1][i].is_nan() && !z[v][i].is_nan() {
                match mode {
                    1 => z[v - 1][i] = offset as f32,
                    2 => {
                        z[v - 1][i] = z[v][i];
                        if !offset_applied {
                            z[v - 1][i] += offset as f32;
                            offset_applied = true;
                        }
                    }
                    _ => {}
                }
            }
        }
    }
}

/// `calcRefLine`: the reference-line polyline from the headings (or a straight line).
fn reference_line(
    raw: &RawCrg,
    nu: usize,
    x_end: Option<f64>,
    y_end: Option<f64>,
    start: (f64, f64),
) -> (Vec<f64>, Vec<f64>, f64, f64) {
    let du = raw.du;
    let mut x = vec![0.0; nu];
    let mut y = vec![0.0; nu];
    let both_ends = x_end.is_some() && y_end.is_some();
    match &raw.phi {
        None => {
            let (c, s) = (raw.phi_first.cos(), raw.phi_first.sin());
            for i in 0..nu {
                x[i] = raw.x_first + i as f64 * du * c;
                y[i] = raw.y_first + i as f64 * du * s;
            }
            if both_ends {
                (x, y, x_end.unwrap_or_default(), y_end.unwrap_or_default())
            } else {
                let (xl, yl) = (x[nu - 1], y[nu - 1]);
                (x, y, xl, yl)
            }
        }
        Some(phi) => {
            if let (Some(xe), Some(ye)) = (x_end, y_end) {
                // backward from the end, then a forward pass blended towards it
                x[nu - 1] = xe;
                y[nu - 1] = ye;
                for i in (1..nu).rev() {
                    x[i - 1] = x[i] - du * phi[i].cos();
                    y[i - 1] = y[i] - du * phi[i].sin();
                }
                x[0] = raw.x_first;
                y[0] = raw.y_first;
                for i in 0..nu - 1 {
                    let f = (i + 1) as f64 / (nu - 1) as f64;
                    x[i + 1] = (1.0 - f) * (x[i] + du * phi[i + 1].cos()) + f * x[i + 1];
                    y[i + 1] = (1.0 - f) * (y[i] + du * phi[i + 1].sin()) + f * y[i + 1];
                }
                (x, y, xe, ye)
            } else {
                // As in the C loader, this integration starts at `start`: (0, 0) at load
                // (its buffer is zero-initialised), not REFERENCE_LINE_START_X/Y.
                x[0] = start.0;
                y[0] = start.1;
                for i in 0..nu - 1 {
                    x[i + 1] = x[i] + du * phi[i + 1].cos();
                    y[i + 1] = y[i] + du * phi[i + 1].sin();
                }
                let (xl, yl) = (x[nu - 1], y[nu - 1]);
                (x, y, xl, yl)
            }
        }
    }
}

/// `calcRefLineZ`: reference-line z from the slopes (None when there is no slope).
fn reference_z(raw: &RawCrg, nu: usize, z_end: Option<f64>) -> (Option<Vec<f64>>, f64, f64) {
    let z_first = raw.z_first.unwrap_or(0.0);
    let z_last_info = z_end.unwrap_or(0.0);
    if raw.slope_first == 0.0 && raw.slope.is_none() {
        return (None, z_first, z_last_info);
    }
    let slope = |i: usize| raw.slope.as_ref().map_or(raw.slope_first, |s| s[i]);
    let du = raw.du;
    let mut z = vec![0.0; nu];
    if let Some(ze) = z_end {
        z[nu - 1] = ze;
        for i in (1..nu).rev() {
            z[i - 1] = z[i] - slope(i) * du;
        }
        z[0] = z_first;
        for i in 0..nu.saturating_sub(2) {
            let f = i as f64 / (nu - 1) as f64;
            z[i + 1] = (1.0 - f) * (z[i] + slope(i + 1) * du) + f * z[i + 1];
        }
        (Some(z), z_first, ze)
    } else {
        z[0] = z_first;
        for i in 0..nu - 1 {
            z[i + 1] = z[i] + slope(i + 1) * du;
        }
        let last = z[nu - 1];
        (Some(z), z_first, last)
    }
}

/// `rotatePoint` of the C library (polar form).
fn rotate_point(x: &mut f64, y: &mut f64, cx: f64, cy: f64, angle: f64) {
    let dx = *x - cx;
    let dy = *y - cy;
    let a = dy.atan2(dx) + angle;
    let d = (dx * dx + dy * dy).sqrt();
    *x = cx + d * a.cos();
    *y = cy + d * a.sin();
}

/// `crgDataApplyTransformations`: reposition by a reference point or by offsets.
fn transform(r: &mut CrgRoad, m: &super::Modifiers, z_start_defined: bool) {
    let mut to = [0.0f64; 3];
    let mut rot = 0.0;
    let mut apply = false;
    let mut u_pos = r.u_first;
    let mut v_pos = 0.0;
    for (slot, value) in [(0, m.refpoint_x), (1, m.refpoint_y), (2, m.refpoint_z)] {
        if let Some(v) = value {
            to[slot] = v;
            apply = true;
        }
    }
    if let Some(p) = m.refpoint_phi {
        rot = p;
        apply = true;
    }
    if let Some(u) = m.refpoint_u {
        u_pos = u;
        apply = true;
    }
    if let Some(f) = m.refpoint_u_fraction {
        u_pos = r.u_first + f * (r.u_last - r.u_first) + m.refpoint_u_offset.unwrap_or(0.0);
        apply = true;
    }
    if let Some(v) = m.refpoint_v {
        v_pos = v;
        apply = true;
    }
    if let Some(f) = m.refpoint_v_fraction {
        v_pos = r.v_first + f * (r.v_last - r.v_first) + m.refpoint_v_offset.unwrap_or(0.0);
        apply = true;
    }
    let from;
    let center;
    if apply {
        let (fx, fy) = r.eval_uv_xy(u_pos, v_pos);
        let fz = r.eval_uv_z(u_pos, v_pos, Some(&r.options)).unwrap_or(0.0);
        rot -= r.heading_at(u_pos);
        from = [fx, fy, fz];
        center = [fx, fy];
    } else {
        let fz = r.eval_uv_z(0.0, 0.0, None).unwrap_or(0.0);
        from = [r.x_first, r.y_first, fz];
        center = [
            m.refline_rotcenter_x.unwrap_or(r.x_first),
            m.refline_rotcenter_y.unwrap_or(r.y_first),
        ];
        let offsets = [
            m.refline_offset_x,
            m.refline_offset_y,
            m.refline_offset_z,
            m.refline_offset_phi,
        ];
        apply = offsets.iter().any(Option::is_some);
        to = [
            m.refline_offset_x.unwrap_or(0.0) + from[0],
            m.refline_offset_y.unwrap_or(0.0) + from[1],
            m.refline_offset_z.unwrap_or(0.0) + from[2],
        ];
        rot = m.refline_offset_phi.unwrap_or(0.0);
    }
    if !apply {
        return;
    }
    if let Some(phi) = &mut r.phi {
        phi.iter_mut().for_each(|p| *p += rot);
    }
    r.phi_first += rot;
    r.phi_last += rot;
    let (cx, cy) = (center[0], center[1]);
    rotate_point(&mut r.x_first, &mut r.y_first, cx, cy, rot);
    rotate_point(&mut r.x_last, &mut r.y_last, cx, cy, rot);
    for (x, y) in r.x.iter_mut().zip(r.y.iter_mut()) {
        rotate_point(x, y, cx, cy, rot);
    }
    let (dx, dy, dz) = (to[0] - from[0], to[1] - from[1], to[2] - from[2]);
    r.x.iter_mut().for_each(|x| *x += dx);
    r.y.iter_mut().for_each(|y| *y += dy);
    r.x_first += dx;
    r.x_last += dx;
    r.y_first += dy;
    r.y_last += dy;
    if let Some(z) = &mut r.ref_z {
        z.iter_mut().for_each(|z| *z += dz);
        r.ref_z_first += dz;
        r.ref_z_last += dz;
    } else if z_start_defined {
        r.ref_z_first += dz;
        r.ref_z_last += dz;
    } else {
        r.z_mean += dz;
    }
}

/// `crgCalcUtilityData`: may the reference line be closed (its end extensions meet)?
fn closed_track(r: &CrgRoad) -> Option<(f64, f64)> {
    let (a1, a2) = (r.x_first, r.y_first);
    let (m1, m2) = (r.phi_first.cos(), r.phi_first.sin());
    let (b1, b2) = (r.x_last, r.y_last);
    let (n1, n2) = (r.phi_last.cos(), r.phi_last.sin());
    let divisor = m1 * n1 + m2 * n2;
    if divisor <= 0.5 {
        return None;
    }
    let l = ((a2 - b2) * m2 + (a1 - b1) * m1) / divisor;
    if l <= 0.0 {
        return None;
    }
    let k = ((b2 - a2) * n2 + (b1 - a1) * n1) / divisor;
    if k >= 0.0 {
        return None;
    }
    let mut range = (r.u_first + 0.5 * k * divisor, r.u_last + 0.5 * l * divisor);
    let d = m1 * n2 - m2 * n1;
    if d.abs() > PARALLEL_LIMIT {
        let l = (m1 * (a2 - b2) + m2 * (b1 - a1)) / d;
        if l >= 0.0 {
            let k = (n1 * (a2 - b2) + n2 * (b1 - a1)) / d;
            if k <= 0.0 {
                range = (r.u_first + k, r.u_last + l);
            }
        }
    }
    Some(range)
}

/// A straight reference line (all points on one line) gets the O(1) (x, y) → (u, v) path.
fn straightness(r: &CrgRoad) -> Option<(f64, f64)> {
    if r.closed.is_some() {
        return None;
    }
    let n = r.x.len();
    let (dx, dy) = (r.x[n - 1] - r.x[0], r.y[n - 1] - r.y[0]);
    let len = (dx * dx + dy * dy).sqrt();
    let length_expected = r.du * (n - 1) as f64;
    if (len - length_expected).abs() > CRG_EPS * length_expected {
        return None;
    }
    let (c, s) = (dx / len, dy / len);
    let on_line = r.x.iter().zip(&r.y).enumerate().all(|(i, (&x, &y))| {
        let (px, py) = (x - r.x[0], y - r.y[0]);
        (py * c - px * s).abs() < 1e-12 * length_expected.max(1.0)
            && (px * c + py * s - i as f64 * r.du).abs() < 1e-12 * length_expected.max(1.0)
    });
    let ends_match = (r.phi_first.cos() - c).abs() < 1e-12
        && (r.phi_first.sin() - s).abs() < 1e-12
        && (r.phi_last.cos() - c).abs() < 1e-12
        && (r.phi_last.sin() - s).abs() < 1e-12
        && (r.x_first - r.x[0]).abs() < 1e-12
        && (r.y_first - r.y[0]).abs() < 1e-12
        && (r.x_last - r.x[n - 1]).abs() < 1e-12
        && (r.y_last - r.y[n - 1]).abs() < 1e-12;
    (on_line && ends_match).then_some((c, s))
}

impl CrgRoad {
    /// `crgDataEvaluv2pk` heading: the heading of the segment at u.
    fn heading_at(&self, u: f64) -> f64 {
        let frac = (u - self.u_first) / self.du;
        let index = if frac < 0.0 {
            0
        } else {
            (frac as usize).min(self.nu - 2)
        };
        let n = ((0.5 / self.du) as usize).max(1);
        let size = self.phi.as_ref().map_or(0, Vec::len);
        if n > index {
            self.phi_first
        } else if index + n >= size {
            self.phi_last
        } else {
            // the heading of the segment that starts at `index` (pycrg 2.2.0's library)
            self.phi.as_ref().map_or(self.phi_last, |p| p[index + 1])
        }
    }

    /// The options, for the evaluation functions.
    pub(super) fn opts(&self) -> &Options {
        &self.options
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn a_reference_line_beyond_the_range_of_numbers_is_an_error() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/crg/handmade_curved.crg");
        let text = std::fs::read_to_string(&path).expect("the sample is in data/crg");
        let raw = |text: &str| super::super::parse::parse(text.as_bytes(), &path).unwrap();
        assert!(build(raw(&text)).is_ok());
        // 1e308 m between cross sections (and no end u to check it against): the end u
        // and the integrated x overflow to infinity (with them, the (x, y) → (u, v) search
        // of a fuzzed file once never ended)
        let huge = text
            .replacen("REFERENCE_LINE_END_U     = 22.0\n", "", 1)
            .replacen(
                "REFERENCE_LINE_INCREMENT = 1.0",
                "REFERENCE_LINE_INCREMENT = 1e308",
                1,
            );
        assert_ne!(huge, text);
        let err = build(raw(&huge)).unwrap_err();
        assert!(err.contains("the reference line is not finite"), "{err}");
    }
}
