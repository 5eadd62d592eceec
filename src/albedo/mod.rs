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
use crate::lighting::{constants, one_light, PreparedLight, PreparedMaterial};
use crate::lobe::LobeParams;
use crate::scene::{Colour, Falloff, LightSource, LightType, LightingModel};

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
    let white = LobeParams { ka: 0.0, ..*params };
    let material = PreparedMaterial::new(&white.material(), model);
    // What `evaluate` would work out again at every sample: the terms'
    // constants, and the cosine and sine of each φ.
    let k = constants(model, &material, &light);
    let (dmu, dphi) = (
        1.0 / MU_STEPS as f64,
        std::f64::consts::PI / PHI_STEPS as f64,
    );
    let phis: Vec<(f64, f64)> = (0..PHI_STEPS)
        .map(|j| {
            let phi = (j as f64 + 0.5) * dphi;
            (phi.cos(), phi.sin())
        })
        .collect();
    let mut sum = 0.0f64;
    for i in 0..MU_STEPS {
        let mu = (i as f64 + 0.5) * dmu;
        let s = (1.0 - mu * mu).sqrt();
        for &(cos, sin) in &phis {
            let v = Vec3::new((s * cos) as f32, mu as f32, (s * sin) as f32);
            let terms = one_light(model, &material, &light, &k, Vec3::ZERO, Vec3::Y, v);
            let c = terms.sum();
            sum += (c.x + c.y + c.z) as f64 / 3.0 * mu;
        }
    }
    // Both halves of the hemisphere.
    let integral = 2.0 * sum * dmu * dphi;
    (integral / (std::f64::consts::PI * (t as f64).cos())) as f32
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
