//! GLSL's float functions on lanes, for the interpreter: the ones no
//! instruction set has (sines, arc tangents, powers…) written once in the
//! basic lane operations, as `src/lanes/math.rs` writes `exp` and `ln`,
//! whose functions these build on. The polynomials and range reductions
//! are Cephes' single-precision ones (S. L. Moshier, *Methods and Programs
//! for Mathematical Functions*, 1989: `sinf`, `cosf`, `atanf`, `asinf`,
//! `acosf`, `sinhf`, `tanhf`, `exp2f`), whose coefficients these are.
//! Every step is one IEEE operation per lane (no fused multiply-add), so
//! every backend, the one-lane run of `explain` included, computes the
//! same bits.
//!
//! Accuracy, measured against f64 by the tests below: a few ulp for the
//! trigonometric functions where |x| ≤ 8192 (their argument reduction is
//! exact there; past it the result is finite but inexact), and for the
//! others where the result is a normal f32; pow is within a few ulp per
//! unit of |y·ln x| (it is e^(y·ln x)), or the repeated-squaring product of
//! [`F8::powi`] where y is an integer of magnitude below 2048.

// Cephes' digits, more than an f32 keeps.
#![allow(clippy::excessive_precision)]

use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, PI};

use crate::lanes::{Backend, F8, M8};

/// 2²³: adding and subtracting it rounds 0 ≤ t < 2²³ to an integer, ties
/// to even (every f32 from 2²³ on is one).
const ROUNDER: f32 = 8_388_608.0;

#[inline(always)]
fn k<B: Backend>(x: f32) -> F8<B> {
    F8::splat(x)
}

/// c₀·tⁿ⁻¹ + … + cₙ₋₁ by Horner's rule.
#[inline(always)]
fn poly<B: Backend>(t: F8<B>, c: &[f32]) -> F8<B> {
    let mut p = k(c[0]);
    for &ci in &c[1..] {
        p = p * t + k(ci);
    }
    p
}

/// |x|, +0 for ±0 (in comparisons and selects: AVX-512's masks keep one
/// bit per lane, so a float's bits cannot go through them).
#[inline(always)]
pub(crate) fn abs<B: Backend>(x: F8<B>) -> F8<B> {
    let zero = k::<B>(0.0);
    F8::select(x.ne(zero), F8::select(zero.gt(x), -x, x), zero)
}

/// Lanes where x < 0 (−0 and NaN not).
#[inline(always)]
fn negative<B: Backend>(x: F8<B>) -> M8<B> {
    k(0.0).gt(x)
}

/// y with its sign flipped where m.
#[inline(always)]
fn flip<B: Backend>(m: M8<B>, y: F8<B>) -> F8<B> {
    F8::select(m, -y, y)
}

#[inline(always)]
fn xor<B: Backend>(a: M8<B>, b: M8<B>) -> M8<B> {
    a.or(b).and_not(a.and(b))
}

/// The integer nearest each lane, ties to even.
#[inline(always)]
pub(crate) fn round<B: Backend>(x: F8<B>) -> F8<B> {
    let a = abs(x);
    let r = (a + k(ROUNDER)) - k(ROUNDER);
    let r = F8::select(k(ROUNDER).gt(a), r, a);
    // The sign of x (−0.3 gives −0).
    flip(negative(x), r)
}

/// Toward zero.
#[inline(always)]
pub(crate) fn trunc<B: Backend>(x: F8<B>) -> F8<B> {
    F8::select(negative(x), -(-x).floor(), x.floor())
}

