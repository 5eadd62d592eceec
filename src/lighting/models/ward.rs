//! Isotropic Ward (`docs/MODELS.md#ward`), after Ward (1992):
//! c = A + kd·(N·L)⁺·i·Cb + ks·N·L·exp(−tan²θh/a²)/(4a²·√(N·L·N·V))·i·Cs,
//! all ⊙ Cl, the specular term 0 where N·L ≤ 0 or N·V ≤ 0;
//! a = max(roughness, 0.02), tan²θh = (1 − NH²)/NH².

use crate::lighting::params::Param;
use glam::Vec3;

use super::microfacet::MICROFACET_PARAMS;
use super::base::{
    ambient_diffuse, classic_constants, explain_ambient_diffuse, AMBIENT, DIFFUSE,
};
use super::{num, Descriptor, Formulas, Group, Model, Record, Step, Steps, Worked};
use crate::lanes::{Backend, F8, V8};
use crate::lighting::terms::{Local, TermConstants, Terms};
use crate::lighting::shader::{ShaderTerms, CLASSIC_AMBIENT, CLASSIC_DIFFUSE};
use crate::lighting::PreparedMaterial;

/// Ward's Gaussian-like lobe around H, measured from real surfaces.
#[derive(Debug, Clone, Copy)]
pub struct Ward;

/// tan²θh = (1 − NH²) / NH² at N·H = `nh`.
#[inline(always)]
fn tan2<B: Backend>(nh: F8<B>) -> F8<B> {
    let nh2 = nh * nh;
    (F8::splat(1.0) - nh2) / nh2
}

/// The lobe N·L · exp(−tan²θh / a²) / (4a² · √(N·L · N·V)), from tan²θh.
#[inline(always)]
fn lobe<B: Backend>(nl: F8<B>, nv: F8<B>, tan2: F8<B>, a: f32) -> F8<B> {
    let a2 = F8::splat(a * a);
    let e = (-(tan2 / a2)).exp();
    nl * e / (F8::splat(4.0) * a2 * (nl * nv).sqrt())
}

impl Model for Ward {
    const DESCRIPTOR: Descriptor = Descriptor {
        title: "Ward",
        name: "ward",
        aliases: &[],
        group: Group::Microfacet,
        summary: "an empirical highlight fitted to measured surfaces, Gaussian in the half-vector angle",
        params: MICROFACET_PARAMS,
        defaults: &[],
        formulas: Formulas {
            ambient: Some(AMBIENT),
            diffuse: Some(DIFFUSE),
            specular: Some("ks · N·L · exp(−tan²θh / a²) / (4a² · √(N·L · N·V)) · i · Cs ⊙ Cl"),
        },
        colour: [240, 100, 170],
    };

    const SHADER: ShaderTerms = ShaderTerms {
        helpers: "",
        ambient: Some(CLASSIC_AMBIENT),
        diffuse: Some(CLASSIC_DIFFUSE),
        specular: Some(
            "\
    if (x.nl <= 0.0 || x.nv <= 0.0) { return vec3(0.0); } // unlit or unseen: no highlight
    float a = max(material.roughness, 0.02);
    float a2 = a * a;
    float nh = dot(x.n, half_vector(x));
    // tan²θh, θh the angle between N and H.
    float tan2 = (1.0 - nh * nh) / (nh * nh);
    float lobe = x.nl * exp(-tan2 / a2) / (4.0 * a2 * sqrt(x.nl * x.nv));
    return material.ks * lobe * material.spec_colour * x.light;",
        ),
    };

    fn constants(&self, m: &PreparedMaterial, radiance: Vec3) -> TermConstants {
        classic_constants(m, radiance)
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
        let nv = x.nv();
        let nh = x.n.dot(x.h());
        let t2 = tan2(nh);
        let lobe = lobe(x.nl, nv, t2, m.rough());
        r.scalar("a", "max(roughness, 0.02)", F8::splat(m.rough()));
        r.scalar("N·V", "N·V", nv);
        r.scalar("N·H", "N·H", nh);
        r.scalar("tan²θh", "(1 − NH²) / NH²", t2);
        r.scalar("lobe", "N·L · exp(−tan²θh / a²) / (4a² · √(N·L · N·V))", lobe);
        let highlight = V8::splat(k.specular).scale(lobe * x.scale);
        Terms {
            ambient,
            diffuse,
            specular: V8::select(x.lit_and_seen(nv), highlight, V8::splat(Vec3::ZERO)),
        }
    }

    fn explain(&self, w: &Worked<'_>, s: &mut Steps) {
        s.specular_vector = Some("H");
        let l = s.value("lobe");
        explain_ambient_diffuse(w, s);
        s.specular = Some(Step::noted(
            format!("{} · {} · {} · {}", num(w.m.number(Param::Ks)), num(l), w.i_text(), w.cs_cl()),
            w.unseen_or_unlit(),
        ));
    }
}
