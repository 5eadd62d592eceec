//! Half-Lambert, the diffuse wrap (`docs/MODELS.md#half-lambert`):
//! c = ((N·L)·kd + (1 − kd))⁺² · i · Cb ⊙ Cl, N·L itself not clamped.

use glam::Vec3;

use super::{num, Descriptor, Formulas, Group, Model, Record, Step, Steps, Worked};
use crate::lanes::{Backend, F8, V8};
use crate::lighting::params::Param;
use crate::lighting::terms::{Local, TermConstants, Terms};
use crate::lighting::shader::ShaderTerms;
use crate::lighting::PreparedMaterial;

/// Valve's wrapped diffuse: light reaches past the terminator.
#[derive(Debug, Clone, Copy)]
pub struct HalfLambert;

impl Model for HalfLambert {
    const DESCRIPTOR: Descriptor = Descriptor {
        title: "Half-Lambert",
        name: "half-lambert",
        aliases: &["Mod-Lambert", "Diffuse-Wrap"],
        group: Group::Classic,
        summary: "diffuse light wrapped past the terminator, so the far side is not black",
        params: &[Param::BaseColour, Param::Kd],
        // Valve's half-Lambert where the scene leaves kd out.
        defaults: &[(Param::Kd, 0.5)],
        formulas: Formulas {
            ambient: None,
            diffuse: Some("max(0, (N·L)·kd + (1 − kd))² · i · Cb ⊙ Cl"),
            specular: None,
        },
        colour: [90, 220, 120],
    };

    const SHADER: ShaderTerms = ShaderTerms {
        helpers: "",
        ambient: None,
        diffuse: Some(
            "\
    // The wrap is clamped at 0 before squaring: with kd > 0.5 the far side is not lit twice.
    float wrap = max(0.0, x.nl * material.kd + (1.0 - material.kd));
    return wrap * wrap * material.base_colour * x.light;",
        ),
        specular: None,
    };

    /// Cb ⊙ I ⊙ Cl.
    fn constants(&self, m: &PreparedMaterial, radiance: Vec3) -> TermConstants {
        TermConstants {
            diffuse: m.colour(Param::BaseColour) * radiance,
            ..Default::default()
        }
    }

    /// The wrap is clamped at 0 before squaring, so with kd > 0.5 the far
    /// side is not lit a second time.
    #[inline(always)]
    fn terms<B: Backend, R: Record<B>>(
        &self,
        x: &Local<B>,
        m: &PreparedMaterial,
        k: &TermConstants,
        r: &mut R,
    ) -> Terms<B> {
        let kd = m.number(Param::Kd);
        let wrap = (x.nl * F8::splat(kd) + F8::splat(1.0 - kd)).max0();
        r.scalar("wrap", "(N·L)·kd + (1 − kd), clamped at 0", wrap);
        Terms::diffuse(V8::splat(k.diffuse).scale(wrap * wrap * x.scale))
    }

    fn explain(&self, w: &Worked<'_>, s: &mut Steps) {
        let kd = w.m.number(Param::Kd);
        // Before the clamp, for the note.
        let wrap = w.nl() * kd + (1.0 - kd);
        s.diffuse = Some(Step::noted(
            format!(
                "max(0, ({})·{} + (1 − {}))² · {} · {}",
                num(w.nl()),
                num(kd),
                num(kd),
                w.i_text(),
                w.cb_cl()
            ),
            (wrap < 0.0).then(|| {
                "the wrapped value (N·L)·kd + (1 − kd) is negative, taken as 0".to_string()
            }),
        ));
    }
}
