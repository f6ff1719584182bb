//! The 3D tandem elliptical cam enveloping model (seed "Enveloping Model", Eq. 1–2,
//! Fig. 1; Schmeitz 2004): it turns an arbitrary road under the tire into the
//! effective road plane the rigid ring rolls on (effective height w, forward slope βy,
//! road camber βx, and the rate dβy/dt that shifts the effective rolling radius).
//!
//! Geometry (all in the horizontal heading frame of the wheel: x along the wheel's
//! heading projected on the ground, y to its left, origin below the wheel centre):
//! - `n_width` cam rows at lateral positions y_j spread evenly over [−b, b] (seed: the
//!   lateral distance between the cams is the contact width 2b);
//! - in each row `n_length` cams spread evenly over [−l_s/2, l_s/2], l_s = p_ls·2a(Fz);
//!   the first and last are the rear and front cams of that row's tandem;
//! - each cam is a super-ellipse (x/a_e)^c_e + (z/b_e)^c_e = 1 resting on the road:
//!   its height is the maximum over the road within its reach of
//!   `h(x) − z_low(x − X)` (seed Eq. 2, a maximal relation).
//!
//! Outputs (seed Eq. 1, generalised from 2 × 2 cams to the grid; it reduces to Eq. 1
//! for `n_width = n_length = 2`):
//! - w = mean over rows of (z_front + z_rear)/2,
//! - tan βy = mean over rows of (z_front − z_rear)/l_s (positive when the effective
//!   road rises forward),
//! - tan βx = least-squares slope dz/dy of the row means (over all cams of a row)
//!   versus y_j (positive when the left side is higher),
//! - curvature = 2·c2 of a least-squares parabola through the length profile
//!   (diagnostic; MF-Swift's "effective road curvature").
//!
//! Speed. Road heights are sampled once, every `road_increment` along each row, as the
//! wheel advances, and kept in ring buffers indexed by travelled distance; they are
//! linearly interpolated to a fine grid (`FINE_PER_SAMPLE` points per sample) on which
//! the cam heights ("nodes") are computed once each with an exact, pruned search. An
//! update then only interpolates, at the cam positions, each node's row sum and
//! y-moment (all that seed Eq. 1 needs). Nothing allocates. The samples and fine points
//! of one index are stored as blocks of [`LANES`] rows (one SIMD vector each, the last
//! block padded with zeros), so the search and the interpolation treat a block of rows
//! per operation; the fine points of each chunk of up to [`CHUNK`] blocks have their own
//! window. The sample and fine windows are mirrored (`window.rs`), so a node's reach is
//! one contiguous run of slots that the search walks outward from the node, and a row's
//! samples over the reach one strided run.

#![allow(non_snake_case)] // frame-subscript names (p_EC_E), as in tire.rs

pub mod bench;
mod cam;
mod contact;
mod params;
mod path;
mod samples;
mod window;

pub use cam::{contour_height, contour_reach};
pub use contact::RoadContact;
pub use params::{EnvelopeError, EnvelopeParams, MAX_CAMS};
pub use path::PlanePath;

use crate::EffectivePlane;
use nalgebra::Unit;
use ringtire_core::{Rot3, Vec3};
use ringtire_road::Road;
use samples::Samples;
use wide::f64x2;
use window::{Mirrored, Window};

/// Cam rows per SIMD block of the sample and fine windows.
const LANES: usize = 2;

/// A block of [`LANES`] rows' values at one index.
type Block = f64x2;

/// Fine interpolation points per road sample: the cam-height nodes are spaced
/// `road_increment / FINE_PER_SAMPLE` apart (5 mm at the .tir's 10 mm). Against 16 points
/// per sample, 2 change every Δ peak-to-peak value of the oblique-cleat scenario by at most
/// 0.15 % (4: 0.04 %) and the rough-road vehicle run by 1.2 % of σ in Fx, 0.2 % in Fz
/// (4: 0.45 %, 0.07 %), a thirtieth of its 2 ms step's own error (`docs/enveloping.md`);
/// 1 point quantises the cam's reach to the sample spacing (a cleat's hump 1 cm long).
pub const FINE_PER_SAMPLE: usize = 2;

