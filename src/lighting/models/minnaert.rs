//! Minnaert (`docs/MODELS.md#minnaert`), after Minnaert (1941):
//! c = i·Cb·((N·L)⁺)^k·((N·V)⁺)^(k−1) ⊙ Cl, 0 where N·L ≤ 0 or N·V ≤ 0 —
//! except that at k = 1 the view factor is 0^0 = 1, so k = 1 is Lambert
//! everywhere, silhouettes included.

use glam::Vec3;

use super::{num, Descriptor, Formulas, Group, Model, Step, Steps, Worked};
use crate::lanes::{Backend, F8, V8};
use crate::lighting::params::Param;
use crate::lighting::terms::{Local, TermConstants, Terms};
use crate::lighting::shader::ShaderTerms;
use crate::lighting::PreparedMaterial;

/// Lambert's cosine raised to a power, with a view-dependent rim.
#[derive(Debug, Clone, Copy)]
pub struct Minnaert;

impl Model for Minnaert {
    const DESCRIPTOR: Descriptor = Descriptor {
        title: "Minnaert",
        name: "minnaert",
        aliases: &[],
        group: Group::RoughDiffuse,
        summary: "darkened or brightened rims: velvet and the Moon (k < 1), Lambert at k = 1",
        params: &[Param::BaseColour, Param::MinnaertK],
        defaults: &[],
        formulas: Formulas {
            ambient: None,
            diffuse: Some("max(0, N·L)^k · max(0, N·V)^(k − 1) · i · Cb ⊙ Cl"),
            specular: None,
        },
        colour: [160, 110, 210],
    };

    const SHADER: ShaderTerms = ShaderTerms {
        helpers: "",
        ambient: None,
        diffuse: Some(
            "\
    if (x.nl <= 0.0) { return vec3(0.0); } // no light on the far side
    float k = material.minnaert_k;
    // Where N·V ≤ 0 and k < 1, max(0, N·V)^(k − 1) is infinite: no light there.
    if (x.nv <= 0.0 && k < 1.0) { return vec3(0.0); }
    return power_f(x.nl, k) * power_f(max(0.0, x.nv), k - 1.0) * material.base_colour * x.light;",
        ),
        specular: None,
    };

    /// Cb ⊙ I ⊙ Cl.
    fn constants(m: &PreparedMaterial, radiance: Vec3) -> TermConstants {
        TermConstants {
            diffuse: m.base * radiance,
            ..Default::default()
        }
    }

    #[inline(always)]
    fn terms<B: Backend>(x: &Local<B>, m: &PreparedMaterial, k: &TermConstants) -> Terms<B> {
        let e = m.minnaert_k;
        // powf has no lane instruction: the same library call per lane.
        let light = x.nl.max0().map(|c| c.powf(e));
        // Where N·V ≤ 0 this is 0^(k − 1): 0 for k > 1, 1 for k = 1 and
        // infinite for k < 1, which the select below makes 0.
        let view = x.nv().max0().map(|c| c.powf(e - 1.0));
        let diffuse = V8::splat(k.diffuse).scale(light * view * x.scale);
        let finite = view.le(F8::splat(f32::MAX));
        Terms::select(x.lit().and(finite), Terms::diffuse(diffuse))
    }

    fn explain(w: &Worked<'_>) -> Steps {
        let k = w.m.minnaert_k;
        let mut s = Steps::default();
        s.quantity("k", "minnaert_k", k).quantity("N·V", "N·V", w.nv());
        let note = if w.nl() <= 0.0 {
            w.far_side()
        } else {
            (w.nv() <= 0.0 && k != 1.0)
                .then(|| "0 because N·V ≤ 0: the surface faces away from the eye".into())
        };
        s.diffuse = Some(Step::noted(
            format!(
                "max(0, {})^{} · max(0, {})^({} − 1) · {} · {}",
                num(w.nl()),
                num(k),
                num(w.nv()),
                num(k),
                w.i_text(),
                w.cb_cl()
            ),
            note,
        ));
        s
    }
}
