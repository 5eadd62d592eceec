//! `explain`: how one pixel got its colour (placeholder until implemented).

use serde::Serialize;

use crate::error::Result;
use crate::render::{render, RenderOptions};
use crate::scene::Scene;

/// Everything about one pixel's colour.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Explanation {
    /// The pixel asked about.
    pub pixel: [u32; 2],
    /// Whether the camera ray hit anything.
    pub hit: bool,
    /// The final 0–255 colour, equal to the rendered pixel.
    #[serde(rename = "final")]
    pub final_colour: [u8; 3],
}

/// Explains pixel (x, y) of `scene` rendered with `options`.
pub fn explain(scene: &Scene, options: &RenderOptions, x: u32, y: u32) -> Result<Explanation> {
    let img = render(scene, options)?;
    let c = img.pixel(x.min(img.width - 1), y.min(img.height - 1));
    Ok(Explanation {
        pixel: [x, y],
        hit: c != [0, 0, 0],
        final_colour: c,
    })
}