/// Largest relative change of the contact half-width b before the cam rows are moved
/// (and the cache rebuilt).
const WIDTH_TOLERANCE: f64 = 0.2;

/// Largest heading change in one update [rad] before the cache is rebuilt.
const HEADING_JUMP: f64 = 0.05;

/// Where the wheel is: the wheel-centre position and velocity in the earth frame E and
/// the orientation of its carrier C (steer and camber, no spin).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelPose {
    /// Wheel-centre position in E [m].
    pub p_EC_E: Vec3,
    /// Wheel-centre velocity in E [m/s].
    pub v_EC_E: Vec3,
    /// Orientation of the carrier C in E.
    pub r_EC: Rot3,
}

impl WheelPose {
    /// The pose of the wheel whose tire sees `input`.
    pub fn of(input: &crate::TireInput) -> Self {
        Self {
            p_EC_E: input.p_EC_E,
            v_EC_E: input.v_EC_E,
            r_EC: input.r_EC,
        }
    }
}

/// The enveloping model's outputs at one update, for the tire and for diagnostics.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Envelope {
    /// Effective height w of the road below the wheel centre, earth z [m] (seed Eq. 1).
    pub height: f64,
    /// Effective forward slope βy [rad], positive when the road rises along the
    /// heading (seed Eq. 1).
    pub beta_y: f64,
    /// Effective road camber βx [rad], positive when the left side (+y of the
    /// heading frame) is higher (seed Eq. 1).
    pub beta_x: f64,
    /// Rate of change of βy [rad/s] along the wheel's travel.
    pub d_beta_y_dt: f64,
    /// Effective road curvature d²z/dx² along the heading [1/m] (positive concave up).
    pub curvature: f64,
    /// Front–rear cam spacing l_s used [m].
    pub spacing: f64,
    /// Distance travelled along the path, the cache coordinate [m].
    pub travel: f64,
}

/// The enveloping model with its road-sample cache: call [`Enveloper::update`] once per
/// integrator step (outside the ODE) with the current wheel pose and contact size.
#[derive(Debug, Clone)]
pub struct Enveloper {
    params: EnvelopeParams,
    /// Fine grid spacing = node spacing [m].
    fine_step: f64,
    /// Cam reach in fine steps.
    reach_steps: usize,
    /// Contour heights at 0, 1, …, reach_steps fine steps [m].
    contour: Vec<f64>,
    /// Largest front–rear spacing the buffers hold [m].
    max_spacing: f64,
    /// Half-width at which the rows are placed [m].
    half_width: f64,
    /// Lateral row positions y_j [m].
    rows_y: Vec<f64>,
    /// Σ y_j² [m²].
    rows_yy: f64,
    /// Least-squares curvature weights along the length.
    parabola_weights: Vec<f64>,
    /// Road samples per row, and where every row has the same one.
    samples: Samples,
    /// The rows in chunks of up to [`CHUNK`] blocks, each with its fine points and search.
    chunks: Vec<RowChunk>,
    /// Per node: the cam height of every row, their sum and their y-moment.
    nodes: Window,
    /// Scratch for batch road sampling.
    xy: Vec<(f64, f64)>,
    z: Vec<f64>,
    /// What the search knows about the road samples within a node's reach, over the
    /// sample index range (inclusive) `reach_range`: either they are all one value
    /// (`level`: every cam height there is that value) or `row_max` holds the largest
    /// sample per row, the pruned search's bound.
    reach_range: Option<(i64, i64)>,
    level: Option<Level>,
    row_max: Vec<Block>,
    /// Per row block, a lane mask of the padding lanes (rows ≥ n_width).
    padding: Vec<Block>,
    /// Scratch: the search's running maxima per row block.
    best: Vec<Block>,
    /// Path state.
    travel: f64,
    ground: Option<(f64, f64)>,
    heading: (f64, f64),
    last: Envelope,
    plane: EffectivePlane,
}

