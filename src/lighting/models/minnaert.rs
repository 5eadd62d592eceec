//! Minnaert (`docs/MODELS.md#minnaert`), after Minnaert (1941):
//! c = i·Cb·((N·L)⁺)^k·((N·V)⁺)^(k−1) ⊙ Cl, 0 where N·L ≤ 0 or N·V ≤ 0 —
//! except that at k = 1 the view factor is 0^0 = 1, so k = 1 is Lambert
//! everywhere, silhouettes included.

use glam::Vec3;

use super::{num, Descriptor, Formulas, Group, Model, Record, Step, Steps, Worked};
use crate::lanes::{Backend, F8, V8};
use crate::lighting::params::Param;
use crate::lighting::terms::{Local, TermConstants, Terms};
use crate::lighting::shader::ShaderTerms;
use crate::lighting::PreparedMaterial;

/// (N·L)^k · (N·V)^(k−1) for N·L > 0 and N·V ≥ 0, as
/// e^(k·ln N·L + (k − 1)·ln N·V): one exponential for both powers
/// ([`F8::exp`], [`F8::ln`]). At k = 1 it is N·L exactly (the view factor
/// is 1, 0^0 included), so k = 1 is Lambert bit for bit; where N·V = 0 and
/// k ≠ 1 it is 0 for k > 1 and +∞ for k < 1.
#[inline(always)]
pub fn limb_factor<B: Backend>(nl: F8<B>, nv: F8<B>, k: f32) -> F8<B> {
    if k == 1.0 {
        return nl;
    }
    let one = F8::splat(1.0);
    let seen = nv.gt(F8::splat(0.0));
    let ln_nl = F8::select(nl.gt(F8::splat(0.0)), nl, one).ln();
    let ln_nv = F8::select(seen, nv, one).ln();
    let power = (F8::splat(k) * ln_nl + F8::splat(k - 1.0) * ln_nv).exp();
    let grazing = if k > 1.0 { 0.0 } else { f32::INFINITY };
    F8::select(seen, power, F8::splat(grazing))
}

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
        let k_exp = m.number(Param::MinnaertK);
        let nv = x.nv();
        r.scalar("k", "minnaert_k", F8::splat(k_exp));
        r.scalar("N·V", "N·V", nv);
        let factor = limb_factor(x.nl.max0(), nv.max0(), k_exp);
        let diffuse = V8::splat(k.diffuse).scale(factor * x.scale);
        // Where N·V = 0 and k < 1 the factor is infinite: no light there.
        let finite = factor.le(F8::splat(f32::MAX));
        Terms::select(x.lit().and(finite), Terms::diffuse(diffuse))
    }

    fn explain(&self, w: &Worked<'_>, s: &mut Steps) {
        let k = s.value("k");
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
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lanes::{ulps, Scalar};

    fn factor(nl: f32, nv: f32, k: f32) -> f32 {
        limb_factor(F8::<Scalar>::splat(nl), F8::splat(nv), k).get(0)
    }

    /// Against f64's powers, over the cosines a picture has (down to 2⁻³⁰)
    /// and k over its range: within 2 + 3·(|k·ln N·L| + |(k − 1)·ln N·V|)
    /// ulp of the exact value, the rounding of the exponent (about an ulp
    /// of each part) carried by exp into a relative error.
    #[test]
    fn the_limb_factor_is_within_its_bound() {
        let cosines: Vec<f32> = (0..=300)
            .map(|i| 2f32.powf(-(i as f32) / 10.0))
            .chain((1..100).map(|i| i as f32 * 0.01))
            .collect();
        for k in [0.0f32, 0.01, 0.3, 0.5, 0.7, 0.99, 1.01, 1.5, 2.0] {
            for &nl in &cosines {
                for &nv in cosines.iter().step_by(7) {
                    let want = (nl as f64).powf(k as f64) * (nv as f64).powf(k as f64 - 1.0);
                    let got = factor(nl, nv, k);
                    let exponent = (k as f64 * (nl as f64).ln()).abs()
                        + ((k as f64 - 1.0) * (nv as f64).ln()).abs();
                    let bound = 2.0 + 3.0 * exponent;
                    assert!(ulps(got, want) <= bound, "{nl}^{k} · {nv}^({k} − 1) = {got}, not {want}");
                }
            }
        }
    }

    #[test]
    fn the_limb_factor_keeps_its_exact_cases() {
        for nl in [1e-40f32, 1e-3, 0.5, 1.0] {
            for nv in [0.0f32, 1e-40, 0.25, 1.0] {
                assert_eq!(factor(nl, nv, 1.0).to_bits(), nl.to_bits(), "k = 1 at {nl}, {nv}");
            }
        }
        assert_eq!(factor(0.5, 0.0, 1.5), 0.0);
        assert_eq!(factor(0.5, 0.0, 0.5), f32::INFINITY);
        assert_eq!(factor(0.5, 1.0, 2.0), 0.25);
        assert_eq!(factor(1.0, 0.5, 2.0), 0.5);
    }
}