/// sin or cos of x after Cephes' reduction by π/4.
#[inline(always)]
fn sin_cos<B: Backend>(x: F8<B>, cos: bool) -> F8<B> {
    const FOPI: f32 = 1.273_239_5; // 4/π
    const DP1: f32 = 0.785_156_25;
    const DP2: f32 = 2.418_756_484_985_351_562_5e-4;
    const DP3: f32 = 3.774_894_977_445_941_08e-8;
    let a = abs(x);
    let j = (a * k(FOPI)).floor();
    // j odd → j + 1.
    let odd = (j - k::<B>(2.0) * (j * k(0.5)).floor()).gt(k(0.5));
    let j = j + F8::select(odd, k(1.0), k(0.0));
    let j8 = j - k::<B>(8.0) * (j * k(0.125)).floor();
    let j4 = j8 - k::<B>(4.0) * (j8 * k(0.25)).floor();
    let swap = j4.gt(k(1.0));
    let high = j8.gt(k(3.0));
    let z = ((a - j * k(DP1)) - j * k(DP2)) - j * k(DP3);
    let zz = z * z;
    let s = poly(
        zz,
        &[-1.951_529_589_1e-4, 8.332_160_873_6e-3, -1.666_665_461_1e-1],
    ) * zz
        * z
        + z;
    let c = poly(
        zz,
        &[
            2.443_315_711_809_948e-5,
            -1.388_731_625_493_765e-3,
            4.166_664_568_298_827e-2,
        ],
    ) * zz
        * zz
        - k::<B>(0.5) * zz
        + k(1.0);
    if cos {
        let y = F8::select(swap, s, c);
        flip(xor(high, swap), y)
    } else {
        let y = F8::select(swap, c, s);
        flip(xor(high, negative(x)), y)
    }
}

#[inline(always)]
pub(crate) fn sin<B: Backend>(x: F8<B>) -> F8<B> {
    sin_cos(x, false)
}

#[inline(always)]
pub(crate) fn cos<B: Backend>(x: F8<B>) -> F8<B> {
    sin_cos(x, true)
}

#[inline(always)]
pub(crate) fn tan<B: Backend>(x: F8<B>) -> F8<B> {
    sin(x) / cos(x)
}

#[inline(always)]
pub(crate) fn atan<B: Backend>(x: F8<B>) -> F8<B> {
    const T3P8: f32 = 2.414_213_562_373_095;
    const TP8: f32 = 0.414_213_562_373_095;
    let a = abs(x);
    let big = a.gt(k(T3P8));
    let mid = a.gt(k(TP8));
    let r = F8::select(
        big,
        -(k::<B>(1.0) / a),
        F8::select(mid, (a - k(1.0)) / (a + k(1.0)), a),
    );
    let y0 = F8::select(big, k(FRAC_PI_2), F8::select(mid, k(FRAC_PI_4), k(0.0)));
    let z = r * r;
    let p = poly(
        z,
        &[
            8.053_744_495_38e-2,
            -1.387_768_560_32e-1,
            1.997_771_064_78e-1,
            -3.333_294_915_39e-1,
        ],
    ) * z
        * r
        + r;
    flip(negative(x), y0 + p)
}

/// atan(y / x) in the quadrant of (x, y), as Cephes' `atan2f`.
#[inline(always)]
pub(crate) fn atan2<B: Backend>(y: F8<B>, x: F8<B>) -> F8<B> {
    let zero = k::<B>(0.0);
    let x0 = !x.ne(zero);
    let y0 = !y.ne(zero);
    let xn = negative(x);
    let yn = negative(y);
    let w = F8::select(xn, F8::select(yn, k(-PI), k(PI)), zero);
    let general = w + atan(y / x);
    let on_y_axis = F8::select(
        y.gt(zero),
        k(FRAC_PI_2),
        F8::select(yn, k(-FRAC_PI_2), zero),
    );
    let on_x_axis = F8::select(xn, k(PI), zero);
    F8::select(x0, on_y_axis, F8::select(y0, on_x_axis, general))
}

#[inline(always)]
pub(crate) fn asin<B: Backend>(x: F8<B>) -> F8<B> {
    let a = abs(x);
    let big = a.gt(k(0.5));
    let z = F8::select(big, k::<B>(0.5) * (k::<B>(1.0) - a), a * a);
    let s = F8::select(big, z.sqrt(), a);
    let p = poly(
        z,
        &[
            4.216_319_904_8e-2,
            2.418_131_104_9e-2,
            4.547_002_599_8e-2,
            7.495_300_268_6e-2,
            1.666_675_242_2e-1,
        ],
    ) * z
        * s
        + s;
    let r = F8::select(big, k::<B>(FRAC_PI_2) - (p + p), p);
    let r = F8::select(a.gt(k(1.0)), k(f32::NAN), r);
    flip(negative(x), r)
}

