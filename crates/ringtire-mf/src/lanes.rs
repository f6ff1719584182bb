//! Elementary functions on lanes: `N` independent arguments evaluated together.
//!
//! One combined-slip evaluation needs about forty arc tangents, sines and cosines, mostly
//! in chains (`sin(C atan(B x − E (B x − atan B x)))`): called one at a time, through libm,
//! each waits for the one before, and they took three quarters of the evaluation. Most of
//! the chains are independent of each other (Fx0, Fy0, the weights Gxα, Gyκ, the trail), so
//! the evaluation gathers them into lanes and takes each step of every chain at once. The
//! functions here are branch-free within a lane (masks and selects, no early return), so the
//! loops over the lanes vectorise and their dependency chains overlap.
//!
//! Accuracy 1–3 ulp: within 1e-16 + 2.3e-16·|f| of `f64`'s (atan(√(tan² x + r)) within
//! 2 ulp of the value plus 1 ulp of x of its composition in `f64`), tested on dense grids below. Method: textbook
//! argument reduction, then polynomial kernels fitted
//! (near-minimax Chebyshev, 60 digits) by `tools/fit_lanes.py`; its output, with the f64
//! check of each kernel, is `tools/fit_lanes.out`.
//! - atan: |x| > tan(3π/8): π/2 − atan(1/|x|); |x| > tan(π/8): π/4 + atan((|x|−1)/(|x|+1));
//!   then atan t = t + t³ P(t²) on |t| ≤ tan(π/8).
//! - sin, cos: x = kπ/2 + r with |r| ≤ π/4 (π/2 in two parts, Cody–Waite, the leading
//!   product exact for |k| < 2²⁰), then sin r = r + r³ S(r²) and the quadrant k mod 4; where
//!   the quadrant asks for cos r, it is 1 − 2 sin²(r/2) (one polynomial for every lane, no
//!   second kernel). Lanes beyond |x| = 10⁵ (never in the Magic Formula) are redone by `f64`.
//!   The ratio n/d of the equivalent slips keeps cos r = 1 − r²/2 + r⁴ C(r²) next to sin r.
//! - atan(√(tan² x + r)) (the equivalent slip angles): tan x = n/d from the sine and cosine
//!   kernels, then atan(√(n² + r d²)/|d|) by the atan kernel's ranges applied to the ratio.

use std::f64::consts::{FRAC_2_PI, FRAC_PI_4};

use wide::{f64x4, u64x4};

// Kernel coefficients, ascending powers of u = t² (atan) or r² (sin, cos): tools/fit_lanes.out.
// atan's ten coefficients (eleven until session 4, 40 instructions more per Magic Formula
// evaluation) keep the composed atan within the bound above on the test grid's range; a
// one-off check against a long-double reference (not in the repository) gave 2.8 ulp at
// worst, against 2.2 with eleven.
const ATAN_P: [f64; 10] = [
    -0.3333333333333325,
    0.19999999999898407,
    -0.1428571426609662,
    0.11111109636534361,
    -0.09090852557176049,
    0.0769105515839315,
    -0.06649613695291669,
    0.05736332165907643,
    -0.04483334622272886,
    0.02275052699336167,
];
const SIN_P: [f64; 6] = [
    -0.16666666666666666,
    0.008333333333330948,
    -0.00019841269836758574,
    2.755731610255244e-06,
    -2.5051131845003624e-08,
    1.5918129294866608e-10,
];
const COS_P: [f64; 6] = [
    0.041666666666666664,
    -0.0013888888888887398,
    2.480158729876569e-05,
    -2.7557317271729793e-07,
    2.08761462684032e-09,
    -1.1382632425521717e-11,
];
/// π/2 = PIO2_1 + PIO2_2 within 3.52e-27 (`tools/fit_lanes.out`) (PIO2_1: 33 bits, so k·PIO2_1 is exact for
/// |k| < 2²⁰; r is then within 1e-21 for |x| ≤ [`REDUCE_MAX`]).
const PIO2_1: f64 = 1.5707963267341256;
const PIO2_2: f64 = 6.077100506506192e-11;
/// Low part of π/4 (the f64 constant is rounded down by it), as a ratio to it: times π/4 or
/// π/2 (twice as much) it gives the low parts exactly.
const PI_LO_RATIO: f64 = 3.8981718325193755e-17;
/// tan(3π/8) = 1 + √2 and tan(π/8) = √2 − 1.
const TAN_3PI_8: f64 = 2.414213562373095;
const TAN_PI_8: f64 = 0.41421356237309503;
/// Largest |x| reduced here (k·PIO2_1 exact for |k| < 2²⁰).
const REDUCE_MAX: f64 = 1e5;
/// 1.5·2⁵²: adding and subtracting it rounds |y| < 2⁵¹ to the nearest integer, whose low
/// bits are then the low bits of the sum (no float→int→float round trip).
const ROUND: f64 = 6755399441055744.0;

