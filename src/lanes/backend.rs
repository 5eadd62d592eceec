//! The [`Backend`] trait (what a set of lanes must provide, with default
//! implementations in terms of the basic operations), the block store every
//! eight-lane backend shares, and the backends themselves: each one
//! [`Backend`] implementation by `backend_impl!` over its module's
//! functions.

#[cfg(target_arch = "x86_64")]
use super::{avx, avx512 as zmm, sse};
use super::{portable, scalar};

/// How [`Backend::LANES`] lanes are held and computed: one implementation per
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
    /// √a, exact (IEEE).
    fn sqrt(a: Self::F) -> Self::F;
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
    /// `a` where `a > 0`, else +0 ([`super::max0`] per lane).
    fn max0(a: Self::F) -> Self::F;
    /// `a` where `a < 1`, else 1 ([`super::min1`] per lane).
    fn min1(a: Self::F) -> Self::F;
    /// The largest integer not above each lane, as `f32::floor` gives it.
    #[inline(always)]
    fn floor(a: Self::F) -> Self::F {
        let mut v = Self::to_array(a);
        for x in v.as_mut() {
            *x = x.floor();
        }
        Self::from_array(v)
    }
    /// Each lane's biased exponent field, `(bits >> 23) as f32`: 127 for
    /// 1.0, 0 for zero and subnormals. The lanes must not be negative.
    fn exponent_field(a: Self::F) -> Self::F;
    /// Each lane's significand with the exponent of 1.0,
    /// `(bits & 0x007f_ffff) | 0x3f80_0000`: in [1, 2) for a positive
    /// normal lane.
    fn significand(a: Self::F) -> Self::F;
    /// 2ⁿ for each lane's integer n in −127..=128 (held as f32), built from
    /// its bits, `(n + 127) << 23`: 0 for −127, +∞ for 128.
    fn pow2_int(n: Self::F) -> Self::F;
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
    /// in 0..256, truncated to bytes and packed as by [`Backend::pack_rgb`])
    /// to the pixels whose indices are the lanes of `at` (integers held as
    /// f32, increasing), one word per pixel.
    #[inline(always)]
    fn store_colours_at(rgb8: [Self::F; 3], at: Self::F, n: usize, colours: &mut [u32]) {
        let packed = Self::pack_rgb(rgb8[0], rgb8[1], rgb8[2]);
        store_colours_at_lanes(packed.as_ref(), Self::to_array(at).as_ref(), n, colours)
    }
    /// Stores depth `z` at the lanes where `m` is set (all among the first
    /// `n`) of the pixels from `i0`.
    #[inline(always)]
    fn store_depth(m: Self::M, n: usize, z: Self::F, i0: usize, depth: &mut [f32]) {
        let (z, bits) = (Self::to_array(z), Self::bits(m));
        for i in 0..n {
            if bits >> i & 1 == 1 {
                depth[i0 + i] = z.as_ref()[i];
            }
        }
    }
    /// A drawn band's pixels as 8-bit RGB, 3 bytes per pixel in `rgb`: the
    /// packed colour (as [`Backend::pack_rgb`]) of each pixel whose depth
    /// is above 0 (drawn: the first write to a pixel needs that), black
    /// elsewhere. `depth` and `colours` hold at least `rgb.len() / 3`
    /// pixels. By default pixel by pixel.
    #[inline(always)]
    fn resolve(depth: &[f32], colours: &[u32], rgb: &mut [u8]) {
        resolve_lanes(depth, colours, rgb)
    }
    /// See [`super::store_block`]; by default lane by lane.
    #[inline(always)]
    fn store_block(
        rgb8: [Self::F; 3],
        z: Self::F,
        win: Self::M,
        n: usize,
        i0: usize,
        out: BlockOut<'_>,
    ) {
        let packed = Self::pack_rgb(rgb8[0], rgb8[1], rgb8[2]);
        let (z, bits) = (Self::to_array(z), Self::bits(win));
        store_block_lanes(packed.as_ref(), z.as_ref(), bits, n, i0, out)
    }
}

/// [`Backend::resolve`] pixel by pixel, four at a time as three words.
#[inline(always)]
pub(super) fn resolve_lanes(depth: &[f32], colours: &[u32], rgb: &mut [u8]) {
    let pixels = rgb.len() / 3;
    let (depth, colours) = (&depth[..pixels], &colours[..pixels]);
    let mut out = rgb.chunks_exact_mut(12);
    let mut d4 = depth.chunks_exact(4);
    let mut c4 = colours.chunks_exact(4);
    for ((o, d), c) in (&mut out).zip(&mut d4).zip(&mut c4) {
        let p0 = if d[0] > 0.0 { c[0] } else { 0 };
        let p1 = if d[1] > 0.0 { c[1] } else { 0 };
        let p2 = if d[2] > 0.0 { c[2] } else { 0 };
        let p3 = if d[3] > 0.0 { c[3] } else { 0 };
        o[0..4].copy_from_slice(&(p0 | p1 << 24).to_le_bytes());
        o[4..8].copy_from_slice(&(p1 >> 8 | p2 << 16).to_le_bytes());
        o[8..12].copy_from_slice(&(p2 >> 16 | p3 << 8).to_le_bytes());
    }
    let rest = out.into_remainder();
    for ((o, &d), &c) in rest
        .chunks_exact_mut(3)
        .zip(d4.remainder())
        .zip(c4.remainder())
    {
        let p = if d > 0.0 { c } else { 0 };
        o.copy_from_slice(&p.to_le_bytes()[..3]);
    }
}