impl Enveloper {
    /// An enveloper with cam rows spread over the half-width `half_width` [m] (the
    /// contact half-width b at the expected load).
    pub fn new(params: EnvelopeParams, half_width: f64) -> Result<Self, EnvelopeError> {
        params.validate()?;
        if !(half_width.is_finite() && half_width > 0.0) {
            return Err(EnvelopeError::NotPositive {
                key: "contact half-width b",
                value: half_width,
            });
        }
        let fine_step = params.road_increment / FINE_PER_SAMPLE as f64;
        let reach = contour_reach(params.max_step, params.a_e, params.b_e, params.c_e);
        let reach_steps = (reach / fine_step).floor() as usize;
        let contour = (0..=reach_steps)
            .map(|d| contour_height(d as f64 * fine_step, params.a_e, params.b_e, params.c_e))
            .collect();
        // a(Fz) never exceeds the cam half-length a_e (≈ R0 or more): it bounds l_s.
        let max_spacing = params.p_ls * 2.0 * params.a_e;
        let node_span = (max_spacing / fine_step).ceil() as usize + 3;
        let fine_span = node_span + 2 * reach_steps + 2;
        let sample_span = fine_span / FINE_PER_SAMPLE + 4;
        let nw = params.n_width;
        let blocks = nw.div_ceil(LANES);
        let samples = Samples::new(sample_span, blocks);
        let batch = samples.capacity() * nw;
        let mut env = Self {
            params,
            fine_step,
            reach_steps,
            contour,
            max_spacing,
            half_width,
            rows_y: vec![0.0; nw],
            rows_yy: 0.0,
            parabola_weights: parabola_weights(params.n_length),
            samples,
            chunks: (0..blocks)
                .step_by(CHUNK)
                .map(|first| RowChunk::new(first..blocks.min(first + CHUNK), fine_span))
                .collect(),
            nodes: Window::new(node_span, nw + 2),
            xy: vec![(0.0, 0.0); batch],
            z: vec![0.0; batch],
            reach_range: None,
            level: None,
            row_max: vec![Block::ZERO; blocks],
            padding: (0..blocks)
                .map(|k| {
                    let rows = std::array::from_fn(|l| (k * LANES + l) as f64);
                    Block::new(rows).simd_ge(Block::splat(nw as f64))
                })
                .collect(),
            best: vec![Block::ZERO; blocks],
            travel: 0.0,
            ground: None,
            heading: (1.0, 0.0),
            last: Envelope::default(),
            plane: EffectivePlane::level(0.0),
        };
        env.place_rows(half_width);
        Ok(env)
    }

    /// The parameters.
    pub fn params(&self) -> &EnvelopeParams {
        &self.params
    }

    /// Lateral positions of the cam rows in the heading frame [m].
    pub fn rows_y(&self) -> &[f64] {
        &self.rows_y
    }

    /// The outputs of the last update.
    pub fn envelope(&self) -> &Envelope {
        &self.last
    }

    /// The effective plane of the last update.
    pub fn plane(&self) -> &EffectivePlane {
        &self.plane
    }

    /// Forget the cache (the next update resamples the road around the wheel).
    pub fn reset(&mut self) {
        self.ground = None;
    }

    fn place_rows(&mut self, half_width: f64) {
        self.half_width = half_width;
        let nw = self.params.n_width;
        // exactly antisymmetric (y_(nw−1−j) = −y_j), so a level road has no camber moment
        for j in 0..nw / 2 {
            let y = half_width - 2.0 * half_width * j as f64 / (nw - 1) as f64;
            self.rows_y[nw - 1 - j] = y;
            self.rows_y[j] = -y;
        }
        if nw % 2 == 1 {
            self.rows_y[nw / 2] = 0.0;
        }
        self.rows_yy = self.rows_y.iter().map(|y| y * y).sum();
        self.ground = None;
    }