/// The vector the lanes are computed in: four f64 (two SSE2 registers on the baseline
/// x86-64 target, one AVX register where the build enables it).
type V = f64x4;
/// Lanes per vector.
const W: usize = 4;

#[inline(always)]
fn splat(x: f64) -> V {
    V::splat(x)
}

/// Polynomials with ascending coefficients by Estrin's scheme (pairs c₂ᵢ + c₂ᵢ₊₁u, then
/// pairs of those with u², u⁴, …): Horner's operations in a chain of depth log₂N, not N.
/// `tools/fit_lanes.py` checks the kernels in the same order of operations.
#[inline(always)]
fn estrin10(c: &[f64; 10], u: V) -> V {
    let k = |i: usize| splat(c[i]);
    let (u2, u4) = (u * u, u * u * (u * u));
    let u8 = u4 * u4;
    let (a0, a1, a2) = (k(0) + k(1) * u, k(2) + k(3) * u, k(4) + k(5) * u);
    let (a3, a4) = (k(6) + k(7) * u, k(8) + k(9) * u);
    let (b0, b1) = (a0 + a1 * u2, a2 + a3 * u2);
    (b0 + b1 * u4) + a4 * u8
}

/// Six coefficients: the pairs as in [`estrin10`], then Horner's scheme in u² over the three
/// (as deep as Estrin's u⁴ level, without u⁴: two operations fewer).
#[inline(always)]
fn pairs_horner6(c: &[f64; 6], u: V) -> V {
    let k = |i: usize| splat(c[i]);
    let u2 = u * u;
    let (a0, a1, a2) = (k(0) + k(1) * u, k(2) + k(3) * u, k(4) + k(5) * u);
    (a2 * u2 + a1) * u2 + a0
}

/// Arc tangent of a ratio, atan(p/q) [rad] in [0, π/2], for p ≥ 0, q ≥ 0 (not both 0).
#[inline(always)]
fn atan_ratio(p: V, q: V) -> V {
    let (big, mid) = (
        p.simd_gt(splat(TAN_3PI_8) * q),
        p.simd_gt(splat(TAN_PI_8) * q),
    );
    // One division for the three ranges of a = p/q: t = −1/a, (a − 1)/(a + 1) or a, and
    // π/2, π/4 or 0 added. `big` implies `mid`, so masked sums pick them (the terms that
    // are masked off are exact zeros, π/4 + π/4 = π/2 exactly).
    let num = (!big & p) - (mid & q);
    let den = (mid & p) + (!big & q);
    let t = num / den;
    let pi4 = splat(FRAC_PI_4);
    let hi = (big & pi4) + (mid & pi4);
    let lo = hi * splat(PI_LO_RATIO);
    let u = t * t;
    // t + lo while the polynomial runs: one addition less after it.
    hi + ((t + lo) + t * u * estrin10(&ATAN_P, u))
}

/// Arc tangent [rad], in [−π/2, π/2].
#[inline(always)]
fn atan_v(x: V) -> V {
    // atan_ratio ≥ 0: the sign bit of x ORed in.
    atan_ratio(x.abs(), splat(1.0)) | (x & splat(-0.0))
}

/// x = kπ/2 + r, |r| ≤ π/4 (about), for |x| ≤ [`REDUCE_MAX`]: r and an integer whose two
/// lowest bits are those of k (the quadrant; the bits above are never read, so not masked).
#[inline(always)]
fn reduce(x: V) -> (V, u64x4) {
    let shifted = x * splat(FRAC_2_PI) + splat(ROUND);
    let kf = shifted - splat(ROUND);
    let r = (x - kf * splat(PIO2_1)) - kf * splat(PIO2_2);
    (r, shifted.to_bits())
}

