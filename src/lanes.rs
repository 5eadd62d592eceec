//! Eight-lane values for the per-pixel stages, generic over a [`Backend`]:
//! [`Avx`] (one 256-bit register, chosen at run time on CPUs with AVX2),
//! [`Sse`] (two 128-bit registers, every x86-64) or [`Portable`] (arrays,
//! other architectures).
//!
//! Every operation is the same IEEE operation per lane as its scalar
//! counterpart (no fused multiply-add), so a lane holds bit for bit what the
//! scalar code computes for that pixel. The scalar helpers [`max0`], [`min1`],
//! [`rsqrt`] and [`recip`] are the one definition both use.

use std::ops::{Add, Div, Mul, Neg, Not, Sub};

use glam::Vec3;

/// Lanes per value of the eight-lane backends.
pub const LANES: usize = 8;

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

/// The instruction sets the renderer's lanes can be compiled for, narrowest
/// first. Every one computes the same bits; wider ones are faster.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum InstructionSet {
    /// The architecture's baseline: SSE2 on x86-64, arrays elsewhere.
    Baseline,
    /// AVX2 (x86-64): one 256-bit register per eight lanes.
    Avx2,
    /// AVX-512 (x86-64: F, VL, BW, DQ): the same 256-bit lanes, compiled with
    /// the AVX-512 encodings (mask registers, broadcast operands, 32 vector
    /// registers).
    Avx512,
}

impl InstructionSet {
    /// Every instruction set, narrowest first.
    pub const ALL: [InstructionSet; 3] = [
        InstructionSet::Baseline,
        InstructionSet::Avx2,
        InstructionSet::Avx512,
    ];

    /// The widest instruction set this CPU has, detected at run time.
    pub fn detect() -> InstructionSet {
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::is_x86_feature_detected as has;
            if has!("avx2") && has!("bmi1") && has!("bmi2") && has!("lzcnt") {
                if has!("avx512f") && has!("avx512vl") && has!("avx512bw") && has!("avx512dq") {
                    return InstructionSet::Avx512;
                }
                return InstructionSet::Avx2;
            }
        }
        InstructionSet::Baseline
    }

    /// The instruction sets this CPU can run, narrowest first.
    pub fn available() -> impl Iterator<Item = InstructionSet> {
        let best = Self::detect();
        Self::ALL.into_iter().filter(move |&i| i <= best)
    }

    /// Its lower-case name: `baseline`, `avx2` or `avx512`.
    pub fn name(self) -> &'static str {
        match self {
            InstructionSet::Baseline => "baseline",
            InstructionSet::Avx2 => "avx2",
            InstructionSet::Avx512 => "avx512",
        }
    }
}

/// Eight f32 lanes in the registers of backend `B`.
#[derive(Debug, Clone, Copy)]
pub struct F8<B: Backend = Native>(B::F);

/// Eight lane masks (all bits set = true) of backend `B`.
#[derive(Debug, Clone, Copy)]
pub struct M8<B: Backend = Native>(B::M);

