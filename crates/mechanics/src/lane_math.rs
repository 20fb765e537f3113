//! The elementary functions of the equations of motion, written once for any number of lanes:
//! `cos`/`sin` of the rods' angles and the lines' lengths (`hypot`).
//!
//! Each is a fixed sequence of `+ − ×` and `sqrt` applied lane by lane, with no branch on the
//! value: the compiler evaluates the lanes side by side in vector registers, and lane `i` of an
//! evaluation is bit for bit the one-lane evaluation of the same number (so a run in lanes is
//! still its run made alone). Nothing calls the platform's libm on the way, so the leg's
//! results do not depend on it either. Arguments outside the range where the polynomials are
//! accurate (|x| > [`REDUCTION_LIMIT`], non-finite values, squares that would overflow or
//! underflow) take libm's routine for that lane instead.

use std::ops::{Add, Mul, Neg, Sub};
use wide::f64x4;

/// `2/π`.
const FRAC_2_PI: f64 = f64::from_bits(0x3FE4_5F30_6DC9_C883);
/// `π/2` in three parts of 33 significant bits and a tail (fdlibm's `e_rem_pio2.c`, `pio2_1`,
/// `pio2_2`, `pio2_3`, `pio2_3t`): `k · PIO2_1` and `k · PIO2_2` are exact for |k| < 2²⁰.
const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
const PIO2_2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000);
const PIO2_3: f64 = f64::from_bits(0x3BA3_198A_2E00_0000);
/// Adding and subtracting 1.5 · 2⁵² rounds a double of magnitude below 2⁵¹ to the nearest
/// integer (ties to even), which the low bits of the sum then hold in two's complement.
const ROUND: f64 = 6_755_399_441_055_744.0;
/// Largest |x| reduced by the three-part `π/2`: 2¹⁹ · π/2, so |k| ≤ 2¹⁹ and every product
/// `k · PIO2_i` is exact.
pub const REDUCTION_LIMIT: f64 = 823_549.6;
/// Below this |r| (2⁻²⁷), `sin r = r` and `cos r = 1` in double precision.
const TINY: f64 = 7.450_580_596_923_828e-9;

// fdlibm's minimax kernels on [−π/4, π/4] (`k_sin.c`, `k_cos.c`; Copyright (C) 1993 by Sun
// Microsystems, Inc. Permission to use, copy, modify, and distribute this software is freely
// granted, provided that this notice is preserved), each below 1 ulp there.
const S1: f64 = f64::from_bits(0xBFC5_5555_5555_5549);
const S2: f64 = f64::from_bits(0x3F81_1111_1110_F8A6);
const S3: f64 = f64::from_bits(0xBF2A_01A0_19C1_61D5);
const S4: f64 = f64::from_bits(0x3EC7_1DE3_57B1_FE7D);
const S5: f64 = f64::from_bits(0xBE5A_E5E6_8A2B_9CEB);
const S6: f64 = f64::from_bits(0x3DE5_D93A_5ACF_D57C);
const C1: f64 = f64::from_bits(0x3FA5_5555_5555_554C);
const C2: f64 = f64::from_bits(0xBF56_C16C_16C1_5177);
const C3: f64 = f64::from_bits(0x3EFA_01A0_19CB_1590);
const C4: f64 = f64::from_bits(0xBE92_7E4F_809C_52AD);
const C5: f64 = f64::from_bits(0x3E21_EE9E_BDB4_B1C4);
const C6: f64 = f64::from_bits(0xBDA8_FAE9_BE88_38D4);

/// `(cos x, sin x)` of every lane.
///
/// `x = k · π/2 + r` with `k` the nearest integer to `x · 2/π` and `r` by Cody and Waite's
/// reduction with the three-part `π/2` (Muller, *Elementary Functions*, §11.2); `sin r` and
/// `cos r` by fdlibm's kernels; the quadrant `k mod 4` swaps and negates them. Within 2 ulp of
/// the exact value for |x| ≤ [`REDUCTION_LIMIT`] (1 ulp of glibc's in the tests); other lanes
/// take [`f64::sin_cos`]. Four lanes at a time in a `wide::f64x4` (two SSE2 or one AVX
/// register: the compiler does not vectorise the quadrant's selections by itself), the rest one
/// by one in `f64`, by the same operations.
#[inline(always)]
pub fn cos_sin<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    let mut c = [0.0; N];
    let mut s = [0.0; N];
    let mut i = 0;
    while i + 4 <= N {
        let (cv, sv) = kernel(f64x4::from([x[i], x[i + 1], x[i + 2], x[i + 3]]));
        c[i..i + 4].copy_from_slice(&cv.to_array());
        s[i..i + 4].copy_from_slice(&sv.to_array());
        i += 4;
    }
    for j in i..N {
        (c[j], s[j]) = kernel(x[j]);
    }
    // NaN is not in the range either.
    let reduced = |v: f64| (-REDUCTION_LIMIT..=REDUCTION_LIMIT).contains(&v);
    if !x.iter().all(|&v| reduced(v)) {
        for i in 0..N {
            if !reduced(x[i]) {
                (s[i], c[i]) = x[i].sin_cos();
            }
        }
    }
    (c, s)
}

