//! The lighting models of SPEC §6, term by term.
//!
//! Notation (SPEC §6): N the unit normal at p, L the unit vector from p
//! towards the light, V = normalize(eye − p), R = 2(N·L)N − L,
//! H = normalize(L + V); Cb, Cs, Cl the base, specular and light colours in
//! 0..1; ⊙ the per-channel product; i = i(p) of SPEC §5.

use glam::Vec3;

use super::light::{LightSample, PreparedLight};
use crate::lanes::{clamp01, max0, normalize_or_zero};
use crate::scene::{LightType, LightingModel, Material};

/// A material made ready for evaluation: colours as 0..1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedMaterial {
    /// Base colour Cb.
    pub base: Vec3,
    /// Specular colour Cs.
    pub spec: Vec3,
    /// Ambient coefficient.
    pub ka: f32,
    /// Diffuse coefficient.
    pub kd: f32,
    /// Specular coefficient.
    pub ks: f32,
    /// Shininess exponent.
    pub alpha: i32,
}

impl PreparedMaterial {
    /// Prepares a scene material.
    pub fn new(m: &Material) -> Self {
        PreparedMaterial {
            base: m.base_colour.to_unit(),
            spec: m.spec_colour.to_unit(),
            ka: m.ka,
            kd: m.kd,
            ks: m.ks,
            alpha: m.alpha.min(i32::MAX as u32) as i32,
        }
    }
}

/// One light's contribution, split into the terms a learner sees.
/// Each term already includes i(p) and ⊙ Cl.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LightTerms {
    /// The ambient term (ka·i·Cb ⊙ Cl).
    pub ambient: Vec3,
    /// The diffuse term.
    pub diffuse: Vec3,
    /// The specular term.
    pub specular: Vec3,
}

impl LightTerms {
    /// ambient + diffuse + specular.
    #[inline]
    pub fn sum(&self) -> Vec3 {
        self.ambient + self.diffuse + self.specular
    }
}

/// max(0, x)^alpha with 0^0 = 1 (SPEC §6), by repeated squaring (the same
/// products, in the same order, as the renderer's eight-lane version).
#[inline]
pub fn specular_power(x: f32, alpha: i32) -> f32 {
    if alpha <= 0 {
        return 1.0;
    }
    let mut base = max0(x);
    let mut result = 1.0f32;
    let mut e = alpha as u32;
    while e > 0 {
        if e & 1 == 1 {
            result *= base;
        }
        e >>= 1;
        if e > 0 {
            base *= base;
        }
    }
    result
}

/// The mirror vector R = 2(N·L)N − L (SPEC §6).
#[inline]
pub fn reflect(n: Vec3, l: Vec3) -> Vec3 {
    2.0 * n.dot(l) * n - l
}

/// The half vector H = normalize(L + V) (SPEC §6); zero when L = −V.
#[inline]
pub fn half_vector(l: Vec3, v: Vec3) -> Vec3 {
    normalize_or_zero(l + v)
}

/// The view vector V = normalize(eye − p) (SPEC §6).
#[inline]
pub fn view_vector(eye: Vec3, p: Vec3) -> Vec3 {
    normalize_or_zero(eye - p)
}

/// The parts of one light's terms that depend only on the material, the
/// light and the model, so they are computed once per surface and light:
/// each term is one of these times a per-point factor (SPEC §6).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TermConstants {
    /// ka · Cb ⊙ Cl ⊙ I (Phong, Blinn-Phong, ambient lights); zero otherwise.
    pub ambient: Vec3,
    /// Cb ⊙ Cl ⊙ I (Lambert, Half-Lambert) or kd · Cb ⊙ Cl ⊙ I (Phong, Blinn-Phong).
    pub diffuse: Vec3,
    /// ks · Cs ⊙ Cl ⊙ I (Phong, Blinn-Phong); zero otherwise.
    pub specular: Vec3,
}

impl TermConstants {
    /// The constants of `light` on material `m` under `model`.
    #[inline]
    pub fn new(model: LightingModel, m: &PreparedMaterial, light: &PreparedLight) -> Self {
        let r = light.radiance;
        if light.kind == LightType::Ambient {
            return TermConstants {
                ambient: m.base * r * m.ka,
                ..Default::default()
            };
        }
        match model {
            LightingModel::Lambert | LightingModel::HalfLambert => TermConstants {
                diffuse: m.base * r,
                ..Default::default()
            },
            LightingModel::Phong | LightingModel::BlinnPhong => TermConstants {
                ambient: m.base * r * m.ka,
                diffuse: m.base * r * m.kd,
                specular: m.spec * r * m.ks,
            },
        }
    }
}

/// Lambert (SPEC §6): c = max(0, N·L) · i · Cb ⊙ Cl, with i = I·`scale`.
#[inline]
pub fn lambert(n_dot_l: f32, scale: f32, k: &TermConstants) -> LightTerms {
    LightTerms {
        diffuse: k.diffuse * (max0(n_dot_l) * scale),
        ..Default::default()
    }
}