/// How eight lanes are held and computed: one implementation per
/// instruction set. Every function is one lane-wise IEEE operation (or a
/// bit operation on masks).
pub trait Backend: Copy + Clone + std::fmt::Debug + 'static {
    /// Lanes per value: 8, or 16 for [`Avx512Wide`].
    const LANES: usize;
    /// `LANES` f32 lanes.
    type F: Copy + std::fmt::Debug;
    /// `LANES` masks.
    type M: Copy + std::fmt::Debug;
    /// `LANES` f32 values in memory.
    type Floats: Copy + Default + PartialEq + std::fmt::Debug + AsRef<[f32]> + AsMut<[f32]>;
    /// `LANES` u32 values in memory.
    type Words: Copy + Default + std::fmt::Debug + AsRef<[u32]>;
    /// Every lane `v`.
    fn splat(v: f32) -> Self::F;
    /// From an array.
    fn from_array(a: Self::Floats) -> Self::F;
    /// To an array.
    fn to_array(f: Self::F) -> Self::Floats;
    /// The first `LANES` values of a slice.
    fn load(s: &[f32]) -> Self::F;
    /// a + b.
    fn add(a: Self::F, b: Self::F) -> Self::F;
    /// a − b.
    fn sub(a: Self::F, b: Self::F) -> Self::F;
    /// a · b.
    fn mul(a: Self::F, b: Self::F) -> Self::F;
    /// a / b.
    fn div(a: Self::F, b: Self::F) -> Self::F;
    /// a > b.
    fn gt(a: Self::F, b: Self::F) -> Self::M;
    /// a ≤ b.
    fn le(a: Self::F, b: Self::F) -> Self::M;
    /// a ≠ b.
    fn ne(a: Self::F, b: Self::F) -> Self::M;
    /// a & b.
    fn and(a: Self::M, b: Self::M) -> Self::M;
    /// !a & b.
    fn andnot(a: Self::M, b: Self::M) -> Self::M;
    /// a | b.
    fn or(a: Self::M, b: Self::M) -> Self::M;
    /// −a (the sign bit flipped).
    fn neg(a: Self::F) -> Self::F;
    /// The CPU's 1/√a estimate.
    fn rsqrt(a: Self::F) -> Self::F;
    /// The CPU's 1/a estimate.
    fn rcp(a: Self::F) -> Self::F;
    /// Lanes whose bits, as i32, lie strictly between `lo` and `hi`.
    fn bits_between(a: Self::F, lo: i32, hi: i32) -> Self::M;
    /// Every lane set if `c`.
    fn uniform(c: bool) -> Self::M;
    /// Lanes i < n set.
    fn first(n: usize) -> Self::M;
    /// One bit per lane.
    fn bits(m: Self::M) -> u32;
    /// r | g << 8 | b << 16 per lane, each truncated (lanes in 0..256).
    fn pack_rgb(r: Self::F, g: Self::F, b: Self::F) -> Self::Words;
    /// The lanes' bits as a mask.
    fn f_as_m(a: Self::F) -> Self::M;
    /// A mask's bits as lanes.
    fn m_as_f(a: Self::M) -> Self::F;
    /// `a` where `m`, else `b`, bit for bit.
    #[inline(always)]
    fn select(m: Self::M, a: Self::F, b: Self::F) -> Self::F {
        let (a, b) = (Self::f_as_m(a), Self::f_as_m(b));
        Self::m_as_f(Self::or(Self::and(m, a), Self::andnot(m, b)))
    }
    /// `a` where `a > 0`, else +0.
    #[inline(always)]
    fn max0(a: Self::F) -> Self::F {
        Self::m_as_f(Self::and(Self::gt(a, Self::splat(0.0)), Self::f_as_m(a)))
    }
    /// Whether [`Backend::compress`] and [`Backend::expand`] are single
    /// instructions, so that gathering pixels in registers pays.
    const GATHERS: bool = false;
    /// A mask from one bit per lane (lane i at bit i).
    #[inline(always)]
    fn from_bits(bits: u32) -> Self::M {
        let mut a = Self::Floats::default();
        for (i, v) in a.as_mut().iter_mut().enumerate() {
            if bits >> i & 1 == 1 {
                *v = f32::from_bits(u32::MAX);
            }
        }
        Self::f_as_m(Self::from_array(a))
    }
    /// The lanes of `x` where `m` is set, in lane order, in the lowest lanes
    /// (the others 0).
    #[inline(always)]
    fn compress(m: Self::M, x: Self::F) -> Self::F {
        let (a, bits) = (Self::to_array(x), Self::bits(m));
        let mut out = Self::Floats::default();
        let mut k = 0;
        for (i, &v) in a.as_ref().iter().enumerate() {
            if bits >> i & 1 == 1 {
                out.as_mut()[k] = v;
                k += 1;
            }
        }
        Self::from_array(out)
    }
    /// `q` with its lanes where `m` is set replaced, in lane order, by the
    /// lowest lanes of `x`.
    #[inline(always)]
    fn expand(q: Self::F, m: Self::M, x: Self::F) -> Self::F {
        let (mut out, a, bits) = (Self::to_array(q), Self::to_array(x), Self::bits(m));
        let mut k = 0;
        for (i, v) in out.as_mut().iter_mut().enumerate() {
            if bits >> i & 1 == 1 {
                *v = a.as_ref()[k];
                k += 1;
            }
        }
        Self::from_array(out)
    }
    /// Writes the colours of the first `n` lanes (channels `rgb8`, each lane
    /// in 0..256, truncated to bytes) to the pixels whose indices are the
    /// lanes of `at` (integers held as f32, increasing), 3 bytes per pixel.
    #[inline(always)]
    fn store_rgb_at(rgb8: [Self::F; 3], at: Self::F, n: usize, rgb: &mut [u8]) {
        let colours = Self::pack_rgb(rgb8[0], rgb8[1], rgb8[2]);
        let at = Self::to_array(at);
        for (&at, c) in at.as_ref()[..n].iter().zip(colours.as_ref()) {
            let at = 3 * at as usize;
            rgb[at..at + 3].copy_from_slice(&c.to_le_bytes()[..3]);
        }
    }
    /// Stores depth `z` and triangle `id` at the lanes where `m` is set (all
    /// among the first `n`) of the pixels from `i0`.
    #[inline(always)]
    fn store_depth_id(
        m: Self::M,
        n: usize,
        z: Self::F,
        id: u32,
        i0: usize,
        depth: &mut [f32],
        ids: &mut [u32],
    ) {
        let (z, bits) = (Self::to_array(z), Self::bits(m));
        for i in 0..n {
            if bits >> i & 1 == 1 {
                depth[i0 + i] = z.as_ref()[i];
                ids[i0 + i] = id;
            }
        }
    }
    /// See [`store_block`].
    #[allow(clippy::too_many_arguments)]
    fn store_block(
        rgb8: [Self::F; 3],
        z: Self::F,
        win: Self::M,
        n: usize,
        i0: usize,
        id: u32,
        out: BlockOut<'_>,
    );
}

