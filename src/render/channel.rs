//! Channels: the whole picture of one term of the lighting model, of one
//! light's contribution, or of one quantity the terms are made of (the
//! normal, N·L, the light's attenuation, the spotlight cone, the depth),
//! under the same shading model (`docs/MODELS.md#channels`).
//!
//! A term channel keeps some of each light's terms and drops the others, by
//! zeroing the per-surface term constants ([`TermConstants`]) of the
//! dropped ones before rasterisation: every term is its constant times
//! factors of the point, so the shaders run unchanged and the full picture
//! costs nothing extra. Under Gouraud shading a channel is lit at the
//! vertices and interpolated, under Flat shading lit at the centroid, like
//! the colour. Where nothing clamps, the ambient, diffuse and specular
//! channels add up to the picture, and so do the pictures of each light.
//!
//! A quantity channel ([`Quantity`]) replaces the lighting model by the
//! quantity's own function ([`quantity`]), evaluated where the shading
//! model evaluates the lighting model: at the centroid with the polygon's
//! normal (Flat), at the vertices and interpolated (Gouraud), at every pixel
//! with the renormalised normal (Phong).

use glam::Vec3;

use crate::error::{Error, ErrorCode, Problem, Result};
use crate::lighting::light::attenuation;
use crate::lighting::LightType;
use crate::lighting::{PreparedLight, TermConstants};

/// Which terms a channel keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Channel {
    /// Every term: the picture.
    #[default]
    Final,
    /// The ambient terms (a model's "A", and ambient lights).
    Ambient,
    /// The diffuse terms (Gooch: the cool-to-warm tone).
    Diffuse,
    /// The specular terms (the highlights).
    Specular,
    /// A quantity the terms are made of.
    Quantity(Quantity),
}

/// A quantity of the lighting computation shown as a picture
/// (`docs/MODELS.md#channels`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// The shading normal N as a colour, (N + 1)/2.
    Normal,
    /// max(0, N·L) summed over the lights (ambient lights have no L).
    NdotL,
    /// The intensity reaching p from each light after its distance falloff,
    /// I·falloff(d) ⊙ Cl, summed over the lights (the cone left out).
    Attenuation,
    /// Each spotlight's cone factor, summed (other lights have no cone).
    Spot,
    /// The depth along the viewing direction, linear: 0 at the eye, 1 at the
    /// farthest vertex of the scene.
    Depth,
}

impl Channel {
    /// Every channel, in the order the help lists them.
    pub const ALL: [Channel; 9] = [
        Channel::Final,
        Channel::Ambient,
        Channel::Diffuse,
        Channel::Specular,
        Channel::Quantity(Quantity::Normal),
        Channel::Quantity(Quantity::NdotL),
        Channel::Quantity(Quantity::Attenuation),
        Channel::Quantity(Quantity::Spot),
        Channel::Quantity(Quantity::Depth),
    ];

    /// Its name, as `--channel` takes it.
    pub fn name(self) -> &'static str {
        match self {
            Channel::Final => "final",
            Channel::Ambient => "ambient",
            Channel::Diffuse => "diffuse",
            Channel::Specular => "specular",
            Channel::Quantity(Quantity::Normal) => "normal",
            Channel::Quantity(Quantity::NdotL) => "ndotl",
            Channel::Quantity(Quantity::Attenuation) => "attenuation",
            Channel::Quantity(Quantity::Spot) => "spot",
            Channel::Quantity(Quantity::Depth) => "depth",
        }
    }

    /// What it shows, in words (menus, sheet labels, help).
    pub fn title(self) -> &'static str {
        match self {
            Channel::Final => "The picture (every term)",
            Channel::Ambient => "Ambient terms",
            Channel::Diffuse => "Diffuse terms",
            Channel::Specular => "Specular terms",
            Channel::Quantity(Quantity::Normal) => "Normal, (N + 1)/2",
            Channel::Quantity(Quantity::NdotL) => "N·L, summed over the lights",
            Channel::Quantity(Quantity::Attenuation) => "Light after distance falloff",
            Channel::Quantity(Quantity::Spot) => "Spotlight cone factor",
            Channel::Quantity(Quantity::Depth) => "Depth, linear",
        }
    }

    /// Its short label on a contact sheet.
    pub fn label(self) -> &'static str {
        match self {
            Channel::Final => "final",
            Channel::Ambient => "ambient",
            Channel::Diffuse => "diffuse",
            Channel::Specular => "specular",
            Channel::Quantity(Quantity::Normal) => "normal",
            Channel::Quantity(Quantity::NdotL) => "N·L",
            Channel::Quantity(Quantity::Attenuation) => "attenuation",
            Channel::Quantity(Quantity::Spot) => "spot cone",
            Channel::Quantity(Quantity::Depth) => "depth",
        }
    }

    /// The quantity it shows, if it is not a sum of terms.
    pub fn quantity(self) -> Option<Quantity> {
        match self {
            Channel::Final | Channel::Ambient | Channel::Diffuse | Channel::Specular => None,
            Channel::Quantity(q) => Some(q),
        }
    }

    /// The channel named `text` (any case); `field` names the flag or key
    /// in the problem when there is none.
    pub fn parse(text: &str, field: &str) -> Result<Channel> {
        Channel::ALL
            .into_iter()
            .find(|c| c.name().eq_ignore_ascii_case(text.trim()))
            .ok_or_else(|| {
                let names: Vec<&str> = Channel::ALL.iter().map(|c| c.name()).collect();
                Error::one(
                    Problem::new(
                        ErrorCode::InvalidOption,
                        format!("the channel is one of {}", names.join(", ")),
                    )
                    .field(field)
                    .value(text),
                )
            })
    }
}

