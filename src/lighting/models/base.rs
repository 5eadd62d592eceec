//! The ambient and diffuse base the classic and microfacet models share
//! ("A + kd·(N·L)⁺·i·Cb", `docs/MODELS.md#phong`), and the classic
//! highlight's power of a cosine.

use glam::Vec3;

use super::{num, Step, Steps, Worked};
use crate::lanes::{Backend, F8, V8};
use crate::lighting::params::Param;
use crate::lighting::terms::{power, Local, TermConstants, Terms};
use crate::lighting::PreparedMaterial;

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
        ambient: m.colour(Param::BaseColour) * radiance * m.number(Param::Ka),
        diffuse: m.colour(Param::BaseColour) * radiance * m.number(Param::Kd),
        specular: m.colour(Param::SpecColour) * radiance * m.number(Param::Ks),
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

/// The worked ambient term ka·i·Cb ⊙ Cl.
pub(super) fn explain_ambient(w: &Worked<'_>, s: &mut Steps) {
    s.ambient = Some(Step::new(format!(
        "{} · {} · {}",
        num(w.m.number(Param::Ka)),
        w.i_text(),
        w.cb_cl()
    )));
}

/// The worked ambient and diffuse terms of [`ambient_diffuse`].
pub(super) fn explain_ambient_diffuse(w: &Worked<'_>, s: &mut Steps) {
    explain_ambient(w, s);
    s.diffuse = Some(Step::noted(
        format!(
            "{} · max(0, {}) · {} · {}",
            num(w.m.number(Param::Kd)),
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
    } else if w.m.integer(Param::Alpha) == 0 {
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
    spec_dot: F8<B>,
) -> Terms<B> {
    let (ambient, diffuse) = ambient_diffuse(x, k);
    let highlight = V8::splat(k.specular).scale(power(spec_dot, m.integer(Param::Alpha)) * x.scale);
    Terms {
        ambient,
        diffuse,
        specular: V8::select(x.lit(), highlight, V8::splat(Vec3::ZERO)),
    }
}
