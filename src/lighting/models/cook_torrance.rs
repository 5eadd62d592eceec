//! Cook-Torrance with the Beckmann distribution
//! (`docs/MODELS.md#cook-torrance`), after Cook and Torrance (1982):
//! c = A + kd·(N·L)⁺·i·Cb + ks·π·D·G·F/(4·N·V)·i, all ⊙ Cl, the specular
//! term 0 where N·L ≤ 0 or N·V ≤ 0; m = max(roughness, 0.02),
//! D = exp((NH² − 1)/(m²·NH²))/(π·m²·NH⁴), G = min(1, 2·NH·NV/VH, 2·NH·NL/VH),
//! F = Cs + (1 − Cs)(1 − VH)⁵ (Schlick).
//!
use glam::Vec3;

use super::base::{ambient_diffuse, explain_ambient_diffuse, AMBIENT, DIFFUSE};
use super::microfacet::{
    explain_microfacet, fresnel, microfacet_constants, record_dots, microfacet_specular, MICROFACET_PARAMS,
};
use super::{Descriptor, Formulas, Group, Model, Record, Steps, Worked};
use crate::lanes::{Backend, F8};
use crate::lighting::terms::{Local, TermConstants, Terms};
use crate::lighting::shader::{ShaderTerms, CLASSIC_AMBIENT, CLASSIC_DIFFUSE};
use crate::lighting::PreparedMaterial;

/// Beckmann microfacets with V-cavity shadowing and Schlick's Fresnel.
#[derive(Debug, Clone, Copy)]
pub struct CookTorrance;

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

    fn constants(&self, m: &PreparedMaterial, radiance: Vec3) -> TermConstants {
        microfacet_constants(m, radiance)
    }

    #[inline(always)]
    fn terms<B: Backend, R: Record<B>>(
        &self,
        x: &Local<B>,
        m: &PreparedMaterial,
        k: &TermConstants,
        r: &mut R,
    ) -> Terms<B> {
        let (ambient, diffuse) = ambient_diffuse(x, k);
        let h = x.h();
        let (nv, nh, vh) = (x.nv(), x.n.dot(h), x.v.dot(h));
        r.scalar("m", "max(roughness, 0.02)", F8::splat(m.rough()));
        record_dots(r, nv, nh, vh);
        let d = beckmann(nh, m.rough());
        let g = v_cavity(nh, nv, x.nl, vh);
        r.scalar("D", "exp((NH² − 1)/(m²·NH²)) / (π·m²·NH⁴)", d);
        r.scalar("G", "min(1, 2·NH·NV/VH, 2·NH·NL/VH)", g);
        let f = fresnel(m, vh, r);
        let specular = microfacet_specular(x, k, nv, d * g, f);
        Terms {
            ambient,
            diffuse,
            specular,
        }
    }

    fn explain(&self, w: &Worked<'_>, s: &mut Steps) {
        s.specular_vector = Some("H");
        explain_ambient_diffuse(w, s);
        explain_microfacet(w, s);
    }
}