#[inline(always)]
pub(crate) fn acos<B: Backend>(x: F8<B>) -> F8<B> {
    let lo = k(-0.5).gt(x);
    let hi = x.gt(k(0.5));
    let arg = F8::select(
        lo,
        (k::<B>(0.5) * (k::<B>(1.0) + x)).sqrt(),
        F8::select(hi, (k::<B>(0.5) * (k::<B>(1.0) - x)).sqrt(), x),
    );
    let s = asin(arg);
    F8::select(
        lo,
        k::<B>(PI) - k::<B>(2.0) * s,
        F8::select(hi, k::<B>(2.0) * s, k::<B>(FRAC_PI_2) - s),
    )
}

#[inline(always)]
pub(crate) fn sinh<B: Backend>(x: F8<B>) -> F8<B> {
    let a = abs(x);
    let e = a.exp();
    let big = k::<B>(0.5) * e - k::<B>(0.5) / e;
    let z = x * x;
    let small = poly(
        z,
        &[
            2.037_219_129_45e-4,
            8.330_283_762_39e-3,
            1.666_671_602_11e-1,
        ],
    ) * z
        * a
        + a;
    let r = F8::select(a.gt(k(1.0)), big, small);
    let r = F8::select(a.gt(k(89.0)), k(f32::INFINITY), r);
    flip(negative(x), r)
}

#[inline(always)]
pub(crate) fn cosh<B: Backend>(x: F8<B>) -> F8<B> {
    let a = abs(x);
    let e = a.exp();
    let r = k::<B>(0.5) * e + k::<B>(0.5) / e;
    F8::select(a.gt(k(89.0)), k(f32::INFINITY), r)
}

#[inline(always)]
pub(crate) fn tanh<B: Backend>(x: F8<B>) -> F8<B> {
    let a = abs(x);
    let e = (a + a).exp();
    let big = k::<B>(1.0) - k::<B>(2.0) / (e + k(1.0));
    let z = x * x;
    let small = poly(
        z,
        &[
            -5.704_988_727_45e-3,
            2.063_908_879_54e-2,
            -5.373_971_555_31e-2,
            1.333_144_220_36e-1,
            -3.333_328_194_22e-1,
        ],
    ) * z
        * a
        + a;
    let r = F8::select(a.gt(k(0.625)), big, small);
    flip(negative(x), r)
}

/// ln x, with ln 0 = −∞, ln ∞ = ∞ and NaN for x < 0 or NaN.
#[inline(always)]
pub(crate) fn log<B: Backend>(x: F8<B>) -> F8<B> {
    let ok = x.finite_positive();
    let inf = !x.ne(k(f32::INFINITY));
    let zero = !x.ne(k(0.0));
    let special = F8::select(
        inf,
        k(f32::INFINITY),
        F8::select(zero, k(f32::NEG_INFINITY), k(f32::NAN)),
    );
    F8::select(ok, F8::select(ok, x, k(1.0)).ln(), special)
}

#[inline(always)]
pub(crate) fn log2<B: Backend>(x: F8<B>) -> F8<B> {
    log(x) * k(std::f32::consts::LOG2_E)
}

/// 2^x, 0 below 2⁻¹²⁶ and for NaN (as [`F8::exp`]), +∞ from 128 on.
#[inline(always)]
pub(crate) fn exp2<B: Backend>(x: F8<B>) -> F8<B> {
    let x = x.max(k(-127.0)).min(k(128.0));
    let n = (x + k(0.5)).floor();
    let f = x - n;
    let p = poly(
        f,
        &[
            1.535_336_188_319_5e-4,
            1.339_887_440_266_574e-3,
            9.618_437_357_674_64e-3,
            5.550_332_471_162_809e-2,
            2.402_264_791_363_012e-1,
            6.931_472_028_550_421e-1,
        ],
    ) * f;
    (p + k(1.0)) * n.pow2_int()
}

