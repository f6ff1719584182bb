//! Evaluation: z(u, v) (`crgEvalz.c`), (u, v) → (x, y) (`crgEvaluv2xy.c`) and
//! (x, y) → (u, v) (`crgEvalxy2uv.c`), with the C library's border rules.

use super::{CrgHistory, CrgRoad, HISTORY_CLOSE_M, HISTORY_FAR_M, HISTORY_SIZE, Options};

const MAX_BORDER_ERROR: f64 = 1.0e-8; // dMaxBorderError [m]

const NONE: u8 = 0;
const EX_ZERO: u8 = 1;
const EX_KEEP: u8 = 2;
const REPEAT: u8 = 3;
const REFLECT: u8 = 4;

/// C's `(size_t)` of a non-negative double as x86-64 computes it: NaN (repeat mode on a
/// zero-width core area divides by 0) gives an index past every grid, so the
/// interpolation takes the last interval.
fn c_index(x: f64) -> usize {
    if x.is_nan() { usize::MAX } else { x as usize }
}

impl CrgRoad {
    /// u wrapped onto a closed track when the option asks for it (`crgEvalu2uvalid`).
    #[inline]
    fn u_valid(&self, u: f64, options: Option<&Options>) -> f64 {
        match (self.closed, options) {
            (Some((lo, hi)), Some(o)) if o.close_track && (u < lo || u > hi) => {
                let w = (u - lo) % (hi - lo);
                if w > 0.0 { w + lo } else { w + hi }
            }
            _ => u,
        }
    }

