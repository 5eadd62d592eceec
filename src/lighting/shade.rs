//! A point's colour under a lighting model: every light's terms summed,
//! each channel clamped to [0, 1] (`docs/MODELS.md#summing-the-lights`).
//!
//! [`shade8`] runs on the renderer's lanes; [`shade`], [`shade_traced`] and
//! [`evaluate`] are the same functions on the one-lane [`Scalar`] backend,
//! so what `explain` reports is bit for bit what a pixel got.

use crate::lighting::params::Param;
use glam::Vec3;

use super::light::{sample_lanes, LightSample, PreparedLight};
use super::models::{with_model, LightingModel, Model, Steps, Unrecorded, Worked};
use super::terms::{view_vector, LightTerms, Local, TermConstants, Terms};
use super::PreparedMaterial;
use crate::lanes::{clamp01, Backend, Scalar, M8, V8};
use crate::lighting::LightType;

/// The constants of `light`'s terms on material `m` under `model`. An
/// ambient light adds ka · I · Cb ⊙ Cl in every model.
#[inline]
pub(crate) fn constants_of<M: Model>(
    model: &M,
    m: &PreparedMaterial,
    light: &PreparedLight,
) -> TermConstants {
    if light.kind == LightType::Ambient {
        return TermConstants {
            ambient: m.colour(Param::BaseColour) * light.radiance * m.number(Param::Ka),
            ..Default::default()
        };
    }
    model.constants(m, light.radiance)
}

/// [`constants_of`] for a model known at run time.
pub fn constants(
    model: LightingModel,
    m: &PreparedMaterial,
    light: &PreparedLight,
) -> TermConstants {
    with_model!(model, model => constants_of(model, m, light))
}

/// What the models read of a non-ambient light at the lanes' points `p`
/// with unit normals `n` and unit view vectors `v` ([`sample_lanes`]: L,
/// N·L, the scale of its intensity), and the lanes where it is defined.
#[inline(always)]
fn local<B: Backend>(light: &PreparedLight, p: V8<B>, n: V8<B>, v: V8<B>) -> (Local<B>, M8<B>) {
    let (l, scale, defined) = sample_lanes(light, p);
    let x = Local {
        n,
        l,
        v,
        nl: n.dot(l),
        scale,
    };
    (x, defined)
}

/// One light's terms at the lanes' points `p` with unit normals `n` and
/// unit view vectors `v`, under `model`; `k` is [`constants_of`].
#[inline(always)]
pub(crate) fn light_terms<M: Model, B: Backend>(
    model: &M,
    m: &PreparedMaterial,
    light: &PreparedLight,
    k: &TermConstants,
    p: V8<B>,
    n: V8<B>,
    v: V8<B>,
) -> Terms<B> {
    if light.kind == LightType::Ambient {
        return Terms {
            ambient: V8::splat(k.ambient),
            ..Terms::zero()
        };
    }
    let (x, defined) = local(light, p, n, v);
    let mut t = model.terms(&x, m, k, &mut Unrecorded);
    // No specular constant (ks = 0, or a channel without it): no specular
    // term, exactly, as `light_sum` leaves it out.
    if k.specular == Vec3::ZERO {
        t.specular = V8::splat(Vec3::ZERO);
    }
    Terms::select(defined, t)
}

/// The clamped colour at the lanes' points under `model`: the sum of
/// every light's [`light_terms`]; `constants[k]` belong to `lights[k]`.
/// Without `SPECULAR` the specular term is left out (see [`light_sum`]).
#[inline(always)]
pub(crate) fn shade8<M: Model, B: Backend, const SPECULAR: bool>(
    model: &M,
    m: &PreparedMaterial,
    lights: &[PreparedLight],
    constants: &[TermConstants],
    eye: Vec3,
    p: V8<B>,
    n: V8<B>,
) -> V8<B> {
    let v = (V8::splat(eye) - p).normalize_or_zero();
    let mut sum = V8::splat(Vec3::ZERO);
    for (light, k) in lights.iter().zip(constants) {
        sum = sum + light_sum::<M, B, SPECULAR>(model, m, light, k, p, n, v);
    }
    sum.clamp01()
}

/// [`light_terms`]' sum, with the lanes where the light is undefined set
/// to zero once, on the sum, rather than on each term: the same bits
/// (where it is defined the terms are summed in the same order; elsewhere
/// both give +0), three selects instead of nine. Without `SPECULAR` (no light
/// has a specular constant on this surface: ks = 0, as on the room's
/// walls) the specular term is not computed at all; with it, a light
/// without a specular constant adds none, as in [`light_terms`].
#[inline(always)]
fn light_sum<M: Model, B: Backend, const SPECULAR: bool>(
    model: &M,
    m: &PreparedMaterial,
    light: &PreparedLight,
    k: &TermConstants,
    p: V8<B>,
    n: V8<B>,
    v: V8<B>,
) -> V8<B> {
    if light.kind == LightType::Ambient {
        return Terms {
            ambient: V8::splat(k.ambient),
            ..Terms::zero()
        }
        .sum();
    }
    let (x, defined) = local(light, p, n, v);
    let t = model.terms(&x, m, k, &mut Unrecorded);
    let sum = if SPECULAR && k.specular != Vec3::ZERO {
        t.sum()
    } else {
        t.ambient + t.diffuse
    };
    V8::select(defined, sum, V8::splat(Vec3::ZERO))
}