/// The band buffers a block of pixels is stored into.
#[derive(Debug)]
pub struct BlockOut<'a> {
    /// Depth (1/w) per pixel.
    pub depth: &'a mut [f32],
    /// Triangle id per pixel.
    pub ids: &'a mut [u32],
    /// 3 bytes per pixel.
    pub rgb: &'a mut [u8],
}

/// Stores the winning lanes `win` (all among the first `n`) of the block
/// of eight pixels starting at pixel `i0`: depth `z`, triangle `id` and
/// the colour whose channels `rgb8` (each lane in 0..256) are truncated to
/// bytes. Pixels outside `win` are left as they were.
#[inline(always)]
pub fn store_block<B: Backend>(
    rgb8: [F8<B>; 3],
    z: F8<B>,
    win: M8<B>,
    n: usize,
    i0: usize,
    id: u32,
    out: BlockOut<'_>,
) {
    B::store_block(
        [rgb8[0].0, rgb8[1].0, rgb8[2].0],
        z.0,
        win.0,
        n,
        i0,
        id,
        out,
    )
}

/// [`store_block`] lane by lane, from packed colours.
#[inline(always)]
fn store_block_lanes(
    colours: &[u32],
    z: &[f32],
    bits: u32,
    n: usize,
    i0: usize,
    id: u32,
    out: BlockOut<'_>,
) {
    let BlockOut { depth, ids, rgb } = out;
    let lanes = colours.len();
    if n == lanes && bits == (1 << lanes) - 1 {
        // The common case inside a triangle: every lane at once.
        depth[i0..i0 + lanes].copy_from_slice(z);
        ids[i0..i0 + lanes].fill(id);
        // Each pixel's 4-byte word overlaps the next pixel's first byte,
        // which the next write replaces.
        for (i, c) in colours.iter().enumerate().take(lanes - 1) {
            let at = 3 * (i0 + i);
            rgb[at..at + 4].copy_from_slice(&c.to_le_bytes());
        }
        let at = 3 * (i0 + lanes - 1);
        rgb[at..at + 3].copy_from_slice(&colours[lanes - 1].to_le_bytes()[..3]);
    } else {
        for i in 0..n {
            if bits >> i & 1 == 1 {
                depth[i0 + i] = z[i];
                ids[i0 + i] = id;
                rgb[3 * (i0 + i)..3 * (i0 + i) + 3].copy_from_slice(&colours[i].to_le_bytes()[..3]);
            }
        }
    }
}

macro_rules! backend_impl {
    ($name:ident, $module:ident, $lanes:literal $(, $extra:item)*) => {
        impl Backend for $name {
            const LANES: usize = $lanes;
            type F = $module::F;
            type M = $module::M;
            type Floats = [f32; $lanes];
            type Words = [u32; $lanes];
            #[inline(always)]
            fn splat(v: f32) -> Self::F {
                $module::splat(v)
            }
            #[inline(always)]
            fn from_array(a: Self::Floats) -> Self::F {
                $module::from_array(a)
            }
            #[inline(always)]
            fn to_array(f: Self::F) -> Self::Floats {
                $module::to_array(f)
            }
            #[inline(always)]
            fn load(s: &[f32]) -> Self::F {
                $module::load(s)
            }
            #[inline(always)]
            fn add(a: Self::F, b: Self::F) -> Self::F {
                $module::add(a, b)
            }
            #[inline(always)]
            fn sub(a: Self::F, b: Self::F) -> Self::F {
                $module::sub(a, b)
            }
            #[inline(always)]
            fn mul(a: Self::F, b: Self::F) -> Self::F {
                $module::mul(a, b)
            }
            #[inline(always)]
            fn div(a: Self::F, b: Self::F) -> Self::F {
                $module::div(a, b)
            }
            #[inline(always)]
            fn gt(a: Self::F, b: Self::F) -> Self::M {
                $module::gt(a, b)
            }
            #[inline(always)]
            fn le(a: Self::F, b: Self::F) -> Self::M {
                $module::le(a, b)
            }
            #[inline(always)]
            fn ne(a: Self::F, b: Self::F) -> Self::M {
                $module::ne(a, b)
            }
            #[inline(always)]
            fn and(a: Self::M, b: Self::M) -> Self::M {
                $module::and(a, b)
            }
            #[inline(always)]
            fn andnot(a: Self::M, b: Self::M) -> Self::M {
                $module::andnot(a, b)
            }
            #[inline(always)]
            fn or(a: Self::M, b: Self::M) -> Self::M {
                $module::or(a, b)
            }
            #[inline(always)]
            fn neg(a: Self::F) -> Self::F {
                $module::neg(a)
            }
            #[inline(always)]
            fn rsqrt(a: Self::F) -> Self::F {
                $module::rsqrt(a)
            }
            #[inline(always)]
            fn rcp(a: Self::F) -> Self::F {
                $module::rcp(a)
            }
            #[inline(always)]
            fn bits_between(a: Self::F, lo: i32, hi: i32) -> Self::M {
                $module::bits_between(a, lo, hi)
            }
            #[inline(always)]
            fn uniform(c: bool) -> Self::M {
                $module::uniform(c)
            }
            #[inline(always)]
            fn first(n: usize) -> Self::M {
                $module::first(n)
            }
            #[inline(always)]
            fn bits(m: Self::M) -> u32 {
                $module::bits(m)
            }
            #[inline(always)]
            fn pack_rgb(r: Self::F, g: Self::F, b: Self::F) -> Self::Words {
                $module::pack_rgb(r, g, b)
            }
            #[inline(always)]
            fn f_as_m(a: Self::F) -> Self::M {
                $module::f_as_m(a)
            }
            #[inline(always)]
            fn m_as_f(a: Self::M) -> Self::F {
                $module::m_as_f(a)
            }
            #[inline(always)]
            fn store_block(
                rgb8: [Self::F; 3],
                z: Self::F,
                win: Self::M,
                n: usize,
                i0: usize,
                id: u32,
                out: BlockOut<'_>,
            ) {
                $module::store_block(rgb8, z, win, n, i0, id, out)
            }
            $($extra)*
        }
    };
}

