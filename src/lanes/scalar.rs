//! One lane: plain `f32` and a `u32` mask. The backend of the scalar
//! evaluations (`explain`, Flat and Gouraud shading's lighting, the lobe
//! plots), so that they run the very term functions the renderer's lanes
//! run. The estimates are the architecture's scalar ones ([`super::native`]),
//! which give the bits of every other backend's lanes.
pub type F = f32;
pub type M = u32;

#[inline(always)]
pub fn splat(v: f32) -> F {
    v
}
#[inline(always)]
pub fn from_array(a: [f32; 1]) -> F {
    a[0]
}
#[inline(always)]
pub fn to_array(f: F) -> [f32; 1] {
    [f]
}
#[inline(always)]
pub fn load(s: &[f32]) -> F {
    s[0]
}
#[inline(always)]
pub fn add(a: F, b: F) -> F {
    a + b
}
#[inline(always)]
pub fn sub(a: F, b: F) -> F {
    a - b
}
#[inline(always)]
pub fn mul(a: F, b: F) -> F {
    a * b
}
#[inline(always)]
pub fn div(a: F, b: F) -> F {
    a / b
}
/// x where x > 0, else +0 ([`super::max0`]).
#[inline(always)]
pub fn max0(a: F) -> F {
    super::max0(a)
}
/// x where x < 1, else 1 ([`super::min1`]).
#[inline(always)]
pub fn min1(a: F) -> F {
    super::min1(a)
}
#[inline(always)]
pub fn sqrt(a: F) -> F {
    a.sqrt()
}
#[inline(always)]
fn mask(c: bool) -> M {
    if c {
        u32::MAX
    } else {
        0
    }
}
#[inline(always)]
pub fn gt(a: F, b: F) -> M {
    mask(a > b)
}
#[inline(always)]
pub fn le(a: F, b: F) -> M {
    mask(a <= b)
}
#[inline(always)]
pub fn ne(a: F, b: F) -> M {
    mask(a != b)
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
#[inline(always)]
pub fn neg(a: F) -> F {
    -a
}
#[inline(always)]
pub fn rsqrt(a: F) -> F {
    super::native::rsqrt_estimate(a)
}
#[inline(always)]
pub fn rcp(a: F) -> F {
    super::native::recip_estimate(a)
}
#[inline(always)]
pub fn bits_between(a: F, lo: i32, hi: i32) -> M {
    let b = a.to_bits() as i32;
    mask(b > lo && b < hi)
}
#[inline(always)]
pub fn uniform(c: bool) -> M {
    mask(c)
}
#[inline(always)]
pub fn first(n: usize) -> M {
    mask(n >= 1)
}
#[inline(always)]
pub fn bits(m: M) -> u32 {
    m >> 31
}
#[inline(always)]
pub fn pack_rgb(r: F, g: F, b: F) -> [u32; 1] {
    [(r as u32) | ((g as u32) << 8) | ((b as u32) << 16)]
}
#[inline(always)]
pub fn f_as_m(a: F) -> M {
    a.to_bits()
}
#[inline(always)]
pub fn m_as_f(a: M) -> F {
    f32::from_bits(a)
}
/// `(bits >> 23) as f32`: the biased exponent of a non-negative `a`.
#[inline(always)]
pub fn exponent_field(a: F) -> F {
    (a.to_bits() >> 23) as f32
}
/// `(bits & 0x007f_ffff) | 0x3f80_0000`: the significand, in [1, 2).
#[inline(always)]
pub fn significand(a: F) -> F {
    f32::from_bits(a.to_bits() & 0x007f_ffff | 0x3f80_0000)
}
/// 2ⁿ from its bits, `(n + 127) << 23`, for an integer n in −127..=128.
#[inline(always)]
pub fn pow2_int(n: F) -> F {
    f32::from_bits(((n as i32 + 127) as u32) << 23)
}