/// x^y. Where y is an integer of magnitude below 2048, the product of
/// repeated squaring (the sequence [`F8::powi`] multiplies), its
/// reciprocal for y < 0; elsewhere e^(y·ln x), with 0^y = 0 for y > 0,
/// +∞ for y < 0, and NaN for x < 0.
#[inline(always)]
pub(crate) fn pow<B: Backend>(x: F8<B>, y: F8<B>) -> F8<B> {
    let zero = k::<B>(0.0);
    let ay = abs(y);
    let integer = (!ay.floor().ne(ay)).and(k(2048.0).gt(ay));
    // Repeated squaring over the bits of |y|, lane by lane.
    let mut base = x;
    let mut result = k::<B>(1.0);
    let mut e = F8::select(integer, ay, zero);
    for _ in 0..11 {
        let half = (e * k(0.5)).floor();
        let bit = (e - half - half).gt(k(0.5));
        result = F8::select(bit, result * base, result);
        base = base * base;
        e = half;
    }
    let powi = F8::select(negative(y), k::<B>(1.0) / result, result);
    let general = (y * log(x)).exp();
    let general = F8::select(
        !x.ne(zero),
        F8::select(negative(y), k(f32::INFINITY), zero),
        general,
    );
    let general = F8::select(negative(x), k(f32::NAN), general);
    F8::select(integer, powi, general)
}

#[inline(always)]
pub(crate) fn asinh<B: Backend>(x: F8<B>) -> F8<B> {
    let a = abs(x);
    let r = log(a + (a * a + k(1.0)).sqrt());
    flip(negative(x), r)
}

#[inline(always)]
pub(crate) fn acosh<B: Backend>(x: F8<B>) -> F8<B> {
    log(x + (x * x - k(1.0)).sqrt())
}

#[inline(always)]
pub(crate) fn atanh<B: Backend>(x: F8<B>) -> F8<B> {
    k::<B>(0.5) * log((k::<B>(1.0) + x) / (k::<B>(1.0) - x))
}

/// 1, −1 or x itself (±0, NaN).
#[inline(always)]
pub(crate) fn sign<B: Backend>(x: F8<B>) -> F8<B> {
    F8::select(x.gt(k(0.0)), k(1.0), F8::select(negative(x), k(-1.0), x))
}

