//! `exp`, `ln`, `atan2` and `sin`/`cos` on two lanes ([`F2`]), for the pyramid
//! of two samples at once (`crate::pair_pyramid`).
//!
//! The algorithms and coefficients are fdlibm's (Sun Microsystems, 1993; as
//! in musl, which is the `libm` of Rust's wasm target): `e_exp.c`, `e_log.c`,
//! `s_atan.c`, `k_sin.c`/`k_cos.c`, each within 1 ulp. Their branches become
//! lane selects, and each function covers only the arguments the pyramid
//! meets; callers check those ranges (`*_valid`) and take the scalar path
//! for a lane outside them. No table lookups, so both lanes run the same
//! instructions.

// The coefficients keep fdlibm's published digits (each rounds to the intended `f64`).
#![allow(clippy::excessive_precision)]

use crate::lanes::{F2, M2, U2};

/// `ln 2` split so that `k·LN2_HI` is exact for `|k| < 2¹¹`.
const LN2_HI: f64 = 6.93147180369123816490e-01;
const LN2_LO: f64 = 1.90821492927058770002e-10;
/// `1.5·2⁵²`: adding it rounds to an integer held in the low mantissa bits.
const ROUND_MAGIC: f64 = 6_755_399_441_055_744.0;
/// `2⁵² + 1023`: reading a biased exponent `e` as the float `2⁵² + e`, minus this, gives `e − 1023`.
const EXPONENT_MAGIC: f64 = 4_503_599_627_370_496.0 + 1023.0;
const EXPONENT_MAGIC_BITS: u64 = 0x4330_0000_0000_0000;
const MANTISSA_BITS: u64 = 0x000f_ffff_ffff_ffff;
const ONE_BITS: u64 = 0x3ff0_0000_0000_0000;

/// `|x|` up to which [`exp`] is exact to 1 ulp and `e^{±x}` are normal and finite.
pub(crate) const EXP_LIMIT: f64 = 708.0;

/// `e^x` for `|x| ≤` [`EXP_LIMIT`] (else meaningless; see [`exp_valid`]). fdlibm `e_exp.c`:
/// `x = k·ln 2 + r`, `|r| ≤ ln 2 / 2`, a degree-5 rational in `r²`, scaled by `2^k`.
#[inline(always)]
#[must_use]
pub(crate) fn exp(x: F2) -> F2 {
    const P1: f64 = 1.66666666666666019037e-01;
    const P2: f64 = -2.77777777770155933842e-03;
    const P3: f64 = 6.61375632143793436117e-05;
    const P4: f64 = -1.65339022054652515390e-06;
    const P5: f64 = 4.13813679705723846039e-08;
    let shifted = x * std::f64::consts::LOG2_E + ROUND_MAGIC;
    let k = shifted - ROUND_MAGIC;
    let hi = x - k * LN2_HI;
    let lo = k * LN2_LO;
    let r = hi - lo;
    let z = r * r;
    let c = r - z * (P1 + z * (P2 + z * (P3 + z * (P4 + z * P5))));
    let y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
    // 2^k: the integer k sits in the low bits of `shifted`; (k + 1023) << 52 is its float.
    let two_k = F2::from_bits(shifted.to_bits().wrapping_add(U2::splat(1023)).shl(52));
    y * two_k
}

/// Lanes where [`exp`] applies: `|x| ≤` [`EXP_LIMIT`] (NaN fails).
#[inline(always)]
#[must_use]
pub(crate) fn exp_valid(x: F2) -> M2 {
    x.abs().le(F2::splat(EXP_LIMIT))
}

