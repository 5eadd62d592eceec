//! Lane values for the per-pixel stages ([`F8`], [`M8`], [`V8`]), generic
//! over a [`Backend`], one file per instruction set:
//! - [`Avx512Wide`] (`avx512.rs`): sixteen lanes in a 512-bit register with
//!   mask registers, compress and expand, on CPUs with AVX-512;
//! - [`Avx`] (`avx.rs`): eight lanes in one 256-bit register, on CPUs with
//!   AVX2 (and the scan converter's lanes on AVX-512 CPUs);
//! - [`Sse`] (`sse.rs`): two 128-bit registers, every x86-64;
//! - [`Portable`] (`portable.rs`): arrays and lane loops, other architectures.
//!
//! Which one runs is decided at run time: a [`Cpu`] is the proof that this
//! CPU has an instruction set, and [`Cpu::run`] is the one place code
//! compiled for one is entered (`cpu.rs`). The trait and the macro that
//! implements it for each backend are in `backend.rs`.
//!
//! Every operation is the same IEEE operation per lane as its scalar
//! counterpart (no fused multiply-add), so a lane holds bit for bit what the
//! scalar code computes for that pixel. The scalar helpers [`max0`], [`min1`],
//! [`rsqrt`] and [`recip`] are the one definition both use.

use glam::Vec3;

/// The distance in ulp between `got` and the exact value `want` (the ulp
/// of `want` rounded to f32): the accuracy tests' measure.
#[cfg(test)]
pub(crate) fn ulps(got: f32, want: f64) -> f64 {
    let w = want as f32;
    let ulp = (f32::from_bits(w.abs().to_bits() + 1) - w.abs()) as f64;
    (got as f64 - want).abs() / ulp
}

/// A deterministic xorshift generator of varied `u32`s from `seed` (not
/// zero): the tests' source of inputs.
#[cfg(test)]
pub(crate) fn xorshift(mut seed: u32) -> impl FnMut() -> u32 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        seed
    }
}

/// The most lanes any backend has: the padding the scan converter needs
/// past a band's depth buffer.
pub const MAX_LANES: usize = 16;

/// max(x, 0) with NaN → 0 and −0 → 0, the same in scalar and lane code.
#[inline(always)]
pub fn max0(x: f32) -> f32 {
    if x > 0.0 {
        x
    } else {
        0.0
    }
}

/// min(x, 1): x when x < 1, else 1, the same in scalar and lane code.
#[inline(always)]
pub fn min1(x: f32) -> f32 {
    if x < 1.0 {
        x
    } else {
        1.0
    }
}

/// clamp(x, 0, 1) as `min1(max0(x))`.
#[inline(always)]
pub fn clamp01(x: f32) -> f32 {
    min1(max0(x))
}

/// 1/√x: the CPU's reciprocal-square-root estimate refined by one
/// Newton-Raphson step, y·(1.5 − (x/2)·y·y) — within a few ulp of the exact
/// value, and the same bits as [`F8::rsqrt`] gives for that lane.
/// 0 gives NaN (callers test the result).
#[inline(always)]
pub fn rsqrt(x: f32) -> f32 {
    let y = native::rsqrt_estimate(x);
    let h = 0.5 * x;
    y * (1.5 - h * y * y)
}

/// 1/x: the CPU's reciprocal estimate refined by one Newton-Raphson step,
/// y·(2 − x·y) — the same bits as [`F8::recip`] gives for that lane.
#[inline(always)]
pub fn recip(x: f32) -> f32 {
    let y = native::recip_estimate(x);
    y * (2.0 - x * y)
}

/// v / |v| with [`rsqrt`], or zero where that is not finite and positive
/// (as glam's `normalize_or_zero` decides) — the same bits as
/// [`V8::normalize_or_zero`] gives for that lane.
#[inline(always)]
pub fn normalize_or_zero(v: Vec3) -> Vec3 {
    let r = rsqrt(v.dot(v));
    let b = r.to_bits() as i32;
    if b > 0 && b < 0x7f80_0000 {
        v * r
    } else {
        Vec3::ZERO
    }
}

/// Runs the generic test function `$f::<B>()` on each backend `B` this
/// CPU can run: the portable and native ones, then AVX2 and AVX-512 (each
/// inside a function compiled for it) where the CPU has them.
#[cfg(test)]
macro_rules! on_every_backend {
    ($f:ident) => {{
        $f::<$crate::lanes::Native>();
        $f::<$crate::lanes::Portable>();
        #[cfg(target_arch = "x86_64")]
        {
            use $crate::lanes::{Avx, Avx512Wide, Cpu, InstructionSet};
            #[target_feature(enable = "avx2")]
            unsafe fn on_avx() {
                $f::<Avx>();
            }
            #[target_feature(enable = "avx2,avx512f,avx512vl,avx512bw,avx512dq")]
            unsafe fn on_avx512() {
                $f::<Avx>();
                $f::<Avx512Wide>();
            }
            let isa = Cpu::detect().isa();
            if isa >= InstructionSet::Avx2 {
                // SAFETY: the CPU has AVX2.
                unsafe { on_avx() };
            }
            if isa >= InstructionSet::Avx512 {
                // SAFETY: the CPU has AVX-512 F/VL/BW/DQ.
                unsafe { on_avx512() };
            }
        }
    }};
}
#[cfg(test)]
pub(crate) use on_every_backend;

