//! The frame pipeline: prepare → vertex → setup/clip → bin → scan convert →
//! shade, with every buffer kept between frames.

use glam::Vec3;
use rayon::prelude::*;

use super::bands::{draw_band, for_each_band, BandTarget, Frame, BAND_ROWS};
use super::camera::Camera;
use super::chunks::{drawn, SetupChunk, PIECE_BITS, SETUP_CHUNK};
use super::clip::ClipVertex;
use super::prepare::{Geometry, GeometryKey, Lighting};
use super::schedule::{BandPlan, Claims};
use super::setup::RasterTriangle;
use super::shade::Fragment;
use super::RenderOptions;
use crate::error::{Error, ErrorCode, Result};
use crate::lanes::{Cpu, InstructionSet};
use crate::picture::encode::{assemble, Segment};
use crate::picture::Image;
use crate::scene::Scene;

/// Counts and times from the last frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FrameStats {
    /// Triangles in the scene (objects and room).
    pub triangles: usize,
    /// Triangles that reached scan conversion (after culling and clipping).
    pub drawn: usize,
    /// Time spent tessellating the scene in this frame (zero when the
    /// previous frame's tessellation was kept).
    pub tessellation: std::time::Duration,
}

/// A reusable renderer. Keeps its buffers and the scene's tessellation
/// between frames, so re-rendering after a material, light or model change
/// re-tessellates nothing and allocates nothing.
#[derive(Debug, Default)]
pub struct Renderer {
    key: Option<GeometryKey>,
    geometry: Geometry,
    lighting: Lighting,
    camera: Option<Camera>,
    clip: Vec<ClipVertex>,
    /// The drawn (set-up) triangles, in drawing order, as each setup task
    /// left them, each with its own bins; the first `chunks` are this
    /// frame's.
    setup_chunks: Vec<SetupChunk>,
    chunks: usize,
    /// The bands' estimated costs and drawing order.
    plan: BandPlan,
    image: Image,
    gamma: bool,
    stats: FrameStats,
    isa: Option<InstructionSet>,
    segments: Vec<Segment>,
    view: super::channel::View,
    /// Whether this frame's geometry was given ([`Renderer::render_meshes`]).
    given: bool,
}

impl Default for Image {
    fn default() -> Self {
        Image::new(0, 0)
    }
}

impl Renderer {
    /// A renderer with empty buffers.
    pub fn new() -> Self {
        Self::default()
    }

    /// Renders `scene` and returns the image (valid until the next call).
    pub fn render(&mut self, scene: &Scene, options: &RenderOptions) -> Result<&Image> {
        self.frame(scene, options, Target::Picture)?;
        Ok(&self.image)
    }

    /// Renders `meshes` (world space, each with its material and normal
    /// rule) in place of `scene`'s objects and room, lit by the scene's
    /// lights and seen by its observer, with the scene's models unless
    /// `options` overrides them. Surface i of [`Renderer::geometry`] is
    /// mesh i. (For pictures of things that are not scenes, such as a 3D
    /// lobe; `explain` explains scenes, not these.)
    pub fn render_meshes(
        &mut self,
        meshes: Vec<(
            crate::geometry::Mesh,
            crate::scene::Material,
            crate::geometry::NormalRule,
        )>,
        scene: &Scene,
        options: &RenderOptions,
    ) -> Result<&Image> {
        options.check()?;
        self.geometry = Geometry::from_meshes(meshes);
        // The next scene is tessellated afresh.
        self.key = None;
        self.given = true;
        let drawn = self.frame(scene, options, Target::Picture);
        self.given = false;
        drawn?;
        Ok(&self.image)
    }

    /// Renders `scene` as [`Renderer::render`] does (the same pixels) and
    /// returns the picture as the bytes of a PNG file, each band compressed
    /// by the thread that drew it as soon as it is drawn (see
    /// [`super::encode`]). The picture is not kept:
    /// afterwards [`Renderer::image`] is empty and [`Renderer::fragment_at`]
    /// finds nothing, until the next [`Renderer::render`].
    pub fn render_png(&mut self, scene: &Scene, options: &RenderOptions) -> Result<Vec<u8>> {
        self.frame(scene, options, Target::Png)?;
        let bands = options.height.div_ceil(BAND_ROWS) as usize;
        assemble(options.width, options.height, &self.segments[..bands])
    }

