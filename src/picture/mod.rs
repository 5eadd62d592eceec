//! The rendered picture and its PNG output.

pub mod encode;

use std::io::Write;
use std::path::Path;

use crate::error::{Error, ErrorCode, Result};
use crate::io::atomic::write_atomic;
use encode::encode_rgb;

/// An 8-bit RGB image, rows from the top.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width·height·3` bytes, RGB, row-major from the top-left.
    pub data: Vec<u8>,
}

impl Image {
    /// A black image.
    pub fn new(width: u32, height: u32) -> Image {
        Image {
            width,
            height,
            data: vec![0; width as usize * height as usize * 3],
        }
    }

    /// The colour of pixel (x, y); (0, 0) is the top-left.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 3] {
        let i = (y as usize * self.width as usize + x as usize) * 3;
        [self.data[i], self.data[i + 1], self.data[i + 2]]
    }

    /// Sets pixel (x, y).
    pub fn set_pixel(&mut self, x: u32, y: u32, c: [u8; 3]) {
        let i = (y as usize * self.width as usize + x as usize) * 3;
        self.data[i..i + 3].copy_from_slice(&c);
    }

    /// Copies `src` into this image with its top-left corner at (x, y),
    /// cut at this image's edges.
    pub fn blit(&mut self, src: &Image, x: u32, y: u32) {
        let w = src.width.min(self.width.saturating_sub(x)) as usize;
        for j in 0..src.height.min(self.height.saturating_sub(y)) as usize {
            let s = j * src.width as usize * 3;
            let d = ((y as usize + j) * self.width as usize + x as usize) * 3;
            self.data[d..d + 3 * w].copy_from_slice(&src.data[s..s + 3 * w]);
        }
    }

    /// The image encoded as PNG bytes (Sub filter, fast compression, its
    /// rows compressed on every core: see [`encode`]).
    pub fn encode_png(&self) -> Result<Vec<u8>> {
        if self.data.is_empty() {
            return Err(Error::new(
                ErrorCode::NoDataToWrite,
                "the image has no pixels",
            ));
        }
        encode_rgb(self.width, self.height, &self.data)
    }

    /// Writes the image as PNG to `w` (see [`Image::encode_png`]).
    pub fn write_png<W: Write>(&self, mut w: W) -> Result<()> {
        let bytes = self.encode_png()?;
        w.write_all(&bytes)
            .map_err(|e| Error::new(ErrorCode::NoDataToWrite, format!("PNG writing failed: {e}")))
    }

    /// Saves the image as a PNG file, atomically (temporary file + rename).
    /// An existing file is refused with INVALID_FILE_NAME unless `overwrite`.
    pub fn save_png(&self, path: impl AsRef<Path>, overwrite: bool) -> Result<()> {
        let bytes = self.encode_png()?;
        write_atomic(path.as_ref(), &bytes, overwrite)
    }
}