    /// z(u, v) [m]; `None` where the library returns an error (border mode 0, or no
    /// options outside the core area).
    pub(super) fn eval_uv_z(&self, u_in: f64, v_in: f64, options: Option<&Options>) -> Option<f64> {
        let mut u = self.u_valid(u_in, options);
        let mut v = v_in;
        let mut index_u = 0usize;
        let mut index_v = 0usize;
        let mut calc_index = true;
        let mut in_core_u = true;
        let mut in_core_v = true;
        let mut calc_value = true;
        let mut calc_bank = true;
        let mut smooth_base_kind = 0u8;
        let mut calc_smooth = false;
        let mut z_offset = 0.0;
        let mut smooth_scale = 1.0;
        let mut smooth_base = 0.0;
        let mut border_u = NONE;
        let mut border_v = EX_KEEP;
        let mut z = 0.0;

        let mut frac_u = (u - self.u_first) / self.du;
        if u < self.u_first || u > self.u_last {
            in_core_u = false;
            let o = options?;
            border_u = o.border_mode_u;
            let u_size = self.u_last - self.u_first;
            let max_frac = u_size / self.du;
            match border_u {
                NONE => return None,
                EX_KEEP => {
                    if frac_u < 0.0 {
                        frac_u = 0.0;
                        calc_index = false;
                        smooth_base_kind = 1;
                    } else {
                        smooth_base_kind = 2;
                    }
                }
                EX_ZERO => {
                    calc_value = false;
                    calc_bank = false;
                    smooth_base_kind = if frac_u < 0.0 { 1 } else { 2 };
                }
                REPEAT => {
                    frac_u = ((u - self.u_first) / self.du) % max_frac;
                    if frac_u < 0.0 {
                        frac_u += max_frac;
                    }
                    in_core_u = true;
                    u = self.u_first + frac_u * self.du;
                }
                _ => {
                    let rep = ((u - self.u_first) / u_size) as i32;
                    frac_u = frac_u.abs() - rep.unsigned_abs() as f64 * max_frac;
                    if rep.unsigned_abs() % 2 == 1 {
                        frac_u = max_frac - frac_u;
                    }
                    in_core_u = true;
                    u = self.u_first + frac_u * self.du;
                }
            }
            z_offset += o.border_offset_u.unwrap_or(0.0);
        }
        if calc_index {
            if frac_u < 0.0 {
                frac_u = 0.0;
            }
            index_u = c_index(frac_u);
            if index_u >= self.nu - 1 {
                index_u = self.nu - 2;
                frac_u = 1.0;
            } else {
                frac_u -= index_u as f64;
            }
        }
        calc_index = true;

        let mut frac_v;
        let nv = self.v.len();
        if self.v_uniform {
            frac_v = (v - self.v_first) / self.dv;
            if v < self.v_first || v > self.v_last {
                in_core_v = false;
                let o = options?;
                border_v = o.border_mode_v;
                let v_size = self.v_last - self.v_first;
                let max_frac = v_size / self.dv;
                match border_v {
                    NONE => return None,
                    EX_KEEP => {
                        if frac_v < 0.0 {
                            frac_v = 0.0;
                            calc_index = false;
                        }
                    }
                    EX_ZERO => calc_value = false,
                    REPEAT => {
                        frac_v = ((v - self.v_first) / self.dv) % max_frac;
                        if frac_v < 0.0 {
                            frac_v += max_frac;
                        }
                        in_core_v = true;
                        v = self.v_first + frac_v * self.dv;
                    }
                    _ => {
                        let rep = ((v - self.v_first) / v_size) as i32;
                        frac_v = frac_v.abs() - rep.unsigned_abs() as f64 * max_frac;
                        if rep.unsigned_abs() % 2 == 1 {
                            frac_v = max_frac - frac_v;
                        }
                        in_core_v = true;
                        v = self.v_first + frac_v * self.dv;
                    }
                }
                z_offset += o.border_offset_v.unwrap_or(0.0);
            }
            if calc_index {
                if frac_v < 0.0 {
                    frac_v = 0.0;
                }
                index_v = c_index(frac_v);
                if index_v >= nv - 1 {
                    index_v = nv - 2;
                    frac_v = 1.0;
                } else {
                    frac_v -= index_v as f64;
                }
            }
        } else {
            let (first, last) = (self.v_first, self.v_last);
            let mut v_pos = v;
            if v_pos < first || v_pos > last {
                in_core_v = false;
                border_v = EX_KEEP;
                if (v_pos - first).abs() < MAX_BORDER_ERROR {
                    v_pos = first;
                } else if (v_pos - last).abs() < MAX_BORDER_ERROR {
                    v_pos = last;
                } else {
                    let o = options?;
                    border_v = o.border_mode_v;
                    if border_v == NONE {
                        return None;
                    }
                    if border_v == EX_ZERO {
                        calc_value = false;
                    }
                }
                let range = last - first;
                if border_v == REPEAT {
                    if v_pos > last {
                        v_pos = first + (v_pos - last) % range;
                    } else if v_pos < first {
                        v_pos = last + (v_pos - first) % range;
                    }
                    in_core_v = true;
                    if (v_pos - first).abs() < MAX_BORDER_ERROR {
                        v_pos = first;
                    } else if (v_pos - last).abs() < MAX_BORDER_ERROR {
                        v_pos = last;
                    }
                } else if border_v == REFLECT {
                    if v_pos > last {
                        let rem = (v_pos - last) % range;
                        let rep = ((v_pos - last) / range) as i32;
                        v_pos = if rep.unsigned_abs().is_multiple_of(2) {
                            last - rem
                        } else {
                            first + rem
                        };
                    } else if v_pos < first {
                        let rem = (v_pos - first) % range;
                        let rep = ((v_pos - first) / range) as i32;
                        v_pos = if rep.unsigned_abs() % 2 == 1 {
                            last + rem
                        } else {
                            first - rem
                        };
                    }
                    in_core_v = true;
                }
                if let Some(o) = options {
                    z_offset += o.border_offset_v.unwrap_or(0.0);
                }
            }
            // interval with v[i] <= v_pos < v[i+1], clamped to the grid
            index_v = self
                .v
                .partition_point(|&vi| vi <= v_pos)
                .saturating_sub(1)
                .min(nv - 2);
            frac_v = ((v_pos - self.v[index_v]) / (self.v[index_v + 1] - self.v[index_v]))
                .clamp(0.0, 1.0);
        }

        if calc_value {
            let nu = self.nu;
            let at = |iv: usize, iu: usize| self.z[iv * nu + iu] as f64;
            let z00 = at(index_v, index_u);
            let z10 = at(index_v, index_u + 1) - z00;
            let mut z01 = at(index_v + 1, index_u);
            let z11 = at(index_v + 1, index_u + 1) - (z10 + z01);
            z01 -= z00;
            z = (z11 * frac_v + z10) * frac_u + z01 * frac_v + z00;
            z += self.z_mean;
        }

        if let Some(o) = options
            && (o.smooth_u_begin.is_some() || o.smooth_u_end.is_some())
        {
            if in_core_u || smooth_base_kind != 0 {
                if let Some(zone) = o.smooth_u_begin
                    && u - self.u_first <= zone
                {
                    smooth_scale = if u < self.u_first {
                        0.0
                    } else {
                        (u - self.u_first) / zone
                    };
                    smooth_base_kind = 1;
                    calc_smooth = true;
                }
                if let Some(zone) = o.smooth_u_end
                    && self.u_last - u <= zone
                {
                    smooth_scale = if u > self.u_last {
                        0.0
                    } else {
                        (self.u_last - u) / zone
                    };
                    smooth_base_kind = 2;
                    calc_smooth = true;
                }
            }
            match smooth_base_kind {
                1 => smooth_base += self.ref_z.as_ref().map_or(self.ref_z_first, |r| r[0]),
                2 => {
                    smooth_base += self
                        .ref_z
                        .as_ref()
                        .map_or(self.ref_z_last, |r| r[r.len() - 1])
                }
                _ => {}
            }
        }

        let frac_u = frac_u.clamp(0.0, 1.0);
        z += match &self.ref_z {
            Some(r) => r[index_u] + frac_u * (r[index_u + 1] - r[index_u]),
            None => self.ref_z_first,
        };
        if self.has_bank && calc_bank {
            let bank = match &self.bank {
                Some(b) => b[index_u] + frac_u * (b[index_u + 1] - b[index_u]),
                None => self.bank_first,
            };
            // clipped to the v range as the C code does it: the lower bound tested first,
            // the upper only above it (no panic, and pycrg's values, when
            // LONG_SECTION_V_RIGHT > LONG_SECTION_V_LEFT)
            let v_bank = if v < self.v_first {
                self.v_first
            } else if v > self.v_last {
                self.v_last
            } else {
                v
            };
            z += bank * v_bank;
        }
        if !in_core_u {
            if border_u == EX_ZERO {
                z = z_offset;
            } else if border_u == EX_KEEP {
                z += z_offset;
            }
        } else if !in_core_v {
            if border_v == EX_ZERO {
                z = z_offset;
            } else if border_v == EX_KEEP {
                z += z_offset;
            }
        }
        if calc_smooth {
            z = smooth_base + (z - smooth_base) * smooth_scale;
        }
        Some(z)
    }