    /// Advance to the wheel's current `pose` with contact half-length `a` and
    /// half-width `b` [m] (from the tire at the current load), and return the effective
    /// plane under the wheel. A non-finite pose leaves the last plane unchanged.
    pub fn update<R: Road + ?Sized>(
        &mut self,
        road: &R,
        pose: &WheelPose,
        a: f64,
        b: f64,
    ) -> EffectivePlane {
        let p = pose.p_EC_E;
        if !(p.iter().all(|v| v.is_finite()) && pose.v_EC_E.iter().all(|v| v.is_finite())) {
            return self.plane;
        }
        if b.is_finite() && b > 0.0 && (b / self.half_width - 1.0).abs() > WIDTH_TOLERANCE {
            self.place_rows(b);
        }
        let heading = self.heading_of(&pose.r_EC);
        self.advance((p.x, p.y), heading);

        let a = if a.is_finite() && a > 0.0 {
            a
        } else {
            self.last.spacing / (2.0 * self.params.p_ls)
        };
        let spacing = (self.params.p_ls * 2.0 * a).clamp(self.fine_step, self.max_spacing); // seed: l_s = p_ls·2a
        self.refresh(road, spacing);
        let (env, tan_y, tan_x) = self.effective(spacing, pose);
        self.last = env;

        let (hx, hy) = self.heading;
        let n = Vec3::new(-hx * tan_y + hy * tan_x, -hy * tan_y - hx * tan_x, 1.0);
        self.plane = EffectivePlane {
            p_ER_E: Vec3::new(p.x, p.y, env.height),
            n_R_E: Unit::new_normalize(n),
            d_beta_y_dt: env.d_beta_y_dt,
            friction: road.friction(p.x, p.y),
        };
        self.plane
    }

    /// Unit heading of the carrier's x axis on the ground; the previous heading when
    /// the axis is (nearly) vertical.
    fn heading_of(&self, r_EC: &Rot3) -> (f64, f64) {
        let x = r_EC * Vec3::x();
        let norm = (x.x * x.x + x.y * x.y).sqrt();
        if norm > 1e-6 && norm.is_finite() {
            (x.x / norm, x.y / norm)
        } else {
            self.heading
        }
    }

    /// Move the path coordinate with the wheel; rebuild on a jump.
    fn advance(&mut self, ground: (f64, f64), heading: (f64, f64)) {
        let reach = self.reach_steps as f64 * self.fine_step;
        // |turn| ≤ HEADING_JUMP between the two unit headings, without an atan2.
        let sin_turn = self.heading.0 * heading.1 - self.heading.1 * heading.0;
        let cos_turn = self.heading.0 * heading.0 + self.heading.1 * heading.1;
        let small_turn = cos_turn > 0.0 && sin_turn.abs() <= HEADING_JUMP.sin();
        let (dx, dy) = (
            ground.0 - self.ground.map_or(0.0, |g| g.0),
            ground.1 - self.ground.map_or(0.0, |g| g.1),
        );
        match self.ground {
            Some(_) if dx * dx + dy * dy <= reach * reach && small_turn => {
                let mid = (self.heading.0 + heading.0, self.heading.1 + heading.1);
                let m = (mid.0 * mid.0 + mid.1 * mid.1).sqrt();
                self.travel += (dx * mid.0 + dy * mid.1) / m;
            }
            _ => {
                // start (or restart) with the grid aligned to the world along the heading
                self.travel = ground.0 * heading.0 + ground.1 * heading.1;
                self.samples.clear();
                for chunk in &mut self.chunks {
                    chunk.fine.clear();
                }
                self.nodes.clear();
                self.reach_range = None;
            }
        }
        self.ground = Some(ground);
        self.heading = heading;
    }

    /// Bring the sample, fine and node windows up to the cams' current span.
    fn refresh<R: Road + ?Sized>(&mut self, road: &R, spacing: f64) {
        let m = FINE_PER_SAMPLE as i64;
        let w = self.reach_steps as i64;
        let h = self.fine_step;
        let n_lo = floor_index((self.travel - 0.5 * spacing) / h);
        let n_hi = floor_index((self.travel + 0.5 * spacing) / h) + 2;
        let f_lo = n_lo - w;
        let f_hi = n_hi + w;
        let s_lo = f_lo.div_euclid(m);
        let s_hi = (f_hi - 1).div_euclid(m) + 2;

        for range in self.samples.cover(s_lo..s_hi) {
            self.sample_road(road, range);
        }
        let blocks = self.best.len();
        for chunk in &mut self.chunks {
            for f in chunk.fine.cover(f_lo..f_hi).into_iter().flatten() {
                // fine point f between samples i = ⌊f/m⌋ and i + 1
                let i = f.div_euclid(m);
                let t = Block::splat(f.rem_euclid(m) as f64 / m as f64);
                let (z0, z1) = self.samples.rows(i..i + 2).split_at(blocks);
                let (z0, z1) = (&z0[chunk.blocks.clone()], &z1[chunk.blocks.clone()]);
                chunk
                    .fine
                    .set(f, z0.iter().zip(z1).map(|(&a, &b)| a + t * (b - a)));
            }
        }
        for range in self.nodes.cover(n_lo..n_hi) {
            for n in range {
                self.compute_node(n);
            }
        }
    }

