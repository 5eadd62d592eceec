//! The lane values the shaders are written in: [`F8`] (f32 lanes), [`M8`]
//! (masks) and [`V8`] (3-vectors, structure of arrays), generic over a
//! [`Backend`], with the operators and the few composite operations
//! (reciprocals, clamps, selects, powers, normalisation) defined once for
//! every backend; the exponentials and logarithms are in `math.rs`.

use std::ops::{Add, Div, Mul, Neg, Not, Sub};

use glam::Vec3;

use super::{Backend, BlockOut, Native};

/// [`Backend::LANES`] f32 lanes (8, or 16 for [`super::Avx512Wide`]) in the
/// registers of backend `B`; the name keeps the width of the first backends.
#[derive(Debug, Clone, Copy)]
pub struct F8<B: Backend = Native>(B::F);

/// [`Backend::LANES`] lane masks (all bits set = true) of backend `B`.
#[derive(Debug, Clone, Copy)]
pub struct M8<B: Backend = Native>(B::M);

/// Stores the winning lanes `win` (all among the first `n`) of the block
/// of pixels starting at pixel `i0`: depth `z` and the colour whose
/// channels `rgb8` (each lane in 0..256) are truncated to bytes and packed
/// as by [`F8::pack_rgb`]. Pixels outside `win` are left as they were.
#[inline(always)]
pub fn store_block<B: Backend>(
    rgb8: [F8<B>; 3],
    z: F8<B>,
    win: M8<B>,
    n: usize,
    i0: usize,
    out: BlockOut<'_>,
) {
    B::store_block([rgb8[0].0, rgb8[1].0, rgb8[2].0], z.0, win.0, n, i0, out)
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

    /// Writes the colours of the first `n` lanes (channels `rgb8`, each lane
    /// in 0..256, truncated to bytes and packed as by [`F8::pack_rgb`]) to
    /// the pixels whose indices are the lanes of `at` (integers held as f32,
    /// increasing), one word per pixel.
    #[inline(always)]
    pub fn store_colours_at(rgb8: [F8<B>; 3], at: F8<B>, n: usize, colours: &mut [u32]) {
        B::store_colours_at([rgb8[0].0, rgb8[1].0, rgb8[2].0], at.0, n, colours)
    }

    /// Stores depth `self` at the lanes where `m` is set (all among the
    /// first `n`) of the pixels from `i0`.
    #[inline(always)]
    pub fn store_depth(self, m: M8<B>, n: usize, i0: usize, depth: &mut [f32]) {
        B::store_depth(m.0, n, self.0, i0, depth)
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

    /// The first `B::LANES` values of `s` (which must hold at least that many).
    #[inline(always)]
    pub fn load(s: &[f32]) -> F8<B> {
        F8(B::load(s))
    }

    /// Lane `i`.
    #[inline(always)]
    pub fn get(self, i: usize) -> f32 {
        self.to_array().as_ref()[i]
    }

    /// Lane-wise [`super::recip`] (estimate and one Newton-Raphson step).
    #[inline(always)]
    pub fn recip(self) -> F8<B> {
        let y = F8(B::rcp(self.0));
        y * (F8::splat(2.0) - self * y)
    }

    /// Lane-wise [`super::rsqrt`] (estimate and one Newton-Raphson step).
    #[inline(always)]
    pub fn rsqrt(self) -> F8<B> {
        let y = F8(B::rsqrt(self.0));
        let h = F8::splat(0.5) * self;
        y * (F8::splat(1.5) - h * y * y)
    }

    /// The exact (IEEE) square root of each lane.
    #[inline(always)]
    pub fn sqrt(self) -> F8<B> {
        F8(B::sqrt(self.0))
    }

    /// The largest integer not above each lane: `f32::floor`'s value.
    #[inline(always)]
    pub fn floor(self) -> F8<B> {
        F8(B::floor(self.0))
    }

    /// [`Backend::exponent_field`]: the biased exponent of each
    /// (non-negative) lane, as a float.
    #[inline(always)]
    pub(super) fn exponent_field(self) -> F8<B> {
        F8(B::exponent_field(self.0))
    }

    /// [`Backend::significand`]: each lane's significand, in [1, 2) for a
    /// positive normal lane.
    #[inline(always)]
    pub(super) fn significand(self) -> F8<B> {
        F8(B::significand(self.0))
    }

    /// [`Backend::pow2_int`]: 2ⁿ for each lane's integer n in −127..=128.
    #[inline(always)]
    pub(crate) fn pow2_int(self) -> F8<B> {
        F8(B::pow2_int(self.0))
    }

    /// min(x, o) per lane: x where x < o, else o.
    #[inline(always)]
    pub fn min(self, o: F8<B>) -> F8<B> {
        F8::select(o.gt(self), self, o)
    }

    /// max(x, o) per lane: x where x > o, else o.
    #[inline(always)]
    pub fn max(self, o: F8<B>) -> F8<B> {
        F8::select(self.gt(o), self, o)
    }

    /// Lane-wise [`super::max0`]: x where x > 0, else 0.
    #[inline(always)]
    pub fn max0(self) -> F8<B> {
        F8(B::max0(self.0))
    }

    /// Lane-wise [`super::min1`]: x where x < 1, else 1.
    #[inline(always)]
    pub fn min1(self) -> F8<B> {
        F8(B::min1(self.0))
    }

    /// Lane-wise [`super::clamp01`].
    #[inline(always)]
    pub fn clamp01(self) -> F8<B> {
        self.max0().min1()
    }

    /// The lanes' bits as a mask (a lane of all ones is set): how the
    /// interpreter keeps booleans in float registers.
    #[inline(always)]
    pub(crate) fn as_mask(self) -> M8<B> {
        M8(B::f_as_m(self.0))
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

    /// Lane-wise or.
    #[inline(always)]
    pub(crate) fn or(self, o: M8<B>) -> M8<B> {
        M8(B::or(self.0, o.0))
    }

    /// Lane-wise `self & !o`.
    #[inline(always)]
    pub(crate) fn and_not(self, o: M8<B>) -> M8<B> {
        M8(B::andnot(o.0, self.0))
    }

    /// The mask's bits as lanes (all ones where set, zero elsewhere).
    #[inline(always)]
    pub(crate) fn as_lanes(self) -> F8<B> {
        F8(B::m_as_f(self.0))
    }

    /// One bit per lane, lane i at bit i.
    #[inline(always)]
    pub fn bits(self) -> u32 {
        B::bits(self.0)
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

/// [`Backend::LANES`] 3-vectors, one per lane (structure of arrays).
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

    /// The vectors `f(0), f(1), …, f(LANES − 1)` in the lanes.
    #[inline(always)]
    pub fn from_fn(mut f: impl FnMut(usize) -> Vec3) -> V8<B> {
        let (mut x, mut y, mut z) = (
            B::Floats::default(),
            B::Floats::default(),
            B::Floats::default(),
        );
        for i in 0..B::LANES {
            let v = f(i);
            x.as_mut()[i] = v.x;
            y.as_mut()[i] = v.y;
            z.as_mut()[i] = v.z;
        }
        V8 {
            x: F8::from_array(x),
            y: F8::from_array(y),
            z: F8::from_array(z),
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

    /// Cross product per lane, each component as glam computes it
    /// (`y·z' − y'·z`, …), so a lane equals [`Vec3::cross`] bit for bit.
    #[inline(always)]
    pub fn cross(self, o: V8<B>) -> V8<B> {
        V8 {
            x: self.y * o.z - o.y * self.z,
            y: self.z * o.x - o.z * self.x,
            z: self.x * o.y - o.x * self.y,
        }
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
    /// positive: [`super::normalize_or_zero`] lane by lane.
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

impl<B: Backend> Mul for V8<B> {
    type Output = V8<B>;
    /// The per-channel product ⊙.
    #[inline(always)]
    fn mul(self, o: V8<B>) -> V8<B> {
        V8 {
            x: self.x * o.x,
            y: self.y * o.y,
            z: self.z * o.z,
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
