//! Directional albedo: how much of the light arriving from one direction a
//! lighting model sends back out over the whole hemisphere
//! (`docs/MODELS.md#directional-albedo`),
//!
//! ρ(θi) = ∫ c(L, V) · (N·V)⁺ dω_V / (π · cos θi),
//!
//! for a white material (Cb = Cs = 1, ka = 0) lit by one directional light
//! of intensity 1 and white colour arriving θi from the normal; c is the
//! model's colour before clamping (the mean of its three channels),
//! computed by the same lighting code the renderer runs. Lambert's ρ is 1
//! at every angle; where a model's ρ exceeds 1 it sends out more light than
//! arrives, where it is below 1 it loses light.
//!
//! The integral is a midpoint rule in μ = cos θv (so dω = dμ dφ) and in φ
//! over half the hemisphere (every model here is symmetric about the plane
//! of incidence), [`MU_STEPS`] × [`PHI_STEPS`] samples.

mod plot;

pub use plot::{albedo_png, albedo_svg};

use glam::Vec3;
use rayon::prelude::*;
use serde::Serialize;

use crate::error::Result;
use crate::lanes::{Backend, Cpu, OnLanes, V8};
use crate::lighting::params::ParamValue;
use crate::lighting::{
    constants, light_terms, with_model, Model, PreparedLight, PreparedMaterial, TermConstants,
};
use crate::lighting::{Falloff, LightType, Param};
use crate::lobe::LobeParams;
use crate::scene::{Colour, LightSource, LightingModel};

/// Samples in μ = cos θv.
pub const MU_STEPS: usize = 128;
/// Samples in φ over [0, π].
pub const PHI_STEPS: usize = 128;
/// The incidences of a curve: 0° to 89°, one per degree.
pub const INCIDENCES: std::ops::RangeInclusive<u32> = 0..=89;

/// One point of an albedo curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AlbedoPoint {
    /// The lighting model.
    pub lighting: LightingModel,
    /// θi, degrees from the normal.
    pub incidence: u32,
    /// ρ(θi).
    pub albedo: f32,
}

/// A model's albedo at every degree of [`INCIDENCES`].
#[derive(Debug, Clone, PartialEq)]
pub struct AlbedoCurve {
    /// The lighting model.
    pub model: LightingModel,
    /// One point per degree.
    pub points: Vec<AlbedoPoint>,
}

impl AlbedoCurve {
    /// The largest albedo of the curve.
    pub fn max(&self) -> f32 {
        self.points.iter().map(|p| p.albedo).fold(0.0, f32::max)
    }

    /// One line on where the model creates or loses energy.
    pub fn summary(&self) -> String {
        const BAND: f32 = 0.02;
        let name = self.model.title();
        let over: Vec<&AlbedoPoint> = self
            .points
            .iter()
            .filter(|p| p.albedo > 1.0 + BAND)
            .collect();
        let under: Vec<&AlbedoPoint> = self
            .points
            .iter()
            .filter(|p| p.albedo < 1.0 - BAND)
            .collect();
        let range = |ps: &[&AlbedoPoint]| -> String {
            // The runs of consecutive degrees.
            let mut runs: Vec<(u32, u32)> = Vec::new();
            for p in ps {
                match runs.last_mut() {
                    Some((_, hi)) if *hi + 1 == p.incidence => *hi = p.incidence,
                    _ => runs.push((p.incidence, p.incidence)),
                }
            }
            let runs: Vec<String> = runs
                .iter()
                .map(|&(lo, hi)| {
                    if lo == hi {
                        format!("at {lo}°")
                    } else {
                        format!("from {lo}° to {hi}°")
                    }
                })
                .collect();
            runs.join(" and ")
        };
        let (max, min) = (
            self.max(),
            self.points
                .iter()
                .map(|p| p.albedo)
                .fold(f32::INFINITY, f32::min),
        );
        let mut parts = Vec::new();
        if !over.is_empty() {
            parts.push(format!(
                "creates energy {} (up to {:.0} % more light out than in)",
                range(&over),
                (max - 1.0) * 100.0
            ));
        }
        if !under.is_empty() {
            parts.push(format!(
                "loses energy {} (down to {:.0} % of the light in)",
                range(&under),
                min * 100.0
            ));
        }
        if parts.is_empty() {
            format!("{name} conserves energy: ρ stays within 1 ± {BAND} at every angle.")
        } else {
            format!("{name} {}.", parts.join("; it "))
        }
    }
}

/// ρ(θi) of `model` with the coefficients of `params` (its incidence and ka
/// are not used: ka is 0), at incidence `degrees`.
pub fn albedo(model: LightingModel, params: &LobeParams, degrees: f32) -> f32 {
    albedo_on(Cpu::detect(), model, params, degrees)
}