/// Two SSE registers: every x86-64 CPU.
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy)]
pub struct Sse;
#[cfg(target_arch = "x86_64")]
backend_impl!(Sse, sse, 8);

/// One AVX register: x86-64 CPUs with AVX2. Its operations may only run
/// inside functions compiled for AVX2 (`#[target_feature(enable = "avx2")]`)
/// on a CPU that has it.
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy)]
pub struct Avx;
#[cfg(target_arch = "x86_64")]
backend_impl!(Avx, avx, 8);

/// Sixteen lanes in one 512-bit register with mask registers, for functions
/// compiled with AVX-512 F/VL/BW/DQ on a CPU that has them. The estimates
/// use the 256-bit instructions on each half, so every lane has the bits
/// of the other backends.
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy)]
pub struct Avx512Wide;
#[cfg(target_arch = "x86_64")]
backend_impl!(
    Avx512Wide,
    zmm,
    16,
    const GATHERS: bool = true;,
    #[inline(always)]
    fn from_bits(bits: u32) -> Self::M {
        bits as Self::M
    },
    #[inline(always)]
    fn compress(m: Self::M, x: Self::F) -> Self::F {
        zmm::compress(m, x)
    },
    #[inline(always)]
    fn expand(q: Self::F, m: Self::M, x: Self::F) -> Self::F {
        zmm::expand(q, m, x)
    },
    #[inline(always)]
    fn store_depth_id(
        m: Self::M,
        n: usize,
        z: Self::F,
        id: u32,
        i0: usize,
        depth: &mut [f32],
        ids: &mut [u32],
    ) {
        zmm::store_depth_id(m, n, z, id, i0, depth, ids)
    },
    #[inline(always)]
    fn store_rgb_at(rgb8: [Self::F; 3], at: Self::F, n: usize, rgb: &mut [u8]) {
        zmm::store_rgb_at(rgb8, at, n, rgb)
    },
    #[inline(always)]
    fn select(m: Self::M, a: Self::F, b: Self::F) -> Self::F {
        zmm::select(m, a, b)
    },
    #[inline(always)]
    fn max0(a: Self::F) -> Self::F {
        zmm::max0(a)
    }
);

/// Arrays and lane loops: the backend of architectures without one of
/// their own. Built everywhere, so the tests on x86-64 check it too.
#[derive(Debug, Clone, Copy)]
pub struct Portable;
backend_impl!(Portable, portable, 8);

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

#[cfg(target_arch = "x86_64")]
mod sse {
    //! SSE2 implementation. SSE and SSE2 are part of the x86-64 baseline, so
    //! every CPU this code runs on has them: that is the safety argument of
    //! each `unsafe` block below (the intrinsics are marked unsafe only
    //! because they are target-feature functions).
    use core::arch::x86_64::*;

    /// [`super::store_block`] lane by lane.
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
        let colours = pack_rgb(rgb8[0], rgb8[1], rgb8[2]);
        super::store_block_lanes(&colours, &to_array(z), bits(win), n, i0, id, out)
    }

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
    bin!(gt, _mm_cmpgt_ps);
    bin!(le, _mm_cmple_ps);
    bin!(ne, _mm_cmpneq_ps);
    bin!(and, _mm_and_ps);
    bin!(andnot, _mm_andnot_ps);
    bin!(or, _mm_or_ps);
    bin!(xor, _mm_xor_ps);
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
        unsafe {
            let n = _mm_set1_epi32(n.min(8) as i32);
            [
                _mm_castsi128_ps(_mm_cmplt_epi32(_mm_setr_epi32(0, 1, 2, 3), n)),
                _mm_castsi128_ps(_mm_cmplt_epi32(_mm_setr_epi32(4, 5, 6, 7), n)),
            ]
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
}

#[cfg(target_arch = "x86_64")]
mod avx {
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
                0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1, 0, 1, 2, 4, 5, 6, 8, 9, 10,
                12, 13, 14, -1, -1, -1, -1,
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
}

