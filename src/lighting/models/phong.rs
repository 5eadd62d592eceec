//! Phong (`docs/MODELS.md#phong`):
//! c = (ka·i·Cb + kd·(N·L)⁺·i·Cb + ks·((R·V)⁺)^alpha·i·Cs) ⊙ Cl, the
//! specular term 0 where N·L ≤ 0 and 0^0 = 1.
//!
//! Its ambient and diffuse terms ("A + kd·(N·L)⁺·i·Cb") are shared by the
//! models that add another highlight to them: [`ambient_diffuse`].

use glam::Vec3;

use super::{num, Descriptor, Formulas, Group, Model, Step, Steps, Worked};
use crate::lanes::{Backend, V8};
use crate::lighting::params::Param;
use crate::lighting::terms::{power, Local, TermConstants, Terms};
use crate::lighting::shader::{ShaderTerms, CLASSIC_AMBIENT, CLASSIC_DIFFUSE};
use crate::lighting::PreparedMaterial;

/// Phong's mirror-reflection highlight on an ambient and diffuse base.
#[derive(Debug, Clone, Copy)]
pub struct Phong;

/// The parameters of the ambient + diffuse base and a Phong-style highlight.
pub(super) const CLASSIC_PARAMS: &[Param] = &[
    Param::BaseColour,
    Param::SpecColour,
    Param::Ka,
    Param::Kd,
    Param::Ks,
    Param::Alpha,
];

/// ka·i·Cb ⊙ Cl, the ambient term of a non-ambient light.
pub(super) const AMBIENT: &str = "ka · i · Cb ⊙ Cl";
/// kd·(N·L)⁺·i·Cb ⊙ Cl.
pub(super) const DIFFUSE: &str = "kd · max(0, N·L) · i · Cb ⊙ Cl";

/// ka·Cb, kd·Cb and ks·Cs, each ⊙ I ⊙ Cl.
pub(super) fn classic_constants(m: &PreparedMaterial, radiance: Vec3) -> TermConstants {
    TermConstants {
        ambient: m.base * radiance * m.ka,
        diffuse: m.base * radiance * m.kd,
        specular: m.spec * radiance * m.ks,
        warm: Vec3::ZERO,
    }
}

/// A = ka·i·Cb ⊙ Cl and kd·(N·L)⁺·i·Cb ⊙ Cl.
#[inline(always)]
pub(super) fn ambient_diffuse<B: Backend>(x: &Local<B>, k: &TermConstants) -> (V8<B>, V8<B>) {
    let ambient = V8::splat(k.ambient).scale(x.scale);
    let diffuse = V8::splat(k.diffuse).scale(x.nl.max0() * x.scale);
    (ambient, diffuse)
}

/// The worked ambient and diffuse terms of [`ambient_diffuse`].
pub(super) fn explain_ambient_diffuse(w: &Worked<'_>, s: &mut Steps) {
    s.ambient = Some(Step::new(format!(
        "{} · {} · {}",
        num(w.m.ka),
        w.i_text(),
        w.cb_cl()
    )));
    s.diffuse = Some(Step::noted(
        format!(
            "{} · max(0, {}) · {} · {}",
            num(w.m.kd),
            num(w.nl()),
            w.i_text(),
            w.cb_cl()
        ),
        w.far_side(),
    ));
}

/// The note on a classic highlight: 0 on the far side, or alpha = 0.
pub(super) fn classic_specular_note(w: &Worked<'_>) -> Option<String> {
    if w.nl() <= 0.0 {
        Some("0 because N·L ≤ 0: no highlight on the far side".to_string())
    } else if w.m.alpha == 0 {
        Some("alpha = 0: the power counts as 1 (0^0 = 1)".to_string())
    } else {
        None
    }
}

/// The terms of Phong and Blinn-Phong, with `spec_dot` = R·V or N·H.
#[inline(always)]
pub(super) fn classic_terms<B: Backend>(
    x: &Local<B>,
    m: &PreparedMaterial,
    k: &TermConstants,
    spec_dot: crate::lanes::F8<B>,
) -> Terms<B> {
    let (ambient, diffuse) = ambient_diffuse(x, k);
    let highlight = V8::splat(k.specular).scale(power(spec_dot, m.alpha) * x.scale);
    Terms {
        ambient,
        diffuse,
        specular: V8::select(x.lit(), highlight, V8::splat(Vec3::ZERO)),
    }
}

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

    fn constants(m: &PreparedMaterial, radiance: Vec3) -> TermConstants {
        classic_constants(m, radiance)
    }

    #[inline(always)]
    fn terms<B: Backend>(x: &Local<B>, m: &PreparedMaterial, k: &TermConstants) -> Terms<B> {
        classic_terms(x, m, k, x.r().dot(x.v))
    }

    fn explain(w: &Worked<'_>) -> Steps {
        let mut s = Steps {
            specular_vector: Some("R"),
            ..Default::default()
        };
        explain_ambient_diffuse(w, &mut s);
        s.specular = Some(Step::noted(
            format!(
                "{} · max(0, {})^{} · {} · {}",
                num(w.m.ks),
                num(w.rv()),
                w.m.alpha,
                w.i_text(),
                w.cs_cl()
            ),
            classic_specular_note(w),
        ));
        s
    }
}
