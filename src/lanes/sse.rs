//! SSE2 implementation. SSE and SSE2 are part of the x86-64 baseline, so
//! every CPU this code runs on has them: that is the safety argument of
//! each `unsafe` block below (the intrinsics are marked unsafe only
//! because they are target-feature functions).
use core::arch::x86_64::*;

pub type F = [__m128; 2];
pub type M = [__m128; 2];

#[inline(always)]
pub fn splat(v: f32) -> F {
    unsafe { [_mm_set1_ps(v); 2] }
}
#[inline(always)]
pub fn from_array(a: [f32; 8]) -> F {
    unsafe {
        [
            _mm_setr_ps(a[0], a[1], a[2], a[3]),
            _mm_setr_ps(a[4], a[5], a[6], a[7]),
        ]
    }
}
#[inline(always)]
pub fn to_array(f: F) -> [f32; 8] {
    let mut out = [0.0f32; 8];
    // SAFETY: `out` has room for 8 f32; unaligned stores.
    unsafe {
        _mm_storeu_ps(out.as_mut_ptr(), f[0]);
        _mm_storeu_ps(out.as_mut_ptr().add(4), f[1]);
    }
    out
}
#[inline(always)]
pub fn load(s: &[f32]) -> F {
    assert!(s.len() >= 8);
    // SAFETY: the slice holds at least 8 f32; unaligned loads.
    unsafe { [_mm_loadu_ps(s.as_ptr()), _mm_loadu_ps(s.as_ptr().add(4))] }
}
macro_rules! bin {
    ($name:ident, $op:ident) => {
        #[inline(always)]
        pub fn $name(a: F, b: F) -> F {
            unsafe { [$op(a[0], b[0]), $op(a[1], b[1])] }
        }
    };
}
bin!(add, _mm_add_ps);
bin!(sub, _mm_sub_ps);
bin!(mul, _mm_mul_ps);
bin!(div, _mm_div_ps);
/// The exact (IEEE) square root of each lane.
#[inline(always)]
pub fn sqrt(a: F) -> F {
    unsafe { [_mm_sqrt_ps(a[0]), _mm_sqrt_ps(a[1])] }
}
bin!(gt, _mm_cmpgt_ps);
bin!(le, _mm_cmple_ps);
bin!(ne, _mm_cmpneq_ps);
bin!(and, _mm_and_ps);
bin!(andnot, _mm_andnot_ps);
bin!(or, _mm_or_ps);
bin!(xor, _mm_xor_ps);
/// `maxps(a, 0)`: a where a > 0, else the second operand, +0 (NaN and −0
/// included), as [`super::max0`].
#[inline(always)]
pub fn max0(a: F) -> F {
    unsafe {
        let z = _mm_setzero_ps();
        [_mm_max_ps(a[0], z), _mm_max_ps(a[1], z)]
    }
}
/// `minps(a, 1)`: a where a < 1, else 1 (NaN included), as [`super::min1`].
#[inline(always)]
pub fn min1(a: F) -> F {
    unsafe {
        let one = _mm_set1_ps(1.0);
        [_mm_min_ps(a[0], one), _mm_min_ps(a[1], one)]
    }
}
/// Flips the sign bit, as scalar negation does.
#[inline(always)]
pub fn neg(a: F) -> F {
    xor(a, splat(-0.0))
}
#[inline(always)]
pub fn rsqrt(a: F) -> F {
    unsafe { [_mm_rsqrt_ps(a[0]), _mm_rsqrt_ps(a[1])] }
}
#[inline(always)]
pub fn rcp(a: F) -> F {
    unsafe { [_mm_rcp_ps(a[0]), _mm_rcp_ps(a[1])] }
}
/// The scalar estimates: the same instruction on one lane.
#[inline(always)]
pub fn rsqrt_estimate(x: f32) -> f32 {
    unsafe { _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(x))) }
}
#[inline(always)]
pub fn recip_estimate(x: f32) -> f32 {
    unsafe { _mm_cvtss_f32(_mm_rcp_ss(_mm_set_ss(x))) }
}
/// Lanes whose bits, as i32, lie strictly between `lo` and `hi`.
#[inline(always)]
pub fn bits_between(a: F, lo: i32, hi: i32) -> M {
    let f = |v: __m128| unsafe {
        let b = _mm_castps_si128(v);
        let m = _mm_and_si128(
            _mm_cmpgt_epi32(b, _mm_set1_epi32(lo)),
            _mm_cmplt_epi32(b, _mm_set1_epi32(hi)),
        );
        _mm_castsi128_ps(m)
    };
    [f(a[0]), f(a[1])]
}
#[inline(always)]
pub fn uniform(c: bool) -> M {
    unsafe { [_mm_castsi128_ps(_mm_set1_epi32(if c { -1 } else { 0 })); 2] }
}
/// Lanes i < n set.
#[inline(always)]
pub fn first(n: usize) -> M {
    // Eight words of a table whose first half is set: two loads.
    static HALF_SET: [i32; 16] = [-1, -1, -1, -1, -1, -1, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0];
    let n = n.min(8);
    // SAFETY: words 8 − n .. 16 − n of the table.
    unsafe {
        let p = HALF_SET.as_ptr().add(8 - n).cast::<f32>();
        [_mm_loadu_ps(p), _mm_loadu_ps(p.add(4))]
    }
}
#[inline(always)]
pub fn bits(m: M) -> u32 {
    unsafe { (_mm_movemask_ps(m[0]) | (_mm_movemask_ps(m[1]) << 4)) as u32 }
}
/// Masks are float registers here: no conversion.
#[inline(always)]
pub fn f_as_m(a: F) -> M {
    a
}
#[inline(always)]
pub fn m_as_f(a: M) -> F {
    a
}
/// Truncates r, g, b (each in 0..256) to integers and packs each lane
/// as r | g << 8 | b << 16.
#[inline(always)]
pub fn pack_rgb(r: F, g: F, b: F) -> [u32; 8] {
    let mut out = [0u32; 8];
    for h in 0..2 {
        // SAFETY: SSE2 (baseline); `out` has room for 8 u32.
        unsafe {
            let v = _mm_or_si128(
                _mm_cvttps_epi32(r[h]),
                _mm_or_si128(
                    _mm_slli_epi32(_mm_cvttps_epi32(g[h]), 8),
                    _mm_slli_epi32(_mm_cvttps_epi32(b[h]), 16),
                ),
            );
            _mm_storeu_si128(out.as_mut_ptr().add(4 * h).cast(), v);
        }
    }
    out
}
#[inline(always)]
pub fn exponent_field(a: F) -> F {
    let f = |v: __m128| unsafe { _mm_cvtepi32_ps(_mm_srli_epi32::<23>(_mm_castps_si128(v))) };
    [f(a[0]), f(a[1])]
}
#[inline(always)]
pub fn significand(a: F) -> F {
    let f = |v: __m128| unsafe {
        let b = _mm_and_si128(_mm_castps_si128(v), _mm_set1_epi32(0x007f_ffff));
        _mm_castsi128_ps(_mm_or_si128(b, _mm_set1_epi32(0x3f80_0000)))
    };
    [f(a[0]), f(a[1])]
}
#[inline(always)]
pub fn pow2_int(n: F) -> F {
    let f = |v: __m128| unsafe {
        let e = _mm_add_epi32(_mm_cvtps_epi32(v), _mm_set1_epi32(127));
        _mm_castsi128_ps(_mm_slli_epi32::<23>(e))
    };
    [f(n[0]), f(n[1])]
}
