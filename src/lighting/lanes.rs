//! The lighting models of SPEC §5 and §6 for a register of points at once
//! (8 lanes, or 16 on AVX-512): the renderer's per-pixel path for Phong
//! shading.
//!
//! Each function performs, lane by lane, exactly the operations of its
//! scalar counterpart in [`super::light`] and [`super::models`], in the same
//! order, so every lane equals what [`super::shade`] gives for that point —
//! and so what `explain` reports (computed with the scalar functions) is
//! bit for bit what the pixel got.

use glam::Vec3;

use super::light::PreparedLight;
use super::models::{PreparedMaterial, TermConstants};
use crate::lanes::{Backend, F8, M8, V8};
use crate::scene::{Falloff, LightType, LightingModel};

/// The lighting model with index `MODEL` in [`LightingModel::ALL`]: the
/// lane shaders take the model as a constant, so each model compiles to
/// straight-line code.
#[inline(always)]
pub const fn model_of(model: u8) -> LightingModel {
    LightingModel::ALL[model as usize]
}

/// The index of `model` in [`LightingModel::ALL`].
pub fn model_index(model: LightingModel) -> u8 {
    LightingModel::ALL
        .iter()
        .position(|&m| m == model)
        .unwrap_or(0) as u8
}

/// L, the intensity scale (i = I·scale) and where the light is defined, for
/// the lanes' points: [`PreparedLight::sample`] lane by lane.
#[inline(always)]
fn sample8<B: Backend>(light: &PreparedLight, p: V8<B>) -> (V8<B>, F8<B>, M8<B>) {
    match light.kind {
        // Directional: L = −direction, i = I (SPEC §5).
        LightType::Directional | LightType::Ambient => (
            V8::splat(-light.direction),
            F8::splat(1.0),
            M8::uniform(true),
        ),
        LightType::Point | LightType::Spotlight => {
            let to_light = V8::splat(light.position) - p;
            let d2 = to_light.dot(to_light);
            let defined = !d2.le(F8::splat(1e-12));
            let r = d2.rsqrt();
            let l = to_light.scale(r);
            // Point: i = I · att(d) (SPEC §5).
            let mut scale = match light.falloff {
                Falloff::InverseSquare => r * r,
                Falloff::InverseLinear => r,
                Falloff::None => F8::splat(1.0),
            };
            if light.kind == LightType::Spotlight {
                // Spot: times the cone factor of θ, cos θ = −L·direction (SPEC §5).
                let cos_theta = -l.dot(V8::splat(light.direction));
                let cone = ((cos_theta - F8::splat(light.cos_outer)) * F8::splat(light.cone_scale))
                    .clamp01();
                scale = scale * cone;
            }
            (l, scale, defined)
        }
    }
}

/// The clamped colour at the lanes' points (SPEC §6): [`super::shade`] lane by
/// lane for the model `MODEL` ([`model_of`]). `constants[k]` are the
/// [`TermConstants`] of `lights[k]` on `m`.
#[inline(always)]
pub fn shade8<const MODEL: u8, B: Backend>(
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
        sum = sum + light_terms8::<MODEL, B>(m, light, k, p, n, v);
    }
    sum.clamp01()
}

