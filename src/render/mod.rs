//! Rendering: camera, clipping, rasterisation and the shading pipelines.

mod bands;
pub mod camera;
pub mod channel;
mod chunks;
pub mod clip;
mod filling;
mod light_ahead;
pub mod prepare;
mod raster;
pub mod renderer;
mod schedule;
pub mod setup;
#[cfg(target_arch = "x86_64")]
mod setup_avx2;
pub mod shade;
mod spans;

pub use crate::geometry::Ray;
pub use crate::lanes::{Cpu, InstructionSet};
pub use camera::Camera;
pub use channel::{Channel, View};
// The picture a frame is drawn into, and its encoding, are their own layer.
pub use crate::picture::{encode, Image};
pub use renderer::{FrameStats, Renderer};

use crate::error::{Error, ErrorCode, Result};
use crate::scene::{LightingModel, Scene, ShadingModel};

/// The largest image side accepted (docs/MODELS.md#camera).
pub const MAX_SIDE: u32 = 8192;

/// How to render: image size, model overrides, output encoding.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderOptions {
    /// Image width in pixels (1..=8192).
    pub width: u32,
    /// Image height in pixels (1..=8192).
    pub height: u32,
    /// Overrides the scene's lighting model.
    pub lighting: Option<LightingModel>,
    /// Overrides the scene's shading model.
    pub shading: Option<ShadingModel>,
    /// Encode the output with the sRGB curve instead of linear (docs/MODELS.md#conventions).
    pub gamma: bool,
}

impl Default for RenderOptions {
    /// 800×600, the scene's own models, no gamma (docs/MODELS.md#camera).
    fn default() -> Self {
        RenderOptions {
            width: 800,
            height: 600,
            lighting: None,
            shading: None,
            gamma: false,
        }
    }
}

impl RenderOptions {
    /// Options for a `width`×`height` image.
    pub fn sized(width: u32, height: u32) -> Self {
        RenderOptions {
            width,
            height,
            ..Default::default()
        }
    }

    /// Checks the size: IMAGE_TOO_LARGE above 8192 on a side, and a zero side.
    pub fn check(&self) -> Result<()> {
        check_size(self.width, self.height)
    }
}

/// Checks an image size against docs/MODELS.md#camera's limit.
pub fn check_size(width: u32, height: u32) -> Result<()> {
    if width > MAX_SIDE || height > MAX_SIDE {
        return Err(Error::one(
            crate::error::Problem::new(
                ErrorCode::ImageTooLarge,
                format!("each side must be at most {MAX_SIDE} pixels"),
            )
            .field("size")
            .value(format!("{width}x{height}")),
        ));
    }
    if width == 0 || height == 0 {
        return Err(Error::one(
            crate::error::Problem::new(
                ErrorCode::NoDataToWrite,
                "each side must be at least 1 pixel",
            )
            .field("size")
            .value(format!("{width}x{height}")),
        ));
    }
    Ok(())
}

/// Renders `scene` to an image.
pub fn render(scene: &Scene, options: &RenderOptions) -> Result<Image> {
    let mut renderer = Renderer::new();
    renderer.render(scene, options)?;
    Ok(std::mem::take(renderer.image_mut()))
}