/// clamp((x − e0)/(e1 − e0), 0, 1), then t²·(3 − 2t).
#[inline(always)]
pub(crate) fn smoothstep<B: Backend>(e0: F8<B>, e1: F8<B>, x: F8<B>) -> F8<B> {
    let t = ((x - e0) / (e1 - e0)).max(k(0.0)).min(k(1.0));
    t * t * (k::<B>(3.0) - k::<B>(2.0) * t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lanes::Scalar;

    fn one(f: impl Fn(F8<Scalar>) -> F8<Scalar>, x: f32) -> f32 {
        f(F8::splat(x)).get(0)
    }

    /// Values of |x| up to `hi`, of both signs.
    fn sweep(hi: f32, n: usize) -> Vec<f32> {
        let mut next = crate::lanes::xorshift(0x5eed_1234);
        (0..n)
            .map(|i| {
                let u = (next() >> 8) as f32 / (1u32 << 24) as f32;
                let x = u * hi;
                if i % 2 == 0 {
                    x
                } else {
                    -x
                }
            })
            .collect()
    }

    /// `got` against the exact `want`: within `ulps` ulp, or within `abs`
    /// where the value is near zero (where ulps mean little).
    fn close(got: f32, want: f64, ulps: f64, abs: f64) -> bool {
        (got as f64 - want).abs() <= abs || crate::lanes::ulps(got, want) <= ulps
    }

    #[test]
    fn trigonometric_functions_match_f64() {
        for x in sweep(8192.0, 20_000).into_iter().chain(sweep(7.0, 20_000)) {
            let xd = x as f64;
            assert!(
                close(one(sin, x), xd.sin(), 4.0, 1e-7),
                "sin({x}) = {}",
                one(sin, x)
            );
            assert!(
                close(one(cos, x), xd.cos(), 4.0, 1e-7),
                "cos({x}) = {}",
                one(cos, x)
            );
            let t = xd.tan();
            // tan′ = 1 + tan²: sin's and cos's errors grow near the poles.
            assert!(
                close(one(tan, x), t, 8.0, 4e-7 * (1.0 + t * t)),
                "tan({x}) = {}",
                one(tan, x)
            );
        }
        assert_eq!(one(sin, 0.0), 0.0);
        assert_eq!(one(cos, 0.0), 1.0);
        assert!(one(sin, f32::INFINITY).is_nan());
    }

    #[test]
    fn inverse_trigonometric_functions_match_f64() {
        for x in sweep(1.0, 20_000) {
            let xd = x as f64;
            assert!(
                close(one(asin, x), xd.asin(), 3.0, 1e-7),
                "asin({x}) = {}",
                one(asin, x)
            );
            assert!(
                close(one(acos, x), xd.acos(), 3.0, 1e-7),
                "acos({x}) = {}",
                one(acos, x)
            );
        }
        for x in sweep(1000.0, 20_000).into_iter().chain(sweep(3.0, 20_000)) {
            let xd = x as f64;
            assert!(
                close(one(atan, x), xd.atan(), 3.0, 1e-7),
                "atan({x}) = {}",
                one(atan, x)
            );
        }
        let ys = sweep(10.0, 3000);
        let xs = sweep(10.0, 3001);
        for (&y, &x) in ys.iter().zip(&xs[1..]) {
            let got = atan2(F8::<Scalar>::splat(y), F8::splat(x)).get(0);
            let want = (y as f64).atan2(x as f64);
            assert!(
                close(got, want, 4.0, 1e-6),
                "atan2({y}, {x}) = {got}, not {want}"
            );
        }
        assert!(one(asin, 1.5).is_nan());
        assert!(one(acos, -1.5).is_nan());
        assert_eq!(
            atan2(F8::<Scalar>::splat(1.0), F8::splat(0.0)).get(0),
            FRAC_PI_2
        );
        assert_eq!(atan2(F8::<Scalar>::splat(0.0), F8::splat(-1.0)).get(0), PI);
    }

    #[test]
    fn hyperbolic_functions_match_f64() {
        for x in sweep(20.0, 20_000).into_iter().chain(sweep(1.5, 20_000)) {
            let xd = x as f64;
            assert!(
                close(one(sinh, x), xd.sinh(), 4.0, 1e-7),
                "sinh({x}) = {}",
                one(sinh, x)
            );
            assert!(
                close(one(cosh, x), xd.cosh(), 4.0, 1e-7),
                "cosh({x}) = {}",
                one(cosh, x)
            );
            assert!(
                close(one(tanh, x), xd.tanh(), 4.0, 1e-7),
                "tanh({x}) = {}",
                one(tanh, x)
            );
            assert!(close(one(asinh, x), xd.asinh(), 8.0, 1e-6), "asinh({x})");
        }
        assert_eq!(one(tanh, 100.0), 1.0);
        assert_eq!(one(sinh, 100.0), f32::INFINITY);
    }

    #[test]
    fn exponentials_and_powers_match_f64() {
        for x in sweep(126.0, 20_000) {
            let want = (x as f64).exp2();
            assert!(
                close(one(exp2, x), want, 2.0, 0.0),
                "exp2({x}) = {}",
                one(exp2, x)
            );
        }
        for x in sweep(1e6, 10_000)
            .into_iter()
            .map(f32::abs)
            .filter(|&x| x > 0.0)
        {
            assert!(
                close(one(log2, x), (x as f64).log2(), 2.0, 1e-7),
                "log2({x})"
            );
        }
        assert_eq!(one(log, 0.0), f32::NEG_INFINITY);
        assert!(one(log, -1.0).is_nan());
        assert_eq!(one(exp2, 3.0), 8.0);
        let xs = sweep(4.0, 4000);
        let ys = sweep(12.0, 4001);
        for (&x, &y) in xs.iter().zip(&ys[1..]) {
            let x = x.abs();
            let got = pow(F8::<Scalar>::splat(x), F8::splat(y)).get(0);
            let want = (x as f64).powf(y as f64);
            // e^(y·ln x) carries the rounding of y·ln x: ~|y·ln x| ulp.
            let tol = 2.0 + 2.0 * (y as f64 * (x as f64).ln()).abs();
            assert!(
                close(got, want, tol, 1e-30),
                "pow({x}, {y}) = {got}, not {want}"
            );
        }
        for (x, n) in [
            (0.5f32, 5u32),
            (0.9, 100),
            (1.1, 37),
            (0.0, 3),
            (-2.0, 3),
            (3.0, 0),
        ] {
            let got = pow(F8::<Scalar>::splat(x), F8::splat(n as f32)).get(0);
            assert_eq!(
                got.to_bits(),
                F8::<Scalar>::splat(x).powi(n).get(0).to_bits(),
                "pow({x}, {n})"
            );
        }
        assert_eq!(pow(F8::<Scalar>::splat(2.0), F8::splat(-2.0)).get(0), 0.25);
        assert!(pow(F8::<Scalar>::splat(-2.0), F8::splat(0.5))
            .get(0)
            .is_nan());
        assert_eq!(pow(F8::<Scalar>::splat(0.0), F8::splat(0.5)).get(0), 0.0);
    }

    #[test]
    fn rounding_functions_are_the_library_ones() {
        for x in [
            0.5f32,
            1.5,
            2.5,
            -0.5,
            -1.5,
            -2.3,
            2.7,
            1e7 + 1.0,
            -0.3,
            8_388_609.0,
            0.0,
        ] {
            let r = one(round, x);
            assert_eq!(r, x.round_ties_even(), "round({x})");
            assert_eq!(
                r.is_sign_negative(),
                x.round_ties_even().is_sign_negative(),
                "round({x})"
            );
            assert_eq!(one(trunc, x), x.trunc(), "trunc({x})");
        }
        assert_eq!(one(abs, -0.0).to_bits(), 0);
        assert_eq!(one(sign, -3.0), -1.0);
    }

    /// The functions of backend `B`, lane by lane, bit for bit against the
    /// one-lane evaluation.
    #[inline(always)]
    fn same_bits<B: Backend>() {
        let xs = sweep(30.0, 4096);
        for chunk in xs.chunks(B::LANES) {
            let mut a = B::Floats::default();
            for (i, v) in a.as_mut().iter_mut().enumerate() {
                *v = chunk[i % chunk.len()];
            }
            let x = F8::<B>::from_array(a);
            let y = x * k(0.1);
            let lanes = [
                sin(x),
                cos(x),
                tan(x),
                atan(x),
                asin(y),
                acos(y),
                sinh(x),
                tanh(x),
                exp2(x),
                log2(x),
                pow(abs(y), x),
                atan2(x, y),
                round(x),
            ];
            for i in 0..B::LANES {
                let v = a.as_ref()[i];
                let s = F8::<Scalar>::splat(v);
                let t = s * k(0.1);
                let want = [
                    sin(s),
                    cos(s),
                    tan(s),
                    atan(s),
                    asin(t),
                    acos(t),
                    sinh(s),
                    tanh(s),
                    exp2(s),
                    log2(s),
                    pow(abs(t), s),
                    atan2(s, t),
                    round(s),
                ];
                for (n, (l, w)) in lanes.iter().zip(want).enumerate() {
                    // NaNs' signs and payloads follow the operand order the
                    // compiler chose; any NaN is the same value.
                    let (l, w) = (l.get(i), w.get(0));
                    let same = l.to_bits() == w.to_bits() || (l.is_nan() && w.is_nan());
                    assert!(same, "function {n} of {v}: {l} ≠ {w}");
                }
            }
        }
    }

    #[test]
    fn every_backend_computes_the_same_bits() {
        crate::lanes::on_every_backend!(same_bits);
    }
}