    /// One frame into `target`.
    fn frame(&mut self, scene: &Scene, options: &RenderOptions, target: Target) -> Result<()> {
        options.check()?;
        let (width, height) = (options.width, options.height);
        let lighting_model = options.lighting.unwrap_or(scene.lighting);
        let shading = options.shading.unwrap_or(scene.shading);
        // Prepare: tessellate only when the shapes or the room changed.
        let mut tessellation = std::time::Duration::ZERO;
        if self.given {
            // `render_meshes` set the geometry.
        } else if !self.key.as_ref().is_some_and(|k| k.matches(scene)) {
            let start = std::time::Instant::now();
            self.geometry = Geometry::build(scene)?;
            self.key = Some(GeometryKey::of(scene));
            tessellation = start.elapsed();
        } else {
            // Same shapes: only the materials may have changed.
            self.geometry.update_materials(scene);
        }
        let cpu = self.cpu();
        self.lighting.compute(
            &self.geometry,
            scene,
            lighting_model,
            shading,
            self.view,
            cpu,
        );
        let camera = Camera::new(&scene.observer, width, height);
        self.camera = Some(camera);
        self.gamma = options.gamma;

        // Vertex stage: world → clip space.
        let (sx, sy) = (
            1.0 / (camera.tan_half_fov * camera.aspect),
            1.0 / camera.tan_half_fov,
        );
        // Written once, in place, on every thread: a first frame's fresh
        // pages are touched by the thread that fills them, not cleared
        // first on one (and a kept vector's room is reused).
        self.geometry
            .positions
            .par_iter()
            .with_min_len(1024)
            .map(|&p| {
                let c = camera.to_camera(p);
                ClipVertex {
                    x: c.x * sx,
                    y: c.y * sy,
                    w: c.z,
                    bary: Vec3::ZERO,
                }
            })
            .collect_into_vec(&mut self.clip);

        // Setup: clip, cull, snap, precompute planes; in parallel chunks.
        let tris = &self.geometry.triangles;
        let chunks = tris.len().div_ceil(SETUP_CHUNK);
        if chunks > 1 << (32 - PIECE_BITS) {
            return Err(Error::new(
                ErrorCode::InvalidMesh,
                format!(
                    "{} triangles are too many to draw in one frame: at most {}",
                    tris.len(),
                    SETUP_CHUNK << (32 - PIECE_BITS)
                ),
            ));
        }
        if self.setup_chunks.len() < chunks {
            self.setup_chunks.resize_with(chunks, SetupChunk::default);
        }
        self.chunks = chunks;
        let bands = height.div_ceil(BAND_ROWS) as usize;
        let clip = &self.clip;
        self.setup_chunks[..chunks]
            .par_iter_mut()
            .enumerate()
            .for_each(|(c, chunk)| {
                let start = c * SETUP_CHUNK;
                let end = (start + SETUP_CHUNK).min(tris.len());
                chunk.set_up(cpu, &tris[start..end], start, clip, width, height);
                chunk.bin(bands);
            });
        let raster = &self.setup_chunks[..chunks];
        self.plan.clear(bands);
        for chunk in raster {
            self.plan.absorb(&chunk.plan);
        }

        // Scan conversion and shading, one band at a time on each thread,
        // the most expensive first (see [`super::schedule`]), into its
        // thread's band-sized buffers ([`BandScratch`]: they stay in cache),
        // then the band's pixels go to the image or to PNG rows.
        match target {
            Target::Picture => {
                if self.image.width != width || self.image.height != height {
                    self.image = Image::new(width, height);
                }
            }
            Target::Png => {
                // Nothing full-size: each band leaves only its compressed rows.
                self.image = Image::new(0, 0);
                if self.segments.len() < bands {
                    self.segments.resize_with(bands, Segment::default);
                }
            }
        }
        let frame = Frame {
            raster,
            geometry: &self.geometry,
            lighting: &self.lighting,
            gamma: self.gamma,
            width,
            cpu,
        };
        let band_bytes = 3 * (BAND_ROWS * width) as usize;
        let order = self.plan.order();
        let workers = rayon::current_num_threads().min(bands);
        let rows_of = |b: usize| BAND_ROWS.min(height - b as u32 * BAND_ROWS);
        match target {
            Target::Picture => {
                let claims = Claims::new(&mut self.image.data, band_bytes, order);
                for_each_band(&claims, workers, |b, rgb, scratch| {
                    let out = BandTarget::Picture(rgb);
                    draw_band(&frame, b, rows_of(b), out, scratch)
                })?
            }
            Target::Png => {
                let claims = Claims::new(&mut self.segments[..bands], 1, order);
                for_each_band(&claims, workers, |b, segment, scratch| {
                    let out = BandTarget::Png {
                        segment: &mut segment[0],
                        last: b + 1 == bands,
                    };
                    draw_band(&frame, b, rows_of(b), out, scratch)
                })?
            }
        }
        self.stats = FrameStats {
            triangles: tris.len(),
            drawn: raster.iter().map(|c| c.raster.len()).sum(),
            tessellation,
        };
        Ok(())
    }

