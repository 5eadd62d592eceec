//! Light intensity at a point, i(p), and the light vector L (SPEC §5).

use glam::Vec3;

use crate::lanes::{clamp01, rsqrt};
use crate::scene::{Falloff, LightSource, LightType};

/// A light made ready for evaluation: directions normalised, colours as
/// 0..1, cone cosines precomputed. Built once per frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedLight {
    /// The kind of light.
    pub kind: LightType,
    /// Position p0 (point, spot).
    pub position: Vec3,
    /// Unit direction the light travels along (spot, directional).
    pub direction: Vec3,
    /// Light colour Cl in 0..1.
    pub colour: Vec3,
    /// Intensity I per channel.
    pub intensity: Vec3,
    /// Distance falloff (point, spot).
    pub falloff: Falloff,
    /// cos(outer), outer = `angle` (spot).
    pub cos_outer: f32,
    /// cos(inner), inner = 0.8·`angle` (spot).
    pub cos_inner: f32,
    /// 1 / (cos inner − cos outer), the cone factor's scale (spot).
    pub cone_scale: f32,
    /// Cl ⊙ I: the light colour times the intensity, per channel.
    pub radiance: Vec3,
}

impl PreparedLight {
    /// Prepares a scene light. A zero direction (refused by validation) is
    /// taken as straight down rather than producing NaN.
    pub fn new(light: &LightSource) -> Self {
        let direction = light.direction.try_normalize().unwrap_or(Vec3::NEG_Y);
        let outer = light.angle.to_radians();
        let (cos_outer, cos_inner) = (outer.cos(), (0.8 * outer).cos());
        let colour = light.colour.to_unit();
        PreparedLight {
            kind: light.kind,
            position: light.position,
            direction,
            colour,
            intensity: light.intensity,
            falloff: light.falloff,
            cos_outer,
            cos_inner,
            cone_scale: 1.0 / (cos_inner - cos_outer),
            radiance: colour * light.intensity,
        }
    }
}

/// What a non-ambient light delivers at a point: the unit vector L from the
/// point towards the light and the intensity i(p) per channel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightSample {
    /// Unit vector from p towards the light.
    pub l: Vec3,
    /// i(p), per channel.
    pub i: Vec3,
    /// The spotlight cone factor (1 for other lights).
    pub cone: f32,
    /// attenuation · cone, so that i = I · `scale`.
    pub scale: f32,
    /// Distance |p − p0| (infinite for directional lights).
    pub distance: f32,
}

/// The distance attenuation of SPEC §5: 1/d², 1/d or 1.
#[inline]
pub fn attenuation(falloff: Falloff, distance: f32) -> f32 {
    attenuation_recip(falloff, 1.0 / distance)
}

/// [`attenuation`] from the reciprocal distance r = 1/d: r², r or 1.
#[inline(always)]
pub fn attenuation_recip(falloff: Falloff, r: f32) -> f32 {
    match falloff {
        Falloff::InverseSquare => r * r,
        Falloff::InverseLinear => r,
        Falloff::None => 1.0,
    }
}

/// The spotlight cone factor of SPEC §5:
/// clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1),
/// θ the angle between the spot direction and p − p0.
#[inline]
pub fn cone_factor(cos_theta: f32, cos_outer: f32, cos_inner: f32) -> f32 {
    cone_factor_scaled(cos_theta, cos_outer, 1.0 / (cos_inner - cos_outer))
}

/// [`cone_factor`] with the precomputed scale 1 / (cos inner − cos outer).
#[inline(always)]
pub fn cone_factor_scaled(cos_theta: f32, cos_outer: f32, scale: f32) -> f32 {
    clamp01((cos_theta - cos_outer) * scale)
}

impl PreparedLight {
    /// L and i(p) at surface point `p` (SPEC §5), or `None` for an ambient
    /// light (which has no direction) and for a point or spot light sitting
    /// exactly at `p` (no direction is defined there).
    ///
    /// The renderer's eight-lane version (`lighting::lanes`) performs the
    /// same operations in the same order.
    #[inline]
    pub fn sample(&self, p: Vec3) -> Option<LightSample> {
        match self.kind {
            LightType::Ambient => None,
            // Directional: i = I everywhere; L = −normalize(direction) (SPEC §5, §6).
            LightType::Directional => Some(LightSample {
                l: -self.direction,
                i: self.intensity,
                cone: 1.0,
                scale: 1.0,
                distance: f32::INFINITY,
            }),
            LightType::Point | LightType::Spotlight => {
                let to_light = self.position - p;
                let d2 = to_light.dot(to_light);
                if d2 <= 1e-12 {
                    return None;
                }
                // r = 1/d; d = d²·r.
                let r = rsqrt(d2);
                let distance = d2 * r;
                let l = to_light * r;
                // Point: i = I · att(d) (SPEC §5).
                let mut scale = attenuation_recip(self.falloff, r);
                let mut cone = 1.0;
                if self.kind == LightType::Spotlight {
                    // Spot: i = I · att(d) · cone(θ), θ the angle between the
                    // spot direction and p − p0 = −L·d (SPEC §5).
                    let cos_theta = -l.dot(self.direction);
                    cone = cone_factor_scaled(cos_theta, self.cos_outer, self.cone_scale);
                    scale *= cone;
                }
                Some(LightSample {
                    l,
                    i: self.intensity * scale,
                    cone,
                    scale,
                    distance,
                })
            }
        }
    }
}
