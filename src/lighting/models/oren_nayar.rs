//! Oren-Nayar rough diffuse (`docs/MODELS.md#oren-nayar`), the qualitative
//! model of Oren and Nayar (1994):
//! c = i·Cb·(N·L)⁺·(A + B·(cos φ)⁺·sin α·tan β) ⊙ Cl, with σ = roughness
//! (radians), A = 1 − 0.5σ²/(σ² + 0.33), B = 0.45σ²/(σ² + 0.09),
//! θi = acos (N·L)⁺, θr = acos (N·V)⁺, α = max(θi, θr), β = min(θi, θr), and
//! φ the angle between L and V projected on the tangent plane. σ = 0 is
//! Lambert.

use glam::Vec3;

use super::{num, Descriptor, Formulas, Group, Model, Record, Step, Steps, Worked};
use crate::lanes::{Backend, F8, V8};
use crate::lighting::params::Param;
use crate::lighting::terms::{Local, TermConstants, Terms};
use crate::lighting::shader::ShaderTerms;
use crate::lighting::PreparedMaterial;

/// Lambert's cosine brightened towards the light by rough facets.
#[derive(Debug, Clone, Copy)]
pub struct OrenNayar;

/// A and B of the model for σ = `roughness`.
pub fn a_b(roughness: f32) -> (f32, f32) {
    let s2 = roughness * roughness;
    (1.0 - 0.5 * s2 / (s2 + 0.33), 0.45 * s2 / (s2 + 0.09))
}

/// The quantities of the model at the lanes' points:
/// ((cos φ)⁺, sin α, tan β).
#[inline(always)]
pub fn angles<B: Backend>(x: &Local<B>) -> (F8<B>, F8<B>, F8<B>) {
    let zero = F8::splat(0.0);
    let one = F8::splat(1.0);
    let nv = x.nv();
    let (cos_i, cos_r) = (x.nl.max0(), nv.max0());
    // α is the larger angle, so its cosine the smaller.
    let cos_a = cos_i.min(cos_r);
    let cos_b = cos_i.max(cos_r);
    let sin_a = (one - cos_a * cos_a).max0().sqrt();
    let tan_b = (one - cos_b * cos_b).max0().sqrt() / cos_b;
    // L and V projected on the tangent plane: L − (N·L)N, V − (N·V)N.
    let lp = x.l - x.n.scale(x.nl);
    let vp = x.v - x.n.scale(nv);
    let d = lp.dot(lp) * vp.dot(vp);
    let cos_phi = F8::select(d.gt(zero), lp.dot(vp) / d.sqrt(), zero);
    (cos_phi.max0(), sin_a, tan_b)
}

impl Model for OrenNayar {
    const DESCRIPTOR: Descriptor = Descriptor {
        title: "Oren-Nayar",
        name: "oren-nayar",
        aliases: &["OrenNayar"],
        group: Group::RoughDiffuse,
        summary: "rough matte surfaces (clay, plaster, the Moon): flatter than Lambert, brighter towards the light",
        params: &[Param::BaseColour, Param::Roughness],
        defaults: &[],
        formulas: Formulas {
            ambient: None,
            diffuse: Some("max(0, N·L) · (A + B · max(0, cos φ) · sin α · tan β) · i · Cb ⊙ Cl"),
            specular: None,
        },
        colour: [200, 150, 90],
    };

    const SHADER: ShaderTerms = ShaderTerms {
        helpers: "\
// The cosine of the angle between a and b; 0 where either is 0.
float cos_between(vec3 a, vec3 b) {
    float d = dot(a, a) * dot(b, b);
    if (d <= 0.0) { return 0.0; }
    return dot(a, b) / sqrt(d);
}
",
        ambient: None,
        diffuse: Some(
            "\
    if (x.nl <= 0.0) { return vec3(0.0); } // no light on the far side
    // A and B from the roughness σ.
    float s2 = material.roughness * material.roughness;
    float a = 1.0 - 0.5 * s2 / (s2 + 0.33);
    float b = 0.45 * s2 / (s2 + 0.09);
    // α is the larger of the angles of L and V to N, β the smaller.
    float cos_i = max(0.0, x.nl);
    float cos_r = max(0.0, x.nv);
    float cos_a = min(cos_i, cos_r);
    float cos_b = max(cos_i, cos_r);
    float sin_a = sqrt(max(0.0, 1.0 - cos_a * cos_a));
    float tan_b = sqrt(max(0.0, 1.0 - cos_b * cos_b)) / cos_b;
    // φ, the angle between L and V projected on the tangent plane.
    float cos_phi = max(0.0, cos_between(x.l - x.nl * x.n, x.v - x.nv * x.n));
    return max(0.0, x.nl) * (a + b * cos_phi * sin_a * tan_b) * material.base_colour * x.light;",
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
        m: &PreparedMaterial,
        k: &TermConstants,
        r: &mut R,
    ) -> Terms<B> {
        let sigma = m.number(Param::Roughness);
        let (a, b) = a_b(sigma);
        let (cos_phi, sin_a, tan_b) = angles(x);
        r.scalar("σ", "roughness, in radians", F8::splat(sigma));
        r.scalar("A", "1 − 0.5σ² / (σ² + 0.33)", F8::splat(a));
        r.scalar("B", "0.45σ² / (σ² + 0.09)", F8::splat(b));
        r.scalar("cos φ", "cosine between L and V projected on the tangent plane, at least 0", cos_phi);
        r.scalar("sin α", "α = max(θi, θr), θi = acos max(0, N·L), θr = acos max(0, N·V)", sin_a);
        r.scalar("tan β", "β = min(θi, θr)", tan_b);
        let factor = F8::splat(a) + F8::splat(b) * cos_phi * sin_a * tan_b;
        let diffuse = V8::splat(k.diffuse).scale(x.nl.max0() * factor * x.scale);
        // Off the lit side tan β may be 1/0: the term is 0 there.
        Terms::select(x.lit(), Terms::diffuse(diffuse))
    }

    fn explain(&self, w: &Worked<'_>, s: &mut Steps) {
        let (a, b) = (s.value("A"), s.value("B"));
        let (cos_phi, sin_a, tan_b) = (s.value("cos φ"), s.value("sin α"), s.value("tan β"));
        s.diffuse = Some(Step::noted(
            format!(
                "max(0, {}) · ({} + {} · {} · {} · {}) · {} · {}",
                num(w.nl()),
                num(a),
                num(b),
                num(cos_phi),
                num(sin_a),
                num(tan_b),
                w.i_text(),
                w.cb_cl()
            ),
            w.far_side(),
        ));
    }
}
