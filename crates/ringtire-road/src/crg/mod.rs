//! ASAM OpenCRG road surfaces, evaluated as the official C library (OpenCRG 1.2/2.0
//! `c-api/baselib`) does, including its defaults: a file without `$ROAD_CRG_MODS` gets
//! the library's default modifiers (NaNs replaced by the last valid value across v, the
//! reference line start moved to x = y = z = 0 with heading 0), and border mode
//! "keep last value" in u and v unless `$ROAD_CRG_OPTS` says otherwise.
//!
//! Written from the public specification and from reading the C source for its
//! behaviour; no code was copied. Checked against PyPI `pycrg` 2.2.0 (which bundles the
//! C library) in `tests/crg_pycrg.rs`.

mod coarse;
mod eval;
pub mod parse;
mod prepare;

use std::path::Path;

pub use parse::{Modifiers, Options};

use crate::{Road, RoadError};

/// Search state for [`CrgRoad::xy_to_uv_tracked`]: the C library's per-contact-point
/// history of recent reference-line intervals (50 entries, 0.3 m "close" and 2.2 m "far"
/// radii). Successive queries of a moving point then cost O(1), and a sequence of
/// queries gives the same (u, v) as the same sequence through one OpenCRG contact point.
#[derive(Debug, Clone)]
pub struct CrgHistory {
    entries: Vec<(f64, f64, usize)>,
}

impl Default for CrgHistory {
    fn default() -> Self {
        CrgHistory {
            entries: Vec::with_capacity(HISTORY_SIZE),
        }
    }
}

const HISTORY_SIZE: usize = 50; // dCrgHistoryStdSize
const HISTORY_CLOSE_M: f64 = 0.3; // default option REFLINE_SEARCH_CLOSE
const HISTORY_FAR_M: f64 = 2.2; // default option REFLINE_SEARCH_FAR

/// An OpenCRG road, prepared for evaluation.
#[derive(Debug, Clone)]
pub struct CrgRoad {
    /// u of the first cross section [m].
    u_first: f64,
    /// u of the last cross section [m].
    u_last: f64,
    /// u increment [m].
    du: f64,
    /// Number of cross sections.
    nu: usize,
    /// Long-section v positions, ascending [m].
    v: Vec<f64>,
    v_first: f64,
    v_last: f64,
    dv: f64,
    /// Constant v spacing given by section numbers (else: search in `v`).
    v_uniform: bool,
    /// z grid, `z[iv * nu + iu]`, single precision as in OpenCRG [m].
    z: Vec<f32>,
    /// Offset added to every grid value (the C library's channel mean) [m].
    z_mean: f64,
    /// Reference-line z from slope integration [m], if any.
    ref_z: Option<Vec<f64>>,
    ref_z_first: f64,
    ref_z_last: f64,
    /// Banking per cross section [m/m], if a channel exists.
    bank: Option<Vec<f64>>,
    bank_first: f64,
    has_bank: bool,
    /// Reference line points [m].
    x: Vec<f64>,
    y: Vec<f64>,
    x_first: f64,
    y_first: f64,
    x_last: f64,
    y_last: f64,
    phi: Option<Vec<f64>>,
    phi_first: f64,
    phi_last: f64,
    /// Closed-track utility range (u_min, u_max), if the ends may join.
    closed: Option<(f64, f64)>,
    options: Options,
    /// Grid of the sampled reference-line points for the first search step.
    coarse: coarse::CoarseIndex,
    /// Straight reference line: unit direction, for the O(1) (x, y) → (u, v) path.
    straight: Option<(f64, f64)>,
    friction: f64,
}

/// Prepares parsed CRG data (modifiers, or the library defaults, included); an error when
/// the prepared reference line is not finite.
pub fn from_raw(raw: parse::RawCrg) -> Result<CrgRoad, String> {
    prepare::build(raw)
}

/// An error of the file as a whole.
fn whole_file(path: &Path, message: String) -> RoadError {
    RoadError::Data {
        path: path.to_path_buf(),
        line: 0,
        message,
    }
}

impl CrgRoad {
    /// Reads a CRG file and applies its modifiers (or the library defaults when the file
    /// has no `$ROAD_CRG_MODS` section) as `pycrg.RoadSurface.open(path)` does.
    pub fn from_file(path: &Path) -> Result<Self, RoadError> {
        let raw = parse::read(path)?;
        prepare::build(raw).map_err(|message| whole_file(path, message))
    }