    /// Sample the road along every row at the sample indices `range`.
    fn sample_road<R: Road + ?Sized>(&mut self, road: &R, range: std::ops::Range<i64>) {
        if let Some((lo, hi)) = self.reach_range
            && range.start <= hi
            && range.end > lo
        {
            self.reach_range = None;
        }
        let nw = self.params.n_width;
        let (hx, hy) = self.heading;
        let (gx, gy) = self.ground.unwrap_or((0.0, 0.0));
        let mut start = range.start;
        while start < range.end {
            let end = range.end.min(start + (self.xy.len() / nw) as i64);
            let count = (end - start) as usize * nw;
            for (q, i) in (start..end).enumerate() {
                let ds = i as f64 * self.params.road_increment - self.travel;
                for (j, &y) in self.rows_y.iter().enumerate() {
                    // heading frame (ds, y) to earth
                    self.xy[q * nw + j] = (gx + hx * ds - hy * y, gy + hy * ds + hx * y);
                }
            }
            road.heights(&self.xy[..count], &mut self.z[..count]);
            for (q, i) in (start..end).enumerate() {
                let zq = &mut self.z[q * nw..(q + 1) * nw];
                for z in zq.iter_mut() {
                    // a road that returns NaN is treated as level ground there
                    if !z.is_finite() {
                        *z = 0.0;
                    }
                }
                self.samples.set(i, zq);
            }
            start = end;
        }
    }

    /// Cam height at node `n` for every row: the exact maximum of
    /// `h(x) − z_low(x − X)` over the fine grid within the reach (seed Eq. 2), pruned
    /// by the largest road sample in the window; then the row sum and y-moment. Where
    /// every road sample within the reach has one value z (a level stretch), every fine
    /// point is z and the contour is positive off its lowest point, so the maximum is z
    /// itself: no search.
    fn compute_node(&mut self, n: i64) {
        let m = FINE_PER_SAMPLE as i64;
        let w = self.reach_steps as i64;
        let nw = self.params.n_width;
        // Consecutive nodes share their road samples (the range moves by one sample every
        // FINE_PER_SAMPLE nodes): what is known about them is recomputed only when it changes.
        let range = ((n - w).div_euclid(m), (n + w).div_euclid(m) + 1);
        if self.reach_range != Some(range) {
            self.survey(range);
        }
        if let Some(level) = self.level {
            let node = self.nodes.slot_mut(n);
            node[..nw].fill(level.height);
            // a level road has no camber moment (row_moment of equal heights is zero)
            (node[nw], node[nw + 1]) = (level.sum, 0.0);
            return;
        }
        // The rows in chunks of up to CHUNK blocks (all 10 rows of the .tir's grid in one),
        // each scanned by `scan` with a block count known at compile time.
        for chunk in &self.chunks {
            let blocks = chunk.blocks.clone();
            (chunk.scan)(
                chunk.fine.run(n - w..n + w + 1),
                &self.contour,
                &self.row_max[blocks.clone()],
                &mut self.best[blocks],
            );
        }
        let rows = &wide::bytemuck::cast_slice::<Block, f64>(&self.best)[..nw];
        let node = self.nodes.slot_mut(n);
        let mut sum = 0.0;
        for (z, &b) in node[..nw].iter_mut().zip(rows) {
            *z = b;
            sum += b;
        }
        node[nw] = sum;
        node[nw + 1] = row_moment(&self.rows_y, rows);
    }