/// [`albedo`] with the samples evaluated on `cpu`'s lanes (every
/// instruction set gives the same bits).
fn albedo_on(cpu: Cpu, model: LightingModel, params: &LobeParams, degrees: f32) -> f32 {
    let t = degrees.to_radians();
    let l = Vec3::new(-t.sin(), t.cos(), 0.0);
    let light = PreparedLight::new(&LightSource {
        kind: LightType::Directional,
        position: Vec3::ZERO,
        direction: -l,
        colour: Colour::WHITE,
        intensity: Vec3::ONE,
        angle: 30.0,
        falloff: Falloff::None,
    });
    let white = params.with(Param::Ka, ParamValue::Number(0.0));
    let material = PreparedMaterial::new(&white.material(), model);
    let k = constants(model, &material, &light);
    let sum = with_model!(model, model => cpu.run8(Hemisphere {
        model,
        material: &material,
        light: &light,
        k: &k,
    }));
    // Both halves of the hemisphere.
    let integral = 2.0 * sum * DMU * DPHI;
    (integral / (std::f64::consts::PI * (t as f64).cos())) as f32
}

/// The midpoint rule's steps in μ and φ.
const DMU: f64 = 1.0 / MU_STEPS as f64;
const DPHI: f64 = std::f64::consts::PI / PHI_STEPS as f64;

/// What the samples of one [`albedo`] share: the model, the light, the
/// material and the light's term constants on it, as a job on the lanes.
struct Hemisphere<'a, M> {
    model: &'a M,
    material: &'a PreparedMaterial,
    light: &'a PreparedLight,
    k: &'a TermConstants,
}

impl<M: Model> OnLanes for Hemisphere<'_, M> {
    type Output = f64;
    #[inline(always)]
    fn run<B: Backend, W: Backend>(self) -> f64 {
        sum_with::<M, B>(self)
    }
}

/// Σ c̄(V) · μ over the samples of half the hemisphere, c̄ the mean of the
/// colour's channels: `B::LANES` neighbouring φ evaluated at once (with
/// the lane function the renderer runs, [`light_terms`]), added one by one
/// in the order of φ (a last, partial register is filled up with copies of
/// its last sample, which are not added).
#[inline(always)]
fn sum_with<M: Model, B: Backend>(h: Hemisphere<'_, M>) -> f64 {
    let phis: Vec<(f64, f64)> = (0..PHI_STEPS)
        .map(|j| {
            let phi = (j as f64 + 0.5) * DPHI;
            (phi.cos(), phi.sin())
        })
        .collect();
    let (p, n) = (V8::splat(Vec3::ZERO), V8::splat(Vec3::Y));
    let mut sum = 0.0f64;
    for i in 0..MU_STEPS {
        let mu = (i as f64 + 0.5) * DMU;
        let s = (1.0 - mu * mu).sqrt();
        for phis in phis.chunks(B::LANES) {
            let v = V8::<B>::from_fn(|l| {
                let (cos, sin) = phis[l.min(phis.len() - 1)];
                Vec3::new((s * cos) as f32, mu as f32, (s * sin) as f32)
            });
            let c = light_terms::<M, B>(h.model, h.material, h.light, h.k, p, n, v).sum();
            for l in 0..phis.len() {
                let c = c.lane(l);
                sum += (c.x + c.y + c.z) as f64 / 3.0 * mu;
            }
        }
    }
    sum
}

/// The albedo curves of `models` under `params`, every point on its own
/// (the models and incidences are shared out among all cores; each point's
/// sum runs in one order, so the values do not depend on how many).
pub fn albedo_curves(models: &[LightingModel], params: &LobeParams) -> Result<Vec<AlbedoCurve>> {
    params.check()?;
    Ok(models
        .par_iter()
        .map(|&model| AlbedoCurve {
            model,
            points: INCIDENCES
                .into_par_iter()
                .map(|deg| AlbedoPoint {
                    lighting: model,
                    incidence: deg,
                    albedo: albedo(model, params, deg as f32),
                })
                .collect(),
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_instruction_set_gives_the_same_albedo() {
        let params = LobeParams::default();
        let cpus: Vec<Cpu> = Cpu::available().collect();
        for model in LightingModel::ALL {
            for deg in [0.0, 30.0, 60.0, 85.0] {
                let base = albedo_on(Cpu::baseline(), model, &params, deg);
                for &cpu in &cpus {
                    let a = albedo_on(cpu, model, &params, deg);
                    assert_eq!(
                        a.to_bits(),
                        base.to_bits(),
                        "{model:?} at {deg}° on {cpu:?}"
                    );
                }
            }
        }
    }
}