mod backend;
mod cpu;
mod math;
mod values;

#[cfg(target_arch = "x86_64")]
mod avx;
#[cfg(target_arch = "x86_64")]
mod avx512;
// The portable backend is the native one elsewhere; on x86-64 only the
// tests run it.
#[cfg_attr(target_arch = "x86_64", allow(dead_code))]
mod portable;
mod scalar;
#[cfg(target_arch = "x86_64")]
mod sse;

#[cfg_attr(target_arch = "x86_64", allow(unused_imports))]
pub use backend::Portable;
use backend::{resolve_lanes, store_block_lanes, store_colours_at_lanes};
#[cfg(target_arch = "x86_64")]
pub use backend::{Avx, Avx512Wide, Sse};
pub use backend::{Backend, BlockOut, Scalar};
pub(crate) use cpu::OnLanes;
pub use cpu::{Cpu, InstructionSet};
pub use values::{store_block, F8, M8, V8};

/// The backend every CPU of this architecture has (what the scalar
/// estimates use).
#[cfg(target_arch = "x86_64")]
pub type Native = Sse;
/// The backend every CPU of this architecture has.
#[cfg(not(target_arch = "x86_64"))]
pub type Native = Portable;

#[cfg(not(target_arch = "x86_64"))]
use portable as native;
#[cfg(target_arch = "x86_64")]
use sse as native;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn powi_matches_repeated_products() {
        let x: F8 = F8::ramp(0.5);
        for n in [
            0u32, 1, 2, 3, 10, 15, 16, 100, 127, 128, 1000, 1023, 1024, 5000,
        ] {
            let p = x.powi(n);
            for i in 0..Native::LANES {
                let want = crate::lighting::specular_power(x.get(i), n as i32);
                assert_eq!(p.get(i).to_bits(), want.to_bits(), "n = {n}, lane {i}");
            }
        }
    }

    /// compress, expand, from_bits and the stores on backend `B`, against
    /// plain array code.
    #[inline(always)]
    fn gather_ops<B: Backend>() {
        let n = B::LANES;
        let x = F8::<B>::ramp(10.0);
        let q = F8::<B>::ramp(-100.0);
        let mut seed = 0x2545_f491u32;
        for _ in 0..200 {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            let bits = seed & ((1u64 << n) - 1) as u32;
            let m = M8::<B>::from_bits(bits);
            assert_eq!(m.bits(), bits);
            assert_eq!(m.count(), bits.count_ones() as usize);
            // compress: the set lanes of x, in order, then zeros.
            let c = x.compress(m).to_array();
            let want: Vec<f32> = (0..n)
                .filter(|i| bits >> i & 1 == 1)
                .map(|i| 10.0 + i as f32)
                .collect();
            assert_eq!(&c.as_ref()[..want.len()], &want[..]);
            assert!(c.as_ref()[want.len()..].iter().all(|&v| v == 0.0));
            // expand: q's set lanes take x's lowest lanes in order.
            let e = q.expand(m, x).to_array();
            let mut k = 0;
            for i in 0..n {
                if bits >> i & 1 == 1 {
                    assert_eq!(e.as_ref()[i], 10.0 + k as f32);
                    k += 1;
                } else {
                    assert_eq!(e.as_ref()[i], -100.0 + i as f32);
                }
            }
            // store_depth: only the set lanes among the first `len`.
            let len = (seed as usize >> 20) % (n + 1);
            let mut depth = vec![-1.0f32; n + 3];
            x.store_depth(m.and(M8::first(len)), len, 3, &mut depth);
            for i in 0..n {
                let set = i < len && bits >> i & 1 == 1;
                assert_eq!(depth[3 + i], if set { 10.0 + i as f32 } else { -1.0 });
            }
            // store_colours_at: pixels at increasing indices, some adjacent;
            // every other pixel's word is untouched.
            let mut at = B::Floats::default();
            let mut p = 0.0;
            for (i, v) in at.as_mut().iter_mut().enumerate() {
                p += 1.0 + (bits >> i & 1) as f32;
                *v = p;
            }
            let at = F8::<B>::from_array(at);
            for size in [p as usize + 1, p as usize + 2, p as usize + 5] {
                let mut colours = vec![0xAAAA_AAAAu32; size];
                let r = F8::<B>::ramp(1.5);
                let g = F8::<B>::ramp(100.25);
                let b = F8::<B>::splat(255.75);
                F8::store_colours_at([r, g, b], at, len, &mut colours);
                let mut want = vec![0xAAAA_AAAAu32; size];
                let at = at.to_array();
                for i in 0..len {
                    let o = at.as_ref()[i] as usize;
                    want[o] = u32::from_le_bytes([1 + i as u8, 100 + i as u8, 255, 0]);
                }
                assert_eq!(colours, want, "bits {bits:b}, {len} pixels, {size} words");
            }
        }
    }

    #[test]
    fn gather_operations_on_every_backend() {
        on_every_backend!(gather_ops);
    }

    /// max0, min1, clamp01 and select on backend `B`, bit for bit against
    /// the scalar helpers, on the values where instructions differ: NaN,
    /// ±0, ±∞, the clamp bounds and their neighbours, subnormals.
    #[inline(always)]
    fn clamp_ops<B: Backend>() {
        let special = [
            f32::NAN,
            -f32::NAN,
            0.0,
            -0.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
            1.0,
            -1.0,
            f32::from_bits(1.0f32.to_bits() - 1),
            f32::from_bits(1.0f32.to_bits() + 1),
            f32::from_bits(1),
            -f32::from_bits(1),
            f32::MIN_POSITIVE,
            0.5,
            -0.5,
            f32::MAX,
            3.0,
            -7.25,
        ];
        for chunk in special.chunks(2) {
            let mut a = B::Floats::default();
            for (i, v) in a.as_mut().iter_mut().enumerate() {
                *v = chunk[i % chunk.len()] * if i >= B::LANES / 2 { 1.0 } else { -1.0 };
            }
            let x = F8::<B>::from_array(a);
            let (m0, m1, c) = (x.max0(), x.min1(), x.clamp01());
            let sel = F8::select(x.gt(F8::splat(0.0)), F8::splat(2.0), x);
            for i in 0..B::LANES {
                let v = a.as_ref()[i];
                assert_eq!(m0.get(i).to_bits(), max0(v).to_bits(), "max0({v})");
                assert_eq!(m1.get(i).to_bits(), min1(v).to_bits(), "min1({v})");
                assert_eq!(c.get(i).to_bits(), clamp01(v).to_bits(), "clamp01({v})");
                let want = if v > 0.0 { 2.0 } else { v };
                assert_eq!(sel.get(i).to_bits(), want.to_bits(), "select at {v}");
            }
        }
    }

    #[test]
    fn clamps_and_selects_match_the_scalar_helpers_on_every_backend() {
        on_every_backend!(clamp_ops);
        clamp_ops::<Scalar>();
    }

    /// resolve on backend `B` against the definition: each pixel's packed
    /// colour's three bytes where its depth is above 0, black elsewhere;
    /// bytes past the pixels untouched.
    #[inline(always)]
    fn resolve_op<B: Backend>() {
        let mut next = super::xorshift(0x9e37_79b9);
        for pixels in [0usize, 1, 3, 7, 8, 9, 15, 16, 17, 33, 100, 1283] {
            let depth: Vec<f32> = (0..pixels + 16)
                .map(|_| match next() % 4 {
                    0 => 0.0,
                    1 => -0.5,
                    2 => f32::NAN,
                    _ => (next() % 1000) as f32 * 1e-3 + 1e-6,
                })
                .collect();
            let colours: Vec<u32> = (0..pixels + 16).map(|_| next() & 0x00ff_ffff).collect();
            let mut rgb = vec![0xAAu8; 3 * pixels + 5];
            B::resolve(&depth, &colours, &mut rgb[..3 * pixels]);
            for i in 0..pixels {
                let want = if depth[i] > 0.0 { colours[i] } else { 0 };
                assert_eq!(
                    rgb[3 * i..3 * i + 3],
                    want.to_le_bytes()[..3],
                    "pixel {i} of {pixels}"
                );
            }
            assert!(rgb[3 * pixels..].iter().all(|&b| b == 0xAA));
        }
    }

    #[test]
    fn resolve_matches_its_definition_on_every_backend() {
        on_every_backend!(resolve_op);
        resolve_op::<Scalar>();
    }

    #[test]
    fn normalize_matches_glam() {
        let v: V8 = V8 {
            x: F8::ramp(-3.0),
            y: F8::splat(0.25),
            z: F8::ramp(1.0),
        };
        let n = v.normalize_or_zero();
        for i in 0..Native::LANES {
            assert_eq!(n.lane(i), normalize_or_zero(v.lane(i)));
            assert!((n.lane(i) - v.lane(i).normalize()).length() < 1e-6);
        }
        let z: V8 = V8::splat(Vec3::ZERO).normalize_or_zero();
        assert_eq!(z.lane(0), Vec3::ZERO);
    }
}