    /// Survey the road samples of the index range `range` (inclusive): one level, or the
    /// per-row maxima.
    fn survey(&mut self, range: (i64, i64)) {
        let was_rough = self.level.is_none();
        let z = self.samples.level(range.0);
        // NaN (a slot whose rows differ) is equal to nothing
        let level = (range.0 + 1..=range.1).all(|i| self.samples.level(i) == z) && !z.is_nan();
        self.level = level.then(|| Level {
            height: z,
            // the sum as the search's loop forms it, so the result is the same
            sum: self.rows_y.iter().fold(0.0, |s, _| s + z),
        });
        if self.level.is_none() {
            let stepped = was_rough && self.reach_range == Some((range.0 - 1, range.1 - 1));
            let blocks = self.row_max.len();
            let reach = self.samples.rows(range.0..range.1 + 1);
            if stepped {
                // one sample left the range and one entered: unless the one that left was
                // the maximum of a row, the maximum is the larger of the old one and the
                // new sample (else the block is recomputed: the same maxima)
                let left = self.samples.rows(range.0 - 1..range.0);
                let entered = &reach[reach.len() - blocks..];
                let steps = self
                    .row_max
                    .iter_mut()
                    .zip(&self.padding)
                    .zip(left.iter().zip(entered));
                for (k, ((r, &pad), (&out, &new))) in steps.enumerate() {
                    *r = if (out.simd_lt(*r) | pad).all() {
                        greater(new, *r)
                    } else {
                        column_max(reach, k, blocks)
                    };
                }
            } else {
                for (k, r) in self.row_max.iter_mut().enumerate() {
                    *r = column_max(reach, k, blocks);
                }
            }
        }
        self.reach_range = Some(range);
    }

    /// Node column `col` linearly interpolated at path position `x`, and its slope d/ds.
    #[inline]
    fn node_at(&self, x: f64, col: usize) -> (f64, f64) {
        let u = x / self.fine_step;
        let n = floor_index(u);
        let t = u - n as f64;
        let (z0, z1) = (self.nodes.get(n, col), self.nodes.get(n + 1, col));
        (z0 + t * (z1 - z0), (z1 - z0) / self.fine_step)
    }

    /// Path position of cam k (0 = rear) for the front–rear spacing `spacing`.
    #[inline]
    fn cam_x(&self, k: usize, spacing: f64) -> f64 {
        let nl = self.params.n_length;
        self.travel - 0.5 * spacing + spacing * k as f64 / (nl - 1) as f64
    }

    /// Cam heights of the last update in the earth frame [m] into `out` (length
    /// n_width × n_length), row-major: row j at lateral position `rows_y()[j]`, cam k
    /// from rear (k = 0) to front. Nothing is written before the first update.
    pub fn cam_heights_into(&self, out: &mut [f64]) {
        if self.ground.is_none() {
            return;
        }
        let nl = self.params.n_length;
        for (idx, o) in out.iter_mut().enumerate().take(self.params.n_width * nl) {
            *o = self
                .node_at(self.cam_x(idx % nl, self.last.spacing), idx / nl)
                .0;
        }
    }