    /// The instruction set the scan converter and shaders run with: the
    /// widest the CPU has unless [`Renderer::set_instruction_set`] chose a
    /// narrower one.
    pub fn instruction_set(&self) -> InstructionSet {
        self.cpu().isa()
    }

    /// The CPU's lanes the frame runs on: [`Renderer::instruction_set`].
    fn cpu(&self) -> Cpu {
        let best = Cpu::detect();
        self.isa.map_or(best, |i| best.narrowed(i))
    }

    /// Draws with `isa`, or the widest the CPU has if that is narrower.
    /// Every instruction set gives the same pixels; this is for tests and
    /// benchmarks. Returns the instruction set that will be used.
    pub fn set_instruction_set(&mut self, isa: InstructionSet) -> InstructionSet {
        self.isa = Some(isa);
        self.instruction_set()
    }

    /// Draws only what `view` shows: one channel of the lighting model
    /// and/or one light's contribution (`docs/MODELS.md#channels`); the
    /// whole picture by default. Check the light's index against the scene
    /// with [`super::channel::View::check`].
    pub fn set_view(&mut self, view: super::channel::View) {
        self.view = view;
    }

    /// The last frame's image.
    pub fn image(&self) -> &Image {
        &self.image
    }

    /// The last frame's image, mutable (to take it out of the renderer).
    pub fn image_mut(&mut self) -> &mut Image {
        &mut self.image
    }

    /// The last frame's counts.
    pub fn stats(&self) -> FrameStats {
        self.stats
    }

    /// The prepared geometry of the last frame.
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }

    /// The lighting of the last frame.
    pub fn lighting(&self) -> &Lighting {
        &self.lighting
    }

    /// The camera of the last frame.
    pub fn camera(&self) -> Option<&Camera> {
        self.camera.as_ref()
    }

    /// The fragment visible at pixel (x, y) in the last frame, or `None`
    /// where nothing was hit (or outside the image).
    pub fn fragment_at(&self, x: u32, y: u32) -> Option<Fragment> {
        if x >= self.image.width || y >= self.image.height {
            return None;
        }
        let id = self.visible_triangle(x, y)?;
        Some(fragment(
            drawn(&self.setup_chunks, id),
            x as f32 + 0.5,
            y as f32 + 0.5,
            &self.geometry,
        ))
    }

    /// The raster triangle the last frame drew at pixel (x, y): the scan
    /// converter's depth test replayed at that one pixel, over the band's
    /// triangles in drawing order, with the same coverage and depth bits
    /// (the frame keeps no id per pixel).
    fn visible_triangle(&self, x: u32, y: u32) -> Option<u32> {
        let b = (y / BAND_ROWS) as usize;
        let mut nearest = (0.0f32, None);
        for (c, chunk) in self.setup_chunks[..self.chunks].iter().enumerate() {
            for &i in chunk.band(b)? {
                let rt = &chunk.raster[i as usize];
                if rt.covers(x, y) {
                    let z = rt.pixel_depth(x, y);
                    if z > nearest.0 {
                        nearest = (z, Some((c as u32) << PIECE_BITS | i));
                    }
                }
            }
        }
        nearest.1
    }
}

#[inline]
fn fragment(rt: &RasterTriangle, x: f32, y: f32, g: &Geometry) -> Fragment {
    Fragment {
        triangle: g.triangles[rt.triangle as usize],
        triangle_index: rt.triangle,
        bary: rt.barycentrics(x, y),
    }
}

/// Where a frame's pixels go.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Target {
    /// The renderer's image.
    Picture,
    /// Compressed PNG rows, one segment per band.
    Png,
}