    /// (u, v) → (x, y) [m] (`crgDataEvaluv2xy`).
    pub(super) fn eval_uv_xy(&self, u_in: f64, v: f64) -> (f64, f64) {
        let u = self.u_valid(u_in, Some(self.opts()));
        let n = self.x.len();
        let frac = (u - self.u_first) / self.du;
        let index = if frac < 0.0 {
            0
        } else {
            (frac as usize).min(n - 2)
        };
        let frac = frac - index as f64;
        if frac < 0.0 {
            let du = frac * self.du;
            let (s, c) = self.phi_first.sin_cos();
            return (self.x_first + du * c - v * s, self.y_first + du * s + v * c);
        }
        if frac > 1.0 {
            let du = (frac - 1.0) * self.du;
            let (s, c) = self.phi_last.sin_cos();
            return (self.x_last + du * c - v * s, self.y_last + du * s + v * c);
        }
        let normalize = |a: [f64; 2]| {
            let l = (a[0] * a[0] + a[1] * a[1]).sqrt();
            if l < 1.0e-10 { a } else { [a[0] / l, a[1] / l] }
        };
        let p1 = [self.x[index], self.y[index]];
        let p2 = [self.x[index + 1], self.y[index + 1]];
        let n12 = normalize([-(p2[1] - p1[1]), p2[0] - p1[0]]);
        let mitre = |nrm: [f64; 2]| {
            let d = nrm[0] * n12[0] + nrm[1] * n12[1];
            if d.abs() > 1.0e-10 {
                [nrm[0] / d, nrm[1] / d]
            } else {
                nrm
            }
        };
        let n1 = if index > 0 {
            let p0 = [self.x[index - 1], self.y[index - 1]];
            mitre(normalize([-(p2[1] - p0[1]), p2[0] - p0[0]]))
        } else {
            mitre(n12)
        };
        let n2 = if index < n - 2 {
            let p3 = [self.x[index + 2], self.y[index + 2]];
            mitre(normalize([-(p3[1] - p1[1]), p3[0] - p1[0]]))
        } else {
            mitre(n12)
        };
        let a = [p1[0] + v * n1[0], p1[1] + v * n1[1]];
        let b = [p2[0] + v * n2[0], p2[1] + v * n2[1]];
        (a[0] + frac * (b[0] - a[0]), a[1] + frac * (b[1] - a[1]))
    }