/// `ln x` for positive, normal, finite `x` (see [`ln_valid`]). fdlibm `e_log.c`:
/// `x = 2^k·(1 + f)` with `1 + f ∈ (√2/2, √2]`, `ln(1 + f)` from `s = f/(2 + f)`.
#[inline(always)]
#[must_use]
pub(crate) fn ln(x: F2) -> F2 {
    const LG1: f64 = 6.666666666666735130e-01;
    const LG2: f64 = 3.999999999940941908e-01;
    const LG3: f64 = 2.857142874366239149e-01;
    const LG4: f64 = 2.222219843214978396e-01;
    const LG5: f64 = 1.818357216161805012e-01;
    const LG6: f64 = 1.531383769920937332e-01;
    const LG7: f64 = 1.479819860511658591e-01;
    let bits = x.to_bits();
    let k = F2::from_bits(bits.shr(52).or(U2::splat(EXPONENT_MAGIC_BITS))) - EXPONENT_MAGIC;
    let m = F2::from_bits(bits.and(U2::splat(MANTISSA_BITS)).or(U2::splat(ONE_BITS)));
    let upper = m.gt(F2::splat(std::f64::consts::SQRT_2));
    let m = F2::select(upper, m * 0.5, m);
    let k = F2::select(upper, k + 1.0, k);
    let f = m - 1.0;
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG2 + w * (LG4 + w * LG6));
    let t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
    let r = t2 + t1;
    k * LN2_HI - ((hfsq - (s * (hfsq + r) + k * LN2_LO)) - f)
}

/// Lanes where [`ln`] applies: `x` positive, normal and finite.
#[inline(always)]
#[must_use]
pub(crate) fn ln_valid(x: F2) -> M2 {
    x.ge(F2::splat(f64::MIN_POSITIVE)) & x.le(F2::splat(f64::MAX))
}

/// `π/2` split in two: the nearest `f64` and the rest.
const FRAC_PI_2_HI: f64 = std::f64::consts::FRAC_PI_2;
const FRAC_PI_2_LO: f64 = 6.12323399573676603587e-17;

/// `atan2(y, x)` in the first quadrant: `y ≥ 0`, `x ≥ 0`, not both zero; result in `[0, π/2]`.
///
/// fdlibm `s_atan.c` on `t = min/max ∈ [0, 1]` (reflected by `π/2 − ·` when
/// `y > x`), with its reduction `atan(t) = atan(c) + atan((t − c)/(1 + c·t))`
/// for `c = ½` and `1` folded into one division: `(2a − b)/(2b + a)` and
/// `(a − b)/(a + b)` for `a/b = t`, whose numerators are exact (Sterbenz).
#[inline(always)]
#[must_use]
pub(crate) fn atan2_first_quadrant(y: F2, x: F2) -> F2 {
    const AT: [f64; 11] = [
        3.33333333333329318027e-01,
        -1.99999999998764832476e-01,
        1.42857142725034663711e-01,
        -1.11111104054623557880e-01,
        9.09088713343650656196e-02,
        -7.69187620504482999495e-02,
        6.66107313738753120669e-02,
        -5.83357013379057348645e-02,
        4.97687799461593236017e-02,
        -3.65315727442169155270e-02,
        1.62858201153657823623e-02,
    ];
    // atan(½) and atan(1), high and low parts.
    const ATAN_HALF: (f64, f64) = (4.63647609000806093515e-01, 2.26987774529616870924e-17);
    const ATAN_ONE: (f64, f64) = (std::f64::consts::FRAC_PI_4, 3.06161699786838301793e-17);
    // fdlibm's interval ends for t: below 7/16 directly, below 11/16 about ½, else about 1.
    const DIRECT_BELOW: f64 = 0.4375;
    const ABOUT_HALF_BELOW: f64 = 0.6875;
    let steep = y.gt(x);
    let (a, b) = (F2::select(steep, x, y), F2::select(steep, y, x));
    let direct = a.lt(b * DIRECT_BELOW);
    let about_half = a.lt(b * ABOUT_HALF_BELOW);
    let num = F2::select(direct, a, F2::select(about_half, 2.0 * a - b, a - b));
    let den = F2::select(direct, b, F2::select(about_half, 2.0 * b + a, a + b));
    let t = num / den;
    let z = t * t;
    let w = z * z;
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    let zero = F2::splat(0.0);
    let hi = F2::select(direct, zero, F2::select(about_half, F2::splat(ATAN_HALF.0), F2::splat(ATAN_ONE.0)));
    let lo = F2::select(direct, zero, F2::select(about_half, F2::splat(ATAN_HALF.1), F2::splat(ATAN_ONE.1)));
    let angle = hi - ((t * (s1 + s2) - lo) - t);
    F2::select(steep, FRAC_PI_2_HI - (angle - FRAC_PI_2_LO), angle)
}

