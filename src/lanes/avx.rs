//! AVX/AVX2 implementation: one 256-bit register. These functions are
//! only ever called, inlined, from functions compiled with
//! `#[target_feature(enable = "avx2")]` that run after a run-time check
//! that the CPU has AVX2: that is the safety argument of each `unsafe`
//! block below.
use core::arch::x86_64::*;

/// [`super::store_block`] without branches on the lanes: masked stores
/// of depth and id, and the eight colours packed to 24 bytes, blended
/// into the pixels already there and written back as six 32-bit words.
#[inline(always)]
pub fn store_block(
    rgb8: [F; 3],
    z: F,
    win: M,
    n: usize,
    i0: usize,
    id: u32,
    out: super::BlockOut<'_>,
) {
    let whole =
        i0 + 8 <= out.depth.len() && i0 + 8 <= out.ids.len() && 3 * (i0 + 8) <= out.rgb.len();
    if !whole {
        // A block at the end of a buffer without padding.
        let colours = pack_rgb(rgb8[0], rgb8[1], rgb8[2]);
        return super::store_block_lanes(&colours, &to_array(z), bits(win), n, i0, id, out);
    }
    // SAFETY: the eight lanes' depth and id and the block's 24 colour
    // bytes lie inside the slices (checked above); masked-off lanes are
    // not accessed.
    unsafe {
        let m = _mm256_castps_si256(win);
        _mm256_maskstore_ps(out.depth.as_mut_ptr().add(i0), m, z);
        _mm256_maskstore_epi32(
            out.ids.as_mut_ptr().add(i0).cast(),
            m,
            _mm256_set1_epi32(id as i32),
        );
        let px = _mm256_or_si256(
            _mm256_cvttps_epi32(rgb8[0]),
            _mm256_or_si256(
                _mm256_slli_epi32::<8>(_mm256_cvttps_epi32(rgb8[1])),
                _mm256_slli_epi32::<16>(_mm256_cvttps_epi32(rgb8[2])),
            ),
        );
        // Drop every fourth byte in each half, then join the halves'
        // 12 bytes: pixel i's r, g, b at bytes 3i..3i+3.
        let shuf = _mm256_setr_epi8(
            0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1, 0, 1, 2, 4, 5, 6, 8, 9, 10, 12,
            13, 14, -1, -1, -1, -1,
        );
        let join = _mm256_setr_epi32(0, 1, 2, 4, 5, 6, 7, 7);
        // (No closure: it would not inherit the caller's target features.)
        let colours = _mm256_permutevar8x32_epi32(_mm256_shuffle_epi8(px, shuf), join);
        let bytes = _mm256_permutevar8x32_epi32(_mm256_shuffle_epi8(m, shuf), join);
        let six = _mm256_setr_epi32(-1, -1, -1, -1, -1, -1, 0, 0);
        let at = out.rgb.as_mut_ptr().add(3 * i0).cast::<i32>();
        let old = _mm256_maskload_epi32(at, six);
        _mm256_maskstore_epi32(at, six, _mm256_blendv_epi8(old, colours, bytes));
    }
}

pub type F = __m256;
pub type M = __m256;

#[inline(always)]
pub fn splat(v: f32) -> F {
    unsafe { _mm256_set1_ps(v) }
}
#[inline(always)]
pub fn from_array(a: [f32; 8]) -> F {
    unsafe { _mm256_loadu_ps(a.as_ptr()) }
}
#[inline(always)]
pub fn to_array(f: F) -> [f32; 8] {
    let mut out = [0.0f32; 8];
    unsafe { _mm256_storeu_ps(out.as_mut_ptr(), f) };
    out
}
#[inline(always)]
pub fn load(s: &[f32]) -> F {
    assert!(s.len() >= 8);
    unsafe { _mm256_loadu_ps(s.as_ptr()) }
}
macro_rules! bin {
    ($name:ident, $op:ident) => {
        #[inline(always)]
        pub fn $name(a: F, b: F) -> F {
            unsafe { $op(a, b) }
        }
    };
}
bin!(add, _mm256_add_ps);
bin!(sub, _mm256_sub_ps);
bin!(mul, _mm256_mul_ps);
bin!(div, _mm256_div_ps);
/// The exact (IEEE) square root of each lane.
#[inline(always)]
pub fn sqrt(a: F) -> F {
    unsafe { _mm256_sqrt_ps(a) }
}
bin!(and, _mm256_and_ps);
bin!(andnot, _mm256_andnot_ps);
bin!(or, _mm256_or_ps);
bin!(xor, _mm256_xor_ps);
#[inline(always)]
pub fn gt(a: F, b: F) -> M {
    unsafe { _mm256_cmp_ps::<_CMP_GT_OQ>(a, b) }
}
#[inline(always)]
pub fn le(a: F, b: F) -> M {
    unsafe { _mm256_cmp_ps::<_CMP_LE_OQ>(a, b) }
}
#[inline(always)]
pub fn ne(a: F, b: F) -> M {
    // Unordered: NaN ≠ anything, as in Rust.
    unsafe { _mm256_cmp_ps::<_CMP_NEQ_UQ>(a, b) }
}
#[inline(always)]
pub fn neg(a: F) -> F {
    xor(a, splat(-0.0))
}
#[inline(always)]
pub fn rsqrt(a: F) -> F {
    unsafe { _mm256_rsqrt_ps(a) }
}
#[inline(always)]
pub fn rcp(a: F) -> F {
    unsafe { _mm256_rcp_ps(a) }
}
#[inline(always)]
pub fn bits_between(a: F, lo: i32, hi: i32) -> M {
    unsafe {
        let b = _mm256_castps_si256(a);
        let m = _mm256_and_si256(
            _mm256_cmpgt_epi32(b, _mm256_set1_epi32(lo)),
            _mm256_cmpgt_epi32(_mm256_set1_epi32(hi), b),
        );
        _mm256_castsi256_ps(m)
    }
}
#[inline(always)]
pub fn uniform(c: bool) -> M {
    unsafe { _mm256_castsi256_ps(_mm256_set1_epi32(if c { -1 } else { 0 })) }
}
#[inline(always)]
pub fn first(n: usize) -> M {
    unsafe {
        let n = _mm256_set1_epi32(n.min(8) as i32);
        let idx = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
        _mm256_castsi256_ps(_mm256_cmpgt_epi32(n, idx))
    }
}
#[inline(always)]
pub fn bits(m: M) -> u32 {
    unsafe { _mm256_movemask_ps(m) as u32 }
}
#[inline(always)]
pub fn pack_rgb(r: F, g: F, b: F) -> [u32; 8] {
    let mut out = [0u32; 8];
    unsafe {
        let v = _mm256_or_si256(
            _mm256_cvttps_epi32(r),
            _mm256_or_si256(
                _mm256_slli_epi32::<8>(_mm256_cvttps_epi32(g)),
                _mm256_slli_epi32::<16>(_mm256_cvttps_epi32(b)),
            ),
        );
        _mm256_storeu_si256(out.as_mut_ptr().cast(), v);
    }
    out
}
#[inline(always)]
pub fn f_as_m(a: F) -> M {
    a
}
#[inline(always)]
pub fn m_as_f(a: M) -> F {
    a
}
