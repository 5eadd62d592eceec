//! Blinn-Phong (`docs/MODELS.md#blinn-phong`): Phong with ((N·H)⁺)^alpha in
//! place of ((R·V)⁺)^alpha.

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

/// Blinn's half-vector highlight on Phong's ambient and diffuse base.
#[derive(Debug, Clone, Copy)]
pub struct BlinnPhong;

impl Model for BlinnPhong {
    const DESCRIPTOR: Descriptor = Descriptor {
        title: "Blinn-Phong",
        name: "blinn-phong",
        aliases: &[],
        group: Group::Classic,
        summary: "Phong with the highlight measured by the half vector H: OpenGL's fixed-function light",
        params: CLASSIC_PARAMS,
        defaults: &[],
        formulas: Formulas {
            ambient: Some(AMBIENT),
            diffuse: Some(DIFFUSE),
            specular: Some("ks · max(0, N·H)^alpha · i · Cs ⊙ Cl"),
        },
        colour: [230, 120, 255],
    };

    const SHADER: ShaderTerms = ShaderTerms {
        helpers: "",
        ambient: Some(CLASSIC_AMBIENT),
        diffuse: Some(CLASSIC_DIFFUSE),
        specular: Some(
            "\
    if (x.nl <= 0.0) { return vec3(0.0); } // no highlight on the far side
    return material.ks * power(dot(x.n, half_vector(x)), material.alpha) * material.spec_colour * x.light;",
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
        classic_terms(x, m, k, x.n.dot(x.h()))
    }

    fn explain(&self, w: &Worked<'_>, s: &mut Steps) {
        s.specular_vector = Some("H");
        explain_ambient_diffuse(w, s);
        s.specular = Some(Step::noted(
            format!(
                "{} · max(0, {})^{} · {} · {}",
                num(w.m.number(Param::Ks)),
                num(w.nh()),
                w.m.integer(Param::Alpha),
                w.i_text(),
                w.cs_cl()
            ),
            classic_specular_note(w),
        ));
    }
}