    /// Reads a CRG file; `modifiers` replaces the file's (use `Modifiers::default()` to get
    /// the data exactly as stored).
    pub fn from_file_with(path: &Path, modifiers: Modifiers) -> Result<Self, RoadError> {
        modifiers
            .check()
            .map_err(|message| whole_file(path, message))?;
        let mut raw = parse::read(path)?;
        raw.modifiers = modifiers;
        prepare::build(raw).map_err(|message| whole_file(path, message))
    }

    /// Makes the reference line straight (heading 0 along +x), for speed comparisons.
    pub fn straighten_for_bench(&mut self) {
        for (i, (x, y)) in self.x.iter_mut().zip(self.y.iter_mut()).enumerate() {
            *x = i as f64 * self.du;
            *y = 0.0;
        }
        self.phi = None;
        (self.x_first, self.y_first, self.phi_first, self.phi_last) = (0.0, 0.0, 0.0, 0.0);
        (self.x_last, self.y_last) = (self.x[self.x.len() - 1], 0.0);
        self.straight = Some((1.0, 0.0));
        self.coarse = coarse::CoarseIndex::new(&self.x, &self.y);
    }

    /// The same road with a friction scale [-].
    pub fn with_friction(mut self, friction: f64) -> Self {
        self.friction = friction;
        self
    }

    /// Range of u [m].
    pub fn u_range(&self) -> (f64, f64) {
        (self.u_first, self.u_last)
    }

    /// v of the outermost long sections [m] (what `pycrg`'s `v_range` reports). The core
    /// area the border modes start from is the header's `LONG_SECTION_V_RIGHT` to
    /// `…_V_LEFT`, each 0 when absent, as in the C library.
    pub fn v_range(&self) -> (f64, f64) {
        (self.v[0], self.v[self.v.len() - 1])
    }

    /// Road height at (u, v) [m]; NaN where the library gives no value (border mode 0,
    /// NaNs kept in the grid).
    pub fn uv_to_z(&self, u: f64, v: f64) -> f64 {
        self.eval_uv_z(u, v, Some(&self.options))
            .unwrap_or(f64::NAN)
    }

    /// World (x, y) of (u, v) [m].
    pub fn uv_to_xy(&self, u: f64, v: f64) -> (f64, f64) {
        self.eval_uv_xy(u, v)
    }

    /// (u, v) of a world point [m], searching from scratch (a fresh contact point).
    pub fn xy_to_uv(&self, x: f64, y: f64) -> (f64, f64) {
        if let Some((c, s)) = self.straight {
            let dx = x - self.x[0];
            let dy = y - self.y[0];
            return (self.u_first + dx * c + dy * s, dy * c - dx * s);
        }
        self.eval_xy_uv(x, y, None)
    }

    /// (u, v) of a world point [m], starting the search from `history` and updating it.
    pub fn xy_to_uv_tracked(&self, x: f64, y: f64, history: &mut CrgHistory) -> (f64, f64) {
        if self.straight.is_some() {
            return self.xy_to_uv(x, y);
        }
        self.eval_xy_uv(x, y, Some(history))
    }
}

impl Road for CrgRoad {
    /// Height at a world point; where the library gives NaN the height is 0.
    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        let (u, v) = self.xy_to_uv(x, y);
        let z = self.uv_to_z(u, v);
        if z.is_finite() { z } else { 0.0 }
    }

    #[inline]
    fn friction(&self, _x: f64, _y: f64) -> f64 {
        self.friction
    }

    /// Batch heights with one search history across the batch (the cams' samples lie
    /// close together, so each search starts next to its answer). Equal to `height`
    /// wherever (x, y) → (u, v) is unique; where a point is nearer to two parts of a
    /// tightly curved reference line, the answer follows the previous point, as in an
    /// OpenCRG contact point.
    fn heights(&self, xy: &[(f64, f64)], z: &mut [f64]) {
        let mut history = CrgHistory::default();
        for (zi, &(x, y)) in z.iter_mut().zip(xy) {
            let (u, v) = self.xy_to_uv_tracked(x, y, &mut history);
            let h = self.uv_to_z(u, v);
            *zi = if h.is_finite() { h } else { 0.0 };
        }
    }
}
