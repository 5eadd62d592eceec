//! Gooch cool-to-warm shading (`docs/MODELS.md#gooch`), after Gooch et al.
//! (1998): c = ((1 − t)·k_cool + t·k_warm)·i + ks·s·i·Cs, all ⊙ Cl, with
//! t = (1 + N·L)/2, k_cool = cool_colour + 0.2·Cb, k_warm = warm_colour + 0.6·Cb
//! and s = ((R·V)⁺)^alpha where N·L > 0 (and N·V > 0).

use glam::Vec3;

use super::{num, rgb, Descriptor, Formulas, Group, Model, Record, Step, Steps, Worked};
use crate::lanes::{Backend, F8, V8};
use crate::lighting::params::Param;
use crate::lighting::terms::{power, Local, TermConstants, Terms};
use crate::lighting::shader::ShaderTerms;
use crate::lighting::PreparedMaterial;

/// Technical illustration: shape shown by hue, cool away from the light.
#[derive(Debug, Clone, Copy)]
pub struct Gooch;

/// k_cool = cool_colour + 0.2·Cb and k_warm = warm_colour + 0.6·Cb.
pub fn tones(m: &PreparedMaterial) -> (Vec3, Vec3) {
    (m.colour(Param::CoolColour) + m.colour(Param::BaseColour) * 0.2, m.colour(Param::WarmColour) + m.colour(Param::BaseColour) * 0.6)
}

impl Model for Gooch {
    const DESCRIPTOR: Descriptor = Descriptor {
        title: "Gooch",
        name: "gooch",
        aliases: &[],
        group: Group::Stylised,
        summary: "technical illustration: warm towards the light, cool away from it, never black",
        params: &[
            Param::BaseColour,
            Param::SpecColour,
            Param::Ks,
            Param::Alpha,
            Param::CoolColour,
            Param::WarmColour,
        ],
        defaults: &[],
        formulas: Formulas {
            ambient: None,
            diffuse: Some("((1 − t) · k_cool + t · k_warm) · i ⊙ Cl"),
            specular: Some("ks · max(0, R·V)^alpha · i · Cs ⊙ Cl"),
        },
        colour: [110, 140, 255],
    };

    const SHADER: ShaderTerms = ShaderTerms {
        helpers: "",
        ambient: None,
        diffuse: Some(
            "\
    vec3 k_cool = material.cool_colour + 0.2 * material.base_colour;
    vec3 k_warm = material.warm_colour + 0.6 * material.base_colour;
    float t = (1.0 + x.nl) * 0.5;
    return ((1.0 - t) * k_cool + t * k_warm) * x.light;",
        ),
        specular: Some(
            "\
    if (x.nl <= 0.0 || x.nv <= 0.0) { return vec3(0.0); } // unlit or unseen: no highlight
    return material.ks * power(dot(mirror(x), x.v), material.alpha) * material.spec_colour * x.light;",
        ),
    };

    /// k_cool, k_warm and ks·Cs, each ⊙ I ⊙ Cl.
    fn constants(&self, m: &PreparedMaterial, radiance: Vec3) -> TermConstants {
        let (cool, warm) = tones(m);
        TermConstants {
            ambient: Vec3::ZERO,
            diffuse: cool * radiance,
            specular: m.colour(Param::SpecColour) * radiance * m.number(Param::Ks),
            warm: warm * radiance,
        }
    }

    #[inline(always)]
    fn terms<B: Backend, R: Record<B>>(
        &self,
        x: &Local<B>,
        m: &PreparedMaterial,
        k: &TermConstants,
        r: &mut R,
    ) -> Terms<B> {
        let one = F8::splat(1.0);
        let t = (one + x.nl) * F8::splat(0.5);
        r.scalar("t", "(1 + N·L) / 2", t);
        if R::KEEPS {
            let (cool, warm) = tones(m);
            r.colour("k_cool", "cool_colour + 0.2·Cb", V8::splat(cool));
            r.colour("k_warm", "warm_colour + 0.6·Cb", V8::splat(warm));
        }
        let blend = V8::splat(k.diffuse).scale(one - t) + V8::splat(k.warm).scale(t);
        let highlight = V8::splat(k.specular).scale(power(x.r().dot(x.v), m.integer(Param::Alpha)) * x.scale);
        let zero = V8::splat(Vec3::ZERO);
        Terms {
            ambient: zero,
            diffuse: blend.scale(x.scale),
            specular: V8::select(x.lit_and_seen(x.nv()), highlight, zero),
        }
    }

    fn explain(&self, w: &Worked<'_>, s: &mut Steps) {
        s.specular_vector = Some("R");
        let (t, cool, warm) = (s.value("t"), s.value3("k_cool"), s.value3("k_warm"));
        s.diffuse = Some(Step::new(format!(
            "((1 − {}) · {} + {} · {}) · {} ⊙ {}",
            num(t),
            rgb(cool.to_array()),
            num(t),
            rgb(warm.to_array()),
            w.i_text(),
            rgb(w.cl.to_array())
        )));
        s.specular = Some(Step::noted(
            format!(
                "{} · max(0, {})^{} · {} · {}",
                num(w.m.number(Param::Ks)),
                num(w.rv()),
                w.m.integer(Param::Alpha),
                w.i_text(),
                w.cs_cl()
            ),
            w.unseen_or_unlit(),
        ));
    }
}
