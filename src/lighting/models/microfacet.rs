//! What the microfacet models (Cook-Torrance, GGX, and Ward's parameters)
//! share (`docs/MODELS.md#cook-torrance`): their parameters, constants,
//! Schlick's Fresnel and the highlight ks·π·D·G·F/(4·N·V)·i ⊙ Cl.

use glam::Vec3;

use super::base::classic_constants;
use super::{num, rgb, Record, Step, Steps, Worked};
use crate::lanes::{Backend, F8, V8};
use crate::lighting::params::Param;
use crate::lighting::terms::{Local, TermConstants};
use crate::lighting::PreparedMaterial;

/// The parameters of the microfacet models.
pub(super) const MICROFACET_PARAMS: &[Param] = &[
    Param::BaseColour,
    Param::SpecColour,
    Param::Ka,
    Param::Kd,
    Param::Ks,
    Param::Roughness,
];

/// The constants of the microfacet models: ka·Cb and kd·Cb ⊙ I ⊙ Cl, and
/// ks ⊙ I ⊙ Cl for the specular term (Cs enters through F).
pub(super) fn microfacet_constants(m: &PreparedMaterial, radiance: Vec3) -> TermConstants {
    TermConstants {
        specular: radiance * m.number(Param::Ks),
        ..classic_constants(m, radiance)
    }
}

/// Schlick's Fresnel F = Cs + (1 − Cs)(1 − V·H)⁵, per channel.
#[inline(always)]
pub fn schlick<B: Backend>(cs: Vec3, vh: F8<B>) -> V8<B> {
    let f5 = (F8::splat(1.0) - vh).max0().powi(5);
    V8::splat(cs) + V8::splat(Vec3::ONE - cs).scale(f5)
}

/// A microfacet highlight ks·π·D·G·F/(4·N·V)·i ⊙ Cl, 0 where N·L ≤ 0 or
/// N·V ≤ 0.
#[inline(always)]
pub(super) fn microfacet_specular<B: Backend>(
    x: &Local<B>,
    k: &TermConstants,
    nv: F8<B>,
    d_g: F8<B>,
    f: V8<B>,
) -> V8<B> {
    let s = F8::splat(std::f32::consts::PI) * d_g / (F8::splat(4.0) * nv) * x.scale;
    let highlight = (f * V8::splat(k.specular)).scale(s);
    V8::select(x.lit_and_seen(nv), highlight, V8::splat(Vec3::ZERO))
}

/// Records N·V, N·H and V·H, the dot products of the microfacet models.
#[inline(always)]
pub(super) fn record_dots<B: Backend, R: Record<B>>(r: &mut R, nv: F8<B>, nh: F8<B>, vh: F8<B>) {
    r.scalar("N·V", "N·V", nv);
    r.scalar("N·H", "N·H", nh);
    r.scalar("V·H", "V·H", vh);
}

/// Schlick's F of the material's Cs at V·H = `vh`, recorded.
#[inline(always)]
pub(super) fn fresnel<B: Backend, R: Record<B>>(
    m: &PreparedMaterial,
    vh: F8<B>,
    r: &mut R,
) -> V8<B> {
    let f = schlick(m.colour(Param::SpecColour), vh);
    r.colour("F", "Cs + (1 − Cs)(1 − V·H)⁵", f);
    f
}

/// The worked specular term of a microfacet model, from the D, G and F
/// its terms recorded.
pub(super) fn explain_microfacet(w: &Worked<'_>, s: &mut Steps) {
    let (d, g, f) = (s.value("D"), s.value("G"), s.value3("F"));
    s.specular = Some(Step::noted(
        format!(
            "{} · π · {} · {} · {} / (4 · {}) · {} · {}",
            num(w.m.number(Param::Ks)),
            num(d),
            num(g),
            rgb(f.to_array()),
            num(w.nv()),
            w.i_text(),
            rgb(w.cl.to_array())
        ),
        w.unseen_or_unlit(),
    ));
}