/// Largest `|x|` for [`sin_cos`]: one reduction by `π/2` keeps the kernel's argument within `π/4`.
pub(crate) const SIN_COS_LIMIT: f64 = 3.0 * std::f64::consts::FRAC_PI_4;

/// `(sin x, cos x)` for `|x| ≤` [`SIN_COS_LIMIT`] (see [`sin_cos_valid`]). fdlibm's
/// kernels on `[−π/4, π/4]` (degree 13 and 14), `|x| > π/4` through `π/2 − |x|`.
#[inline(always)]
#[must_use]
pub(crate) fn sin_cos(x: F2) -> (F2, F2) {
    const S1: f64 = -1.66666666666666324348e-01;
    const S2: f64 = 8.33333333332248946124e-03;
    const S3: f64 = -1.98412698298579493134e-04;
    const S4: f64 = 2.75573137070700676789e-06;
    const S5: f64 = -2.50507602534068634195e-08;
    const S6: f64 = 1.58969099521155010221e-10;
    const C1: f64 = 4.16666666666666019037e-02;
    const C2: f64 = -1.38888888888741095749e-03;
    const C3: f64 = 2.48015872894767294178e-05;
    const C4: f64 = -2.75573143513906633035e-07;
    const C5: f64 = 2.08757232129817482790e-09;
    const C6: f64 = -1.13596475577881948265e-11;
    let a = x.abs();
    let reflected = a.gt(F2::splat(std::f64::consts::FRAC_PI_4));
    // π/2 − a is exact for a ∈ [π/4, π] (Sterbenz); the low part then adds one rounding.
    let r = F2::select(reflected, (FRAC_PI_2_HI - a) + FRAC_PI_2_LO, a);
    let z = r * r;
    let w = z * z;
    let sin_poly = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let sin_r = r + z * r * (S1 + z * sin_poly);
    let cos_poly = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let half_z = 0.5 * z;
    let one_minus = 1.0 - half_z;
    let cos_r = one_minus + (((1.0 - one_minus) - half_z) + z * cos_poly);
    let sin_a = F2::select(reflected, cos_r, sin_r);
    let cos_a = F2::select(reflected, sin_r, cos_r);
    (F2::select(x.lt(F2::splat(0.0)), -sin_a, sin_a), cos_a)
}