/// The operations [`kernel`] needs, on one `f64` or four.
trait Pack:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    fn splat(v: f64) -> Self;
    fn abs(self) -> Self;
    /// `if a < b { then } else { other }`, lane by lane.
    fn if_lt(a: Self, b: Self, then: Self, other: Self) -> Self;
    /// `if a == b { then } else { other }`, lane by lane.
    fn if_eq(a: Self, b: Self, then: Self, other: Self) -> Self;
}

impl Pack for f64 {
    #[inline(always)]
    fn splat(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn if_lt(a: Self, b: Self, then: Self, other: Self) -> Self {
        if a < b { then } else { other }
    }
    #[inline(always)]
    fn if_eq(a: Self, b: Self, then: Self, other: Self) -> Self {
        if a == b { then } else { other }
    }
}

impl Pack for f64x4 {
    #[inline(always)]
    fn splat(v: f64) -> Self {
        f64x4::splat(v)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64x4::abs(self)
    }
    #[inline(always)]
    fn if_lt(a: Self, b: Self, then: Self, other: Self) -> Self {
        a.simd_lt(b).bitselect(then, other)
    }
    #[inline(always)]
    fn if_eq(a: Self, b: Self, then: Self, other: Self) -> Self {
        a.simd_eq(b).bitselect(then, other)
    }
}

/// `(cos x, sin x)` for |x| ≤ [`REDUCTION_LIMIT`] (see [`cos_sin`]).
#[inline(always)]
fn kernel<P: Pack>(x: P) -> (P, P) {
    let sp = P::splat;
    let k = (x * sp(FRAC_2_PI) + sp(ROUND)) - sp(ROUND);
    let r = ((x - k * sp(PIO2_1)) - k * sp(PIO2_2)) - k * sp(PIO2_3);
    let z = r * r;
    let w = z * z;
    // k_sin.c with no tail: r + r³ (S1 + z (S2 + …)).
    let poly = sp(S2) + z * (sp(S3) + z * sp(S4)) + z * w * (sp(S5) + z * sp(S6));
    let sin_r = r + z * r * (sp(S1) + z * poly);
    // k_cos.c with no tail: 1 − z/2 carried with its rounding error.
    let poly =
        z * (sp(C1) + z * (sp(C2) + z * sp(C3))) + w * w * (sp(C4) + z * (sp(C5) + z * sp(C6)));
    let hz = sp(0.5) * z;
    let one_minus = sp(1.0) - hz;
    let cos_r = one_minus + (((sp(1.0) - one_minus) - hz) + z * poly);
    // |r| < 2⁻²⁷: sin r = r, cos r = 1.
    let sin_r = P::if_lt(r.abs(), sp(TINY), r, sin_r);
    let cos_r = P::if_lt(r.abs(), sp(TINY), sp(1.0), cos_r);
    // The quadrant q = k − 4 · round(k/4) ∈ {−2, −1, 0, 1, 2} (exact: k is an integer below
    // 2²⁰): (cos, sin) = (cos r, sin r), (−sin r, cos r), (−cos r, −sin r), (sin r, −cos r)
    // for q ≡ 0, 1, 2, 3 (mod 4).
    let q = k - sp(4.0) * ((k * sp(0.25) + sp(ROUND)) - sp(ROUND));
    let (one, two) = (sp(1.0), sp(2.0));
    let odd = |t: P, f: P| P::if_eq(q.abs(), one, t, f);
    let (a, b) = (odd(sin_r, cos_r), odd(cos_r, sin_r));
    // cos negated for q = 1, ±2; sin for q = ±2, −1 (that is, 3).
    let half_turn = |t: P, f: P| P::if_eq(q.abs(), two, t, f);
    let cos = half_turn(-a, P::if_eq(q, one, -a, a));
    let sin = half_turn(-b, P::if_eq(q, -one, -b, b));
    (cos, sin)
}

/// Smallest and largest `x² + y²` whose square root [`hypot`] takes as the answer: away from
/// overflow and from the subnormals, where the sum of squares is within 1 ulp of exact.
const HYPOT_RANGE: [f64; 2] = [1e-290, 1e290];

/// `√(x² + y²)` of every lane: correctly rounded squares and sum, then the correctly rounded
/// square root, within 1 ulp of the exact value (Higham, *Accuracy and Stability of Numerical
/// Algorithms*, §3.1) where the sum of squares is in [`HYPOT_RANGE`]; other lanes (large,
/// tiny, infinite or NaN arguments) take [`f64::hypot`].
#[inline(always)]
pub fn hypot<const N: usize>(x: [f64; N], y: [f64; N]) -> [f64; N] {
    let mut out = [0.0; N];
    let mut sums = [0.0; N];
    for i in 0..N {
        sums[i] = x[i] * x[i] + y[i] * y[i];
        out[i] = sums[i].sqrt();
    }
    let inside = |s: f64| (HYPOT_RANGE[0]..=HYPOT_RANGE[1]).contains(&s);
    if !sums.iter().all(|&s| inside(s)) {
        for i in 0..N {
            if !inside(sums[i]) {
                out[i] = x[i].hypot(y[i]);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place of `b` (at least that of the smallest normal).
    fn ulps(a: f64, b: f64) -> f64 {
        let ulp = f64::from_bits(b.abs().max(f64::MIN_POSITIVE).to_bits() + 1)
            - b.abs().max(f64::MIN_POSITIVE);
        (a - b).abs() / ulp
    }

    /// A small deterministic generator (SplitMix64) for test arguments.
    fn uniforms(seed: u64, n: usize) -> impl Iterator<Item = f64> {
        let mut state = seed;
        (0..n).map(move |_| {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            (z ^ (z >> 31)) as f64 / u64::MAX as f64
        })
    }

    #[test]
    fn cos_sin_is_within_two_ulp_of_libm_and_lanes_are_one_lane_each() {
        let mut worst = 0.0f64;
        let mut args: Vec<f64> = Vec::new();
        for (scale, seed) in [
            (1e-9, 1),
            (1.0, 2),
            (4.0, 3),
            (100.0, 4),
            (REDUCTION_LIMIT, 5),
        ] {
            args.extend(uniforms(seed, 40_000).map(|u| (2.0 * u - 1.0) * scale));
        }
        // Near multiples of π/4 and π/2 (the kernels' ends and the quadrants' edges), zeros.
        for k in -40..=40 {
            let m = k as f64 * std::f64::consts::FRAC_PI_4;
            args.extend([m, m.next_up(), m.next_down(), m + 1e-12]);
        }
        args.extend([0.0, -0.0, TINY, -TINY, 1e-300]);
        for chunk in args.chunks_exact(4) {
            let x: [f64; 4] = chunk.try_into().unwrap();
            let (c, s) = cos_sin(x);
            for i in 0..4 {
                let (ls, lc) = x[i].sin_cos();
                // Near a zero of the function, libm's own last bit is the scale.
                let e = ulps(c[i], lc).min((c[i] - lc).abs() / f64::EPSILON * 2.0);
                let f = ulps(s[i], ls).min((s[i] - ls).abs() / f64::EPSILON * 2.0);
                worst = worst.max(e).max(f);
                let (c1, s1) = cos_sin([x[i]]);
                assert_eq!(
                    (c1[0].to_bits(), s1[0].to_bits()),
                    (c[i].to_bits(), s[i].to_bits())
                );
            }
        }
        assert!(worst <= 2.0, "worst error {worst} ulp");
        // Outside the reduction's range, and non-finite: libm's answer.
        let far = [1e7, -3e12, f64::INFINITY, f64::NAN];
        let (c, s) = cos_sin(far);
        for i in 0..4 {
            let (ls, lc) = far[i].sin_cos();
            assert_eq!(format!("{:?}", (c[i], s[i])), format!("{:?}", (lc, ls)));
        }
    }

    #[test]
    fn hypot_is_within_one_ulp_and_takes_libm_outside_its_range() {
        let u: Vec<f64> = uniforms(7, 80_000).collect();
        let mut worst = 0.0f64;
        for p in u.chunks_exact(8) {
            let x = std::array::from_fn(|i| (p[i] - 0.5) * 3.0);
            let y = std::array::from_fn(|i| (p[i + 4] - 0.5) * 1e-2);
            let h = hypot::<4>(x, y);
            for i in 0..4 {
                worst = worst.max(ulps(h[i], x[i].hypot(y[i])));
                assert_eq!(h[i].to_bits(), hypot([x[i]], [y[i]])[0].to_bits());
            }
        }
        assert!(worst <= 1.0, "worst error {worst} ulp");
        let x = [1e200, 1e-200, f64::INFINITY, f64::NAN];
        let y = [3e200, 0.0, f64::NAN, 1.0];
        let h = hypot(x, y);
        for i in 0..4 {
            assert_eq!(format!("{:?}", h[i]), format!("{:?}", x[i].hypot(y[i])));
        }
    }
}
