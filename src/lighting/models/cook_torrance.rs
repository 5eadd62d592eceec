//! Cook-Torrance with the Beckmann distribution
//! (`docs/MODELS.md#cook-torrance`), after Cook and Torrance (1982):
//! c = A + kd·(N·L)⁺·i·Cb + ks·π·D·G·F/(4·N·V)·i, all ⊙ Cl, the specular
//! term 0 where N·L ≤ 0 or N·V ≤ 0; m = max(roughness, 0.02),
//! D = exp((NH² − 1)/(m²·NH²))/(π·m²·NH⁴), G = min(1, 2·NH·NV/VH, 2·NH·NL/VH),
//! F = Cs + (1 − Cs)(1 − VH)⁵ (Schlick).
//!
//! The Fresnel term [`schlick`] is shared with GGX.

use glam::Vec3;

use super::phong::{ambient_diffuse, classic_constants, explain_ambient_diffuse, AMBIENT, DIFFUSE};
use super::{num, rgb, Descriptor, Formulas, Group, Model, Step, Steps, Worked};
use crate::lanes::{Backend, Scalar, F8, V8};
use crate::lighting::params::Param;
use crate::lighting::terms::{Local, TermConstants, Terms};
use crate::lighting::shader::{ShaderTerms, CLASSIC_AMBIENT, CLASSIC_DIFFUSE};
use crate::lighting::PreparedMaterial;

/// Beckmann microfacets with V-cavity shadowing and Schlick's Fresnel.
#[derive(Debug, Clone, Copy)]
pub struct CookTorrance;

/// The parameters of the microfacet models.
pub(super) const MICROFACET_PARAMS: &[Param] = &[
    Param::BaseColour,
    Param::SpecColour,
    Param::Ka,
    Param::Kd,
    Param::Ks,
    Param::Roughness,
];

/// The constants of the microfacet models: ka·Cb and kd·Cb ⊙ I ⊙ Cl, and
/// ks ⊙ I ⊙ Cl for the specular term (Cs enters through F).
pub(super) fn microfacet_constants(m: &PreparedMaterial, radiance: Vec3) -> TermConstants {
    TermConstants {
        specular: radiance * m.ks,
        ..classic_constants(m, radiance)
    }
}

/// Schlick's Fresnel F = Cs + (1 − Cs)(1 − V·H)⁵, per channel.
#[inline(always)]
pub fn schlick<B: Backend>(cs: Vec3, vh: F8<B>) -> V8<B> {
    let f5 = (F8::splat(1.0) - vh).max0().powi(5);
    V8::splat(cs) + V8::splat(Vec3::ONE - cs).scale(f5)
}

/// The Beckmann distribution D of width `m` at N·H = `nh`.
#[inline(always)]
pub fn beckmann<B: Backend>(nh: F8<B>, m: f32) -> F8<B> {
    let m2 = F8::splat(m * m);
    let nh2 = nh * nh;
    let e = ((nh2 - F8::splat(1.0)) / (m2 * nh2)).exp();
    e / (F8::splat(std::f32::consts::PI) * m2 * nh2 * nh2)
}

/// The V-cavity geometry term G = min(1, 2·NH·NV/VH, 2·NH·NL/VH).
#[inline(always)]
pub fn v_cavity<B: Backend>(nh: F8<B>, nv: F8<B>, nl: F8<B>, vh: F8<B>) -> F8<B> {
    let two_nh = F8::splat(2.0) * nh;
    F8::splat(1.0)
        .min(two_nh * nv / vh)
        .min(two_nh * nl / vh)
}

/// A microfacet highlight ks·π·D·G·F/(4·N·V)·i ⊙ Cl, 0 where N·L ≤ 0 or
/// N·V ≤ 0.
#[inline(always)]
pub(super) fn microfacet_specular<B: Backend>(
    x: &Local<B>,
    k: &TermConstants,
    nv: F8<B>,
    d_g: F8<B>,
    f: V8<B>,
) -> V8<B> {
    let s = F8::splat(std::f32::consts::PI) * d_g / (F8::splat(4.0) * nv) * x.scale;
    let highlight = (f * V8::splat(k.specular)).scale(s);
    V8::select(x.lit_and_seen(nv), highlight, V8::splat(Vec3::ZERO))
}

