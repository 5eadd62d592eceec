//! Channels: the whole picture of one term of the lighting model, or of one
//! light's contribution, under the same shading model (`docs/MODELS.md#channels`).
//!
//! A channel keeps some of each light's terms and drops the others, by
//! zeroing the per-surface term constants ([`TermConstants`]) of the
//! dropped ones before rasterisation: every term is its constant times
//! factors of the point, so the shaders run unchanged and the full picture
//! costs nothing extra. Under Gouraud shading a channel is lit at the
//! vertices and interpolated, under Flat shading lit at the centroid, like
//! the colour. Where nothing clamps, the ambient, diffuse and specular
//! channels add up to the picture, and so do the pictures of each light.

use crate::error::{Error, ErrorCode, Problem, Result};
use crate::lighting::TermConstants;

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
}

impl Channel {
    /// Every channel, in the order the help lists them.
    pub const ALL: [Channel; 4] = [
        Channel::Final,
        Channel::Ambient,
        Channel::Diffuse,
        Channel::Specular,
    ];

    /// Its name, as `--channel` takes it.
    pub fn name(self) -> &'static str {
        match self {
            Channel::Final => "final",
            Channel::Ambient => "ambient",
            Channel::Diffuse => "diffuse",
            Channel::Specular => "specular",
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
        let zero = glam::Vec3::ZERO;
        match self.channel {
            Channel::Final => k,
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