#[cfg(target_arch = "x86_64")]
mod zmm {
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
                let at = to_array(at);
                for (&at, c) in at[..n].iter().zip(colours.iter()) {
                    let at = 3 * at as usize;
                    rgb[at..at + 3].copy_from_slice(&c.to_le_bytes()[..3]);
                }
                return;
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
    /// [`super::store_block`] lane by lane.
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
        let colours = pack_rgb(rgb8[0], rgb8[1], rgb8[2]);
        super::store_block_lanes(&colours, &to_array(z), bits(win), n, i0, id, out)
    }
}

mod portable {
    //! Portable implementation: arrays and lane loops. The estimates are the
    //! architecture's scalar ones ([`super::native`]).
    /// [`super::store_block`] lane by lane.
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
        let colours = pack_rgb(rgb8[0], rgb8[1], rgb8[2]);
        super::store_block_lanes(&colours, &to_array(z), bits(win), n, i0, id, out)
    }

    pub type F = [f32; 8];
    pub type M = [u32; 8];

    #[inline(always)]
    pub fn splat(v: f32) -> F {
        [v; 8]
    }
    #[inline(always)]
    pub fn from_array(a: [f32; 8]) -> F {
        a
    }
    #[inline(always)]
    pub fn to_array(f: F) -> [f32; 8] {
        f
    }
    #[inline(always)]
    pub fn load(s: &[f32]) -> F {
        let mut out = [0.0; 8];
        out.copy_from_slice(&s[..8]);
        out
    }
    macro_rules! bin {
        ($name:ident, |$x:ident, $y:ident| $e:expr) => {
            #[inline(always)]
            pub fn $name(a: F, b: F) -> F {
                let mut out = [0.0f32; 8];
                for i in 0..8 {
                    let ($x, $y) = (a[i], b[i]);
                    out[i] = $e;
                }
                out
            }
        };
    }
    bin!(add, |x, y| x + y);
    bin!(sub, |x, y| x - y);
    bin!(mul, |x, y| x * y);
    bin!(div, |x, y| x / y);
    macro_rules! cmp {
        ($name:ident, |$x:ident, $y:ident| $e:expr) => {
            #[inline(always)]
            pub fn $name(a: F, b: F) -> M {
                let mut out = [0u32; 8];
                for i in 0..8 {
                    let ($x, $y) = (a[i], b[i]);
                    out[i] = if $e { u32::MAX } else { 0 };
                }
                out
            }
        };
    }
    cmp!(gt, |x, y| x > y);
    cmp!(le, |x, y| x <= y);
    cmp!(ne, |x, y| x != y);
    macro_rules! bits {
        ($name:ident, |$x:ident, $y:ident| $e:expr) => {
            #[inline(always)]
            pub fn $name(a: M, b: M) -> M {
                let mut out = [0u32; 8];
                for i in 0..8 {
                    let ($x, $y) = (a[i], b[i]);
                    out[i] = $e;
                }
                out
            }
        };
    }
    bits!(and, |x, y| x & y);
    bits!(andnot, |x, y| !x & y);
    bits!(or, |x, y| x | y);
    #[inline(always)]
    pub fn neg(a: F) -> F {
        a.map(|v| -v)
    }
    /// Without an estimate instruction the exact value stands in for it.
    #[allow(dead_code)] // the scalar estimate only where this is native
    #[inline(always)]
    pub fn rsqrt_estimate(x: f32) -> f32 {
        1.0 / x.sqrt()
    }
    #[allow(dead_code)]
    #[inline(always)]
    pub fn recip_estimate(x: f32) -> f32 {
        1.0 / x
    }
    #[inline(always)]
    pub fn rsqrt(a: F) -> F {
        a.map(super::native::rsqrt_estimate)
    }
    #[inline(always)]
    pub fn rcp(a: F) -> F {
        a.map(super::native::recip_estimate)
    }
    #[inline(always)]
    pub fn bits_between(a: F, lo: i32, hi: i32) -> M {
        a.map(|v| {
            let b = v.to_bits() as i32;
            if b > lo && b < hi {
                u32::MAX
            } else {
                0
            }
        })
    }
    #[inline(always)]
    pub fn bits(m: M) -> u32 {
        m.iter()
            .enumerate()
            .fold(0, |acc, (i, &v)| acc | (((v >> 31) & 1) << i))
    }
    #[inline(always)]
    pub fn uniform(c: bool) -> M {
        [if c { u32::MAX } else { 0 }; 8]
    }
    #[inline(always)]
    pub fn first(n: usize) -> M {
        mask_from_bits((1u32 << n.min(8)) - 1)
    }
    #[inline(always)]
    pub fn mask_from_bits(b: u32) -> M {
        let mut out = [0u32; 8];
        for (i, o) in out.iter_mut().enumerate() {
            *o = if b >> i & 1 == 1 { u32::MAX } else { 0 };
        }
        out
    }
    #[inline(always)]
    pub fn pack_rgb(r: F, g: F, b: F) -> [u32; 8] {
        let mut out = [0u32; 8];
        for i in 0..8 {
            out[i] = (r[i] as u32) | ((g[i] as u32) << 8) | ((b[i] as u32) << 16);
        }
        out
    }
    /// f32 lanes as mask bits, and back.
    #[inline(always)]
    pub fn f_as_m(a: F) -> M {
        a.map(f32::to_bits)
    }
    #[inline(always)]
    pub fn m_as_f(a: M) -> F {
        a.map(f32::from_bits)
    }
}