/// One light's terms at point `p` with unit normal `n` and unit view
/// vector `v`, and the light's sample there (None for ambient lights and
/// a light sitting at p).
#[inline]
pub fn evaluate(
    model: LightingModel,
    m: &PreparedMaterial,
    light: &PreparedLight,
    p: Vec3,
    n: Vec3,
    v: Vec3,
) -> (LightTerms, Option<LightSample>) {
    let k = constants(model, m, light);
    let terms = one_light(model, m, light, &k, p, n, v);
    (terms, light.sample(p))
}

/// [`light_terms`] of one point for a model known at run time.
fn one_light(
    model: LightingModel,
    m: &PreparedMaterial,
    light: &PreparedLight,
    k: &TermConstants,
    p: Vec3,
    n: Vec3,
    v: Vec3,
) -> LightTerms {
    with_model!(model, model => light_terms::<_, Scalar>(
        model,
        m,
        light,
        k,
        V8::splat(p),
        V8::splat(n),
        V8::splat(v),
    )
    .to_scalar())
}

/// [`shade`] with each light's term constants given (`constants[k]`
/// belongs to `lights[k]`), on one point: the scalar form of the Flat and
/// Gouraud lighting of a channel, whose constants are masked
/// (`docs/MODELS.md#channels`), which the renderer computes on its lanes
/// (`render::light_ahead`) and its tests hold to this.
#[cfg(test)]
pub(crate) fn shade_with(
    model: LightingModel,
    m: &PreparedMaterial,
    lights: &[PreparedLight],
    constants: &[TermConstants],
    eye: Vec3,
    p: Vec3,
    n: Vec3,
) -> Vec3 {
    with_model!(model, model => shade8::<_, Scalar, true>(
        model,
        m,
        lights,
        constants,
        eye,
        V8::splat(p),
        V8::splat(n),
    )
    .lane(0))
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

/// The final colour at p: the sum over all lights, each channel clamped to
/// [0, 1]. `n` must be unit (or zero); `eye` is the observer.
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
pub fn shade_traced<T: Trace>(
    model: LightingModel,
    m: &PreparedMaterial,
    lights: &[PreparedLight],
    eye: Vec3,
    p: Vec3,
    n: Vec3,
    trace: &mut T,
) -> Vec3 {
    with_model!(model, model => {
        let v = view_vector(eye, p);
        let mut sum = V8::<Scalar>::splat(Vec3::ZERO);
        for (i, light) in lights.iter().enumerate() {
            let k = constants_of(model, m, light);
            let (pl, nl, vl) = (V8::splat(p), V8::splat(n), V8::splat(v));
            let terms = light_terms::<_, Scalar>(model, m, light, &k, pl, nl, vl);
            trace.light(i, &terms.to_scalar(), light.sample(p).as_ref());
            sum = sum + terms.sum();
        }
        let sum = sum.lane(0);
        Vec3::new(clamp01(sum.x), clamp01(sum.y), clamp01(sum.z))
    })
}

/// The worked numbers of model `model` for one light at one point (None
/// for an ambient light or a light sitting at p, whose terms need none).
pub fn worked_steps(
    model: LightingModel,
    m: &PreparedMaterial,
    light: &PreparedLight,
    p: Vec3,
    n: Vec3,
    v: Vec3,
) -> Option<Steps> {
    let s = light.sample(p)?;
    let x = Local::<Scalar> {
        n: V8::splat(n),
        l: V8::splat(s.l),
        v: V8::splat(v),
        nl: V8::<Scalar>::splat(n).dot(V8::splat(s.l)),
        scale: crate::lanes::F8::splat(s.scale),
    };
    let w = Worked {
        x: &x,
        m,
        i: s.i,
        cl: light.colour,
    };
    let k = constants(model, m, light);
    let mut steps = Steps::default();
    with_model!(model, model => {
        model.terms(&x, m, &k, &mut steps);
        model.explain(&w, &mut steps);
    });
    Some(steps)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{defaults, Colour, Material};

    /// Lights of every kind, a coloured material, an eye and eight points
    /// with normals.
    fn fixture() -> (Vec<PreparedLight>, Material, Vec3, [Vec3; 8], [Vec3; 8]) {
        let mut lights = Vec::new();
        for (kind, at) in [
            (LightType::Point, Vec3::new(7.0, 8.0, 8.0)),
            (LightType::Spotlight, Vec3::new(5.0, 9.0, 5.0)),
            (LightType::Directional, Vec3::new(1.0, 9.0, 2.0)),
            (LightType::Ambient, Vec3::new(1.0, 1.0, 1.0)),
        ] {
            let mut l = defaults::light(kind, Vec3::splat(10.0));
            l.position = at;
            l.direction = Vec3::new(5.0, 1.0, 5.0) - at;
            lights.push(PreparedLight::new(&l));
        }
        let mat = Material {
            base_colour: Colour::new(200, 120, 40),
            spec_colour: Colour::new(250, 200, 150),
            alpha: 37,
            roughness: 0.3,
            minnaert_k: 0.7,
            bands: 4,
            ..Default::default()
        };
        let eye = Vec3::new(5.0, 3.0, 9.5);
        let p = std::array::from_fn(|i| {
            Vec3::new((3.0 + i as f32) * 0.5, 1.25, (4.0 + i as f32) * 0.3)
        });
        let n = std::array::from_fn(|i| {
            crate::lanes::normalize_or_zero(Vec3::new(
                (i as f32 - 4.0) * 0.2,
                0.8,
                (i as f32 - 1.0) * 0.1,
            ))
        });
        (lights, mat, eye, p, n)
    }

    /// The first `B::LANES` of `v` (repeated as needed) as lanes.
    fn lanes<B: Backend>(v: &[Vec3; 8]) -> V8<B> {
        use crate::lanes::F8;
        let mut c = [B::Floats::default(); 3];
        for (i, p) in (0..B::LANES).map(|i| (i, v[i % 8])) {
            c[0].as_mut()[i] = p.x;
            c[1].as_mut()[i] = p.y;
            c[2].as_mut()[i] = p.z;
        }
        V8 {
            x: F8::from_array(c[0]),
            y: F8::from_array(c[1]),
            z: F8::from_array(c[2]),
        }
    }

    /// shade8 on backend `B` under `model` (the value `lighting` names),
    /// each lane against the scalar shade.
    #[inline(always)]
    fn check_model<M: Model, B: Backend>(model: &M, lighting: LightingModel) {
        let (lights, mat, eye, p, n) = fixture();
        let m = PreparedMaterial::new(&mat, lighting);
        let (pl, nl) = (lanes::<B>(&p), lanes::<B>(&n));
        let k: Vec<_> = lights.iter().map(|l| constants_of(model, &m, l)).collect();
        let c = shade8::<M, B, true>(model, &m, &lights, &k, eye, pl, nl);
        for i in 0..B::LANES {
            let want = shade(lighting, &m, &lights, eye, p[i % 8], n[i % 8]);
            assert_eq!(c.lane(i), want, "{lighting:?} lane {i}");
        }
        // With ks = 0 the lanes leave the specular term out and give
        // the same bits as the scalar shade.
        let dull = PreparedMaterial::new(&Material { ks: 0.0, ..mat }, lighting);
        let k: Vec<_> = lights
            .iter()
            .map(|l| constants_of(model, &dull, l))
            .collect();
        let c = shade8::<M, B, false>(model, &dull, &lights, &k, eye, pl, nl);
        for i in 0..B::LANES {
            let want = shade(lighting, &dull, &lights, eye, p[i % 8], n[i % 8]);
            assert_eq!(c.lane(i), want, "{lighting:?} with ks = 0, lane {i}");
        }
    }

    #[inline(always)]
    fn check<B: Backend>() {
        for lighting in LightingModel::ALL {
            with_model!(lighting, model => check_model::<_, B>(model, lighting));
        }
    }

    #[test]
    fn every_lane_equals_the_scalar_shade() {
        check::<crate::lanes::Native>();
        check::<crate::lanes::Portable>();
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn every_avx_lane_equals_the_scalar_shade() {
        #[target_feature(enable = "avx2")]
        unsafe fn on_avx() {
            check::<crate::lanes::Avx>();
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            unsafe { on_avx() };
        } else {
            eprintln!("no AVX2 here: the AVX lanes are not tested");
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn every_avx512_lane_equals_the_scalar_shade() {
        use crate::lanes::{Cpu, InstructionSet};
        #[target_feature(enable = "avx2,avx512f,avx512vl,avx512bw,avx512dq")]
        unsafe fn on_avx512() {
            check::<crate::lanes::Avx512Wide>();
        }
        if Cpu::detect().isa() == InstructionSet::Avx512 {
            // SAFETY: the CPU has AVX-512 F/VL/BW/DQ.
            unsafe { on_avx512() };
        } else {
            eprintln!("no AVX-512 here: the sixteen lanes are not tested");
        }
    }
}
