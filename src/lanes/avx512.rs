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
/// Masked stores: lanes outside `m` are not accessed.
#[inline(always)]
pub fn store_depth_id(
    m: M,
    n: usize,
    z: F,
    id: u32,
    i0: usize,
    depth: &mut [f32],
    ids: &mut [u32],
) {
    // Every set lane is among the first n, inside both slices.
    let m = m & first(n);
    assert!(i0 + n <= depth.len() && i0 + n <= ids.len());
    // SAFETY: only lanes i < n are written, and i0 + n is in bounds.
    unsafe {
        _mm512_mask_storeu_ps(depth.as_mut_ptr().add(i0), m, z);
        _mm512_mask_storeu_epi32(
            ids.as_mut_ptr().add(i0).cast(),
            m,
            _mm512_set1_epi32(id as i32),
        );
    }
}
/// [`super::Backend::store_rgb_at`] with one gather and one scatter of
/// 32-bit words: each pixel's word is its 3 colour bytes and the byte
/// after them as it was before. Scatters write overlapping words in
/// lane order, so where the next pixel is also written its first byte
/// comes out right, and elsewhere that byte is unchanged.
#[inline(always)]
pub fn store_rgb_at(rgb8: [F; 3], at: F, n: usize, rgb: &mut [u8]) {
    let m = first(n);
    unsafe {
        let idx = _mm512_cvttps_epi32(at);
        let last = _mm512_mask_reduce_max_epi32(m, idx);
        // The word of the last pixel reaches one byte past it: that byte
        // must be inside `rgb` (and this band's) for the fast path.
        if n == 0 || 3 * last as usize + 4 > rgb.len() {
            let colours = pack_rgb(rgb8[0], rgb8[1], rgb8[2]);
            return super::store_rgb_at_lanes(&colours, &to_array(at), n, rgb);
        }
        let px = _mm512_or_si512(
            _mm512_cvttps_epi32(rgb8[0]),
            _mm512_or_si512(
                _mm512_slli_epi32::<8>(_mm512_cvttps_epi32(rgb8[1])),
                _mm512_slli_epi32::<16>(_mm512_cvttps_epi32(rgb8[2])),
            ),
        );
        let offsets = _mm512_mullo_epi32(idx, _mm512_set1_epi32(3));
        let base = rgb.as_mut_ptr();
        // SAFETY: lanes below n address bytes 3·at .. 3·at + 4 of `rgb`,
        // all at most 3·last + 4 ≤ rgb.len() (checked above).
        let old = _mm512_mask_i32gather_epi32::<1>(
            _mm512_setzero_si512(),
            m,
            offsets,
            base.cast_const().cast(),
        );
        let word = _mm512_ternarylogic_epi32::<0xCA>(_mm512_set1_epi32(0x00ff_ffff), px, old);
        _mm512_mask_i32scatter_epi32::<1>(base.cast(), m, offsets, word);
    }
}
/// a where a > 0, else +0: a zero-masked move.
#[inline(always)]
pub fn max0(a: F) -> F {
    unsafe { _mm512_maskz_mov_ps(gt(a, _mm512_setzero_ps()), a) }
}