impl<B: Backend> F8<B> {
    /// Every lane `v`.
    #[inline(always)]
    pub fn splat(v: f32) -> F8<B> {
        F8(B::splat(v))
    }

    /// Lane i holding `base + i`.
    #[inline(always)]
    pub fn ramp(base: f32) -> F8<B> {
        let mut offsets = B::Floats::default();
        for (i, v) in offsets.as_mut().iter_mut().enumerate() {
            *v = i as f32;
        }
        F8(B::add(B::splat(base), B::from_array(offsets)))
    }

    /// The lanes from an array.
    #[inline(always)]
    pub fn from_array(a: B::Floats) -> F8<B> {
        F8(B::from_array(a))
    }

    /// The lanes as an array.
    #[inline(always)]
    pub fn to_array(self) -> B::Floats {
        B::to_array(self.0)
    }

    /// Lanes per value.
    pub const LANES: usize = B::LANES;

    /// Writes the colours of the first `n` lanes (channels `rgb8`, each lane
    /// in 0..256, truncated to bytes) to the pixels whose indices are the
    /// lanes of `at` (integers held as f32, increasing), 3 bytes per pixel.
    #[inline(always)]
    pub fn store_rgb_at(rgb8: [F8<B>; 3], at: F8<B>, n: usize, rgb: &mut [u8]) {
        B::store_rgb_at([rgb8[0].0, rgb8[1].0, rgb8[2].0], at.0, n, rgb)
    }

    /// Stores depth `self` and triangle `id` at the lanes where `m` is set
    /// (all among the first `n`) of the pixels from `i0`.
    #[inline(always)]
    pub fn store_depth_id(
        self,
        m: M8<B>,
        n: usize,
        id: u32,
        i0: usize,
        depth: &mut [f32],
        ids: &mut [u32],
    ) {
        B::store_depth_id(m.0, n, self.0, id, i0, depth, ids)
    }

    /// The lanes where `m` is set, in lane order, in the lowest lanes (the
    /// others 0).
    #[inline(always)]
    pub fn compress(self, m: M8<B>) -> F8<B> {
        F8(B::compress(m.0, self.0))
    }

    /// `self` with its lanes where `m` is set replaced, in lane order, by
    /// the lowest lanes of `x`.
    #[inline(always)]
    pub fn expand(self, m: M8<B>, x: F8<B>) -> F8<B> {
        F8(B::expand(self.0, m.0, x.0))
    }

    /// The first `LANES` values of `s` (which must hold at least that many).
    #[inline(always)]
    pub fn load(s: &[f32]) -> F8<B> {
        F8(B::load(s))
    }

    /// Lane `i`.
    #[inline(always)]
    pub fn get(self, i: usize) -> f32 {
        self.to_array().as_ref()[i]
    }

    /// Lane-wise [`recip`] (estimate and one Newton-Raphson step).
    #[inline(always)]
    pub fn recip(self) -> F8<B> {
        let y = F8(B::rcp(self.0));
        y * (F8::splat(2.0) - self * y)
    }

    /// Lane-wise [`rsqrt`] (estimate and one Newton-Raphson step).
    #[inline(always)]
    pub fn rsqrt(self) -> F8<B> {
        let y = F8(B::rsqrt(self.0));
        let h = F8::splat(0.5) * self;
        y * (F8::splat(1.5) - h * y * y)
    }

    /// Lane-wise [`max0`]: x where x > 0, else 0.
    #[inline(always)]
    pub fn max0(self) -> F8<B> {
        F8(B::max0(self.0))
    }

    /// Lane-wise [`min1`]: x where x < 1, else 1.
    #[inline(always)]
    pub fn min1(self) -> F8<B> {
        let one = F8::splat(1.0);
        F8::select(one.gt(self), self, one)
    }

    /// Lane-wise [`clamp01`].
    #[inline(always)]
    pub fn clamp01(self) -> F8<B> {
        self.max0().min1()
    }

    /// Lanes where `self > o`.
    #[inline(always)]
    pub fn gt(self, o: F8<B>) -> M8<B> {
        M8(B::gt(self.0, o.0))
    }

    /// Lanes where `self <= o`.
    #[inline(always)]
    pub fn le(self, o: F8<B>) -> M8<B> {
        M8(B::le(self.0, o.0))
    }

    /// Lanes where `self != o`.
    #[inline(always)]
    pub fn ne(self, o: F8<B>) -> M8<B> {
        M8(B::ne(self.0, o.0))
    }

    /// Lanes where `self` is finite and greater than zero: the bits, as a
    /// signed integer, lie strictly between +0 and +∞.
    #[inline(always)]
    pub fn finite_positive(self) -> M8<B> {
        M8(B::bits_between(self.0, 0, 0x7f80_0000))
    }