/// sin r for |r| ≤ π/4.
#[inline(always)]
fn sine(r: V) -> V {
    r + r * (r * r) * pairs_horner6(&SIN_P, r * r)
}

/// (sin r, cos r) for |r| ≤ π/4.
#[inline(always)]
fn kernels(r: V) -> (V, V) {
    let u = r * r;
    let c = splat(1.0) - splat(0.5) * u + u * u * pairs_horner6(&COS_P, u);
    (sine(r), c)
}

/// All ones where bit 0 of `k` is set.
#[inline(always)]
fn odd(k: u64x4) -> V {
    V::from_bits(u64x4::splat(0) - (k & u64x4::splat(1)))
}

/// sin(x + q·π/2): the quadrant k + q picks sin r or cos r and the sign. One polynomial
/// for both: cos r = 1 − 2 sin²(r/2) where k + q is odd.
#[inline(always)]
fn harmonic_v(x: V, q: u64x4) -> V {
    let (r, k) = reduce(x);
    let k = k + q;
    let odd = odd(k);
    let s = sine(r * (splat(1.0) - (odd & splat(0.5))));
    let v = odd.select(splat(1.0) - (s + s) * s, s);
    V::from_bits(v.to_bits() ^ ((k >> 1) << 63))
}

/// tan x as a ratio n/d (d ≠ 0 where n ≠ 0).
#[inline(always)]
fn tan_ratio(x: V) -> (V, V) {
    let (r, k) = reduce(x);
    let (s, c) = kernels(r);
    let odd = odd(k);
    (odd.select(-c, s), odd.select(s, c))
}

/// atan(√(tan² x + r)) for r ≥ 0: atan(√(n² + r d²)/|d|) with tan x = n/d, one division.
#[inline(always)]
fn atan_hypot_tan_v(x: V, r: V) -> V {
    let (n, d) = tan_ratio(x);
    atan_ratio((n * n + r * (d * d)).sqrt(), d.abs())
}

/// Lanes `i..i + W` of `a` as a vector (padded with zeros).
#[inline(always)]
fn vector<T: Copy + Default, const N: usize>(a: &[T; N], i: usize) -> [T; W] {
    let mut v = [T::default(); W];
    for (j, vj) in v.iter_mut().enumerate() {
        if i + j < N {
            *vj = a[i + j];
        }
    }
    v
}

/// `f(vector, first lane)` over the lanes of `x`, a vector at a time.
#[inline(always)]
fn by_vectors<const N: usize>(x: [f64; N], f: impl Fn(V, usize) -> V) -> [f64; N] {
    let mut y = [0.0; N];
    for i in (0..N).step_by(W) {
        let r = f(V::new(vector(&x, i)), i).to_array();
        for (j, rj) in r.into_iter().enumerate() {
            if i + j < N {
                y[i + j] = rj;
            }
        }
    }
    y
}

/// Outside the reduced range: large, infinite or NaN.
#[inline(always)]
fn outside(x: f64) -> bool {
    x.is_nan() || x.abs() > REDUCE_MAX
}

/// Lanes outside the reduced range redone by `f64`: `f(i)` is lane i's value.
#[inline(always)]
fn fix_wide<const N: usize>(x: &[f64; N], y: &mut [f64; N], f: impl Fn(usize) -> f64) {
    // One test for all vectors: lane-wise sums of the magnitudes, each within the range only
    // if all its terms are (NaN and ∞ carry through; the padding zeros add nothing). A sum
    // beyond it with every term inside only takes the slow path, which then redoes no lane.
    let mut sum = splat(0.0);
    for i in (0..N).step_by(W) {
        sum += V::new(vector(x, i)).abs();
    }
    if !sum.simd_le(splat(REDUCE_MAX)).all() {
        redo_wide(x, y, f);
    }
}

/// [`fix_wide`]'s rare path, kept out of line so that the compiler does not compute `f`
/// for every lane in advance.
#[cold]
#[inline(never)]
fn redo_wide<const N: usize>(x: &[f64; N], y: &mut [f64; N], f: impl Fn(usize) -> f64) {
    for i in 0..N {
        if outside(x[i]) {
            y[i] = f(i);
        }
    }
}

