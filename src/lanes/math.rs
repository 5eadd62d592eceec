//! The exponential and the logarithm in lane operations, for the models
//! whose formulas have them: Cook-Torrance's Beckmann distribution and
//! Ward's lobe (exp), Minnaert's powers (e^(k·ln N·L + (k − 1)·ln N·V)).
//!
//! No instruction set has these as instructions, so each is written here
//! once, in the basic lane operations: a range reduction on the float's
//! bits and a polynomial, after Cephes' `expf` and `logf` (S. L. Moshier,
//! *Methods and Programs for Mathematical Functions*, 1989), whose
//! coefficients these are. Every step is one IEEE operation per lane (no
//! fused multiply-add), so every backend — the one-lane [`super::Scalar`]
//! that `explain` runs included — computes the same bits, and the
//! renderer's pixels and vertices agree with `explain`.
//!
//! Accuracy, measured against f64 by the tests below: within 1 ulp of the
//! exact value where it is a normal f32. A power computed as e^(e·ln x)
//! is further from exact the larger |e·ln x|, as exp carries the rounding
//! of e·ln x into its result (a few ulp per unit of |e·ln x|). An 8-bit channel sees the difference from the
//! correctly rounded value only at a rounding boundary.

// The constants are written as their sources print them (Cephes' digits,
// ln 2's exact high part), more digits than an f32 keeps.
#![allow(clippy::excessive_precision)]

use super::{Backend, F8};

/// 1.5 · 2²³: adding and subtracting it rounds any |t| < 2²² to the
/// nearest integer (ties to even), in f32 arithmetic alone.
const ROUNDER: f32 = 12_582_912.0;

/// ln 2 in two parts (Cody and Waite): the first has few enough bits that
/// n · LN2_HI is exact for every |n| ≤ 128.
const LN2_HI: f32 = 0.693_359_375;
const LN2_LO: f32 = -2.121_944_4e-4;

impl<B: Backend> F8<B> {
    /// e^x per lane. 0 where e^x is below 2⁻¹²⁶ (x below about −87.3)
    /// or x is NaN; +∞ from x ≈ 88.38 on (f32's largest is e^88.72).
    #[inline(always)]
    pub fn exp(self) -> F8<B> {
        // The clamps keep n in −127..=128, where 2ⁿ is 0 or normal or +∞.
        let x = self.max(F8::splat(-88.0)).min(F8::splat(89.0));
        // x = n·ln 2 + r with n an integer and |r| ≤ ln 2 / 2.
        let n = (x * F8::splat(std::f32::consts::LOG2_E) + F8::splat(ROUNDER)) - F8::splat(ROUNDER);
        let r = (x - n * F8::splat(LN2_HI)) - n * F8::splat(LN2_LO);
        // e^r = 1 + r + r²·P(r), Cephes' expf polynomial.
        let p = poly(
            r,
            &[
                1.987_569_15e-4,
                1.398_199_95e-3,
                8.333_451_9e-3,
                4.166_579_6e-2,
                1.666_666_5e-1,
                5.000_000_1e-1,
            ],
        );
        let e_r = (p * r * r + r) + F8::splat(1.0);
        e_r * n.pow2_int()
    }

    /// ln x per lane, for finite x > 0 (subnormals included).
    #[inline(always)]
    pub fn ln(self) -> F8<B> {
        // Subnormals scaled into the normal range first: x · 2²⁴.
        let tiny = F8::splat(f32::MIN_POSITIVE).gt(self);
        let x = F8::select(tiny, self * F8::splat(16_777_216.0), self);
        let bias = F8::select(tiny, F8::splat(151.0), F8::splat(127.0));
        // x = 2^k · m with m in [1, 2); then m halved (k + 1) above √2, so
        // that f = m − 1 (exact) lies in [√½ − 1, √2 − 1].
        let m = x.significand();
        let high = m.gt(F8::splat(std::f32::consts::SQRT_2));
        let one = F8::splat(1.0);
        let f = F8::select(high, m * F8::splat(0.5), m) - one;
        let k = x.exponent_field() - bias + F8::select(high, one, F8::splat(0.0));
        // ln(1 + f) = f − f²/2 + f³·P(f), Cephes' logf polynomial.
        let z = f * f;
        let p = poly(
            f,
            &[
                7.037_683_6e-2,
                -1.151_461e-1,
                1.167_699_9e-1,
                -1.242_014_1e-1,
                1.424_932_3e-1,
                -1.666_805_8e-1,
                2.000_071_4e-1,
                -2.499_999_4e-1,
                3.333_333_1e-1,
            ],
        );
        let y = (p * f * z + k * F8::splat(LN2_LO)) - F8::splat(0.5) * z;
        (f + y) + k * F8::splat(LN2_HI)
    }
}

/// c₀·tⁿ⁻¹ + c₁·tⁿ⁻² + … + cₙ₋₁ by Horner's rule.
#[inline(always)]
fn poly<B: Backend>(t: F8<B>, c: &[f32]) -> F8<B> {
    let mut p = F8::splat(c[0]);
    for &ci in &c[1..] {
        p = p * t + F8::splat(ci);
    }
    p
}

