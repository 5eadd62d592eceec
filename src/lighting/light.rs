//! Light intensity at a point, i(p), and the light vector L (docs/MODELS.md#lights).

use glam::Vec3;
use serde::{Deserialize, Serialize};

use super::colour::Colour;
use crate::lanes::{clamp01, rsqrt, Backend, Scalar, F8, M8, V8};

/// One light source (docs/MODELS.md#lights). All fields are resolved: defaults have
/// been applied, so the renderer never guesses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LightSource {
    /// The kind of light.
    pub kind: LightType,
    /// Position p0 (used by point and spot lights).
    pub position: Vec3,
    /// Direction (used by spot and directional lights); not necessarily unit.
    pub direction: Vec3,
    /// Light colour Cl.
    pub colour: Colour,
    /// Intensity I per channel, each ≥ 0.
    pub intensity: Vec3,
    /// Spotlight cone half-angle in degrees, 0 < angle < 90.
    pub angle: f32,
    /// Distance falloff (point and spot only).
    pub falloff: Falloff,
}

/// The kinds of light (docs/MODELS.md#lights).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LightType {
    /// A point light at `position`.
    Point,
    /// A spotlight at `position` shining along `direction` in a cone of `angle`.
    Spotlight,
    /// A light at infinity travelling along `direction`.
    Directional,
    /// A light from everywhere, with no direction.
    Ambient,
}

impl LightType {
    /// All light types, in the order the docs list them.
    pub const ALL: [LightType; 4] = [
        LightType::Point,
        LightType::Spotlight,
        LightType::Directional,
        LightType::Ambient,
    ];

    /// The canonical name used in scene files.
    pub fn name(self) -> &'static str {
        match self {
            LightType::Point => "point",
            LightType::Spotlight => "spotlight",
            LightType::Directional => "directional",
            LightType::Ambient => "ambient",
        }
    }

    /// Whether the light has a position that matters (point, spotlight).
    pub fn is_positional(self) -> bool {
        matches!(self, LightType::Point | LightType::Spotlight)
    }

    /// Whether the light has a direction that matters (spotlight, directional).
    pub fn is_directed(self) -> bool {
        matches!(self, LightType::Spotlight | LightType::Directional)
    }
}

/// How a point or spot light's intensity falls off with distance (docs/MODELS.md#lights).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum Falloff {
    /// i = I / d².
    #[default]
    #[serde(rename = "inverse-square")]
    InverseSquare,
    /// i = I / d.
    #[serde(rename = "inverse-linear")]
    InverseLinear,
    /// i = I.
    #[serde(rename = "none")]
    None,
}

impl Falloff {
    /// The canonical name used in scene files.
    pub fn name(self) -> &'static str {
        match self {
            Falloff::InverseSquare => "inverse-square",
            Falloff::InverseLinear => "inverse-linear",
            Falloff::None => "none",
        }
    }
}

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

/// The distance attenuation of docs/MODELS.md#lights: 1/d², 1/d or 1.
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

/// The spotlight cone factor of docs/MODELS.md#lights:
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
    /// L and i(p) at surface point `p` (docs/MODELS.md#lights), or `None` for an ambient
    /// light (which has no direction) and for a point or spot light sitting
    /// exactly at `p` (no direction is defined there).
    ///
    /// L and the scale are `sample_lanes` on one lane: what the renderer's
    /// lanes compute; the cone factor and the distance are for `explain`.
    #[inline]
    pub fn sample(&self, p: Vec3) -> Option<LightSample> {
        if self.kind == LightType::Ambient {
            return None;
        }
        let (l, scale, defined) = sample_lanes::<Scalar>(self, V8::splat(p));
        if !defined.get(0) {
            return None;
        }
        let (l, scale) = (l.lane(0), scale.get(0));
        let (cone, distance) = match self.kind {
            LightType::Directional | LightType::Ambient => (1.0, f32::INFINITY),
            LightType::Point | LightType::Spotlight => {
                let to_light = self.position - p;
                let d2 = to_light.dot(to_light);
                let cone = if self.kind == LightType::Spotlight {
                    cone_factor_scaled(-l.dot(self.direction), self.cos_outer, self.cone_scale)
                } else {
                    1.0
                };
                (cone, d2 * rsqrt(d2))
            }
        };
        Some(LightSample {
            l,
            i: self.intensity * scale,
            cone,
            scale,
            distance,
        })
    }
}

/// L, the intensity scale (i = I·scale) and where the light is defined, at
/// the lanes' points (`docs/MODELS.md#lights`). An ambient light has no L:
/// its lanes hold −direction and scale 1, which nothing reads.
#[inline(always)]
pub(crate) fn sample_lanes<B: Backend>(light: &PreparedLight, p: V8<B>) -> (V8<B>, F8<B>, M8<B>) {
    match light.kind {
        // Directional: L = −direction, i = I.
        LightType::Directional | LightType::Ambient => (
            V8::splat(-light.direction),
            F8::splat(1.0),
            M8::uniform(true),
        ),
        LightType::Point | LightType::Spotlight => {
            let to_light = V8::splat(light.position) - p;
            let d2 = to_light.dot(to_light);
            // No direction is defined at the light itself.
            let defined = !d2.le(F8::splat(1e-12));
            // r = 1/d.
            let r = d2.rsqrt();
            let l = to_light.scale(r);
            // Point: i = I · att(d).
            let mut scale = match light.falloff {
                Falloff::InverseSquare => r * r,
                Falloff::InverseLinear => r,
                Falloff::None => F8::splat(1.0),
            };
            if light.kind == LightType::Spotlight {
                // Spot: times the cone factor of θ, cos θ = −L·direction.
                let cos_theta = -l.dot(V8::splat(light.direction));
                let cone = ((cos_theta - F8::splat(light.cos_outer)) * F8::splat(light.cone_scale))
                    .clamp01();
                scale = scale * cone;
            }
            (l, scale, defined)
        }
    }
}
