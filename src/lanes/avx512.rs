//! AVX-512 implementation: sixteen lanes in one 512-bit register, masks
//! in mask registers. These functions are only ever called, inlined,
//! from functions compiled with
//! `#[target_feature(enable = "avx2,avx512f,avx512vl,avx512bw,avx512dq")]`
//! that run after a run-time check that the CPU has those: that is the
//! safety argument of each `unsafe` block below.
use core::arch::x86_64::*;

pub type F = __m512;
pub type M = __mmask16;

#[inline(always)]
pub fn splat(v: f32) -> F {
    unsafe { _mm512_set1_ps(v) }
}
#[inline(always)]
pub fn from_array(a: [f32; 16]) -> F {
    unsafe { _mm512_loadu_ps(a.as_ptr()) }
}
#[inline(always)]
pub fn to_array(f: F) -> [f32; 16] {
    let mut out = [0.0f32; 16];
    unsafe { _mm512_storeu_ps(out.as_mut_ptr(), f) };
    out
}
#[inline(always)]
pub fn load(s: &[f32]) -> F {
    assert!(s.len() >= 16);
    unsafe { _mm512_loadu_ps(s.as_ptr()) }
}
#[inline(always)]
pub fn add(a: F, b: F) -> F {
    unsafe { _mm512_add_ps(a, b) }
}
#[inline(always)]
pub fn sub(a: F, b: F) -> F {
    unsafe { _mm512_sub_ps(a, b) }
}
#[inline(always)]
pub fn mul(a: F, b: F) -> F {
    unsafe { _mm512_mul_ps(a, b) }
}
#[inline(always)]
pub fn div(a: F, b: F) -> F {
    unsafe { _mm512_div_ps(a, b) }
}
/// The exact (IEEE) square root of each lane.
#[inline(always)]
pub fn sqrt(a: F) -> F {
    unsafe { _mm512_sqrt_ps(a) }
}
/// a > b, false where either is NaN (as `cmpltps` with swapped operands).
#[inline(always)]
pub fn gt(a: F, b: F) -> M {
    unsafe { _mm512_cmp_ps_mask::<_CMP_GT_OQ>(a, b) }
}
/// a ≤ b, false where either is NaN (as `cmpleps`).
#[inline(always)]
pub fn le(a: F, b: F) -> M {
    unsafe { _mm512_cmp_ps_mask::<_CMP_LE_OQ>(a, b) }
}
/// a ≠ b, true where either is NaN (as `cmpneqps`).
#[inline(always)]
pub fn ne(a: F, b: F) -> M {
    unsafe { _mm512_cmp_ps_mask::<_CMP_NEQ_UQ>(a, b) }
}
#[inline(always)]
pub fn and(a: M, b: M) -> M {
    a & b
}
#[inline(always)]
pub fn andnot(a: M, b: M) -> M {
    !a & b
}
#[inline(always)]
pub fn or(a: M, b: M) -> M {
    a | b
}
/// Flips the sign bit, as scalar negation does.
#[inline(always)]
pub fn neg(a: F) -> F {
    unsafe { _mm512_xor_ps(a, _mm512_set1_ps(-0.0)) }
}
/// The 256-bit `vrsqrtps` on each half: the same estimate as every other
/// backend (AVX-512's own `vrsqrt14ps` is a different one).
#[inline(always)]
pub fn rsqrt(a: F) -> F {
    unsafe {
        let lo = _mm256_rsqrt_ps(_mm512_castps512_ps256(a));
        let hi = _mm256_rsqrt_ps(_mm512_extractf32x8_ps::<1>(a));
        _mm512_insertf32x8::<1>(_mm512_castps256_ps512(lo), hi)
    }
}
/// The 256-bit `vrcpps` on each half (see [`rsqrt`]).
#[inline(always)]
pub fn rcp(a: F) -> F {
    unsafe {
        let lo = _mm256_rcp_ps(_mm512_castps512_ps256(a));
        let hi = _mm256_rcp_ps(_mm512_extractf32x8_ps::<1>(a));
        _mm512_insertf32x8::<1>(_mm512_castps256_ps512(lo), hi)
    }
}
/// Lanes whose bits, as i32, lie strictly between `lo` and `hi`.
#[inline(always)]
pub fn bits_between(a: F, lo: i32, hi: i32) -> M {
    unsafe {
        let b = _mm512_castps_si512(a);
        _mm512_cmpgt_epi32_mask(b, _mm512_set1_epi32(lo))
            & _mm512_cmplt_epi32_mask(b, _mm512_set1_epi32(hi))
    }
}
#[inline(always)]
pub fn uniform(c: bool) -> M {
    if c {
        0xffff
    } else {
        0
    }
}
/// Lanes i < n set.
#[inline(always)]
pub fn first(n: usize) -> M {
    ((1u32 << n.min(16)) - 1) as M
}
#[inline(always)]
pub fn bits(m: M) -> u32 {
    m as u32
}
#[inline(always)]
pub fn pack_rgb(r: F, g: F, b: F) -> [u32; 16] {
    let mut out = [0u32; 16];
    unsafe {
        let v = _mm512_or_si512(
            _mm512_cvttps_epi32(r),
            _mm512_or_si512(
                _mm512_slli_epi32::<8>(_mm512_cvttps_epi32(g)),
                _mm512_slli_epi32::<16>(_mm512_cvttps_epi32(b)),
            ),
        );
        _mm512_storeu_si512(out.as_mut_ptr().cast(), v);
    }
    out
}
/// Lanes with any bit set.
#[inline(always)]
pub fn f_as_m(a: F) -> M {
    unsafe {
        let b = _mm512_castps_si512(a);
        _mm512_test_epi32_mask(b, b)
    }
}
/// Set lanes as all bits set.
#[inline(always)]
pub fn m_as_f(a: M) -> F {
    unsafe { _mm512_castsi512_ps(_mm512_movm_epi32(a)) }
}
#[inline(always)]
pub fn select(m: M, a: F, b: F) -> F {
    unsafe { _mm512_mask_blend_ps(m, b, a) }
}
#[inline(always)]
pub fn compress(m: M, x: F) -> F {
    unsafe { _mm512_maskz_compress_ps(m, x) }
}
#[inline(always)]
pub fn expand(q: F, m: M, x: F) -> F {
    unsafe { _mm512_mask_expand_ps(q, m, x) }
}
/// A masked store: lanes outside `m` are not accessed.
#[inline(always)]
pub fn store_depth(m: M, n: usize, z: F, i0: usize, depth: &mut [f32]) {
    // Every set lane is among the first n, inside the slice.
    let m = m & first(n);
    assert!(i0 + n <= depth.len());
    // SAFETY: only lanes i < n are written, and i0 + n is in bounds.
    unsafe { _mm512_mask_storeu_ps(depth.as_mut_ptr().add(i0), m, z) }
}
/// [`super::Backend::store_colours_at`] with one masked scatter of the
/// packed words.
#[inline(always)]
pub fn store_colours_at(rgb8: [F; 3], at: F, n: usize, colours: &mut [u32]) {
    if n == 0 {
        return;
    }
    let m = first(n);
    unsafe {
        let idx = _mm512_cvttps_epi32(at);
        // The indices increase: the first lane is the lowest, lane n − 1
        // the highest.
        let lo = _mm_cvtsi128_si32(_mm512_castsi512_si128(idx)) as usize;
        let hi = _mm_cvtsi128_si32(_mm512_castsi512_si128(_mm512_permutexvar_epi32(
            _mm512_set1_epi32(n as i32 - 1),
            idx,
        ))) as usize;
        if hi >= colours.len() {
            let packed = pack_rgb(rgb8[0], rgb8[1], rgb8[2]);
            return super::store_colours_at_lanes(&packed, &to_array(at), n, colours);
        }
        let px = _mm512_or_si512(
            _mm512_cvttps_epi32(rgb8[0]),
            _mm512_or_si512(
                _mm512_slli_epi32::<8>(_mm512_cvttps_epi32(rgb8[1])),
                _mm512_slli_epi32::<16>(_mm512_cvttps_epi32(rgb8[2])),
            ),
        );
        if hi - lo == n - 1 {
            // One run of consecutive pixels (inside a long span): a plain
            // masked store. SAFETY: words lo..=hi < colours.len() (checked
            // above); the lanes past n are masked off.
            _mm512_mask_storeu_epi32(colours.as_mut_ptr().add(lo).cast(), m, px);
        } else {
            // SAFETY: lanes below n address words ≤ hi < colours.len()
            // (checked above); the others are masked off.
            _mm512_mask_i32scatter_epi32::<4>(colours.as_mut_ptr().cast(), m, idx, px);
        }
    }
}
/// [`super::Backend::resolve`] sixteen pixels at a time: the packed
/// colours where the depth is above 0 (zero elsewhere), every fourth byte
/// dropped, 48 bytes stored.
#[inline(always)]
pub fn resolve(depth: &[f32], colours: &[u32], rgb: &mut [u8]) {
    let pixels = rgb.len() / 3;
    assert!(depth.len() >= pixels && colours.len() >= pixels);
    let blocks = pixels / 16;
    // SAFETY: block k reads pixels 16k..16k + 16 ≤ `pixels` of `depth` and
    // `colours` and writes bytes 48k..48k + 48 ≤ rgb.len() (the masked
    // store's twelve words).
    unsafe {
        // Drop every fourth byte in each 128-bit lane (12 bytes each), then
        // join the four lanes' 12 bytes.
        let shuf = _mm512_broadcast_i32x4(_mm_setr_epi8(
            0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1,
        ));
        let join = _mm512_setr_epi32(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, 15, 15, 15, 15);
        for k in 0..blocks {
            let i = 16 * k;
            let d = _mm512_loadu_ps(depth.as_ptr().add(i));
            let drawn = _mm512_cmp_ps_mask::<_CMP_GT_OQ>(d, _mm512_setzero_ps());
            let c = _mm512_maskz_loadu_epi32(drawn, colours.as_ptr().add(i).cast());
            let bytes = _mm512_permutexvar_epi32(join, _mm512_shuffle_epi8(c, shuf));
            _mm512_mask_storeu_epi32(rgb.as_mut_ptr().add(3 * i).cast(), 0x0fff, bytes);
        }
    }
    let done = 16 * blocks;
    super::resolve_lanes(&depth[done..], &colours[done..], &mut rgb[3 * done..]);
}
/// `vmaxps(a, 0)`: a where a > 0, else the second operand, +0 (NaN and −0
/// included), as [`super::max0`].
#[inline(always)]
pub fn max0(a: F) -> F {
    unsafe { _mm512_max_ps(a, _mm512_setzero_ps()) }
}
/// `vminps(a, 1)`: a where a < 1, else 1 (NaN included), as [`super::min1`].
#[inline(always)]
pub fn min1(a: F) -> F {
    unsafe { _mm512_min_ps(a, _mm512_set1_ps(1.0)) }
}
#[inline(always)]
pub fn floor(a: F) -> F {
    unsafe { _mm512_roundscale_ps::<{ _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC }>(a) }
}
#[inline(always)]
pub fn exponent_field(a: F) -> F {
    unsafe { _mm512_cvtepi32_ps(_mm512_srli_epi32::<23>(_mm512_castps_si512(a))) }
}
#[inline(always)]
pub fn significand(a: F) -> F {
    unsafe {
        let b = _mm512_and_si512(_mm512_castps_si512(a), _mm512_set1_epi32(0x007f_ffff));
        _mm512_castsi512_ps(_mm512_or_si512(b, _mm512_set1_epi32(0x3f80_0000)))
    }
}
#[inline(always)]
pub fn pow2_int(n: F) -> F {
    unsafe {
        let e = _mm512_add_epi32(_mm512_cvtps_epi32(n), _mm512_set1_epi32(127));
        _mm512_castsi512_ps(_mm512_slli_epi32::<23>(e))
    }
}