#[cfg(test)]
mod tests {
    use super::super::{ulps, Scalar};
    use super::*;

    /// Deterministic values spread over the exponents `lo..hi` (powers of
    /// two), with random significands.
    fn spread(lo: i32, hi: i32, n: usize) -> Vec<f32> {
        let mut seed = 0x1234_5678u32;
        (0..n)
            .map(|i| {
                seed ^= seed << 13;
                seed ^= seed >> 17;
                seed ^= seed << 5;
                let e = lo + (i as i32 % (hi - lo));
                let significand = seed & 0x007f_ffff;
                if e > -127 {
                    f32::from_bits(((e + 127) as u32) << 23 | significand)
                } else {
                    // A subnormal: the significand shifted down.
                    f32::from_bits((significand >> (-126 - e).min(23)).max(1))
                }
            })
            .collect()
    }

    fn one(f: impl Fn(F8<Scalar>) -> F8<Scalar>, x: f32) -> f32 {
        f(F8::splat(x)).get(0)
    }

    #[test]
    fn exp_is_within_one_ulp() {
        let mut xs: Vec<f32> = (-87_000..=88_000).map(|i| i as f32 * 1e-3).collect();
        xs.extend(spread(-30, 6, 20_000).iter().flat_map(|&x| [x, -x]));
        for x in xs {
            let got = one(F8::exp, x);
            let want = (x as f64).exp();
            assert!(ulps(got, want) <= 1.0, "exp({x}) = {got}, not {want}");
        }
    }

    #[test]
    fn exp_at_its_limits() {
        assert_eq!(one(F8::exp, 0.0), 1.0);
        for x in [-88.0, -100.0, -1e30, f32::NEG_INFINITY, f32::NAN] {
            assert_eq!(one(F8::exp, x), 0.0, "exp({x})");
        }
        for x in [88.5, 89.0, 1e30, f32::INFINITY] {
            assert_eq!(one(F8::exp, x), f32::INFINITY, "exp({x})");
        }
        // Below 2⁻¹²⁶ the value may be flushed, never negative or NaN.
        let small = one(F8::exp, -87.5);
        assert!((0.0..f32::MIN_POSITIVE).contains(&small));
    }

    #[test]
    fn ln_is_within_one_ulp() {
        let mut xs = spread(-149, 128, 50_000);
        xs.extend((1..=20_000).map(|i| i as f32 * 1e-4));
        xs.extend([
            1.0,
            f32::MIN_POSITIVE,
            f32::MAX,
            f32::from_bits(1),
            std::f32::consts::SQRT_2,
        ]);
        for x in xs {
            let got = one(F8::ln, x);
            let want = (x as f64).ln();
            assert!(ulps(got, want) <= 1.0, "ln({x}) = {got}, not {want}");
        }
        assert_eq!(one(F8::ln, 1.0), 0.0);
    }

    #[test]
    fn floor_is_the_library_floor() {
        let xs = [
            0.0f32,
            -0.0,
            0.5,
            -0.5,
            1.0,
            2.999_999_8,
            -2.999_999_8,
            1e7,
            8_388_607.5,
            -8_388_607.5,
            1e30,
            -1e30,
            f32::MIN_POSITIVE,
            -f32::from_bits(1),
        ];
        for x in xs {
            assert_eq!(
                one(F8::floor, x).to_bits(),
                x.floor().to_bits(),
                "floor({x})"
            );
        }
    }

    /// exp, ln and floor of backend `B`, lane by lane, bit for bit
    /// against the one-lane evaluation.
    #[inline(always)]
    fn same_bits<B: Backend>() {
        let mut xs = spread(-149, 20, 4 * 1024);
        xs.extend((0..1024).map(|i| i as f32 * 0.01 - 5.0));
        xs.extend([0.0, f32::MIN_POSITIVE, f32::from_bits(1), -90.0, 90.0]);
        let signs = [1.0f32, -1.0];
        for chunk in xs.chunks(B::LANES) {
            for s in signs {
                let mut a = B::Floats::default();
                for (i, v) in a.as_mut().iter_mut().enumerate() {
                    *v = chunk[i % chunk.len()] * s;
                }
                let x = F8::<B>::from_array(a);
                let lanes = [x.exp(), x.max0().ln(), x.floor()];
                for i in 0..B::LANES {
                    let v = a.as_ref()[i];
                    let s = F8::<Scalar>::splat(v);
                    let want = [s.exp(), s.max0().ln(), s.floor()];
                    for (k, (l, w)) in lanes.iter().zip(want).enumerate() {
                        assert_eq!(
                            l.get(i).to_bits(),
                            w.get(0).to_bits(),
                            "function {k} of {v}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn every_backend_computes_the_same_bits() {
        super::super::on_every_backend!(same_bits);
    }
}