/// atan of every lane.
#[inline(always)]
pub(crate) fn atan<const N: usize>(x: [f64; N]) -> [f64; N] {
    by_vectors(x, |v, _| atan_v(v))
}

/// sin(xᵢ + qᵢ·π/2) of every lane: qᵢ = 0 gives sin xᵢ, 1 gives cos xᵢ.
#[inline(always)]
pub(crate) fn harmonic<const N: usize>(x: [f64; N], q: [u64; N]) -> [f64; N] {
    let mut y = by_vectors(x, |v, i| harmonic_v(v, u64x4::new(vector(&q, i))));
    fix_wide(&x, &mut y, |i| {
        if q[i] & 1 == 0 {
            x[i].sin()
        } else {
            x[i].cos()
        }
    });
    y
}

/// atan(√(tan² xᵢ + rᵢ)) of every lane, rᵢ ≥ 0: the magnitude of an equivalent slip angle
/// [B2010 (A54), (A55)] with one division where tan and atan took one each.
#[inline(always)]
pub(crate) fn atan_hypot_tan<const N: usize>(x: [f64; N], r: [f64; N]) -> [f64; N] {
    let mut y = by_vectors(x, |v, i| atan_hypot_tan_v(v, V::new(vector(&r, i))));
    fix_wide(&x, &mut y, |i| (x[i].tan().powi(2) + r[i]).sqrt().atan());
    y
}