/// The band buffers a block of pixels is stored into.
#[derive(Debug)]
pub struct BlockOut<'a> {
    /// Depth (1/w) per pixel.
    pub depth: &'a mut [f32],
    /// Colour per pixel, packed as by [`Backend::pack_rgb`].
    pub colours: &'a mut [u32],
}

/// [`Backend::store_colours_at`] lane by lane, from packed colours.
#[inline(always)]
pub(super) fn store_colours_at_lanes(packed: &[u32], at: &[f32], n: usize, colours: &mut [u32]) {
    for (&at, &c) in at[..n].iter().zip(packed) {
        colours[at as usize] = c;
    }
}

/// [`store_block`] lane by lane, from packed colours.
#[inline(always)]
pub(super) fn store_block_lanes(
    packed: &[u32],
    z: &[f32],
    bits: u32,
    n: usize,
    i0: usize,
    out: BlockOut<'_>,
) {
    let BlockOut { depth, colours } = out;
    let lanes = packed.len();
    if n == lanes && bits == (1 << lanes) - 1 {
        // The common case inside a triangle: every lane at once.
        depth[i0..i0 + lanes].copy_from_slice(z);
        colours[i0..i0 + lanes].copy_from_slice(packed);
    } else {
        for i in 0..n {
            if bits >> i & 1 == 1 {
                depth[i0 + i] = z[i];
                colours[i0 + i] = packed[i];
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
            fn sqrt(a: Self::F) -> Self::F {
                $module::sqrt(a)
            }
            #[inline(always)]
            fn exponent_field(a: Self::F) -> Self::F {
                $module::exponent_field(a)
            }
            #[inline(always)]
            fn significand(a: Self::F) -> Self::F {
                $module::significand(a)
            }
            #[inline(always)]
            fn pow2_int(n: Self::F) -> Self::F {
                $module::pow2_int(n)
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
            fn max0(a: Self::F) -> Self::F {
                $module::max0(a)
            }
            #[inline(always)]
            fn min1(a: Self::F) -> Self::F {
                $module::min1(a)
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
backend_impl!(
    Avx,
    avx,
    8,
    #[inline(always)]
    fn store_block(
        rgb8: [Self::F; 3],
        z: Self::F,
        win: Self::M,
        n: usize,
        i0: usize,
        out: BlockOut<'_>,
    ) {
        avx::store_block(rgb8, z, win, n, i0, out)
    },
    #[inline(always)]
    fn select(m: Self::M, a: Self::F, b: Self::F) -> Self::F {
        avx::select(m, a, b)
    },
    #[inline(always)]
    fn resolve(depth: &[f32], colours: &[u32], rgb: &mut [u8]) {
        avx::resolve(depth, colours, rgb)
    },
    #[inline(always)]
    fn floor(a: Self::F) -> Self::F {
        avx::floor(a)
    }
);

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
    fn store_depth(m: Self::M, n: usize, z: Self::F, i0: usize, depth: &mut [f32]) {
        zmm::store_depth(m, n, z, i0, depth)
    },
    #[inline(always)]
    fn store_colours_at(rgb8: [Self::F; 3], at: Self::F, n: usize, colours: &mut [u32]) {
        zmm::store_colours_at(rgb8, at, n, colours)
    },
    #[inline(always)]
    fn select(m: Self::M, a: Self::F, b: Self::F) -> Self::F {
        zmm::select(m, a, b)
    },
    #[inline(always)]
    fn resolve(depth: &[f32], colours: &[u32], rgb: &mut [u8]) {
        zmm::resolve(depth, colours, rgb)
    },
    #[inline(always)]
    fn floor(a: Self::F) -> Self::F {
        zmm::floor(a)
    }
);

/// Arrays and lane loops: the backend of architectures without one of
/// their own. Built everywhere, so the tests on x86-64 check it too.
#[derive(Debug, Clone, Copy)]
#[cfg_attr(target_arch = "x86_64", allow(dead_code))]
pub struct Portable;
backend_impl!(Portable, portable, 8);

/// One lane of plain `f32`: the scalar evaluations (`explain`, vertex and
/// polygon lighting, the plots) run the renderer's term functions on it.
#[derive(Debug, Clone, Copy)]
pub struct Scalar;
backend_impl!(Scalar, scalar, 1);