    /// seed Eq. (1), generalised to the cam grid, from the node row sums S and
    /// y-moments Y interpolated at the cam positions (one pass over the length).
    fn effective(&self, spacing: f64, pose: &WheelPose) -> (Envelope, f64, f64) {
        let nl = self.params.n_length;
        let nw = self.params.n_width;
        let inv_nw = 1.0 / nw as f64;
        let h = self.fine_step;
        let (mut moment, mut parabola) = (0.0, 0.0);
        let (mut zr, mut zf, mut dzr, mut dzf) = (0.0, 0.0, 0.0, 0.0);
        // cam k at node coordinate u0 + k·du
        let u0 = (self.travel - 0.5 * spacing) / h;
        let du = spacing / ((nl - 1) as f64 * h);
        for (k, &ck) in self.parabola_weights.iter().enumerate() {
            let u = u0 + k as f64 * du;
            let n = floor_index(u);
            let t = u - n as f64;
            let (s0, s1) = (self.nodes.get(n, nw), self.nodes.get(n + 1, nw));
            let (y0, y1) = (self.nodes.get(n, nw + 1), self.nodes.get(n + 1, nw + 1));
            let sum = s0 + t * (s1 - s0);
            moment += y0 + t * (y1 - y0);
            parabola += ck * sum;
            if k == 0 {
                (zr, dzr) = (sum, s1 - s0);
            }
            if k == nl - 1 {
                (zf, dzf) = (sum, s1 - s0);
            }
        }
        let (dzr, dzf) = (dzr / h, dzf / h);
        let (zf, zr, dzf, dzr) = (zf * inv_nw, zr * inv_nw, dzf * inv_nw, dzr * inv_nw);
        let height = 0.5 * (zf + zr); // seed Eq. (1): w
        let tan_y = (zf - zr) / spacing; // seed Eq. (1): tan βy
        // seed Eq. (1): tan βx, least squares over the row means of all cams
        let tan_x = if self.rows_yy > 0.0 {
            moment / (nl as f64 * self.rows_yy)
        } else {
            0.0
        };
        // rate along the path: d(tan βy)/ds · ds/dt, ds/dt the speed along the heading
        let speed = pose.v_EC_E.x * self.heading.0 + pose.v_EC_E.y * self.heading.1;
        let d_tan_y_dt = (dzf - dzr) / spacing * speed;
        let env = Envelope {
            height,
            beta_y: atan_or_zero(tan_y),
            beta_x: atan_or_zero(tan_x),
            d_beta_y_dt: d_tan_y_dt / (1.0 + tan_y * tan_y),
            curvature: parabola * inv_nw / (spacing * spacing),
            spacing,
            travel: self.travel,
        };
        (env, tan_y, tan_x)
    }
}

/// Weights c_k such that `Σ c_k p_k / l_s²` is the curvature 2·c2 of the least-squares
/// parabola p ≈ c0 + c1·x + c2·x² through values p_k at x_k = l_s·(k/(n−1) − ½)
/// (zero for n < 3, where no parabola is defined).
fn parabola_weights(n: usize) -> Vec<f64> {
    if n < 3 {
        return vec![0.0; n];
    }
    let xi2: Vec<f64> = (0..n)
        .map(|k| (k as f64 / (n - 1) as f64 - 0.5).powi(2))
        .collect();
    let mean = xi2.iter().sum::<f64>() / n as f64;
    let den: f64 = xi2.iter().map(|v| (v - mean).powi(2)).sum();
    xi2.iter().map(|v| 2.0 * (v - mean) / den).collect()
}

/// The road samples within a node's reach are all `height`: every row's cam height is
/// `height`, and `sum` is that node's row sum (its y-moment is zero).
#[derive(Debug, Clone, Copy)]
struct Level {
    height: f64,
    sum: f64,
}

/// Σ_j y_j·z_j over the rows, summed in antisymmetric pairs (y_(nw−1−j) = −y_j; the
/// middle row of an odd count is at y = 0): exactly zero when every z_j is equal.
#[inline]
fn row_moment(rows_y: &[f64], z: &[f64]) -> f64 {
    let pairs = z.len() / 2;
    z[..pairs]
        .iter()
        .zip(z.iter().rev())
        .zip(rows_y.iter().rev())
        .fold(0.0, |m, ((&lo, &hi), &y)| m + y * (hi - lo))
}

/// Row blocks the cam search treats at once (in registers): 5 blocks hold the 10 rows of
/// the .tir's 10 × 10 grid.
const CHUNK: usize = 5;

/// The cam search over one chunk of row blocks ([`scan`] for one block count).
type Scan = fn(&[Block], &[f64], &[Block], &mut [Block]);

/// A chunk of row blocks: the fine points of its rows and their search.
#[derive(Debug, Clone)]
struct RowChunk {
    /// Its row blocks.
    blocks: std::ops::Range<usize>,
    /// The samples of its rows linearly interpolated to the fine grid, one block per
    /// row pair (padding 0), mirrored.
    fine: Mirrored<Block>,
    /// The search of its block count.
    scan: Scan,
}

impl RowChunk {
    /// The chunk of row blocks `blocks` (at most [`CHUNK`]), with fine windows of
    /// `fine_span` indices.
    fn new(blocks: std::ops::Range<usize>, fine_span: usize) -> Self {
        let scan: Scan = match blocks.len() {
            1 => scan::<1>,
            2 => scan::<2>,
            3 => scan::<3>,
            4 => scan::<4>,
            _ => scan::<CHUNK>,
        };
        Self {
            fine: Mirrored::new(fine_span, blocks.len()),
            blocks,
            scan,
        }
    }
}