/// Lanes where [`sin_cos`] applies: `|x| ≤` [`SIN_COS_LIMIT`] (NaN fails).
#[inline(always)]
#[must_use]
pub(crate) fn sin_cos_valid(x: F2) -> M2 {
    x.abs().le(F2::splat(SIN_COS_LIMIT))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic points in `[lo, hi]`, half of them log-spaced towards 0 when `lo = 0`.
    fn points(lo: f64, hi: f64, count: usize) -> Vec<f64> {
        let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
        (0..count)
            .map(|i| {
                seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
                let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
                if lo == 0.0 && i % 2 == 1 {
                    hi * (-40.0 * u).exp2()
                } else {
                    lo + (hi - lo) * u
                }
            })
            .collect()
    }

    /// Both lanes of `f` on pairs of `xs` against `want`, within `ulps` units in the last place of the result.
    fn check(name: &str, xs: &[f64], ulps: f64, f: impl Fn(F2) -> F2, want: impl Fn(f64) -> f64) {
        for pair in xs.chunks(2) {
            let (a, b) = (pair[0], *pair.get(1).unwrap_or(&pair[0]));
            let got = f(F2::new(a, b)).to_array();
            for (x, g) in [(a, got[0]), (b, got[1])] {
                let w = want(x);
                let tol = ulps * f64::EPSILON * w.abs().max(f64::MIN_POSITIVE);
                assert!((g - w).abs() <= tol, "{name}({x:e}) = {g:e}, want {w:e} (error {:e} ulp)", (g - w).abs() / (f64::EPSILON * w.abs()));
            }
        }
    }

    #[test]
    fn exp_is_within_one_ulp() {
        let xs = [points(-EXP_LIMIT, EXP_LIMIT, 20_000), points(-1.0, 1.0, 20_000), points(0.0, 1e-6, 2_000), vec![0.0, -0.0, 1.0, -1.0, EXP_LIMIT, -EXP_LIMIT]].concat();
        check("exp", &xs, 1.0, exp, f64::exp);
        assert_eq!(exp(F2::new(0.0, 1.0)).to_array()[0], 1.0);
        assert_eq!(exp_valid(F2::new(709.0, f64::NAN)).to_array(), [false, false]);
    }

    #[test]
    fn ln_is_within_one_ulp() {
        let xs = [points(0.5, 2.0, 20_000), points(1.0 - 1e-6, 1.0 + 1e-6, 4_000), vec![1.0, 2.0, f64::MIN_POSITIVE, f64::MAX, 1e-300, 1e300, std::f64::consts::SQRT_2]].concat();
        let spread: Vec<f64> = points(-1000.0, 1000.0, 20_000).into_iter().map(f64::exp2).collect();
        check("ln", &[xs, spread].concat(), 1.0, ln, f64::ln);
        assert_eq!(ln(F2::new(1.0, 1.0)).to_array(), [0.0, 0.0]);
        assert_eq!(ln_valid(F2::new(0.0, f64::INFINITY)).to_array(), [false, false]);
        assert_eq!(ln_valid(F2::new(5e-324, -1.0)).to_array(), [false, false]);
    }

    #[test]
    fn atan2_first_quadrant_is_within_one_ulp() {
        let ys = points(0.0, 1.0, 20_000);
        let xs = points(0.0, 1.0, 20_000);
        for (pair_y, pair_x) in ys.chunks(2).zip(xs.chunks(2)) {
            let got = atan2_first_quadrant(F2::new(pair_y[0], pair_y[1]), F2::new(pair_x[0], pair_x[1])).to_array();
            for i in 0..2 {
                let want = pair_y[i].atan2(pair_x[i]);
                assert!((got[i] - want).abs() <= f64::EPSILON * want, "atan2({:e}, {:e}) = {:e}, want {want:e}", pair_y[i], pair_x[i], got[i]);
            }
        }
        let edge = atan2_first_quadrant(F2::new(0.0, 1.0), F2::new(1.0, 0.0)).to_array();
        assert_eq!(edge, [0.0, std::f64::consts::FRAC_PI_2]);
        let equal = atan2_first_quadrant(F2::new(0.3, 1e-200), F2::new(0.3, 1e-200)).to_array();
        assert_eq!(equal, [std::f64::consts::FRAC_PI_4; 2]);
    }

    #[test]
    fn sin_cos_are_within_one_ulp() {
        let xs = [points(-SIN_COS_LIMIT, SIN_COS_LIMIT, 20_000), points(0.0, 1e-3, 4_000), vec![0.0, std::f64::consts::FRAC_PI_4, std::f64::consts::FRAC_PI_2, SIN_COS_LIMIT]].concat();
        check("sin", &xs, 1.0, |x| sin_cos(x).0, f64::sin);
        // cos near π/2 is small: accurate in absolute terms (1 ulp of 1), as the quaternion needs.
        for pair in xs.chunks(2) {
            let got = sin_cos(F2::new(pair[0], pair[1])).1.to_array();
            for (x, g) in pair.iter().zip(got) {
                let w = x.cos();
                assert!((g - w).abs() <= f64::EPSILON * w.abs().max(0.5), "cos({x:e}) = {g:e}, want {w:e}");
            }
        }
        assert_eq!(sin_cos(F2::splat(0.0)).0.to_array(), [0.0, 0.0]);
        assert_eq!(sin_cos(F2::splat(0.0)).1.to_array(), [1.0, 1.0]);
        assert_eq!(sin_cos_valid(F2::new(2.4, 2.35)).to_array(), [false, true]);
    }
}
