//! Toon, or cel shading (`docs/MODELS.md#toon`):
//! c = A + kd·i·Cb·q + ks·i·Cs·[((N·H)⁺)^alpha ≥ 0.5 and N·L > 0], all ⊙ Cl,
//! with q = min(B − 1, ⌊(N·L)⁺·B⌋)/(B − 1), B = bands; the highlight is 0
//! where N·V ≤ 0.

use glam::Vec3;

use super::base::{classic_constants, explain_ambient, AMBIENT};
use super::{num, Descriptor, Formulas, Group, Model, Record, Step, Steps, Worked};
use crate::lanes::{Backend, F8, V8};
use crate::lighting::params::Param;
use crate::lighting::terms::{power, Local, TermConstants, Terms};
use crate::lighting::shader::{ShaderTerms, CLASSIC_AMBIENT};
use crate::lighting::PreparedMaterial;

/// Flat bands of diffuse light and a hard-edged highlight.
#[derive(Debug, Clone, Copy)]
pub struct Toon;

/// The band q = min(B − 1, ⌊(N·L)⁺·B⌋)/(B − 1) of `bands` = B.
#[inline(always)]
pub fn band<B: Backend>(nl: F8<B>, bands: i32) -> F8<B> {
    let b = bands.max(2) as f32;
    let step = (nl.max0() * F8::splat(b)).floor();
    step.min(F8::splat(b - 1.0)) / F8::splat(b - 1.0)
}

impl Model for Toon {
    const DESCRIPTOR: Descriptor = Descriptor {
        title: "Toon",
        name: "toon",
        aliases: &["Cel"],
        group: Group::Stylised,
        summary: "cartoon shading: the diffuse light in a few flat bands and a hard highlight",
        params: &[
            Param::BaseColour,
            Param::SpecColour,
            Param::Ka,
            Param::Kd,
            Param::Ks,
            Param::Alpha,
            Param::Bands,
        ],
        defaults: &[],
        formulas: Formulas {
            ambient: Some(AMBIENT),
            diffuse: Some("kd · q · i · Cb ⊙ Cl"),
            specular: Some("ks · [max(0, N·H)^alpha ≥ 0.5 and N·L > 0] · i · Cs ⊙ Cl"),
        },
        colour: [255, 200, 40],
    };

    const SHADER: ShaderTerms = ShaderTerms {
        helpers: "",
        ambient: Some(CLASSIC_AMBIENT),
        diffuse: Some(
            "\
    // The band q = min(B − 1, ⌊max(0, N·L)·B⌋) / (B − 1), B = bands.
    float b = float(max(material.bands, 2));
    float q = min(b - 1.0, floor(max(0.0, x.nl) * b)) / (b - 1.0);
    return material.kd * q * material.base_colour * x.light;",
        ),
        specular: Some(
            "\
    if (x.nl <= 0.0 || x.nv <= 0.0) { return vec3(0.0); } // unlit or unseen: no highlight
    if (power(dot(x.n, half_vector(x)), material.alpha) < 0.5) { return vec3(0.0); } // outside the hard highlight
    return material.ks * material.spec_colour * x.light;",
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
        let ambient = V8::splat(k.ambient).scale(x.scale);
        let bands = m.integer(Param::Bands);
        let q = band(x.nl, bands);
        let diffuse = V8::splat(k.diffuse).scale(q * x.scale);
        let nh = x.n.dot(x.h());
        let p = power(nh, m.integer(Param::Alpha));
        r.scalar("B", "bands", F8::splat(bands as f32));
        r.scalar("q", "min(B − 1, ⌊max(0, N·L)·B⌋) / (B − 1)", q);
        r.scalar("max(0, N·H)^alpha", "compared with 0.5", p);
        let on = !F8::splat(0.5).gt(p);
        let highlight = V8::splat(k.specular).scale(x.scale);
        let zero = V8::splat(Vec3::ZERO);
        Terms {
            ambient,
            diffuse,
            specular: V8::select(on.and(x.lit_and_seen(x.nv())), highlight, zero),
        }
    }

    fn explain(&self, w: &Worked<'_>, s: &mut Steps) {
        s.specular_vector = Some("H");
        let (q, p) = (s.value("q"), s.value("max(0, N·H)^alpha"));
        explain_ambient(w, s);
        s.diffuse = Some(Step::noted(
            format!("{} · {} · {} · {}", num(w.m.number(Param::Kd)), num(q), w.i_text(), w.cb_cl()),
            w.far_side(),
        ));
        let note = w.unseen_or_unlit().or_else(|| {
            (p < 0.5).then(|| "0 because max(0, N·H)^alpha < 0.5: outside the highlight".into())
        });
        let on = if note.is_none() { 1 } else { 0 };
        s.specular = Some(Step::noted(
            format!("{} · {on} · {} · {}", num(w.m.number(Param::Ks)), w.i_text(), w.cs_cl()),
            note,
        ));
    }
}
