//! GGX, the Trowbridge-Reitz distribution (`docs/MODELS.md#ggx`), with the
//! separable Smith shadowing of Walter et al. (2007): as Cook-Torrance with
//! a = max(roughness, 0.02)², D = a²/(π·(NH²·(a² − 1) + 1)²),
//! G = G1(N·L)·G1(N·V), G1(x) = 2x/(x + √(a² + (1 − a²)x²)).

use glam::Vec3;

use super::microfacet::{
    explain_microfacet, fresnel, microfacet_constants, record_dots, microfacet_specular, MICROFACET_PARAMS,
};
use super::base::{ambient_diffuse, explain_ambient_diffuse, AMBIENT, DIFFUSE};
use super::{Descriptor, Formulas, Group, Model, Record, Steps, Worked};
use crate::lanes::{Backend, F8};
use crate::lighting::terms::{Local, TermConstants, Terms};
use crate::lighting::shader::{ShaderTerms, CLASSIC_AMBIENT, CLASSIC_DIFFUSE};
use crate::lighting::PreparedMaterial;

/// Trowbridge-Reitz microfacets: a long-tailed highlight.
#[derive(Debug, Clone, Copy)]
pub struct Ggx;

/// The Trowbridge-Reitz distribution D with a² = `a2` at N·H = `nh`.
#[inline(always)]
pub fn trowbridge_reitz<B: Backend>(nh: F8<B>, a2: f32) -> F8<B> {
    let t = nh * nh * F8::splat(a2 - 1.0) + F8::splat(1.0);
    F8::splat(a2) / (F8::splat(std::f32::consts::PI) * t * t)
}

/// Smith's G1(x) = 2x/(x + √(a² + (1 − a²)x²)).
#[inline(always)]
pub fn smith_g1<B: Backend>(x: F8<B>, a2: f32) -> F8<B> {
    let root = (F8::splat(a2) + F8::splat(1.0 - a2) * x * x).sqrt();
    F8::splat(2.0) * x / (x + root)
}

impl Model for Ggx {
    const DESCRIPTOR: Descriptor = Descriptor {
        title: "GGX",
        name: "ggx",
        aliases: &["Trowbridge-Reitz"],
        group: Group::Microfacet,
        summary: "the microfacet highlight of today's game engines: a bright core with a long soft tail",
        params: MICROFACET_PARAMS,
        defaults: &[],
        formulas: Formulas {
            ambient: Some(AMBIENT),
            diffuse: Some(DIFFUSE),
            specular: Some("ks · π · D · G · F / (4 · N·V) · i ⊙ Cl"),
        },
        colour: [120, 230, 60],
    };

    const SHADER: ShaderTerms = ShaderTerms {
        helpers: "\
// The Trowbridge-Reitz (GGX) distribution D at N·H = nh, a² = a2.
float trowbridge_reitz(float nh, float a2) {
    float t = nh * nh * (a2 - 1.0) + 1.0;
    return a2 / (PI * t * t);
}

// Smith's masking term G1(c) = 2c / (c + √(a² + (1 − a²)c²)).
float smith_g1(float c, float a2) {
    return 2.0 * c / (c + sqrt(a2 + (1.0 - a2) * c * c));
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
    // a = r², r = max(roughness, 0.02).
    float r = max(material.roughness, 0.02);
    float a2 = r * r * r * r;
    float d = trowbridge_reitz(nh, a2);
    float g = smith_g1(x.nl, a2) * smith_g1(x.nv, a2);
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
        let a = m.rough() * m.rough();
        let a2 = a * a;
        let h = x.h();
        let (nv, nh, vh) = (x.nv(), x.n.dot(h), x.v.dot(h));
        r.scalar("a", "max(roughness, 0.02)²", F8::splat(a));
        record_dots(r, nv, nh, vh);
        let d = trowbridge_reitz(nh, a2);
        let (gl, gv) = (smith_g1(x.nl, a2), smith_g1(nv, a2));
        let g = gl * gv;
        r.scalar("D", "a² / (π·(NH²·(a² − 1) + 1)²)", d);
        r.scalar("G1(N·L)", "2x / (x + √(a² + (1 − a²)x²)), x = N·L", gl);
        r.scalar("G1(N·V)", "the same with x = N·V", gv);
        r.scalar("G", "G1(N·L) · G1(N·V)", g);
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