/// What a picture shows: a channel, and all lights or one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct View {
    /// The terms kept.
    pub channel: Channel,
    /// Only this light's contribution (its index in the scene), or every
    /// light's.
    pub light: Option<usize>,
}

impl View {
    /// The whole picture.
    pub const PICTURE: View = View {
        channel: Channel::Final,
        light: None,
    };

    /// Whether this is the whole picture.
    pub fn is_picture(&self) -> bool {
        *self == View::PICTURE
    }

    /// Checks `light` against the scene's `count` lights (INVALID_OPTION
    /// naming `field`).
    pub fn check(&self, count: usize, field: &str) -> Result<()> {
        match self.light {
            Some(k) if k >= count => Err(Error::one(
                Problem::new(
                    ErrorCode::InvalidOption,
                    format!(
                        "the scene has {count} light{}: 0 ≤ light < {count}",
                        if count == 1 { "" } else { "s" }
                    ),
                )
                .field(field)
                .value(k.to_string()),
            )),
            _ => Ok(()),
        }
    }

    /// Light `index`'s constants `k` with the terms this view drops set
    /// to zero.
    #[inline]
    pub fn keep(&self, index: usize, k: TermConstants) -> TermConstants {
        if self.light.is_some_and(|l| l != index) {
            return TermConstants::default();
        }
        let zero = Vec3::ZERO;
        match self.channel {
            // A quantity channel does not evaluate the terms.
            Channel::Final | Channel::Quantity(_) => k,
            Channel::Ambient => TermConstants {
                ambient: k.ambient,
                ..TermConstants::default()
            },
            Channel::Diffuse => TermConstants {
                ambient: zero,
                specular: zero,
                ..k
            },
            Channel::Specular => TermConstants {
                specular: k.specular,
                ..TermConstants::default()
            },
        }
    }
}

/// What a quantity channel needs besides the point: the quantity, the
/// lights it reads (one, or all) and the depth mapping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuantityFrame {
    /// The quantity shown.
    pub quantity: Quantity,
    /// Only this light (index in the scene), or every light.
    pub light: Option<usize>,
    /// The observer's position.
    pub eye: Vec3,
    /// The unit viewing direction.
    pub forward: Vec3,
    /// 1 / the depth of the farthest vertex (0 when there is none).
    pub depth_scale: f32,
    /// What the quantity is multiplied by before it is clamped: for a sum
    /// over lights (`ndotl`, `attenuation`, `spot`), 1 / its largest value
    /// at the scene's vertices where that exceeds 1, so several lights do
    /// not saturate the picture ([`QuantityFrame::scale_for`]); else 1.
    pub scale: f32,
}

impl QuantityFrame {
    /// The [`QuantityFrame::scale`] of `quantity` over the scene's vertices
    /// (`positions` with unit `normals`): 1 / the largest channel of the
    /// unscaled sum where it exceeds 1, else 1. The normal and the depth
    /// are never scaled (they are in 0..1 by construction).
    pub fn scale_for(&self, lights: &[PreparedLight], positions: &[Vec3], normals: &[Vec3]) -> f32 {
        match self.quantity {
            Quantity::Normal | Quantity::Depth => 1.0,
            Quantity::NdotL | Quantity::Attenuation | Quantity::Spot => {
                let largest = positions
                    .iter()
                    .zip(normals)
                    .map(|(&p, &n)| unscaled(self, lights, p, n).max_element())
                    .fold(1.0f32, f32::max);
                1.0 / largest
            }
        }
    }

    /// How the picture's values relate to the quantity, for labels: `None`
    /// when they are the quantity itself, else "÷ 2.41" (the largest value
    /// at the scene's vertices).
    pub fn scale_note(&self) -> Option<String> {
        (self.scale != 1.0).then(|| format!("÷ {}", crate::lighting::models::num(1.0 / self.scale)))
    }
}

/// The value of `frame`'s quantity at surface point `p` with unit normal
/// `n`, times the frame's scale and each channel clamped to 0..1 like a
/// colour (`docs/MODELS.md#channels`).
#[inline]
pub fn quantity(frame: &QuantityFrame, lights: &[PreparedLight], p: Vec3, n: Vec3) -> Vec3 {
    (unscaled(frame, lights, p, n) * frame.scale).clamp(Vec3::ZERO, Vec3::ONE)
}

/// [`quantity`] before the frame's scale and the clamp.
#[inline]
fn unscaled(frame: &QuantityFrame, lights: &[PreparedLight], p: Vec3, n: Vec3) -> Vec3 {
    let lit = || {
        lights
            .iter()
            .enumerate()
            .filter(|(k, _)| frame.light.is_none_or(|l| l == *k))
            .filter_map(|(_, light)| light.sample(p).map(|s| (light, s)))
    };
    match frame.quantity {
        Quantity::Normal => (n + Vec3::ONE) * 0.5,
        Quantity::NdotL => Vec3::splat(lit().map(|(_, s)| n.dot(s.l).max(0.0)).sum()),
        Quantity::Attenuation => lit()
            .map(|(light, s)| {
                let falloff = match light.kind {
                    LightType::Point | LightType::Spotlight => {
                        attenuation(light.falloff, s.distance)
                    }
                    LightType::Directional | LightType::Ambient => 1.0,
                };
                light.intensity * falloff * light.colour
            })
            .sum(),
        Quantity::Spot => Vec3::splat(
            lit()
                .filter(|(light, _)| light.kind == LightType::Spotlight)
                .map(|(_, s)| s.cone)
                .sum(),
        ),
        Quantity::Depth => Vec3::splat((p - frame.eye).dot(frame.forward) * frame.depth_scale),
    }
}