    /// `a` where `m`, else `b`, bit for bit.
    #[inline(always)]
    pub fn select(m: M8<B>, a: F8<B>, b: F8<B>) -> F8<B> {
        F8(B::select(m.0, a.0, b.0))
    }

    /// Truncates three channels (each lane in 0..256) and packs each lane as
    /// the bytes r, g, b, 0 of a little-endian u32.
    #[inline(always)]
    pub fn pack_rgb(r: F8<B>, g: F8<B>, b: F8<B>) -> B::Words {
        B::pack_rgb(r.0, g.0, b.0)
    }

    /// x^n for a non-negative integer n by repeated squaring, the same
    /// sequence of products as [`crate::lighting::specular_power`].
    #[inline(always)]
    pub fn powi(self, n: u32) -> F8<B> {
        let mut base = self;
        let mut result = F8::splat(1.0);
        let mut e = n;
        while e > 0 {
            if e & 1 == 1 {
                result = result * base;
            }
            e >>= 1;
            if e > 0 {
                base = base * base;
            }
        }
        result
    }
}

impl<B: Backend> PartialEq for F8<B> {
    fn eq(&self, o: &F8<B>) -> bool {
        self.to_array() == o.to_array()
    }
}

impl<B: Backend> Add for F8<B> {
    type Output = F8<B>;
    #[inline(always)]
    fn add(self, o: F8<B>) -> F8<B> {
        F8(B::add(self.0, o.0))
    }
}

impl<B: Backend> Sub for F8<B> {
    type Output = F8<B>;
    #[inline(always)]
    fn sub(self, o: F8<B>) -> F8<B> {
        F8(B::sub(self.0, o.0))
    }
}

impl<B: Backend> Mul for F8<B> {
    type Output = F8<B>;
    #[inline(always)]
    fn mul(self, o: F8<B>) -> F8<B> {
        F8(B::mul(self.0, o.0))
    }
}

impl<B: Backend> Div for F8<B> {
    type Output = F8<B>;
    #[inline(always)]
    fn div(self, o: F8<B>) -> F8<B> {
        F8(B::div(self.0, o.0))
    }
}

impl<B: Backend> Not for M8<B> {
    type Output = M8<B>;
    #[inline(always)]
    fn not(self) -> M8<B> {
        M8(B::andnot(self.0, B::uniform(true)))
    }
}

impl<B: Backend> Neg for F8<B> {
    type Output = F8<B>;
    #[inline(always)]
    fn neg(self) -> F8<B> {
        F8(B::neg(self.0))
    }
}

impl<B: Backend> M8<B> {
    /// Every lane set if `c`, none otherwise.
    #[inline(always)]
    pub fn uniform(c: bool) -> M8<B> {
        M8(B::uniform(c))
    }

    /// The first `n` lanes set.
    #[inline(always)]
    pub fn first(n: usize) -> M8<B> {
        M8(B::first(n))
    }

    /// Lane i set where bit i of `bits` is.
    #[inline(always)]
    pub fn from_bits(bits: u32) -> M8<B> {
        M8(B::from_bits(bits))
    }

    /// The number of lanes set.
    #[inline(always)]
    pub fn count(self) -> usize {
        self.bits().count_ones() as usize
    }

    /// Lane-wise and.
    #[inline(always)]
    pub fn and(self, o: M8<B>) -> M8<B> {
        M8(B::and(self.0, o.0))
    }

    /// One bit per lane, lane i at bit i.
    #[inline(always)]
    pub fn bits(self) -> u32 {
        B::bits(self.0)
    }

    /// Whether every lane is set.
    #[inline(always)]
    pub fn all(self) -> bool {
        self.bits() == ((1u64 << B::LANES) - 1) as u32
    }

    /// Whether any lane is set.
    #[inline(always)]
    pub fn any(self) -> bool {
        self.bits() != 0
    }

    /// Lane i is set.
    #[inline(always)]
    pub fn get(self, i: usize) -> bool {
        self.bits() >> i & 1 == 1
    }
}

/// Eight 3-vectors, one per lane (structure of arrays).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct V8<B: Backend = Native> {
    /// x of every lane.
    pub x: F8<B>,
    /// y of every lane.
    pub y: F8<B>,
    /// z of every lane.
    pub z: F8<B>,
}

impl<B: Backend> V8<B> {
    /// Every lane `v`.
    #[inline(always)]
    pub fn splat(v: Vec3) -> V8<B> {
        V8 {
            x: F8::splat(v.x),
            y: F8::splat(v.y),
            z: F8::splat(v.z),
        }
    }

    /// Lane `i` as a Vec3.
    #[inline(always)]
    pub fn lane(&self, i: usize) -> Vec3 {
        Vec3::new(self.x.get(i), self.y.get(i), self.z.get(i))
    }