/// The Half-Lambert wrap (N·L)·kd + (1 − kd), clamped at 0 (see [`half_lambert`]).
#[inline(always)]
pub fn half_lambert_wrap(n_dot_l: f32, kd: f32) -> f32 {
    max0(n_dot_l * kd + (1.0 - kd))
}

/// Half-Lambert, the diffuse wrap (SPEC §6):
/// c = [(N·L)·kd + (1 − kd)]² · i · Cb ⊙ Cl with N·L not clamped.
///
/// The wrapped value (N·L)·kd + (1 − kd) is clamped at 0 before squaring, so
/// the light wraps past the terminator but never lights the far side again
/// (for kd = 0.5, Valve's half-Lambert, it is never negative anyway; for
/// kd = 1 this gives (N·L)² on the lit side and 0 on the unlit side).
#[inline]
pub fn half_lambert(
    n_dot_l: f32,
    scale: f32,
    m: &PreparedMaterial,
    k: &TermConstants,
) -> LightTerms {
    let wrap = half_lambert_wrap(n_dot_l, m.kd);
    LightTerms {
        diffuse: k.diffuse * (wrap * wrap * scale),
        ..Default::default()
    }
}

/// Phong and Blinn-Phong (SPEC §6):
/// c = (ka·i·Cb + kd·max(0, N·L)·i·Cb + ks·S·i·Cs) ⊙ Cl, with
/// S = max(0, R·V)^alpha (Phong) or max(0, N·H)^alpha (Blinn-Phong), and
/// S = 0 where N·L ≤ 0. `spec_dot` is R·V or N·H; i = I·`scale`.
#[inline]
pub fn phong_terms(
    n_dot_l: f32,
    spec_dot: f32,
    scale: f32,
    m: &PreparedMaterial,
    k: &TermConstants,
) -> LightTerms {
    let specular = if n_dot_l > 0.0 {
        k.specular * (specular_power(spec_dot, m.alpha) * scale)
    } else {
        Vec3::ZERO
    };
    LightTerms {
        ambient: k.ambient * scale,
        diffuse: k.diffuse * (max0(n_dot_l) * scale),
        specular,
    }
}

/// One light's terms at point `p` with unit normal `n` and unit view vector
/// `v`, plus the light sample used (None for ambient lights, SPEC §6: an
/// ambient light adds ka · I · Cb ⊙ Cl in every model).
#[inline]
pub fn evaluate(
    model: LightingModel,
    m: &PreparedMaterial,
    light: &PreparedLight,
    p: Vec3,
    n: Vec3,
    v: Vec3,
) -> (LightTerms, Option<LightSample>) {
    let k = TermConstants::new(model, m, light);
    if light.kind == LightType::Ambient {
        let terms = LightTerms {
            ambient: k.ambient,
            ..Default::default()
        };
        return (terms, None);
    }
    let Some(s) = light.sample(p) else {
        return (LightTerms::default(), None);
    };
    let n_dot_l = n.dot(s.l);
    let terms = match model {
        LightingModel::Lambert => lambert(n_dot_l, s.scale, &k),
        LightingModel::HalfLambert => half_lambert(n_dot_l, s.scale, m, &k),
        LightingModel::Phong => {
            let r = reflect(n, s.l);
            phong_terms(n_dot_l, r.dot(v), s.scale, m, &k)
        }
        LightingModel::BlinnPhong => {
            let h = half_vector(s.l, v);
            phong_terms(n_dot_l, n.dot(h), s.scale, m, &k)
        }
    };
    (terms, Some(s))
}

/// Receives every light's terms as [`shade_traced`] computes them.
pub trait Trace {
    /// Called once per light, in scene order.
    fn light(&mut self, index: usize, terms: &LightTerms, sample: Option<&LightSample>);
}

/// The no-op trace used by the renderer (compiles to nothing).
impl Trace for () {
    #[inline(always)]
    fn light(&mut self, _: usize, _: &LightTerms, _: Option<&LightSample>) {}
}

/// The final colour at p (SPEC §6): the sum over all lights, each channel
/// clamped to [0, 1]. `n` must be unit (or zero); `eye` is the observer.
#[inline]
pub fn shade(
    model: LightingModel,
    m: &PreparedMaterial,
    lights: &[PreparedLight],
    eye: Vec3,
    p: Vec3,
    n: Vec3,
) -> Vec3 {
    shade_traced(model, m, lights, eye, p, n, &mut ())
}

/// [`shade`], reporting each light's terms to `trace`. Returns the clamped
/// colour; the unclamped sum is the sum of the traced terms.
#[inline]
pub fn shade_traced<T: Trace>(
    model: LightingModel,
    m: &PreparedMaterial,
    lights: &[PreparedLight],
    eye: Vec3,
    p: Vec3,
    n: Vec3,
    trace: &mut T,
) -> Vec3 {
    let v = view_vector(eye, p);
    let mut sum = Vec3::ZERO;
    for (k, light) in lights.iter().enumerate() {
        let (terms, sample) = evaluate(model, m, light, p, n, v);
        trace.light(k, &terms, sample.as_ref());
        sum += terms.sum();
    }
    Vec3::new(clamp01(sum.x), clamp01(sum.y), clamp01(sum.z))
}
