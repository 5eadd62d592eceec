//! AVX/AVX2 implementation: one 256-bit register. These functions are
//! only ever called, inlined, from functions compiled with
//! `#[target_feature(enable = "avx2")]` that run after a run-time check
//! that the CPU has AVX2: that is the safety argument of each `unsafe`
//! block below.
use core::arch::x86_64::*;

/// [`super::store_block`] without branches on the lanes: the block's old
/// depth and colours blended with the new ones where `win` is set, and all
/// eight lanes stored. (Not `vmaskmovps`: masked stores are microcoded on
/// some CPUs, AMD's among them, and a load that overlaps one waits for it
/// instead of taking its data, so the next block's depth test stalls. A
/// band belongs to one thread, so writing back the unchanged lanes is safe.)
#[inline(always)]
pub fn store_block(rgb8: [F; 3], z: F, win: M, n: usize, i0: usize, out: super::BlockOut<'_>) {
    let whole = i0 + 8 <= out.depth.len() && i0 + 8 <= out.colours.len();
    if !whole {
        // A block at the end of a buffer without padding.
        let packed = pack_rgb(rgb8[0], rgb8[1], rgb8[2]);
        return super::store_block_lanes(&packed, &to_array(z), bits(win), n, i0, out);
    }
    // SAFETY: the eight lanes' depth and colour lie inside the slices
    // (checked above).
    unsafe {
        let depth = out.depth.as_mut_ptr().add(i0);
        _mm256_storeu_ps(
            depth,
            _mm256_blendv_ps(_mm256_loadu_ps(opaque(depth)), z, win),
        );
        let px = _mm256_or_si256(
            _mm256_cvttps_epi32(rgb8[0]),
            _mm256_or_si256(
                _mm256_slli_epi32::<8>(_mm256_cvttps_epi32(rgb8[1])),
                _mm256_slli_epi32::<16>(_mm256_cvttps_epi32(rgb8[2])),
            ),
        );
        let colours = out.colours.as_mut_ptr().add(i0).cast::<f32>();
        let old = _mm256_loadu_ps(opaque(colours));
        _mm256_storeu_ps(colours, _mm256_blendv_ps(old, _mm256_castsi256_ps(px), win));
    }
}

/// `p` unchanged, but hidden from the optimiser: its address goes through
/// an empty `asm!` block (no instructions, no memory touched) and comes
/// back with `p`'s provenance. A block read through it and written back
/// blended through `p` stays a load, a blend and a store; LLVM would
/// otherwise see one address and fold the three into the masked store they
/// replace.
#[inline(always)]
fn opaque<T>(p: *mut T) -> *const T {
    let mut addr = p.addr();
    // SAFETY: the block is empty; it only claims to read and write `addr`.
    unsafe {
        core::arch::asm!("/* {0} */", inout(reg) addr, options(pure, nomem, nostack, preserves_flags));
    }
    p.with_addr(addr)
}

/// [`super::Backend::resolve`] eight pixels at a time: the packed colours
/// where the depth is above 0 (zero elsewhere), every fourth byte dropped,
/// 24 bytes kept. Each block is stored as a whole register, whose last 8
/// bytes the next block overwrites; only a last block without 8 bytes of
/// room after it is stored masked.
#[inline(always)]
pub fn resolve(depth: &[f32], colours: &[u32], rgb: &mut [u8]) {
    let pixels = rgb.len() / 3;
    assert!(depth.len() >= pixels && colours.len() >= pixels);
    let blocks = pixels / 8;
    // Blocks k < whole have 32 bytes from 24k inside `rgb`.
    let whole = (rgb.len().saturating_sub(8) / 24).min(blocks);
    // SAFETY: block k reads pixels 8k..8k + 8 ≤ `pixels` of `depth` and
    // `colours`; it writes bytes 24k..24k + 32 ≤ rgb.len() when k < whole,
    // else bytes 24k..24k + 24 ≤ rgb.len() (six of the eight words the
    // masked store addresses).
    unsafe {
        // Drop every fourth byte in each half, then join the halves' 12
        // bytes: pixel i's r, g, b at bytes 3i..3i+3.
        let shuf = _mm256_setr_epi8(
            0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1, 0, 1, 2, 4, 5, 6, 8, 9, 10, 12,
            13, 14, -1, -1, -1, -1,
        );
        let join = _mm256_setr_epi32(0, 1, 2, 4, 5, 6, 7, 7);
        let six = _mm256_setr_epi32(-1, -1, -1, -1, -1, -1, 0, 0);
        for k in 0..blocks {
            let i = 8 * k;
            let d = _mm256_loadu_ps(depth.as_ptr().add(i));
            let drawn = _mm256_castps_si256(_mm256_cmp_ps::<_CMP_GT_OQ>(d, _mm256_setzero_ps()));
            let c = _mm256_loadu_si256(colours.as_ptr().add(i).cast());
            let c = _mm256_and_si256(c, drawn);
            let bytes = _mm256_permutevar8x32_epi32(_mm256_shuffle_epi8(c, shuf), join);
            let to = rgb.as_mut_ptr().add(3 * i).cast();
            if k < whole {
                _mm256_storeu_si256(to, bytes);
            } else {
                _mm256_maskstore_epi32(to.cast(), six, bytes);
            }
        }
    }
    let done = 8 * blocks;
    super::resolve_lanes(&depth[done..], &colours[done..], &mut rgb[3 * done..]);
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
/// `vmaxps(a, 0)`: a where a > 0, else the second operand, +0 (NaN and −0
/// included), as [`super::max0`].
#[inline(always)]
pub fn max0(a: F) -> F {
    unsafe { _mm256_max_ps(a, _mm256_setzero_ps()) }
}
/// `vminps(a, 1)`: a where a < 1, else 1 (NaN included), as [`super::min1`].
#[inline(always)]
pub fn min1(a: F) -> F {
    unsafe { _mm256_min_ps(a, _mm256_set1_ps(1.0)) }
}
/// `a` where `m`, else `b`: one blend on the mask's sign bits (every mask
/// lane is all ones or all zeros).
#[inline(always)]
pub fn select(m: M, a: F, b: F) -> F {
    unsafe { _mm256_blendv_ps(b, a, m) }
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
    // Eight words of a table whose first half is set: one load.
    static HALF_SET: [i32; 16] = [-1, -1, -1, -1, -1, -1, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0];
    let n = n.min(8);
    // SAFETY: words 8 − n .. 16 − n of the table.
    unsafe { _mm256_loadu_ps(HALF_SET.as_ptr().add(8 - n).cast()) }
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
#[inline(always)]
pub fn floor(a: F) -> F {
    unsafe { _mm256_floor_ps(a) }
}
#[inline(always)]
pub fn exponent_field(a: F) -> F {
    unsafe { _mm256_cvtepi32_ps(_mm256_srli_epi32::<23>(_mm256_castps_si256(a))) }
}
#[inline(always)]
pub fn significand(a: F) -> F {
    unsafe {
        let b = _mm256_and_si256(_mm256_castps_si256(a), _mm256_set1_epi32(0x007f_ffff));
        _mm256_castsi256_ps(_mm256_or_si256(b, _mm256_set1_epi32(0x3f80_0000)))
    }
}
#[inline(always)]
pub fn pow2_int(n: F) -> F {
    unsafe {
        let e = _mm256_add_epi32(_mm256_cvtps_epi32(n), _mm256_set1_epi32(127));
        _mm256_castsi256_ps(_mm256_slli_epi32::<23>(e))
    }
}