    /// Dot product per lane, `(x·x' + y·y') + z·z'` as glam computes it.
    #[inline(always)]
    pub fn dot(self, o: V8<B>) -> F8<B> {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Each component times `s`.
    #[inline(always)]
    pub fn scale(self, s: F8<B>) -> V8<B> {
        V8 {
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }

    /// Unit length, or zero where the length's reciprocal is not finite and
    /// positive: [`normalize_or_zero`] lane by lane.
    #[inline(always)]
    pub fn normalize_or_zero(self) -> V8<B> {
        let rcp = self.dot(self).rsqrt();
        let ok = rcp.finite_positive();
        let zero = F8::splat(0.0);
        V8 {
            x: F8::select(ok, self.x * rcp, zero),
            y: F8::select(ok, self.y * rcp, zero),
            z: F8::select(ok, self.z * rcp, zero),
        }
    }

    /// `a` where `m`, else `b`.
    #[inline(always)]
    pub fn select(m: M8<B>, a: V8<B>, b: V8<B>) -> V8<B> {
        V8 {
            x: F8::select(m, a.x, b.x),
            y: F8::select(m, a.y, b.y),
            z: F8::select(m, a.z, b.z),
        }
    }

    /// Each component clamped to [0, 1].
    #[inline(always)]
    pub fn clamp01(self) -> V8<B> {
        V8 {
            x: self.x.clamp01(),
            y: self.y.clamp01(),
            z: self.z.clamp01(),
        }
    }
}

impl<B: Backend> Add for V8<B> {
    type Output = V8<B>;
    #[inline(always)]
    fn add(self, o: V8<B>) -> V8<B> {
        V8 {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
}

impl<B: Backend> Sub for V8<B> {
    type Output = V8<B>;
    #[inline(always)]
    fn sub(self, o: V8<B>) -> V8<B> {
        V8 {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
}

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
            for i in 0..LANES {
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
            // store_depth_id: only the set lanes among the first `len`.
            let len = (seed as usize >> 20) % (n + 1);
            let (mut depth, mut ids) = (vec![-1.0f32; n + 3], vec![7u32; n + 3]);
            x.store_depth_id(m.and(M8::first(len)), len, 9, 3, &mut depth, &mut ids);
            for i in 0..n {
                let set = i < len && bits >> i & 1 == 1;
                assert_eq!(depth[3 + i], if set { 10.0 + i as f32 } else { -1.0 });
                assert_eq!(ids[3 + i], if set { 9 } else { 7 });
            }
            // store_rgb_at: pixels at increasing indices, some adjacent; the
            // bytes of every other pixel are untouched.
            let mut at = B::Floats::default();
            let mut p = 0.0;
            for (i, v) in at.as_mut().iter_mut().enumerate() {
                p += 1.0 + (bits >> i & 1) as f32;
                *v = p;
            }
            let at = F8::<B>::from_array(at);
            for size in [
                3 * (p as usize + 1),
                3 * (p as usize + 1) + 1,
                3 * (p as usize + 4),
            ] {
                let mut rgb = vec![0xAAu8; size];
                let r = F8::<B>::ramp(1.5);
                let g = F8::<B>::ramp(100.25);
                let b = F8::<B>::splat(255.75);
                F8::store_rgb_at([r, g, b], at, len, &mut rgb);
                let mut want = vec![0xAAu8; size];
                let at = at.to_array();
                for i in 0..len {
                    let o = 3 * at.as_ref()[i] as usize;
                    want[o..o + 3].copy_from_slice(&[1 + i as u8, 100 + i as u8, 255]);
                }
                assert_eq!(rgb, want, "bits {bits:b}, {len} pixels, {size} bytes");
            }
        }
    }

    #[test]
    fn gather_operations_on_every_backend() {
        gather_ops::<Native>();
        gather_ops::<Portable>();
        #[cfg(target_arch = "x86_64")]
        {
            #[target_feature(enable = "avx2")]
            unsafe fn on_avx() {
                gather_ops::<Avx>();
            }
            #[target_feature(enable = "avx2,avx512f,avx512vl,avx512bw,avx512dq")]
            unsafe fn on_avx512() {
                gather_ops::<Avx512Wide>();
            }
            let isa = InstructionSet::detect();
            if isa >= InstructionSet::Avx2 {
                // SAFETY: the CPU has AVX2.
                unsafe { on_avx() };
            }
            if isa >= InstructionSet::Avx512 {
                // SAFETY: the CPU has AVX-512 F/VL/BW/DQ.
                unsafe { on_avx512() };
            }
        }
    }

    #[test]
    fn normalize_matches_glam() {
        let v: V8 = V8 {
            x: F8::ramp(-3.0),
            y: F8::splat(0.25),
            z: F8::ramp(1.0),
        };
        let n = v.normalize_or_zero();
        for i in 0..LANES {
            assert_eq!(n.lane(i), normalize_or_zero(v.lane(i)));
            assert!((n.lane(i) - v.lane(i).normalize()).length() < 1e-6);
        }
        let z: V8 = V8::splat(Vec3::ZERO).normalize_or_zero();
        assert_eq!(z.lane(0), Vec3::ZERO);
    }
}