/// The Magic Formula's curves `sin(C atan(B x − E (B x − atan(B x))) + q·π/2)` [P2012 (4.E9)]:
/// q = 0 is the force shape (without D), q = 1 the combined-slip weighting's cosine
/// [P2012 (4.E51)]. `bx` is B·x.
#[inline(always)]
pub(crate) fn curves<const N: usize>(
    bx: [f64; N],
    c: [f64; N],
    e: [f64; N],
    q: [u64; N],
) -> [f64; N] {
    let theta = by_vectors(
        bx,
        #[inline(always)]
        |b, i| {
            let e = V::new(vector(&e, i));
            V::new(vector(&c, i)) * atan_v(b - e * (b - atan_v(b)))
        },
    );
    harmonic(theta, q)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    /// Dense grids: uniform on ±10, geometric from 1e-300 to 1e300, the reduction and
    /// branch boundaries ±1 ulp.
    fn grid() -> Vec<f64> {
        let mut xs: Vec<f64> = (-200_000..=200_000).map(|i| i as f64 * 5e-5).collect();
        let mut g = 1e-300;
        while g < 1e300 {
            xs.push(g);
            xs.push(-g);
            g *= 1.01;
        }
        for b in [
            TAN_PI_8,
            TAN_3PI_8,
            FRAC_PI_4,
            3.0 * FRAC_PI_4,
            1.0,
            REDUCE_MAX,
        ] {
            let up = f64::from_bits(b.to_bits() + 1);
            let down = f64::from_bits(b.to_bits() - 1);
            xs.extend([b, up, down, -b, -up, -down]);
        }
        xs.extend([0.0, -0.0, f64::MIN_POSITIVE, f64::MAX, -f64::MAX]);
        xs
    }

    /// Applies a lane function to a grid, four lanes at a time.
    fn on_grid(xs: &[f64], f: impl Fn([f64; 4]) -> [f64; 4]) -> Vec<f64> {
        xs.chunks(4)
            .flat_map(|c| {
                let mut lanes = [0.0; 4];
                lanes[..c.len()].copy_from_slice(c);
                f(lanes)[..c.len()].to_vec()
            })
            .collect()
    }

    /// |f − reference| ≤ 1e-16 + 2.3e-16·|reference| on every grid point.
    fn check(name: &str, f: fn([f64; 4]) -> [f64; 4], reference: fn(f64) -> f64) {
        let xs = grid();
        let mut worst: (f64, f64) = (0.0, 0.0);
        for (x, a) in xs.iter().zip(on_grid(&xs, f)) {
            let b = reference(*x);
            let err = (a - b).abs() / (1e-16 + 2.3e-16 * b.abs());
            if err > worst.0 {
                worst = (err, *x);
            }
        }
        assert!(
            worst.0 <= 1.0,
            "{name}: error {:.2} of the bound at x = {:e}",
            worst.0,
            worst.1
        );
    }

    #[test]
    fn atan_matches_std() {
        check("atan", atan, f64::atan);
        let edge = atan([f64::INFINITY, f64::NEG_INFINITY, f64::NAN, -0.0]);
        assert_eq!(edge[0], FRAC_PI_2);
        assert_eq!(edge[1], -FRAC_PI_2);
        assert!(edge[2].is_nan());
        assert!(edge[3] == 0.0 && edge[3].is_sign_negative());
    }

    #[test]
    fn sin_cos_match_std() {
        check("sin", |x| harmonic(x, [0; 4]), f64::sin);
        check("cos", |x| harmonic(x, [1; 4]), f64::cos);
        let wide = [f64::NAN, f64::INFINITY, 1e6, -3e7];
        let (s, c) = (harmonic(wide, [0; 4]), harmonic(wide, [1; 4]));
        assert!(s[0].is_nan() && s[1].is_nan() && c[1].is_nan());
        assert_eq!((s[2], c[3]), (1e6f64.sin(), (-3e7f64).cos()));
    }

    /// atan(√(tan² x + r)) against its composition in f64 (which rounds tan², the sum and
    /// the root on their own): 2 ulp of the value plus 1 ulp of x (near tan's zeros the value
    /// is x − kπ, which the composition loses to tan's rounding), π/2 at tan's poles.
    #[test]
    fn atan_hypot_tan_matches_std() {
        let xs: Vec<f64> = grid().into_iter().filter(|x| x.abs() <= 20.0).collect();
        for r in [0.0, 1e-12, 1e-4, 0.3, 7.0, 1e20] {
            for (x, a) in xs.iter().zip(on_grid(&xs, |x| atan_hypot_tan(x, [r; 4]))) {
                let b = (x.tan().powi(2) + r).sqrt().atan();
                assert!(
                    (a - b).abs() <= 1e-300 + 4.5e-16 * b + 2.3e-16 * x.abs(),
                    "atan(√(tan²({x:e}) + {r:e})) = {a:e}, not {b:e}"
                );
            }
        }
        let wide = atan_hypot_tan([f64::NAN, 1e6, FRAC_PI_2, 0.0], [0.0, 0.5, 0.0, 0.0]);
        assert!(wide[0].is_nan());
        assert_eq!(wide[1], (1e6f64.tan().powi(2) + 0.5).sqrt().atan());
        assert!((wide[2] - FRAC_PI_2).abs() < 1e-15 && wide[3] == 0.0);
    }

    /// No kinks: the central-difference slope matches the analytic derivative through the
    /// branch and quadrant boundaries.
    #[test]
    fn smooth_through_boundaries() {
        let h = 1e-6;
        for b in [
            TAN_PI_8,
            TAN_3PI_8,
            FRAC_PI_4,
            3.0 * FRAC_PI_4,
            5.0 * FRAC_PI_4,
        ] {
            for x in [b - 0.3 * h, b, b + 0.3 * h] {
                let d = |f: fn([f64; 2]) -> [f64; 2]| {
                    let y = f([x + h, x - h]);
                    (y[0] - y[1]) / (2.0 * h)
                };
                assert!((d(atan) - 1.0 / (1.0 + x * x)).abs() < 1e-9, "atan' at {x}");
                assert!(
                    (d(|v| harmonic(v, [0; 2])) - x.cos()).abs() < 1e-9,
                    "sin' at {x}"
                );
                let dcos = d(|v| harmonic(v, [1; 2]));
                assert!((dcos + x.sin()).abs() < 1e-9, "cos' at {x}");
            }
        }
    }

    /// The Magic Formula curves equal their scalar definition.
    #[test]
    fn curves_match_definition() {
        for i in 0..2000 {
            let f = i as f64 / 2000.0;
            let (b, c, e, x) = (3.0 + 20.0 * f, 0.9 + f, -2.0 + 3.0 * f, -0.9 + 1.8 * f);
            let bx = b * x;
            let theta = c * (bx - e * (bx - bx.atan())).atan();
            let y = curves([bx, bx], [c, c], [e, e], [0, 1]);
            assert!((y[0] - theta.sin()).abs() < 1e-15, "sin curve at {f}");
            assert!((y[1] - theta.cos()).abs() < 1e-15, "cos curve at {f}");
        }
    }
}
