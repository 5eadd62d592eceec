//! What a lighting model works with and what it gives back, on lanes of
//! any backend (the scalar evaluations are the one-lane backend
//! `Scalar`), and the vectors every model shares (`docs/MODELS.md#notation`).
//!
//! Notation: N the unit normal at p, L the unit vector from p towards the
//! light, V = normalize(eye − p), R = 2(N·L)N − L, H = normalize(L + V);
//! Cb, Cs, Cl the base, specular and light colours in 0..1; ⊙ the
//! per-channel product; i = i(p) the light's intensity at p
//! (`docs/MODELS.md#lights`); (x)⁺ = max(0, x).

use glam::Vec3;

use crate::lanes::{Backend, Scalar, F8, M8, V8};

/// The geometry of one light at the lanes' points: what every model's
/// terms are a function of.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Local<B: Backend> {
    /// N, unit.
    pub n: V8<B>,
    /// L, unit.
    pub l: V8<B>,
    /// V, unit.
    pub v: V8<B>,
    /// N·L, not clamped.
    pub nl: F8<B>,
    /// i = I · `scale` (attenuation times the spotlight's cone factor).
    pub scale: F8<B>,
}

impl<B: Backend> Local<B> {
    /// N·V, not clamped.
    #[inline(always)]
    pub fn nv(&self) -> F8<B> {
        self.n.dot(self.v)
    }

    /// R = 2(N·L)N − L.
    #[inline(always)]
    pub fn r(&self) -> V8<B> {
        self.n.scale(F8::splat(2.0) * self.nl) - self.l
    }

    /// H = normalize(L + V), zero where L = −V.
    #[inline(always)]
    pub fn h(&self) -> V8<B> {
        (self.l + self.v).normalize_or_zero()
    }

    /// Where N·L > 0: the lit side.
    #[inline(always)]
    pub fn lit(&self) -> M8<B> {
        self.nl.gt(F8::splat(0.0))
    }

    /// Where N·L > 0 and N·V > 0: where the specular terms of
    /// `docs/MODELS.md#the-family` are defined.
    #[inline(always)]
    pub fn lit_and_seen(&self, nv: F8<B>) -> M8<B> {
        self.lit().and(nv.gt(F8::splat(0.0)))
    }
}

/// One light's contribution at the lanes' points, split into the three
/// terms a learner sees; each includes i(p) and ⊙ Cl.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Terms<B: Backend> {
    /// The ambient term.
    pub ambient: V8<B>,
    /// The diffuse term (Gooch: the cool-to-warm blend).
    pub diffuse: V8<B>,
    /// The specular term.
    pub specular: V8<B>,
}

impl<B: Backend> Terms<B> {
    /// No light at all.
    #[inline(always)]
    pub fn zero() -> Self {
        let z = V8::splat(Vec3::ZERO);
        Terms {
            ambient: z,
            diffuse: z,
            specular: z,
        }
    }

    /// Only a diffuse term.
    #[inline(always)]
    pub fn diffuse(diffuse: V8<B>) -> Self {
        Terms {
            diffuse,
            ..Terms::zero()
        }
    }

    /// (ambient + diffuse) + specular.
    #[inline(always)]
    pub fn sum(&self) -> V8<B> {
        (self.ambient + self.diffuse) + self.specular
    }

    /// These terms where `m`, zero elsewhere.
    #[inline(always)]
    pub fn select(m: M8<B>, t: Terms<B>) -> Self {
        let z = V8::splat(Vec3::ZERO);
        Terms {
            ambient: V8::select(m, t.ambient, z),
            diffuse: V8::select(m, t.diffuse, z),
            specular: V8::select(m, t.specular, z),
        }
    }
}

impl Terms<Scalar> {
    /// The one lane as plain vectors.
    #[inline(always)]
    pub fn to_scalar(self) -> LightTerms {
        LightTerms {
            ambient: self.ambient.lane(0),
            diffuse: self.diffuse.lane(0),
            specular: self.specular.lane(0),
        }
    }
}

/// `Terms` of one point, as plain vectors.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LightTerms {
    /// The ambient term.
    pub ambient: Vec3,
    /// The diffuse term.
    pub diffuse: Vec3,
    /// The specular term.
    pub specular: Vec3,
}

impl LightTerms {
    /// (ambient + diffuse) + specular, as the lanes add them.
    #[inline]
    pub fn sum(&self) -> Vec3 {
        (self.ambient + self.diffuse) + self.specular
    }
}

/// The parts of one light's terms that depend only on the material, the
/// light and the model, computed once per surface and light; each term is
/// one of these times factors of the point. What each holds is the model's
/// to say (`Model::constants`); every one already
/// includes I ⊙ Cl.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TermConstants {
    /// Usually ka · Cb ⊙ I ⊙ Cl.
    pub ambient: Vec3,
    /// Usually (kd ·) Cb ⊙ I ⊙ Cl; Gooch: k_cool ⊙ I ⊙ Cl.
    pub diffuse: Vec3,
    /// Usually ks · Cs ⊙ I ⊙ Cl.
    pub specular: Vec3,
    /// Gooch: k_warm ⊙ I ⊙ Cl; zero for the other models.
    pub warm: Vec3,
}

/// max(0, x)^alpha with 0^0 = 1, by repeated squaring: the same products,
/// in the same order, on every backend.
#[inline(always)]
pub(crate) fn power<B: Backend>(x: F8<B>, alpha: i32) -> F8<B> {
    x.max0().powi(alpha.max(0) as u32)
}

/// `power` of one value.
#[inline]
pub fn specular_power(x: f32, alpha: i32) -> f32 {
    power::<Scalar>(F8::splat(x), alpha).get(0)
}

/// The mirror vector R = 2(N·L)N − L of one point.
#[inline]
pub fn reflect(n: Vec3, l: Vec3) -> Vec3 {
    let x = Local::<Scalar> {
        n: V8::splat(n),
        l: V8::splat(l),
        v: V8::splat(Vec3::ZERO),
        nl: V8::<Scalar>::splat(n).dot(V8::splat(l)),
        scale: F8::splat(1.0),
    };
    x.r().lane(0)
}

/// The half vector H = normalize(L + V) of one point; zero when L = −V.
#[inline]
pub fn half_vector(l: Vec3, v: Vec3) -> Vec3 {
    (V8::<Scalar>::splat(l) + V8::splat(v))
        .normalize_or_zero()
        .lane(0)
}

/// The view vector V = normalize(eye − p).
#[inline]
pub fn view_vector(eye: Vec3, p: Vec3) -> Vec3 {
    (V8::<Scalar>::splat(eye) - V8::splat(p))
        .normalize_or_zero()
        .lane(0)
}
