//! An 8-bit colour as scene files and pictures write it.

use glam::Vec3;
use serde::{Deserialize, Serialize};

/// An 8-bit-per-channel colour as written in scene files (docs/MODELS.md#conventions).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Colour {
    /// Red, 0..=255.
    pub r: u8,
    /// Green, 0..=255.
    pub g: u8,
    /// Blue, 0..=255.
    pub b: u8,
}

impl Colour {
    /// White (255, 255, 255).
    pub const WHITE: Colour = Colour::new(255, 255, 255);
    /// Black (0, 0, 0).
    pub const BLACK: Colour = Colour::new(0, 0, 0);

    /// A colour from its three channels.
    pub const fn new(r: u8, g: u8, b: u8) -> Self {
        Colour { r, g, b }
    }

    /// The colour as used inside the computation: c / 255 per channel (docs/MODELS.md#output).
    pub fn to_unit(self) -> Vec3 {
        Vec3::new(self.r as f32, self.g as f32, self.b as f32) / 255.0
    }

    /// The channels as an array.
    pub fn to_array(self) -> [u8; 3] {
        [self.r, self.g, self.b]
    }
}

impl From<[u8; 3]> for Colour {
    fn from(c: [u8; 3]) -> Self {
        Colour::new(c[0], c[1], c[2])
    }
}