    /// (x, y) → (u, v) [m] (`crgEvalxy2uvPtr`), from the history when given.
    pub(super) fn eval_xy_uv(
        &self,
        px: f64,
        py: f64,
        history: Option<&mut CrgHistory>,
    ) -> (f64, f64) {
        let (xs, ys) = (&self.x, &self.y);
        let n = xs.len();
        let closed = self.closed.is_some();
        let mut index_min = 0usize;
        let mut found = false;
        if let Some(h) = history.as_deref() {
            let close = HISTORY_CLOSE_M * HISTORY_CLOSE_M;
            let far = HISTORY_FAR_M * HISTORY_FAR_M;
            for &(hx, hy, hi) in &h.entries {
                let d2 = (px - hx) * (px - hx) + (py - hy) * (py - hy);
                if d2 < close || d2 < far {
                    index_min = hi;
                    found = true;
                    break;
                }
            }
        }
        if !found {
            index_min = self.coarse.nearest(xs, ys, px, py);
        }
        index_min = index_min.max(1);
        let mut t_dprod = 0.0;
        loop {
            let ip1 = if index_min + 1 < n {
                index_min + 1
            } else {
                n - 1
            };
            let dprod = (px - xs[index_min]) * (xs[ip1] - xs[index_min - 1])
                + (py - ys[index_min]) * (ys[ip1] - ys[index_min - 1]);
            if dprod > 0.0 {
                if index_min < n - 1 {
                    index_min += 1;
                } else if closed {
                    t_dprod = (px - xs[0]) * (xs[1] - xs[0]) + (py - ys[0]) * (ys[1] - ys[0]);
                    if t_dprod <= 0.0 {
                        break;
                    }
                    index_min = 1;
                } else {
                    break;
                }
            } else {
                break;
            }
        }
        let (mut x0, mut x1, mut x2, mut y0, mut y1, mut y2);
        let (mut xxx1, mut yyy1, mut x2x0, mut y2y0, mut dprod);
        loop {
            let im2 = index_min.saturating_sub(2);
            x0 = xs[im2];
            x1 = xs[index_min - 1];
            x2 = xs[index_min];
            y0 = ys[im2];
            y1 = ys[index_min - 1];
            y2 = ys[index_min];
            xxx1 = px - x1;
            x2x0 = x2 - x0;
            yyy1 = py - y1;
            y2y0 = y2 - y0;
            dprod = xxx1 * x2x0 + yyy1 * y2y0;
            if dprod < 0.0 {
                if index_min > 1 {
                    index_min -= 1;
                } else if closed {
                    if t_dprod != 0.0 {
                        break;
                    }
                    let last = n - 1;
                    t_dprod = (px - xs[last]) * (xs[last] - xs[last - 1])
                        + (py - ys[last]) * (ys[last] - ys[last - 1]);
                    if t_dprod >= 0.0 {
                        break;
                    }
                    index_min = last;
                } else {
                    break;
                }
            } else {
                break;
            }
        }
        let x2x1 = x2 - x1;
        let y2y1 = y2 - y1;
        let mut v = (x2x1 * yyy1 - y2y1 * xxx1) / (x2x1 * x2x1 + y2y1 * y2y1).sqrt();
        let ip1 = (index_min + 1).min(n - 1);
        let (x3, y3) = (xs[ip1], ys[ip1]);
        let (x3x1, y3y1) = (x3 - x1, y3 - y1);
        let (x2xx, y2yy) = (x2 - px, y2 - py);
        let ta = dprod / (x2x0 * x2x1 + y2y0 * y2y1);
        let tb = (x3x1 * x2xx + y3y1 * y2yy) / (x3x1 * x2x1 + y3y1 * y2y1);
        let du = ta / (ta + tb) * self.du;
        let mut u = (index_min - 1) as f64 * self.du + du + self.u_first;
        let from_first = |u: &mut f64, v: &mut f64| {
            let (dx, dy) = (px - self.x_first, py - self.y_first);
            let (s, c) = self.phi_first.sin_cos();
            *u = self.u_first + dx * c + dy * s;
            *v = dy * c - dx * s;
        };
        let from_last = |u: &mut f64, v: &mut f64| {
            let (dx, dy) = (px - self.x_last, py - self.y_last);
            let (s, c) = self.phi_last.sin_cos();
            *u = self.u_last + dx * c + dy * s;
            *v = dy * c - dx * s;
        };
        // The C library tests option #1 (`dCrgRefLineCloseTrack` used as an option id),
        // which is BORDER_MODE_U, for the value 1: the closed-track correction applies
        // when BORDER_MODE_U = 1, whatever REFLINE_CONTINUATION says. Kept for identity.
        match self.closed {
            Some((lo, hi)) if self.opts().border_mode_u == EX_ZERO => {
                if u > hi {
                    from_first(&mut u, &mut v);
                } else if u < lo {
                    from_last(&mut u, &mut v);
                }
            }
            _ => {
                if u < self.u_first {
                    from_first(&mut u, &mut v);
                } else if u > self.u_last {
                    from_last(&mut u, &mut v);
                }
            }
        }
        if let Some(h) = history {
            if h.entries.first().is_none_or(|e| e.2 != ip1) {
                if h.entries.len() == HISTORY_SIZE {
                    h.entries.pop();
                }
                h.entries.insert(0, (px, py, ip1));
            } else {
                h.entries[0] = (px, py, ip1);
            }
        }
        (u, v)
    }
}
