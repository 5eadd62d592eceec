//! Normalized (energy-conserving) Blinn-Phong
//! (`docs/MODELS.md#normalized-blinn-phong`):
//! c = A + kd·(N·L)⁺·i·Cb + ks·(alpha + 8)/8 · ((N·H)⁺)^alpha · (N·L)⁺ · i·Cs,
//! all ⊙ Cl, the specular term 0 where N·L ≤ 0 or N·V ≤ 0.

use crate::lighting::params::Param;
use glam::Vec3;

use super::base::{
    ambient_diffuse, classic_constants, explain_ambient_diffuse, AMBIENT, CLASSIC_PARAMS, DIFFUSE,
};
use super::{num, Descriptor, Formulas, Group, Model, Record, Step, Steps, Worked};
use crate::lanes::{Backend, F8, V8};
use crate::lighting::terms::{power, Local, TermConstants, Terms};
use crate::lighting::shader::{ShaderTerms, CLASSIC_AMBIENT, CLASSIC_DIFFUSE};
use crate::lighting::PreparedMaterial;

/// Blinn-Phong whose highlight keeps its energy as it narrows.
#[derive(Debug, Clone, Copy)]
pub struct NormalizedBlinnPhong;

/// The normalisation (alpha + 8) / 8.
pub fn normalisation(alpha: i32) -> f32 {
    (alpha as f32 + 8.0) / 8.0
}

impl Model for NormalizedBlinnPhong {
    const DESCRIPTOR: Descriptor = Descriptor {
        title: "Normalized-Blinn-Phong",
        name: "normalized-blinn-phong",
        aliases: &["Energy-Conserving-Blinn-Phong"],
        group: Group::Microfacet,
        summary: "Blinn-Phong scaled by (alpha + 8)/8, so a sharper highlight is brighter, not dimmer",
        params: CLASSIC_PARAMS,
        defaults: &[],
        formulas: Formulas {
            ambient: Some(AMBIENT),
            diffuse: Some(DIFFUSE),
            specular: Some("ks · (alpha + 8)/8 · max(0, N·H)^alpha · max(0, N·L) · i · Cs ⊙ Cl"),
        },
        colour: [250, 170, 60],
    };

    const SHADER: ShaderTerms = ShaderTerms {
        helpers: "",
        ambient: Some(CLASSIC_AMBIENT),
        diffuse: Some(CLASSIC_DIFFUSE),
        specular: Some(
            "\
    if (x.nl <= 0.0 || x.nv <= 0.0) { return vec3(0.0); } // unlit or unseen: no highlight
    float normalisation = (float(material.alpha) + 8.0) / 8.0;
    float lobe = normalisation * power(dot(x.n, half_vector(x)), material.alpha) * max(0.0, x.nl);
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
        let nh = x.n.dot(x.h());
        let alpha = m.integer(Param::Alpha);
        let scale = F8::splat(normalisation(alpha));
        r.scalar("(alpha + 8)/8", "the normalisation", scale);
        let lobe = scale * power(nh, alpha) * x.nl.max0();
        let highlight = V8::splat(k.specular).scale(lobe * x.scale);
        Terms {
            ambient,
            diffuse,
            specular: V8::select(x.lit_and_seen(x.nv()), highlight, V8::splat(Vec3::ZERO)),
        }
    }

    fn explain(&self, w: &Worked<'_>, s: &mut Steps) {
        s.specular_vector = Some("H");
        explain_ambient_diffuse(w, s);
        s.specular = Some(Step::noted(
            format!(
                "{} · {} · max(0, {})^{} · max(0, {}) · {} · {}",
                num(w.m.number(Param::Ks)),
                num(s.value("(alpha + 8)/8")),
                num(w.nh()),
                w.m.integer(Param::Alpha),
                num(w.nl()),
                w.i_text(),
                w.cs_cl()
            ),
            w.unseen_or_unlit(),
        ));
    }
}
