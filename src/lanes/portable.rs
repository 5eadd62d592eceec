//! Portable implementation: arrays and lane loops. The estimates are the
//! architecture's scalar ones ([`super::native`]).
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
/// x where x > 0, else +0 ([`super::max0`]).
#[inline(always)]
pub fn max0(a: F) -> F {
    a.map(super::max0)
}
/// x where x < 1, else 1 ([`super::min1`]).
#[inline(always)]
pub fn min1(a: F) -> F {
    a.map(super::min1)
}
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
pub fn sqrt(a: F) -> F {
    a.map(f32::sqrt)
}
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
#[inline(always)]
pub fn exponent_field(a: F) -> F {
    a.map(super::scalar::exponent_field)
}
#[inline(always)]
pub fn significand(a: F) -> F {
    a.map(super::scalar::significand)
}
#[inline(always)]
pub fn pow2_int(n: F) -> F {
    n.map(super::scalar::pow2_int)
}
