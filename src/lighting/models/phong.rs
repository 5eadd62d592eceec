//! Phong (`docs/MODELS.md#phong`):
//! c = (ka·i·Cb + kd·(N·L)⁺·i·Cb + ks·((R·V)⁺)^alpha·i·Cs) ⊙ Cl, the
//! specular term 0 where N·L ≤ 0 and 0^0 = 1.
//!
use crate::lighting::params::Param;
use glam::Vec3;

use super::base::{
    classic_constants, classic_specular_note, classic_terms, explain_ambient_diffuse, AMBIENT,
    CLASSIC_PARAMS, DIFFUSE,
};
use super::{num, Descriptor, Formulas, Group, Model, Record, Step, Steps, Worked};
use crate::lanes::Backend;
use crate::lighting::terms::{Local, TermConstants, Terms};
use crate::lighting::shader::{ShaderTerms, CLASSIC_AMBIENT, CLASSIC_DIFFUSE};
use crate::lighting::PreparedMaterial;

/// Phong's mirror-reflection highlight on an ambient and diffuse base.
#[derive(Debug, Clone, Copy)]
pub struct Phong;

impl Model for Phong {
    const DESCRIPTOR: Descriptor = Descriptor {
        title: "Phong",
        name: "phong",
        aliases: &[],
        group: Group::Classic,
        summary: "ambient and diffuse light with a highlight around the mirror direction R",
        params: CLASSIC_PARAMS,
        defaults: &[],
        formulas: Formulas {
            ambient: Some(AMBIENT),
            diffuse: Some(DIFFUSE),
            specular: Some("ks · max(0, R·V)^alpha · i · Cs ⊙ Cl"),
        },
        colour: [255, 90, 90],
    };

    const SHADER: ShaderTerms = ShaderTerms {
        helpers: "",
        ambient: Some(CLASSIC_AMBIENT),
        diffuse: Some(CLASSIC_DIFFUSE),
        specular: Some(
            "\
    if (x.nl <= 0.0) { return vec3(0.0); } // no highlight on the far side
    return material.ks * power(dot(mirror(x), x.v), material.alpha) * material.spec_colour * x.light;",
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
        _: &mut R,
    ) -> Terms<B> {
        classic_terms(x, m, k, x.r().dot(x.v))
    }

    fn explain(&self, w: &Worked<'_>, s: &mut Steps) {
        s.specular_vector = Some("R");
        explain_ambient_diffuse(w, s);
        s.specular = Some(Step::noted(
            format!(
                "{} · max(0, {})^{} · {} · {}",
                num(w.m.number(Param::Ks)),
                num(w.rv()),
                w.m.integer(Param::Alpha),
                w.i_text(),
                w.cs_cl()
            ),
            classic_specular_note(w),
        ));
    }
}