/// One light's ambient + diffuse + specular at the lanes' points, as
/// [`super::models::evaluate`] and [`super::models::LightTerms::sum`] compute it.
#[inline(always)]
fn light_terms8<const MODEL: u8, B: Backend>(
    m: &PreparedMaterial,
    light: &PreparedLight,
    k: &TermConstants,
    p: V8<B>,
    n: V8<B>,
    v: V8<B>,
) -> V8<B> {
    let zero = V8::splat(Vec3::ZERO);
    if light.kind == LightType::Ambient {
        // An ambient light: ka · I · Cb ⊙ Cl in every model (SPEC §6).
        return (V8::splat(k.ambient) + zero) + zero;
    }
    let (l, scale, defined) = sample8(light, p);
    let n_dot_l = n.dot(l);
    let terms = match model_of(MODEL) {
        // Lambert: max(0, N·L) · i · Cb ⊙ Cl.
        LightingModel::Lambert => {
            let diffuse = V8::splat(k.diffuse).scale(n_dot_l.max0() * scale);
            (zero + diffuse) + zero
        }
        // Half-Lambert: [(N·L)·kd + (1 − kd)]² · i · Cb ⊙ Cl.
        LightingModel::HalfLambert => {
            let wrap = (n_dot_l * F8::splat(m.kd) + F8::splat(1.0 - m.kd)).max0();
            let diffuse = V8::splat(k.diffuse).scale(wrap * wrap * scale);
            (zero + diffuse) + zero
        }
        // Phong (R·V) and Blinn-Phong (N·H): ambient + diffuse + specular.
        model => {
            let spec_dot = if model == LightingModel::Phong {
                let r = n.scale(F8::splat(2.0) * n_dot_l) - l;
                r.dot(v)
            } else {
                let h = (l + v).normalize_or_zero();
                n.dot(h)
            };
            // max(0, x)^alpha, 0^0 = 1.
            let power = spec_dot.max0().powi(m.alpha.max(0) as u32);
            let lit = n_dot_l.gt(F8::splat(0.0));
            let specular = V8::select(lit, V8::splat(k.specular).scale(power * scale), zero);
            let ambient = V8::splat(k.ambient).scale(scale);
            let diffuse = V8::splat(k.diffuse).scale(n_dot_l.max0() * scale);
            (ambient + diffuse) + specular
        }
    };
    V8::select(defined, terms, zero)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lighting::shade;
    use crate::scene::{defaults, Colour, Material};

    /// Lights of every kind, a coloured material, an eye and eight points
    /// with normals.
    fn fixture() -> (
        Vec<PreparedLight>,
        PreparedMaterial,
        Vec3,
        [Vec3; 8],
        [Vec3; 8],
    ) {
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
            alpha: 37,
            ..Default::default()
        };
        let m = PreparedMaterial::new(&mat);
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
        (lights, m, eye, p, n)
    }

    /// The first `B::LANES` of `v` (repeated as needed) as lanes.
    fn lanes<B: Backend>(v: &[Vec3; 8]) -> V8<B> {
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

    /// shade8 on backend `B` for every model, each lane against the scalar shade.
    #[inline(always)]
    fn check<B: Backend>() {
        let (lights, m, eye, p, n) = fixture();
        let (pl, nl) = (lanes::<B>(&p), lanes::<B>(&n));
        for model in LightingModel::ALL {
            let k: Vec<_> = lights
                .iter()
                .map(|l| TermConstants::new(model, &m, l))
                .collect();
            let c = match model_index(model) {
                0 => shade8::<0, B>(&m, &lights, &k, eye, pl, nl),
                1 => shade8::<1, B>(&m, &lights, &k, eye, pl, nl),
                2 => shade8::<2, B>(&m, &lights, &k, eye, pl, nl),
                _ => shade8::<3, B>(&m, &lights, &k, eye, pl, nl),
            };
            for i in 0..B::LANES {
                let want = shade(model, &m, &lights, eye, p[i % 8], n[i % 8]);
                assert_eq!(c.lane(i), want, "{model:?} lane {i}");
            }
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
        use crate::lanes::InstructionSet;
        #[target_feature(enable = "avx2,avx512f,avx512vl,avx512bw,avx512dq")]
        unsafe fn on_avx512() {
            check::<crate::lanes::Avx512Wide>();
        }
        if InstructionSet::detect() == InstructionSet::Avx512 {
            // SAFETY: the CPU has AVX-512 F/VL/BW/DQ.
            unsafe { on_avx512() };
        } else {
            eprintln!("no AVX-512 here: the sixteen lanes are not tested");
        }
    }
}
