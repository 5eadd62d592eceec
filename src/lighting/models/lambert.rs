//! Lambert (`docs/MODELS.md#lambert`): c = (N·L)⁺ · i · Cb ⊙ Cl.

use glam::Vec3;

use super::{num, Descriptor, Formulas, Group, Model, Record, Step, Steps, Worked};
use crate::lanes::{Backend, V8};
use crate::lighting::params::Param;
use crate::lighting::terms::{Local, TermConstants, Terms};
use crate::lighting::shader::ShaderTerms;
use crate::lighting::PreparedMaterial;

/// Lambert's ideal diffuse reflector.
#[derive(Debug, Clone, Copy)]
pub struct Lambert;

impl Model for Lambert {
    const DESCRIPTOR: Descriptor = Descriptor {
        title: "Lambert",
        name: "lambert",
        aliases: &["Diffuse", "Lambertian"],
        group: Group::Classic,
        summary: "an ideal matte surface: brightness follows the cosine of the light's angle",
        params: &[Param::BaseColour],
        defaults: &[],
        formulas: Formulas {
            ambient: None,
            diffuse: Some("max(0, N·L) · i · Cb ⊙ Cl"),
            specular: None,
        },
        colour: [80, 160, 255],
    };

    const SHADER: ShaderTerms = ShaderTerms {
        helpers: "",
        ambient: None,
        diffuse: Some(
            "\
    return max(0.0, x.nl) * material.base_colour * x.light;",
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

    #[inline(always)]
    fn terms<B: Backend, R: Record<B>>(
        &self,
        x: &Local<B>,
        _: &PreparedMaterial,
        k: &TermConstants,
        _: &mut R,
    ) -> Terms<B> {
        Terms::diffuse(V8::splat(k.diffuse).scale(x.nl.max0() * x.scale))
    }

    fn explain(&self, w: &Worked<'_>, s: &mut Steps) {
        s.diffuse = Some(Step::noted(
            format!("max(0, {}) · {} · {}", num(w.nl()), w.i_text(), w.cb_cl()),
            w.far_side(),
        ));
    }
}