/// The worked specular term of a microfacet model with D, G and F.
pub(super) fn explain_microfacet(w: &Worked<'_>, s: &mut Steps, d: f32, g: f32, f: Vec3) {
    s.quantity3("F", "Cs + (1 − Cs)(1 − V·H)⁵", f);
    s.specular = Some(Step::noted(
        format!(
            "{} · π · {} · {} · {} / (4 · {}) · {} · {}",
            num(w.m.ks),
            num(d),
            num(g),
            rgb(f.to_array()),
            num(w.nv()),
            w.i_text(),
            rgb(w.cl.to_array())
        ),
        w.unseen_or_unlit(),
    ));
}

impl Model for CookTorrance {
    const DESCRIPTOR: Descriptor = Descriptor {
        title: "Cook-Torrance",
        name: "cook-torrance",
        aliases: &[],
        group: Group::Microfacet,
        summary: "a physically based highlight from Beckmann-distributed microfacets, with Fresnel",
        params: MICROFACET_PARAMS,
        defaults: &[],
        formulas: Formulas {
            ambient: Some(AMBIENT),
            diffuse: Some(DIFFUSE),
            specular: Some("ks · π · D · G · F / (4 · N·V) · i ⊙ Cl"),
        },
        colour: [60, 200, 200],
    };

    const SHADER: ShaderTerms = ShaderTerms {
        helpers: "\
// The Beckmann distribution D of width m at N·H = nh.
float beckmann(float nh, float m) {
    float m2 = m * m;
    float nh2 = nh * nh;
    return exp((nh2 - 1.0) / (m2 * nh2)) / (PI * m2 * nh2 * nh2);
}

// The V-cavity geometry term G = min(1, 2·NH·NV/VH, 2·NH·NL/VH).
float v_cavity(float nh, float nv, float nl, float vh) {
    return min(1.0, min(2.0 * nh * nv / vh, 2.0 * nh * nl / vh));
}
",
        ambient: Some(CLASSIC_AMBIENT),
        diffuse: Some(CLASSIC_DIFFUSE),
        specular: Some(
            "\
    if (x.nl <= 0.0 || x.nv <= 0.0) { return vec3(0.0); } // unlit or unseen: no highlight
    vec3 h = half_vector(x);
    float nh = dot(x.n, h);
    float vh = dot(x.v, h);
    float m = max(material.roughness, 0.02);
    float d = beckmann(nh, m);
    float g = v_cavity(nh, x.nv, x.nl, vh);
    vec3 f = schlick(material.spec_colour, vh);
    return material.ks * PI * d * g / (4.0 * x.nv) * f * x.light;",
        ),
    };

    fn constants(m: &PreparedMaterial, radiance: Vec3) -> TermConstants {
        microfacet_constants(m, radiance)
    }

    #[inline(always)]
    fn terms<B: Backend>(x: &Local<B>, m: &PreparedMaterial, k: &TermConstants) -> Terms<B> {
        let (ambient, diffuse) = ambient_diffuse(x, k);
        let h = x.h();
        let (nv, nh, vh) = (x.nv(), x.n.dot(h), x.v.dot(h));
        let d_g = beckmann(nh, m.rough()) * v_cavity(nh, nv, x.nl, vh);
        let specular = microfacet_specular(x, k, nv, d_g, schlick(m.spec, vh));
        Terms {
            ambient,
            diffuse,
            specular,
        }
    }

    fn explain(w: &Worked<'_>) -> Steps {
        let mut s = Steps {
            specular_vector: Some("H"),
            ..Default::default()
        };
        let one = |v: f32| F8::<Scalar>::splat(v);
        let (nh, nv, nl, vh) = (w.nh(), w.nv(), w.nl(), w.vh());
        let m = w.m.rough();
        let d = beckmann(one(nh), m).get(0);
        let g = v_cavity(one(nh), one(nv), one(nl), one(vh)).get(0);
        let f = schlick::<Scalar>(w.m.spec, one(vh)).lane(0);
        s.quantity("m", "max(roughness, 0.02)", m)
            .quantity("N·V", "N·V", nv)
            .quantity("N·H", "N·H", nh)
            .quantity("V·H", "V·H", vh)
            .quantity("D", "exp((NH² − 1)/(m²·NH²)) / (π·m²·NH⁴)", d)
            .quantity("G", "min(1, 2·NH·NV/VH, 2·NH·NL/VH)", g);
        explain_ambient_diffuse(w, &mut s);
        explain_microfacet(w, &mut s, d, g, f);
        s
    }
}