/// The cam heights at a node of `NB` row blocks (seed Eq. 2): the exact maximum of
/// `h(x) − z_low(x − X)` over the fine points within the reach, into `best`, with
/// `reach` the fine points from the node's reach behind to its reach ahead (the node in
/// the middle), `contour` the contour at 0, 1, … fine steps and `slack` the largest road
/// sample of each row within the reach.
///
/// All rows of the chunk at once, outward from the node, until the contour alone rules
/// out every row's remaining points: with each row's samples ≤ its slack, no offset with
/// contour ≥ slack − best can win. A row whose own scan could have stopped earlier sees
/// more candidates of the definition, so every maximum is exact up to the rounding of
/// slack − best in that test: where the contour is much larger than best, a candidate
/// within an ulp of best can be cut off (≤ 1 ulp of the cam height; comparing
/// slack − contour ≤ best per block would close it). Padding lanes (samples
/// 0, slack 0) have slack − best = 0: since the contour is ≥ 0 and every real row's
/// slack − best is ≥ 0, they never change the stopping test.
#[inline]
fn scan<const NB: usize>(reach: &[Block], contour: &[f64], slack: &[Block], best: &mut [Block]) {
    let (reach, rest) = reach.as_chunks::<NB>();
    assert!(rest.is_empty(), "whole slots");
    let (behind, reach) = reach.split_at(contour.len() - 1);
    let (&node, ahead) = reach.split_first().expect("the node's slot");
    let slack: &[Block; NB] = slack.try_into().expect("a chunk of NB blocks");
    let mut z = node;
    // the largest slack − best over the rows: the contour beyond which nothing can win
    let mut open = largest((0..NB).fold(Block::splat(f64::NEG_INFINITY), |g, k| {
        greater(slack[k] - z[k], g)
    }));
    let mut outward = contour[1..]
        .iter()
        .zip(ahead.iter().zip(behind.iter().rev()));
    // two offsets per turn: the maxima alternate between registers instead of moving back
    'scan: loop {
        for _ in 0..2 {
            let Some((&zl, (ahead, behind))) = outward.next() else {
                break 'scan;
            };
            if zl >= open {
                break 'scan;
            }
            let zl = Block::splat(zl);
            for k in 0..NB {
                // samples are finite: plain comparisons instead of NaN-aware max
                z[k] = greater(greater(behind[k], ahead[k]) - zl, z[k]);
            }
            open = largest((1..NB).fold(slack[0] - z[0], |g, k| greater(slack[k] - z[k], g)));
        }
    }
    best.copy_from_slice(&z);
}

/// The largest value of block column `k` over the slots of `run` (`width` blocks each),
/// in index order.
fn column_max(run: &[Block], k: usize, width: usize) -> Block {
    run.chunks_exact(width)
        .fold(Block::splat(f64::NEG_INFINITY), |m, slot| {
            greater(slot[k], m)
        })
}

/// Lanewise `if x > y { x } else { y }` (x86 MAXPD: the second operand when equal or
/// unordered; the samples are finite). On other targets `wide`'s fallback may return the
/// other operand of an equal pair, which can only flip the sign of a zero: the
/// bit-identity of the traces (`docs/performance.md`) was checked on x86_64.
#[inline]
fn greater(x: Block, y: Block) -> Block {
    x.fast_max(y)
}

/// The largest lane of `x` (finite or −∞ lanes).
#[inline]
fn largest(x: Block) -> f64 {
    let [a, b] = x.to_array();
    if b > a { b } else { a }
}

/// atan(t), without the libm call on a level road (t = 0 exactly).
#[inline]
fn atan_or_zero(t: f64) -> f64 {
    if t == 0.0 { 0.0 } else { t.atan() }
}

/// `floor(u)` as an index, without a libm call.
#[inline]
fn floor_index(u: f64) -> i64 {
    let n = u as i64;
    if (n as f64) > u { n - 1 } else { n }
}
